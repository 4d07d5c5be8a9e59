"""``glpose batch`` (glpose.batch): trials found by the documented layout or a manifest, the
same results as sequential runs, finished trials skipped, partial ones resumed, a bad trial
reported while the others finish, and a trial whose worker dies retried without losing its
finished frames, on local processes and (if installed) on Ray."""

import csv
import json
import os
import shutil
import sys
from pathlib import Path

import numpy as np
import pytest

from glpose import batch
from glpose.batch import run_batch
from glpose.cli import main
from glpose.errors import InputError
from glpose.resources import asset_path
from glpose.sequence import PART, TrackSettings, track_sequence
from glpose.trials import Trial, find_trials, load_trials, read_manifest

STUDIO = Path(asset_path("rigs", "studio.toml"))
CONFIG = "scale = 0.25\nparticles = 5\nfps = 25\nno-overlay = true\n"
GOOD = ("s1/t1", "s1/t2")  # s1/t1 is left partial, s1/t2's worker is killed once
BAD = "s2/t1"  # its masks lack a camera
CRASH = "s1/t2"


def crash_once(job):
    """The real runner, except that the first attempt at trial :data:`CRASH` kills its worker
    process (``os._exit``) as frame 1 starts, after frame 0 is in its ``.part``; a marker file
    beside the batch's output folder says it happened."""
    from glpose import tracking

    marker = Path(job.out).parents[job.name.count("/") + 1] / "crashed"
    if job.name == CRASH and not marker.exists():
        real = tracking.Tracker.fit_frame

        def fit_frame(self, masks, *args, **kwargs):
            if self.frames_done == 1:
                marker.touch()
                os._exit(1)
            return real(self, masks, *args, **kwargs)

        tracking.Tracker.fit_frame = fit_frame
    return batch.run_trial(job)


# --- the layout and the manifest (no GL) ------------------------------------------------------


def _touch(path, text=""):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)


def test_find_trials_follows_the_documented_layout(tmp_path):
    root = tmp_path / "root"
    _touch(root / "calibration.toml")  # the root's, for sessions without one
    _touch(root / "s1" / "calibration" / "Calib_board.toml")  # Pose2Sim: one TOML in a folder
    (root / "s1" / "t1" / "masks").mkdir(parents=True)
    _touch(root / "s1" / "t2" / "calibration.toml")  # the trial's own wins
    _touch(root / "s1" / "t2" / "cam1" / "video.avi")
    _touch(root / "s2" / "t10" / "cam1" / "config.xml")  # Utrecht: the trial folder is the rig
    (root / "s2" / "t9").mkdir()  # natural order: t9 before t10; the root's calibration
    (root / "s2" / ".hidden").mkdir()
    (root / "s2" / "masks").mkdir()  # never a trial
    (root / "out" / "s1" / "t1").mkdir(parents=True)  # the batch's own output folder
    config = tmp_path / "track.toml"
    config.write_text("scale = 0.25\nparticles = 7\nsegment = \"chroma\"\n")

    trials = find_trials(root, out=root / "out", config=config)
    assert [t.name for t in trials] == ["s1/t1", "s1/t2", "s2/t9", "s2/t10"]
    by = {t.name: t.settings for t in trials}
    assert by["s1/t1"].calib == root / "s1" / "calibration" / "Calib_board.toml"
    assert by["s1/t1"].masks == root / "s1" / "t1" / "masks" and by["s1/t1"].video_dir is None
    assert by["s1/t2"].calib == root / "s1" / "t2" / "calibration.toml"
    assert by["s1/t2"].video_dir == root / "s1" / "t2" and by["s1/t2"].masks is None
    assert by["s2/t10"].calib == root / "s2" / "t10"
    assert by["s2/t9"].calib == root / "calibration.toml"
    assert all(s.scale == 0.25 and s.particles == 7 and s.segment == "chroma"
               for s in by.values())
    resolved = trials[0].config  # what the trial writes as its config.toml
    assert resolved["particles"] == 7 and resolved["masks"] == str(by["s1/t1"].masks)

    (root / "calibration.toml").unlink()  # s2/t9 has none now: reported, not fatal
    trial = {t.name: t for t in find_trials(root, out=root / "out")}["s2/t9"]
    assert trial.settings is None and "no calibration" in trial.error
    with pytest.raises(InputError, match="holds no trial"):
        find_trials(tmp_path / "root" / "s1" / "t1")
    config.write_text("bogus = 1\n")
    with pytest.raises(InputError, match="track.toml: unknown option 'bogus'"):
        find_trials(root, config=config)


def test_manifest_defaults_trials_and_errors(tmp_path):
    manifest = tmp_path / "batch.toml"
    manifest.write_text("""
[defaults]
scale = 0.25
particles = 8
masks = "shared/masks"

[[trial]]
name = "a/one"
calib = "rigs/a.toml"

[[trial]]
name = "b"
calib = "/abs/rig.toml"
video-dir = "videos/b"
particles = 12
up = [0, 0, -1]

[[trial]]
name = "c"
calib = "rig.toml"
videos = {left = "c/left.avi", right = "c/right.avi"}

[[trial]]
name = "d"
particles = "many"
""")
    trials = load_trials(manifest, config=None)
    assert [t.name for t in trials] == ["a/one", "b", "c", "d"]
    a, b, c, d = (t.settings for t in trials)
    assert a.calib == tmp_path / "rigs" / "a.toml" and a.masks == tmp_path / "shared" / "masks"
    assert a.particles == 8 and a.scale == 0.25
    assert b.video_dir == tmp_path / "videos" / "b" and b.masks is None  # replaces the default
    assert b.particles == 12 and b.up == (0.0, 0.0, -1.0) and str(b.calib) == "/abs/rig.toml"
    assert c.videos == {"left": str(tmp_path / "c" / "left.avi"),
                        "right": str(tmp_path / "c" / "right.avi")} and c.masks is None
    assert d is None and "batch.toml: [[trial]] d" in trials[3].error
    assert "particles: must be a positive integer" in trials[3].error

    for text, message in [
        ("[[trial]]\nname = 'x'\n[[trial]]\nname = 'x'\n", "two trials are named 'x'"),
        ("[[trial]]\nname = '../up'\n", "must be a relative folder path"),
        ("[[trial]]\ncalib = 'r.toml'\n", r"\[\[trial\]\] 1 needs a name"),
        ("[trials]\n", "unknown key"),
        ("[[trial]\n", "not valid TOML"),
        ("[defaults]\nscale = 0.25\n", "lists no"),
    ]:
        manifest.write_text(text)
        with pytest.raises(InputError, match=message) as error:
            read_manifest(manifest)
        assert str(manifest) in str(error.value)


def test_settings_that_cannot_apply_are_errors(tmp_path, capsys, monkeypatch):
    trials = [Trial("x", TrackSettings(calib=str(STUDIO), masks=str(tmp_path)))]
    with pytest.raises(InputError, match="--address .* needs --engine ray"):
        run_batch(trials, tmp_path / "out", address="auto")
    monkeypatch.setitem(sys.modules, "ray", None)  # import ray fails
    with pytest.raises(InputError, match=r'pip install "\.\[cluster\]"'):
        run_batch(trials, tmp_path / "out", engine="ray")
    (tmp_path / "s" / "t" / "masks").mkdir(parents=True)
    (tmp_path / "s" / "calibration.toml").write_text(STUDIO.read_text())
    assert main(["batch", str(tmp_path), "--out", str(tmp_path / "o"), "--engine", "ray"]) == 2
    assert 'pip install ".[cluster]"' in capsys.readouterr().err
    assert not (tmp_path / "o").exists()  # refused before any work


def test_summary_figures():
    rows = [{"quality": {"score": 0.9, "poor": False}}, {"quality": {"score": 0.5, "poor": True}},
            {"quality": None}, {"quality": {"score": 0.4, "poor": False, "doubtful": True}}]
    assert batch.figures(rows) == {"frames": 4, "quality_score": pytest.approx(0.6),
                                   "poor_frames": 1, "doubtful_frames": 1}

def test_worker_threads(monkeypatch):
    monkeypatch.delenv("LP_NUM_THREADS", raising=False)
    monkeypatch.delenv("OMP_NUM_THREADS", raising=False)
    assert batch.worker_env(2, cores=2) == {"LP_NUM_THREADS": "0", "OMP_NUM_THREADS": "1"}
    assert batch.worker_env(2, cores=8) == {"LP_NUM_THREADS": "4", "OMP_NUM_THREADS": "1"}
    monkeypatch.setenv("LP_NUM_THREADS", "3")  # the user's choice: the workers inherit it
    assert batch.worker_env(1, cores=2) == {"OMP_NUM_THREADS": "1"}


# --- runs -------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def recordings(gl_session, tmp_path_factory):
    """Three 2-frame mask trials of the studio rig, each with its own poses (the right elbow
    and the torso's facing differ): s1/t1 and s1/t2 (the session's calibration.toml), and
    s2/t1 (its own calibration) whose masks lack camera ``top``; a track configuration; and
    the results of sequential ``track_sequence`` runs of the good trials, in process."""
    from glpose.body import BodyModel
    from glpose.calibration import load_rig
    from glpose.evaluator import Evaluator
    from glpose.segment import save_masks
    from glpose.skeleton import DOF_INDEX, Pose

    base = tmp_path_factory.mktemp("batch")
    root = base / "root"
    rig = load_rig(STUDIO)
    truth = Pose.load(asset_path("poses", "seated_ground_truth.json")).vector
    with Evaluator(BodyModel(up=rig.up, max_level=2), rig, ctx=gl_session) as ev:
        for t, name in enumerate(GOOD + (BAD,)):
            poses = np.repeat(truth[None], 2, axis=0)
            poses[:, DOF_INDEX["alpha7"]] += np.radians([4.0 * t, 4.0 * t + 5.0])
            poses[:, DOF_INDEX["beta0"]] += np.radians(5.0 * t)
            masks = ev.render_masks(poses)
            for k in range(2):
                save_masks(root / name / "masks", k, {c.name: masks[k, i, : c.height, : c.width]
                                                      for i, c in enumerate(rig)})
    (root / "s1" / "calibration.toml").write_text(STUDIO.read_text())
    (root / BAD / "calibration.toml").write_text(STUDIO.read_text())
    shutil.rmtree(root / BAD / "masks" / "top")
    config = base / "track.toml"
    config.write_text(CONFIG)
    trials = {t.name: t for t in find_trials(root, config=config)}
    reference = {}
    for name in GOOD:
        (base / "sequential" / name).parent.mkdir(parents=True, exist_ok=True)
        rows, _ = track_sequence(trials[name].settings, base / "sequential" / name)
        reference[name] = [r["pose_vector"] for r in rows]
    return root, config, trials, reference


def _rows(folder):
    return [json.loads(line) for line in (folder / "results.jsonl").read_text().splitlines()]


def _leave_partial(trial, out, reference_rows):
    """``out/results.jsonl.part`` as an interrupted run of ``trial`` leaves it after frame 0
    (its settings line, then frame 0's row)."""
    from glpose.calibration import load_rig_checked
    from glpose.sequence import FrameSource, PartFile, result_settings
    from glpose.shape import SubjectShape

    s = trial.settings
    rig = load_rig_checked(s.calib, s.units, s.size)
    source = FrameSource(s, rig)
    out.mkdir(parents=True)
    part = PartFile.create(out / PART, result_settings(s, rig, SubjectShape(), source.files()))
    part.append(reference_rows[0])
    part.close()
    source.close()


def _check_batch(out, reference, records):
    by = {r["name"]: r for r in records}
    assert list(by) == [*GOOD, BAD]
    for name in GOOD:  # bitwise the sequential runs' poses
        assert [r["pose_vector"] for r in _rows(out / name)] == reference[name], name
        assert by[name]["frames"] == 2 and by[name]["quality_score"] > 0.8
        assert not os.path.lexists(out / name / PART)
        assert not [p for p in (out / name).iterdir() if p.name.startswith(".")]
    assert by["s1/t1"]["status"] == "resumed"
    assert by[CRASH]["status"] == "done" and by[CRASH]["attempts"] == 2  # retried, resumed
    bad = by[BAD]
    assert bad["status"] == "failed" and bad["frames"] == 0
    assert "no mask for camera(s) top" in bad["error"] and "000000.png" in bad["error"]
    summary = json.loads((out / "batch_summary.json").read_text())
    assert summary["counts"] == {"done": 1, "resumed": 1, "skipped": 0, "failed": 1}
    assert [t["status"] for t in summary["trials"]] == ["resumed", "done", "failed"]
    with open(out / "batch_summary.csv", newline="") as f:
        table = list(csv.DictReader(f))
    assert [r["name"] for r in table] == [*GOOD, BAD]
    assert table[1]["attempts"] == "2" and "no mask for camera" in table[2]["error"]
    assert float(table[0]["quality_score"]) == pytest.approx(by["s1/t1"]["quality_score"])


@pytest.fixture(scope="module")
def local_batch(recordings, tmp_path_factory):
    """One batch on the local engine with 2 workers: s1/t1 left partial, s1/t2's worker
    killed once (:func:`crash_once`), s2/t1 bad."""
    root, config, trials, reference = recordings
    base = tmp_path_factory.mktemp("local")
    out = base / "out"
    _leave_partial(trials["s1/t1"], out / "s1" / "t1",
                   _rows(root.parent / "sequential" / "s1" / "t1"))
    records, written = run_batch(load_trials(root, out, config), out, workers=2,
                                 runner=crash_once)
    return out, records, written


@pytest.mark.gl
def test_local_batch_resumes_retries_and_matches_sequential_runs(recordings, local_batch):
    out, records, written = local_batch
    assert (out.parent / "crashed").exists()  # the worker really died once
    _check_batch(out, recordings[3], records)
    assert sorted(Path(p).name for p in written) == ["batch_summary.csv", "batch_summary.json"]
    config = (out / "s1" / "t2" / "config.toml").read_text()  # repeats the trial with track
    assert f'out = "{out / "s1" / "t2"}"' in config and "particles = 5" in config


@pytest.mark.gl
def test_a_second_run_skips_finished_trials(recordings, local_batch, capsys):
    root, config, _, reference = recordings
    out, _, _ = local_batch
    before = (out / "s1" / "t1" / "results.jsonl").stat().st_mtime_ns
    code = main(["batch", str(root), "--out", str(out), "--config", str(config), "--workers",
                 "2", "--quiet"])
    assert code == 1  # s2/t1 still fails
    printed = capsys.readouterr().out
    assert "2 skipped, 1 failed" in printed and "s2/t1: failed" in printed
    summary = json.loads((out / "batch_summary.json").read_text())
    assert [t["status"] for t in summary["trials"]] == ["skipped", "skipped", "failed"]
    assert summary["trials"][0]["frames"] == 2 and summary["trials"][0]["seconds"] == 0.0
    assert (out / "s1" / "t1" / "results.jsonl").stat().st_mtime_ns == before
    assert [r["pose_vector"] for r in _rows(out / "s1" / "t1")] == reference["s1/t1"]


@pytest.mark.gl
@pytest.mark.slow
def test_ray_batch_resumes_retries_and_matches_sequential_runs(recordings, tmp_path):
    pytest.importorskip("ray")
    root, config, trials, reference = recordings
    out = tmp_path / "out"
    _leave_partial(trials["s1/t1"], out / "s1" / "t1",
                   _rows(root.parent / "sequential" / "s1" / "t1"))
    records, _ = run_batch(load_trials(root, out, config), out, workers=2, engine="ray",
                           runner=crash_once)
    assert (tmp_path / "crashed").exists()
    _check_batch(out, reference, records)
    assert json.loads((out / "batch_summary.json").read_text())["engine"] == "ray"


@pytest.mark.gl
@pytest.mark.slow
def test_an_interrupted_batch_keeps_finished_frames_and_resumes(recordings, tmp_path, capsys):
    """SIGINT to the batch process alone (as ``kill -INT``): it stops its workers, whose trials
    keep their finished frames, and the same command again resumes them to the sequential
    runs' results."""
    import signal

    from test_resume import cli, finished_lines, interrupt_when

    root, config, _, reference = recordings
    out = tmp_path / "out"
    argv = ["batch", str(root), "--out", str(out), "--config", str(config), "--workers", "2",
            "--quiet"]
    parts = [out / name / PART for name in GOOD]
    code, err = interrupt_when(cli(*argv), lambda: all(finished_lines(p) >= 2 for p in parts),
                               signal.SIGINT, stop_timeout=120)
    assert code == 130 and "run the same command again" in err, err
    for name in GOOD:
        assert (out / name / PART).is_file() and not (out / name / "results.jsonl").exists()
        assert not [p.name for p in (out / name).iterdir() if p.name.startswith(".")]
    assert main(argv) == 1  # s2/t1 fails again
    summary = json.loads((out / "batch_summary.json").read_text())
    assert [t["status"] for t in summary["trials"]] == ["resumed", "resumed", "failed"]
    for name in GOOD:
        assert [r["pose_vector"] for r in _rows(out / name)] == reference[name]


def test_a_finished_run_with_a_later_partial_one_is_reported_not_touched(tmp_path):
    """results.jsonl and a .part in one trial folder (a run over a finished one, interrupted):
    neither is resumed into the other; the trial is reported with what to do, its files kept."""
    trial = Trial("s/t", TrackSettings(calib=str(STUDIO), masks=str(tmp_path)))
    folder = tmp_path / "out" / "s" / "t"
    folder.mkdir(parents=True)
    (folder / "results.jsonl").write_text('{"frame": 0}\n')
    (folder / PART).write_text('{"glpose_track": {}}\n')
    record = batch.plan(trial, tmp_path / "out")
    assert record["status"] == "failed" and "remove results.jsonl.part" in record["error"]
    assert record["frames"] == 1  # the finished run's rows
    assert (folder / PART).read_text() == '{"glpose_track": {}}\n'
    job = batch.plan(trial, tmp_path / "out", overwrite=True)
    assert isinstance(job, batch.Job) and job.overwrite and not job.resume
