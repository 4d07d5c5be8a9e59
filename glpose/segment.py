"""Silhouettes from camera images (paper §VI-A: backdrop, segmentation, binarisation).

Three ways to tell the person from the scene, one clean-up, one API (:class:`Segmenter`):

``chroma``
    A coloured backdrop keyed in HSV: a pixel is backdrop when its hue lies in the preset's band
    and it is saturated and bright enough (shadows on the backdrop keep hue and saturation, so
    the value bound is low). Presets: ``blue`` (the paper's) and ``green``.
``background``
    Difference against a clean plate (the per-pixel median of a background video,
    :func:`glpose.video.background_plate`, or one image) in Horprasert et al.'s (ICCV FRAME-RATE
    1999) brightness/chromaticity decomposition: the observed colour ``I`` is
    ``alpha * B + d``, ``alpha = I.B / B.B`` the *brightness ratio* against the plate colour
    ``B`` and ``|d|`` the *chromaticity distortion*. Shadows and exposure drift scale the colour
    (``alpha`` within ``brightness`` = (0.5, 1.3), small ``|d|``) and stay background; a pixel
    is foreground when ``alpha`` leaves that band or ``|d|`` exceeds
    ``max(chroma_min, chroma_rel * |alpha B|)`` grey levels. Near-black plate pixels, where
    ``alpha`` means nothing, use the plain colour distance ``|I - B| > dark_diff`` instead.
``mog2``
    OpenCV's adaptive Gaussian-mixture subtractor (``cv2.createBackgroundSubtractorMOG2``) for
    footage without a clean plate: one model per camera, updated by every frame it sees (so
    call it on consecutive frames, starting before the person enters if possible); with the
    default fixed ``learning_rate`` 0.002 a pixel the person covers for ~50 frames (1 s at
    50 fps) fades into the background, so it suits moving people, not a still seated one.
    Pixels it labels as shadow (127) are background.

Every raw mask is then cleaned (:func:`clean_mask`): morphological opening (specks) and closing
(cracks), only the connected components at least ``keep_fraction`` of the largest one kept,
and background holes under ``hole_fraction`` of the image area filled. ``keep_fraction`` 0.3
keeps a second person-sized object but drops debris and furniture that moved since the plate
was recorded (a lone forearm is under 10 % of a silhouette, so it is lost at any fraction that
drops debris; the closing usually keeps it attached). Images are blurred with a ``blur_sigma``
Gaussian first (sensor noise and compression blocks). Lengths are pixels of the image as given;
images are BGR uint8 (h, w, 3), masks (h, w) bool, OpenCV row order.

Masks are made on the *observed* (distorted) images -- the plate is observed too -- and
undistorted afterwards with :class:`glpose.undistort.Undistorter`.

Mask files (:func:`save_masks`, :func:`load_mask_sequence`): ``<folder>/<camera>/<frame:06d>.png``,
8-bit grey, 255 = person, 0 = not (any value > 127 reads as person, so a mask touched up in a
paint program with anti-aliased brushes still reads back).
"""

import os
from pathlib import Path

import cv2
import numpy as np

from .errors import InputError
from .fileio import write_png
from .video import background_plate, select_frames

METHODS = ("chroma", "background", "mog2")
# OpenCV hue runs 0..180 (degrees / 2); blue backdrops sit near 120, green ones near 60.
CHROMA_PRESETS = {"blue": (95, 135), "green": (35, 85)}
DEFAULTS = {
    "chroma": {"backdrop": "blue", "hue": None,
               "sat_min": 70,  # 0..255: greyer pixels (skin, white, black) are never backdrop
               "val_min": 35},  # 0..255: backdrop in deep shadow still keys out
    "background": {"plates": None,
                   "chroma_min": 12.0,  # grey levels: chromaticity distortion always foreground
                   "chroma_rel": 0.07,  # times |alpha B|: ~4 degrees of colour angle
                   "brightness": (0.5, 1.3),  # alpha band: shadows (0.5) to highlights (1.3)
                   "dark": 30.0,  # |B| below this (grey levels) uses the colour distance
                   "dark_diff": 30.0},  # grey levels
    "mog2": {"history": 500,  # frames; used by OpenCV only with learning_rate = -1
             "var_threshold": 25.0,  # squared Mahalanobis distance: 5 sigma (OpenCV: 16)
             "shadow_threshold": 0.5,  # OpenCV's tau: darker by up to this factor = shadow
             # per-frame update weight: a pixel covered for ln(0.9) / ln(1 - rate) ~ 50 frames
             # becomes background; OpenCV's automatic rate (-1, 1 / frames seen) absorbs a
             # person who stops after a handful of frames when the footage is short
             "learning_rate": 0.002},
}
# blur 0.5 px: 1 px moves boundaries (synthetic IoU 0.98-0.99 -> 0.97-0.98); none leaves about
# twice the specks in the raw masks of MPEG-4 footage (the clean-up removes them either way)
CLEANUP = {"blur_sigma": 0.5,  # pixels: Gaussian pre-blur; 0 = none
           "open_radius": 1,  # pixels: opening removes specks thinner than ~2 r + 1
           "close_radius": 2,  # pixels: closing bridges cracks narrower than ~2 r + 1
           "keep_fraction": 0.3,  # components smaller than this share of the largest are dropped
           "hole_fraction": 5e-4}  # holes smaller than this share of the image are filled


def _disc(radius):
    return cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * radius + 1, 2 * radius + 1))


def blur(image, sigma):
    """Gaussian blur with ``sigma`` pixels (0 returns the image unchanged)."""
    return cv2.GaussianBlur(image, (0, 0), sigma) if sigma > 0 else image


def chroma_key(image, hue=CHROMA_PRESETS["blue"], sat_min=70, val_min=35):
    """Raw foreground of an image over a coloured backdrop, keyed in HSV.

    Parameters
    ----------
    image : (h, w, 3) uint8
        BGR image.
    hue : (int, int)
        Backdrop hue band ``(lo, hi)``, OpenCV units (0..180 = degrees / 2), inclusive;
        ``lo > hi`` wraps through 0 (a red backdrop: ``(170, 10)``).
    sat_min, val_min : int
        Minimum saturation and value (0..255) of a backdrop pixel.

    Returns
    -------
    (h, w) bool
        True where the pixel is not backdrop.
    """
    hsv = cv2.cvtColor(image, cv2.COLOR_BGR2HSV)
    lo, hi = int(hue[0]), int(hue[1])
    bands = [(lo, hi)] if lo <= hi else [(lo, 180), (0, hi)]
    backdrop = np.zeros(hsv.shape[:2], bool)
    for a, b in bands:
        backdrop |= cv2.inRange(hsv, (a, int(sat_min), int(val_min)), (b, 255, 255)) > 0
    return ~backdrop


def background_difference(image, plate, chroma_min=12.0, chroma_rel=0.07, brightness=(0.5, 1.3),
                          dark=30.0, dark_diff=30.0):
    """Raw foreground against a clean plate (brightness ratio + chromaticity distortion).

    Parameters
    ----------
    image, plate : (h, w, 3) uint8 or float32
        Observed image and background plate, same shape (BGR).
    chroma_min, chroma_rel, brightness, dark, dark_diff
        Thresholds, see the module docstring (grey levels; ``brightness`` is a ratio band).

    Returns
    -------
    (h, w) bool
    """
    if image.shape != plate.shape:
        raise ValueError(f"image {image.shape} and plate {plate.shape} differ in shape")
    # per colour plane (h, w): 3-4x faster than (h, w, 3) reductions; |d|^2 expanded as
    # I.I - 2 alpha I.B + alpha^2 B.B and compared squared (2 pixels of 1.06 million flip
    # against the direct form over 80 Utrecht images, float32 rounding at the threshold)
    I = cv2.split(np.asarray(image, np.float32))  # noqa: E741 - Horprasert's I and B
    B = cv2.split(np.asarray(plate, np.float32))
    ib = I[0] * B[0] + I[1] * B[1] + I[2] * B[2]
    bb = B[0] * B[0] + B[1] * B[1] + B[2] * B[2]
    ii = I[0] * I[0] + I[1] * I[1] + I[2] * I[2]
    alpha = ib / np.maximum(bb, 1.0)
    distortion2 = ii - alpha * (2 * ib - alpha * bb)
    limit = np.maximum(chroma_min, chroma_rel * alpha * np.sqrt(bb))
    fg = distortion2 > limit * limit
    fg |= (alpha < brightness[0]) | (alpha > brightness[1])
    is_dark = np.flatnonzero(bb < dark * dark)
    if is_dark.size:
        d2 = sum((i.ravel()[is_dark] - b.ravel()[is_dark]) ** 2 for i, b in zip(I, B))
        fg.ravel()[is_dark] = d2 > dark_diff * dark_diff
    return fg


def clean_mask(mask, open_radius=1, close_radius=2, keep_fraction=0.3, hole_fraction=5e-4):
    """Morphological clean-up of a raw mask (the order is: open, close, keep, fill).

    Parameters
    ----------
    mask : (h, w) bool
    open_radius, close_radius : int
        Radii (pixels) of the elliptical opening and closing; 0 skips a step.
    keep_fraction : float
        Keep the 8-connected components whose area is at least this share of the largest one
        (1.0 keeps only the largest; 0 keeps all).
    hole_fraction : float
        Fill 4-connected background regions not touching the image border whose area is below
        this share of the image area (0 fills none).

    Returns
    -------
    (h, w) bool
    """
    m = np.asarray(mask, bool).astype(np.uint8)
    if open_radius > 0:
        m = cv2.morphologyEx(m, cv2.MORPH_OPEN, _disc(int(open_radius)))
    if close_radius > 0:
        m = cv2.morphologyEx(m, cv2.MORPH_CLOSE, _disc(int(close_radius)),
                             borderType=cv2.BORDER_CONSTANT, borderValue=0)
    n, labels, stats, _ = cv2.connectedComponentsWithStats(m, connectivity=8)
    if n > 1:
        areas = stats[1:, cv2.CC_STAT_AREA]
        keep = np.r_[False, areas >= keep_fraction * areas.max()]
        m = keep[labels].astype(np.uint8)
    if hole_fraction > 0:
        n, labels, stats, _ = cv2.connectedComponentsWithStats(1 - m, connectivity=4)
        border = np.unique(np.r_[labels[0], labels[-1], labels[:, 0], labels[:, -1]])
        small = stats[:, cv2.CC_STAT_AREA] < hole_fraction * m.size
        small[border] = False
        small[0] = False  # label 0 of the complement is the foreground
        m = np.where(small[labels] & (m == 0), 1, m)
    return m.astype(bool)


class Segmenter:
    """Silhouettes by one method with one set of options, for any number of cameras.

    Parameters
    ----------
    method : {"chroma", "background", "mog2"}
    **options
        The method's options (:data:`DEFAULTS`; ``backdrop`` picks a :data:`CHROMA_PRESETS`
        hue band unless ``hue`` is given) and the clean-up options (:data:`CLEANUP`).
        ``background`` takes ``plates``: ``{camera name: (h, w, 3) uint8 plate, or the path
        of a background video, image folder or image}`` (or use :meth:`set_plate`).

    Raises
    ------
    ValueError
        On an unknown method or backdrop (the message lists the valid ones).
    TypeError
        On an option the method does not take (the message lists those it takes).
    """

    def __init__(self, method, **options):
        if method not in METHODS:
            raise ValueError(f"unknown segmentation method {method!r}; valid: {', '.join(METHODS)}")
        valid = {**DEFAULTS[method], **CLEANUP}
        unknown = sorted(set(options) - set(valid))
        if unknown:
            raise TypeError(f"segmentation method {method!r} takes no option(s) {unknown}; "
                            f"valid: {', '.join(valid)}")
        self.method = method
        self.options = {**valid, **options}
        self.cleanup = {k: self.options[k] for k in CLEANUP if k != "blur_sigma"}
        self._plates, self._subtractors = {}, {}
        if method == "chroma":
            backdrop = self.options["backdrop"]
            if self.options["hue"] is None and backdrop not in CHROMA_PRESETS:
                raise ValueError(f"unknown backdrop {backdrop!r}; valid: "
                                 f"{', '.join(CHROMA_PRESETS)} (or give hue=(lo, hi))")
            self.hue = self.options["hue"] or CHROMA_PRESETS[backdrop]
        for name, plate in (self.options.pop("plates", None) or {}).items():
            self.set_plate(name, plate)

    def set_plate(self, camera_name, plate, max_frames=None, expected_size=None):
        """Set the clean plate of a camera (``background`` method).

        Parameters
        ----------
        camera_name : str
        plate : (h, w, 3) uint8 or str or os.PathLike
            The plate, or a background video / image folder / image whose per-pixel median
            (:func:`glpose.video.background_plate`, ``max_frames`` frames) is the plate.
        expected_size : (int, int), optional
            The camera's (width, height): a plate of another size is an InputError naming
            its file, before any frame is segmented.
        """
        source = plate if isinstance(plate, (str, os.PathLike)) else None
        if source is not None:
            plate = background_plate(plate, **({} if max_frames is None else
                                               {"max_frames": max_frames}))
        plate = np.asarray(plate)
        if plate.ndim != 3 or plate.shape[2] != 3:
            raise InputError(f"camera {camera_name!r}: a plate is (h, w, 3) BGR, found "
                             f"shape {plate.shape}", source)
        if expected_size is not None and plate.shape[1::-1] != tuple(expected_size):
            raise InputError(f"the clean plate of camera {camera_name!r} is {plate.shape[1]}x"
                             f"{plate.shape[0]} but the camera is {expected_size[0]}x"
                             f"{expected_size[1]}", source)
        self._plates[camera_name] = blur(plate.astype(np.float32), self.options["blur_sigma"])

    def raw_mask(self, image, camera_name):
        """The method's (h, w) bool foreground before clean-up (mog2: updates its model)."""
        image = np.asarray(image)
        if image.ndim != 3 or image.shape[2] != 3 or image.dtype != np.uint8:
            raise ValueError(f"camera {camera_name!r}: expected a (h, w, 3) uint8 BGR image, "
                             f"found {image.dtype} of shape {image.shape}")
        smooth = blur(image, self.options["blur_sigma"])
        o = self.options
        if self.method == "chroma":
            return chroma_key(smooth, self.hue, o["sat_min"], o["val_min"])
        if self.method == "background":
            if camera_name not in self._plates:
                raise InputError(f"no background plate for camera {camera_name!r}; plates are "
                                 f"set for {sorted(self._plates) or 'no camera'}")
            plate = self._plates[camera_name]
            if plate.shape != image.shape:
                raise InputError(f"camera {camera_name!r}: the plate is {plate.shape[1]}x"
                                 f"{plate.shape[0]} but the image is {image.shape[1]}x"
                                 f"{image.shape[0]}")
            return background_difference(smooth, plate, o["chroma_min"], o["chroma_rel"],
                                         o["brightness"], o["dark"], o["dark_diff"])
        return self._mog2(camera_name).apply(smooth, learningRate=o["learning_rate"]) == 255

    def _mog2(self, camera_name):
        if camera_name not in self._subtractors:
            o = self.options
            sub = cv2.createBackgroundSubtractorMOG2(int(o["history"]), float(o["var_threshold"]),
                                                     True)
            sub.setShadowThreshold(float(o["shadow_threshold"]))
            self._subtractors[camera_name] = sub
        return self._subtractors[camera_name]

    def mask(self, image, camera_name):
        """The cleaned silhouette (h, w) bool of a BGR uint8 image from camera ``camera_name``."""
        return clean_mask(self.raw_mask(image, camera_name), **self.cleanup)

    def masks(self, images):
        """``{name: mask}`` for ``{name: image}`` (one synchronised frame)."""
        return {name: self.mask(image, name) for name, image in images.items()}


# --- mask files -----------------------------------------------------------------------------


def mask_path(folder, camera_name, frame_index):
    """``<folder>/<camera>/<frame:06d>.png``."""
    return Path(folder) / str(camera_name) / f"{int(frame_index):06d}.png"


def save_masks(folder, frame_index, masks, overwrite=False, keep_identical=False):
    """Write one frame's masks as ``<folder>/<camera>/<frame:06d>.png`` (module docstring).

    Each file is written to a temporary file beside it and moved into place (atomic). Camera
    folders are created as needed.

    Parameters
    ----------
    folder : str or os.PathLike
    frame_index : int
    masks : dict of str to (h, w) bool
    overwrite : bool
        Replace existing files; otherwise an existing file raises before anything is written.
    keep_identical : bool
        An existing file that already holds exactly this mask is left as it is rather than
        refused (a resumed run's frame in flight may have saved some of its masks).

    Returns
    -------
    list of Path
        The files written.
    """
    for name in masks:
        if not str(name) or Path(str(name)).name != str(name) or str(name) in (".", ".."):
            raise ValueError(f"camera name {name!r} cannot be a folder name")
    paths = {name: mask_path(folder, name, frame_index) for name in masks}
    if keep_identical and not overwrite:
        paths = {n: p for n, p in paths.items() if not _holds(p, masks[n])}
    existing = [str(p) for p in paths.values() if p.exists()]
    if existing and not overwrite:
        raise FileExistsError(f"{', '.join(existing)} already exist(s); pass overwrite=True "
                              "(--overwrite) to replace")
    for name, path in paths.items():
        path.parent.mkdir(parents=True, exist_ok=True)
        write_png(path, np.asarray(masks[name], bool).astype(np.uint8) * 255, overwrite=True)
    return list(paths.values())


MAX_COVERAGE = 0.95  # share of the image: a silhouette this large is not a person on a background
INVERTED_COVERAGE = 0.5  # share of the image above which ...
INVERTED_BORDER = 0.9  # ... a mask that also covers this share of each of the four image edges
# is inverted: a person, even in a close-up, leaves most of some edge (the top) free


def silhouette_problem(mask):
    """Why a binary mask (h, w) cannot be a person's silhouette, or None.

    A person is white on black and seldom fills the frame: a mask covering more than
    :data:`MAX_COVERAGE` of the image (all white), or more than :data:`INVERTED_COVERAGE` of
    it together with more than :data:`INVERTED_BORDER` of every one of the four image edges
    (a black person on white), would give a meaningless fit. A close-up, which touches the
    bottom and the sides but leaves the top free, passes.
    """
    mask = np.asarray(mask, bool)
    coverage = float(mask.mean())
    edges = min(mask[0].mean(), mask[-1].mean(), mask[:, 0].mean(), mask[:, -1].mean())
    if coverage > MAX_COVERAGE:
        return f"the silhouette covers {100 * coverage:.0f}% of the image: not a mask of a person"
    if coverage > INVERTED_COVERAGE and edges > INVERTED_BORDER:
        return (f"the silhouette covers {100 * coverage:.0f}% of the image and all four of its "
                "edges: is the mask inverted (the person must be white on black)?")
    return None


def _holds(path, mask):
    """True if the PNG ``path`` exists and holds exactly the binary ``mask``."""
    if not Path(path).is_file():
        return False
    image = cv2.imread(str(path), cv2.IMREAD_GRAYSCALE)
    return image is not None and np.array_equal(image > 127, np.asarray(mask, bool))


def _read_mask(path, camera, what="mask"):
    """A mask PNG as (h, w) bool (white = set), checked against ``camera.size``."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{what} of camera {camera.name!r} not found", path)
    image = cv2.imread(str(path), cv2.IMREAD_GRAYSCALE)
    if image is None:
        raise InputError("not a readable image", path)
    if image.shape[1::-1] != tuple(camera.size):
        raise InputError(f"{what} is {image.shape[1]}x{image.shape[0]} but camera "
                         f"{camera.name!r} is {camera.size[0]}x{camera.size[1]}", path)
    return image > 127


def load_mask(path, camera, require_person=False):
    """A mask file as (h, w) bool (white = person), checked against ``camera.size``.

    An all-white or inverted mask (:func:`silhouette_problem`) is an InputError naming the
    file; with ``require_person`` so is an empty one.
    """
    mask = _read_mask(path, camera)
    problem = silhouette_problem(mask)
    if require_person and not mask.any():
        problem = "the silhouette is empty"
    if problem:
        raise InputError(problem, path)
    return mask


def load_ignore_mask(path, camera):
    """An ignore mask file as (h, w) bool (white = ignored:
    :meth:`glpose.evaluator.Evaluator.set_ignored`), checked against ``camera.size``; one that
    ignores the whole image is an InputError naming the file."""
    mask = _read_mask(path, camera, "ignore mask")
    if mask.all():
        raise InputError("the ignore mask covers the whole image, which leaves this camera "
                         "nothing to fit: leave the camera out of the rig instead", path)
    return mask


def _mask_files(folder, rig):
    """``{camera name: set of frame numbers}`` of the mask files in ``folder``."""
    found = {}
    for name in rig.names:
        sub = Path(folder) / name
        files = sub.glob("*.png") if sub.is_dir() else ()
        found[name] = {int(p.stem) for p in files if p.stem.isdigit()}
    return found


def mask_frames(folder, rig):
    """Sorted frame indices for which every rig camera has a mask file in ``folder``."""
    return sorted(set.intersection(*_mask_files(folder, rig).values()))


def mask_sequence_indices(folder, rig, frames=None):
    """The frame indices (list of int) that :func:`load_mask_sequence` reads (its docstring).

    Raises
    ------
    InputError
        If a selected frame has masks for some cameras but not all (naming the first missing
        file): such a frame is not dropped without a word. Frames outside the selection are
        not looked at.
    """
    folder = Path(folder)
    if not folder.is_dir():
        raise InputError("mask folder not found", folder)
    if frames is not None and not isinstance(frames, (str, slice)):
        return [int(i) for i in frames]
    found = _mask_files(folder, rig)
    every = set.union(*found.values())
    if not every:
        raise InputError(f"no frame has a mask for every camera ({', '.join(rig.names)}); "
                         "expected <camera>/<frame:06d>.png", folder)
    chosen = [i for i in select_frames(frames, max(every) + 1) if i in every]
    if not chosen:
        raise InputError("the frame selection picks no frame that has masks", folder)
    incomplete = [i for i in chosen if any(i not in f for f in found.values())]
    if incomplete:
        frame = incomplete[0]
        missing = [n for n in rig.names if frame not in found[n]]
        more = len(incomplete) - 1
        raise InputError(f"frame {frame} has no mask for camera(s) {', '.join(missing)}"
                         + (f" (and {more} more selected frames lack some camera's mask)"
                            if more else ""), mask_path(folder, missing[0], frame))
    return chosen


def load_mask_sequence(folder, rig, frames=None):
    """Read masks back: yields ``(frame index, {camera name: (h, w) bool})`` in frame order.

    Parameters
    ----------
    folder : str or os.PathLike
        Layout of :func:`save_masks`.
    rig : glpose.calibration.Rig
    frames : str, slice, iterable of int or None
        Explicit indices are read as given (a missing file raises InputError naming it); a
        ``START:STOP:STEP`` string or slice selects among the frame *numbers* ``0..max`` present
        for every camera (:func:`mask_frames`); None reads every such frame.
    """
    for index in mask_sequence_indices(folder, rig, frames):
        yield int(index), {cam.name: load_mask(mask_path(folder, cam.name, index), cam)
                           for cam in rig}
