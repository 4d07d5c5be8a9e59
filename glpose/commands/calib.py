"""``glpose calib``: convert calibration files and show what a rig contains."""

from pathlib import Path

from ..calibcheck import describe
from ..calibration import Rig, describe_rig, save_toml
from ..errors import InputError
from ..fileio import refuse_existing
from ..sequence import CHECK_FRAMES, MAX_SHAPE_FRAMES, TrackSettings, check_calibration
from ._common import (
    UNIT_CHOICES,
    add_rig_args,
    add_up_arg,
    finite_float,
    load_rig_arg,
    positive_int,
)
from .track import add_source_args, source_settings


def add_parser(sub):
    p = sub.add_parser(
        "calib", help="convert or inspect camera calibrations",
        description="Read any supported calibration (glpose/anipose TOML, OpenCV XML/YAML "
        "per camera, EasyMocap intri/extri.yml, Svoboda *.Pmat.cal) and convert it to the "
        "native TOML, or print each camera's centre, viewing direction, focal length and size.")
    actions = p.add_subparsers(dest="action", metavar="ACTION", required=True)
    for name, text in (("convert", "convert a calibration to the native TOML (metres)"),
                       ("show", "print each camera's centre, viewing direction, focal, size")):
        a = actions.add_parser(name, help=text, description=text)
        a.add_argument("calib", type=Path, metavar="IN", help="calibration file or folder")
        if name == "convert":
            a.add_argument("out", type=Path, metavar="OUT.toml", help="output TOML file")
            a.add_argument("--up", type=finite_float, nargs=3, metavar=("X", "Y", "Z"),
                           help="world up direction to record in the file")
            a.add_argument("--overwrite", action="store_true", help="replace OUT if it exists")
        a.add_argument("--units", choices=UNIT_CHOICES, default=None,
                       help="length unit of IN (default: its metadata, else metres)")
        a.add_argument("--size", type=positive_int, nargs=2, metavar=("W", "H"),
                       help="image size, for formats that do not store it")
        a.set_defaults(func=run_convert if name == "convert" else run_show)
    text = ("check each camera's calibration against the others: how well the visual hull of "
            "the other cameras' silhouettes explains its own, and the shift and scale in pixels "
            "that align them best")
    a = actions.add_parser("check", help="check each camera against the others' visual hull",
                           description=text)
    add_rig_args(a)
    add_source_args(a, crop=False)
    add_up_arg(a)
    a.add_argument("--frames-used", type=positive_int, default=CHECK_FRAMES, metavar="N",
                   help=f"frames spread over the selection to carve (default {CHECK_FRAMES}, "
                   f"at most {MAX_SHAPE_FRAMES})")
    a.add_argument("--ignore-masks", type=Path, metavar="DIR",
                   help="folder of <camera>.png masks (white = ignored) of what is not the "
                   "person: left out of that camera's scores, as fit and track leave them out")
    a.add_argument("--out", type=Path, metavar="REPORT.json", help="also write the report")
    a.add_argument("--overwrite", action="store_true", help="replace REPORT if it exists")
    a.set_defaults(func=run_check)


def run_convert(args):
    refuse_existing([args.out], args.overwrite)
    if args.up and not any(args.up):
        raise InputError("--up must be a non-zero direction, found 0 0 0")
    rig = load_rig_arg(args, strict=False)
    if args.up:
        rig = Rig(rig.cameras, up=args.up, source=rig.source)
    save_toml(rig, args.out, overwrite=args.overwrite)
    print(f"wrote {args.out}: {len(rig)} cameras ({', '.join(rig.names)}), metres")
    return 0


def run_check(args):
    report = check_calibration(TrackSettings(**source_settings(args)), args.out,
                               args.frames_used, args.overwrite)
    print(f"frames {', '.join(map(str, report['frames']))}")
    print(describe(report["cameras"]))
    return 0


def run_show(args):
    print(describe_rig(load_rig_arg(args, strict=False)))
    return 0
