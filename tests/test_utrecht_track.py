"""The README's Utrecht track against the hand-made reference (slow: about 2 minutes on two
cores; skipped without ../shared/data/utrecht).

It guards what the README says of that command: with the committed MediaPipe keypoints the
elbows and wrists within the issue's 60 mm of the hand reference on average and every arm joint
within 120 mm in every tracked frame (``benchmarks/utrecht_reference.py compare``), and without
them 0.11 m on average with ``--seed 0``. A change elsewhere in the search once turned the
silhouette-only track's first frame round, and every frame with it (614 mm), with nothing else
failing."""

import importlib.util
from pathlib import Path

import numpy as np
import pytest

from glpose.cli import main

ROOT = Path(__file__).resolve().parents[1]
UTRECHT = ROOT.parent / "shared" / "data" / "utrecht"

pytestmark = [pytest.mark.gl, pytest.mark.slow]


def utrecht_reference():
    spec = importlib.util.spec_from_file_location(
        "utrecht_reference", ROOT / "benchmarks" / "utrecht_reference.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _track(tmp_path, keypoints):
    out = tmp_path / ("with" if keypoints else "without")
    bench = ROOT / "benchmarks" / "utrecht_reference"
    assert main(["track", "--calib", str(UTRECHT), "--units", "mm", "--up", "0", "0", "-1",
                 "--video-dir", str(UTRECHT), "--segment", "background",
                 "--frames", "0:426:5", "--body", "seated", "--fit-shape",
                 "--ignore-masks", str(bench / "ignore"), "--no-overlay", "--quiet",
                 "--out", str(out)] + (["--keypoints", str(bench / "keypoints")] if keypoints
                                       else [])) == 0
    ref = utrecht_reference()
    marks = ref.reference()
    mean_ref = {j: np.mean([marks[f][j]["point"] for f in marks], axis=0) for j in marks[200]}
    rows = ref.track_rows(out)
    assert len(rows) == 86
    errors = [ref.joint_errors(r, mean_ref) for r in rows.values()]
    return np.array([[e[j] for j in ref.ARM_JOINTS] for e in errors]), errors


@pytest.mark.parametrize("keypoints", [True, False], ids=["keypoints", "silhouettes"])
def test_the_readme_utrecht_track_keeps_the_arms_near_the_hand_reference(tmp_path, keypoints):
    if not UTRECHT.is_dir():
        pytest.skip(f"Utrecht data not found at {UTRECHT} (optional; see shared/data)")
    arms, errors = _track(tmp_path, keypoints)
    if keypoints:  # the targets
        assert arms.mean() < 60.0, arms.mean(axis=0)  # 47 mm when written
        assert arms.max() < 120.0, arms.max(axis=0)
        assert np.mean([e["head_base"] for e in errors]) < 150.0  # 61 mm
    else:
        assert arms.mean() < 150.0, arms.mean(axis=0)  # 110 mm when written
        assert np.mean([e["head_base"] for e in errors]) < 100.0  # 53 mm
