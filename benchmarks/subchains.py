"""Time saved by evaluating the independent sub-chains' swarms in one GPU batch.

    python benchmarks/subchains.py [--poses 5] [--scale 0.5]

Beyond the paper (its §VII): given the torso, the head, left-arm and right-arm sub-chains are
independent, so their swarms run in lockstep and every step is one evaluator call with all
their particles. This fits the same poses with the ``hierarchical`` schedule run batched and
run one stage after another (the paper's order), side by side in one run, and prints seconds,
evaluations and MPJPE of both.
"""

import argparse
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
sys.path.insert(0, str(Path(__file__).resolve().parent))

from accuracy import sample_seated_poses  # noqa: E402

from glpose.body import BodyModel  # noqa: E402
from glpose.calibration import load_rig  # noqa: E402
from glpose.evaluator import Evaluator  # noqa: E402
from glpose.fitting import Fitter  # noqa: E402
from glpose.glcontext import create_context  # noqa: E402
from glpose.hull import SilhouetteTest  # noqa: E402
from glpose.pipeline import mpjpe, search_bounds  # noqa: E402
from glpose.resources import asset_path  # noqa: E402
from glpose.synthetic import camera_images, damage_mask  # noqa: E402


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--poses", type=int, default=5)
    p.add_argument("--scale", type=float, default=0.5)
    args = p.parse_args()
    rig = load_rig(asset_path("rigs", "studio.toml"))
    model = BodyModel(up=rig.up)
    truths = sample_seated_poses(args.poses)
    ctx = create_context()
    clean = camera_images(model, rig, truths, ctx)
    rows = {True: [], False: []}
    with Evaluator(model, rig, scale=args.scale, ctx=ctx) as ev:
        for i, truth in enumerate(truths):
            rng = np.random.default_rng(1000 + i)
            masks = [damage_mask(m, rng) for m in clean[i]]
            ev.set_observed(masks)
            bounds = search_bounds(rig, masks, model)
            for batched in (True, False):
                t0 = time.perf_counter()
                fit = Fitter(ev, model, bounds, seed=i, hull=SilhouetteTest(rig, masks)).fit(
                    "hierarchical", batched=batched)
                dt = time.perf_counter() - t0
                err = mpjpe(model.joint_positions(fit.pose), model.joint_positions(truth))[0]
                rows[batched].append((dt, fit.evaluations, err))
    ctx.release()
    for batched, label in ((False, "one stage after another"), (True, "sub-chains batched")):
        a = np.array(rows[batched])
        print(f"{label:<26} {a[:, 0].mean():6.2f} s/pose  {a[:, 1].mean():7.0f} evals  "
              f"MPJPE {a[:, 2].mean():6.1f} mm")
    print(f"time ratio batched / sequential: "
          f"{np.mean([r[0] for r in rows[True]]) / np.mean([r[0] for r in rows[False]]):.2f}")


if __name__ == "__main__":
    main()
