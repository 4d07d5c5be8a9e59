"""Tracking over a sequence (paper §VII: "some form of tracking, possibly with PSO").

The first frame is fitted with the ``combined`` schedule. Every next frame starts from the
previous pose: one 20-D PSO (``combined``'s 20-D step: w from 0.5, particle 0 at the previous
pose, the others Gaussian around it, N = 20) in a search box around it (root ±6 cm, angles ±15°
by default, clipped to the anatomical bounds), then a held compass search
(:class:`glpose.fitting.CompassStage`, steps from 2 % of that box, 250 evaluations at most).
When the fitted frame's mean IoU over the cameras falls below ``reinit_ratio`` times the IoU of
the last frame fitted from scratch, the frame is fitted again from scratch with ``combined`` (a
relative test: real silhouettes with legs and chairs never reach the IoU of synthetic ones).

Measured side by side (scripted runs of this Tracker with its stages swapped) against the
earlier schedule, the seven hierarchical stages again around the previous pose (N = 8,
w = 0.7) and then the 20-D step with N = 10: on the synthetic motion of
``benchmarks/tracking.py`` (16 frames) mean MPJPE 10.3 against 23.3 mm at 25 fps and 22.5
against 25.3 mm with the motion five times faster, at 270 and 453 against 1,018 and 1,120
evaluations per frame; on Utrecht frames 200:260:5 mean IoU 0.511 against 0.501 at 132
against 726 evaluations per frame, no re-fit in either.

The compass after the PSO (``benchmarks/tracking.py --frames 12``, side by side): mean MPJPE
11.2 -> 5.1 mm at 268 -> 541 evaluations per frame (a budget of 120: 7.7 mm at 404), and with
the motion five times faster (``--fps 5``) 21.7 -> 14.8 mm at 556 -> 751. Single-frame
``combined`` fits of the same frames: 6.3 and 5.4 mm at about 6,600 evaluations.

A still frame runs the compass alone: when the previous pose costs on this frame less than
``STILL_RISE`` (0.005) per camera more than it cost on its own frame (one evaluation), the
silhouettes have not moved away from it and the swarm is skipped. A motion the compass cannot
follow raises the cost on the next frame and brings the swarm back. The compass stops at steps
of 1 % of its box (``TRACK_MIN_STEP``; 0.4 % before). Measured side by side on 2026-12-17
(a script around this Tracker): Utrecht frames 100:161:1, where the subject sits still and
the rise stays within -0.008 to +0.02 over four cameras, 296 -> 119 evaluations per tracked
frame (the swarm skipped on all 60), 0.483 -> 0.30 s per frame after the first (2.1 -> 3.3
frames/s), mean IoU 0.5119 -> 0.5118, joints within 2 mm of the earlier track's. On the
synthetic motion the rise is 0.06-0.47 and no frame is skipped (``benchmarks/tracking.py
--frames 16``: 4.3 mm either way, 556 -> 513 evaluations from the compass's stop; with
``--fps 5`` 13.0 -> 12.5 mm). On the same motion slowed to 400 and 1,000 frames/s with clean
silhouettes, 14 of 15 frames skipped the swarm: mean MPJPE 4.3 -> 3.5 and 3.7 -> 4.2 mm at
346 -> 209 and 285 -> 166 evaluations per frame. Predicting the start by constant velocity
(measured, not kept): 4.3 -> 6.3 mm (3.9 mm with half the velocity) at 25 frames/s, and
13.0 -> 22.2 mm (15.6 mm) at 5 frames/s.
"""

import dataclasses
import time

import numpy as np

from .fitting import COMBINED_STEP, COMPASS, SEATED_COMBINED_STEP, SEATED_COMPASS, Fitter
from .pipeline import fit_silhouettes, search_bounds

TRACK_BOX_ROOT = 0.06  # metres: half-size of the root search box around the previous frame
TRACK_BOX_ANGLE = np.radians(15.0)  # radians: half-size of the angle search box
TRACK_MIN_STEP = 0.01  # the track compass stops below 1 % of the box: 1.2 mm, 0.3 degrees
STILL_RISE = 0.005  # per camera: a smaller rise of the previous pose's cost skips the swarm
# The local fit around the previous pose (module docstring): no hull screens (their uniform
# candidates would throw away the previous pose; a frame that needs them is re-fitted from
# scratch instead).
def track_stages(step, compass):
    """The local fit around the previous pose: the 20-D (28-D) PSO step, then the compass."""
    return (dataclasses.replace(step, n_changes=20),
            dataclasses.replace(compass, name="track compass", group="track compass",
                                budget=250, step=0.02, min_step=TRACK_MIN_STEP))


TRACK_STAGES = track_stages(COMBINED_STEP, COMPASS)
SEATED_TRACK_STAGES = track_stages(SEATED_COMBINED_STEP, SEATED_COMPASS)  # with legs
REINIT_RATIO = 0.85  # re-fit from scratch below this share of the reference mean IoU


def still_frame(rise, n_cameras, still_rise=STILL_RISE):
    """Whether a frame is still: the previous pose's cost on it exceeds that pose's cost on
    its own frame by less than ``still_rise`` per camera (module docstring)."""
    return bool(still_rise) and rise < still_rise * n_cameras


def tracking_bounds(previous, global_bounds, root=TRACK_BOX_ROOT, angle=TRACK_BOX_ANGLE):
    """(2, D) box around ``previous`` (D,), clipped to ``global_bounds`` (2, D)."""
    half = np.r_[np.full(3, root), np.full(len(previous) - 3, angle)]
    lo = np.maximum(previous - half, global_bounds[0])
    hi = np.minimum(previous + half, global_bounds[1])
    return np.stack([lo, np.maximum(hi, lo)])


def mean_iou(model_px, overlap_px, observed):
    union = np.asarray(model_px) + np.asarray(observed) - np.asarray(overlap_px)
    return float(np.mean(np.asarray(overlap_px) / np.maximum(union, 1)))


class Tracker:
    """Fits a sequence frame by frame (module docstring).

    Parameters
    ----------
    evaluator : glpose.evaluator.Evaluator
    model : glpose.body.BodyModel
    rig : glpose.calibration.Rig (pinhole)
    fitness : str
    seed : int
    progress : callable, optional (see :class:`glpose.fitting.Fitter`)
    reinit_ratio : float
    particles : int
    coarse : bool
        Whether a frame fitted from scratch (the first, and a reinitialised one) runs the
        coarse stages of ``combined`` at the coarse fidelity
        (:func:`glpose.pipeline.fit_silhouettes`); the tracked frames' stages run at the
        evaluator's own.
    still_rise : float
        A tracked frame on which the previous pose costs less than ``still_rise`` per camera
        more than it cost on its own frame skips the swarm and runs the compass alone
        (:func:`still_frame`); 0 runs the swarm on every frame.
    """

    def __init__(self, evaluator, model, rig, fitness="xor", seed=0, progress=None,
                 reinit_ratio=REINIT_RATIO, particles=10, coarse=False, still_rise=STILL_RISE):
        self.evaluator, self.model, self.rig = evaluator, model, rig
        self.fitness, self.seed, self.progress = fitness, seed, progress
        self.reinit_ratio, self.particles, self.coarse = reinit_ratio, particles, coarse
        self.still_rise = still_rise
        self.previous = None
        self.previous_cost = None  # the previous pose's cost on its own frame
        self.reference_iou = None
        self.frames_done = 0

    def restore(self, rows):
        """Continue after the frames of ``rows`` (result rows of earlier :meth:`fit_frame`
        calls, in order, as ``results.jsonl`` holds them): the next frame is fitted exactly
        as it would have been had this tracker fitted those frames itself.

        Uses each row's ``pose_vector`` (eq. 8, radians and metres, exact), ``cost``,
        ``reinitialised`` and per-camera pixel counts (the reference IoU of the last frame
        fitted from scratch).
        """
        if not rows:
            return
        scratch = [r for k, r in enumerate(rows) if k == 0 or r["reinitialised"]][-1]
        cams = [scratch["cameras"][c.name] for c in self.rig]
        self.reference_iou = mean_iou([c["model_pixels"] for c in cams],
                                      [c["overlap_pixels"] for c in cams],
                                      [c["silhouette_pixels"] for c in cams])
        self.previous = np.array(rows[-1]["pose_vector"], dtype=np.float64)
        self.previous_cost = float(rows[-1]["cost"])
        self.frames_done = len(rows)

    def fit_frame(self, masks, global_bounds=None, keypoints=None):
        """Fit one frame's masks (already undistorted, rig order); ``global_bounds`` is
        their :func:`glpose.pipeline.search_bounds` when already known, ``keypoints`` the
        frame's 2-D detections (:class:`glpose.keypoints.Keypoints`) where there are any.

        Returns
        -------
        fit : glpose.fitting.FitResult
        counts : (model (C,), overlap (C,))
        reinitialised : bool
        """
        self.evaluator.set_observed(masks)
        seed = self.seed + self.frames_done
        self.frames_done += 1
        if global_bounds is None:
            global_bounds = search_bounds(self.rig, masks, self.model, keypoints)
        if self.previous is not None:
            t0 = time.perf_counter()
            bounds = tracking_bounds(self.previous, global_bounds)
            fitter = Fitter(self.evaluator, self.model, bounds, self.fitness, self.particles,
                            seed, self.progress, keypoints=keypoints)
            stages = SEATED_TRACK_STAGES if self.model.skeleton.has_legs else TRACK_STAGES
            start = np.clip(self.previous, bounds[0], bounds[1])
            if self.still_rise and self.previous_cost is not None:
                rise = float(fitter.costs(start[None], fitter.whole)[0]) - self.previous_cost
                if still_frame(rise, len(self.evaluator.cameras), self.still_rise):
                    stages = stages[1:]  # the compass alone
            gate = fitter.evaluations  # the still test's evaluation, counted with the fit's
            fit = fitter.run_stages(stages, start)
            fit.evaluations += gate
            fit.quality = fitter.assess(fit.pose)
            fit.seconds = time.perf_counter() - t0
            iou = mean_iou(*fit.counts, self.evaluator.observed_pixels)
            if iou >= self.reinit_ratio * self.reference_iou:
                self.previous, self.previous_cost = fit.pose, float(fit.cost)
                return fit, fit.counts, False
            spent = fit.evaluations
        else:
            spent = 0
        fit, counts, _ = fit_silhouettes(self.evaluator, self.model, self.rig, masks, "combined",
                                         self.fitness, self.particles, seed, self.progress,
                                         bounds=global_bounds, coarse=self.coarse,
                                         keypoints=keypoints)
        fit.evaluations += spent
        self.previous, self.previous_cost = fit.pose, float(fit.cost)
        self.reference_iou = mean_iou(*counts, self.evaluator.observed_pixels)
        return fit, counts, self.frames_done > 1


SMOOTH_ORDER = 4  # Butterworth order (Pose2Sim's default; run twice by filtfilt)


def smooth_poses(poses, cutoff_hz, rate_hz, order=SMOOTH_ORDER):
    """Zero-phase low-pass Butterworth filter of DOF vectors (F, D) over time.

    ``scipy.signal.butter`` designs the filter (second-order sections) and
    ``scipy.signal.sosfiltfilt`` runs it forwards and backwards, so nothing lags (the
    response is the square of the filter's: -6 dB at the cutoff, order ``2 * order``).
    Angles are unwrapped first so that ±180° does not average to 0, and wrapped back to
    [-π, π) after. Short sequences get a shorter edge padding (``padlen = F - 1``); a
    single frame is returned as it is. Filtering the DOF rather than joint positions keeps
    every bone its length, so all motion outputs stay one skeleton.

    Parameters
    ----------
    poses : (F, D) array_like
        Radians / metres, eq. 8 order, frames equally spaced in time.
    cutoff_hz : float
        Cutoff frequency, Hz; below the Nyquist frequency ``rate_hz / 2``.
    rate_hz : float
        Frames per second of ``poses`` (the video rate over the ``--frames`` step).
    order : int

    Returns
    -------
    (F, D) float64
    """
    from scipy.signal import butter, sosfiltfilt

    poses = np.asarray(poses, float)
    cutoff_hz, rate_hz = float(cutoff_hz), float(rate_hz)
    if not (np.isfinite(rate_hz) and rate_hz > 0):
        raise ValueError(f"the frame rate must be a positive number, got {rate_hz}")
    if not (np.isfinite(cutoff_hz) and 0 < cutoff_hz < rate_hz / 2):
        raise ValueError(f"the smoothing cutoff must lie between 0 and the Nyquist frequency "
                         f"{rate_hz / 2:g} Hz (half of {rate_hz:g} frames/s), got {cutoff_hz:g}")
    if len(poses) < 2:
        return poses.copy()
    x = poses.copy()
    x[:, 3:] = np.unwrap(x[:, 3:], axis=0)
    sos = butter(order, cutoff_hz / (rate_hz / 2), output="sos")
    pad = 3 * (2 * len(sos) + 1)  # sosfiltfilt's default edge padding
    out = sosfiltfilt(sos, x, axis=0, padlen=min(pad, len(x) - 1))
    out[:, 3:] = (out[:, 3:] + np.pi) % (2 * np.pi) - np.pi
    return out
