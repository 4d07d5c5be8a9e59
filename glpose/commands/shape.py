"""``glpose shape``: estimate the subject's segment lengths and girths from a few frames."""

from pathlib import Path

from ..progress import StageProgress
from ..sequence import MAX_SHAPE_FRAMES, TrackSettings, shape_from_sequence
from ..shapefit import ROUNDS
from ._common import add_keypoints_arg, add_rig_args, add_shape_arg, add_up_arg, positive_int
from .fit import add_fit_args
from .track import add_source_args, source_settings


def add_parser(sub):
    p = sub.add_parser(
        "shape", help="estimate the subject's shape (segment lengths, girths) from frames",
        description="Fit the subject's segment lengths and girths, head included, jointly with "
        f"the poses of the selected frames (at most {MAX_SHAPE_FRAMES}; pick frames whose "
        "poses differ), alternating poses given the shape and the shape given the poses, within "
        "anatomical bounds. Writes a shape JSON file for --shape of fit and track.")
    add_rig_args(p)
    add_source_args(p)
    add_shape_arg(p)
    add_up_arg(p)
    add_fit_args(p, method=False, coarse=False)
    add_keypoints_arg(p)
    p.add_argument("--rounds", type=positive_int, default=ROUNDS,
                   help=f"pose/shape alternations (default {ROUNDS})")
    p.add_argument("--out", type=Path, required=True, metavar="SHAPE.json")
    p.add_argument("--report", type=Path, metavar="REPORT.json",
                   help="also write the estimate's record: frames, poses, costs per round")
    p.add_argument("--overwrite", action="store_true", help="replace existing outputs")
    p.set_defaults(func=run)


def run(args):
    settings = TrackSettings(**source_settings(args), shape_rounds=args.rounds)
    progress = StageProgress(args.quiet)  # a bar over the estimate's steps (its ETA)
    try:
        fit = shape_from_sequence(settings, args.out, args.report, args.overwrite, progress)
    finally:
        progress.close()  # an error's message starts on a line of its own
    lengths = ", ".join(f"{k} {v:.3f}" for k, v in fit.shape.to_dict().items()
                        if k.endswith(("length", "width", "height")))
    print(f"wrote {args.out}: {len(fit.poses)} frames, mean cost {fit.cost:.4f}, "
          f"{fit.evaluations} evaluations, {fit.seconds:.1f} s; {lengths} (m)")
    return 0
