"""A calibrated pinhole camera with OpenCV conventions, and its OpenGL matrices.

Conventions
-----------
World to camera
    ``X_cam = R @ X_world + t`` with ``R`` (3, 3) a rotation (det +1) and ``t`` (3,) in metres,
    exactly as ``cv2.projectPoints`` takes ``rvec``/``tvec``. The camera frame is OpenCV's:
    x right, y down, z forward (the optical axis). The camera centre is ``-R.T @ t``.
Pixels
    OpenCV's: origin at the top-left corner of the image, u to the right, v down, and pixel
    centres at integer coordinates (the top-left pixel covers [-0.5, 0.5] x [-0.5, 0.5]).
    ``K = [[fx, s, cx], [0, fy, cy], [0, 0, 1]]`` in pixels.
Distortion
    ``dist = (k1, k2, p1, p2, k3)``, OpenCV's 5-coefficient radial-tangential model, applied to
    normalised coordinates ``x = X/Z, y = Y/Z`` before ``K``. 4 coefficients are padded with
    k3 = 0. Longer OpenCV vectors (8, 12 or 14: rational, thin-prism, tilt terms) are accepted
    only when every term after k3 is zero; otherwise a ValueError says the model is unsupported.
    Note: ``cv2.projectPoints`` ignores the skew ``K[0, 1]``; :meth:`Camera.project` applies it
    (``u = fx x'' + s y'' + cx``), so the two agree exactly when the skew is zero.
OpenGL
    Eye coordinates are OpenCV camera coordinates with y and z negated (GL's eye looks down -z,
    y up): ``V = diag(1, -1, -1, 1) @ [[R, t], [0, 1]]``. :meth:`Camera.projection_matrix_gl`
    maps eye coordinates to clip space so that, with a viewport of the camera's full size,
    ``u = (ndc_x + 1) W / 2 - 0.5`` and ``v = (1 - ndc_y) H / 2 - 0.5`` are the OpenCV pinhole
    pixel. GL's window origin is bottom-left, so an image read back with ``glReadPixels`` must be
    flipped vertically to be in OpenCV's row order. The GL path has no lens distortion: render
    with :meth:`Camera.undistorted` and undistort the observed images (or accept the error).
"""

import re
from dataclasses import dataclass

import numpy as np
from scipy.linalg import rq
from scipy.spatial.transform import Rotation

DEFAULT_Z_NEAR = 0.05  # metres: near clipping plane, closer than any camera sits to the person
DEFAULT_Z_FAR = 20.0  # metres: far clipping plane, beyond any room-sized capture volume
ROTATION_TOLERANCE = 1e-6  # max |R^T R - I| and |det R - 1| accepted as a rotation
MAX_IMAGE_SIDE = 16384  # pixels: the largest image width or height accepted (GL's usual limit)
MAX_NAME_LENGTH = 100  # characters of a camera name (it becomes part of file names)
_UNSAFE_NAME = re.compile(r"[/\\\x00-\x1f\x7f-\x9f]")  # separators and control characters
_GL_FROM_CV = np.diag([1.0, -1.0, -1.0, 1.0])  # OpenCV camera frame -> GL eye frame (flip y, z)


def _array(value, shape, what):
    """``value`` as a float64 array of ``shape`` (a trailing or leading 1 is squeezed)."""
    try:
        arr = np.array(value, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{what} must be numbers of shape {shape}, found {value!r}") from exc
    if arr.shape != shape and arr.size == int(np.prod(shape)) and arr.ndim == 2 and len(shape) == 1:
        arr = arr.reshape(shape)  # column (3, 1) or row (1, 5) vectors as OpenCV stores them
    if arr.shape != shape:
        raise ValueError(f"{what} must have shape {shape}, found shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{what} must be finite numbers, found {arr.tolist()}")
    return arr


def _distortion(value):
    """Distortion coefficients as (5,) float64 (k1, k2, p1, p2, k3); see the module docstring."""
    if value is None:
        return np.zeros(5)
    arr = np.array(value, dtype=np.float64).ravel()
    if arr.size not in (0, 4, 5, 8, 12, 14):
        raise ValueError(
            f"distortion must have 0, 4 or 5 coefficients (k1 k2 p1 p2 [k3]), found {arr.size}"
        )
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"distortion must be finite numbers, found {arr.tolist()}")
    if arr.size > 5 and np.any(arr[5:] != 0):
        raise ValueError(
            f"distortion has {arr.size} coefficients with non-zero rational/thin-prism/tilt terms "
            f"{arr[5:].tolist()}; glpose supports only k1 k2 p1 p2 k3"
        )
    return np.concatenate([arr[:5], np.zeros(5 - min(arr.size, 5))])


def _size(value):
    try:
        w, h = (float(v) for v in value)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"size must be (width, height) in pixels, found {value!r}") from exc
    if not (w.is_integer() and h.is_integer() and w > 0 and h > 0):
        raise ValueError(f"size must be two positive integers (width, height), found {value!r}")
    if max(w, h) > MAX_IMAGE_SIDE:
        raise ValueError(f"size {int(w)}x{int(h)} is larger than {MAX_IMAGE_SIDE} pixels a side")
    return int(w), int(h)


def check_camera_name(name):
    """``name`` (str) if it is a safe file stem, else ValueError.

    Camera names become file names (``<camera>.png``, ``overlay_<camera>.mp4``,
    ``<camera>/<frame>.png``), so a name is 1 to :data:`MAX_NAME_LENGTH` characters without
    path separators (slash, backslash) or control characters, and is not ``.`` or ``..``; it
    does not begin or end with a space. Anything else (``cam1``, ``Camera (1)``, ``caméra``,
    ``cam:0``, serial numbers) is kept as it is.
    """
    name = str(name)
    if (not name or len(name) > MAX_NAME_LENGTH or name in (".", "..")
            or _UNSAFE_NAME.search(name) or name != name.strip(" ")):
        raise ValueError(
            f"camera name {ascii(name)} cannot be a file name: use 1-{MAX_NAME_LENGTH} "
            "characters without '/', '\\' or control characters, not '.' or '..', no "
            "leading or trailing space")
    return name


@dataclass(eq=False)
class Camera:
    """A calibrated camera (see the module docstring for every convention).

    Parameters
    ----------
    name : str
        Identifier, unique within a rig.
    K : (3, 3) array_like of float
        Intrinsic matrix ``[[fx, s, cx], [0, fy, cy], [0, 0, 1]]`` in pixels; fx, fy > 0.
    dist : array_like of float, optional
        k1 k2 p1 p2 [k3] (4 or 5 values; None means no distortion); stored as (5,) float64.
    R : (3, 3) array_like of float
        World-to-camera rotation, orthonormal with det +1 (within ``ROTATION_TOLERANCE``).
    t : (3,) array_like of float
        World-to-camera translation, metres.
    size : (int, int)
        Image (width, height) in pixels.

    Raises
    ------
    ValueError
        If a value has the wrong shape, is not finite, or violates the constraints above.
    """

    name: str
    K: np.ndarray
    dist: np.ndarray
    R: np.ndarray
    t: np.ndarray
    size: tuple

    def __post_init__(self):
        self.name = check_camera_name(self.name)
        try:
            self._validate()
        except ValueError as exc:
            raise ValueError(f"camera {self.name!r}: {exc}") from None

    def _validate(self):
        self.K = K = _array(self.K, (3, 3), "K")
        self.dist = _distortion(self.dist)
        self.R = R = _array(self.R, (3, 3), "R")
        self.t = _array(self.t, (3,), "t")
        self.size = _size(self.size)
        if K[0, 0] <= 0 or K[1, 1] <= 0:
            raise ValueError(f"focal lengths fx, fy must be positive, found {K[0, 0]}, {K[1, 1]}")
        if np.abs(K[2] - [0, 0, 1]).max() > 1e-9 or abs(K[1, 0]) > 1e-9:
            raise ValueError(f"K must be [[fx, s, cx], [0, fy, cy], [0, 0, 1]], found {K.tolist()}")
        ortho = np.abs(R.T @ R - np.eye(3)).max()
        det = np.linalg.det(R)
        if ortho > ROTATION_TOLERANCE or abs(det - 1) > ROTATION_TOLERANCE:
            raise ValueError(
                f"R must be a rotation (orthonormal, det +1 within {ROTATION_TOLERANCE}), "
                f"found max|R^T R - I| = {ortho:.3g}, det = {det:.9g}"
            )

    # --- geometry -------------------------------------------------------------------------

    @property
    def width(self):
        """Image width, pixels (int)."""
        return self.size[0]

    @property
    def height(self):
        """Image height, pixels (int)."""
        return self.size[1]

    @property
    def center(self):
        """(3,) float64: the camera centre in world coordinates, metres (``-R^T t``)."""
        return -self.R.T @ self.t

    @property
    def viewing_direction(self):
        """(3,) float64 unit vector: the optical axis (+z of the camera) in world coordinates."""
        return self.R[2].copy()

    @property
    def up_direction(self):
        """(3,) float64 unit vector: the world direction of image-up (-y of the camera)."""
        return -self.R[1]

    @property
    def rotation_vector(self):
        """(3,) float64: ``R`` as a Rodrigues vector (axis times angle in radians), as cv2 uses."""
        return Rotation.from_matrix(self.R).as_rotvec()

    def projection_matrix(self):
        """(3, 4) float64: ``K [R | t]``, world (metres) to homogeneous pixels, no distortion."""
        return self.K @ np.hstack([self.R, self.t[:, None]])

    def world_to_camera(self, points):
        """Transform world points into the OpenCV camera frame.

        Parameters
        ----------
        points : (..., 3) array_like of float
            World coordinates, metres.

        Returns
        -------
        (..., 3) float64
            Camera coordinates ``R X + t``, metres (z is the depth along the optical axis).
        """
        points = np.asarray(points, dtype=np.float64)
        if points.shape[-1:] != (3,):
            raise ValueError(f"points must have shape (..., 3), found {points.shape}")
        return points @ self.R.T + self.t

    def _normalised(self, points):
        cam = self.world_to_camera(points)
        z = cam[..., 2]
        inv_z = np.divide(1.0, z, out=np.ones_like(z), where=z != 0)  # cv2 uses 1 when z == 0
        return cam[..., 0] * inv_z, cam[..., 1] * inv_z

    def _to_pixels(self, x, y):
        K = self.K
        return np.stack([K[0, 0] * x + K[0, 1] * y + K[0, 2], K[1, 1] * y + K[1, 2]], axis=-1)

    def project(self, points):
        """Project world points to distorted pixels, the ``cv2.projectPoints`` model in numpy.

        Parameters
        ----------
        points : (..., 3) array_like of float
            World coordinates, metres. Points behind the camera (z <= 0) are projected through
            the same formula (as cv2 does) and give meaningless pixels; check the depth.

        Returns
        -------
        (..., 2) float64
            Pixel coordinates (u, v), OpenCV convention (origin top-left, centres at integers).
        """
        x, y = self._normalised(points)
        k1, k2, p1, p2, k3 = self.dist
        r2 = x * x + y * y
        radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3))
        xd = x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x)
        yd = y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y
        return self._to_pixels(xd, yd)

    def project_pinhole(self, points):
        """Like :meth:`project` but ignoring lens distortion: ``K (X/Z, Y/Z, 1)``.

        Parameters
        ----------
        points : (..., 3) array_like of float
            World coordinates, metres.

        Returns
        -------
        (..., 2) float64
            Pixel coordinates (u, v), OpenCV convention.
        """
        return self._to_pixels(*self._normalised(points))

    # --- derived cameras ------------------------------------------------------------------

    def resized(self, size):
        """The camera for the same image resampled to ``size`` (width, height) pixels.

        The scales are per axis, ``sx = new_w / w`` and ``sy = new_h / h``, about the image
        corner so that pixel centres stay at integer coordinates: ``fx *= sx``, ``s *= sx``,
        ``cx = (cx + 0.5) sx - 0.5`` and likewise for y. A pixel (u, v) becomes
        ``((u + 0.5) sx - 0.5, (v + 0.5) sy - 0.5)``. Distortion (in normalised coordinates) and
        pose are unchanged.
        """
        new_w, new_h = _size(size)
        sx, sy = new_w / self.width, new_h / self.height
        K = self.K.copy()
        K[0, :2] *= sx
        K[1, 1] *= sy
        K[0, 2] = (K[0, 2] + 0.5) * sx - 0.5
        K[1, 2] = (K[1, 2] + 0.5) * sy - 0.5
        return Camera(self.name, K, self.dist, self.R, self.t, (new_w, new_h))

    def scaled(self, factor):
        """The camera for the image resized by ``factor`` (0.5 = half resolution).

        The new size is ``(round(w * factor), round(h * factor))`` and the exact per-axis scales
        ``new_w / w``, ``new_h / h`` are applied as in :meth:`resized`.

        Parameters
        ----------
        factor : float
            Positive scale; the scaled size must be at least 1 x 1 pixel.
        """
        factor = float(factor)
        if not (np.isfinite(factor) and factor > 0):
            raise ValueError(f"scale factor must be a positive number, found {factor}")
        new = (round(self.width * factor), round(self.height * factor))
        if min(new) < 1:
            raise ValueError(f"scale factor {factor} shrinks the {self.size} image to {new} pixels")
        return self.resized(new)

    def undistorted(self):
        """The same camera with zero distortion (for images already undistorted with K)."""
        return Camera(self.name, self.K, np.zeros(5), self.R, self.t, self.size)

    # --- OpenGL ---------------------------------------------------------------------------

    def view_matrix_gl(self):
        """(4, 4) float64: world (metres) to OpenGL eye coordinates, ``diag(1,-1,-1,1) [R t; 0 1]``.

        Column-vector convention; upload the transpose (or ``.T.copy()`` as column-major bytes)
        to GL.
        """
        Rt = np.eye(4)
        Rt[:3, :3] = self.R
        Rt[:3, 3] = self.t
        return _GL_FROM_CV @ Rt

    def projection_matrix_gl(self, near=DEFAULT_Z_NEAR, far=DEFAULT_Z_FAR):
        """(4, 4) float64: GL eye coordinates to clip space, built from ``K`` (skew included).

        With ``clip = P @ V @ X`` and ``ndc = clip[:3] / clip[3]``, the pixel
        ``u = (ndc_x + 1) W/2 - 0.5``, ``v = (1 - ndc_y) H/2 - 0.5`` equals
        :meth:`project_pinhole`; ``ndc_z`` runs from -1 at depth ``near`` to +1 at ``far``.

        Parameters
        ----------
        near, far : float
            Clipping distances along the optical axis, metres, ``0 < near < far``.
        """
        near, far = float(near), float(far)
        if not (np.isfinite(far) and 0 < near < far):
            raise ValueError(f"clipping planes need 0 < near < far, found near={near}, far={far}")
        (fx, s, cx), (_, fy, cy) = self.K[0], self.K[1]
        W, H = self.size
        P = np.zeros((4, 4))
        P[0, 0] = 2 * fx / W
        P[0, 1] = -2 * s / W
        P[0, 2] = 1 - 2 * (cx + 0.5) / W
        P[1, 1] = 2 * fy / H
        P[1, 2] = 2 * (cy + 0.5) / H - 1
        P[2, 2] = -(far + near) / (far - near)
        P[2, 3] = -2 * far * near / (far - near)
        P[3, 2] = -1
        return P


def look_at(eye, target, up=(0.0, 0.0, 1.0)):
    """World-to-camera pose of a camera at ``eye`` looking at ``target``, image-up towards ``up``.

    Parameters
    ----------
    eye, target : (3,) array_like of float
        Camera centre and the point on its optical axis, world coordinates, metres.
    up : (3,) array_like of float, optional
        World direction that should appear up in the image (default +z); must not be parallel
        to the viewing direction.

    Returns
    -------
    R : (3, 3) float64
        World-to-camera rotation (rows: camera x right, y down, z forward, in world coordinates).
    t : (3,) float64
        World-to-camera translation ``-R @ eye``, metres.
    """
    eye = _array(eye, (3,), "eye")
    target = _array(target, (3,), "target")
    up = _array(up, (3,), "up")
    forward = target - eye
    if np.linalg.norm(forward) < 1e-12:
        raise ValueError(f"eye and target coincide at {eye.tolist()}")
    z = forward / np.linalg.norm(forward)
    x = np.cross(z, up)
    if np.linalg.norm(x) < 1e-9 * max(np.linalg.norm(up), 1e-300):
        raise ValueError(f"up {up.tolist()} is parallel to the viewing direction {z.tolist()}")
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    R = np.stack([x, y, z])
    return R, -R @ eye


def decompose_projection(P):
    """Split a projection matrix ``P ~ K [R | t]`` into intrinsics and pose (RQ decomposition).

    Parameters
    ----------
    P : (3, 4) array_like of float
        World-to-pixel projection, defined up to a non-zero scale (of either sign).

    Returns
    -------
    K : (3, 3) float64
        Upper-triangular intrinsics with positive diagonal and ``K[2, 2] = 1``, pixels.
    R : (3, 3) float64
        World-to-camera rotation, det +1.
    t : (3,) float64
        World-to-camera translation, in the units of the world points.
    """
    P = _array(P, (3, 4), "P")
    M = P[:, :3]
    if abs(np.linalg.det(M)) < 1e-12 * np.abs(M).max() ** 3:
        raise ValueError(f"P's left 3x3 block is singular, found P = {P.tolist()}")
    if np.linalg.det(M) < 0:  # P is defined up to scale: choose the sign giving det R = +1
        P = -P
        M = -M
    upper, Q = rq(M)
    D = np.diag(np.sign(np.diag(upper)))  # make K's diagonal positive; D @ D = I
    K = upper @ D
    R = D @ Q
    t = np.linalg.solve(K, P[:, 3])
    return K / K[2, 2], R, t
