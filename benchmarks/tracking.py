"""Tracking benchmark on a synthetic sequence (issue: real footage and tracking, §3).

    python benchmarks/tracking.py [--frames 12] [--scale 0.5]

A seeded smooth motion of the default model (every DOF a sum of two slow sinusoids around the
ground-truth seated pose: root ±3 cm, angles ±6-15°) is rendered in the default studio rig,
damaged as in ``glpose demo``, and tracked with :class:`glpose.tracking.Tracker`. Prints the
MPJPE per frame, evaluations per frame and frames per second, beside single-frame ``combined``
fits of the same frames.
"""

import argparse
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from glpose.body import BodyModel  # noqa: E402
from glpose.calibration import load_rig  # noqa: E402
from glpose.evaluator import Evaluator  # noqa: E402
from glpose.glcontext import create_context  # noqa: E402
from glpose.pipeline import fit_silhouettes, mpjpe  # noqa: E402
from glpose.resources import asset_path  # noqa: E402
from glpose.skeleton import Pose  # noqa: E402
from glpose.synthetic import camera_images, damage_mask  # noqa: E402
from glpose.tracking import Tracker  # noqa: E402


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
    args = p.parse_args()
    rig = load_rig(asset_path("rigs", "studio.toml"))
    model = BodyModel(up=rig.up)
    truth = smooth_motion(args.frames)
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
    te = [mpjpe(J(f.pose), J(t))[0] for (f, _, _), t in zip(tracked, truth)]
    se = [mpjpe(J(f.pose), J(t))[0] for f, t in zip(singles, truth)]
    for i, ((f, _, re), a, b, s) in enumerate(zip(tracked, te, se, singles)):
        print(f"frame {i:2d}: track MPJPE {a:6.1f} mm "
              f"({f.evaluations:5d} evals{', re-init' if re else ''})"
              f"   single combined {b:6.1f} mm ({s.evaluations} evals)")
    tev = np.mean([f.evaluations for f, _, _ in tracked[1:]])
    sev = np.mean([f.evaluations for f in singles])
    print(f"tracking: mean MPJPE {np.mean(te):.1f} mm (median {np.median(te):.1f}), "
          f"{tev:.0f} evals/frame after the first, {len(seq) / track_s:.2f} frames/s")
    print(f"single-frame combined: mean MPJPE {np.mean(se):.1f} mm (median {np.median(se):.1f}), "
          f"{sev:.0f} evals/frame, {len(seq) / single_s:.2f} frames/s; evaluation ratio "
          f"{tev / sev:.2f}")
    ctx.release()


if __name__ == "__main__":
    main()
