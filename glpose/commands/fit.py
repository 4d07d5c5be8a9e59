"""``glpose fit``: estimate the pose from one silhouette per camera (the pipeline is
:func:`glpose.fitframe.fit_masks`)."""

import logging
import sys
from pathlib import Path

from ..body import BODIES, DEFAULT_LEVEL, MAX_LEVEL
from ..config import add_config_arg
from ..fileio import json_text
from ..fitframe import FitSettings, fit_masks
from ..fitframe import dump_files as dump_files  # re-exported: demo imports it from here
from ..fitframe import write_dumps as write_dumps  # re-exported: demo imports it from here
from ..fitness import FITNESSES, quality_warning
from ..fitting import SCHEDULES
from ..pipeline import fit_silhouettes
from ..progress import StageProgress
from ._common import (
    add_keypoints_arg,
    add_rig_args,
    add_shape_arg,
    add_up_arg,
    fit_options,
    non_negative_int,
    positive_int,
)

SCALES = (1.0, 0.5, 0.25)


def add_fit_args(p, method=True, body=True, coarse=True, ignore=True, attempts=False):
    """The fitting options; ``method=False`` leaves out ``--method`` (for a command whose
    schedule is fixed), ``body=False`` leaves out ``--body`` (for a command of the paper's
    upper body only: ``demo``, whose embedded data is the upper body's),
    ``coarse=False`` leaves out ``--coarse`` (``shape``, whose fits run at one fidelity),
    ``ignore=False`` leaves out ``--ignore-masks`` (``demo``, whose data has nothing to ignore),
    ``attempts=True`` adds ``--attempts`` (``fit`` and ``demo``: one frame fitted from scratch)."""
    if method:
        p.add_argument("--method", choices=tuple(SCHEDULES), default="combined",
                       help="fitting schedule: the 7-stage hierarchy (Table II), one 20-D PSO, "
                       "or the hierarchy followed by a refinement pass, a 20-D PSO around its "
                       "result, other forearms for each arm and a compass search (default "
                       "combined); paper-* run Table II "
                       "as printed, without the torso pivot and the hull-screened arm starts")
    if body:
        p.add_argument("--body", choices=tuple(BODIES), default="upper",
                       help="body model: the paper's upper body, waist up (20 DOF; default), "
                       "or the seated body with thighs, shanks and feet (28 DOF), which "
                       "explains the legs of a seated person instead of cropping them away; "
                       "its schedules are hierarchical, full and combined")
    p.add_argument("--fitness", choices=tuple(FITNESSES), default="xor",
                   help="paper = eq. 9 overlap only; xor = also penalises model pixels outside "
                   "the silhouette (default); iou")
    p.add_argument("--particles", type=positive_int, default=10, help="swarm size (default 10)")
    p.add_argument("--seed", type=non_negative_int, default=0, help="random seed (default 0)")
    p.add_argument("--scale", type=float, choices=SCALES, default=0.5,
                   help="evaluate at this fraction of the camera resolution (default 0.5)")
    p.add_argument("--level", type=int, choices=range(MAX_LEVEL + 1), default=DEFAULT_LEVEL,
                   help=f"subdivision level rendered (default {DEFAULT_LEVEL})")
    if coarse:
        p.add_argument("--coarse", action="store_true",
                       help="run combined's stages before its last compass one subdivision "
                       "level down at half the scale: about 1.7 times faster on a CPU, less "
                       "reliable on hard views (default: every stage at --level and --scale)")
    if ignore:
        p.add_argument("--ignore-masks", type=Path, metavar="DIR",
                       help="folder of <camera>.png masks (white = ignored; at the camera's "
                       "image size, before undistortion) of what the cameras see that is not "
                       "the person and should not be fitted, such as a chair or a rig post: "
                       "there neither the silhouette nor the model is counted. A camera "
                       "without a file ignores nothing")
    if attempts:
        p.add_argument("--attempts", type=positive_int, default=1,
                       help="fit a pose whose quality figure is still poor after its "
                       "recovery again from scratch, up to this many times in all (each "
                       "within 8,000 evaluations, 12,500 for the seated body), and keep the "
                       "cheapest (default 1)")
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
    add_fit_args(p, attempts=True)
    add_keypoints_arg(p, one_frame=True)
    p.add_argument("--out", type=Path, required=True, metavar="RESULT.json")
    p.add_argument("--dump", type=Path, metavar="DIR",
                   help="also write overlap images of the final pose and a convergence plot")
    p.add_argument("--overwrite", action="store_true", help="replace existing outputs")
    add_config_arg(p)
    p.set_defaults(func=run)


def warn_if_poor(quality, where=""):
    """One warning line on stderr when a fit's quality figure says it is poor or doubtful
    (:func:`glpose.fitness.quality_warning`)."""
    line = quality_warning(quality)
    if line:
        logging.getLogger("glpose").warning("%s%s", where, line)


def fit_with_args(ev, model, rig, masks, args):
    """Set the observed masks, fit them with the command-line options, return the fit and
    its pixel counts (shared by ``fit`` and ``demo``)."""
    ev.set_observed(masks)
    progress = StageProgress(args.quiet, schedule=args.method)  # a bar over its stages
    fit, counts, _ = fit_silhouettes(ev, model, rig, masks, args.method, args.fitness,
                                     args.particles, args.seed, progress,
                                     batched=not args.sequential, coarse=args.coarse,
                                     attempts=args.attempts)
    progress.close()
    return fit, counts


def settings_from_args(args):
    """The :class:`glpose.fitframe.FitSettings` of the command line's options."""
    return FitSettings(**fit_options(args), masks=args.masks, crop=args.crop,
                       sequential=args.sequential, attempts=args.attempts,
                       keypoints=str(args.keypoints) if args.keypoints else None,
                       keypoint_weight=args.keypoint_weight)


def run(args):
    progress = StageProgress(args.quiet, schedule=args.method)  # a bar over its stages
    try:
        result, _ = fit_masks(settings_from_args(args), args.out, args.dump, args.overwrite,
                              progress, config=getattr(args, "resolved_config", None))
    except OSError as exc:
        if getattr(exc, "result", None) is not None:  # fitted, not written: show it
            print(json_text(exc.result, args.out, indent=2))
            print(f"glpose fit: the result above could not be written to {args.out}",
                  file=sys.stderr)
        raise
    ious = ", ".join(f"{n} {c['iou']:.3f}" for n, c in result["cameras"].items())
    print(f"wrote {args.out}: {args.method}/{args.fitness}, cost {result['cost']:.4f} "
          f"(paper -E {result['paper_fitness']:.4f}), {result['evaluations']} evaluations, "
          f"{result['seconds']:.1f} s; IoU {ious}")
    return 0
