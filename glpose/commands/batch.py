"""``glpose batch``: track every trial of a session tree or a manifest (:mod:`glpose.trials`,
:mod:`glpose.batch`)."""

import os
import sys
from pathlib import Path

from ..batch import ENGINES, RETRIES, SUMMARY_CSV, SUMMARY_JSON, failed, run_batch
from ..progress import StageProgress
from ..trials import load_trials
from ._common import non_negative_int, positive_int

EXIT_SOME_FAILED = 1  # the batch ran, and at least one trial failed


def add_parser(sub):
    p = sub.add_parser(
        "batch", help="track many trials: a session tree or a manifest, resumable, in parallel",
        description="Track every trial of ROOT into DIR/<session>/<trial>/ (the outputs of "
        "glpose track), several at a time. ROOT is a folder laid out as "
        "ROOT/<session>/<trial>/, each trial with a calibration (calibration.toml or "
        "calibration/ in the trial, its session or ROOT, or the trial folder itself when it "
        "is a camera layout such as <camera>/config.xml) and either masks/ (as track "
        "--save-masks writes it) or camera videos (track's --video-dir layout: "
        "<camera>/video.*, <camera>/ images or <camera>.avi); or ROOT is a manifest .toml "
        "with a [defaults] table and [[trial]] tables (name, and track's options: calib, "
        "video-dir | masks | videos, frames, units, up, ...). Finished trials are skipped and "
        "interrupted ones resumed (unless --overwrite); a failed trial is reported and the "
        "others finish. Writes DIR/batch_summary.json and .csv. Exit status: 0 when every "
        "trial is done, resumed or skipped, 1 when any failed, 2 for bad options or input.")
    p.add_argument("root", type=Path, metavar="ROOT", help="session tree, or manifest .toml")
    p.add_argument("--out", type=Path, required=True, metavar="DIR")
    p.add_argument("--config", dest="track_config", type=Path, metavar="FILE.toml",
                   help="glpose track options for every trial, as track --config reads them "
                   "(keys are track's option names, e.g. scale = 0.25, segment = \"chroma\"); "
                   "a manifest's tables win over it")
    p.add_argument("--workers", type=positive_int, metavar="N",
                   help="trials run at once, each in its own process (default: the CPU cores; "
                   "on a Ray cluster, its CPUs)")
    p.add_argument("--engine", choices=ENGINES, default="local",
                   help="local: worker processes on this machine (default); ray: Ray tasks, "
                   'on a local Ray or a cluster (--address); needs pip install ".[cluster]"')
    p.add_argument("--address", metavar="ADDR",
                   help="join this Ray cluster (e.g. auto, or ray://HEAD:10001); every node "
                   "needs glpose and the same paths to the data and DIR")
    p.add_argument("--retries", type=non_negative_int, default=RETRIES, metavar="N",
                   help="times a trial whose worker process died is run again, resuming from "
                   f"its finished frames (default {RETRIES})")
    p.add_argument("--overwrite", action="store_true",
                   help="run every trial again from the start, replacing its outputs")
    p.add_argument("--quiet", action="store_true", help="no progress output")
    p.set_defaults(func=run)


def _line(r):
    quality = f", quality {r['quality_score']:.3f}" if r["quality_score"] is not None else ""
    seconds = f", {r['seconds']:.1f} s" if r["seconds"] else ""
    poor = f", {r['poor_frames']} poor" if r["poor_frames"] else ""
    poor += f", {r['doubtful_frames']} doubtful" if r.get("doubtful_frames") else ""
    tries = f", {r['attempts']} attempts" if (r["attempts"] or 0) > 1 else ""
    error = f": {r['error']}" if r["error"] else ""
    return f"  {r['name']}: {r['status']}, {r['frames']} frames{seconds}{quality}{poor}{tries}" \
        f"{error}"


def run(args):
    trials = load_trials(args.root, args.out, args.track_config)
    try:
        records, _ = run_batch(trials, args.out, args.workers, args.engine, args.address,
                               args.overwrite, StageProgress(args.quiet),
                               retries=args.retries, root=args.root)
    except KeyboardInterrupt:  # Ctrl-C or SIGTERM: the workers stopped, keeping their frames
        print(f"glpose batch: finished trials are in {args.out}, interrupted ones keep their "
              "finished frames; run the same command again to resume", file=sys.stderr)
        raise
    counts = {s: sum(r["status"] == s for r in records) for s in ("done", "resumed", "skipped",
                                                                   "failed")}
    print(f"batch of {len(records)} trials -> {args.out}: "
          + ", ".join(f"{n} {s}" for s, n in counts.items() if n))
    for r in records:
        print(_line(r))
    print(f"summary: {os.path.join(args.out, SUMMARY_JSON)}, {os.path.join(args.out, SUMMARY_CSV)}")
    return EXIT_SOME_FAILED if failed(records) else 0
