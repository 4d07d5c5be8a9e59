"""A sequence tracked whole against the same sequence tracked as chunks in parallel
(``glpose track --chunks``; issue: many recordings, §3).

    python benchmarks/chunks.py [--frames 40] [--chunks 2] [--overlap 5] [--scale 0.5]
                                [--masks MASKS --calib RIG --units mm --up 0 0 -1 --select A:B:C]

By default the seeded smooth motion of ``benchmarks/tracking.py`` is rendered in the studio rig,
damaged as in ``glpose demo`` and saved as masks; ``--masks`` tracks saved masks instead (for
example those ``glpose track --save-masks`` wrote of the Utrecht recording). Both runs go through
the library calls the command makes, one after the other on the same machine, and the script
prints their wall-clock seconds and ratio, each boundary's agreement (mean joint distance of the
two chunks on the shared frames) and, for the synthetic motion, the MPJPE of both against the
truth.
"""

import argparse
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
sys.path.insert(0, str(Path(__file__).resolve().parent))

from tracking import smooth_motion  # noqa: E402

from glpose.body import BodyModel  # noqa: E402
from glpose.calibration import load_rig  # noqa: E402
from glpose.chunks import track_chunked  # noqa: E402
from glpose.glcontext import create_context  # noqa: E402
from glpose.resources import asset_path  # noqa: E402
from glpose.segment import save_masks  # noqa: E402
from glpose.sequence import TrackSettings, track_sequence  # noqa: E402
from glpose.synthetic import camera_images, damage_mask  # noqa: E402


def synthetic_masks(folder, frames):
    rig = load_rig(asset_path("rigs", "studio.toml"))
    model = BodyModel(up=rig.up)
    truth = smooth_motion(frames)
    ctx = create_context()
    clean = camera_images(model, rig, truth, ctx)
    ctx.release()
    rng = np.random.default_rng(0)
    for k, frame in enumerate(clean):
        save_masks(folder, k, {c.name: damage_mask(m, rng) for c, m in zip(rig, frame)})
    return model.joint_positions(truth)


def mpjpe_mm(rows, truth):
    fitted = np.array([list(r["joints"].values()) for r in rows])
    return 1000.0 * np.linalg.norm(fitted - truth, axis=2).mean(axis=1)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--frames", type=int, default=40, help="frames of the synthetic motion")
    p.add_argument("--chunks", type=int, default=2)
    p.add_argument("--overlap", type=int, default=5)
    p.add_argument("--scale", type=float, default=0.5)
    p.add_argument("--masks", help="saved masks to track instead of the synthetic motion")
    p.add_argument("--calib", help="their calibration")
    p.add_argument("--units")
    p.add_argument("--up", type=float, nargs=3)
    p.add_argument("--select", help="frames of --masks, A:B:C")
    args = p.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        if args.masks:
            truth, settings = None, TrackSettings(
                calib=args.calib, masks=args.masks, units=args.units, up=args.up,
                frames=args.select, scale=args.scale, fps=25.0, no_overlay=True)
        else:
            truth = synthetic_masks(tmp / "masks", args.frames)
            settings = TrackSettings(calib=str(asset_path("rigs", "studio.toml")),
                                     masks=str(tmp / "masks"), scale=args.scale, fps=25.0,
                                     no_overlay=True)
        t0 = time.perf_counter()
        whole, _ = track_sequence(settings, tmp / "whole")
        whole_s = time.perf_counter() - t0
        t0 = time.perf_counter()
        rows, _, report = track_chunked(settings, tmp / "chunked", args.chunks, args.overlap)
        chunked_s = time.perf_counter() - t0
    print(f"{len(whole)} frames: whole {whole_s:.1f} s, {args.chunks} chunks {chunked_s:.1f} s "
          f"(ratio {whole_s / chunked_s:.2f}x; each chunk: "
          + ", ".join(f"{c['n_frames']} frames {c['seconds']:.1f} s" for c in report["chunks"])
          + ")")
    for b in report["boundaries"]:
        print(f"chunks {b['chunks'][0]}/{b['chunks'][1]}: shared frames {b['shared_frames']}, "
              f"agreement {', '.join(f'{a:.1f}' for a in b['agreement_mm'])} mm; switched after "
              f"frame {b['switch_frame']}")
    if truth is not None:
        a, b = mpjpe_mm(whole, truth), mpjpe_mm(rows, truth)
        print(f"MPJPE against the truth: whole mean {a.mean():.1f} mm (max {a.max():.1f}), "
              f"chunked mean {b.mean():.1f} mm (max {b.max():.1f})")
    else:
        diff = 1000.0 * np.mean([np.linalg.norm(np.array(list(x["joints"].values()))
                                                - np.array(list(y["joints"].values())),
                                                axis=1).mean() for x, y in zip(whole, rows)])
        print(f"chunked against whole: mean joint distance {diff:.1f} mm")


if __name__ == "__main__":
    main()
