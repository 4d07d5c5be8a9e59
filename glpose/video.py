"""Frame sources: one video file or numbered-image folder per camera, matched by frame index.

Where the frames come from
--------------------------
Per camera, either

* a video file that OpenCV reads (``.avi .mp4 .mov .mkv .mpg .mpeg .webm``), or
* a folder of numbered images (``*.png *.jpg *.jpeg``), taken in natural order
  (``frame2.png`` before ``frame10.png``); the numbers need not start at 0 or be contiguous:
  frame index ``i`` is the ``i``-th file of that order.

Two ways to name them (:func:`open_sources`):

1. Explicitly, camera by camera: ``--videos cam1=PATH cam2=PATH ...`` on the command line,
   ``{"cam1": PATH, ...}`` in Python (:func:`parse_video_args` turns the first into the second).
2. A rig folder ``DIR`` laid out by camera name; for each camera ``<name>`` of the rig the first
   of these that exists is used:

   * ``DIR/<name>/video.<ext>`` (a video beside e.g. the camera's ``config.xml``),
   * ``DIR/<name>/`` itself when it holds numbered images,
   * ``DIR/<name>.<ext>``.

   The Utrecht recording (``DIR/camN/video.avi`` + ``DIR/camN/background.avi``) is this layout;
   ``stem="background"`` finds ``DIR/<name>/background.<ext>`` (or a ``background/`` image folder,
   or a single ``background.png|jpg`` image) for the clean plates.

Frames are matched by index across cameras: frame ``i`` is the ``i``-th frame of every source.
A ``--frames START:STOP:STEP`` selection has Python slice semantics over the frames that every
camera has, i.e. over ``range(n)`` with ``n`` the frame count of the *shortest* source: a STOP
past the end simply ends there, as ``list(range(n))[START:STOP:STEP]`` would (no warning); a
selection that picks no frame at all is an error.

Images are BGR ``uint8`` arrays of shape (h, w, 3), OpenCV's row order (row 0 at the top).
"""

import re
from pathlib import Path

import cv2
import numpy as np

from .errors import InputError

VIDEO_SUFFIXES = (".avi", ".mp4", ".mov", ".mkv", ".mpg", ".mpeg", ".webm")
IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg")
SEEK_AHEAD = 50  # frames: a forward jump up to this long is decoded (grab) rather than seeked
TAIL_CHECK = 32  # frames: decoded at the end of a video to find how many really decode
PLATE_FRAMES = 40  # frames: default number of frames a background plate's median uses


def natural_key(text):
    """Sort key that orders embedded numbers by value: ``img2`` < ``img10``."""
    return [int(part) if part.isdigit() else part.lower() for part in re.split(r"(\d+)", text)]


def _images_in(folder):
    files = [p for p in folder.iterdir() if p.is_file() and p.suffix.lower() in IMAGE_SUFFIXES]
    return sorted(files, key=lambda p: natural_key(p.name))


class VideoSource:
    """Frames of one video file, read forward and seeked only for backward or long jumps.

    Parameters
    ----------
    path : str or os.PathLike

    Attributes
    ----------
    size : (int, int)
        Frame (width, height) in pixels.
    fps : float or None
        The frame rate the container records (None when it records none).
    """

    def __init__(self, path):
        self.path = Path(path)
        if not self.path.is_file():
            raise InputError("video file not found", self.path)
        self._open()
        if not self._cap.isOpened():
            raise InputError("OpenCV cannot open this video (unknown format or codec)", self.path)
        self.size = (int(self._cap.get(cv2.CAP_PROP_FRAME_WIDTH)),
                     int(self._cap.get(cv2.CAP_PROP_FRAME_HEIGHT)))
        fps = float(self._cap.get(cv2.CAP_PROP_FPS))
        self.fps = fps if np.isfinite(fps) and 0 < fps <= 10000 else None  # None: not recorded
        self._count = self._decodable_count()
        if self._count == 0:
            raise InputError("the video has no decodable frames", self.path)

    def _open(self):
        self._cap = cv2.VideoCapture(str(self.path))
        self._next = 0  # index of the frame the next cap.read() returns

    def _decodable_count(self):
        """Frames that decode. Containers often report one or two more than there are (the
        Utrecht AVIs: 428 reported, 426 decode), so the last :data:`TAIL_CHECK` frames are
        decoded to find the real end; without a usable count the whole file is decoded once."""
        reported = int(self._cap.get(cv2.CAP_PROP_FRAME_COUNT))
        start = max(0, reported - TAIL_CHECK)
        if start > 0:
            self._cap.set(cv2.CAP_PROP_POS_FRAMES, start)
            if int(self._cap.get(cv2.CAP_PROP_POS_FRAMES)) != start:  # seeking unsupported
                self._cap.release()
                self._open()
                start = 0
        count = start
        while self._cap.grab():
            count += 1
        self._cap.release()  # a capture at its end does not seek reliably: start afresh
        self._open()
        return count

    def __len__(self):
        return self._count

    def _seek(self, index):
        self._cap.set(cv2.CAP_PROP_POS_FRAMES, index)
        self._next = index

    def _decode(self, index):
        if index < self._next or index - self._next > SEEK_AHEAD:
            self._seek(index)
        while self._next < index:
            if not self._cap.grab():
                return None
            self._next += 1
        ok, image = self._cap.read()
        return image if ok else None

    def read(self, index):
        """Frame ``index`` (0-based) as (h, w, 3) uint8 BGR.

        Sequential and short forward steps decode forward (``grab``); only a backward step or a
        jump of more than :data:`SEEK_AHEAD` frames sets ``CAP_PROP_POS_FRAMES``.
        """
        index = int(index)
        if not 0 <= index < self._count:
            raise IndexError(f"{self.path}: frame {index} out of range 0..{self._count - 1}")
        image = self._decode(index)
        if image is None:  # retry once from a fresh decoder
            self._cap.release()
            self._open()
            image = self._decode(index)
        if image is None:
            raise InputError(f"could not decode frame {index} of {self._count}", self.path)
        self._next = index + 1
        if image.ndim == 2:
            image = cv2.cvtColor(image, cv2.COLOR_GRAY2BGR)
        return image

    def close(self):
        """Release the decoder."""
        self._cap.release()


class ImageFolderSource:
    """Frames of a folder of numbered images (natural sort of ``*.png *.jpg *.jpeg``).

    Parameters
    ----------
    path : str or os.PathLike
        The folder; frame ``i`` is its ``i``-th image in natural order.
    """

    def __init__(self, path):
        self.path = Path(path)
        if not self.path.is_dir():
            raise InputError("image folder not found", self.path)
        self.files = _images_in(self.path)
        self.fps = None  # an image folder records no frame rate
        if not self.files:
            raise InputError(f"no images ({' '.join(IMAGE_SUFFIXES)}) in the folder", self.path)
        self.size = self._load(self.files[0]).shape[1::-1]

    def __len__(self):
        return len(self.files)

    @staticmethod
    def _load(path):
        image = cv2.imread(str(path), cv2.IMREAD_COLOR)
        if image is None:
            raise InputError("not a readable image", path)
        return image

    def read(self, index):
        """Frame ``index`` (0-based) as (h, w, 3) uint8 BGR (grey images are expanded)."""
        index = int(index)
        if not 0 <= index < len(self.files):
            raise IndexError(f"{self.path}: frame {index} out of range 0..{len(self.files) - 1}")
        image = self._load(self.files[index])
        if image.shape[1::-1] != tuple(self.size):
            raise InputError(f"image is {image.shape[1]}x{image.shape[0]} but the first image "
                             f"of the folder is {self.size[0]}x{self.size[1]}", self.files[index])
        return image

    def close(self):
        """Nothing to release (as :meth:`VideoSource.close`)."""


def open_source(path):
    """A :class:`VideoSource` for a video file, an :class:`ImageFolderSource` for a folder."""
    path = Path(path)
    if path.is_dir():
        return ImageFolderSource(path)
    if not path.exists():
        raise InputError("no such video file or image folder", path)
    if path.suffix.lower() not in VIDEO_SUFFIXES:
        raise InputError(f"not a video ({' '.join(VIDEO_SUFFIXES)}) or an image folder", path)
    return VideoSource(path)


def parse_video_args(items, option="--videos"):
    """``["cam1=PATH", ...]`` (``--videos`` arguments) as ``{"cam1": "PATH", ...}``; InputError
    naming ``option`` on an item without ``=``, an empty name or path, or a camera named
    twice."""
    spec = {}
    for item in items:
        name, sep, path = str(item).partition("=")
        if not sep or not name.strip() or not path.strip():
            raise InputError(f"{option} expects CAMERA=PATH items, found {item!r}")
        if name.strip() in spec:
            raise InputError(f"{option} names camera {name.strip()!r} twice")
        spec[name.strip()] = path.strip()
    return spec


def _layout_path(folder, name, stem):
    """The source of camera ``name`` in a rig folder (module docstring), or None."""
    sub = folder / name
    candidates = [sub / f"{stem}{s}" for s in VIDEO_SUFFIXES] + [sub / stem]
    if stem == "video":
        candidates += [sub] + [folder / f"{name}{s}" for s in VIDEO_SUFFIXES]
    else:
        candidates += [sub / f"{stem}{s}" for s in IMAGE_SUFFIXES]
    for path in candidates:
        if path.is_file() or (path.is_dir() and _images_in(path)):
            return path
    return None


def layout_paths(folder, rig, stem="video"):
    """``{camera name: path}`` of each rig camera's source in a rig folder (module docstring);
    InputError if the folder is missing or a camera has none (saying what was looked for)."""
    folder = Path(folder)
    if not folder.is_dir():
        raise InputError("folder not found", folder)
    paths, missing = {}, []
    for name in rig.names:
        path = _layout_path(folder, name, stem)
        if path is None:
            missing.append(name)
        else:
            paths[name] = path
    if missing:
        looked = f"<camera>/{stem}.<video ext>, <camera>/{stem}/ (images)"
        looked += ", <camera>/ (images), <camera>.<video ext>" if stem == "video" else (
            f", <camera>/{stem}.png|jpg")
        raise InputError(f"no {stem} for camera(s) {', '.join(missing)}; looked for {looked}",
                         folder)
    return paths


def open_sources(spec, rig):
    """One frame source per rig camera, in rig order.

    Parameters
    ----------
    spec : dict of str to path, or str or os.PathLike
        ``{camera name: video file or image folder}`` (every rig camera, no others), or a rig
        folder laid out by camera name (see the module docstring).
    rig : glpose.calibration.Rig

    Returns
    -------
    dict of str to VideoSource or ImageFolderSource
    """
    if not isinstance(spec, dict):
        spec = layout_paths(spec, rig)
    unknown = sorted(set(spec) - set(rig.names))
    missing = [n for n in rig.names if n not in spec]
    if unknown or missing:
        parts = [f"unknown camera(s) {', '.join(unknown)}"] if unknown else []
        parts += [f"no video for camera(s) {', '.join(missing)}"] if missing else []
        raise InputError(f"{'; '.join(parts)}; the rig's cameras are {', '.join(rig.names)}",
                         rig.source or None)
    sources = {}
    try:
        for name in rig.names:
            sources[name] = open_source(spec[name])
    except BaseException:
        for source in sources.values():
            source.close()
        raise
    return sources


def parse_frames(text):
    """A ``START:STOP:STEP`` selection (slice semantics, each part optional) as a slice.

    A single integer ``N`` selects that one frame (``N:N+1``). ``None`` or ``""`` is every frame.
    """
    if text is None or str(text).strip() == "":
        return slice(None)
    parts = str(text).strip().split(":")
    try:
        values = [int(p) if p.strip() else None for p in parts]
    except ValueError:
        values = None
    if values is None or len(values) > 3:
        raise InputError(f"--frames expects START:STOP:STEP (integers, each optional), found "
                         f"{text!r}")
    if len(values) == 1:  # "N": that frame alone ("-1": the last)
        return slice(values[0], values[0] + 1 if values[0] != -1 else None)
    if len(values) == 3 and values[2] is not None and values[2] <= 0:
        raise InputError(f"--frames step must be a positive number of frames (time runs "
                         f"forwards in every output), found {text!r}")
    return slice(*values)


def select_frames(selection, n_frames):
    """The frame indices (list of int) that ``selection`` picks among ``range(n_frames)``.

    Parameters
    ----------
    selection : str, slice, iterable of int or None
        ``"START:STOP:STEP"`` (see :func:`parse_frames`), a slice, explicit indices, or None
        (all frames).
    n_frames : int
        Frames available, the length of the shortest source.
    """
    if isinstance(selection, (str, type(None))):
        selection = parse_frames(selection)
    if isinstance(selection, slice):
        indices = list(range(*selection.indices(n_frames)))
    else:
        indices = [int(i) for i in selection]
        bad = [i for i in indices if not 0 <= i < n_frames]
        if bad:
            raise InputError(f"frames {bad} are outside 0..{n_frames - 1}")
    if not indices:
        raise InputError(f"the frame selection {selection} picks none of the {n_frames} frames")
    return indices


class MultiCameraFrames:
    """Synchronised frames of several cameras: iterate for ``(index, {name: image})``.

    Parameters
    ----------
    sources : dict of str to path, or a rig folder
        As :func:`open_sources` takes it.
    rig : glpose.calibration.Rig
        Every camera needs a source whose frames are exactly the camera's ``size``.
    frames : str, slice, iterable of int or None
        Selection (see :func:`select_frames`) among the frames all sources have.

    Attributes
    ----------
    frames : list of int
        The selected frame indices, in iteration order.
    n_available : int
        Frames of the shortest source.
    fps : float or None
        The videos' common frame rate (None for image folders).
    """

    def __init__(self, sources, rig, frames=None):
        self.rig = rig
        self.sources = open_sources(sources, rig)
        for camera in rig:
            source = self.sources[camera.name]
            if tuple(source.size) != tuple(camera.size):
                self.close()
                raise InputError(
                    f"frames are {source.size[0]}x{source.size[1]} but camera {camera.name!r} is "
                    f"calibrated for {camera.size[0]}x{camera.size[1]}", source.path)
        self.n_available = min(len(s) for s in self.sources.values())
        self.frames = select_frames(frames, self.n_available)
        rates = {n: s.fps for n, s in self.sources.items() if s.fps is not None}
        if rates and max(rates.values()) > 1.001 * min(rates.values()):
            self.close()
            listed = ", ".join(f"{n} {r:g}" for n, r in sorted(rates.items()))
            raise InputError(f"the cameras' videos record different frame rates ({listed} fps); "
                             "frames would not be synchronised")
        self.fps = min(rates.values()) if rates else None

    def __len__(self):
        return len(self.frames)

    def read(self, index):
        """``{camera name: (h, w, 3) uint8 BGR}`` of frame ``index``."""
        return {name: source.read(index) for name, source in self.sources.items()}

    def __iter__(self):
        for index in self.frames:
            yield index, self.read(index)

    def close(self):
        """Release every decoder."""
        for source in self.sources.values():
            source.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def background_plate(path, max_frames=PLATE_FRAMES):
    """A clean plate: the per-pixel median of a background video or image folder, or one image.

    Parameters
    ----------
    path : str or os.PathLike
        Video file, folder of numbered images, or a single image file.
    max_frames : int
        At most this many frames, spread evenly over the source (first and last included), enter
        the median; a moving object seen in fewer than half of them disappears from the plate.

    Returns
    -------
    (h, w, 3) uint8
        BGR plate.
    """
    path = Path(path)
    if path.is_file() and path.suffix.lower() in IMAGE_SUFFIXES:
        return ImageFolderSource._load(path)
    if int(max_frames) < 1:
        raise ValueError(f"max_frames must be at least 1, found {max_frames}")
    source = open_source(path)
    try:
        n = len(source)
        picks = np.unique(np.linspace(0, n - 1, min(int(max_frames), n)).round().astype(int))
        stack = np.stack([source.read(i) for i in picks])  # F x h x w x 3
    finally:
        source.close()
    # the lower median of an odd/even count (np.partition: no float copy of the stack)
    return np.partition(stack, (len(stack) - 1) // 2, axis=0)[(len(stack) - 1) // 2]
