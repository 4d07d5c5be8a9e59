"""``glpose track``: fit a sequence from videos (or mask folders) and write mocap outputs."""

import os
import sys
from pathlib import Path

from ..batch import ENGINES
from ..chunks import CHUNKS_FOLDER, OVERLAP, track_chunked
from ..config import add_config_arg
from ..errors import InputError
from ..export import EXPORT_UPS
from ..keypoints import KEYPOINT_WEIGHT
from ..progress import StageProgress
from ..segment import METHODS
from ..sequence import PART, RESULTS, TrackSettings, track_sequence
from ..video import parse_video_args
from ._common import (
    add_keypoints_arg,
    add_rig_args,
    add_shape_arg,
    add_up_arg,
    fit_options,
    frame_rate,
    positive_float,
    positive_int,
)
from .fit import add_fit_args

SHAPE_FRAMES = 4  # --fit-shape without a number


def add_parser(sub):
    p = sub.add_parser(
        "track", help="track a sequence: videos or masks -> JSON Lines, BVH, CSV, overlays",
        description="Fit every selected frame (the first with the combined schedule, the next "
        "ones around the previous pose) and write per-frame results as JSON Lines, a BVH, a CSV "
        "of joint positions and overlay videos. Videos: --videos cam1=PATH ... (a video file or "
        "a folder of numbered images per camera) or --video-dir DIR laid out as "
        "DIR/<camera>/video.avi, DIR/<camera>/ (images) or DIR/<camera>.avi.")
    add_rig_args(p)
    add_source_args(p)
    p.add_argument("--save-masks", type=Path, metavar="DIR", help="write the silhouettes used")
    add_shape_arg(p)
    p.add_argument("--fit-shape", type=positive_int, nargs="?", const=SHAPE_FRAMES, default=0,
                   metavar="N", help="first estimate the subject's shape (segment lengths and "
                   f"girths, starting from --shape) on N frames spread over the selection "
                   f"(default {SHAPE_FRAMES}) and track with it; written to DIR/shape.json")
    add_up_arg(p)
    add_fit_args(p)
    add_keypoints_arg(p)
    p.add_argument("--smooth", type=positive_float, default=0.0, metavar="HZ",
                   help="low-pass every motion output (BVH, TRC, C3D, CSV, glTF) with a "
                   "zero-phase Butterworth filter of this cutoff in Hz (e.g. 6), and write "
                   "smoothed.jsonl; results.jsonl keeps the raw poses")
    p.add_argument("--export-up", choices=EXPORT_UPS, default="y",
                   help="up axis of the motion files: y (default; Blender, OpenSim, glTF), z "
                   "(Vicon, Visual3D) or keep (the calibration's world frame); results.jsonl "
                   "stays in the world frame")
    p.add_argument("--fps", type=frame_rate, default=None,
                   help="frame rate of image folders and mask sequences (videos record theirs; "
                   "a different --fps is an error); default 25. The BVH frame time is the "
                   "--frames step over it, and every result row, CSV row and overlay video is "
                   "timed from it")
    p.add_argument("--meshes", choices=("obj", "ply", "glb"), help="also write a mesh per frame")
    p.add_argument("--no-overlay", action="store_true", help="skip the overlay videos and sheets")
    p.add_argument("--out", type=Path, required=True, metavar="DIR")
    p.add_argument("--overwrite", action="store_true", help="replace existing outputs")
    p.add_argument("--resume", action="store_true",
                   help="continue an interrupted run from DIR/results.jsonl.part (same options)")
    p.add_argument("--chunks", type=positive_int, default=0, metavar="N",
                   help="split the frames into N chunks tracked in parallel (each starts with "
                   "a full fit and shares --overlap frames with the one before it; stitched "
                   "where neighbours agree best, reported in DIR/chunks.json); writes no "
                   "overlay videos, and cannot --save-masks")
    p.add_argument("--overlap", type=positive_int, default=OVERLAP, metavar="K",
                   help=f"frames a chunk shares with the one before it (default {OVERLAP})")
    p.add_argument("--workers", type=positive_int, metavar="N",
                   help="chunks tracked at once, each in its own process (default: the CPU "
                   "cores, at most N chunks); with --chunks")
    p.add_argument("--engine", choices=ENGINES, default="local",
                   help="local processes (default) or Ray tasks for the chunks, as glpose "
                   "batch runs trials; with --chunks")
    p.add_argument("--address", metavar="ADDR", help="the Ray cluster for the chunks (--engine "
                   "ray); with --chunks")
    add_config_arg(p)
    p.set_defaults(func=run)


def add_source_args(p, crop=True):
    """Where the frames come from and how they become silhouettes (``track``, ``shape`` and,
    without ``--no-crop``, ``calib check``)."""
    src = p.add_mutually_exclusive_group(required=True)
    src.add_argument("--videos", nargs="+", metavar="CAM=PATH",
                     help="per-camera video or image folder")
    src.add_argument("--video-dir", type=Path, metavar="DIR", help="rig folder layout of videos")
    src.add_argument("--masks", type=Path, metavar="DIR",
                     help="silhouettes DIR/<camera>/<frame:06d>.png (as --save-masks writes them)")
    p.add_argument("--segment", choices=METHODS, default="background",
                   help="silhouette method for videos (default background)")
    p.add_argument("--backdrop", default="blue", help="chroma backdrop colour: blue or green")
    p.add_argument("--background", nargs="+", metavar="CAM=PATH",
                   help="clean plates (video, image folder or image) per camera for "
                   "--segment background (default: <video-dir>/<camera>/background.*)")
    p.add_argument("--frames", default=None, metavar="START:STOP:STEP", help="frame selection")
    if crop:
        p.add_argument("--no-crop", action="store_true",
                       help="do not remove silhouette parts below the waist (legs, chair)")


def source_settings(args):
    """The frame-source and fitting fields of :class:`glpose.sequence.TrackSettings` from the
    options of :func:`add_source_args`, the rig, shape and up options and the fit options
    (those a command does not have keep their defaults)."""
    return dict(
        fit_options(args), masks=args.masks,
        videos=parse_video_args(args.videos) if args.videos else None,
        video_dir=args.video_dir, segment=args.segment, backdrop=args.backdrop,
        background=parse_video_args(args.background, "--background") if args.background
        else None,
        frames=args.frames, no_crop=getattr(args, "no_crop", True),
        keypoints=str(args.keypoints) if getattr(args, "keypoints", None) else None,
        keypoint_weight=getattr(args, "keypoint_weight", KEYPOINT_WEIGHT))


def settings_from_args(args):
    """The :class:`glpose.sequence.TrackSettings` of the command line's options."""
    return TrackSettings(**source_settings(args), save_masks=args.save_masks,
                         smooth=args.smooth, fps=args.fps, meshes=args.meshes,
                         export_up=args.export_up,
                         no_overlay=args.no_overlay, fit_shape=args.fit_shape)


def run(args):
    if not args.chunks:
        given = [f"--{k}" for k in ("workers", "address") if getattr(args, k) is not None]
        given += ["--engine"] if args.engine != "local" else []
        given += ["--overlap"] if args.overlap != OVERLAP else []
        if given:
            raise InputError(f"{', '.join(given)} apply only with --chunks")
    progress = StageProgress(args.quiet)
    config = getattr(args, "resolved_config", None)
    try:
        if args.chunks:
            rows, written, _ = track_chunked(settings_from_args(args), args.out, args.chunks,
                                             args.overlap, args.workers, args.engine,
                                             args.address, args.overwrite, args.resume,
                                             progress, config)
        else:
            rows, written = track_sequence(settings_from_args(args), args.out, args.overwrite,
                                           args.resume, progress, config=config)
    except BaseException:
        progress.close()
        chunks = args.out / CHUNKS_FOLDER
        if args.chunks and chunks.is_dir() and any(
                (d / PART).exists() or (d / RESULTS).exists() for d in chunks.iterdir()):
            print(f"glpose track: the finished chunks and frames are kept in "
                  f"{args.out / CHUNKS_FOLDER}; run the same command with --resume to "
                  "continue", file=sys.stderr)
            raise
        part = args.out / PART
        done = (len(part.read_bytes().split(b"\n")) - 2
                if part.is_file() and not part.is_symlink() else 0)
        if done > 0:
            print(f"glpose track: {done} finished frame(s) are kept in {part}; run the same "
                  "command with --resume to continue (and --overwrite to replace outputs a "
                  "failed run left)", file=sys.stderr)
        raise
    print(f"tracked {len(rows)} frames -> {args.out}: "
          + ", ".join(os.path.basename(p) for p in written if "meshes" not in p))
    return 0
