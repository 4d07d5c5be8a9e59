"""Fitting one frame's silhouettes into a result file: the pipeline behind ``glpose fit``.

:func:`fit_masks` loads the rig and one PNG silhouette per camera, prepares them as ``track``
does (:class:`glpose.pipeline.MaskPreparation`), fits the body model
(:func:`glpose.pipeline.fit_silhouettes`) and writes the result JSON
(:func:`glpose.pipeline.result_dict`) and, if asked, the overlap pictures and a convergence
plot. Every input and output path is checked before the fit starts; an existing output is
refused unless ``overwrite``.
"""

import dataclasses
import logging
import os
from pathlib import Path

import cv2

from .body import BodyModel
from .calibration import load_rig_checked, world_up
from .config import config_text
from .errors import InputError
from .evaluator import Evaluator
from .fileio import check_writable, refuse_existing, write_json, write_png, write_text_atomic
from .fitness import quality_warning
from .keypoints import KEYPOINT_WEIGHT, Keypoints, keypoint_report, one_frame_keypoints
from .overlap import dump_paths, dump_pose
from .pipeline import (
    FitOptions,
    MaskPreparation,
    check_fit_options,
    fit_silhouettes,
    load_ignore_masks,
    load_masks,
    result_dict,
)
from .plot import convergence_plot
from .shape import SubjectShape

log = logging.getLogger("glpose")


@dataclasses.dataclass(kw_only=True)
class FitSettings(FitOptions):
    """What ``glpose fit`` does, as plain values (the command line's options): the shared
    :class:`~glpose.pipeline.FitOptions` and ``masks``, a folder of ``<camera>.png``
    silhouettes (white = person). ``crop`` removes what lies below the waist, as ``track``
    does by default; ``sequential`` runs independent sub-chains one after another instead of
    in one batch; ``attempts`` is how many times a fit that stays poor is fitted from scratch
    in all (:class:`glpose.fitting.Fitter`); ``keypoints`` a folder of the frame's 2-D
    detections (:func:`glpose.keypoints.one_frame_keypoints`), their term weighted by
    ``keypoint_weight``.
    """

    masks: str
    crop: bool = False
    sequential: bool = False
    attempts: int = 1
    keypoints: str = None
    keypoint_weight: float = KEYPOINT_WEIGHT


def config_path(out):
    """Where :func:`fit_masks` writes the resolved configuration: ``RESULT.config.toml``."""
    out = Path(out)
    return out.with_name(out.stem + ".config.toml")


def dump_files(folder, names):
    """The files :func:`write_dumps` writes for cameras ``names``, for the check before any
    work."""
    return dump_paths(folder, names) + [os.path.join(folder, "convergence.png")]


def write_dumps(evaluator, fit, masks, folder, overwrite):
    """The overlap pictures of ``fit``'s pose against ``masks`` and the convergence plot in
    ``folder``; returns the files written."""
    files = dump_pose(evaluator, fit.pose, folder, observed=masks, overwrite=overwrite)
    plot = write_png(os.path.join(folder, "convergence.png"),
                     cv2.cvtColor(convergence_plot(fit.stages), cv2.COLOR_BGR2RGB), overwrite)
    return files + [plot]


def fit_masks(settings, out, dump=None, overwrite=False, progress=None, config=None):
    """Fit one frame's silhouettes and write the result (module docstring).

    Parameters
    ----------
    settings : FitSettings
    out : str or os.PathLike
        The result JSON file (:func:`glpose.pipeline.result_dict`: the pose in degrees and
        metres, joint positions in metres, cost, per-camera overlap figures, quality).
    dump : str or os.PathLike, optional
        Also write the overlap pictures and ``convergence.png`` into this folder.
    overwrite : bool
        Replace existing outputs.
    progress : glpose.progress.StageProgress, optional
        Told about every optimiser iteration; closed when the fit ends.
    config : dict, optional
        The resolved command-line configuration (:func:`glpose.config.resolved_config`),
        written as ``RESULT.config.toml`` (:func:`config_path`) beside the result.

    Returns
    -------
    result : dict
        The result as written.
    written : list of str
        The files written.

    Raises
    ------
    OSError
        When the result cannot be written (a full disk): the exception carries the result as
        its ``result`` attribute, so the caller can still show it.
    """
    check_fit_options(settings, crop=settings.crop)
    if settings.calib is None or settings.masks is None:
        raise InputError("FitSettings needs calib (a calibration) and masks (a folder of "
                         f"<camera>.png silhouettes); got calib={settings.calib!r}, "
                         f"masks={settings.masks!r}")
    out = Path(out)
    rig = load_rig_checked(settings.calib, settings.units,
                           tuple(settings.size) if settings.size else None)
    outputs = [out] + (dump_files(dump, rig.names) if dump else [])
    outputs += [config_path(out)] if config else []
    refuse_existing(outputs, overwrite)
    check_writable(out, overwrite)
    up = world_up(settings.up, rig)
    shape = SubjectShape.load(settings.shape) if settings.shape else SubjectShape()
    ignore = load_ignore_masks(settings.ignore_masks, rig)
    prepare = MaskPreparation(rig, up, shape if settings.crop else None, ignore)
    masks = prepare(load_masks(settings.masks, rig))
    keypoints = None if not settings.keypoints else Keypoints.from_recorded(
        one_frame_keypoints(settings.keypoints, rig), prepare, settings.keypoint_weight)
    rig = prepare.rig
    model = BodyModel(shape, up=up, max_level=settings.level, body=settings.body)
    try:
        with Evaluator(model, rig, level=settings.level, scale=settings.scale) as ev:
            ev.set_ignored(prepare.ignore)
            ev.set_observed(masks)
            fit, counts, _ = fit_silhouettes(ev, model, rig, masks, settings.method,
                                             settings.fitness, settings.particles,
                                             settings.seed, progress,
                                             batched=not settings.sequential,
                                             coarse=settings.coarse,
                                             attempts=settings.attempts, keypoints=keypoints)
            if progress is not None:
                progress.close()
            extra = {} if keypoints is None else {
                "keypoints": keypoint_report(keypoints, model, fit.pose)}
            result = result_dict(fit, model, rig, counts, ev.observed_pixels, settings.method,
                                 settings.fitness, settings.seed, settings.scale, **extra)
            try:
                written = [str(write_json(out, result, overwrite=overwrite))]
            except OSError as exc:
                exc.result = result
                raise
            if config:
                written.append(str(write_text_atomic(config_path(out), config_text("fit", config),
                                                     overwrite)))
            if dump:
                written += [str(p) for p in write_dumps(ev, fit, masks, dump, overwrite)]
    finally:
        if progress is not None:
            progress.close()
    line = quality_warning(fit.quality)
    if line:
        log.warning("%s", line)
    return result, written
