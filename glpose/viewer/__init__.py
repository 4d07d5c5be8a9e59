"""A self-contained, offline 3-D viewer of the tracked motion: one ``viewer.html``.

The page embeds the motion ``.glb`` (:func:`glpose.gltf.write_motion_glb`) as base64, the
capture cameras and each frame's fit quality as JSON, and the viewer script, so it opens from
``file://`` in any browser with no network and no server. It shows the animated body, the
cameras as frusta with their names, a floor grid, play/pause, a frame slider, the current
time and frame, and the frame's quality; ``#frame=N`` (or ``?frame=N``) in the URL opens it
paused at frame ``N`` (0-based).

The script is ``viewer.bundle.js`` in this package: ``tools/viewer/src/viewer.js`` bundled
with three.js (GLTFLoader, OrbitControls) and minified by esbuild (``tools/viewer/build.sh``;
versions pinned in ``tools/viewer/package-lock.json``), committed so that a pip install needs
no npm. three.js is MIT-licensed: ``THREE_LICENSE`` ships beside the bundle and its text is
copied into every page's header comment.

Camera input
------------
``cameras`` is a list of dicts, all in the **glTF frame** of the ``.glb`` (y-up, metres):

``name`` : str
    Shown beside the frustum.
``centre`` : (3,) float
    Camera centre, metres.
``rotation`` : (3, 3) float
    Camera-to-world rotation: its columns are the camera's OpenCV axes (x right, y down,
    z forward along the optical axis) in the glTF frame.
``K`` : (3, 3) float
    Intrinsics ``[[fx, s, cx], [0, fy, cy], [0, 0, 1]]``, pixels (OpenCV pixel centres).
``width``, ``height`` : int
    Image size, pixels.

:func:`viewer_cameras` makes them from :class:`glpose.camera.Camera` objects and the
``to_gltf`` rotation the ``.glb`` was written with.
"""

import base64
import html
import math
import os
import re
from pathlib import Path

import numpy as np

from ..errors import InputError
from ..fileio import json_text, write_text_atomic
from ..gltf import read_glb_json

_HERE = Path(__file__).resolve().parent
TEMPLATE = _HERE / "viewer.html"
BUNDLE = _HERE / "viewer.bundle.js"
LICENSE = _HERE / "THREE_LICENSE"
DEFAULT_FRUSTUM_DEPTH = 0.3  # metres from a camera's centre to its drawn image rectangle
_ROTATION_TOLERANCE = 1e-6  # max |R^T R - I| and |det R - 1| accepted as a rotation
_PLACEHOLDER = re.compile(r"\{\{(TITLE|THREE_VERSION|LICENSE|DATA|GLB|BUNDLE)\}\}")


def viewer_cameras(cameras, to_gltf):
    """Camera dicts for :func:`write_viewer` (module docstring) from glpose cameras.

    Parameters
    ----------
    cameras : iterable of glpose.camera.Camera
        World-to-camera ``R``, ``t`` in the glpose world frame (e.g. a :class:`Rig`).
    to_gltf : (3, 3) array_like
        The rotation from the world frame into the glTF frame that the ``.glb`` used
        (:func:`glpose.gltf.gltf_rotation` of the world up by default).

    Returns
    -------
    list of dict
        ``centre = to_gltf @ C``, ``rotation = to_gltf @ R.T``, ``K``, ``width``, ``height``.
    """
    G = np.asarray(to_gltf, dtype=np.float64)
    return [{"name": cam.name, "centre": (G @ cam.center).tolist(),
             "rotation": (G @ cam.R.T).tolist(), "K": np.asarray(cam.K).tolist(),
             "width": int(cam.width), "height": int(cam.height)} for cam in cameras]


def _numbers(value, shape, what):
    try:
        arr = np.array(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise ValueError(f"{what} must be numbers of shape {shape}, got {value!r}") from None
    if arr.shape != shape or not np.isfinite(arr).all():
        raise ValueError(f"{what} must be finite numbers of shape {shape}, got {value!r}")
    return arr


def _check_camera(cam, i):
    if not isinstance(cam, dict):
        raise TypeError(f"cameras[{i}] must be a dict (see glpose.viewer), got "
                        f"{type(cam).__name__}")
    missing = [k for k in ("name", "centre", "rotation", "K", "width", "height") if k not in cam]
    if missing:
        raise ValueError(f"cameras[{i}] lacks {', '.join(missing)} (see glpose.viewer)")
    what = f"camera {cam['name']!r}"
    R = _numbers(cam["rotation"], (3, 3), f"{what}: rotation")
    if (np.abs(R.T @ R - np.eye(3)).max() > _ROTATION_TOLERANCE
            or abs(np.linalg.det(R) - 1) > _ROTATION_TOLERANCE):  # fmt: skip
        raise ValueError(f"{what}: rotation must be a camera-to-world rotation (orthonormal, "
                         "det +1)")
    K = _numbers(cam["K"], (3, 3), f"{what}: K")
    if K[0, 0] <= 0 or K[1, 1] <= 0:
        raise ValueError(f"{what}: K must have positive focal lengths, got {K.tolist()}")
    size = []
    for key in ("width", "height"):
        v = cam[key]
        if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or v <= 0:
            raise ValueError(f"{what}: {key} must be a positive number of pixels, got {v!r}")
        size.append(int(v))
    return {"name": str(cam["name"]), "centre": _numbers(cam["centre"], (3,),
                                                         f"{what}: centre").tolist(),
            "rotation": R.tolist(), "K": K.tolist(), "width": size[0], "height": size[1]}


def _check_quality(quality, frames):
    if quality is None:
        return None
    quality = list(quality)
    if len(quality) != frames:
        raise ValueError(f"quality must have one entry per frame of the motion ({frames}), "
                         f"got {len(quality)}")
    out = []
    for i, q in enumerate(quality):
        if q is None:
            out.append(None)
            continue
        if not isinstance(q, dict) or "iou" not in q or "poor" not in q:
            raise ValueError(f'quality[{i}] must be None or {{"iou": float, "poor": bool}}, '
                             f"got {q!r}")
        iou = q["iou"]
        if isinstance(iou, bool) or not isinstance(iou, (int, float, np.floating)) \
                or not math.isfinite(iou):  # fmt: skip
            raise ValueError(f"quality[{i}]['iou'] must be a finite number, got {iou!r}")
        out.append({"iou": float(iou), "poor": bool(q["poor"]),
                    "doubtful": bool(q.get("doubtful", False))})
    return out


def _motion_frames(gltf, where):
    """Key frame count of the first animation of a glTF document (its first sampler's input)."""
    try:
        sampler = gltf["animations"][0]["samplers"][0]
        return int(gltf["accessors"][sampler["input"]]["count"])
    except (KeyError, IndexError, TypeError, ValueError):
        raise InputError("the glTF has no animation to show (write it with "
                         "glpose.gltf.write_motion_glb)", where) from None


def _script_json(data):
    """Strict JSON safe inside a ``<script>`` element: every ``<`` escaped as ``\\u003c``."""
    return json_text(data).replace("<", "\\u003c")


def viewer_html(glb, cameras=(), quality=None, title="glpose motion",
                frustum_depth=DEFAULT_FRUSTUM_DEPTH, source=None):  # fmt: skip
    """The viewer page as text (see :func:`write_viewer`; ``glb`` is the file's bytes)."""
    where = source if source is not None else "the motion .glb"
    gltf = read_glb_json(glb, where)
    frames = _motion_frames(gltf, where)
    depth = float(frustum_depth)
    if not math.isfinite(depth) or depth <= 0:
        raise ValueError(f"frustum_depth must be a positive number of metres, got {depth}")
    data = {"cameras": [_check_camera(c, i) for i, c in enumerate(cameras or ())],
            "quality": _check_quality(quality, frames), "frustum_depth": depth}
    bundle = BUNDLE.read_text(encoding="utf-8")
    licence = LICENSE.read_text(encoding="utf-8").strip()
    if re.search(r"</script", bundle, re.IGNORECASE) or "-->" in licence:
        raise RuntimeError(f"{BUNDLE} or {LICENSE} cannot be inlined; rebuild them with "
                           "tools/viewer/build.sh")
    version = re.search(r"three\.js (\S+) \(MIT", bundle[:300])
    values = {
        "TITLE": html.escape(str(title)).replace("--", "&#45;&#45;"),
        "THREE_VERSION": version.group(1) if version else "",
        "LICENSE": licence,
        "DATA": _script_json(data),
        "GLB": base64.b64encode(glb).decode("ascii"),
        "BUNDLE": bundle,
    }
    template = TEMPLATE.read_text(encoding="utf-8")
    return _PLACEHOLDER.sub(lambda m: values[m.group(1)], template)  # one pass: no re-scan


def write_viewer(path, glb_path_or_bytes, cameras=(), quality=None, title="glpose motion",
                 frustum_depth=DEFAULT_FRUSTUM_DEPTH, overwrite=False):  # fmt: skip
    """Write the self-contained offline viewer page (module docstring).

    Parameters
    ----------
    path : str or os.PathLike
        Output ``.html`` file; written atomically.
    glb_path_or_bytes : str, os.PathLike or bytes
        The motion ``.glb`` (:func:`glpose.gltf.write_motion_glb`), a file or its bytes.
    cameras : list of dict
        Capture cameras in the glTF frame (module docstring; :func:`viewer_cameras`).
    quality : list of (dict or None), optional
        One entry per animation key frame: ``{"iou": float, "poor": bool}`` and optionally
        ``"doubtful": bool`` (:func:`glpose.fitness.quality_report`), or None where the frame
        has no figure; None shows no quality at all.
    title : str
        Shown at the top left and as the page title.
    frustum_depth : float
        Distance from a camera centre to its drawn image rectangle, metres.
    overwrite : bool
        Replace an existing file; otherwise :class:`FileExistsError`.

    Returns
    -------
    path : str

    Raises
    ------
    InputError
        If the ``.glb`` is missing, not binary glTF, or has no animation.
    ValueError
        If a camera or quality entry is malformed, or quality's length is not the frame count.
    """
    source = None
    if isinstance(glb_path_or_bytes, (bytes, bytearray, memoryview)):
        glb = bytes(glb_path_or_bytes)
    else:
        source = os.fspath(glb_path_or_bytes)
        try:
            glb = Path(source).read_bytes()
        except FileNotFoundError:
            raise InputError("file not found (expected the motion .glb)", source) from None
        except IsADirectoryError:
            raise InputError("is a folder, expected the motion .glb", source) from None
    page = viewer_html(glb, cameras, quality, title, frustum_depth, source)
    return write_text_atomic(path, page, overwrite)

