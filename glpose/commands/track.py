"""``glpose track``: fit a sequence from videos (or mask folders) and write mocap outputs."""

import json
import os
import sys
from pathlib import Path

import cv2
import numpy as np

from ..body import DEFAULT_LEVEL, BodyModel
from ..calibration import Rig
from ..errors import InputError
from ..evaluator import Evaluator
from ..export import write_bvh, write_joints_csv, write_mesh_sequence
from ..hull import crop_to_upper_body
from ..fileio import refuse_existing, write_png, write_text_atomic
from ..overlap import contact_sheet, outline_image
from ..pipeline import result_dict
from ..progress import StageProgress
from ..segment import METHODS, Segmenter, load_mask_sequence, save_masks
from ..skeleton import PARENTS, Pose
from ..tracking import Tracker, smooth_poses
from ..undistort import undistorters
from ..video import MultiCameraFrames, layout_paths, parse_video_args
from ._common import add_rig_args, add_shape_arg, add_up_arg, load_rig_arg, load_shape_arg, world_up
from .fit import add_fit_args


def add_parser(sub):
    p = sub.add_parser(
        "track", help="track a sequence: videos or masks -> JSON Lines, BVH, CSV, overlays",
        description="Fit every selected frame (the first with the combined schedule, the next "
        "ones around the previous pose) and write per-frame results as JSON Lines, a BVH, a CSV "
        "of joint positions and overlay videos. Videos: --videos cam1=PATH ... (a video file or "
        "a folder of numbered images per camera) or --video-dir DIR laid out as "
        "DIR/<camera>/video.avi, DIR/<camera>/ (images) or DIR/<camera>.avi.")
    add_rig_args(p)
    src = p.add_mutually_exclusive_group(required=True)
    src.add_argument("--videos", nargs="+", metavar="CAM=PATH", help="per-camera video or image folder")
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
    p.add_argument("--save-masks", type=Path, metavar="DIR", help="write the silhouettes used")
    p.add_argument("--no-crop", action="store_true",
                   help="do not remove silhouette parts below the waist (legs, chair)")
    add_shape_arg(p)
    add_up_arg(p)
    add_fit_args(p)
    p.add_argument("--smooth", type=int, default=0, metavar="W",
                   help="also write smoothed.jsonl: centred moving average over W frames (odd)")
    p.add_argument("--fps", type=float, default=25.0, help="frame rate for BVH and videos")
    p.add_argument("--meshes", choices=("obj", "ply", "glb"), help="also write a mesh per frame")
    p.add_argument("--no-overlay", action="store_true", help="skip the overlay videos and sheets")
    p.add_argument("--out", type=Path, required=True, metavar="DIR")
    p.add_argument("--overwrite", action="store_true")
    p.set_defaults(func=run)


def _frames(args, rig):
    """Iterator of (index, {name: mask or None}, {name: image or None}) and its length."""
    if args.masks:
        seq = list(load_mask_sequence(args.masks, rig, args.frames))
        return ((i, m, None) for i, m in seq), len(seq)
    spec = parse_video_args(args.videos) if args.videos else args.video_dir
    frames = MultiCameraFrames(spec, rig, args.frames)
    options = {"backdrop": args.backdrop} if args.segment == "chroma" else {}
    segmenter = Segmenter(args.segment, **options)
    if args.segment == "background":
        plates = (parse_video_args(args.background) if args.background else
                  layout_paths(args.video_dir, rig, stem="background") if args.video_dir else None)
        if not plates:
            raise InputError("--segment background needs clean plates: --background CAM=PATH ... "
                             "or a --video-dir with <camera>/background.*")
        for name, plate in plates.items():
            segmenter.set_plate(name, plate)

    def gen():
        with frames:
            for index, images in frames:
                yield index, segmenter.masks(images), images
    return gen(), len(frames)


def _overlay(camera, image, mask, joints):
    out = outline_image(mask, cv2.cvtColor(image, cv2.COLOR_BGR2RGB), camera.name)
    uv = np.round(camera.project(joints)).astype(int)
    for j, parent in enumerate(PARENTS):
        if parent >= 0:
            cv2.line(out, tuple(uv[parent]), tuple(uv[j]), (255, 60, 60), 2, cv2.LINE_AA)
    return out


def run(args):
    out = args.out
    targets = [out / n for n in ("results.jsonl", "motion.bvh", "joints.csv")]
    refuse_existing(targets + ([out / "smoothed.jsonl"] if args.smooth else []), args.overwrite)
    rig = load_rig_arg(args)
    up = world_up(args, rig)
    undist = undistorters(rig)
    pinhole = Rig([undist[c.name].camera for c in rig], up=up, source=rig.source)
    model = BodyModel(load_shape_arg(args), up=up, max_level=args.level)
    frames, n_frames = _frames(args, rig)
    os.makedirs(out, exist_ok=True)
    progress = StageProgress(args.quiet)
    poses, indices, writers, sheets = [], [], {}, []
    tmp = out / "results.jsonl.part"
    with Evaluator(model, pinhole, level=args.level, scale=args.scale) as ev, \
            Evaluator(model, pinhole, level=DEFAULT_LEVEL, scale=1.0, ctx=ev.ctx) as full, \
            open(tmp, "w", encoding="utf-8") as results:
        tracker = Tracker(ev, model, pinhole, args.fitness, args.seed, progress,
                          particles=args.particles)
        for k, (index, masks, images) in enumerate(frames):
            progress.prefix = f"frame {index} ({k + 1}/{n_frames}) "
            if args.save_masks:
                save_masks(args.save_masks, index, masks, overwrite=args.overwrite)
            m = [undist[c.name].mask(masks[c.name]) for c in rig]
            if not args.no_crop:
                m, _ = crop_to_upper_body(pinhole, m, model.shape, up)
            fit, counts, reinit = tracker.fit_frame(m)
            row = result_dict(fit, model, pinhole, counts, ev.observed_pixels, "track",
                              args.fitness, args.seed, args.scale, frame=int(index),
                              reinitialised=bool(reinit))
            results.write(json.dumps(row) + "\n")
            results.flush()
            poses.append(fit.pose)
            indices.append(int(index))
            if images is not None and not args.no_overlay:
                model_masks = full.render_masks(fit.pose)[0]
                joints = model.joint_positions(fit.pose)
                row_pics = []
                for i, cam in enumerate(pinhole):
                    pic = _overlay(cam, undist[cam.name].image(images[cam.name]),
                                   model_masks[i, : cam.height, : cam.width], joints)
                    row_pics.append(pic)
                    if cam.name not in writers:
                        path = out / f"overlay_{cam.name}.mp4"
                        refuse_existing([path], args.overwrite)
                        writers[cam.name] = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"mp4v"),
                                                            args.fps, cam.size)
                    writers[cam.name].write(cv2.cvtColor(pic, cv2.COLOR_RGB2BGR))
                if k == 0 or k == n_frames - 1 or k % max(1, n_frames // 4) == 0:
                    sheets.append((index, row_pics))
    progress.close()
    for w in writers.values():
        w.release()
    os.replace(tmp, out / "results.jsonl")
    poses = np.array(poses)
    write_bvh(out / "motion.bvh", poses, model.shape, up=up, frame_time=1.0 / args.fps,
              overwrite=args.overwrite)
    write_joints_csv(out / "joints.csv", model.joint_positions(poses), indices, overwrite=args.overwrite)
    if args.smooth:
        smooth = smooth_poses(poses, args.smooth)
        lines = [json.dumps({"frame": i, "filter": f"centred moving average, {args.smooth} frames",
                             "dof": Pose(p).to_dict(),
                             "joints": model.joint_positions(p).tolist()})
                 for i, p in zip(indices, smooth)]
        write_text_atomic(out / "smoothed.jsonl", "\n".join(lines) + "\n", args.overwrite)
    if args.meshes:
        write_mesh_sequence(out / "meshes", model, poses, args.level, args.meshes, args.overwrite)
    if sheets:
        write_png(out / "overlay_sheet.png", contact_sheet([r for _, r in sheets]), overwrite=args.overwrite)
    print(f"tracked {len(poses)} frames -> {out}/results.jsonl, motion.bvh, joints.csv"
          + (", overlay_*.mp4, overlay_sheet.png" if sheets else ""), file=sys.stdout)
    return 0

