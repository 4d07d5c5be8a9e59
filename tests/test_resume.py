"""Signals during ``fit`` and ``track``, and ``track --resume``: an interrupted run keeps its
finished frames, leaves no half-written output under a final name, and resumes to exactly the
results of a run that was never interrupted."""

import json
import os
import signal
import subprocess
import sys
import threading
import time
import tomllib
from pathlib import Path

import numpy as np
import pytest
import tomli_w

from glpose.calibration import load_rig
from glpose.cli import main
from glpose.resources import asset_path
from glpose.segment import save_masks
from glpose.skeleton import DOF_INDEX, Pose

pytestmark = pytest.mark.gl
ROOT = Path(__file__).resolve().parents[1]
STUDIO = asset_path("rigs", "studio.toml")
FRAMES = 4


@pytest.fixture(scope="module")
def sequence(gl_session, tmp_path_factory):
    """A 4-frame mask sequence of the studio rig (the right elbow bending), and its frames as
    grey-on-blue images for chroma keying: (mask folder, [--videos items])."""
    import cv2

    from glpose.body import BodyModel
    from glpose.synthetic import camera_images

    root = tmp_path_factory.mktemp("sequence")
    rig = load_rig(STUDIO)
    truth = Pose.load(asset_path("poses", "seated_ground_truth.json")).vector
    poses = np.repeat(truth[None], FRAMES, axis=0)
    poses[:, DOF_INDEX["alpha7"]] += np.radians(4.0) * np.arange(FRAMES)
    frames = camera_images(BodyModel(up=rig.up), rig, poses, ctx=gl_session)
    videos = []
    for k, masks in enumerate(frames):
        save_masks(root / "masks", k, {c.name: m for c, m in zip(rig, masks)})
        for c, m in zip(rig, masks):
            image = np.zeros(m.shape + (3,), np.uint8)
            image[:] = (200, 40, 20)
            image[m] = (128, 128, 128)
            (root / "images" / c.name).mkdir(parents=True, exist_ok=True)
            cv2.imwrite(str(root / "images" / c.name / f"{k:04d}.png"), image)
    videos = [f"{c.name}={root / 'images' / c.name}" for c in rig]
    return root / "masks", videos


def _default_sigint():
    """In the child: Ctrl-C's default action, as in a terminal. A suite started in the
    background (``make test &``, ``nohup``) hands its children SIGINT ignored, and Python
    then installs no KeyboardInterrupt handler, so the SIGINT these tests send would do
    nothing."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def cli(*argv):
    """``python -m glpose`` in a subprocess that imports this checkout (Popen, not waited),
    with SIGINT's default action whatever this process inherited."""
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH",
                                                                                   "")])}
    return subprocess.Popen([sys.executable, "-m", "glpose", *map(str, argv)], env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            preexec_fn=_default_sigint)


def interrupt_when(process, ready, sig, timeout=300, stop_timeout=None):
    """Send ``sig`` once ``ready()`` is true (within ``timeout`` seconds), then wait for the
    process to stop (within ``stop_timeout``, default ``timeout``); returns (exit code,
    stderr)."""
    t0 = time.monotonic()
    while not ready():
        if process.poll() is not None:
            raise AssertionError(f"finished before the signal: {process.communicate()[1]}")
        if time.monotonic() - t0 > timeout:
            process.kill()
            raise AssertionError("never became ready")
        time.sleep(0.05)
    process.send_signal(sig)
    _, err = process.communicate(timeout=timeout if stop_timeout is None else stop_timeout)
    return process.returncode, err


def interrupt_on_stderr(process, marker, sig, timeout=300):
    """Send ``sig`` once ``marker`` (bytes) has appeared on the process's stderr, read as it
    comes (a progress bar rewrites its line with carriage returns, so not by lines), then wait
    for the process to stop; returns (exit code, stderr). Unlike a timer, this is mid-run on
    a machine of any speed."""
    seen, found = bytearray(), threading.Event()
    fd = process.stderr.fileno()

    def read():
        while data := os.read(fd, 4096):
            seen.extend(data)
            if marker in seen:
                found.set()
        found.set()  # the stream ended: the process is done either way

    reader = threading.Thread(target=read, daemon=True)
    reader.start()
    if not found.wait(timeout):
        process.kill()
        raise AssertionError(f"{marker!r} never appeared on stderr")
    if marker not in seen or process.poll() is not None:
        process.wait(timeout)
        raise AssertionError(f"finished before the signal: {seen.decode(errors='replace')}")
    process.send_signal(sig)
    process.wait(timeout)
    reader.join(timeout)
    process.stdout.close()
    process.stderr.close()
    return process.returncode, seen.decode(errors="replace")


def lines(path):
    return path.read_text().splitlines() if path.is_file() else []


def finished_lines(path):
    """Complete lines of a file being written (a row longer than the writer's buffer can be
    seen half written)."""
    return path.read_bytes().count(b"\n") if path.is_file() else 0


def rows(path):
    return [json.loads(line) for line in lines(path)]


def same_results(a, b):
    """Rows equal in everything but the wall-clock time."""
    strip = [{k: v for k, v in r.items() if k != "seconds"} for r in a]
    return strip == [{k: v for k, v in r.items() if k != "seconds"} for r in b]


def test_track_sigint_then_resume_matches_an_uninterrupted_run(sequence, tmp_path, capsys):
    masks, _ = sequence
    base = [str(a) for a in ("track", "--calib", STUDIO, "--masks", masks, "--scale", "0.25",
                             "--quiet")]
    assert main(base + ["--out", str(tmp_path / "whole")]) == 0
    whole = rows(tmp_path / "whole" / "results.jsonl")
    assert [r["frame"] for r in whole] == list(range(FRAMES))

    out = tmp_path / "cut"
    part = out / "results.jsonl.part"
    code, err = interrupt_when(cli(*base, "--out", out), lambda: finished_lines(part) >= 2,
                               signal.SIGINT)
    assert code == 130 and "Traceback" not in err and "--resume" in err
    kept = lines(part)
    assert 2 <= len(kept) <= FRAMES  # the settings line and the finished frames
    assert "glpose_track" in json.loads(kept[0])
    assert sorted(p.name for p in out.iterdir()) == ["results.jsonl.part"]  # nothing else

    # without --resume the partial run is refused and left as it is
    capsys.readouterr()
    assert main(base + ["--out", str(out)]) == 2
    assert "a partial run is here" in capsys.readouterr().err
    assert lines(part) == kept
    # other settings: refused, the partial run left as it is
    assert main(base + ["--seed", "3", "--out", str(out), "--resume"]) == 2
    assert "other settings or inputs (seed=0)" in capsys.readouterr().err
    assert lines(part) == kept

    assert main(base + ["--out", str(out), "--resume"]) == 0
    assert same_results(rows(out / "results.jsonl"), whole)
    assert not part.exists()
    assert (out / "motion.bvh").read_text() == (tmp_path / "whole" / "motion.bvh").read_text()
    assert (out / "joints.csv").read_text() == (tmp_path / "whole" / "joints.csv").read_text()


def test_track_sigterm_with_videos_leaves_no_half_video_then_resumes(sequence, tmp_path):
    import cv2

    _, videos = sequence
    out = tmp_path / "out"
    part = out / "results.jsonl.part"
    argv = ["track", "--calib", STUDIO, "--videos", *videos, "--segment", "chroma", "--scale",
            "0.25", "--quiet", "--save-masks", tmp_path / "saved", "--out", out]
    code, err = interrupt_when(cli(*argv), lambda: finished_lines(part) >= 2, signal.SIGTERM)
    assert code == 143 and "Traceback" not in err
    assert sorted(p.name for p in out.iterdir()) == ["results.jsonl.part"]  # no MP4, no temp
    done = len(lines(part)) - 1
    process = cli(*argv, "--resume")
    _, err = process.communicate(timeout=300)
    assert process.returncode == 0, err
    assert [r["frame"] for r in rows(out / "results.jsonl")] == list(range(FRAMES))
    for name in ("left", "top"):
        video = cv2.VideoCapture(str(out / f"overlay_{name}.mp4"))
        assert int(video.get(cv2.CAP_PROP_FRAME_COUNT)) == FRAMES  # rebuilt for every frame
        video.release()
        assert len(list((tmp_path / "saved" / name).glob("*.png"))) == FRAMES
    assert not [p.name for p in out.iterdir() if p.name.startswith(".")]
    assert done >= 1


@pytest.mark.parametrize("sig,code", [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_fit_signal_leaves_nothing_behind(sequence, tmp_path, sig, code):
    masks, _ = sequence
    frame = tmp_path / "frame"
    frame.mkdir()
    for camera in load_rig(STUDIO):
        os.link(masks / camera.name / "000000.png", frame / f"{camera.name}.png")
    before = sorted(p.name for p in tmp_path.iterdir())
    process = cli("fit", "--calib", STUDIO, "--masks", frame, "--scale", "0.25", "--out",
                  tmp_path / "result.json", "--dump", tmp_path / "dump")
    # signal it mid-run, once its progress bar is on stderr (to a pipe the bar writes a line
    # when it starts and then every 30 s), seconds before any output is written: a 4 s timer
    # fired after the end on a machine where the whole run takes 3 s
    returncode, err = interrupt_on_stderr(process, b"fit: ", sig)
    assert returncode == code and "Traceback" not in err
    assert sorted(p.name for p in tmp_path.iterdir()) == before


def test_overwrite_removes_a_linked_part_file_without_following_it(sequence, tmp_path):
    masks, _ = sequence
    out = tmp_path / "out"
    out.mkdir()
    victim = tmp_path / "victim.txt"
    victim.write_text("the user's own file\n")
    os.symlink(victim, out / "results.jsonl.part")
    assert main([str(a) for a in ("track", "--calib", STUDIO, "--masks", masks, "--frames",
                                  "0:2", "--scale", "0.25", "--quiet", "--out", out,
                                  "--overwrite")]) == 0
    assert victim.read_text() == "the user's own file\n"
    assert not (out / "results.jsonl").is_symlink()
    assert [r["frame"] for r in rows(out / "results.jsonl")] == [0, 1]
    assert not os.path.lexists(out / "results.jsonl.part")


def _interrupted_run(sequence, tmp_path, monkeypatch, *extra):
    """Run track in process and interrupt it as frame 1 starts fitting (its masks saved):
    returns the command line, whose .part then holds frame 0."""
    from glpose import tracking

    masks, _ = sequence
    rig = tmp_path / "rig.toml"
    rig.write_text(Path(STUDIO).read_text())
    argv = [str(a) for a in ("track", "--calib", rig, "--masks", masks, "--frames", "0:3",
                             "--scale", "0.25", "--particles", "5", "--quiet", "--out",
                             tmp_path / "out", *extra)]
    real = tracking.Tracker.fit_frame

    def fit_frame(self, frame_masks, *args, **kwargs):
        if self.frames_done == 1:
            raise KeyboardInterrupt
        return real(self, frame_masks, *args, **kwargs)

    monkeypatch.setattr(tracking.Tracker, "fit_frame", fit_frame)
    assert main(argv) == 130
    monkeypatch.setattr(tracking.Tracker, "fit_frame", real)
    assert len(lines(tmp_path / "out" / "results.jsonl.part")) == 2
    return argv


def test_resume_refuses_changed_inputs_and_settings(sequence, tmp_path, monkeypatch, capsys):
    argv = _interrupted_run(sequence, tmp_path, monkeypatch)
    part = tmp_path / "out" / "results.jsonl.part"
    kept = lines(part)
    detections = tmp_path / "kp" / "left"
    detections.mkdir(parents=True)
    (detections / "left_000000000000_keypoints.json").write_text('{"people": []}')
    capsys.readouterr()
    assert main(argv + ["--resume", "--keypoints", str(tmp_path / "kp")]) == 2
    assert "keypoints=None" in capsys.readouterr().err  # the run had none
    rig = tmp_path / "rig.toml"
    data = tomllib.loads(rig.read_text())
    data["cam_0"]["matrix"][0][0] += 10.0  # the first camera's focal length
    rig.write_text(tomli_w.dumps(data))
    capsys.readouterr()
    assert main(argv + ["--resume"]) == 2  # same path, other calibration
    assert "other settings or inputs (inputs=" in capsys.readouterr().err
    assert main(argv + ["--resume", "--save-masks", str(tmp_path / "m")]) == 2
    assert "save_masks=None" in capsys.readouterr().err
    assert lines(part) == kept


def test_resume_accepts_masks_the_frame_in_flight_saved(sequence, tmp_path, monkeypatch):
    saved = tmp_path / "saved"
    argv = _interrupted_run(sequence, tmp_path, monkeypatch, "--save-masks", saved)
    in_flight = sorted((saved / name / "000001.png") for name in ("left", "top"))
    assert all(p.is_file() for p in in_flight)
    in_flight[0].unlink()  # interrupted between two cameras' masks
    assert main(argv + ["--resume"]) == 0
    assert [r["frame"] for r in rows(tmp_path / "out" / "results.jsonl")] == [0, 1, 2]
    assert all(len(list((saved / c.name).glob("*.png"))) == 3 for c in load_rig(STUDIO))


def test_a_damaged_part_line_is_an_error_not_a_silent_cut(sequence, tmp_path, monkeypatch,
                                                          capsys):
    argv = _interrupted_run(sequence, tmp_path, monkeypatch)
    part = tmp_path / "out" / "results.jsonl.part"
    text = part.read_text().splitlines()
    part.write_text(text[0] + "\n" + text[1][:-40] + "\n")  # a complete line, cut short
    capsys.readouterr()
    assert main(argv + ["--resume"]) == 2
    assert "line 2 is damaged" in capsys.readouterr().err
    part.write_text(text[0] + "\n" + text[1][:-40])  # cut short before its newline: dropped
    assert main(argv + ["--resume"]) == 0
    assert [r["frame"] for r in rows(tmp_path / "out" / "results.jsonl")] == [0, 1, 2]


def test_an_interruption_while_the_exports_are_written_resumes(sequence, tmp_path, monkeypatch):
    """Ctrl-C after the last frame, while the motion files are made: nothing appears under a
    final name and no staging folder stays behind, so the same command with --resume (no
    --overwrite) finishes the run."""
    from glpose import sequence as seq

    masks, _ = sequence
    out = tmp_path / "out"
    argv = [str(a) for a in ("track", "--calib", STUDIO, "--masks", masks, "--frames", "0:2",
                             "--scale", "0.25", "--particles", "5", "--quiet", "--out", out)]

    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt

    real = seq.write_motion_glb
    monkeypatch.setattr(seq, "write_motion_glb", interrupted)
    assert main(argv) == 130
    assert sorted(p.name for p in out.iterdir()) == ["results.jsonl.part"]  # BVH etc. unmade
    monkeypatch.setattr(seq, "write_motion_glb", real)
    assert main(argv + ["--resume"]) == 0
    assert [r["frame"] for r in rows(out / "results.jsonl")] == [0, 1]
    assert (out / "motion.glb").is_file() and not list(out.glob(".glpose-outputs.*"))


def test_an_interruption_just_after_a_row_reached_the_disk_keeps_it(sequence, tmp_path,
                                                                     monkeypatch, capsys):
    """Ctrl-C between a frame's row being made durable (fsync) and the run recording it: the
    row on disk is the run's first finished frame, so the .part stays (the CI race where the
    signal came as the first row was synced, and the partial run was deleted)."""
    from glpose import sequence as seq

    masks, _ = sequence
    out = tmp_path / "out"
    argv = [str(a) for a in ("track", "--calib", STUDIO, "--masks", masks, "--frames", "0:2",
                             "--scale", "0.25", "--particles", "5", "--quiet", "--out", out)]
    real = seq.PartFile.append

    def append(self, row):
        self._append(row)
        raise KeyboardInterrupt  # before rows.append

    monkeypatch.setattr(seq.PartFile, "append", append)
    capsys.readouterr()
    assert main(argv) == 130
    assert "--resume" in capsys.readouterr().err
    assert len(lines(out / "results.jsonl.part")) == 2
    monkeypatch.setattr(seq.PartFile, "append", real)
    assert main(argv + ["--resume"]) == 0
    assert [r["frame"] for r in rows(out / "results.jsonl")] == [0, 1]
