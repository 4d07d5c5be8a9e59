"""The prepared check for a machine with a GPU (issue "A frame in two seconds on two CPU cores,
and tracking at video rate on a GPU", item 6), one short run:

    python benchmarks/device_check.py [--out device-check] [--utrecht ../shared/data/utrecht]
                                      [--seconds 1] [--frames 60]

It records what the GL context is (``gl.json``), the evaluator's speed with both rasterisers
side by side (``glpose bench --no-pyrender``: ``bench.json``, ``bench.txt``) and, where the
Utrecht recording is found, tracked frames per second after the first frame with each
rasteriser: ``glpose track`` of 1 frame and of 1 + ``--frames`` frames (frames 100 onwards,
the upper body, as in ARCHITECTURE's tracking figures), each command timed whole, so the
start-up and the first frame cancel in the difference. Everything goes under ``--out``
(replaced), and a summary is printed and written to ``summary.json``. It runs the same way on
a CPU server (llvmpipe), which is where it was tested; the GPU figures of the issue (>= 100,000
evaluations/s, >= 30 tracked frames/s) are its targets on an H100. It needs glpose installed
where it runs (on a machine without a network, from wheels carried there) and, for the
tracking, the recording beside the checkout or at ``--utrecht``.
"""

import argparse
import json
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from glpose.evaluator import RASTERS as CHOICES  # noqa: E402
from glpose.glcontext import context_info, create_context  # noqa: E402

RASTERS = tuple(r for r in CHOICES if r != "auto")  # each rasteriser by name


def parse_args():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--out", type=Path, default=Path("device-check"))
    p.add_argument("--utrecht", type=Path, default=Path("../shared/data/utrecht"))
    p.add_argument("--seconds", type=float, default=1.0, help="per bench measurement")
    p.add_argument("--frames", type=int, default=60, help="tracked frames after the first")
    return p.parse_args()


def glpose(args, log, env=None):
    """Run ``python -m glpose ARGS`` with its output in the file ``log``; its wall time in
    seconds (it must succeed)."""
    t0 = time.perf_counter()
    with open(log, "w") as out:
        subprocess.run([sys.executable, "-m", "glpose", *args], check=True, stdout=out,
                       stderr=subprocess.STDOUT,
                       env=None if env is None else {**os.environ, **env})
    return time.perf_counter() - t0


def track_walls(utrecht, out, frames):
    """{raster: (wall of 1 frame, wall of 1 + frames)} of ``glpose track`` on Utrecht."""
    walls = {}
    for raster in RASTERS:
        walls[raster] = []
        for n in (1, 1 + frames):
            folder = out / f"track-{raster}-{n}"
            walls[raster].append(glpose(
                ["track", "--calib", str(utrecht), "--units", "mm", "--up", "0", "0", "-1",
                 "--video-dir", str(utrecht), "--segment", "background",
                 "--frames", f"100:{100 + n}:1", "--out", str(folder), "--quiet"],
                out / f"track-{raster}-{n}.log", env={"GLPOSE_RASTER": raster}))
    return walls


def main():
    args = parse_args()
    if args.out.exists():
        shutil.rmtree(args.out)
    args.out.mkdir(parents=True)
    ctx = create_context()
    gl = context_info(ctx)
    ctx.release()
    (args.out / "gl.json").write_text(json.dumps(gl, indent=1))
    print(f"GL: {gl['renderer']} ({gl['version']}, {gl['backend']})")
    glpose(["bench", "--no-pyrender", "--quiet", "--seconds", str(args.seconds), "--json",
            str(args.out / "bench.json")], args.out / "bench.txt")
    print((args.out / "bench.txt").read_text())
    rows = json.loads((args.out / "bench.json").read_text())["results"]
    summary = {"gl": gl, "evals_per_s": {
        f"scale {r['scale']:g} P={r['particles']}": {r["raster"]: r["glpose_evals_per_s"],
                                                      r["other_raster"]:
                                                      r["other_raster_evals_per_s"]}
        for r in rows}}
    if args.utrecht.is_dir():
        walls = track_walls(args.utrecht, args.out, args.frames)
        summary["tracking"] = {}
        for raster, (one, many) in walls.items():
            per_frame = (many - one) / args.frames
            summary["tracking"][raster] = {"first_frame_and_start_s": one,
                                           "s_per_frame_after_first": per_frame,
                                           "frames_per_s_after_first": 1.0 / per_frame}
            print(f"{raster}: {1.0 / per_frame:.1f} tracked frames/s after the first "
                  f"({per_frame:.3f} s a frame; start-up and the first frame {one:.1f} s)")
    else:
        print(f"no Utrecht recording at {args.utrecht}: tracking not measured")
    (args.out / "summary.json").write_text(json.dumps(summary, indent=1))
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
