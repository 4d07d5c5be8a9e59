"""From silhouettes to a pose: the steps shared by ``glpose fit``, ``demo`` and the benchmarks."""

import dataclasses
import os
import time

import numpy as np

from . import __version__
from .body import DEFAULT_LEVEL
from .errors import InputError
from .fitness import per_camera_report
from .fitting import Fitter, get_schedule
from .hull import SilhouetteTest, crop_to_upper_body, hips_box, root_bounds
from .segment import load_ignore_mask, load_mask
from .skeleton import SEATED, Pose, dof_bounds


@dataclasses.dataclass(kw_only=True)
class FitOptions:
    """The options every command that fits poses shares (``fit``, ``track``, ``shape``), as
    plain values: ``calib`` a calibration :func:`glpose.calibration.load_rig` reads (its
    ``units`` and image ``size`` when the file does not say), ``up`` a world direction
    (default the rig's, else +z), ``shape`` a shape JSON file (default an average adult), and
    the fit itself: the ``body`` model (``"upper"``, the paper's 20 DOF; ``"seated"``, with
    legs, 28 DOF), schedule ``method``, ``fitness``, swarm size ``particles``, ``seed``,
    evaluator ``scale`` and subdivision ``level``, and ``coarse``, whether the schedule's
    coarse stages run at the coarse fidelity (:func:`fit_silhouettes`), and ``ignore_masks``, a
    folder of ``<camera>.png`` masks of the pixels no fit judges (:func:`load_ignore_masks`).
    :class:`glpose.fitframe.FitSettings` and :class:`glpose.sequence.TrackSettings` add what
    each command reads and writes."""

    calib: str
    units: str = None
    size: tuple = None
    up: tuple = None
    shape: str = None
    body: str = "upper"
    method: str = "combined"
    fitness: str = "xor"
    particles: int = 10
    seed: int = 0
    scale: float = 0.5
    level: int = DEFAULT_LEVEL
    coarse: bool = False
    ignore_masks: str = None


def check_fit_options(options, crop=False):
    """Refuse, before any work, fit options that contradict each other: a schedule the body
    has no form of (the paper's experiments ``paper-*`` fit the paper's upper body only)
    and a crop below the waist (``crop``) of the seated body, whose legs are what it explains.

    Raises
    ------
    InputError
    """
    try:
        get_schedule(options.method, options.body)
    except (KeyError, ValueError) as exc:
        raise InputError(f"--method/--body: {str(exc).strip(chr(39))}") from None
    if crop and options.body != "upper":
        raise InputError(f"--crop removes what lies below the waist, which the {options.body} "
                         "body explains with its legs; leave --crop out")


def load_masks(folder, rig):
    """Binary masks (h, w) bool in rig order from ``folder/<camera name>.png``.

    Raises
    ------
    InputError
        If a camera's PNG is missing or unreadable, its size differs from the camera's, or it
        is empty, all white or inverted (:func:`glpose.segment.silhouette_problem`).
    """
    if not os.path.isdir(folder):
        raise InputError("mask folder not found", folder)
    masks = []
    for camera in rig:
        path = os.path.join(folder, f"{camera.name}.png")
        if not os.path.exists(path):
            raise InputError(f"no mask for camera {camera.name!r} (expected one PNG per camera: "
                             f"{', '.join(n + '.png' for n in rig.names)})", path)
        masks.append(load_mask(path, camera, require_person=True))
    return masks


def ignore_mask_files(folder, rig):
    """``{camera name: path}`` of the ignore masks in ``folder`` (:func:`load_ignore_masks`).

    Raises
    ------
    InputError
        If the folder is missing or holds no PNG, or a PNG is named for no camera of the rig.
    """
    if not os.path.isdir(folder):
        raise InputError("ignore-mask folder not found", folder)
    files = sorted(p for p in os.listdir(folder) if p.lower().endswith(".png"))
    if not files:
        raise InputError("no <camera>.png ignore masks in this folder (cameras: "
                         f"{', '.join(rig.names)})", folder)
    out = {}
    for name in files:
        path = os.path.join(folder, name)
        if name[:-4] not in rig.names:
            raise InputError(f"an ignore mask named for no camera of the rig (cameras: "
                             f"{', '.join(rig.names)})", path)
        out[name[:-4]] = path
    return out


def load_ignore_masks(folder, rig):
    """``{camera name: (h, w) bool}`` from ``folder/<camera name>.png`` (white = ignored:
    :meth:`glpose.evaluator.Evaluator.set_ignored`), one file per camera that has anything to
    ignore: a camera without a file ignores nothing; None for ``folder`` None. A static rig's
    mask is painted once, as motion-capture systems mask what their cameras see that is not
    the subject.

    Raises
    ------
    InputError
        If the folder is missing or holds no PNG, a PNG is named for no camera of the rig, a
        file is unreadable or of another size than its camera's image, or it ignores the
        whole image.
    """
    if folder is None:
        return None
    cameras = {c.name: c for c in rig}
    return {name: load_ignore_mask(path, cameras[name])
            for name, path in ignore_mask_files(folder, rig).items()}


def search_bounds(rig, masks, model, keypoints=None):
    """(2, D) search box of the model's skeleton: the anatomical angle ranges (the torso's
    facing ``beta0`` over the full circle: no assumption about where the cameras stand) and
    the root box from the silhouettes' visual hull, widened to the 2-D keypoints' hips where
    ``keypoints`` (:class:`glpose.keypoints.Keypoints`) are given
    (:func:`keypoint_root_bounds`)."""
    lo, hi = root_bounds(rig, masks, model.shape, model.up, legs=model.skeleton.has_legs)
    return keypoint_root_bounds(dof_bounds(lo, hi, model.skeleton), rig, masks, model,
                                keypoints)


def keypoint_root_bounds(bounds, rig, masks, model, keypoints):
    """``bounds`` (2, D) with the root's box joined to :func:`glpose.hull.hips_box` where the
    hips the keypoints triangulate inside the silhouettes (``masks``, in ``rig``'s cameras)
    put an upright torso's root (``hip_drop`` above them) outside it; ``bounds`` itself
    where they put it inside, where ``keypoints`` is None or where they place no hips. The
    box only grows, and only where the two cues disagree: joined always, it grew the box of
    nearly every fit, moved almost every pose a little and mended nothing (30 -> 29 of 32
    within 50 mm on the seated benchmark; ``docs/ARCHITECTURE.md``, "2-D keypoints")."""
    hips = None if keypoints is None else keypoints.hip_centre(SilhouetteTest(rig, masks))
    if hips is None:
        return bounds
    up = np.asarray(model.up, float) / np.linalg.norm(model.up)
    root = hips + model.shape.hip_drop * up
    if np.all((bounds[0, :3] <= root) & (root <= bounds[1, :3])):
        return bounds
    lo, hi = hips_box(hips, model.shape, model.up)
    out = np.array(bounds, dtype=np.float64)
    out[0, :3], out[1, :3] = np.minimum(out[0, :3], lo), np.maximum(out[1, :3], hi)
    return out


def fit_silhouettes(evaluator, model, rig, masks, method="combined", fitness="xor",
                    particles=10, seed=0, progress=None, batched=True, bounds=None,
                    start_pose=None, coarse=False, attempts=1, keypoints=None):
    """Fit the model to observed masks already set on ``evaluator``. With ``coarse``, a
    schedule's coarse stages (:func:`glpose.fitting.coarse_stages`: ``combined`` up to its
    last compass) run on :func:`coarse_evaluator`, one subdivision level down at half the
    scale; by default every stage runs at the evaluator's own fidelity. A ``combined`` fit
    ends with a compass at the cameras' own resolution (:func:`fine_evaluator`) where the
    evaluator's scale is below 1. ``attempts``: how
    many times a fit that stays poor is fitted from scratch in all
    (:class:`glpose.fitting.Fitter`). ``keypoints``: the frame's 2-D detections
    (:class:`glpose.keypoints.Keypoints`), a cost term beside the silhouettes.

    Returns
    -------
    fit : glpose.fitting.FitResult
    counts : (model (C,), overlap (C,)) pixel counts of the final pose, all parts visible
    bounds : (2, D) the search box used
    """
    bounds = search_bounds(rig, masks, model, keypoints) if bounds is None else bounds
    t0 = time.perf_counter()
    second = coarse_evaluator(evaluator, masks, method, model.body) if coarse else None
    fine = None
    try:
        fine = fine_evaluator(evaluator, masks, method, model.body)
        fitter = Fitter(evaluator, model, bounds, fitness=fitness, n_particles=particles,
                        seed=seed, progress=progress, hull=SilhouetteTest(rig, masks),
                        coarse=second, attempts=attempts, fine=fine, keypoints=keypoints)
        fit = fitter.fit(method, start_pose=start_pose, batched=batched)
    finally:
        for other in (second, fine):
            if other is not None:
                other.release()
    fit.seconds = time.perf_counter() - t0
    return fit, fit.counts, bounds


def coarse_evaluator(evaluator, masks, method, body="upper"):
    """The evaluator of a schedule's coarse stages (``Fitter(coarse=...)``):
    ``evaluator.coarser(masks)`` when the schedule ``method`` of the ``body`` has stages
    marked coarse, else None. The caller releases it."""
    if not any(s.coarse for s in get_schedule(method, body)):
        return None
    return evaluator.coarser(masks)


def fine_evaluator(evaluator, masks, method, body="upper"):
    """The evaluator of a fit's fine compass (``Fitter(fine=...)``,
    :meth:`glpose.fitting.Fitter.fine_compass`): ``evaluator.finer(masks)`` when the schedule
    ``method`` of the ``body`` screens its starts (``combined``: the schedules that recover
    and polish), else None (the paper's schedules). The caller releases it."""
    if not any(s.screen for s in get_schedule(method, body)):
        return None
    return evaluator.finer(masks)


def result_dict(fit, model, rig, counts, observed, method, fitness, seed, scale, **extra):
    """The ``glpose fit`` result layout (JSON-ready)."""
    pose = Pose(fit.pose)
    joints = model.joint_positions(fit.pose)
    m, o = counts
    T = np.asarray(observed, float)
    return {
        "glpose_version": __version__,
        "method": method,
        "fitness": fitness,
        "cost": fit.cost,
        "paper_fitness": float(-(np.asarray(o) / T).sum()),  # -E of eq. 9, as the paper reports
        "units": {"dof": "degrees; root_x/y/z in metres", "joints": "metres"},
        "dof": pose.to_dict(),
        "body": model.body,
        "joints": {n: [float(c) for c in p] for n, p in zip(model.skeleton.joint_names, joints)},
        "cameras": per_camera_report(rig.names, m, o, observed),
        "evaluations": int(fit.evaluations),
        "coarse_evaluations": int(fit.coarse_evaluations),
        "fine_evaluations": int(fit.fine_evaluations),
        "seconds": float(fit.seconds),
        "seed": seed,
        "scale": scale,
        "quality": fit.quality,
        "facing_hypotheses": list(fit.hypotheses),
        "restarts": list(fit.restarts),
        "polish": list(fit.polish),
        "fine": fit.fine,
        "attempts": list(fit.attempts),
        "stages": [{"name": r.stage, "iterations": int(r.iterations),
                    "evaluations": int(r.evaluations), "best_cost": float(r.best_cost),
                    "coarse": bool(r.coarse),
                    "hit_iteration_cap": bool(r.hit_iteration_cap)} for r in fit.stages],
        **extra,
    }


def mpjpe(joints, truth):
    """Mean per-joint position error and per-joint errors, millimetres.

    Parameters
    ----------
    joints, truth : (J, 3) metres (12 joints, or 18 with the seated body's legs)
    """
    err = 1000.0 * np.linalg.norm(np.asarray(joints) - np.asarray(truth), axis=-1)
    return float(err.mean()), {n: float(e) for n, e in zip(SEATED.joint_names, err)}


class MaskPreparation:
    """The one owner of how observed silhouettes become the masks a fit takes (``fit``,
    ``track``, ``shape``): each camera's mask is undistorted into its pinhole twin
    (:class:`glpose.undistort.Undistorter`: skew honoured, pixels sampled outside the observed
    image or beyond the lens model's valid range are False) and, with ``crop_shape``, cut
    below the waist (:func:`glpose.hull.crop_to_upper_body` for that shape).

    Parameters
    ----------
    rig : glpose.calibration.Rig
        The calibrated cameras, with their distortion.
    up : (3,) array_like, optional
        World up (default the rig's, else +z), for the crop.
    crop_shape : glpose.shape.SubjectShape, optional
        Crop below the waist of this subject; None keeps the whole silhouette.
    ignore : dict of {camera name: (h, w) bool}, optional
        Pixels of the observed images that no fit judges (:func:`load_ignore_masks`). They
        are undistorted as the silhouettes are (:attr:`ignore`, for
        :meth:`glpose.evaluator.Evaluator.set_ignored`) and added to every prepared
        silhouette before the crop, so that the visual hull and the search box keep what an
        ignored object may hide; the evaluator then counts neither there.

    Attributes
    ----------
    rig : glpose.calibration.Rig
        The pinhole cameras the prepared masks belong to (same K, pose and size).
    undistorters : dict of {camera name: Undistorter}
    ignore : list of (h, w) bool or None
        The undistorted ignore masks in rig order (all False for a camera without one), or
        None when nothing is ignored.
    """

    def __init__(self, rig, up=None, crop_shape=None, ignore=None):
        from .calibration import Rig
        from .undistort import undistorters

        self.source, self.crop_shape = rig, crop_shape
        self.undistorters = undistorters(rig)
        self.rig = Rig([self.undistorters[c.name].camera for c in rig],
                       up=up if up is not None else rig.up, source=rig.source)
        self.up = self.rig.up if self.rig.up is not None else np.array([0.0, 0.0, 1.0])
        self.ignore = None
        if ignore:
            unknown = sorted(set(ignore) - set(rig.names))
            if unknown:
                raise ValueError(f"ignore masks for cameras {unknown} not in the rig")
            self.ignore = [self.undistorters[c.name].mask(ignore[c.name]) if c.name in ignore
                           else np.zeros((c.height, c.width), bool) for c in rig]

    def __call__(self, masks):
        """Prepared masks (list of (h, w) bool, rig order) of one frame's observed masks: a
        list in rig order or ``{camera name: mask}``."""
        if isinstance(masks, dict):
            masks = [masks[c.name] for c in self.source]
        out = [self.undistorters[c.name].mask(m) for c, m in zip(self.source, masks)]
        if self.ignore is not None:
            out = [m | g for m, g in zip(out, self.ignore)]
        if self.crop_shape is not None:
            out, _ = crop_to_upper_body(self.rig, out, self.crop_shape, self.up)
        return out
