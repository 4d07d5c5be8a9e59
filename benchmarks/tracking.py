"""Tracking benchmark on a synthetic sequence (issue: real footage and tracking, §3).

    python benchmarks/tracking.py [--frames 12] [--scale 0.5] [--fps 25] [--compare]

A seeded smooth motion of the default model (every DOF a sum of two slow sinusoids around the
ground-truth seated pose: root ±3 cm, angles ±6-15°) is rendered in the default studio rig,
damaged as in ``glpose demo``, and tracked with :class:`glpose.tracking.Tracker`. Prints the
MPJPE per frame, evaluations per frame and frames per second, beside single-frame ``combined``
fits of the same frames. ``--compare`` also tracks with the earlier local schedule (the seven
hierarchical stages around the previous pose, N = 8, w = 0.7, then the 20-D step with N = 10),
side by side; ``--fps 5`` makes the motion five times faster per frame.
"""

import argparse
import dataclasses
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from glpose import tracking  # noqa: E402
from glpose.body import BodyModel  # noqa: E402
from glpose.calibration import load_rig  # noqa: E402
from glpose.evaluator import Evaluator  # noqa: E402
from glpose.fitting import COMBINED_STEP, HIERARCHICAL  # noqa: E402
from glpose.glcontext import create_context  # noqa: E402
from glpose.pipeline import fit_silhouettes, mpjpe  # noqa: E402
from glpose.resources import asset_path  # noqa: E402
from glpose.skeleton import Pose  # noqa: E402
from glpose.synthetic import camera_images, damage_mask  # noqa: E402
from glpose.tracking import Tracker  # noqa: E402

HIERARCHICAL_TRACK_STAGES = tuple(  # the local schedule tracking used before (for --compare)
    dataclasses.replace(s, n_changes=8, w_start=0.7, init_sigma=0.15, restarts=1, mirror=False,
                        screen=0, preselect=0)
    for s in HIERARCHICAL) + (dataclasses.replace(COMBINED_STEP, n_changes=10),)


def smooth_motion(n, fps=25.0, seed=7):
    """(n, 20) poses: ground truth + per-DOF sums of two sinusoids (0.2-0.8 Hz)."""
    rng = np.random.default_rng(seed)
    base = Pose.load(asset_path("poses", "seated_ground_truth.json")).vector
    t = np.arange(n) / fps
    amp = np.r_[np.full(3, 0.03), np.radians(rng.uniform(6, 15, 17))]
    out = np.repeat(base[None], n, axis=0)
    for _ in range(2):
        f = rng.uniform(0.2, 0.8, 20)
        ph = rng.uniform(0, 2 * np.pi, 20)
        out += 0.5 * amp * np.sin(2 * np.pi * f * t[:, None] + ph)
    return out


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--frames", type=int, default=12)
    p.add_argument("--scale", type=float, default=0.5)
    p.add_argument("--fps", type=float, default=25.0, help="frame rate of the motion")
    p.add_argument("--compare", action="store_true",
                   help="also track with the earlier hierarchical local schedule")
    args = p.parse_args()
    rig = load_rig(asset_path("rigs", "studio.toml"))
    model = BodyModel(up=rig.up)
    truth = smooth_motion(args.frames, fps=args.fps)
    ctx = create_context()
    clean = camera_images(model, rig, truth, ctx)
    rng = np.random.default_rng(0)
    seq = [[damage_mask(m, rng) for m in frame] for frame in clean]
    J = model.joint_positions
    with Evaluator(model, rig, scale=args.scale, ctx=ctx) as ev:
        tracker = Tracker(ev, model, rig, seed=1)
        t0 = time.perf_counter()
        tracked = [tracker.fit_frame(m) for m in seq]
        track_s = time.perf_counter() - t0
        singles = []
        t0 = time.perf_counter()
        for i, m in enumerate(seq):
            ev.set_observed(m)
            singles.append(fit_silhouettes(ev, model, rig, m, seed=100 + i)[0])
        single_s = time.perf_counter() - t0
        if args.compare:
            earlier = tracking.TRACK_STAGES
            tracking.TRACK_STAGES = HIERARCHICAL_TRACK_STAGES
            t0 = time.perf_counter()
            tracker = Tracker(ev, model, rig, seed=1)
            old = [tracker.fit_frame(m) for m in seq]
            old_s = time.perf_counter() - t0
            tracking.TRACK_STAGES = earlier
    te = [mpjpe(J(f.pose), J(t))[0] for (f, _, _), t in zip(tracked, truth)]
    se = [mpjpe(J(f.pose), J(t))[0] for f, t in zip(singles, truth)]
    for i, ((f, _, re), a, b, s) in enumerate(zip(tracked, te, se, singles)):
        print(f"frame {i:2d}: track MPJPE {a:6.1f} mm "
              f"({f.evaluations:5d} evals{', re-init' if re else ''}"
              f"{', still: compass alone' if len(f.stages) == 1 else ''})"
              f"   single combined {b:6.1f} mm ({s.evaluations} evals)")
    tev = np.mean([f.evaluations for f, _, _ in tracked[1:]])
    sev = np.mean([f.evaluations for f in singles])
    still = sum(len(f.stages) == 1 for f, _, re in tracked[1:] if not re)
    print(f"tracking: mean MPJPE {np.mean(te):.1f} mm (median {np.median(te):.1f}), "
          f"{tev:.0f} evals/frame after the first, {len(seq) / track_s:.2f} frames/s, "
          f"{still} still frames (the compass alone)")
    print(f"single-frame combined: mean MPJPE {np.mean(se):.1f} mm (median {np.median(se):.1f}), "
          f"{sev:.0f} evals/frame, {len(seq) / single_s:.2f} frames/s; evaluation ratio "
          f"{tev / sev:.2f}")
    if args.compare:
        oe = [mpjpe(J(f.pose), J(t))[0] for (f, _, _), t in zip(old, truth)]
        oev = np.mean([f.evaluations for f, _, _ in old[1:]])
        print(f"earlier hierarchical local schedule: mean MPJPE {np.mean(oe[1:]):.1f} mm after "
              f"the first frame (this schedule {np.mean(te[1:]):.1f}), {oev:.0f} evals/frame "
              f"(this schedule {tev:.0f}), {len(seq) / old_s:.2f} frames/s")
    ctx.release()


if __name__ == "__main__":
    main()
