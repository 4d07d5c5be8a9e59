"""Accuracy benchmark of the fitting schedules (issue: PSO and the paper's fitting schedule).

    python benchmarks/accuracy.py [--poses 20] [--methods full,hierarchical,combined]
        [--fitness paper,xor] [--cma] [--noise] [--focal] [--scale 0.5] [--seed 0]
        [--coarse] [--json FILE]

Poses: ``--poses`` seeded draws from :func:`sample_seated_poses` (documented there). Each pose
is rendered in the default studio rig at 640x480 by glpose, damaged as in ``glpose demo``
(:func:`glpose.synthetic.damage_mask`), and fitted. Reports per (method, fitness): mean and
median MPJPE (mm), the share of poses with every joint within 50 mm, evaluations and seconds
per pose. ``--cma`` adds ``combined`` driven by CMA-ES (package ``cma``) at the same
evaluation budget per stage (``Fitter(optimiser=CMAOptimiser(budgets))``: the same stages,
hull screens, preselected forearms, torso pivot and refinement holds; CMA-ES starts each
stage from its first start position, the current pose or the screen's best candidate, with
sigma = 0.3 of the range, 0.05 for the refinement and combined steps); ``--noise`` and
``--focal`` report how ``combined`` degrades with segmentation noise and with a 1% error in
the focal lengths. ``--coarse`` fits as ``glpose fit --coarse`` does.
"""

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from glpose.body import BodyModel  # noqa: E402
from glpose.calibration import Rig, load_rig  # noqa: E402
from glpose.camera import Camera  # noqa: E402
from glpose.evaluator import Evaluator  # noqa: E402
from glpose.fitting import Fitter  # noqa: E402
from glpose.glcontext import create_context  # noqa: E402
from glpose.hull import SilhouetteTest  # noqa: E402
from glpose.optimisers import CMAOptimiser  # noqa: E402
from glpose.pipeline import fit_silhouettes, mpjpe, search_bounds  # noqa: E402
from glpose.resources import asset_path  # noqa: E402
from glpose.skeleton import DOF_INDEX, N_DOF  # noqa: E402
from glpose.synthetic import camera_images, damage_mask  # noqa: E402

# Plausible seated poses: uniform ranges in degrees (root in metres around the studio seat).
POSE_RANGES = {
    "root_x": (-0.05, 0.05), "root_y": (-0.05, 0.05), "root_z": (0.67, 0.73),
    "alpha0": (-5, 20), "beta0": (-30, 30), "gamma0": (-8, 8),
    "alpha1": (-10, 30), "gamma1": (-15, 15),
    "alpha2": (-5, 15), "gamma2": (-5, 15), "alpha3": (-10, 60), "beta3": (-20, 50),
    "gamma3": (0, 45), "alpha4": (20, 120),
    "alpha5": (-5, 15), "gamma5": (-5, 15), "alpha6": (-10, 60), "beta6": (-20, 50),
    "gamma6": (0, 45), "alpha7": (20, 120),
}


def sample_seated_poses(n, seed=2024):
    """``n`` poses (n, 20): every DOF uniform in :data:`POSE_RANGES`, independently."""
    rng = np.random.default_rng(seed)
    poses = np.zeros((n, N_DOF))
    for name, (lo, hi) in POSE_RANGES.items():
        value = rng.uniform(lo, hi, n)
        poses[:, DOF_INDEX[name]] = value if name.startswith("root") else np.radians(value)
    return poses


def perturbed_focal(rig, factor):
    cams = []
    for c in rig:
        K = c.K.copy()
        K[0, 0] *= factor
        K[1, 1] *= factor
        cams.append(Camera(c.name, K, c.dist, c.R, c.t, c.size))
    return Rig(cams, up=rig.up)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--poses", type=int, default=20)
    p.add_argument("--methods", default="full,hierarchical,combined")
    p.add_argument("--fitness", default="paper,xor")
    p.add_argument("--scale", type=float, default=0.5)
    p.add_argument("--cma", action="store_true")
    p.add_argument("--noise", action="store_true")
    p.add_argument("--focal", action="store_true")
    p.add_argument("--seed", type=int, default=0,
                   help="fit pose i with seed SEED + i (the poses and their damage stay the same)")
    p.add_argument("--draw-everything", action="store_true",
                   help="draw every triangle of every particle (Evaluator draw_fixed_once=False)")
    p.add_argument("--coarse", action="store_true",
                   help="combined's coarse stages one level down at half the scale "
                   "(glpose fit --coarse)")
    p.add_argument("--json", type=Path)
    args = p.parse_args()
    rig = load_rig(asset_path("rigs", "studio.toml"))
    model = BodyModel(up=rig.up)
    truths = sample_seated_poses(args.poses)
    ctx = create_context()
    clean = camera_images(model, rig, truths, ctx)
    rows = []

    def masks_for(i, noise=1.5):
        rng = np.random.default_rng(1000 + i)
        return [damage_mask(m, rng, boundary_noise=noise, holes=3 if noise else 0,
                            specks=6 if noise else 0) for m in clean[i]]

    def run_config(label, method, fitness, fit_rig, noise=1.5, driver="pso"):
        errs, evals, secs, within = [], [], [], []
        with Evaluator(model, fit_rig, scale=args.scale, ctx=ctx,
                       draw_fixed_once=not args.draw_everything) as ev:
            for i, truth in enumerate(truths):
                masks = masks_for(i, noise)
                ev.set_observed(masks)
                bounds = search_bounds(fit_rig, masks, model)
                t0 = time.perf_counter()
                fit, _, _ = fit_silhouettes(ev, model, fit_rig, masks, method, fitness,
                                            seed=args.seed + i, bounds=bounds,
                                            coarse=args.coarse)
                if driver == "cma":  # the same schedule with CMA-ES, PSO's budget per stage
                    budgets = {r.stage: r.evaluations for r in fit.stages}
                    cma = Fitter(ev, model, bounds, fitness=fitness, seed=args.seed + i,
                                 hull=SilhouetteTest(fit_rig, masks),
                                 optimiser=CMAOptimiser(budgets))
                    t0 = time.perf_counter()
                    fit = cma.fit(method)
                pose, n_evals = fit.pose, fit.evaluations
                secs.append(time.perf_counter() - t0)
                e, per = mpjpe(model.joint_positions(pose), model.joint_positions(truth))
                errs.append(e)
                within.append(max(per.values()) <= 50.0)
                evals.append(n_evals)
                print(f"  {label} pose {i:2d}: MPJPE {e:6.1f} mm, worst joint "
                      f"{max(per.values()):6.1f} mm, {n_evals} evals, {secs[-1]:.1f} s",
                      file=sys.stderr)
        row = {"config": label, "method": method, "fitness": fitness, "driver": driver,
               "mean_mpjpe_mm": float(np.mean(errs)), "median_mpjpe_mm": float(np.median(errs)),
               "all_joints_within_50mm": float(np.mean(within)),
               "evaluations_per_pose": float(np.mean(evals)),
               "seconds_per_pose": float(np.mean(secs)),
               "mpjpe_mm": [float(e) for e in errs]}
        rows.append(row)
        print(f"{label:<34} mean {row['mean_mpjpe_mm']:6.1f}  median {row['median_mpjpe_mm']:6.1f}"
              f"  <=50mm {100 * row['all_joints_within_50mm']:5.1f}%  evals "
              f"{row['evaluations_per_pose']:7.0f}  s/pose {row['seconds_per_pose']:5.1f}",
              flush=True)

    best_fitness = args.fitness.split(",")[-1]
    for fitness in args.fitness.split(","):
        for method in args.methods.split(","):
            run_config(f"{method}/{fitness}", method, fitness, rig)
            if args.cma and method == "combined" and fitness == best_fitness:
                run_config(f"{method}/{fitness} (CMA-ES)", method, fitness, rig, driver="cma")
    if args.noise:
        for noise in (0.0, 3.0, 5.0):
            run_config(f"combined/{best_fitness} noise {noise}px", "combined", best_fitness, rig,
                       noise)
    if args.focal:
        run_config(f"combined/{best_fitness} focal +1%", "combined", best_fitness,
                   perturbed_focal(rig, 1.01))
    ctx.release()
    if args.json:
        args.json.write_text(json.dumps({"scale": args.scale, "poses": args.poses, "rows": rows},
                                        indent=1))


if __name__ == "__main__":
    main()
