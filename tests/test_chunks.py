"""``glpose track --chunks`` (glpose.chunks): a sequence split into overlapping chunks tracked in
worker processes and stitched where neighbours agree, against the same sequence tracked whole."""

import json
from pathlib import Path

import numpy as np
import pytest

from glpose.chunks import CHUNKS_FOLDER, split_frames, stitch, track_chunked
from glpose.cli import main
from glpose.errors import InputError
from glpose.resources import asset_path
from glpose.sequence import TrackSettings, track_sequence

STUDIO = Path(asset_path("rigs", "studio.toml"))
N_FRAMES = 10


def test_split_frames_shares_overlap_and_covers_every_frame():
    parts = split_frames(list(range(0, 40, 2)), 3, overlap=2)
    assert [p[0] for p in parts] == [0, 10, 22] and [p[-1] for p in parts] == [12, 24, 38]
    assert sorted(set(sum(parts, []))) == list(range(0, 40, 2))
    for earlier, later in zip(parts, parts[1:]):
        assert later[:2] == earlier[-2:]
    with pytest.raises(InputError, match="too few for 3 chunks"):
        split_frames(list(range(8)), 3, overlap=2)
    with pytest.raises(InputError, match="--overlap must be at least 1"):
        split_frames(list(range(8)), 2, overlap=0)


def _row(frame, offset):
    return {"frame": frame, "joints": {"a": [offset, 0.0, 0.0], "b": [0.0, offset, 0.0]}}


def test_stitch_switches_where_the_chunks_agree_best():
    first = [_row(f, 0.0) for f in range(6)]
    later = [_row(3, 0.010), _row(4, 0.002), _row(5, 0.004), _row(6, 0.0), _row(7, 0.0)]
    rows, (boundary,) = stitch([first, later])
    assert [r["frame"] for r in rows] == list(range(8))
    assert [r["chunk"] for r in rows] == [0] * 5 + [1] * 3  # switched after frame 4
    assert boundary["shared_frames"] == [3, 4, 5]
    assert boundary["agreement_mm"] == pytest.approx([10.0, 2.0, 4.0])
    assert boundary["switch_frame"] == 4


@pytest.fixture(scope="module")
def sequence(gl_session, tmp_path_factory):
    """Masks of a smooth 10-frame motion in the studio rig, its truth, and the sequence
    tracked whole (in process)."""
    from glpose.body import BodyModel
    from glpose.calibration import load_rig
    from glpose.evaluator import Evaluator
    from glpose.segment import save_masks
    from glpose.skeleton import Pose

    base = tmp_path_factory.mktemp("chunks")
    rig = load_rig(STUDIO)
    truth = Pose.load(asset_path("poses", "seated_ground_truth.json")).vector
    t = np.arange(N_FRAMES)[:, None] / 25.0
    rng = np.random.default_rng(5)
    amp = np.r_[np.full(3, 0.02), np.radians(rng.uniform(4, 10, 17))]
    poses = truth + amp * np.sin(2 * np.pi * rng.uniform(0.3, 0.8, 20) * t)
    model = BodyModel(up=rig.up, max_level=2)
    with Evaluator(model, rig, ctx=gl_session) as ev:
        masks = ev.render_masks(poses)
    for k in range(N_FRAMES):
        save_masks(base / "masks", k, {c.name: masks[k, i, : c.height, : c.width]
                                       for i, c in enumerate(rig)})
    settings = TrackSettings(calib=str(STUDIO), masks=str(base / "masks"), scale=0.25,
                             particles=5, fps=25.0, no_overlay=True)
    whole, _ = track_sequence(settings, base / "whole")
    return base, settings, model.joint_positions(poses), whole


def _mpjpe_mm(rows, truth):
    fitted = np.array([[row["joints"][j] for j in row["joints"]] for row in rows])
    return 1000.0 * np.linalg.norm(fitted - truth, axis=2).mean(axis=1)


def test_chunked_track_matches_the_whole_sequence(sequence):
    base, settings, truth, whole = sequence
    out = base / "chunked"
    rows, written, report = track_chunked(settings, out, chunks=2, overlap=3, workers=2)
    assert [r["frame"] for r in rows] == list(range(N_FRAMES))
    on_disk = [json.loads(line) for line in (out / "results.jsonl").read_text().splitlines()]
    assert [r["pose_vector"] for r in on_disk] == [r["pose_vector"] for r in rows]
    (boundary,) = report["boundaries"]
    assert boundary["shared_frames"] == [2, 3, 4]
    assert boundary["switch_frame"] in boundary["shared_frames"]
    assert [r["chunk"] for r in rows] == [0 if r["frame"] <= boundary["switch_frame"] else 1
                                          for r in rows]
    # both chunks track the same motion: where they switch they agree to a few millimetres,
    # and the stitched sequence is as close to the truth as the sequence tracked whole
    assert boundary["agreement_at_switch_mm"] < 20.0
    assert _mpjpe_mm(rows, truth).mean() < _mpjpe_mm(whole, truth).mean() + 10.0
    assert _mpjpe_mm(rows, truth).max() < 60.0
    assert json.loads((out / "chunks.json").read_text())["boundaries"][0] == boundary
    assert {Path(p).name for p in written} >= {"results.jsonl", "motion.bvh", "chunks.json"}
    assert not (out / CHUNKS_FOLDER).exists()  # the chunks' own folders are gone


def test_chunked_settings_that_cannot_apply_are_errors(sequence, tmp_path, capsys):
    base, settings, _, _ = sequence
    common = ["track", "--calib", str(STUDIO), "--masks", str(base / "masks"), "--quiet",
              "--out", str(tmp_path / "o")]
    assert main(common + ["--chunks", "2", "--save-masks", str(tmp_path / "m")]) == 2
    assert "--save-masks cannot apply with --chunks" in capsys.readouterr().err
    assert main(common + ["--workers", "2"]) == 2
    assert "--workers apply only with --chunks" in capsys.readouterr().err
    assert main(common + ["--chunks", "4", "--overlap", "3"]) == 2
    assert "too few for 4 chunks" in capsys.readouterr().err
    (tmp_path / "o" / CHUNKS_FOLDER).mkdir(parents=True)
    assert main(common + ["--chunks", "2", "--overlap", "3"]) == 2
    assert "pass --resume" in capsys.readouterr().err
    assert not (tmp_path / "o" / "results.jsonl").exists()


def test_an_interrupted_chunked_track_resumes_to_the_same_rows(sequence, tmp_path):
    """SIGINT to ``glpose track --chunks 2`` once both chunks have a finished frame: the
    chunks keep their finished frames in ``OUT/.chunks``, and the same command with
    ``--resume`` ends with the rows of an uninterrupted chunked run."""
    import signal

    from test_resume import cli, finished_lines, interrupt_when

    base, settings, _, _ = sequence
    reference, _, _ = track_chunked(settings, tmp_path / "reference", chunks=2, overlap=3,
                                    workers=2)
    out = tmp_path / "out"
    argv = ["track", "--calib", str(STUDIO), "--masks", str(base / "masks"), "--scale", "0.25",
            "--particles", "5", "--fps", "25", "--no-overlay", "--quiet", "--chunks", "2",
            "--overlap", "3", "--workers", "2", "--out", str(out)]
    parts = [out / CHUNKS_FOLDER / f"chunk_{c:03d}" / "results.jsonl.part" for c in (0, 1)]
    code, err = interrupt_when(cli(*argv), lambda: all(finished_lines(p) >= 2 for p in parts),
                               signal.SIGINT, stop_timeout=120)
    assert code == 130, err
    assert all(p.is_file() for p in parts) and not (out / "results.jsonl").exists()
    assert main(argv + ["--resume"]) == 0
    rows = [json.loads(line) for line in (out / "results.jsonl").read_text().splitlines()]
    assert [r["pose_vector"] for r in rows] == [r["pose_vector"] for r in reference]
    assert [r["chunk"] for r in rows] == [r["chunk"] for r in reference]
