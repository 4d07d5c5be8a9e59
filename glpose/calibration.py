"""Camera rigs (an ordered, named set of :class:`~glpose.camera.Camera`) and their file formats.

Formats read by :func:`load_rig` (auto-detected from the path):

- **TOML**, the layout shared by anipose, Pose2Sim and FreeMoCap: one table per camera
  (``[cam_0]`` ...) with ``name``, ``size = [w, h]``, ``matrix`` (3x3), ``distortions``,
  ``rotation`` (Rodrigues vector or 3x3 matrix, world->camera) and ``translation``. An optional
  ``[metadata]`` table may hold ``glpose_units`` and ``up = [x, y, z]``; FreeMoCap's
  ``[metadata.board] square_length_mm`` means millimetres. Caliscope's ``camera_array.toml``
  has the same keys in ``[cameras.<cam_id>]`` tables (cameras named ``cam_<cam_id>``; those
  with ``ignore = true`` are left out). glpose writes this format (:func:`save_toml`, with
  tomli-w) with translations in metres.
- **OpenCV FileStorage** (XML/YAML), one file per camera with ``CameraMatrix``,
  ``DistortionCoeffs``, ``Rotation`` (Rodrigues 3x1 or 3x3) and ``Translation``: either
  ``DIR/<cam>/config.xml`` (the Utrecht layout; name = folder) or ``DIR/<cam>.xml|yml|yaml``.
- **EasyMocap** ``intri.yml`` + ``extri.yml``.
- **Svoboda MultiCamSelfCal** ``camera<N>.Pmat.cal`` (3x4 world->pixel matrices, taken as
  0-based pixels as they are, no shift) with optional ``Res.dat`` image sizes; no distortion.

Every loader takes ``units``, the length unit of the file's translations (one of
:data:`UNITS`), and returns translations in metres. Malformed input raises
:class:`~glpose.errors.InputError` naming the file and camera.
"""

import logging
import re
import tomllib
from pathlib import Path

import cv2
import numpy as np
import tomli_w
from scipy.spatial.transform import Rotation

from .camera import Camera, decompose_projection
from .errors import InputError
from .fileio import write_text_atomic

UNITS = {"m": 1.0, "metres": 1.0, "meters": 1.0, "cm": 0.01, "mm": 0.001}  # metres per unit
_VIDEO_SUFFIXES = (".avi", ".mp4", ".mov", ".mkv", ".mpg", ".mpeg", ".webm")
_IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff")
_OPENCV_SUFFIXES = (".xml", ".yml", ".yaml")
_PMAT = re.compile(r"^camera(\d+)\.Pmat\.cal$", re.IGNORECASE)
_FORMATS = (
    "TOML (*.toml), OpenCV FileStorage (DIR/<cam>/config.xml or DIR/*.xml|yml|yaml), "
    "EasyMocap (intri.yml + extri.yml), Svoboda MultiCamSelfCal (camera<N>.Pmat.cal)"
)


class Rig:
    """An ordered set of uniquely named cameras sharing one world frame (metres).

    Parameters
    ----------
    cameras : iterable of Camera
        At least one; names must be unique.
    up : (3,) array_like of float, optional
        World up direction (normalised here), or None when unknown.
    source : str, optional
        Where the rig was read from (for messages).
    ignored : iterable of str, optional
        Names of the cameras the file lists but marks to leave out (Caliscope's
        ``ignore = true``), for messages; they are not in the rig.
    """

    def __init__(self, cameras, up=None, source="", ignored=()):
        self.cameras = list(cameras)
        if not self.cameras:
            raise ValueError("a rig needs at least one camera, found none")
        for cam in self.cameras:
            if not isinstance(cam, Camera):
                raise TypeError(f"a rig holds Camera objects, found {type(cam).__name__}")
        names = self.names
        dupes = sorted({n for n in names if names.count(n) > 1})
        if dupes:
            raise ValueError(f"camera names must be unique, found duplicates {dupes}")
        if up is not None:
            up = np.array(up, dtype=np.float64).ravel()
            if up.shape != (3,) or not np.all(np.isfinite(up)) or np.linalg.norm(up) == 0:
                raise ValueError(f"up must be a non-zero finite 3-vector, found {up.tolist()}")
            up = up / np.linalg.norm(up)
        self.up = up
        self.source = str(source)
        self.ignored = [str(name) for name in ignored]

    @property
    def names(self):
        """list of str: camera names in rig order."""
        return [cam.name for cam in self.cameras]

    def __len__(self):
        return len(self.cameras)

    def __iter__(self):
        return iter(self.cameras)

    def __getitem__(self, key):
        """A camera by name (str) or position (int)."""
        if isinstance(key, str):
            for cam in self.cameras:
                if cam.name == key:
                    return cam
            raise KeyError(f"no camera named {key!r}; the rig has {self.names}")
        return self.cameras[key]

    def scaled(self, factor):
        """The rig with every camera :meth:`~glpose.camera.Camera.scaled` by ``factor``."""
        return Rig([cam.scaled(factor) for cam in self.cameras], self.up, self.source,
                   self.ignored)

    def __repr__(self):
        return f"Rig({self.names}, source={self.source!r})"


def metres_per_unit(units, path=None):
    """The length of one ``units`` in metres; InputError listing :data:`UNITS` when unknown."""
    key = str(units).strip().lower()
    if key not in UNITS:
        raise InputError(f"unknown units {units!r}; valid units are {', '.join(UNITS)}", path)
    return UNITS[key]


def _natural_key(text):
    return [int(part) if part.isdigit() else part.lower() for part in re.split(r"(\d+)", text)]


def _numbers(value, shape, what, path, camera):
    """``value`` as a finite float64 array of ``shape`` (None = any 1-D length), or InputError."""
    where = f"camera {camera!r}: " if camera is not None else ""
    if value is None:
        raise InputError(f"{where}{what} is missing", path)
    try:
        arr = np.array(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise InputError(f"{where}{what} must be numbers, found {value!r}", path) from None
    if shape is None:
        arr = arr.ravel()
    elif arr.shape != shape and len(shape) == 1 and arr.size == shape[0] and arr.ndim == 2:
        arr = arr.reshape(shape)  # OpenCV's column/row vectors
    if shape is not None and arr.shape != shape:
        expected = "x".join(map(str, shape))
        raise InputError(f"{where}{what} must be {expected}, found shape {arr.shape}", path)
    if not np.all(np.isfinite(arr)):
        raise InputError(f"{where}{what} has non-finite numbers: {arr.tolist()}", path)
    return arr


def _rotation(value, path, camera):
    """World->camera rotation from a Rodrigues 3-vector or a 3x3 matrix."""
    arr = _numbers(value, None, "rotation", path, camera)
    if arr.size == 3:
        return Rotation.from_rotvec(arr).as_matrix()
    if arr.size == 9:
        return arr.reshape(3, 3)
    raise InputError(
        f"camera {camera!r}: rotation must be a Rodrigues 3-vector or a 3x3 matrix, found "
        f"{arr.size} numbers",
        path,
    )


def _camera(path, name, K, dist, R, t, size, scale):
    try:
        return Camera(name, K, dist, R, np.asarray(t) * scale, size)
    except ValueError as exc:
        raise InputError(str(exc), path) from None


def _rig(cameras, up, source, ignored=()):
    try:
        return Rig(cameras, up, str(source), ignored)
    except ValueError as exc:
        raise InputError(str(exc), source) from None


# --- TOML -----------------------------------------------------------------------------------

_TOML_KEYS = ("size", "matrix", "distortions", "rotation", "translation")
_TOML_HEADER = (
    "# glpose camera rig, OpenCV conventions: rotation = world->camera Rodrigues vector\n"
    "# (radians), translation = world->camera (metres), size = [width, height] (pixels).\n"
    "\n"
)


def _toml_tables(data):
    """(where, name, table) for every camera table of a parsed TOML rig, in file order.

    Top-level ``[cam_N]`` tables (anipose, Pose2Sim, FreeMoCap, glpose; any table with a
    ``matrix``) are named by their ``name`` key, else the table key. Caliscope's
    ``camera_array.toml`` nests them as ``[cameras.<cam_id>]`` without a name: those are
    named ``cam_<cam_id>``, as Caliscope names them in its own anipose export and videos.
    """
    for key, table in data.items():
        if key == "metadata" or not isinstance(table, dict):
            continue
        nested = key == "cameras" and "matrix" not in table
        if nested and all(isinstance(t, dict) for t in table.values()):  # none: no cameras
            for cam_id, sub in table.items():
                yield f"cameras.{cam_id}", str(sub.get("name", f"cam_{cam_id}")), sub
        elif "matrix" in table or key.lower().startswith("cam"):
            yield key, str(table.get("name", key)), table
        # else: another tool's settings table, e.g. Caliscope's [charuco]


def _flag(table, key, where, path):
    """The boolean ``key`` of a camera table (False when absent), or InputError."""
    value = table.get(key, False)
    if not isinstance(value, bool):
        raise InputError(f"camera table [{where}]: {key} must be true or false, found {value!r}",
                         path)
    return value


def _toml_units(meta, units, path):
    """The unit of a TOML rig's translations: ``units`` if given, else what the file says.

    The file says it with glpose's ``[metadata] glpose_units``, or with FreeMoCap's
    ``[metadata.board] square_length_mm`` (FreeMoCap scales its world by the charuco square
    in millimetres, so its translations are millimetres); otherwise metres.
    """
    if units is not None:
        return units
    if "glpose_units" in meta:
        return meta["glpose_units"]
    board = meta.get("board")
    if isinstance(board, dict) and "square_length_mm" in board:
        logging.getLogger("glpose").info(
            "%s: [metadata.board] square_length_mm: reading the translations as millimetres",
            path)
        return "mm"
    return "m"


def load_toml(path, units=None):
    """Read a TOML rig (anipose / Pose2Sim / Caliscope / FreeMoCap / glpose layout).

    Cameras are ``[cam_N]`` tables, or Caliscope's ``[cameras.<cam_id>]`` (named
    ``cam_<cam_id>``); a camera table with ``ignore = true`` (Caliscope) is left out and
    listed in :attr:`Rig.ignored`.

    Parameters
    ----------
    path : str or os.PathLike
    units : str, optional
        Unit of the translations; None means what the file says (``[metadata]
        glpose_units``, or millimetres for FreeMoCap's ``[metadata.board]
        square_length_mm``), else metres.

    Returns
    -------
    Rig
        With ``up`` from ``[metadata] up`` when present.

    Raises
    ------
    InputError
        Naming the file and camera table: invalid TOML, a camera lacking one of
        ``size, matrix, distortions, rotation, translation``, a fisheye camera, bad numbers.
    """
    path = Path(path)
    if not path.is_file():
        raise InputError("rig file not found", path)
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise InputError(f"not valid TOML: {exc}", path) from None
    except RecursionError:
        raise InputError("not valid TOML: nested too deeply", path) from None
    meta = data.get("metadata", {})
    meta = meta if isinstance(meta, dict) else {}
    scale = metres_per_unit(_toml_units(meta, units, path), path)
    cameras, ignored = [], []
    for where, name, table in _toml_tables(data):
        if _flag(table, "ignore", where, path):
            ignored.append(name)
            continue
        missing = [k for k in _TOML_KEYS if k not in table]
        if missing:
            unposed = "rotation" in missing or "translation" in missing
            hint = ("; a camera without a pose was not placed by the extrinsic calibration: "
                    "calibrate it, or set ignore = true to leave it out") if unposed else ""
            raise InputError(
                f"camera table [{where}] ({name!r}) lacks {missing}; expected "
                f"{list(_TOML_KEYS)}{hint}", path
            )
        if _flag(table, "fisheye", where, path):
            raise InputError(f"camera {name!r}: fisheye calibrations are not supported", path)
        cameras.append(
            _camera(
                path,
                name,
                _numbers(table["matrix"], (3, 3), "matrix", path, name),
                _numbers(table["distortions"], None, "distortions", path, name),
                _rotation(table["rotation"], path, name),
                _numbers(table["translation"], (3,), "translation", path, name),
                _numbers(table["size"], (2,), "size", path, name),
                scale,
            )
        )
    if ignored:
        logging.getLogger("glpose").info("%s: left out the cameras marked ignore = true: %s",
                                         path, ", ".join(ignored))
    if not cameras:
        found = f"every camera is marked ignore = true ({', '.join(ignored)})" if ignored else (
            "no camera tables found")
        raise InputError(
            f"{found}; expected one [cam_N] (or Caliscope [cameras.N]) table per camera with "
            f"{', '.join(_TOML_KEYS)}",
            path,
        )
    up = meta.get("up")
    up = None if up is None else _numbers(up, (3,), "[metadata] up", path, None)
    return _rig(cameras, up, path, ignored)


def save_toml(rig, path, overwrite=False):
    """Write ``rig`` as TOML (translations in metres, ``[metadata] glpose_units = "m"``).

    One ``[cam_N]`` table per camera (``name``, ``size``, ``matrix``, ``distortions``,
    ``rotation`` as a Rodrigues vector, ``translation``) and a ``[metadata]`` table, written by
    tomli-w (floats as Python's shortest round-tripping repr, so a reload gives the same
    numbers) after a comment header. The file is written to a temporary file in the same
    folder and moved into place, so a crash never leaves a half-written rig.

    Raises
    ------
    FileExistsError
        If ``path`` exists and ``overwrite`` is False.
    """
    doc = {}
    for i, cam in enumerate(rig):
        doc[f"cam_{i}"] = {
            "name": cam.name,
            "size": [int(cam.width), int(cam.height)],
            "matrix": cam.K.tolist(),
            "distortions": cam.dist.tolist(),
            "rotation": cam.rotation_vector.tolist(),
            "translation": cam.t.tolist(),
        }
    doc["metadata"] = {"glpose_units": "m"}
    if rig.up is not None:
        doc["metadata"]["up"] = np.asarray(rig.up, dtype=np.float64).tolist()
    write_text_atomic(path, _TOML_HEADER + tomli_w.dumps(doc), overwrite)


# --- OpenCV FileStorage ---------------------------------------------------------------------


class _Storage:
    """An OpenCV FileStorage file opened for reading; every OpenCV failure (a garbage or empty
    file, a matrix whose rows x cols disagree with its data, ``nan`` where a matrix belongs)
    becomes an InputError naming the file and the node."""

    def __init__(self, path):
        self.path = Path(path)
        if not self.path.is_file():
            raise InputError("calibration file not found", self.path)
        try:
            self.fs = cv2.FileStorage(str(self.path), cv2.FILE_STORAGE_READ)
            opened = self.fs.isOpened()
        except (cv2.error, SystemError) as exc:
            raise InputError(f"not a readable OpenCV FileStorage file ({_cv_reason(exc)})",
                             self.path) from None
        if not opened:
            raise InputError("could not be opened as an OpenCV FileStorage file", self.path)

    def value(self, *keys):
        """The value of the first present node among ``keys`` (matrix, number, string, list)
        or None."""
        for key in keys:
            try:
                node = self.fs.getNode(key)
                if not node.empty() and not node.isNone():
                    return _node_value(node)
            except (cv2.error, SystemError) as exc:
                raise InputError(f"node {key} is malformed ({_cv_reason(exc)})",
                                 self.path) from None
        return None

    def release(self):
        self.fs.release()


def _cv_reason(exc):
    """The short reason of an OpenCV exception (its ``err`` text, else the message)."""
    cause = exc.__cause__ or exc.__context__
    exc = cause if isinstance(cause, cv2.error) else exc
    text = getattr(exc, "err", None) or str(exc)
    return " ".join(str(text).split())[:200]


def _node_value(node):
    if node.isSeq():
        return [_node_value(node.at(i)) for i in range(node.size())]
    if node.isInt() or node.isReal():
        return node.real()
    if node.isString():
        return node.string()
    return node.mat()  # None for a map that is not an opencv-matrix


def _media_size(path, per_folder):
    """(w, h) of a video/image beside ``path`` (same stem; any in the folder if ``per_folder``)."""
    suffixes = _VIDEO_SUFFIXES + _IMAGE_SUFFIXES
    media = [p for p in path.parent.iterdir() if p.suffix.lower() in suffixes and p.is_file()]
    media.sort(
        key=lambda p: (p.stem != path.stem, p.stem.lower() != "video",
                       p.suffix.lower() not in _VIDEO_SUFFIXES, _natural_key(p.name))
    )  # same stem first, then video.*, other videos, images
    for p in media:
        if p.stem != path.stem and not per_folder:
            break
        if p.suffix.lower() in _VIDEO_SUFFIXES:
            cap = cv2.VideoCapture(str(p))
            w, h = cap.get(cv2.CAP_PROP_FRAME_WIDTH), cap.get(cv2.CAP_PROP_FRAME_HEIGHT)
            cap.release()
        else:
            image = cv2.imread(str(p), cv2.IMREAD_UNCHANGED)
            h, w = image.shape[:2] if image is not None else (0, 0)
        if w > 0 and h > 0:
            return int(w), int(h)
    return None


def _size_for(path, name, found, size, reason):
    """``found`` (from the files) if known, else the caller's ``size``, else InputError."""
    if found is not None:
        return found
    if size is not None:
        return size
    raise InputError(
        f"camera {name!r}: the image size is unknown ({reason}); pass --size W H", path
    )


def _load_opencv_file(path, name, scale, size, per_folder):
    fs = _Storage(path)
    K = fs.value("CameraMatrix", "camera_matrix", "K")
    dist = fs.value("DistortionCoeffs", "distortion_coefficients", "dist", "D")
    rot = fs.value("Rotation", "rotation", "R", "rvec")
    t = fs.value("Translation", "translation", "T", "tvec")
    found = fs.value("ImageSize", "image_size")
    w, h = fs.value("image_width", "ImageWidth"), fs.value("image_height", "ImageHeight")
    fs.release()
    for value, key in ((K, "CameraMatrix"), (dist, "DistortionCoeffs"), (rot, "Rotation"),
                       (t, "Translation")):
        if value is None:
            raise InputError(f"camera {name!r}: node {key} is missing", path)
    if found is None and w is not None and h is not None:
        found = (w, h)
    if found is not None:
        found = _numbers(found, (2,), "ImageSize", path, name)
    found = found if found is not None else _media_size(path, per_folder)
    hint = "no ImageSize or image_width/image_height node, no video or image beside the file"
    return _camera(path, name, _numbers(K, (3, 3), "CameraMatrix", path, name),
                   _numbers(dist, None, "DistortionCoeffs", path, name), _rotation(rot, path, name),
                   _numbers(t, (3,), "Translation", path, name),
                   _size_for(path, name, found, size, hint), scale)


def _opencv_camera_files(folder):
    """[(name, file, per_folder)] for ``folder/<cam>/config.*`` or else ``folder/*.xml|yml``."""
    nested = []
    for sub in (d for d in folder.iterdir() if d.is_dir()):
        configs = [sub / f"config{s}" for s in _OPENCV_SUFFIXES if (sub / f"config{s}").is_file()]
        if configs:
            nested.append((sub.name, configs[0], True))
    if nested:
        return sorted(nested, key=lambda e: _natural_key(e[0]))
    flat = []
    for f in folder.iterdir():
        is_opencv = f.suffix.lower() in _OPENCV_SUFFIXES and f.stem not in ("intri", "extri")
        if is_opencv and f.is_file():
            fs = _Storage(f)
            if fs.value("CameraMatrix", "camera_matrix", "K") is not None:
                flat.append((f.stem, f, False))  # e.g. a checkerboard.xml is not a camera
            fs.release()
    return sorted(flat, key=lambda e: _natural_key(e[0]))


def load_opencv(path, units=None, size=None):
    """Read OpenCV FileStorage camera files: a folder (see module docstring) or one file.

    Parameters
    ----------
    path : str or os.PathLike
    units : str, optional
        Unit of ``Translation``; None means metres.
    size : (int, int), optional
        (width, height) pixels for cameras whose size is neither in the file nor in a
        video/image beside it.
    """
    path = Path(path)
    scale = metres_per_unit("m" if units is None else units, path)
    if path.is_file() and path.stem == "config":  # DIR/<cam>/config.xml: name = folder
        entries = [(path.parent.name, path, True)]
    elif path.is_file():
        entries = [(path.stem, path, False)]
    elif path.is_dir():
        entries = _opencv_camera_files(path)
    else:
        raise InputError("no such file or folder", path)
    if not entries:
        raise InputError("no OpenCV camera files (DIR/<cam>/config.xml or DIR/*.xml|yml)", path)
    cameras = [_load_opencv_file(f, name, scale, size, per) for name, f, per in entries]
    return _rig(cameras, None, path)


# --- EasyMocap ------------------------------------------------------------------------------


def _find_yml(folder, stem):
    for suffix in (".yml", ".yaml"):
        if (folder / f"{stem}{suffix}").is_file():
            return folder / f"{stem}{suffix}"
    return None


def load_easymocap(path, units=None, size=None):
    """Read EasyMocap ``intri.yml`` + ``extri.yml`` (``path``: their folder or either file).

    ``size`` (width, height) is used for cameras without ``W_<cam>``/``H_<cam>`` nodes; ``units``
    (None = metres) is the unit of ``T_<cam>``.
    """
    path = Path(path)
    folder = path if path.is_dir() else path.parent
    intri, extri = _find_yml(folder, "intri"), _find_yml(folder, "extri")
    if intri is None or extri is None:
        raise InputError("EasyMocap calibration needs both intri.yml and extri.yml here", folder)
    scale = metres_per_unit("m" if units is None else units, folder)
    fi, fe = _Storage(intri), _Storage(extri)
    names = fi.value("names")
    if not isinstance(names, list) or not names:
        raise InputError("the 'names' list of cameras is missing or empty", intri)
    if not all(isinstance(n, (str, float)) for n in names):
        raise InputError("the 'names' list must hold camera names (strings or numbers), found "
                         f"{names!r}", intri)
    names = [n if isinstance(n, str) else f"{n:g}" for n in names]
    cameras = []
    for name in names:
        for fs, key, file in ((fi, f"K_{name}", intri), (fi, f"dist_{name}", intri),
                              (fe, f"T_{name}", extri)):
            if fs.value(key) is None:
                raise InputError(f"camera {name!r}: node {key} is missing", file)
        rot = fe.value(f"R_{name}", f"Rot_{name}")
        if rot is None:
            raise InputError(f"camera {name!r}: neither R_{name} nor Rot_{name} is present", extri)
        w, h = fi.value(f"W_{name}"), fi.value(f"H_{name}")
        found = None if w is None or h is None else (w, h)
        cameras.append(_camera(
            intri, name, _numbers(fi.value(f"K_{name}"), (3, 3), f"K_{name}", intri, name),
            _numbers(fi.value(f"dist_{name}"), None, f"dist_{name}", intri, name),
            _rotation(rot, extri, name),
            _numbers(fe.value(f"T_{name}"), (3,), f"T_{name}", extri, name),
            _size_for(intri, name, found, size, f"no W_{name}/H_{name} nodes"), scale))
    fi.release()
    fe.release()
    return _rig(cameras, None, folder)


# --- Svoboda MultiCamSelfCal ----------------------------------------------------------------


def load_svoboda(path, units=None, size=None):
    """Read Svoboda MultiCamSelfCal ``camera<N>.Pmat.cal`` files (a folder, or one file).

    Each P (3x4, world -> pixels) is decomposed into K, R, t by RQ; its pixels are taken as they
    are (0-based, no shift for MATLAB's 1-based origin). Sizes come from ``Res.dat`` (one
    ``width height`` line per camera, in camera-number order) or ``size``. No distortion.
    """
    path = Path(path)
    folder = path if path.is_dir() else path.parent
    scale = metres_per_unit("m" if units is None else units, folder)
    files = sorted((int(m.group(1)), f) for f in folder.iterdir() if (m := _PMAT.match(f.name)))
    if not files:
        raise InputError("no camera<N>.Pmat.cal files", folder)
    sizes = [None] * len(files)
    res = folder / "Res.dat"
    if res.is_file():
        rows = [line.split() for line in _read_text(res).splitlines() if line.strip()]
        if len(rows) != len(files):
            raise InputError(f"has {len(rows)} lines but there are {len(files)} cameras", res)
        sizes = [_numbers(row[:2], (2,), f"line {i + 1}", res, None) for i, row in enumerate(rows)]
    cameras = []
    for (number, f), found in zip(files, sizes):
        if path.is_file() and f != path:
            continue
        name = f"camera{number}"
        P = _numbers(_read_text(f).split(), (12,), "P (3 lines of 4 numbers)", f, name)
        try:
            K, R, t = decompose_projection(P.reshape(3, 4))
        except ValueError as exc:
            raise InputError(f"camera {name!r}: {exc}", f) from None
        hint = "no Res.dat with one 'width height' line per camera"
        found = _size_for(f, name, found, size, hint)
        cameras.append(_camera(f, name, K, None, R, t, found, scale))
    return _rig(cameras, None, path)


def _read_text(path):
    """A small text file's contents, or InputError naming it when it is not text."""
    try:
        return Path(path).read_text(encoding="utf-8")
    except UnicodeDecodeError:
        raise InputError("not a text file (expected numbers in plain text)", path) from None


# --- detection and summaries ----------------------------------------------------------------


def detect_format(path):
    """'toml', 'opencv', 'easymocap' or 'svoboda' for ``path``, or None when none matches."""
    path = Path(path)
    if path.is_file():
        name, suffix = path.name, path.suffix.lower()
        if suffix == ".toml":
            return "toml"
        if _PMAT.match(name):
            return "svoboda"
        if path.stem in ("intri", "extri") and suffix in (".yml", ".yaml"):
            return "easymocap"
        return "opencv" if suffix in _OPENCV_SUFFIXES else None
    if not path.is_dir():
        return None
    if _find_yml(path, "intri") and _find_yml(path, "extri"):
        return "easymocap"
    if any(_PMAT.match(f.name) for f in path.iterdir()):
        return "svoboda"
    return "opencv" if _opencv_camera_files(path) else None


def load_rig(path, units=None, size=None):
    """Load a rig from any supported format (see the module docstring), translations in metres.

    Parameters
    ----------
    path : str or os.PathLike
        A file or folder.
    units : str, optional
        Unit of the file's translations (:data:`UNITS`); None means the TOML file's
        ``glpose_units`` metadata if any, else metres.
    size : (int, int), optional
        Image (width, height) in pixels for formats or cameras that do not record it.

    Raises
    ------
    InputError
        If the path is missing, matches no format, or is malformed.
    """
    path = Path(path)
    if not path.exists():
        raise InputError("no such calibration file or folder", path)
    fmt = detect_format(path)
    if fmt is None:
        raise InputError(f"no camera calibration recognised; tried {_FORMATS}", path)
    if fmt == "toml":
        return load_toml(path, units)
    loader = {"opencv": load_opencv, "easymocap": load_easymocap, "svoboda": load_svoboda}[fmt]
    return loader(path, units, size)


MAX_RIG_SPAN = 100.0  # metres: cameras further apart than this are not a room-sized capture
MAX_MM_SPAN = 100_000.0  # metres: up to this, an oversized rig is most likely millimetres
CM_OR_MM_SPAN = 1_000.0  # metres: below this, read as mm it is 0.1-1 m, as cm 1-10 m


def unit_problem(rig, units=None):
    """A sentence saying the rig's lengths are probably in the wrong unit, or None.

    People are filmed from metres away: when the camera centres lie more than
    :data:`MAX_RIG_SPAN` apart (or a lone camera that far from the origin), the file's
    translations were most likely millimetres read as metres (anipose and FreeMoCap scale
    the world by the charuco square's size, which people give in millimetres). Up to
    :data:`MAX_MM_SPAN` the sentence says so and names ``--units mm`` (and ``--units cm``
    below :data:`CM_OR_MM_SPAN`, where centimetres are as likely); beyond, no unit fits.

    Parameters
    ----------
    rig : Rig
        Translations already converted to metres with ``units``.
    units : str, optional
        The unit the rig was read with (None: the file's own), so as not to suggest it again.
    """
    centres = np.array([cam.center for cam in rig])
    if len(rig) > 1:
        span = np.linalg.norm(centres[:, None] - centres[None], axis=-1).max()
        where = f"the cameras are {span:,.0f} m apart"
    else:
        span = float(np.linalg.norm(centres[0]))
        where = f"the camera is {span:,.0f} m from the world origin"
    if span <= MAX_RIG_SPAN:
        return None
    where += ", too far for a capture volume"
    given = None if units is None else str(units).strip().lower()
    if span <= MAX_MM_SPAN and given != "mm":
        also = " (or --units cm if it is in centimetres)" if span < CM_OR_MM_SPAN else ""
        return f"{where}: the calibration looks like millimetres, pass --units mm{also}"
    read = "metres" if given is None else f"--units {units}"
    return f"{where}: the calibration's lengths are not in {read}; check its unit (--units)"


def load_rig_checked(path, units=None, size=None, strict=True):
    """:func:`load_rig`, then the unit check (:func:`unit_problem`): an error with ``strict``
    (fitting such a rig fails with a misleading message), else a warning logged to the
    ``glpose`` logger, naming the file."""
    rig = load_rig(path, units=units, size=size)
    problem = unit_problem(rig, units)
    if problem and strict:
        raise InputError(problem, path)
    if problem:
        logging.getLogger("glpose").warning("%s: %s", path, problem)
    return rig


DEFAULT_UP = (0.0, 0.0, 1.0)  # world up when neither the user nor the rig file gives one
UP_DISAGREEMENT = 45.0  # degrees: the cameras' mean up this far from +z needs an explicit up


def world_up(up=None, rig=None):
    """World up, the one rule of every command: ``up`` if given, else the rig file's
    ``[metadata] up``, else +z (:data:`DEFAULT_UP`).

    When the rule falls back to +z but the cameras' mean image-up direction
    (:func:`average_up`) is more than :data:`UP_DISAGREEMENT` degrees from it (a y-down
    OpenCV world, the Utrecht recording's -z), fitting with +z would go wrong without a word:
    that is an InputError naming the direction the cameras suggest. The cameras never decide
    silently; within the tolerance +z is used as the rule says.

    Returns
    -------
    (3,) tuple of float
    """
    if up is not None and len(up):
        up = np.asarray(up, dtype=np.float64)
        if up.shape != (3,) or not np.all(np.isfinite(up)) or not np.any(up):
            raise InputError(f"--up must be a finite non-zero direction X Y Z, found "
                             f"{' '.join(f'{v:g}' for v in np.ravel(up))}")
        return tuple(float(v) for v in up)
    if rig is not None and rig.up is not None:
        return tuple(float(v) for v in rig.up)
    if rig is not None:
        try:
            mean = average_up(rig)
        except ValueError:
            mean = None
        angle = None if mean is None else np.degrees(np.arccos(np.clip(mean @ DEFAULT_UP, -1, 1)))
        if angle is not None and angle > UP_DISAGREEMENT:
            raise InputError(
                f"the calibration has no world up and the cameras look mounted for up "
                f"({mean[0]:.2f}, {mean[1]:.2f}, {mean[2]:.2f}), {angle:.0f} degrees from the "
                "default +z: pass --up X Y Z (e.g. --up "
                f"{' '.join(f'{round(v):g}' for v in mean)}), or record it with calib convert "
                "--up", rig.source or None)
    return DEFAULT_UP


def average_up(rig):
    """(3,) float64 unit vector: the normalised mean of the cameras' image-up directions.

    A heuristic for world up (cameras are usually mounted upright).
    """
    mean = np.mean([cam.up_direction for cam in rig], axis=0)
    norm = np.linalg.norm(mean)
    if norm < 1e-9:
        raise ValueError("the cameras' up directions cancel out; world up cannot be guessed")
    return mean / norm


def describe_rig(rig):
    """A text table of the cameras: name, size, fx fy (px), centre (m), viewing direction."""

    def vec(v):
        return "(" + ", ".join(f"{x:7.3f}" for x in v) + ")"

    header = ["camera", "size (px)", "fx (px)", "fy (px)", "centre (m)", "viewing direction"]
    rows = [[c.name, f"{c.width}x{c.height}", f"{c.K[0, 0]:.1f}", f"{c.K[1, 1]:.1f}",
             vec(c.center), vec(c.viewing_direction)] for c in rig]
    widths = [max(len(r[i]) for r in [header] + rows) for i in range(len(header))]
    lines = [f"{len(rig)} cameras from {rig.source or '(memory)'}"]
    for row in [header] + rows:
        lines.append("  ".join(cell.ljust(w) for cell, w in zip(row, widths)).rstrip())
    if rig.ignored:
        lines.append(f"left out (ignore = true in the file): {', '.join(rig.ignored)}")
    if rig.up is not None:
        lines.append(f"world up: {vec(rig.up)}")
    else:
        try:
            lines.append(f"world up: unknown (mean camera up {vec(average_up(rig))})")
        except ValueError:
            lines.append("world up: unknown")
    return "\n".join(lines)
