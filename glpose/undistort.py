"""Lens undistortion of observed images and masks into a pinhole camera with the same K.

glpose renders pinhole cameras, so a camera with distortion coefficients is replaced for fitting
by :meth:`glpose.camera.Camera.undistorted` -- the **same** ``K``, pose and image size, zero
distortion -- and every image or mask it observes is resampled into that camera. The output
pixel ``(u, v)`` takes the input at the distorted projection of its ray::

    (x, y, 1) = K^-1 (u, v, 1)          # normalised pinhole coordinates
    (x'', y'') = distort(x, y)           # k1 k2 p1 p2 k3, as cv2.projectPoints
    source = K (x'', y'', 1)             # the pixel of the observed (distorted) image

i.e. ``cv2.initUndistortRectifyMap(K, dist, R=I, newCameraMatrix=K)``; ``K`` is kept rather than
``cv2.getOptimalNewCameraMatrix`` so that pixel coordinates, focal length and principal point
mean the same thing before and after. With barrel distortion (k1 < 0) the undistorted image
shows a little less than the original at its edges; where the output samples outside the
observed image (pincushion lenses, or rays beyond the monotonic range of the distortion
polynomial) :attr:`Undistorter.valid` is False, images are black and masks are False there.

Pixels follow OpenCV's convention: origin top-left, pixel centres at integer coordinates.
"""

import cv2
import numpy as np

from .camera import Camera

# cv2.undistortPoints' default 5 iterations leave ~0.05 px near the edges of a k1 = -0.3 lens
_POINT_CRITERIA = (cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 100, 1e-10)


def _numpy_maps(camera):
    """Remap maps for a K with skew (cv2's map builder ignores ``K[0, 1]``; Camera applies it)."""
    w, h = camera.size
    u, v = np.meshgrid(np.arange(w, dtype=np.float64), np.arange(h, dtype=np.float64))
    ray = np.stack([u, v, np.ones_like(u)], axis=-1) @ np.linalg.inv(camera.K).T  # h x w x 3
    x, y = ray[..., 0], ray[..., 1]
    k1, k2, p1, p2, k3 = camera.dist
    r2 = x * x + y * y
    radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3))
    xd = x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x)
    yd = y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y
    K = camera.K
    return ((K[0, 0] * xd + K[0, 1] * yd + K[0, 2]).astype(np.float32),
            (K[1, 1] * yd + K[1, 2]).astype(np.float32))


def _monotonic_radius2(dist):
    """Largest r^2 up to which r (1 + k1 r^2 + k2 r^4 + k3 r^6) still increases (inf if always)."""
    k1, k2, k3 = dist[0], dist[1], dist[4]
    # d/dr [r + k1 r^3 + k2 r^5 + k3 r^7] = 1 + 3 k1 s + 5 k2 s^2 + 7 k3 s^3 with s = r^2
    roots = np.roots([7 * k3, 5 * k2, 3 * k1, 1.0]) if np.any([k1, k2, k3]) else []
    positive = [r.real for r in np.atleast_1d(roots) if abs(r.imag) < 1e-12 and r.real > 0]
    return min(positive) if positive else np.inf


class Undistorter:
    """Resample a distorted camera's images and masks into its pinhole twin (module docstring).

    The remap maps are computed once, here.

    Parameters
    ----------
    camera : glpose.camera.Camera
        The calibrated camera with its distortion; images passed in must be ``camera.size``.

    Attributes
    ----------
    camera : glpose.camera.Camera
        The pinhole camera the outputs belong to: same K, pose and size, zero distortion.
    source : glpose.camera.Camera
        The distorted camera given.
    map_x, map_y : (h, w) float32
        For each output pixel, the (u, v) it samples in the observed image, pixels.
    valid : (h, w) bool
        Output pixels whose sample lies inside the observed image and inside the monotonic range
        of the radial distortion.
    identity : bool
        True when the camera has no distortion (images and masks are copied, not resampled).
    """

    def __init__(self, camera):
        if not isinstance(camera, Camera):
            raise TypeError(f"Undistorter needs a glpose Camera, found {type(camera).__name__}")
        self.source = camera
        self.camera = camera.undistorted()
        w, h = camera.size
        if camera.K[0, 1] == 0:
            self.map_x, self.map_y = cv2.initUndistortRectifyMap(
                camera.K, camera.dist, None, camera.K, (w, h), cv2.CV_32FC1)
        else:
            self.map_x, self.map_y = _numpy_maps(camera)
        u, v = np.meshgrid(np.arange(w, dtype=np.float64), np.arange(h, dtype=np.float64))
        ray = np.linalg.solve(camera.K, np.stack([u.ravel(), v.ravel(), np.ones(w * h)]))
        r2 = (ray[0] ** 2 + ray[1] ** 2).reshape(h, w)
        inside = (self.map_x >= -0.5) & (self.map_x <= w - 0.5)
        inside &= (self.map_y >= -0.5) & (self.map_y <= h - 0.5)
        self.valid = inside & (r2 < _monotonic_radius2(camera.dist))
        self.identity = not np.any(camera.dist)

    def _check(self, array, what):
        array = np.asarray(array)
        h, w = self.camera.height, self.camera.width
        if array.ndim not in (2, 3) or array.shape[:2] != (h, w):
            raise ValueError(f"camera {self.camera.name!r}: {what} has shape {array.shape}, "
                             f"expected ({h}, {w}) or ({h}, {w}, channels)")
        return array

    def image(self, image):
        """Undistort an image by bilinear interpolation.

        Parameters
        ----------
        image : (h, w) or (h, w, c) array
            Observed image, any dtype cv2.remap takes (uint8, uint16, float32).

        Returns
        -------
        array of the same shape and dtype
            Zero where :attr:`valid` is False.
        """
        image = self._check(image, "image")
        if self.identity:
            return image.copy()
        out = cv2.remap(image, self.map_x, self.map_y, cv2.INTER_LINEAR,
                        borderMode=cv2.BORDER_CONSTANT, borderValue=0)
        out[~self.valid] = 0
        return out

    def mask(self, mask):
        """Undistort a binary mask by nearest-neighbour sampling.

        Parameters
        ----------
        mask : (h, w) array_like
            Non-zero is foreground.

        Returns
        -------
        (h, w) bool
            False where :attr:`valid` is False.
        """
        mask = self._check(mask, "mask")
        binary = (mask != 0).astype(np.uint8)
        if self.identity:
            return binary.astype(bool)
        out = cv2.remap(binary, self.map_x, self.map_y, cv2.INTER_NEAREST,
                        borderMode=cv2.BORDER_CONSTANT, borderValue=0)
        return out.astype(bool) & self.valid

    def points(self, uv):
        """Pixel coordinates of the observed image mapped into the pinhole image.

        Parameters
        ----------
        uv : (..., 2) array_like of float
            Distorted pixels, OpenCV convention.

        Returns
        -------
        (..., 2) float64
            The pinhole pixels of the same rays (``cv2.undistortPoints`` with ``P = K``,
            iterated to 1e-10; cv2 ignores a skew of K, so it is assumed zero here).
        """
        uv = np.asarray(uv, dtype=np.float64)
        flat = uv.reshape(-1, 1, 2)
        out = cv2.undistortPoints(flat, self.source.K, self.source.dist, R=None, P=self.source.K,
                                  criteria=_POINT_CRITERIA)
        return out.reshape(uv.shape)


def undistorters(rig):
    """``{camera name: Undistorter}`` for every camera of a rig."""
    return {camera.name: Undistorter(camera) for camera in rig}
