"""The hand-made Utrecht reference (benchmarks/utrecht_reference.py): its triangulation against
points projected with OpenCV, and the marks' own consistency on the recording."""

import importlib.util
import json
from pathlib import Path

import cv2
import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
UTRECHT = ROOT.parent / "shared" / "data" / "utrecht"


def _reference_module():
    spec = importlib.util.spec_from_file_location("utrecht_reference",
                                                  ROOT / "benchmarks" / "utrecht_reference.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_dlt_recovers_points_projected_through_distortion():
    ref = _reference_module()
    rng = np.random.default_rng(3)
    cams = {}
    for i, azimuth in enumerate(np.radians([0, 80, 170, 260])):
        centre = 4000.0 * np.array([np.cos(azimuth), np.sin(azimuth), -0.4])
        forward = -centre / np.linalg.norm(centre)
        right = np.cross(forward, [0.0, 0.0, -1.0])
        right /= np.linalg.norm(right)
        R = np.stack([right, np.cross(forward, right), forward])  # rows: camera x, y, z
        K = np.array([[520.0, 0.0, 320.0], [0.0, 515.0, 245.0], [0.0, 0.0, 1.0]])
        d = np.array([-0.37, 0.15, 0.001, -0.002, 0.0])
        cams[f"cam{i}"] = (K, d, cv2.Rodrigues(R)[0].ravel(), -R @ centre)
    for X in rng.uniform(-500, 500, (5, 3)):
        marks = {c: ref.project(X, cam) for c, cam in cams.items()}
        assert np.allclose(ref.dlt(marks, cams), X, atol=0.05)
        two = dict(list(marks.items())[:2])
        assert np.allclose(ref.dlt(two, cams), X, atol=0.05)


def test_annotations_name_known_joints_and_cameras():
    from glpose.skeleton import JOINT_NAMES

    notes = json.loads((ROOT / "benchmarks" / "utrecht_reference" / "annotations.json")
                       .read_text())
    assert len(notes["frames"]) >= 3
    for frame, joints in notes["frames"].items():
        assert {"l_elbow", "l_wrist", "r_elbow", "r_wrist", "head_base"} <= set(joints)
        for joint, marks in joints.items():
            assert joint in JOINT_NAMES
            assert len(marks) >= 2, (frame, joint)
            for cam, (x, y) in marks.items():
                assert cam in {"cam1", "cam2", "cam3", "cam4"}
                assert 0 <= x < 644 and 0 <= y < 486


def test_subject_offsets_are_the_mean_error_along_the_subjects_axes():
    """A fit 50 mm behind and 20 mm above the reference in every frame (the subject faces +y,
    up is -z), with frame-to-frame noise that averages out, reads (0, -50, +20)."""
    ref = _reference_module()
    points = {"l_elbow": np.array([600.0, -10.0, -900.0])}
    shift = np.array([0.0, -50.0, -20.0])  # world mm: backwards, and up (-z)
    rows = [{"joints": {"l_elbow": list((points["l_elbow"] + shift + noise) / 1000.0)}}
            for noise in ([4.0, -3.0, 2.0], [-4.0, 3.0, -2.0])]
    offsets = ref.subject_offsets(rows, points)
    assert np.allclose(offsets["l_elbow"], [0.0, -50.0, 20.0])


@pytest.mark.skipif(not UTRECHT.is_dir(), reason=f"the Utrecht recording is not at {UTRECHT}")
def test_reference_marks_agree_between_cameras_and_sit_as_seen():
    ref = _reference_module().reference(UTRECHT)
    residuals = [v for joints in ref.values() for r in joints.values()
                 for v in r["residuals"].values()]
    assert np.mean(residuals) < 6.0 and np.max(residuals) < 15.0
    for joints in ref.values():
        p = {j: r["point"] for j, r in joints.items()}
        # hands on the knees: wrists below the elbows, elbows well below the neck (up is -z)
        for side in "lr":
            assert p[f"{side}_wrist"][2] > p[f"{side}_elbow"][2]
            assert p[f"{side}_elbow"][2] > p["head_base"][2] + 300
        # the subject faces +y (towards cam2) and their left is +x (towards cam1)
        assert p["l_elbow"][0] > p["r_elbow"][0] + 300
        assert min(p["l_wrist"][1], p["r_wrist"][1]) > p["head_base"][1] + 300
