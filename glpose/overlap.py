"""Observed silhouettes and the overlap between them and the model: mask preparation, the
overlap figures of eq. 9, and the visual debugging dumps.

Dump colours (RGB): observed only = blue, model only = red, both = white, neither = black, so
a perfect fit is a white figure on black; ignored pixels (``--ignore-masks``) are grey and count in
no figure; with a camera image the model's outline is drawn in green over it.
"""

import os

import cv2
import numpy as np

from .fileio import write_png

MASK_THRESHOLD = 0.5  # area fraction at or above which a resampled pixel is silhouette
OBSERVED_ONLY = (40, 110, 255)  # RGB
MODEL_ONLY = (230, 40, 40)
BOTH = (255, 255, 255)
OUTLINE = (0, 255, 0)
IGNORED = (96, 96, 96)
_ASPECT_TOLERANCE = 0.02  # relative; a mask of another size must keep the camera's aspect


def prepare_mask(mask, size, name="mask"):
    """A binary silhouette at ``size``, resampled by area and thresholded at 0.5.

    Parameters
    ----------
    mask : (h, w) array_like
        Bool or integer (non-zero = silhouette) or float (>= 0.5 = silhouette), OpenCV row
        order. Any size with the aspect ratio of ``size`` (within 2 %).
    size : (2,) int
        Target (width, height) in pixels.
    name : str
        Used in error messages (the camera name).

    Returns
    -------
    (height, width) bool
        ``cv2.resize(..., INTER_AREA)`` of the 0/1 mask, ``>= MASK_THRESHOLD``; the mask itself
        when it already has the target size.
    """
    mask = np.asarray(mask)
    if mask.ndim != 2:
        raise ValueError(f"{name}: a silhouette mask must be a 2-D (h, w) array, found shape "
                         f"{mask.shape}")
    if mask.dtype.kind not in "biuf":
        raise TypeError(f"{name}: a silhouette mask must be bool, integer or float, found "
                        f"{mask.dtype}")
    binary = mask >= MASK_THRESHOLD if mask.dtype.kind == "f" else mask != 0
    w, h = int(size[0]), int(size[1])
    if binary.shape == (h, w):
        return binary
    mh, mw = binary.shape
    if abs(mw * h - mh * w) > _ASPECT_TOLERANCE * mh * w:
        raise ValueError(f"{name}: a {mw}x{mh} mask does not fit a {w}x{h} camera image "
                         "(different aspect ratio)")
    area = cv2.resize(binary.astype(np.float32), (w, h), interpolation=cv2.INTER_AREA)
    return area >= MASK_THRESHOLD


def overlap_figures(model, observed):
    """The overlap figures of one camera.

    Parameters
    ----------
    model, observed : (h, w) bool

    Returns
    -------
    dict
        ``overlap``, ``model``, ``observed`` (pixel counts, int) and ``iou`` (float, 0 when
        both are empty).
    """
    model, observed = np.asarray(model, bool), np.asarray(observed, bool)
    both = int(np.count_nonzero(model & observed))
    m, o = int(model.sum()), int(observed.sum())
    union = m + o - both
    return {"overlap": both, "model": m, "observed": o, "iou": both / union if union else 0.0}


def _label(out, lines):
    scale = max(out.shape[0] / 480.0, 0.35)
    for i, text in enumerate(t for t in lines if t):
        y = int((18 + 18 * i) * scale) + 2
        for color, thick in (((0, 0, 0), 3), ((255, 255, 0), 1)):
            cv2.putText(out, text, (4, y), cv2.FONT_HERSHEY_SIMPLEX, 0.5 * scale, color, thick,
                        cv2.LINE_AA)
    return out


def _figure_lines(name, model, observed):
    f = overlap_figures(model, observed)
    return [name, f"overlap {f['overlap']}  IoU {f['iou']:.3f}",
            f"model {f['model']}  observed {f['observed']}"]


def overlap_image(model, observed, name="", ignored=None):
    """One camera's overlap picture: observed-only, model-only and both pixels in three colours.

    Parameters
    ----------
    model, observed : (h, w) bool
        Model and observed silhouettes, OpenCV row order.
    name : str
        Camera name, written in the top-left corner with the figures of
        :func:`overlap_figures`.
    ignored : (h, w) bool, optional
        Pixels no count judges (:meth:`glpose.evaluator.Evaluator.set_ignored`): grey, and
        left out of the figures.

    Returns
    -------
    (h, w, 3) uint8 RGB
    """
    model, observed = np.asarray(model, bool), np.asarray(observed, bool)
    if model.shape != observed.shape:
        raise ValueError(f"model {model.shape} and observed {observed.shape} masks differ in size")
    if ignored is not None:
        ignored = np.asarray(ignored, bool)
        model, observed = model & ~ignored, observed & ~ignored
    out = np.zeros(model.shape + (3,), np.uint8)
    out[observed & ~model] = OBSERVED_ONLY
    out[model & ~observed] = MODEL_ONLY
    out[model & observed] = BOTH
    if ignored is not None:
        out[ignored] = IGNORED
    return _label(out, _figure_lines(name, model, observed))


def outline_image(model, image, name="", observed=None, ignored=None):
    """The model silhouette's outline (green, 1 px) drawn over a camera image.

    Parameters
    ----------
    model : (h, w) bool
    image : (H, W, 3) uint8 RGB or (H, W) uint8
        Resized by area to (w, h) when its size differs.
    name : str
        Written in the corner, with the overlap figures when ``observed`` is given.
    observed : (h, w) bool, optional
    ignored : (h, w) bool, optional
        Pixels left out of the figures (:func:`overlap_image`).

    Returns
    -------
    (h, w, 3) uint8 RGB
    """
    model = np.asarray(model, bool)
    image = np.asarray(image)
    if image.dtype != np.uint8 or image.ndim not in (2, 3):
        raise ValueError(f"a camera image must be (h, w) or (h, w, 3) uint8, found {image.dtype} "
                         f"{image.shape}")
    out = np.repeat(image[..., None], 3, axis=2) if image.ndim == 2 else image[..., :3]
    if out.shape[:2] != model.shape:
        out = cv2.resize(out, model.shape[::-1], interpolation=cv2.INTER_AREA)
    out = np.ascontiguousarray(out).copy()
    contours, _ = cv2.findContours(model.astype(np.uint8), cv2.RETR_EXTERNAL,
                                   cv2.CHAIN_APPROX_NONE)
    cv2.drawContours(out, contours, -1, OUTLINE, 1)
    if observed is None:
        lines = [name]
    else:
        keep = True if ignored is None else ~np.asarray(ignored, bool)
        lines = _figure_lines(name, model & keep, np.asarray(observed, bool) & keep)
    return _label(out, lines)


def contact_sheet(rows, gap=4):
    """Pictures side by side: ``rows`` is a list of rows, each a list of (h, w, 3) uint8
    pictures, top-left aligned on a black background with ``gap`` pixels between."""
    heights = [max(im.shape[0] for im in row) for row in rows]
    widths = [sum(im.shape[1] for im in row) + gap * (len(row) - 1) for row in rows]
    sheet = np.zeros((sum(heights) + gap * (len(rows) - 1), max(widths), 3), np.uint8)
    y = 0
    for row, h in zip(rows, heights):
        x = 0
        for im in row:
            sheet[y : y + im.shape[0], x : x + im.shape[1]] = im
            x += im.shape[1] + gap
        y += h + gap
    return sheet


def dump_paths(out_dir, names, images=False, prefix="overlap_"):
    """The files :func:`dump_overlaps` writes for cameras ``names`` (with outline pictures
    where ``images``), so that a command can refuse existing ones before any work."""
    files = [f"{prefix}{n}.png" for n in names]
    files += [f"{prefix}{n}_outline.png" for n in names] if images else []
    return [os.path.join(os.fspath(out_dir), f) for f in files + [f"{prefix}sheet.png"]]


def dump_overlaps(out_dir, names, model_masks, observed_masks, images=None, overwrite=False,
                  prefix="overlap_", ignored=None):
    """Write the overlap picture of every camera and a side-by-side sheet of them.

    Parameters
    ----------
    out_dir : str or os.PathLike
        Created when missing.
    names : sequence of str
        Camera names (C,), used in the file names and on the pictures.
    model_masks, observed_masks : sequence of (h, w) bool
        Per camera, at the same size (e.g. from :meth:`Evaluator.render_masks` and
        :func:`prepare_mask`).
    images : sequence of (image or None), optional
        Camera images (see :func:`outline_image`); where given, ``<prefix><name>_outline.png``
        shows the model outline over it, and the sheet gets a second row of them.
    overwrite : bool
        Replace existing files; otherwise nothing is written when any target exists.
    ignored : sequence of (h, w) bool, optional
        Per camera, the pixels no count judges (:func:`overlap_image`).

    Returns
    -------
    list of str
        The files written: ``<prefix><name>.png`` per camera, the outlines, and
        ``<prefix>sheet.png`` last.
    """
    out_dir = os.fspath(out_dir)
    images = list(images) if images is not None else [None] * len(names)
    if not len(names) == len(model_masks) == len(observed_masks) == len(images):
        raise ValueError("names, model masks, observed masks and images differ in number")
    ignored = list(ignored) if ignored is not None else [None] * len(names)
    pictures = [overlap_image(m, o, n, g)
                for n, m, o, g in zip(names, model_masks, observed_masks, ignored)]
    outlines = [(n, outline_image(m, im, n, o, g))
                for n, m, o, im, g in zip(names, model_masks, observed_masks, images, ignored)
                if im is not None]
    files = [(f"{prefix}{n}.png", p) for n, p in zip(names, pictures)]
    files += [(f"{prefix}{n}_outline.png", p) for n, p in outlines]
    rows = [pictures] + ([[p for _, p in outlines]] if outlines else [])
    files.append((f"{prefix}sheet.png", contact_sheet(rows)))
    paths = [os.path.join(out_dir, f) for f, _ in files]
    if not overwrite:
        existing = [p for p in paths if os.path.exists(p)]
        if existing:
            raise FileExistsError(f"{existing[0]}: already exists (pass --overwrite to replace it)")
    os.makedirs(out_dir, exist_ok=True)
    for path, (_, picture) in zip(paths, files):
        write_png(path, picture, overwrite=True)
    return paths


def dump_pose(evaluator, pose, out_dir, observed=None, images=None, visible=None,
              overwrite=False, prefix="overlap_"):
    """Render one pose with an :class:`~glpose.evaluator.Evaluator` and write its dumps.

    Parameters
    ----------
    evaluator : glpose.evaluator.Evaluator
    pose : (D,) array_like or Pose
        Eq. 8 vector (metres, radians).
    out_dir : str or os.PathLike
    observed : dict of str to (h, w) array or sequence in rig order, optional
        Observed masks (any size of the camera's aspect, see :func:`prepare_mask`); default
        empty masks (every model pixel shows as model-only).
    images : dict of str to image or sequence in rig order, optional
        Camera images for the outline pictures.
    visible : iterable of str, optional
        Visible body parts.

    Returns
    -------
    list of str
        As :func:`dump_overlaps`.
    """
    cams = evaluator.cameras
    names = [c.name for c in cams]
    masks = evaluator.render_masks(pose, visible)[0]
    model = [masks[i, : c.height, : c.width] for i, c in enumerate(cams)]
    if observed is None:
        obs = [np.zeros((c.height, c.width), bool) for c in cams]
    else:
        seq = [observed[n] for n in names] if isinstance(observed, dict) else list(observed)
        if len(seq) != len(cams):
            raise ValueError(f"expected {len(cams)} observed masks (cameras {names}), found "
                             f"{len(seq)}")
        obs = [prepare_mask(m, c.size, c.name) for m, c in zip(seq, cams)]
    if isinstance(images, dict):
        images = [images.get(n) for n in names]
    ignored = evaluator.ignore_masks
    if ignored is not None:
        ignored = [ignored[i, : c.height, : c.width] for i, c in enumerate(cams)]
    return dump_overlaps(out_dir, names, model, obs, images, overwrite, prefix, ignored)
