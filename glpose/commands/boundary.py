"""``glpose boundary``: the paper's boundary case (§VI-B, Fig. 3).

Only the two lower-arm DOF ``beta3`` (shoulder rotation about the upper arm) and ``alpha4``
(elbow) are free, every other DOF at the ground truth; many independent PSO runs with the
exponential schedule and the paper's fitness (eq. 9) show how reliably PSO finds the optimum
of this multimodal 2-D function, and the fitness surface over the grid is drawn as a PNG.
"""

import os
from pathlib import Path

import cv2
import numpy as np

from ..body import BodyModel
from ..calibration import load_rig
from ..evaluator import Evaluator
from ..fileio import refuse_existing, write_json, write_png
from ..fitness import get_fitness
from ..progress import StageProgress
from ..pso import PSO, ExponentialInertia, run_swarms_batched
from ..resources import asset_path
from ..skeleton import DOF_BOUNDS_DEG, DOF_INDEX, Pose
from ..synthetic import camera_images, damage_mask
from ._common import non_negative_int, positive_float, positive_int

FREE = ("beta3", "alpha4")


def add_parser(sub):
    p = sub.add_parser("boundary", help="the paper's 2-DOF boundary case (§VI-B)",
                       description=__doc__.strip().splitlines()[0])
    p.add_argument("--runs", type=positive_int, default=100, help="independent PSO runs")
    p.add_argument("--n-changes", type=positive_int, default=20,
                   help="N of the exponential inertia schedule (eq. 10)")
    p.add_argument("--grid", type=positive_float, default=2.0, help="surface grid step, degrees")
    p.add_argument("--scale", type=float, choices=(1.0, 0.5, 0.25), default=0.5)
    p.add_argument("--seed", type=non_negative_int, default=0)
    p.add_argument("--out", type=Path, default=Path("glpose-boundary"), help="output folder")
    p.add_argument("--overwrite", action="store_true")
    p.add_argument("--quiet", action="store_true")
    p.set_defaults(func=run)


def surface_image(B, A, F, optima, truth, scale=3):
    """Heat map of the cost F (rows alpha4, columns beta3), optima (x) and the truth (o)."""
    norm = (F - F.min()) / max(np.ptp(F), 1e-12)
    img = cv2.applyColorMap((255 * (1 - norm)).astype(np.uint8), cv2.COLORMAP_VIRIDIS)
    img = cv2.resize(img[::-1], None, fx=scale, fy=scale, interpolation=cv2.INTER_NEAREST)
    h, w = img.shape[:2]
    to_px = lambda b, a: (int((b - B[0]) / (B[-1] - B[0]) * (w - 1)),  # noqa: E731
                          int((1 - (a - A[0]) / (A[-1] - A[0])) * (h - 1)))
    for b, a in optima:
        cv2.drawMarker(img, to_px(b, a), (255, 255, 255), cv2.MARKER_TILTED_CROSS, 8, 1)
    cv2.circle(img, to_px(*truth), 7, (0, 0, 255), 2)
    pad = np.full((h + 40, w + 60, 3), 255, np.uint8)
    pad[10 : 10 + h, 50 : 50 + w] = img
    cv2.putText(pad, "beta3 (deg) ->", (50, h + 32), cv2.FONT_HERSHEY_SIMPLEX, 0.45, (0, 0, 0), 1)
    cv2.putText(pad, "alpha4", (2, 20), cv2.FONT_HERSHEY_SIMPLEX, 0.4, (0, 0, 0), 1)
    for a in (A[0], A[-1]):
        cv2.putText(pad, f"{a:.0f}", (5, to_px(B[0], a)[1] + 14), cv2.FONT_HERSHEY_SIMPLEX, 0.4,
                    (0, 0, 0), 1)
    for b in (B[0], B[-1]):
        cv2.putText(pad, f"{b:.0f}", (40 + to_px(b, A[0])[0], h + 22), cv2.FONT_HERSHEY_SIMPLEX,
                    0.4, (0, 0, 0), 1)
    return pad


def run(args):
    json_path, png_path = args.out / "boundary.json", args.out / "surface.png"
    refuse_existing([json_path, png_path], args.overwrite)
    rig = load_rig(asset_path("rigs", "studio.toml"))
    truth = Pose.load(asset_path("poses", "seated_ground_truth.json"))
    model = BodyModel(up=rig.up)
    rng = np.random.default_rng(args.seed)
    idx = np.array([DOF_INDEX[n] for n in FREE])
    bounds = np.radians(np.array([DOF_BOUNDS_DEG[n] for n in FREE]).T)
    fitness = get_fitness("paper")
    masks = [damage_mask(m, rng) for m in camera_images(model, rig, truth.vector)[0]]
    progress = StageProgress(args.quiet)
    with Evaluator(model, rig, scale=args.scale) as ev:
        T = ev.set_observed(masks)

        def cost(X):
            poses = np.repeat(truth.vector[None], len(X), axis=0)
            poses[:, idx] = X
            m, o = ev.evaluate(poses)
            return fitness(m, o, T)

        swarms = [PSO(bounds, 10, ExponentialInertia(args.n_changes), rng.integers(2**63))
                  for _ in range(args.runs)]
        step = [0]

        def f_batch(items):
            step[0] += 1
            costs = cost(np.concatenate([X for _, X in items]))
            progress("boundary runs", step[0], float(costs.min()), swarms[items[0][0]].schedule.w,
                     sum(s.evaluations for s in swarms))
            return np.split(costs, np.cumsum([len(X) for _, X in items])[:-1])

        results = run_swarms_batched(f_batch, swarms)
        progress.close()
        B = np.arange(DOF_BOUNDS_DEG["beta3"][0], DOF_BOUNDS_DEG["beta3"][1] + 1e-9, args.grid)
        A = np.arange(DOF_BOUNDS_DEG["alpha4"][0], DOF_BOUNDS_DEG["alpha4"][1] + 1e-9, args.grid)
        bb, aa = np.meshgrid(B, A)
        grid = np.radians(np.stack([bb.ravel(), aa.ravel()], 1))
        F = np.concatenate([cost(grid[i : i + 2000]) for i in range(0, len(grid), 2000)])
        F = F.reshape(aa.shape)
        truth_deg = np.array([truth[n] for n in FREE])
        truth_cost = float(cost(np.radians(truth_deg)[None])[0])
    best = np.array([r.best_cost for r in results])
    found = np.degrees(np.array([r.best_position for r in results]))
    ang = np.linalg.norm(found - truth_deg, axis=1)
    summary = {
        "free_dof": list(FREE), "runs": args.runs, "n_changes": args.n_changes,
        "scale": args.scale, "seed": args.seed,
        "optimum_mean": float(best.mean()), "optimum_std": float(best.std()),
        "paper_optimum_mean": -3.3079, "paper_optimum_std": 0.0054,
        "angular_error_mean_deg": float(ang.mean()),
        "within_2deg_share": float((ang <= 2.0).mean()),
        "truth_deg": truth_deg.tolist(), "truth_cost": truth_cost,
        "grid_minimum_cost": float(F.min()),
        "grid_minimum_deg": [float(bb.ravel()[F.argmin()]), float(aa.ravel()[F.argmin()])],
        "mean_evaluations_per_run": float(np.mean([r.evaluations for r in results])),
        "optima_deg": found.tolist(),
    }
    os.makedirs(args.out, exist_ok=True)
    write_json(json_path, summary, overwrite=args.overwrite)
    write_png(png_path, cv2.cvtColor(surface_image(B, A, F, found, truth_deg), cv2.COLOR_BGR2RGB),
              args.overwrite)
    print(f"{args.runs} runs over ({', '.join(FREE)}): optimum -E mean {best.mean():.4f}, std "
          f"{best.std():.4f} (paper: -3.3079, 0.0054 with its own model and footage)")
    print(f"angular error to the ground truth: mean {ang.mean():.2f} deg; within 2 deg: "
          f"{100 * (ang <= 2).mean():.0f}% of runs; truth cost {summary['truth_cost']:.4f}, "
          f"grid minimum {F.min():.4f}")
    print(f"wrote {json_path}, {png_path}")
    return 0
