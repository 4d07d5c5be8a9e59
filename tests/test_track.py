"""``glpose track`` on a synthetic mask sequence and on a few frames of the real recording."""

import base64
import csv
import json
from pathlib import Path

import cv2
import numpy as np
import pytest
from _truth_sequence import save_truth_sequence
from bvh import Bvh
from test_gltf import evaluate, load, names_index

from glpose.body import BodyModel
from glpose.calibration import load_rig
from glpose.cli import main
from glpose.evaluator import Evaluator
from glpose.resources import asset_path
from glpose.segment import save_masks
from glpose.skeleton import JOINT_NAMES, Pose

pytestmark = pytest.mark.gl
UTRECHT = Path(__file__).resolve().parents[2] / "shared" / "data" / "utrecht"


def test_track_masks_writes_mocap_outputs(gl_session, tmp_path):
    save_truth_sequence(gl_session, tmp_path / "masks", step=10)
    out = tmp_path / "out"
    argv = ["track", "--calib", str(asset_path("rigs", "studio.toml")), "--masks",
            str(tmp_path / "masks"), "--scale", "0.25", "--quiet", "--smooth", "2",
            "--fps", "50", "--out", str(out)]
    assert main(argv) == 0
    rows = [json.loads(line) for line in (out / "results.jsonl").read_text().splitlines()]
    assert [r["frame"] for r in rows] == [0, 10]
    assert [r["time_s"] for r in rows] == [0.0, 0.2]  # frame / fps
    with open(out / "motion.bvh") as f:  # an independent reader: the bvh package
        assert Bvh(f.read()).frame_time == pytest.approx(10 / 50)  # the --frames step / fps
    header, first, second = (out / "joints.csv").read_text().splitlines()
    assert header.startswith("frame,time_s,root_x") and second.startswith("10,0.200000,")
    table = {k: [float(r[k]) for r in csv.DictReader(open(out / "joints.csv"))]
             for k in ("head_top_y", "root_y", "head_top_z", "root_z", "quality_score",
                       "quality_outline_px", "quality_residual_share", "torso_precision")}
    assert min(np.subtract(table["head_top_y"], table["root_y"])) > 0.5  # Y-up by default
    assert max(np.abs(np.subtract(table["head_top_z"], table["root_z"]))) < 0.3
    assert table["quality_score"] == pytest.approx([r["quality"]["score"] for r in rows])
    assert table["quality_outline_px"] == pytest.approx(
        [r["quality"]["outline_px"] for r in rows], abs=1e-6)
    assert table["quality_residual_share"] == pytest.approx(
        [r["quality"]["residual_share"] for r in rows], abs=1e-6)
    assert table["torso_precision"] == pytest.approx(
        [r["quality"]["parts"]["torso"] for r in rows])
    assert "time_s" in json.loads((out / "smoothed.jsonl").read_text().splitlines()[1])
    trc = (out / "motion.trc").read_text().splitlines()
    assert trc[2].split("\t")[:5] == ["5", "5", "2", "10", "mm"]  # 50 fps / step 10
    assert (out / "motion.c3d").stat().st_size > 0  # read back in tests/test_export.py
    _, times, world, _ = evaluate(out / "motion.glb")  # pygltflib + composing node TRS here
    assert times == pytest.approx([0.0, 0.2], abs=1e-6)
    index = names_index(load(out / "motion.glb")[0])
    gltf_joints = np.stack([world[:, index[n], :3, 3] for n in JOINT_NAMES], axis=1)
    csv_joints = np.array([[[float(r[f"{n}_{a}"]) for a in "xyz"] for n in JOINT_NAMES]
                           for r in csv.DictReader(open(out / "joints.csv"))])
    assert np.abs(gltf_joints - csv_joints).max() < 1e-5  # both Y-up, the same smoothed motion
    glb = base64.b64encode((out / "motion.glb").read_bytes()).decode()
    assert glb in (out / "viewer.html").read_text()  # self-contained: the motion is inside
    assert all(min(c["iou"] for c in r["cameras"].values()) > 0.7 for r in rows)
    assert rows[1]["evaluations"] < rows[0]["evaluations"]  # tracked, not re-fitted
    assert "MOTION\nFrames: 2" in (out / "motion.bvh").read_text()
    assert len((out / "joints.csv").read_text().splitlines()) == 3
    assert len((out / "smoothed.jsonl").read_text().splitlines()) == 2
    assert main(argv) == 2  # refuses to overwrite
    too_fast = argv[:argv.index("--smooth") + 1] + ["3"] + argv[argv.index("--smooth") + 2:-1]
    assert main(too_fast + [str(tmp_path / "fast")]) == 2  # 3 Hz > Nyquist of 5 frames/s
    assert not (tmp_path / "fast").exists()


@pytest.mark.skipif(not UTRECHT.is_dir(), reason=f"the real recording is not at {UTRECHT}")
def test_track_real_recording_two_frames(gl_session, tmp_path):
    out = tmp_path / "utrecht"
    argv = ["track", "--calib", str(UTRECHT), "--units", "mm", "--up", "0", "0", "-1",
            "--video-dir", str(UTRECHT), "--frames", "200:206:5", "--scale", "0.25", "--quiet",
            "--save-masks", str(tmp_path / "masks"), "--out", str(out)]
    assert main(argv) == 0
    rows = [json.loads(line) for line in (out / "results.jsonl").read_text().splitlines()]
    assert [r["frame"] for r in rows] == [200, 205]
    assert [r["time_s"] for r in rows] == [4.0, 4.1]  # the AVIs record 50 fps
    with open(out / "motion.bvh") as f:
        assert Bvh(f.read()).frame_time == pytest.approx(5 / 50)  # step 5 at 50 fps
    assert main(argv[:-2] + ["--fps", "25", "--out", str(tmp_path / "other")]) == 2
    for r in rows:
        for name, c in r["cameras"].items():
            assert c["precision"] > 0.9, (name, c)  # the model lies inside the person
            assert c["recall"] > 0.25, (name, c)
    video = cv2.VideoCapture(str(out / "overlay_cam1.mp4"))
    assert int(video.get(cv2.CAP_PROP_FRAME_COUNT)) == 2
    assert len(list((tmp_path / "masks" / "cam2").glob("*.png"))) == 2


def test_prefetched_keeps_order_raises_in_place_and_closes_its_source():
    """sequence.prefetched: the items in order, produced on another thread at most one
    ahead; an error of the source comes where its item would have; a consumer that stops
    early stops the thread and closes the source (on that thread)."""
    import threading

    from glpose.sequence import prefetched

    produced, closed_on = [], []

    def source(n, fail_at=None):
        try:
            for i in range(n):
                if i == fail_at:
                    raise ValueError(f"frame {i} is broken")
                produced.append((i, threading.current_thread().name))
                yield i
        finally:
            closed_on.append(threading.current_thread().name)

    assert list(prefetched(source(5))) == [0, 1, 2, 3, 4]
    assert {name for _, name in produced} == {"glpose-prefetch"}
    got = []
    with pytest.raises(ValueError, match="frame 3 is broken"):
        for item in prefetched(source(6, fail_at=3)):
            got.append(item)
    assert got == [0, 1, 2]  # everything before the broken frame was consumed first
    produced.clear()
    stream = prefetched(source(100))
    assert next(stream) == 0
    stream.close()  # e.g. Ctrl-C during a fit
    assert len(produced) <= 3  # it ran at most a queue slot and an item ahead, then stopped
    assert closed_on[-1] == "glpose-prefetch" and len(closed_on) == 3
    assert all(t.name != "glpose-prefetch" for t in threading.enumerate())


def test_track_warns_about_a_few_poor_frames_then_counts_them(gl_session, tmp_path, caplog,
                                                              monkeypatch):
    """A long run of poor frames prints the first WARNED_FRAMES warnings and one count at the
    end, not a line per frame."""
    import glpose.sequence as sequence

    rig = load_rig(asset_path("rigs", "studio.toml"))
    model = BodyModel(up=rig.up, max_level=2)
    truth = Pose.load(asset_path("poses", "seated_ground_truth.json")).vector
    with Evaluator(model, rig, ctx=gl_session) as ev:
        masks = ev.render_masks(truth[None])[0]
    for k in range(3):
        save_masks(tmp_path / "masks", k, {c.name: masks[i, : c.height, : c.width]
                                           for i, c in enumerate(rig)})
    monkeypatch.setattr(sequence, "WARNED_FRAMES", 1)
    monkeypatch.setattr(sequence, "quality_warning", lambda quality: "the fit looks poor")
    argv = ["track", "--calib", str(asset_path("rigs", "studio.toml")), "--masks",
            str(tmp_path / "masks"), "--scale", "0.25", "--quiet", "--no-overlay",
            "--out", str(tmp_path / "out")]
    with caplog.at_level("WARNING", logger="glpose"):
        assert main(argv) == 0
    lines = [r.getMessage() for r in caplog.records if r.name == "glpose"]
    assert [line for line in lines if line.startswith("frame")] == [
        "frame 0: the fit looks poor"]
    assert ("3 of the 3 frames tracked in this run look poor or doubtful (frames 0, 1, 2): "
            "their quality is in results.jsonl and quality.png") in lines
