"""Batch benchmark: ``glpose batch`` with 1 and 2 workers, side by side (issue 13's target:
2 workers at least 1.7x faster than 1 on 2 cores), on the local engine and, if installed, Ray.

    python benchmarks/batch.py [--trials 4] [--frames 8] [--engines local ray]
                               [--variants LP_NUM_THREADS=1 OMP_NUM_THREADS=2 ...]

Renders ``--trials`` synthetic mask trials of the studio rig (each its own seeded smooth motion)
into a temporary folder, then tracks them with :func:`glpose.batch.run_batch` once per engine
and worker count, and prints the wall time, the speed-up over 1 worker and whether the results
are bitwise the same in every run. ``--variants`` adds local runs (with ``--variant-workers``,
default 2) with worker environment variables changed from :func:`glpose.batch.worker_env`'s
choice each (llvmpipe's ``LP_NUM_THREADS``, OpenBLAS's ``OMP_NUM_THREADS``). The load average
before and after, and per run the CPU seconds the machine spent on other work, are printed: the
machine may be shared.
"""

import argparse
import importlib.util
import json
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from glpose.batch import run_batch, worker_env  # noqa: E402
from glpose.body import BodyModel  # noqa: E402
from glpose.calibration import load_rig  # noqa: E402
from glpose.evaluator import Evaluator  # noqa: E402
from glpose.resources import asset_path  # noqa: E402
from glpose.segment import save_masks  # noqa: E402
from glpose.skeleton import Pose  # noqa: E402
from glpose.trials import find_trials  # noqa: E402


def motion(n, seed, fps=25.0):
    """(n, 20) poses: the ground truth plus per-DOF slow sinusoids (root ±3 cm, angles
    ±6-15°), seeded."""
    rng = np.random.default_rng(seed)
    base = Pose.load(asset_path("poses", "seated_ground_truth.json")).vector
    t = np.arange(n) / fps
    amp = np.r_[np.full(3, 0.03), np.radians(rng.uniform(6, 15, 17))]
    f, ph = rng.uniform(0.2, 0.8, 20), rng.uniform(0, 2 * np.pi, 20)
    return base + 0.5 * amp * np.sin(2 * np.pi * f * t[:, None] + ph)


def make_trials(root, n_trials, n_frames, scale, particles):
    studio = Path(asset_path("rigs", "studio.toml"))
    rig = load_rig(studio)
    with Evaluator(BodyModel(up=rig.up, max_level=2), rig) as ev:
        for k in range(n_trials):
            masks = ev.render_masks(motion(n_frames, seed=k))
            for i in range(n_frames):
                save_masks(root / "session" / f"trial{k + 1}" / "masks", i,
                           {c.name: masks[i, j, : c.height, : c.width] for j, c in enumerate(rig)})
    (root / "session" / "calibration.toml").write_text(studio.read_text())
    config = root / "track.toml"
    config.write_text(f"scale = {scale}\nparticles = {particles}\nfps = 25\n")
    return find_trials(root, config=config)


def busy_seconds():
    """CPU seconds the whole machine has spent busy since boot (/proc/stat), or None."""
    try:
        fields = [int(v) for v in Path("/proc/stat").read_text().split("\n")[0].split()[1:]]
    except (OSError, ValueError):
        return None
    return (sum(fields) - fields[3] - fields[4]) / os.sysconf("SC_CLK_TCK")  # less idle, iowait


def own_seconds():
    """CPU seconds of this process and its finished children (the local engine's workers)."""
    import resource

    return sum(getattr(resource.getrusage(who), f) for who in (resource.RUSAGE_SELF,
               resource.RUSAGE_CHILDREN) for f in ("ru_utime", "ru_stime"))


def poses(out, trials):
    return [[json.loads(line)["pose_vector"]
             for line in (out / t.name / "results.jsonl").read_text().splitlines()]
            for t in trials]


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--trials", type=int, default=4)
    p.add_argument("--frames", type=int, default=8)
    p.add_argument("--scale", type=float, default=0.25)
    p.add_argument("--particles", type=int, default=10)
    p.add_argument("--engines", nargs="+", choices=("local", "ray"), default=["local", "ray"])
    p.add_argument("--variants", nargs="*", default=[], metavar="NAME=VALUE[,...]",
                   help="also run local workers with these worker environment variables")
    p.add_argument("--variant-workers", type=int, nargs="+", default=[2], metavar="N",
                   help="the worker counts --variants run with (default 2)")
    args = p.parse_args()
    engines = [e for e in args.engines if e == "local" or importlib.util.find_spec("ray")]
    skipped = sorted(set(args.engines) - set(engines))
    cores = len(os.sched_getaffinity(0))
    print(f"{args.trials} trials x {args.frames} frames, scale {args.scale}, "
          f"{args.particles} particles; {cores} cores; load average before "
          f"{os.getloadavg()[0]:.2f}" + (f"; not installed: {', '.join(skipped)}" if skipped
                                         else ""))
    runs = [(e, w, None) for e in engines for w in (1, 2)]
    runs += [("local", w, v) for w in args.variant_workers for v in args.variants]
    with tempfile.TemporaryDirectory(prefix="glpose-batch-bench-") as tmp:
        tmp = Path(tmp)
        trials = make_trials(tmp / "root", args.trials, args.frames, args.scale, args.particles)
        results, first = {}, None
        for k, (engine, workers, variant) in enumerate(runs):
            env = worker_env(workers)
            for item in variant.split(",") if variant else ():
                name, _, value = item.partition("=")
                env[name] = value
            out = tmp / f"out-{k}"
            t0, busy0, own0 = time.perf_counter(), busy_seconds(), own_seconds()
            records, _ = run_batch(trials, out, workers=workers, engine=engine, env=env)
            seconds = time.perf_counter() - t0
            busy, own = busy_seconds() - busy0, own_seconds() - own0
            # other work on the machine: what it was busy with beyond this process's tree
            # (Ray's workers are not our children: for Ray only the machine's total is shown)
            other = (f"other work {busy - own:5.1f} CPU s; this run {own:5.1f} CPU s, "
                     f"{100 * own / (seconds * cores):3.0f} % of the cores") if engine == "local" \
                else f"machine busy {busy:5.1f} CPU s"
            bad = [r["name"] for r in records if r["status"] != "done"]
            if bad:
                raise SystemExit(f"trials not done: {bad}: {[r['error'] for r in records]}")
            trial_s = sorted(r["seconds"] for r in records)
            got = poses(out, trials)
            first = got if first is None else first
            results[engine, workers, variant] = seconds
            base = results.get((engine, 1, None))
            shown = " ".join(f"{k}={v}" for k, v in sorted(env.items())) or "inherited"
            ratio = f"{base / seconds:5.2f}x" if base and workers > 1 else "     "
            print(f"{engine:5s} {workers} worker(s), {shown}: {seconds:6.1f} s "
                  f"({60 * len(trials) / seconds:5.2f} trials/min) {ratio}  "
                  f"results {'identical' if got == first else 'DIFFER'}; {other}; trials "
                  f"{' '.join(f'{t:.1f}' for t in trial_s)} s", flush=True)
    print(f"load average after {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
