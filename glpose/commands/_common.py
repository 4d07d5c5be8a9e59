"""Argument helpers shared by the subcommands: the rig, shape, pose and world-up options, and
argparse types that refuse bad values before any work, naming the option."""

import argparse
import dataclasses
import math
from pathlib import Path

from ..calibration import load_rig_checked
from ..calibration import world_up as resolve_up
from ..keypoints import KEYPOINT_WEIGHT
from ..pipeline import FitOptions
from ..resources import asset_path
from ..shape import SubjectShape
from ..skeleton import Pose

UNIT_CHOICES = ("m", "metres", "meters", "mm", "cm")
UP_HELP = ("world up direction (default: the rig file's [metadata] up, else +z; an error "
           "asks for --up when the cameras look mounted for another up)")


def add_rig_args(parser, required=True):
    parser.add_argument("--calib", type=Path, required=required, metavar="RIG",
                        help="calibration: a glpose/anipose TOML, a folder of OpenCV XML/YAML "
                        "files (or camN/config.xml), EasyMocap intri/extri.yml, or Svoboda "
                        "*.Pmat.cal files")
    parser.add_argument("--units", choices=UNIT_CHOICES, default=None,
                        help="length unit of the calibration file (default: the file's own "
                        "metadata, else metres)")
    parser.add_argument("--size", type=positive_int, nargs=2, metavar=("W", "H"),
                        help="image size for calibration formats that do not store it")


def load_rig_arg(args, strict=True):
    """The rig of ``--calib`` (default: the studio rig), unit-checked
    (:func:`glpose.calibration.load_rig_checked`)."""
    rig_path = args.calib if args.calib is not None else asset_path("rigs", "studio.toml")
    return load_rig_checked(rig_path, args.units, tuple(args.size) if args.size else None,
                            strict)


def add_shape_arg(parser):
    parser.add_argument("--shape", type=Path, metavar="SHAPE.json",
                        help="subject measurements, metres unless the file says "
                        '"units": "mm" or "cm" (default: an average adult)')


def load_shape_arg(args):
    return SubjectShape.load(args.shape) if args.shape else SubjectShape()


def load_pose_arg(path):
    return Pose.load(path) if path else Pose.load(asset_path("poses", "neutral_seated.json"))


def add_up_arg(parser):
    parser.add_argument("--up", type=finite_float, nargs=3, metavar=("X", "Y", "Z"), help=UP_HELP)


def world_up(args, rig=None):
    """World up of ``--up`` and the rig (:func:`glpose.calibration.world_up`)."""
    return resolve_up(getattr(args, "up", None), rig)


def add_keypoints_arg(p, one_frame=False):
    """``--keypoints DIR`` and ``--keypoint-weight`` (``track`` and ``shape``; ``fit`` with
    ``one_frame``)."""
    layout = ("DIR/<camera>_keypoints.json, or one *_keypoints.json in DIR/<camera>/, per "
              "camera" if one_frame else "DIR/<camera>/*_<frame>_keypoints.json per camera "
              "and frame")
    p.add_argument("--keypoints", type=Path, metavar="DIR",
                   help=f"2-D body keypoints as OpenPose JSON ({layout}; BODY_25 or COCO-17, "
                   "e.g. from tools/detect_keypoints.py): a cost term beside the silhouettes, "
                   "which places the limbs where silhouettes cannot (a camera"
                   + ("" if one_frame else " or frame") + " without a file is fitted on its "
                   "silhouettes alone)")
    p.add_argument("--keypoint-weight", type=positive_float, default=KEYPOINT_WEIGHT,
                   metavar="W", help="the keypoints' weight beside the silhouettes (default "
                   f"{KEYPOINT_WEIGHT}; larger trusts the detector more)")


def fit_options(args):
    """The :class:`glpose.pipeline.FitOptions` fields of a command's options, as a dict
    (``size`` and ``up`` as tuples; a fit option the command does not have keeps its
    default)."""
    values = {f.name: getattr(args, f.name) for f in dataclasses.fields(FitOptions)
              if hasattr(args, f.name)}
    for name in ("size", "up"):
        values[name] = tuple(values[name]) if values.get(name) else None
    return values


def _integer(text, accept, wanted):
    """``int(text)`` if ``accept`` holds for it, else argparse's error saying ``wanted``."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be {wanted}, got {text!r}") from None
    if not accept(value):
        raise argparse.ArgumentTypeError(f"must be {wanted}, got {text}")
    return value


def positive_int(text):
    """argparse type: an integer > 0."""
    return _integer(text, lambda v: v > 0, "a positive integer")


def non_negative_int(text):
    """argparse type: an integer >= 0 (counts, and random seeds: what numpy's generators
    accept)."""
    return _integer(text, lambda v: v >= 0, "an integer >= 0")


def finite_float(text):
    """argparse type: a finite number (no nan, no inf)."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be a number, got {text!r}") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"must be a finite number, got {text}")
    return value


MAX_SCALE = 4.0  # the largest resolution scale a command renders at


def scale_float(text):
    """argparse type: a resolution scale, 0 < s <= :data:`MAX_SCALE`."""
    value = finite_float(text)
    if not 0 < value <= MAX_SCALE:
        raise argparse.ArgumentTypeError(f"must be a scale in (0, {MAX_SCALE:g}], got {text}")
    return value


def positive_float(text):
    """argparse type: a finite number > 0."""
    value = finite_float(text)
    if value <= 0:
        raise argparse.ArgumentTypeError(f"must be a positive number, got {text}")
    return value


FPS_RANGE = (0.001, 10000.0)  # frames per second: outside this a frame rate is a typing error


def frame_rate(text):
    """argparse type: frames per second within :data:`FPS_RANGE`."""
    value = finite_float(text)
    lo, hi = FPS_RANGE
    if not lo <= value <= hi:
        raise argparse.ArgumentTypeError(f"must be a frame rate in [{lo:g}, {hi:g}] frames per "
                                         f"second, got {text}")
    return value
