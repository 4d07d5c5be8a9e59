"""Does each camera's calibration agree with the others? (``glpose calib check``)

A calibrated rig makes one promise that silhouettes can test: the visual hull carved from all
cameras but one, projected into that one, covers its silhouette. A camera whose pose, focal
length or principal point is off sees its silhouette shifted or scaled against that
projection, and a user should learn *which* camera disagrees before fitting anything.

For each camera ``c`` and each frame: carve the voxel hull of the other cameras' silhouettes
(:func:`glpose.hull.visual_hull`), splat its voxels into ``c`` (each a disk of half the
voxel's projected size), and compare the splat with ``c``'s silhouette: precision (the share
of the splat on the silhouette), recall (the share of the silhouette the splat covers) and
IoU. Then search the similarity that aligns them best: a scale about the silhouette's
centroid (:data:`SCALES`) and, for each scale, every shift within :data:`MAX_SHIFT_PX` pixels
at once by FFT cross-correlation; the overlaps of all frames are summed, so the one shift and
scale that best explain every frame are reported. A consistent camera's best shift is a pixel
or two; a camera that disagrees stands out by its shift (measured: a principal point 8 px off
is found 7 px off, the consistent cameras within 1 px, except the one that shares most of its
view, which shows the opposite shift through the hull the wrong camera helped carve).

A hull of fewer cameras is larger than the body ("ghost" volumes), so a camera's recall is
the meaningful figure and precision is low everywhere with few cameras; compare cameras with
each other rather than against a fixed threshold.
"""

import cv2
import numpy as np

from .hull import splat, visual_hull

VOXEL = 0.02  # metres: hull voxel size of the check
MAX_SHIFT_PX = 30  # pixels: the largest shift searched (each way)
SCALES = tuple(np.round(np.arange(0.80, 1.1001, 0.02), 2))  # scales searched about the centroid


def _scaled(mask, scale, centre):
    """``mask`` (h, w) float scaled by ``scale`` about ``centre`` (u, v), nearest pixel."""
    if scale == 1.0:
        return mask
    cu, cv = centre
    M = np.array([[scale, 0.0, (1 - scale) * cu], [0.0, scale, (1 - scale) * cv]])
    h, w = mask.shape
    return cv2.warpAffine(mask, M, (w, h), flags=cv2.INTER_NEAREST)


def _spectrum(a, r):
    """The zero-padded FFT of an image (h, w) for :func:`_correlation` with shifts up to r."""
    h, w = a.shape
    return np.fft.rfft2(a, (h + r, w + r))


def _correlation(fa, b, r):
    """``out[dy + r, dx + r] = sum_x a(x) b(x - d)`` for shifts ``|dx|, |dy| <= r`` (FFT), with
    ``fa = _spectrum(a, r)`` (computed once per silhouette, for every scale of ``b``)."""
    h, w = b.shape
    H, W = h + r, w + r
    fb = np.fft.rfft2(b, (H, W))
    full = np.fft.irfft2(fa * np.conj(fb), (H, W))  # circular: index d mod (H, W)
    rows = np.r_[H - r : H, 0 : r + 1]
    cols = np.r_[W - r : W, 0 : r + 1]
    return np.round(full[np.ix_(rows, cols)])


def check_rig(rig, frames, voxel=VOXEL, max_shift=MAX_SHIFT_PX, scales=SCALES, ignore=None):
    """The calibration check (module docstring) over several frames.

    Parameters
    ----------
    rig : glpose.calibration.Rig
        Pinhole cameras (masks already undistorted), at least three.
    frames : list of list of (h, w) bool
        Per frame, one silhouette per camera in rig order.
    ignore : list of (h, w) bool, optional
        Per camera, pixels left out of its scores (``--ignore-masks``, as
        :class:`glpose.pipeline.MaskPreparation` prepares them): there neither its silhouette
        nor the others' hull counts. The silhouettes should already hold them (the hull of
        the others keeps what they may hide).

    Returns
    -------
    dict of {camera name: dict}
        ``precision``, ``recall`` and ``iou`` of the other cameras' hull against the camera's
        silhouette (pixels summed over frames), the best ``shift_px`` ``[dx, dy]`` (moving the
        hull's projection onto the silhouette; +x right, +y down) and ``scale`` (about the
        silhouette's centroid), the ``aligned_iou`` there, the best shift at scale 1
        (``shift_at_scale_1_px``; the scale search can trade shift for the hull's ghost
        volumes), and ``frames`` used.
    """
    if len(rig) < 3:
        raise ValueError("a calibration check needs at least three cameras (a hull of the "
                         "other two, or more, for each)")
    report = {}
    for c, camera in enumerate(rig):
        others = [k for k in range(len(rig)) if k != c]
        sub = type(rig)([rig[k] for k in others], up=rig.up, source=rig.source)
        totals = {s: None for s in scales}
        area = {s: 0.0 for s in scales}
        sil_total = hit = drawn = used = 0
        keep = True if ignore is None else ~np.asarray(ignore[c], bool)
        for masks in frames:
            sil = np.asarray(masks[c], bool) & keep
            if not sil.any():
                continue
            hull = visual_hull(sub, [masks[k] for k in others], voxel=voxel)
            if len(hull) < 10:
                continue
            proj = splat(camera, hull, 0.5 * voxel, sil.shape) & keep
            used += 1
            sil_total += sil.sum()
            hit += (sil & proj).sum()
            drawn += proj.sum()
            vs, us = np.nonzero(sil)
            centre = (us.mean(), vs.mean())
            fa = _spectrum(sil.astype(np.float64), max_shift)
            for s in scales:
                b = _scaled(proj.astype(np.float32), s, centre).astype(np.float64)
                corr = _correlation(fa, b, max_shift)
                totals[s] = corr if totals[s] is None else totals[s] + corr
                area[s] += b.sum()
        if not used:
            report[camera.name] = {"frames": 0, "precision": None, "recall": None, "iou": None,
                                   "shift_px": None, "scale": None, "aligned_iou": None,
                                   "shift_at_scale_1_px": None}
            continue
        best, plain = None, None
        for s in scales:
            iou = totals[s] / np.maximum(sil_total + area[s] - totals[s], 1)
            dy, dx = np.unravel_index(int(np.argmax(iou)), iou.shape)
            found = (float(iou[dy, dx]), float(s), int(dx) - max_shift, int(dy) - max_shift)
            if best is None or found[0] > best[0]:
                best = found
            if s == 1.0:
                plain = found
        report[camera.name] = {
            "frames": used,
            "precision": float(hit / max(drawn, 1)),
            "recall": float(hit / max(sil_total, 1)),
            "iou": float(hit / max(sil_total + drawn - hit, 1)),
            "shift_px": [best[2], best[3]], "scale": best[1], "aligned_iou": best[0],
            "shift_at_scale_1_px": [plain[2], plain[3]] if plain else None,
        }
    return report


def describe(report):
    """The report as a table, one camera per line, and how to read it."""
    lines = [f"{'camera':<12} {'frames':>6} {'recall':>7} {'precision':>9} {'IoU':>6} "
             f"{'shift px':>10} {'scale':>6} {'aligned IoU':>11} {'shift at scale 1':>16}"]
    for name, r in report.items():
        if not r["frames"]:
            lines.append(f"{name:<12} {0:>6}  (no usable frame: empty silhouette or hull)")
            continue
        shift = f"{r['shift_px'][0]:+d},{r['shift_px'][1]:+d}"
        plain = r["shift_at_scale_1_px"]
        plain = f"{plain[0]:+d},{plain[1]:+d}" if plain else "-"
        lines.append(f"{name:<12} {r['frames']:>6} {r['recall']:>7.3f} {r['precision']:>9.3f} "
                     f"{r['iou']:>6.3f} {shift:>10} {r['scale']:>6.2f} {r['aligned_iou']:>11.3f} "
                     f"{plain:>16}")
    lines.append("The hull of fewer cameras is larger than the body, so every camera's best "
                 "scale is below 1 and its precision low: compare the cameras with each other. "
                 "A camera that is off also moves the hulls it helps carve: the cameras it "
                 "shares a view with show a smaller opposite shift.")
    return "\n".join(lines)
