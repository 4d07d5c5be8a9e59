"""The README's Utrecht track against the hand-made reference (slow: about 1.5 minutes on two
cores; skipped without ../shared/data/utrecht).

It guards what the README says of that command: the elbows and wrists 0.11 m from the hand
reference on average with ``--seed 0`` (``benchmarks/utrecht_reference.py compare``), short of
the issue's 60 mm. A change elsewhere in the search once turned its first frame round, and
every frame with it (614 mm), with nothing else failing."""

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


def test_the_readme_utrecht_track_keeps_the_arms_near_the_hand_reference(tmp_path):
    if not UTRECHT.is_dir():
        pytest.skip(f"Utrecht data not found at {UTRECHT} (optional; see shared/data)")
    out = tmp_path / "utrecht-track"
    assert main(["track", "--calib", str(UTRECHT), "--units", "mm", "--up", "0", "0", "-1",
                 "--video-dir", str(UTRECHT), "--segment", "background",
                 "--frames", "0:426:5", "--body", "seated", "--fit-shape",
                 "--ignore-masks", str(ROOT / "benchmarks" / "utrecht_reference" / "ignore"),
                 "--no-overlay", "--quiet", "--out", str(out)]) == 0
    ref = utrecht_reference()
    marks = ref.reference()
    mean_ref = {j: np.mean([marks[f][j]["point"] for f in marks], axis=0) for j in marks[200]}
    rows = ref.track_rows(out)
    errors = [ref.joint_errors(r, mean_ref) for r in rows.values()]
    arms = np.array([[e[j] for j in ref.ARM_JOINTS] for e in errors])
    assert len(rows) == 86
    assert arms.mean() < 150.0, arms.mean(axis=0)  # 110 mm when written
    assert np.mean([e["head_base"] for e in errors]) < 100.0  # 53 mm
