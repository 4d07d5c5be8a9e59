"""Silhouette fitness functions over pixel counts (paper §V-C, eq. 9, and beyond).

All take per-particle, per-camera counts and return a **cost to minimise** (P,):

``paper``
    ``-E`` with ``E = sum_c overlap_c / T_c`` (eq. 9), ``T_c`` the observed silhouette's pixel
    count: 4 would be a perfect cover with four cameras. It only counts model pixels inside
    the silhouette, so it cannot tell a correct pose from a bigger or nearer one.
``xor``
    The normalised symmetric difference ``sum_c (model_c + T_c - 2 overlap_c) / T_c``: 0 for a
    perfect match; it also penalises model pixels outside the silhouette.
``iou``
    ``-sum_c overlap_c / (model_c + T_c - overlap_c)``: minus the summed intersection over
    union; -C for a perfect match.
"""

import cv2
import numpy as np


def paper(model, overlap, observed):
    """Eq. 9 as a cost: ``-sum_c overlap_c / T_c``."""
    return -(np.asarray(overlap, float) / _observed(observed)).sum(axis=1)


def xor(model, overlap, observed):
    """Normalised XOR: ``sum_c (model_c + T_c - 2 overlap_c) / T_c``."""
    T = _observed(observed)
    return ((np.asarray(model, float) + T - 2.0 * np.asarray(overlap, float)) / T).sum(axis=1)


def iou(model, overlap, observed):
    """Minus the summed IoU: ``-sum_c overlap_c / (model_c + T_c - overlap_c)``."""
    overlap = np.asarray(overlap, float)
    union = np.asarray(model, float) + _observed(observed) - overlap
    return -(overlap / np.maximum(union, 1.0)).sum(axis=1)


def _observed(observed):
    T = np.asarray(observed, float)
    if (T <= 0).any():
        raise ValueError("every camera needs a non-empty observed silhouette (T_c > 0)")
    return T[None, :]


FITNESSES = {"paper": paper, "xor": xor, "iou": iou}


def get_fitness(name):
    """The fitness function called ``name``; unknown names list the valid ones."""
    try:
        return FITNESSES[name]
    except KeyError:
        raise ValueError(f"unknown fitness {name!r}; valid: {', '.join(FITNESSES)}") from None


def per_camera_report(names, model, overlap, observed):
    """Per-camera figures for result files: overlap, model and silhouette pixels, IoU."""
    out = {}
    for name, m, o, t in zip(names, np.asarray(model).ravel(), np.asarray(overlap).ravel(),
                             np.asarray(observed).ravel()):
        union = m + t - o
        out[name] = {"overlap_pixels": int(o), "model_pixels": int(m),
                     "silhouette_pixels": int(t), "iou": float(o / union) if union else 0.0,
                     "precision": float(o / m) if m else 0.0, "recall": float(o / t) if t else 0.0}
    return out


# Below these a fit is flagged poor (quality_report). Chosen on the first 16 poses of
# benchmarks/random_rigs.py --seed 0, where the good fits (every joint within 50 mm) had mean
# IoU 0.907-0.934; the second seed is the check on unseen rigs. The part precision was 0.70
# until both seeds' 50 poses were counted: the good fits' lowest part precision was 0.82 on
# either seed, while 5 failures (an arm 108-607 mm off) had a part at 0.75-0.79 and went
# unflagged. At 0.80, chosen on seed 0 (6 -> 8 of 14 failures flagged) and checked on seed 1
# (13 -> 16 of 21), no good fit of either seed is flagged.
POOR_MEAN_IOU = 0.85  # mean over cameras of overlap / union
POOR_CAMERA_IOU = 0.60  # the worst camera's IoU
POOR_PART_PRECISION = 0.80  # share of a body part's model pixels inside the silhouette
MIN_PART_SHARE = 0.01  # parts adding less than this share of the body's pixels are not judged
# The outlines' mean distance (outline_distances): the cost set against what the silhouettes
# allow. Pixels (model XOR silhouette) over the silhouette's outline length is the mean
# distance between the two outlines, in pixels of the evaluated image; over the evaluator's
# scale, in pixels of the camera's own image. On the 150 poses of benchmarks/random_rigs.py
# seeds 0-2 (1.5 px boundary damage, scale 1/2) the good fits' mean over the cameras was
# 1.04-2.08 px (median 1.23; the same poses evaluated at scales 1/4 and 1: medians 1.29 and
# 1.21), the failures' median 2.38; above 2.0 px, of the fits the rules above pass, were 5
# failures (a facing half round on 4) and 1 of the 97 good fits. Chosen on all three seeds.
POOR_OUTLINE_PX = 2.0
# A fit the rules above pass is *doubtful* where its outlines lie more than DOUBTFUL_OUTLINE_PX
# apart on average (outline_distances): reported and warned about, and acted on after the
# fit's polish (Fitter.recover(doubtful=True), with what the budget left). The failures no
# poor rule sees are mostly near misses (the worst joint 52-140 mm off, a shoulder or a
# wrist) whose silhouettes are explained almost as well as a good fit's.
# The outline distance is the IoU's shortfall set against the silhouette's outline, so a small
# or slender silhouette, which boundary damage alone keeps far from IoU 1, is not held to a
# large one's figure: on benchmarks/random_rigs.py seeds 0-5 (2026-12-23, 300 fits, 248 not
# poor, 19 of them failures) it separates those failures from the good fits better than the
# mean IoU does (area under the ROC curve 0.905 against 0.824). Between the good fits' usual
# 1.2-1.4 px (1.5 px damage) and the poor line of POOR_OUTLINE_PX, 1.5 px with the piece rule
# below held 59 of the 65 failures and 18 of the 235 good fits (a mean IoU under 0.895 in its
# place: 60 and 27). Chosen there, before seeds 6 and 7 were run (ARCHITECTURE.md, "Doubtful
# fits").
DOUBTFUL_OUTLINE_PX = 1.5
# A report without the silhouettes' outlines (quality_report(outline=None)) is doubtful below
# this mean IoU instead: the rule of 2026-12-18, chosen on random_rigs.py seeds 0 and 1 (a mean
# IoU of at most 0.894 held 5 of the 7 failures no poor rule saw and 4 of the 77 good fits).
DOUBTFUL_MEAN_IOU = 0.895
# A fit the poor rules pass is also *doubtful* where a piece of silhouette is left unexplained, or a
# piece of model lies outside the silhouette, thicker than the outlines' own disagreement: what is
# left of model XOR silhouette after a morphological opening by a disc of radius RESIDUAL_OPEN_PX
# pixels of the camera's image (residual_pieces). The boundary damage, holes and the model's
# mismatch leave bands and blobs a few pixels wide, which the opening removes; a limb in the wrong
# place leaves pieces as wide as the limb. The largest 8-connected piece of either kind, as a share
# of the camera's silhouette, in the camera where it is largest, is reported (``residual_share``);
# above DOUBTFUL_RESIDUAL_SHARE the fit is doubtful. Chosen on benchmarks/random_rigs.py seeds 0-2
# (2026-12-23; 150 fits, 37 failures; seed 3 was looked at once, with a 4 px opening, before 6 px
# was chosen; seeds 4 and 5 not at all): at 6 px the true poses leave no piece in any camera (at 4
# px, 6 of 150 do, up to 7 % of a silhouette: a hole of the damage) and the good fits at most 0.4 %;
# with the IoU rule above, the warning then marks 35 of the 37 failures (33 without) and the same 9
# of the 113 good fits. On seeds 3-5: 22 -> 25 of the 28 failures, 17 -> 18 of the 122 good fits
# (ARCHITECTURE.md, "Doubtful fits").
RESIDUAL_OPEN_PX = 6.0
DOUBTFUL_RESIDUAL_SHARE = 0.005


# An arm the silhouettes barely place (Fitter.arm_slack): the fitted arm moved so that the
# farthest of its shoulder, elbow and wrist goes ARM_PROBE_MM away, along each of
# ARM_PROBE_MOVES fixed directions of its clavicle's, shoulder's and elbow's DOF, and the
# cheapest of those poses' XOR costs set against the fit's: its rise over the fit's cost is the
# arm's *slack*. A good fit's arms are pinned by the outlines (median slack 0.38 on
# benchmarks/random_rigs.py seeds 12-21); an arm whose silhouette a pose 60-100 mm away
# explains about as well is not, and those are the near misses the outline rules miss. Below
# DOUBTFUL_ARM_SLACK a fit the poor rules pass is doubtful: a warning only, measured on the
# final pose, after every step that acts on a doubt. Chosen on the 500 fits of seeds 12-21
# (2026-12-25): with the rules above the warning then marks 27 of the 28 failures (24 without)
# and 18 of the 472 good fits (15 without), flat from 0.08 to 0.13; 24 moves an arm in place of
# 64 missed more (25 of 28 at 0.10-0.15: the cheapest of few directions is a noisy figure).
# On seeds 22 and 23 (recorded fits, looked at while probes were compared): 7 of 10 failures
# (6 without), 8 of the 90 good fits (5 without); on seeds 24 and 25, fitted after the rule was
# chosen: 11 of 13 failures (6 of 12 without), 4 of 87 good fits. ARCHITECTURE.md, "The arms'
# slack".
ARM_PROBE_MM = 80.0
ARM_PROBE_MOVES = 64
DOUBTFUL_ARM_SLACK = 0.10


def with_arm_slack(quality, slack):
    """``quality`` (:func:`quality_report`) with ``slack`` (arm name -> the cost rise of that
    arm's cheapest probe move over the fit's cost: ``Fitter.arm_slack``) as ``arm_slack``,
    and a doubt for every arm below :data:`DOUBTFUL_ARM_SLACK` in a fit that is not poor.
    Returns a new dict."""
    out = {**quality, "arm_slack": {k: float(v) for k, v in slack.items()},
           "doubts": list(quality.get("doubts", []))}
    if not out.get("poor"):
        for arm, v in slack.items():
            if v < DOUBTFUL_ARM_SLACK:
                out["doubts"].append(
                    f"the {arm} arm moved {ARM_PROBE_MM:.0f} mm costs only {v:.0%} more: "
                    "the silhouettes barely place it")
        out["doubtful"] = bool(out["doubts"])
    return out


# Outline pixels (a pixel with one of its 8 neighbours outside) per unit length of an edge
# at angle t are |cos t| + |sin t|, 4 / pi on average over the angles: a length per pixel of pi / 4.
OUTLINE_PIXEL_LENGTH = np.pi / 4


def outline_distances(model, overlap, observed, outline, scale=1.0):
    """(C,) mean distance, in pixels of each camera's own image, between the model's outline
    and the silhouette's: ``(model XOR silhouette) / L / scale``, with ``L`` the silhouette's
    outline length, ``outline`` (C,) its outline pixels at the evaluated resolution
    (:attr:`Evaluator.observed_outline`) times :data:`OUTLINE_PIXEL_LENGTH`, and ``scale``
    that resolution's share of the camera's. A band of width ``d`` along an outline of length
    ``L`` covers ``d * L`` pixels, so a model whose outline lies everywhere ``d`` pixels off
    the silhouette's scores ``d``; a limb in the wrong place adds its area twice over."""
    m, o, t = (np.asarray(a, float) for a in (model, overlap, observed))
    length = OUTLINE_PIXEL_LENGTH * np.maximum(np.asarray(outline, float), 1.0)
    return (m + t - 2.0 * o) / length / float(scale)


def residual_pieces(model_masks, observed_masks, ignored=None, scale=1.0,
                    radius_px=RESIDUAL_OPEN_PX):
    """The largest piece of silhouette a pose leaves unexplained, and of model outside the
    silhouette, in each camera (see :data:`DOUBTFUL_RESIDUAL_SHARE`).

    Parameters
    ----------
    model_masks, observed_masks : sequence of (h, w) bool
        Per camera, the model's silhouette and the observed one, at the evaluated resolution.
    ignored : sequence of (h, w) bool or None, optional
        Pixels neither kind counts (:meth:`glpose.evaluator.Evaluator.set_ignored`).
    scale : float
        The evaluated resolution's share of the cameras' own.
    radius_px : float
        The opening disc's radius in pixels of the camera's image (at least 1 pixel at the
        evaluated resolution).

    Returns
    -------
    (C, 2) float
        Per camera, the largest 8-connected piece of (silhouette and not model) and of (model
        and not silhouette) that an opening by the disc leaves, each over the camera's
        silhouette pixels (ignored pixels left out).
    """
    r = max(1, int(round(radius_px * scale)))
    disc = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * r + 1, 2 * r + 1))
    out = np.zeros((len(model_masks), 2))
    for c, (m, o) in enumerate(zip(model_masks, observed_masks)):
        m, o = np.asarray(m, bool), np.asarray(o, bool)
        keep = ~np.asarray(ignored[c], bool) if ignored is not None else np.ones_like(o)
        total = max(int((o & keep).sum()), 1)
        for k, piece in enumerate((o & ~m & keep, m & ~o & keep)):
            opened = cv2.morphologyEx(piece.astype(np.uint8), cv2.MORPH_OPEN, disc)
            n, _, stats, _ = cv2.connectedComponentsWithStats(opened, connectivity=8)
            out[c, k] = stats[1:, cv2.CC_STAT_AREA].max() / total if n > 1 else 0.0
    return out


def quality_report(names, model, overlap, observed, parts, part_model, part_overlap,
                   outline=None, scale=1.0, pieces=None):
    """How well a fitted pose explains the silhouettes, without ground truth.

    Parameters
    ----------
    names : sequence of str
        Camera names (C,).
    model, overlap, observed : (C,) array_like
        Pixel counts of the whole body: model, model AND observed, observed (``T_c``).
    parts : sequence of str
        Body part names (K,).
    part_model, part_overlap : (K, C) array_like
        The same counts with only that part drawn.
    outline : (C,) array_like, optional
        The silhouettes' outline pixels at the evaluated resolution; with it the report has
        ``outline_px`` (:func:`outline_distances`, their mean over the cameras) and
        ``outline_px_cameras`` (by camera name); a mean above :data:`POOR_OUTLINE_PX`
        makes the fit poor, one above :data:`DOUBTFUL_OUTLINE_PX` a fit that is not poor
        doubtful. Without it, a mean IoU under :data:`DOUBTFUL_MEAN_IOU` does.
    scale : float
        The evaluated resolution's share of the cameras' (for ``outline``).
    pieces : (C, 2) array_like, optional
        :func:`residual_pieces` of the pose; with it the report has ``residual_share`` (the
        largest, of either kind in any camera), ``residual_kind`` and ``residual_camera``
        (None where no piece is left), and a share above :data:`DOUBTFUL_RESIDUAL_SHARE`
        makes a fit that is not poor doubtful.

    Returns
    -------
    dict
        ``score`` (mean IoU over the cameras, 0..1), ``worst_camera`` and its ``iou``,
        ``precision`` (model pixels inside the silhouette) and ``recall`` (silhouette pixels
        explained) over all cameras, ``parts`` (each part's precision: a limb outside the
        silhouettes scores low; None for a part adding under :data:`MIN_PART_SHARE` of the
        body's pixels, hidden behind others), ``poor`` (bool) and ``reasons`` (why). A limb
        hidden in every camera makes a fit poor: on random rigs it happened only to fits
        whose arm had settled inside the torso while the silhouettes showed it elsewhere.
    """
    m, o, t = (np.asarray(a, float) for a in (model, overlap, observed))
    iou = o / np.maximum(m + t - o, 1.0)
    pm, po = np.asarray(part_model, float), np.asarray(part_overlap, float)
    seen = MIN_PART_SHARE * max(m.sum(), 1.0)  # a part adding less is hidden: not judged
    precision = {p: float(np.clip(po[k].sum() / pm[k].sum(), 0.0, 1.0))
                 if pm[k].sum() >= seen else None for k, p in enumerate(parts)}
    worst = int(np.argmin(iou))
    reasons = []
    if iou.mean() < POOR_MEAN_IOU:
        reasons.append(f"mean IoU {iou.mean():.2f} < {POOR_MEAN_IOU}")
    if iou[worst] < POOR_CAMERA_IOU:
        reasons.append(f"camera {names[worst]} IoU {iou[worst]:.2f} < {POOR_CAMERA_IOU}")
    for p, v in precision.items():
        if v is not None and v < POOR_PART_PRECISION:
            reasons.append(f"{p} precision {v:.2f} < {POOR_PART_PRECISION}")
        elif v is None and p != "torso":  # a limb no camera sees: tucked into the body
            reasons.append(f"{p} hidden in every camera (adds under {MIN_PART_SHARE:.0%} "
                           "of the body's pixels)")
    extra = {}
    if outline is not None:
        distance = outline_distances(m, o, t, outline, scale)
        if distance.mean() > POOR_OUTLINE_PX:
            reasons.append(f"outlines {distance.mean():.1f} px apart on average > "
                           f"{POOR_OUTLINE_PX} px")
        extra = {"outline_px": float(distance.mean()),
                 "outline_px_cameras": {n: float(d) for n, d in zip(names, distance)}}
    doubts = []
    if not reasons and outline is not None and extra["outline_px"] > DOUBTFUL_OUTLINE_PX:
        doubts.append(f"outlines {extra['outline_px']:.2f} px apart on average > "
                      f"{DOUBTFUL_OUTLINE_PX} px")
    elif not reasons and outline is None and iou.mean() < DOUBTFUL_MEAN_IOU:
        doubts.append(f"mean IoU {iou.mean():.2f} < {DOUBTFUL_MEAN_IOU}")
    if pieces is not None:
        pieces = np.asarray(pieces, float)
        c, k = np.unravel_index(int(np.argmax(pieces)), pieces.shape)
        kind = ("silhouette left unexplained", "model outside the silhouette")[k]
        left = pieces[c, k] > 0  # kind and camera only for a piece that is there
        extra.update(residual_share=float(pieces[c, k]), residual_kind=kind if left else None,
                     residual_camera=names[c] if left else None)
        if not reasons and pieces[c, k] > DOUBTFUL_RESIDUAL_SHARE:
            doubts.append(f"a piece of {kind} in camera {names[c]}, "
                          f"{pieces[c, k]:.1%} of its silhouette")
    return {"score": float(iou.mean()), "worst_camera": names[worst],
            "worst_camera_iou": float(iou[worst]),
            "precision": float(o.sum() / max(m.sum(), 1.0)),
            "recall": float(o.sum() / max(t.sum(), 1.0)), **extra,
            "parts": precision, "poor": bool(reasons), "reasons": reasons,
            "doubtful": bool(doubts), "doubts": doubts}


def quality_warning(quality):
    """The warning line for a fit's :func:`quality_report` (without a frame or file name),
    or None for a fit that is neither poor nor doubtful (or has no report)."""
    if not quality:
        return None
    if quality.get("poor"):
        return (f"the fit looks poor ({'; '.join(quality['reasons'])}): check the overlap "
                "pictures before using it")
    if quality.get("doubtful"):
        return (f"the fit may be wrong ({'; '.join(quality['doubts'])}: between a poor fit and a "
                "good one): check the overlap pictures")
    return None
