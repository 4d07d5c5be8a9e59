"""Argument helpers shared by the subcommands."""

import argparse
import logging
from pathlib import Path

from ..calibration import average_up, load_rig
from ..resources import asset_path
from ..shape import SubjectShape
from ..skeleton import Pose

UNIT_CHOICES = ("m", "metres", "meters", "mm", "cm")


def add_rig_args(parser, required=True):
    parser.add_argument("--calib", type=Path, required=required, metavar="RIG",
                        help="calibration: a glpose/anipose TOML, a folder of OpenCV XML/YAML "
                        "files (or camN/config.xml), EasyMocap intri/extri.yml, or Svoboda "
                        "*.Pmat.cal files")
    parser.add_argument("--units", choices=UNIT_CHOICES, default=None,
                        help="length unit of the calibration file (default: the file's own "
                        "metadata, else metres)")
    parser.add_argument("--size", type=int, nargs=2, metavar=("W", "H"),
                        help="image size for calibration formats that do not store it")


def load_rig_arg(args):
    rig_path = args.calib if args.calib is not None else asset_path("rigs", "studio.toml")
    return load_rig(rig_path, units=args.units, size=tuple(args.size) if args.size else None)


def add_shape_arg(parser):
    parser.add_argument("--shape", type=Path, metavar="SHAPE.json",
                        help="subject measurements in metres (default: an average adult)")


def load_shape_arg(args):
    return SubjectShape.load(args.shape) if args.shape else SubjectShape()


def load_pose_arg(path):
    return Pose.load(path) if path else Pose.load(asset_path("poses", "neutral_seated.json"))


def add_up_arg(parser):
    parser.add_argument("--up", type=float, nargs=3, metavar=("X", "Y", "Z"),
                        help="world up direction (default: the rig file's, else +z)")


def world_up(args, rig=None):
    """World up: ``--up``, else the rig file's ``[metadata] up``, else the cameras' mean up
    direction (a heuristic: cameras are usually mounted upright), else +z."""
    if getattr(args, "up", None):
        return tuple(args.up)
    if rig is not None and rig.up is not None:
        return tuple(rig.up)
    if rig is not None and len(rig):
        up = average_up(rig)
        logging.getLogger("glpose").warning(
            "the calibration has no world up; using the cameras' mean up direction "
            "(%.2f, %.2f, %.2f) — pass --up X Y Z to set it", *up)
        return tuple(up)
    return (0.0, 0.0, 1.0)


def positive_int(text):
    value = int(text)
    if value <= 0:
        raise argparse.ArgumentTypeError(f"must be a positive integer, got {text}")
    return value
