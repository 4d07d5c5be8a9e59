"""The random-rig benchmark's statistics (benchmarks/random_rigs.py): no GL."""

import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))

import numpy as np  # noqa: E402
from random_rigs import (  # noqa: E402
    KEYPOINT_JOINTS,
    close_calls,
    forearms_at_bounds,
    make_case,
    repeat_agreement,
    simulated_keypoints,
    within_share,
)

from glpose.body import BodyModel  # noqa: E402
from glpose.keypoints import model_keypoint_joints  # noqa: E402


def rows(*worst, poses=None):
    poses = range(len(worst)) if poses is None else poses
    return [{"pose": p, "worst_joint_mm": w} for p, w in zip(poses, worst)]


def test_within_share_gives_the_wilson_interval():
    fits = rows(*([10.0] * 40 + [80.0] * 9 + [50.0]))  # 50 mm itself counts as within
    k, n, lo, hi = within_share(fits)
    assert (k, n) == (41, 50)
    # Wilson's score interval by hand, z = 1.96
    z, p = 1.959963984540054, k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    assert math.isclose(lo, centre - half, rel_tol=1e-9)
    assert math.isclose(hi, centre + half, rel_tol=1e-9)
    assert hi - lo > 0.2  # 50 poses cannot tell 80 % from 90 %


def test_repeat_agreement_counts_poses_by_how_their_repeats_agree():
    fits = rows(10, 12, 90, 95, 10, 90, 20, poses=[0, 0, 1, 1, 2, 2, 3])
    assert repeat_agreement(fits) == (1, 1, 1)  # pose 3 was fitted once: not counted
    assert repeat_agreement(rows(10, 90)) == (0, 0, 0)


def test_close_calls_split_the_fits_by_the_beams_margin():
    def fit(worst, kept, other):
        return {"worst_joint_mm": worst, "hypotheses": [{"cost": kept, "kept": True},
                                                        {"cost": other, "kept": False}]}

    fits = [fit(10, 1.0, 1.1), fit(90, 0.5, 0.55), fit(20, 1.0, 3.0), fit(80, 1.0, 1.2),
            {"worst_joint_mm": 200, "hypotheses": []}]  # no beam: left out
    assert close_calls(fits) == ((2, 1), (2, 1))  # 1.2 times is not a close call
    assert close_calls(fits, ratio=1.25) == ((3, 2), (1, 0))


def test_forearms_at_bounds_count_folded_and_overtwisted_forearms():
    def fit(worst, **dof):
        return {"worst_joint_mm": worst,
                "fit_dof": {"alpha4": 70.0, "alpha7": 70.0, "beta3": 0.0, "beta6": 0.0, **dof}}

    fits = [fit(200, alpha4=148.0), fit(90, beta6=-85.0), fit(120), fit(10, beta3=79.0),
            fit(20, alpha7=2.0), fit(30, beta3=88.0)]
    # failures: flexion 148 of 150, twist -85 of -90; good: twist 88 of 90 (a straight elbow,
    # flexion 2 of its lower bound 0, is not folded, and a twist of 79 is 11 from its bound)
    assert forearms_at_bounds(fits) == ((3, 2), (3, 1))


def test_simulated_keypoints_err_as_a_detector_does():
    model = BodyModel(up=(0, 0, 1), body="seated")
    _, truth, rig, _ = make_case(3, 0, model, 0.0)
    joints = model_keypoint_joints(model, truth)
    exact = np.stack([c.project_pinhole(joints) for c in rig])
    mirror = [KEYPOINT_JOINTS.index(("r_" + j[2:]) if j.startswith("l_") else "l_" + j[2:])
              for j in KEYPOINT_JOINTS]
    on, off, swapped, dropped, total = 0, 0, 0, 0, 0
    for k in range(40):
        kp = simulated_keypoints(rig, model, truth, 0.0, np.random.default_rng(k))
        for i in range(len(rig)):
            conf = kp.points[i, :, 2]
            d = np.linalg.norm(kp.points[i, :, :2] - exact[i], axis=1)
            d_swap = np.linalg.norm(kp.points[i, :, :2] - exact[i][mirror], axis=1)
            swapped += np.median(d_swap) < 1e-9 < np.median(d)
            on += int(np.sum(d < 1e-9))
            off += int(np.sum((d > 1e-9) & (d_swap > 1e-9)))
            dropped += int(np.sum(conf == 0))
            total += len(conf)
            assert np.all((conf == 0) | ((conf >= 0.5) & (conf <= 1)))
    views = 40 * len(rig)
    assert 0.03 < swapped / views < 0.2  # KEYPOINT_SWAP = 0.1 of the views
    assert 0.05 < dropped / total < 0.15  # KEYPOINT_DROP
    assert 0.02 < off / total < 0.09  # the outliers, KEYPOINT_OUTLIER
    assert on > 0.75 * total
    noisy = simulated_keypoints(rig, model, truth, 20.0, np.random.default_rng(0))
    depth = np.stack([c.world_to_camera(joints)[:, 2] for c in rig])
    metres = np.linalg.norm(noisy.points[..., :2] - exact, axis=-1) * depth / np.array(
        [c.K[0, 0] for c in rig])[:, None]
    assert 0.015 < np.median(metres) < 0.04  # 20 mm per axis: a median of about 24 mm
