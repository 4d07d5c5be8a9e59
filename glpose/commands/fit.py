"""``glpose fit``: estimate the pose from one silhouette per camera."""

import logging
import os
import sys
from pathlib import Path

import cv2

from ..body import DEFAULT_LEVEL, MAX_LEVEL, BodyModel
from ..config import add_config_arg, config_text
from ..evaluator import Evaluator
from ..fileio import (
    check_writable,
    json_text,
    refuse_existing,
    write_json,
    write_png,
    write_text_atomic,
)
from ..fitness import FITNESSES
from ..fitting import SCHEDULES
from ..overlap import dump_paths, dump_pose
from ..pipeline import MaskPreparation, fit_silhouettes, load_masks, result_dict
from ..plot import convergence_plot
from ..progress import StageProgress
from ._common import (
    add_rig_args,
    add_shape_arg,
    add_up_arg,
    load_rig_arg,
    load_shape_arg,
    non_negative_int,
    positive_int,
    world_up,
)

SCALES = (1.0, 0.5, 0.25)


def add_fit_args(p, method=True):
    """The fitting options; ``method=False`` leaves out ``--method`` (for a command whose
    schedule is fixed)."""
    if method:
        p.add_argument("--method", choices=tuple(SCHEDULES), default="combined",
                       help="fitting schedule: the 7-stage hierarchy (Table II), one 20-D PSO, "
                       "or the hierarchy followed by a 20-D PSO around its result (default "
                       "combined); paper-* run Table II as printed, without the torso pivot "
                       "and the hull-screened arm starts")
    p.add_argument("--fitness", choices=tuple(FITNESSES), default="xor",
                   help="paper = eq. 9 overlap only; xor = also penalises model pixels outside "
                   "the silhouette (default); iou")
    p.add_argument("--particles", type=positive_int, default=10, help="swarm size (default 10)")
    p.add_argument("--seed", type=non_negative_int, default=0, help="random seed (default 0)")
    p.add_argument("--scale", type=float, choices=SCALES, default=0.5,
                   help="evaluate at this fraction of the camera resolution (default 0.5)")
    p.add_argument("--level", type=int, choices=range(MAX_LEVEL + 1), default=DEFAULT_LEVEL,
                   help=f"subdivision level rendered (default {DEFAULT_LEVEL})")
    p.add_argument("--sequential", action="store_true",
                   help="run independent sub-chains one after another as in the paper "
                   "(default: together in one GPU batch)")
    p.add_argument("--quiet", action="store_true", help="no progress output")


def add_parser(sub):
    p = sub.add_parser(
        "fit", help="estimate the pose from silhouette masks",
        description="Fit the body model to one binary silhouette per camera (PNG named after "
        "the camera) with particle swarm optimisation; writes the pose, joint positions, "
        "fitness and per-camera overlap figures as JSON.")
    add_rig_args(p)
    p.add_argument("--masks", type=Path, required=True, metavar="DIR",
                   help="folder with <camera>.png silhouettes (white = person)")
    add_shape_arg(p)
    add_up_arg(p)
    p.add_argument("--crop", action="store_true",
                   help="remove silhouette parts below the waist (legs, chair), as track does "
                   "by default")
    add_fit_args(p)
    p.add_argument("--out", type=Path, required=True, metavar="RESULT.json")
    p.add_argument("--dump", type=Path, metavar="DIR",
                   help="also write overlap images of the final pose and a convergence plot")
    p.add_argument("--overwrite", action="store_true", help="replace existing outputs")
    add_config_arg(p)
    p.set_defaults(func=run)


def dump_files(folder, names):
    """The files :func:`write_dumps` writes, for the check before any work."""
    return dump_paths(folder, names) + [os.path.join(folder, "convergence.png")]


def write_dumps(evaluator, fit, masks, folder, overwrite):
    files = dump_pose(evaluator, fit.pose, folder, observed=masks, overwrite=overwrite)
    plot = write_png(os.path.join(folder, "convergence.png"),
                     cv2.cvtColor(convergence_plot(fit.stages), cv2.COLOR_BGR2RGB), overwrite)
    return files + [plot]


def warn_if_poor(quality, where=""):
    """One warning line on stderr when a fit's quality figure says it is poor."""
    if quality and quality["poor"]:
        logging.getLogger("glpose").warning(
            "%sthe fit looks poor (%s): check the overlap pictures before using it",
            where, "; ".join(quality["reasons"]))


def fit_with_args(ev, model, rig, masks, args):
    """Set the observed masks, fit them with the command-line options, return the fit and
    its pixel counts (shared by ``fit`` and ``demo``)."""
    ev.set_observed(masks)
    progress = StageProgress(args.quiet, schedule=args.method)  # a bar over its stages
    fit, counts, _ = fit_silhouettes(ev, model, rig, masks, args.method, args.fitness,
                                     args.particles, args.seed, progress,
                                     batched=not args.sequential)
    progress.close()
    return fit, counts


def write_result(path, result, overwrite):
    """Write the result JSON; when the write fails (a full disk, a folder gone), the result
    is printed on stdout before the error, so the fit is not lost."""
    try:
        return write_json(path, result, overwrite=overwrite)
    except OSError:
        print(json_text(result, path, indent=2))
        print(f"glpose fit: the result above could not be written to {path}", file=sys.stderr)
        raise


def run(args):
    rig = load_rig_arg(args)
    config = getattr(args, "resolved_config", None)
    config_path = args.out.with_name(args.out.stem + ".config.toml")
    outputs = [args.out] + (dump_files(args.dump, rig.names) if args.dump else [])
    outputs += [config_path] if config else []
    refuse_existing(outputs, args.overwrite)
    check_writable(args.out, args.overwrite)
    up = world_up(args, rig)
    shape = load_shape_arg(args)
    prepare = MaskPreparation(rig, up, shape if args.crop else None)
    masks = prepare(load_masks(args.masks, rig))
    rig = prepare.rig
    model = BodyModel(shape, up=up, max_level=args.level)
    with Evaluator(model, rig, level=args.level, scale=args.scale) as ev:
        fit, counts = fit_with_args(ev, model, rig, masks, args)
        result = result_dict(fit, model, rig, counts, ev.observed_pixels, args.method,
                             args.fitness, args.seed, args.scale)
        write_result(args.out, result, args.overwrite)
        if config:
            write_text_atomic(config_path, config_text("fit", config), args.overwrite)
        if args.dump:
            write_dumps(ev, fit, masks, args.dump, args.overwrite)
    warn_if_poor(fit.quality)
    ious = ", ".join(f"{n} {c['iou']:.3f}" for n, c in result["cameras"].items())
    print(f"wrote {args.out}: {args.method}/{args.fitness}, cost {fit.cost:.4f} "
          f"(paper -E {result['paper_fitness']:.4f}), {fit.evaluations} evaluations, "
          f"{fit.seconds:.1f} s; IoU {ious}")
    return 0
