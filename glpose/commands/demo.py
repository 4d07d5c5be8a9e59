"""``glpose demo``: the main job on the embedded default data.

The default studio rig and the ground-truth seated pose from ``assets/``; silhouettes are
rendered from that pose and damaged (boundary noise, holes, specks), then fitted with the
``combined`` schedule. Prints and writes the result, the overlap dumps and the error against
the ground truth (MPJPE and per-joint errors, millimetres).
"""

import os
from pathlib import Path

import numpy as np

from ..body import BodyModel, export_mesh
from ..calibration import load_rig
from ..evaluator import Evaluator
from ..fileio import refuse_existing, write_json, write_png
from ..pipeline import mpjpe, result_dict
from ..resources import asset_path
from ..skeleton import JOINT_NAMES, Pose
from ..synthetic import camera_images, damage_mask
from .fit import add_fit_args, dump_files, fit_with_args, warn_if_poor, write_dumps


def add_parser(sub):
    p = sub.add_parser(
        "demo", help="run the main job on the embedded default data",
        description=__doc__.strip().splitlines()[0] + " Renders damaged silhouettes of a "
        "ground-truth seated pose in the default studio rig, fits them and reports the error.")
    p.add_argument("--out", type=Path, default=Path("glpose-demo"), help="output folder "
                   "(default ./glpose-demo)")
    add_fit_args(p, body=False, ignore=False, attempts=True)
    p.add_argument("--overwrite", action="store_true", help="replace files in --out")
    p.set_defaults(func=run)


def run(args):
    out = args.out
    result_path = out / "result.json"
    rig = load_rig(asset_path("rigs", "studio.toml"))
    masks_out = [out / "masks" / f"{c.name}.png" for c in rig]
    refuse_existing([result_path, out / "model.glb"] + masks_out
                    + dump_files(out / "dump", rig.names), args.overwrite)
    truth = Pose.load(asset_path("poses", "seated_ground_truth.json"))
    model = BodyModel(up=rig.up)
    rng = np.random.default_rng(args.seed)
    masks = [damage_mask(m, rng) for m in camera_images(model, rig, truth.vector)[0]]
    os.makedirs(out / "masks", exist_ok=True)
    for path, mask in zip(masks_out, masks):
        write_png(path, mask.astype(np.uint8) * 255, args.overwrite)
    if not args.quiet:
        print(f"rendered damaged silhouettes of {len(rig)} cameras into {out / 'masks'}; fitting "
              f"({args.method}, {args.fitness} fitness, {args.particles} particles, scale "
              f"{args.scale})")
    with Evaluator(model, rig, level=args.level, scale=args.scale) as ev:
        fit, counts = fit_with_args(ev, model, rig, masks, args)
        warn_if_poor(fit.quality)
        error, per_joint = mpjpe(model.joint_positions(fit.pose),
                                 model.joint_positions(truth.vector))
        result = result_dict(fit, model, rig, counts, ev.observed_pixels, args.method,
                             args.fitness, args.seed, args.scale, ground_truth=truth.to_dict(),
                             mpjpe_mm=error, joint_errors_mm=per_joint)
        write_json(result_path, result, overwrite=args.overwrite)
        dumps = write_dumps(ev, fit, masks, out / "dump", args.overwrite)
    export_mesh(out / "model.glb", model.vertices(fit.pose, level=args.level)[0],
                model.faces_at(args.level), overwrite=args.overwrite)
    print(f"\nMPJPE {error:.1f} mm over {len(JOINT_NAMES)} joints; {fit.evaluations} evaluations "
          f"in {fit.seconds:.1f} s; cost {fit.cost:.4f} (paper -E {result['paper_fitness']:.4f})")
    print("joint errors (mm): " + ", ".join(f"{n} {e:.0f}" for n, e in per_joint.items()))
    for name, c in result["cameras"].items():
        print(f"  {name:<8} IoU {c['iou']:.3f}  overlap {c['overlap_pixels']:6d}  model "
              f"{c['model_pixels']:6d}  silhouette {c['silhouette_pixels']:6d}")
    print(f"wrote {result_path}, {out / 'model.glb'}, {len(dumps)} pictures in {out / 'dump'}")
    return 0
