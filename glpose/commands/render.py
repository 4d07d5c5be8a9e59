"""``glpose render``: the model's silhouette in every camera as binary PNGs, and overlap dumps.

This is also how synthetic test data is made: the PNGs (0 = background, 255 = silhouette,
at the camera resolution times ``--scale``) are valid ``--observed`` masks for other commands.
"""

from pathlib import Path

import cv2
import numpy as np

from ..body import ALL_PARTS, DEFAULT_LEVEL, LEG_PARTS, MAX_LEVEL, PART_NAMES, BodyModel
from ..camera import MAX_IMAGE_SIDE
from ..errors import InputError
from ..evaluator import Evaluator
from ..fileio import refuse_existing, write_png
from ..overlap import dump_overlaps, dump_paths, overlap_figures, prepare_mask
from ._common import (
    add_rig_args,
    add_shape_arg,
    add_up_arg,
    load_pose_arg,
    load_rig_arg,
    load_shape_arg,
    scale_float,
    world_up,
)

_IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff")


def add_parser(sub):
    p = sub.add_parser(
        "render", help="write the model silhouette of every camera as binary PNGs",
        description="Render the posed body model into every camera of a rig with the GL "
        "evaluator and write <camera>.png (0/255) into --out; with --observed, also write "
        "overlap pictures (observed only, model only, both) of each camera and a sheet.")
    add_rig_args(p)
    p.add_argument("--pose", type=Path, required=True, metavar="POSE.json",
                   help='pose file {"dof": {name: value}}, degrees and metres')
    add_shape_arg(p)
    add_up_arg(p)
    p.add_argument("--level", type=int, default=DEFAULT_LEVEL, choices=range(MAX_LEVEL + 1),
                   help=f"subdivision level drawn (default {DEFAULT_LEVEL})")
    p.add_argument("--scale", type=scale_float, default=1.0,
                   help="resolution scale of the output, e.g. 0.5 (default 1)")
    p.add_argument("--visible", nargs="+", choices=tuple(ALL_PARTS), metavar="PART",
                   help=f"body parts drawn (default all: {', '.join(PART_NAMES)}, and "
                   f"{', '.join(LEG_PARTS)} for a pose with legs)")
    p.add_argument("--out", type=Path, required=True, metavar="DIR", help="output folder")
    p.add_argument("--observed", type=Path, metavar="DIR",
                   help="folder of observed masks <camera>.png: also write overlap dumps")
    p.add_argument("--images", type=Path, metavar="DIR",
                   help="folder of camera images <camera>.png|jpg: draw the model outline on them")
    p.add_argument("--overwrite", action="store_true", help="replace existing output files")
    p.set_defaults(func=run)


def find_image(folder, name, required=True):
    """``folder/<name>.<png|jpg|...>``; FileNotFoundError naming what was looked for."""
    for suffix in _IMAGE_SUFFIXES:
        path = Path(folder) / f"{name}{suffix}"
        if path.is_file():
            return path
    if required:
        raise FileNotFoundError(f"{folder}: no image named {name}.png (or .jpg, ...) for "
                                f"camera {name!r}")
    return None


def read_image(path, grey=False):
    image = cv2.imread(str(path), cv2.IMREAD_GRAYSCALE if grey else cv2.IMREAD_COLOR)
    if image is None:
        raise ValueError(f"{path}: not a readable image")
    return image if grey else image[..., ::-1]


def run(args):
    rig = load_rig_arg(args)
    pose = load_pose_arg(args.pose)
    model = BodyModel(load_shape_arg(args), up=world_up(args, rig), max_level=args.level,
                      body=pose.skeleton.name)  # a pose with legs draws the seated body
    names = rig.names
    silhouettes = [args.out / f"{n}.png" for n in names]
    dumps = (dump_paths(args.out, names, images=args.images is not None)
             if args.observed is not None or args.images is not None else [])
    refuse_existing(silhouettes + dumps, args.overwrite)
    largest = max(max(c.size) for c in rig) * args.scale
    if largest > MAX_IMAGE_SIDE:
        raise InputError(f"--scale {args.scale:g} makes a {largest:.0f}-pixel image, larger than "
                         f"{MAX_IMAGE_SIDE} pixels a side")
    observed = images = None
    if args.observed is not None:
        observed = [read_image(find_image(args.observed, n), grey=True) for n in names]
    if args.images is not None:
        images = [read_image(p) if p else None
                  for p in (find_image(args.images, n, required=False) for n in names)]
    with Evaluator(model, rig, level=args.level, scale=args.scale) as ev:
        masks = ev.render_masks(pose.vector, args.visible)[0]
        cams = ev.cameras
    model_masks = [masks[i, : c.height, : c.width] for i, c in enumerate(cams)]
    obs = None
    if observed is not None:
        obs = [prepare_mask(m, c.size, f"{args.observed}/{c.name}.png")
               for m, c in zip(observed, cams)]
    args.out.mkdir(parents=True, exist_ok=True)
    dumps = []
    if obs is not None or images is not None:
        base = obs if obs is not None else [np.zeros_like(m) for m in model_masks]
        dumps = dump_overlaps(args.out, names, model_masks, base, images, args.overwrite)
    for path, mask in zip(silhouettes, model_masks):
        write_png(path, mask.astype(np.uint8) * 255, overwrite=True)
    for i, cam in enumerate(cams):
        line = f"  {cam.name:<10} {cam.width}x{cam.height}  model {int(model_masks[i].sum()):7d} px"
        if obs is not None:
            f = overlap_figures(model_masks[i], obs[i])
            line += f"  observed {f['observed']:7d}  overlap {f['overlap']:7d}  IoU {f['iou']:.3f}"
        print(line)
    print(f"wrote {len(silhouettes)} silhouettes" + (f" and {len(dumps)} overlap pictures"
                                                    if dumps else "") + f" into {args.out}")
    return 0
