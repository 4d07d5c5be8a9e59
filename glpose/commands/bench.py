"""``glpose bench``: particle evaluations per second of the GL evaluator against a pyrender loop.

One evaluation = one pose against all cameras of the default studio rig (4 x 640 x 480) at the
default subdivision level: the model and overlap pixel counts of eq. 9. The glpose figure is
measured for P = 10, 40, 160 particles per batch at resolution scales 1, 1/2, 1/4; the
baseline is what a user would write without glpose: skin on the CPU, then with pyrender one
render per particle per camera, the depth read back and the counts taken in numpy. pyrender
runs in a subprocess (its EGL platform terminates the shared EGL display when a renderer is
deleted, which can break the evaluator's context). ``--soak N`` runs N batches and reports the
resident memory (VmRSS) at the start, middle and end.
"""

import json
import os
import platform
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

from .. import __version__
from ..body import DEFAULT_LEVEL, BodyModel
from ..calibration import load_rig
from ..evaluator import Evaluator
from ..fileio import refuse_existing, write_json
from ..glcontext import context_info, create_context
from ..overlap import prepare_mask
from ..progress import StageProgress
from ..resources import asset_path
from ..skeleton import neutral_seated_pose
from ._common import non_negative_int, positive_float, scale_float

PARTICLES = (10, 40, 160)
SCALES = (1.0, 0.5, 0.25)
SPLIT_PARTICLES = (10, 160)  # where the time goes is shown for these, at scale 1
STAGE_SCALES = (1.0, 0.5)  # the schedule's stage batches are measured at these
STAGES = ("kinematics", "upload_skin", "draw", "count", "readback")


def add_parser(sub):
    p = sub.add_parser(
        "bench", help="measure evaluations/s of the GL evaluator against a pyrender loop",
        description="Measure particle evaluations per second (one pose against all four cameras "
        "of the default rig, 640x480, default subdivision level) for P = 10, 40, 160 and "
        "resolution scales 1, 1/2, 1/4, and the same fitness computed with a pyrender loop "
        "(one render per particle per camera, depth read back, counted in numpy) in a "
        "subprocess; print a table with the ratios and where the time goes.")
    p.add_argument("--json", type=Path, metavar="FILE", help="also write the figures as JSON")
    p.add_argument("--soak", type=non_negative_int, default=0, metavar="N",
                   help="run N batches of P = 10 and report resident memory (e.g. 10000)")
    p.add_argument("--soak-scale", type=scale_float, default=0.25, metavar="S",
                   help="resolution scale of the soak batches (default 0.25)")
    p.add_argument("--quick", action="store_true",
                   help="short measurements (about 0.3 s each) for a smoke test")
    p.add_argument("--seconds", type=positive_float, default=2.0,
                   help="minimum time per measurement (default 2)")
    p.add_argument("--no-pyrender", action="store_true", help="skip the pyrender baseline")
    p.add_argument("--quiet", action="store_true", help="no progress on stderr")
    p.add_argument("--overwrite", action="store_true", help="replace an existing --json file")
    p.set_defaults(func=run)


def step_done(bar, label):
    """Count one measurement done on the bench's bar (:meth:`glpose.progress.StageProgress.task`:
    steps done / total, rate, ETA), ``label`` naming it."""
    bar.set_postfix_str(label, refresh=False)
    bar.update()


def resident_mib():
    """VmRSS of this process from /proc/self/status, MiB (None where there is no /proc)."""
    try:
        with open("/proc/self/status", encoding="ascii") as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1]) / 1024.0
    except OSError:
        pass
    return None


def bench_poses(n, seed=0):
    """(n, 20) poses around the neutral seated pose (radians, metres)."""
    rng = np.random.default_rng(seed)
    poses = np.repeat(neutral_seated_pose().vector[None], n, axis=0)
    poses[:, 3:] += np.radians(rng.uniform(-20.0, 20.0, (n, 17)))
    poses[:, :3] += rng.uniform(-0.05, 0.05, (n, 3))
    return poses


def stage_batches(model, n_particles=10, seed=0):
    """Batches like those of the fitting schedule's stages: [(label, transforms, groups)].

    For every group of :data:`glpose.fitting.HIERARCHICAL` (one swarm per stage, the stages
    of a group in one batch, the parts of earlier groups visible and the rest hidden, as in
    :meth:`~glpose.fitting.Fitter.run_stages`), for a refinement block (one forearm, all
    visible) and for the combined step (everything moves): ``n_particles`` poses per swarm,
    the stage's DOF varied by up to 20 degrees (or 5 cm) around a seated pose."""
    from ..body import PART_NAMES
    from ..fitting import COMBINED_STEP, HIERARCHICAL, REFINEMENT
    from ..skeleton import DOF_INDEX

    rng = np.random.default_rng(seed)
    base = bench_poses(1, seed)[0]

    def swarm(stage, visible):
        poses = np.repeat(base[None], n_particles, axis=0)
        for name in stage.dofs:
            spread = 0.05 if name.startswith("root") else np.radians(20.0)
            poses[:, DOF_INDEX[name]] += rng.uniform(-spread, spread, n_particles)
        return model.joint_transforms(poses, visible)

    out, fitted, groups = [], set(), {}
    for stage in HIERARCHICAL:
        groups.setdefault(stage.group, []).append(stage)
    for group in groups.values():
        swarms = [swarm(st, tuple(sorted(fitted | set(st.parts)))) for st in group]
        out.append((" + ".join(st.name for st in group), np.concatenate(swarms),
                    [len(w) for w in swarms]))
        fitted |= {p for st in group for p in st.parts}
    for stage in (REFINEMENT[-1], COMBINED_STEP):
        out.append((stage.name, swarm(stage, PART_NAMES), [n_particles]))
    return out


def measure(ev, poses, seconds, groups=None):
    """Evaluations per second over at least ``seconds`` of back-to-back batches of ``poses``
    (P, 20), or of joint transforms (P, 12, 4, 4) in ``groups``."""
    if np.ndim(poses) == 4:
        def evaluate(_):
            return ev.evaluate_transforms(poses, groups)
    else:
        evaluate = ev.evaluate
    evaluate(poses)  # warm up (allocation, shader variants)
    batches, t0 = 0, time.perf_counter()
    while True:
        evaluate(poses)
        batches += 1
        elapsed = time.perf_counter() - t0
        if elapsed >= seconds and batches >= 2:
            return len(poses) * batches / elapsed, 1e3 * elapsed / batches


def split(ev, poses, batches):
    """Milliseconds per stage (GPU waited for after each, so they add up)."""
    ev.profile = True
    totals = dict.fromkeys(STAGES, 0.0)
    try:
        for _ in range(batches):
            ev.evaluate(poses)
            for key in STAGES:
                totals[key] += ev.last_timings.get(key, 0.0)
    finally:
        ev.profile = False
    return {k: 1e3 * v / batches for k, v in totals.items()}


def pyrender_baseline(rig_path, observed, scales, seconds, level):
    """Run :func:`_pyrender_worker` in a subprocess; returns {scale: evaluations/s}."""
    import tempfile

    with tempfile.TemporaryDirectory() as tmp:
        np.savez(Path(tmp) / "observed.npz", *observed)
        job = {"rig": str(rig_path), "observed": str(Path(tmp) / "observed.npz"),
               "scales": list(scales), "seconds": seconds, "level": level, "particles": 10}
        env = {**os.environ, "PYOPENGL_PLATFORM": "egl"}
        code = "from glpose.commands.bench import _pyrender_worker; _pyrender_worker()"
        done = subprocess.run([sys.executable, "-c", code], input=json.dumps(job), text=True,
                              capture_output=True, env=env, timeout=1800)
    if done.returncode != 0:
        raise RuntimeError(f"the pyrender baseline failed:\n{done.stderr[-3000:]}")
    return {float(k): v for k, v in json.loads(done.stdout.strip().splitlines()[-1]).items()}


def _pyrender_worker():
    """The baseline (subprocess side): reads a job as JSON on stdin, prints the result."""
    import pyrender
    import trimesh

    job = json.loads(sys.stdin.read())
    rig = load_rig(job["rig"])
    model = BodyModel(up=rig.up)
    triangles = model.triangles_at(job["level"])
    loaded = np.load(job["observed"])
    observed = [loaded[f"arr_{i}"] for i in range(len(loaded.files))]
    poses = bench_poses(job["particles"], seed=1)
    result = {}
    for scale in job["scales"]:
        cams = [c.undistorted().scaled(scale) for c in rig]
        obs = [prepare_mask(o, c.size) for o, c in zip(observed, cams)]
        scene = pyrender.Scene()
        nodes = [scene.add(pyrender.IntrinsicsCamera(c.K[0, 0], c.K[1, 1], c.K[0, 2] + 0.5,
                                                     c.K[1, 2] + 0.5, znear=0.05, zfar=20.0),
                           pose=np.linalg.inv(c.view_matrix_gl())) for c in cams]
        renderer = pyrender.OffscreenRenderer(*cams[0].size)

        def batch():
            vertices = model.vertices(poses, job["level"])  # CPU skinning
            counts = []
            for v in vertices:
                node = scene.add(pyrender.Mesh.from_trimesh(
                    trimesh.Trimesh(v, triangles, process=False)))
                for cam_node, o in zip(nodes, obs):
                    scene.main_camera_node = cam_node
                    depth = renderer.render(scene, flags=pyrender.RenderFlags.DEPTH_ONLY)
                    covered = depth > 0
                    counts.append((np.count_nonzero(covered), np.count_nonzero(covered & o)))
                scene.remove_node(node)
            return counts

        batch()
        n, t0 = 0, time.perf_counter()
        while n < 1 or time.perf_counter() - t0 < job["seconds"]:
            batch()
            n += 1
        result[scale] = len(poses) * n / (time.perf_counter() - t0)
        renderer.delete()
    print(json.dumps(result))


def other_raster(raster):
    """The rasteriser that ``raster`` (``"draw"`` or ``"compute"``) is not."""
    return "draw" if raster == "compute" else "compute"


def machine():
    model = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo", encoding="ascii", errors="replace") as f:
            names = [ln.split(":", 1)[1].strip() for ln in f if ln.startswith("model name")]
        model = names[0] if names else model
    except OSError:
        pass
    return {"cpu": model, "cpus": os.cpu_count(), "python": platform.python_version(),
            "system": platform.platform()}


def run(args):
    seconds = 0.3 if args.quick else args.seconds
    refuse_existing([args.json], args.overwrite)
    rig_path = asset_path("rigs", "studio.toml")
    rig = load_rig(rig_path)
    model = BodyModel(up=rig.up)
    poses = bench_poses(max(PARTICLES))
    ctx = create_context()
    gl = context_info(ctx)
    stages = stage_batches(model)
    steps = (len(SCALES) * len(PARTICLES) + len(SPLIT_PARTICLES) + (not args.no_pyrender)
             + len(STAGE_SCALES))
    progress = StageProgress(args.quiet)
    bar = progress.task(steps + (args.soak > 0), "step", "bench")
    rows, splits = [], {}
    try:
        with Evaluator(model, rig, ctx=ctx) as ev:
            observed = list(ev.render_masks(neutral_seated_pose())[0])
            triangles = ev.n_triangles
        for scale in SCALES:  # the default rasteriser and the other one, side by side
            with (Evaluator(model, rig, scale=scale, ctx=ctx) as ev,
                  Evaluator(model, rig, scale=scale, ctx=ctx,
                            raster=other_raster(ev.raster)) as other):
                for e in (ev, other):
                    e.set_observed(observed)
                for P in PARTICLES:
                    rate, ms = measure(ev, poses[:P], seconds)
                    rows.append({"scale": scale, "size": list(ev.tile_size), "particles": P,
                                 "raster": ev.raster, "glpose_evals_per_s": rate,
                                 "ms_per_batch": ms, "other_raster": other.raster,
                                 "other_raster_evals_per_s": measure(other, poses[:P],
                                                                     seconds)[0]})
                    step_done(bar, f"glpose scale {scale:g} P={P}")
                if scale == 1.0:
                    for P in SPLIT_PARTICLES:
                        splits[P] = split(ev, poses[:P], 3 if args.quick or P > 40 else 10)
                        step_done(bar, f"time split P={P}")
        stage_rows = []
        for scale in STAGE_SCALES:  # drawing the fixed parts once per group, or every time,
            # and the coarse fidelity of combined's coarse stages (fixed parts once)
            with (Evaluator(model, rig, scale=scale, ctx=ctx, draw_fixed_once=False) as every,
                  Evaluator(model, rig, scale=scale, ctx=ctx) as once,
                  once.coarser(observed) as coarse):
                for ev in (every, once):
                    ev.set_observed(observed)
                for label, T, groups in stages:
                    row = {"stage": label, "scale": scale, "particles": len(T),
                           "swarms": len(groups), "coarse_level": coarse.level,
                           "coarse_scale": coarse.scale}
                    for key, ev in (("draw_everything", every), ("draw_fixed_once", once),
                                    ("coarse", coarse)):
                        row[key + "_evals_per_s"] = measure(ev, T, seconds, groups)[0]
                    row["speed_up"] = (row["draw_fixed_once_evals_per_s"]
                                       / row["draw_everything_evals_per_s"])
                    row["coarse_speed_up"] = (row["coarse_evals_per_s"]
                                              / row["draw_fixed_once_evals_per_s"])
                    stage_rows.append(row)
            step_done(bar, f"stage batches scale {scale:g}")
        baseline = {}
        if not args.no_pyrender:
            baseline = pyrender_baseline(rig_path, observed, SCALES, seconds, DEFAULT_LEVEL)
            step_done(bar, "pyrender baseline")
        soak = run_soak(model, rig, ctx, observed, args, bar) if args.soak else None
    finally:
        progress.close()
        ctx.release()
    for row in rows:
        base = baseline.get(row["scale"])
        row["pyrender_evals_per_s"] = base
        row["ratio"] = row["glpose_evals_per_s"] / base if base else None
    report = {"glpose": __version__, "machine": machine(), "gl": gl, "level": DEFAULT_LEVEL,
              "triangles_per_view": triangles, "cameras": len(rig), "results": rows,
              "time_split_ms": {str(k): v for k, v in splits.items()}, "stages": stage_rows,
              "soak": soak}
    print_report(report)
    if args.json is not None:
        write_json(args.json, report, overwrite=args.overwrite)
        print(f"wrote {args.json}")
    return 0


def run_soak(model, rig, ctx, observed, args, bar):
    """N batches of P = 10; VmRSS after warm-up, at the middle and at the end (shown on the
    bench's ``bar`` every 100 batches)."""
    poses = bench_poses(10, seed=2)
    marks = {}
    with Evaluator(model, rig, scale=args.soak_scale, ctx=ctx) as ev:
        ev.set_observed(observed)
        for _ in range(20):
            ev.evaluate(poses)
        marks["start"] = resident_mib()
        t0 = time.perf_counter()
        for i in range(args.soak):
            ev.evaluate(poses)
            if i + 1 == args.soak // 2:
                marks["middle"] = resident_mib()
            if (i + 1) % 100 == 0 and not args.quiet:
                mib = resident_mib()
                bar.set_postfix_str(f"soak {i + 1}/{args.soak} batches, VmRSS "
                                    + (f"{mib:.1f} MiB" if mib is not None else "unknown"))
        marks["end"] = resident_mib()
        elapsed = time.perf_counter() - t0
    step_done(bar, f"soak {args.soak} batches")
    return {"batches": args.soak, "particles": 10, "scale": args.soak_scale,
            "seconds": elapsed, "vmrss_mib": marks}


def print_report(r):
    gl, m = r["gl"], r["machine"]
    print(f"glpose {r['glpose']} bench: {r['cameras']} cameras, level {r['level']} "
          f"({r['triangles_per_view']} triangles per view), one evaluation = one pose x all "
          "cameras")
    print(f"machine: {m['cpu']}, {m['cpus']} CPUs; GL: {gl['renderer']} ({gl['version']}, "
          f"{gl['backend']})")
    first = r["results"][0] if r["results"] else {"raster": "-", "other_raster": "-"}
    print(f"glpose ev/s with the default rasteriser ({first['raster']}; ratio against "
          f"pyrender) and with the other one ({first['other_raster']}; speed-up of the "
          "default against it)")
    print(f"{'scale':>5} {'size':>9} {'P':>4} {'glpose ev/s':>12} {'ms/batch':>9} "
          f"{'pyrender ev/s':>14} {'ratio':>7} {'other ev/s':>11} {'speed-up':>8}")
    for row in r["results"]:
        base, other = row["pyrender_evals_per_s"], row["other_raster_evals_per_s"]
        print(f"{row['scale']:>5g} {'x'.join(map(str, row['size'])):>9} {row['particles']:>4} "
              f"{row['glpose_evals_per_s']:>12.1f} {row['ms_per_batch']:>9.1f} "
              + (f"{base:>14.1f} {row['ratio']:>6.1f}x" if base else f"{'-':>14} {'-':>7}")
              + f" {other:>11.1f} {row['glpose_evals_per_s'] / other:>7.2f}x")
    for P, s in r["time_split_ms"].items():
        total = sum(s.values())
        parts = ", ".join(f"{k} {v:.1f}" for k, v in s.items())
        print(f"time split at scale 1, P={P} (ms per batch, GPU waited for after each stage; "
              f"total {total:.1f}): {parts}")
    if r["stages"]:
        print("stage batches (10 particles per swarm): evaluations/s drawing every triangle of "
              "every particle, drawing each swarm's fixed parts once, and at the coarse "
              "fidelity of combined's coarse stages (a level down at half the scale, fixed "
              "parts once; speed-up against fixed once)")
        print(f"{'scale':>5} {'P':>4}  {'every triangle':>14} {'fixed once':>11} {'speed-up':>8}"
              f"  {'coarse':>14} {'speed-up':>8}  stage")
        for row in r["stages"]:
            coarse = f"L{row['coarse_level']} {row['coarse_scale']:g}"
            print(f"{row['scale']:>5g} {row['particles']:>4}  "
                  f"{row['draw_everything_evals_per_s']:>14.1f} "
                  f"{row['draw_fixed_once_evals_per_s']:>11.1f} {row['speed_up']:>7.2f}x  "
                  f"{coarse:>7} {row['coarse_evals_per_s']:>6.1f} "
                  f"{row['coarse_speed_up']:>7.2f}x  {row['stage']}")
    if r["soak"]:
        s = r["soak"]
        rss = ", ".join(f"{k} {v:.1f}" for k, v in s["vmrss_mib"].items() if v is not None)
        print(f"soak: {s['batches']} batches of P={s['particles']} at scale {s['scale']:g} in "
              f"{s['seconds']:.0f} s; VmRSS (MiB): {rss}")
