"""Shape estimation (glpose.shapefit) on synthetic subjects whose silhouettes come from the tests'
CPU rasteriser (not the evaluator), drawn from the finer level-2 skin and damaged."""

import dataclasses
import json
import sys
from pathlib import Path

import numpy as np
import pytest
from _cpu_raster import silhouette

from glpose.body import BodyModel
from glpose.cli import main
from glpose.resources import asset_path
from glpose.segment import save_masks
from glpose.shape import SubjectShape
from glpose.shapefit import (
    COUPLED_DOF,
    COUPLED_SPLITS,
    LEG_SHAPE_DOF,
    SHAPE_DOF,
    ShapeEstimator,
    outlier_free,
    shape_dof,
    shape_from_vector,
    shape_vector,
)
from glpose.skeleton import Pose
from glpose.synthetic import damage_mask

pytestmark = pytest.mark.gl
LENGTHS = ("torso_length", "neck_length", "head_height", "upper_arm_length", "forearm_length")
# Arm poses that differ (elbows bent by different amounts, arms raised and crossed), around
# the studio's seated ground truth, facing the cameras.
ARM_POSES = (
    {"alpha3": 30, "gamma3": 20, "alpha4": 90, "alpha6": 10, "gamma6": 35, "alpha7": 30},
    {"alpha3": 75, "beta3": 10, "alpha4": 20, "alpha6": 45, "beta6": 40, "alpha7": 110},
    {"alpha3": 5, "gamma3": 45, "alpha4": 60, "alpha6": 60, "gamma6": 10, "alpha7": 70},
    {"alpha3": 50, "beta3": 40, "alpha4": 120, "alpha6": 20, "gamma6": 25, "alpha7": 50},
    {"alpha3": 15, "gamma3": 30, "alpha4": 40, "alpha6": 80, "gamma6": 5, "alpha7": 15},
)


def scaled(base, factors):
    return dataclasses.replace(base, **{k: getattr(base, k) * f for k, f in factors.items()})


# Leg poses of the seated body's frames: hips and knees bent by different amounts, so that
# the thigh and the shank show their own lengths.
LEG_POSES = (
    {"alpha8": 85, "alpha9": 95, "alpha10": 70, "alpha11": 60, "gamma8": 8, "gamma10": 4},
    {"alpha8": 60, "alpha9": 40, "alpha10": 95, "alpha11": 110, "gamma8": 3, "gamma10": 12},
    {"alpha8": 100, "alpha9": 120, "alpha10": 80, "alpha11": 85, "gamma8": 10, "gamma10": 6},
)


def subject_frames(rig, shape, n, seed=0, noise=1.5, body="upper"):
    """Truth poses (n, D) and damaged CPU-rasterised masks of a subject of ``shape``; the
    seated body's frames take their legs from :data:`LEG_POSES`."""
    model = BodyModel(shape, up=rig.up, max_level=2, body=body)
    base = Pose.load(asset_path("poses", "seated_ground_truth.json"))
    base = (base.with_legs() if body == "seated" else base).vector
    index = model.skeleton.dof_index
    rng = np.random.default_rng(seed)
    poses, frames = [], []
    for k, arms in enumerate(ARM_POSES[:n]):
        pose = base.copy()
        legs = LEG_POSES[k % len(LEG_POSES)] if body == "seated" else {}
        for name, deg in {**arms, **legs}.items():
            pose[index[name]] = np.radians(deg)
        vertices, triangles = model.vertices(pose, 2)[0], model.triangles_at(2)
        frames.append([damage_mask(silhouette(c, vertices, triangles), rng,
                                   boundary_noise=noise, holes=3, specks=6) for c in rig])
        poses.append(pose)
    return np.array(poses), frames


def test_shape_vector_round_trip_keeps_the_torso_taper():
    base = SubjectShape()
    shape = shape_from_vector(shape_vector(base) * 1.2, base)
    assert shape.chest_girth == pytest.approx(1.2 * base.chest_girth)
    assert shape.waist_girth / shape.chest_girth == pytest.approx(base.waist_girth /
                                                                  base.chest_girth)
    assert shape.shoulder_drop == base.shoulder_drop
    np.testing.assert_allclose(shape_vector(shape), 1.2 * shape_vector(base))


def test_failed_frames_sit_out_the_shape_step():
    assert outlier_free([0.30, 0.32, 0.29, 0.75]).tolist() == [True, True, True, False]
    assert outlier_free([0.4]).tolist() == [True]


@pytest.mark.slow  # about 3.5 minutes on 2 cores: run with --runslow
def test_a_larger_subject_is_sized_towards_the_truth(gl_session, rig):
    """A subject 15 % larger than the default, two frames, two rounds at a quarter of the
    resolution: every length and the shoulder width within the issue's 5 %, and a mean cost
    less than half that of the poses fitted with the default shape. Measured (seed 1; see
    ARCHITECTURE): within 4.4 % with the coupled step over every length. Before the coupled
    step the alternation alone left the median length 0.1-8.0 % off over seeds 1-4 (the
    spread of a seeded path over numerically equivalent evaluators), the forearm 18 % short
    and the shoulders 13 % narrow; with the shoulders and the arms alone in it, the neck
    stayed 7 % short."""
    every = [f for f in SubjectShape().to_dict() if f != "shoulder_drop"]
    truth = scaled(SubjectShape(), {f: 1.15 for f in every})
    _, frames = subject_frames(rig, truth, 2)
    model = BodyModel(up=rig.up, max_level=1)
    with ShapeEstimator(model, rig, frames, scale=0.25, ctx=gl_session, seed=1) as est:
        fit = est.run(rounds=2)
    ratios = {n: getattr(fit.shape, n) / getattr(truth, n)
              for n in LENGTHS + ("shoulder_width",)}
    assert all(abs(r - 1) < 0.05 for r in ratios.values()), ratios  # the target
    first, last = fit.rounds[0], fit.rounds[-1]
    assert last["cost"] < 0.5 * first["cost"], fit.rounds
    assert fit.poses.shape == (2, 20) and fit.evaluations > 0
    assert [r["step"] for r in fit.rounds] == ["poses", "shape", "poses", "shape", "poses",
                                               "coupled"]


@pytest.mark.slow  # about 6 minutes on 2 cores: run with --runslow
def test_a_subject_of_other_proportions_gets_every_length_within_five_per_cent(gl_session, rig):
    """The issue's target for synthetic subjects: shoulders x1.1, upper arms x1.12, forearms
    x0.9 and the torso x1.05, five frames at half the resolution, two rounds. Measured (seed
    1): every length of LENGTHS and the shoulder width within 4.5 % (the neck +4.2 %, the
    forearm +4.5 %; with the shoulders and the arms alone in the coupled step, 3.3 %; without
    it the shoulders were 7.6 % narrow, the forearms 5.5 % long, the upper arms 3.9 %
    short)."""
    truth = scaled(SubjectShape(), {"upper_arm_length": 1.12, "forearm_length": 0.9,
                                    "shoulder_width": 1.1, "torso_length": 1.05})
    _, frames = subject_frames(rig, truth, 5)
    model = BodyModel(up=rig.up, max_level=1)
    with ShapeEstimator(model, rig, frames, scale=0.5, ctx=gl_session, seed=1) as est:
        fit = est.run(rounds=2)
    ratios = {n: getattr(fit.shape, n) / getattr(truth, n)
              for n in LENGTHS + ("shoulder_width",)}
    assert all(abs(r - 1) < 0.05 for r in ratios.values()), ratios


def test_the_coupled_step_moves_what_the_held_poses_hold_back(gl_session, rig, monkeypatch):
    """ShapeEstimator.couple: from poses fitted with shoulders 8 % too narrow and forearms 6 %
    too long (a wrong shape the held poses of the shape step keep), each candidate's poses
    polished again takes the shoulders and forearms most of the way to the truth, at a lower
    mean cost, and never moves what COUPLED_DOF does not name (here the shoulders and the
    arms only: every length of the default makes the test four times as long)."""
    monkeypatch.setitem(COUPLED_DOF, "upper",
                        ("shoulder_width", "upper_arm_length", "forearm_length"))
    truth = scaled(SubjectShape(), {"upper_arm_length": 1.1, "forearm_length": 0.92,
                                    "shoulder_width": 1.08})
    true_poses, frames = subject_frames(rig, truth, 2)
    wrong = scaled(truth, {"shoulder_width": 0.92, "forearm_length": 1.06})
    model = BodyModel(up=rig.up, max_level=1)
    with ShapeEstimator(model, rig, frames, scale=0.25, ctx=gl_session, seed=1) as est:
        poses, before = est.fit_poses(wrong, previous=true_poses, fresh=False)
        shape, after_poses, after = est.couple(wrong, poses)
    for name in ("shoulder_width", "forearm_length"):
        start, end = (abs(getattr(s, name) / getattr(truth, name) - 1) for s in (wrong, shape))
        assert end < 0.5 * start and end < 0.04, (name, start, end)
    assert after.mean() < before.mean() and after_poses.shape == poses.shape
    assert all(getattr(shape, n) == getattr(wrong, n) for n in SHAPE_DOF
               if n not in COUPLED_DOF["upper"])


def test_the_coupled_step_splits_a_seated_leg_between_thigh_and_shank(gl_session, rig):
    """The seated body's coupled step moves the thigh against the shank (COUPLED_SPLITS):
    from poses fitted with the split wrong by 8 % of the thigh (the leg's length right), it
    takes the split most of the way back at a lower mean cost, keeps the leg's length, and
    moves no other DOF."""
    truth = scaled(SubjectShape(), {"thigh_length": 1.12, "shank_length": 0.90})
    true_poses, frames = subject_frames(rig, truth, 2, body="seated")
    shift = 0.08 * truth.thigh_length
    wrong = dataclasses.replace(truth, thigh_length=truth.thigh_length - shift,
                                shank_length=truth.shank_length + shift)
    model = BodyModel(up=rig.up, max_level=1, body="seated")
    with ShapeEstimator(model, rig, frames, scale=0.25, ctx=gl_session, seed=1) as est:
        poses, before = est.fit_poses(wrong, previous=true_poses, fresh=False)
        shape, _, after = est.couple(wrong, poses)
    assert COUPLED_SPLITS["seated"] == (("thigh_length", "shank_length"),)
    left = shape.thigh_length - truth.thigh_length
    assert abs(left) < 0.5 * shift, (shape.thigh_length, truth.thigh_length)
    assert shape.thigh_length + shape.shank_length == pytest.approx(
        wrong.thigh_length + wrong.shank_length, abs=1e-12)
    assert after.mean() < before.mean()
    assert all(getattr(shape, n) == getattr(wrong, n) for n in shape_dof("seated")
               if n not in ("thigh_length", "shank_length"))


@pytest.mark.slow  # about 3.5 minutes on 2 cores: run with --runslow
def test_a_seated_subject_gets_its_legs_lengths(gl_session, rig):
    """The seated body's estimate fits the legs' lengths and girths as well (16 shape DOF): a
    subject with thighs 12 % longer and shanks 10 % shorter than the default, three frames
    whose hips and knees bend differently. Measured (seed 1): the torso -1 %, the whole leg
    (thigh + shank) +2 %, the split between them with the coupled step's (COUPLED_SPLITS)
    thigh -0.9 % and shank +5.9 % (without it -3.8 % and +9.5 %), at a mean cost of 0.200
    against the true shape and poses' 0.202: at this resolution the silhouettes prefer it
    (ARCHITECTURE)."""
    truth = scaled(SubjectShape(), {"thigh_length": 1.12, "shank_length": 0.90,
                                    "torso_length": 1.06, "thigh_girth": 1.1})
    poses, frames = subject_frames(rig, truth, 3, body="seated")
    model = BodyModel(up=rig.up, max_level=1, body="seated")
    with ShapeEstimator(model, rig, frames, scale=0.25, ctx=gl_session, seed=1) as est:
        fit = est.run(rounds=2)
        floor = est.frame_costs(shape_vector(truth, est.names), poses).mean()  # the truth's
    leg = (fit.shape.thigh_length + fit.shape.shank_length) / (truth.thigh_length
                                                               + truth.shank_length)
    assert leg == pytest.approx(1, abs=0.05)
    assert fit.shape.torso_length / truth.torso_length == pytest.approx(1, abs=0.05)
    assert fit.shape.thigh_length > SubjectShape().thigh_length  # towards the longer thigh
    assert fit.poses.shape == (3, 28)
    # most of the way from the default shape's cost to the truth's (measured: 0.349 -> 0.248,
    # the truth's 0.195)
    first, last = fit.rounds[0]["cost"], fit.rounds[-1]["cost"]
    assert last - floor < 0.5 * (first - floor), (first, last, floor)


@pytest.mark.slow  # about 75 s on 2 cores: run with --runslow
def test_keypoints_split_a_seated_subjects_legs(gl_session, rig):
    """The subject above with 2-D keypoints of its true joints, off by 30 mm per axis at the
    person with misses, outliers and swapped views (benchmarks/random_rigs.py's
    ``simulated_keypoints``): the knees and ankles place the split the silhouettes leave open.
    Measured (seed 1): thigh -1.4 %, shank +5.0 % (without keypoints -0.9 % and +5.9 %, before
    the coupled step's split -3.8 % and +9.5 %), torso and arms within 2 %."""
    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))
    from random_rigs import simulated_keypoints

    truth = scaled(SubjectShape(), {"thigh_length": 1.12, "shank_length": 0.90,
                                    "torso_length": 1.06, "thigh_girth": 1.1})
    poses, frames = subject_frames(rig, truth, 3, body="seated")
    truth_model = BodyModel(truth, up=rig.up, body="seated")
    keypoints = [simulated_keypoints(rig, truth_model, p, 30, np.random.default_rng([9, k]))
                 for k, p in enumerate(poses)]
    model = BodyModel(up=rig.up, max_level=1, body="seated")
    with ShapeEstimator(model, rig, frames, scale=0.25, ctx=gl_session, seed=1,
                        keypoints=keypoints) as est:
        fit = est.run(rounds=2)
    for name in ("torso_length", "upper_arm_length", "forearm_length", "thigh_length"):
        assert getattr(fit.shape, name) / getattr(truth, name) == pytest.approx(1, abs=0.03)
    assert fit.shape.shank_length / truth.shank_length == pytest.approx(1, abs=0.07)


def test_the_seated_estimate_fits_the_legs_too(gl_session, rig, tmp_path):
    """``glpose shape --body seated``, one short round: 16 shape DOF, legs included, 28-DOF
    poses, and the default's hip drop and waist taper kept."""
    assert shape_dof("seated") == SHAPE_DOF + LEG_SHAPE_DOF and shape_dof() == SHAPE_DOF
    truth = scaled(SubjectShape(), {"thigh_length": 1.15, "shank_length": 1.15})
    _, frames = subject_frames(rig, truth, 1, body="seated")
    save_sequence(tmp_path / "masks", rig, frames, [0])
    out, report = tmp_path / "subject.json", tmp_path / "report.json"
    assert main(["shape", "--calib", str(asset_path("rigs", "studio.toml")), "--masks",
                 str(tmp_path / "masks"), "--body", "seated", "--rounds", "1", "--scale",
                 "0.25", "--particles", "4", "--quiet", "--out", str(out), "--report",
                 str(report)]) == 0
    shape, record = SubjectShape.load(out), json.loads(report.read_text())
    assert [len(p) for p in record["pose_vectors"]] == [28]
    default = SubjectShape()
    assert shape.hip_drop == default.hip_drop
    assert shape.waist_girth / shape.chest_girth == pytest.approx(
        default.waist_girth / default.chest_girth)
    assert (shape.thigh_length, shape.shank_length) != (default.thigh_length,
                                                        default.shank_length)
    assert record["rounds"][-1]["cost"] <= record["rounds"][0]["cost"]


def save_sequence(folder, rig, frames, indices):
    for index, masks in zip(indices, frames):
        save_masks(folder, index, {c.name: m for c, m in zip(rig, masks)})


def test_shape_command_writes_a_shape_file_that_fit_and_track_read(gl_session, rig, tmp_path):
    truth = scaled(SubjectShape(), {"forearm_length": 1.1, "torso_length": 1.1})
    _, frames = subject_frames(rig, truth, 2)
    save_sequence(tmp_path / "masks", rig, frames, [0, 5])
    calib = str(asset_path("rigs", "studio.toml"))
    out, report = tmp_path / "subject.json", tmp_path / "report.json"
    argv = ["shape", "--calib", calib, "--masks", str(tmp_path / "masks"), "--frames", "0:6:5",
            "--rounds", "1", "--scale", "0.25", "--particles", "4", "--quiet", "--out", str(out),
            "--report", str(report)]
    assert main(argv) == 0
    shape = SubjectShape.load(out)
    record = json.loads(report.read_text())
    assert record["frames"] == [0, 5] and len(record["pose_vectors"]) == 2
    assert record["shape"] == shape.to_dict()
    assert [r["step"] for r in record["rounds"]] == ["poses", "shape", "poses", "coupled"]
    before = out.read_bytes()
    assert main(argv) == 2  # an existing shape file is not replaced without --overwrite
    assert out.read_bytes() == before


def test_shape_estimation_refuses_what_it_cannot_use(rig, tmp_path, capsys):
    from glpose.errors import InputError
    from glpose.sequence import TrackSettings, estimate_shape

    _, frames = subject_frames(rig, SubjectShape(), 1)
    save_sequence(tmp_path / "masks", rig, frames * 13, range(13))
    calib = str(asset_path("rigs", "studio.toml"))
    out = tmp_path / "subject.json"
    assert main(["shape", "--calib", calib, "--masks", str(tmp_path / "masks"), "--quiet",
                 "--out", str(out)]) == 2
    assert "selects 13 frames" in capsys.readouterr().err and not out.exists()
    settings = TrackSettings(calib=calib, videos={c.name: str(tmp_path) for c in rig},
                             segment="mog2", fit_shape=2)
    with pytest.raises(InputError, match="mog2"):
        estimate_shape(settings, rig, rig.up, SubjectShape(), [0, 1])


def test_track_fit_shape_tracks_with_the_estimated_shape(gl_session, rig, tmp_path):
    from glpose.sequence import SHAPE_FILE, TrackSettings, track_sequence

    truth = scaled(SubjectShape(), {"forearm_length": 1.12, "upper_arm_length": 1.1})
    _, frames = subject_frames(rig, truth, 2)
    save_sequence(tmp_path / "masks", rig, frames, [0, 1])
    settings = TrackSettings(calib=str(asset_path("rigs", "studio.toml")),
                             masks=str(tmp_path / "masks"), scale=0.25, fit_shape=1,
                             shape_rounds=1, particles=4)
    out = tmp_path / "out"
    rows, written = track_sequence(settings, out)
    shape = SubjectShape.load(out / SHAPE_FILE)
    assert shape != SubjectShape()  # estimated, not the default
    assert [r["frame"] for r in rows] == [0, 1]
    model = BodyModel(shape, up=rig.up)
    joints = json.loads((out / "results.jsonl").read_text().splitlines()[0])["joints"]
    np.testing.assert_allclose(model.joint_positions(np.array(rows[0]["pose_vector"])),
                               np.array(list(joints.values())), atol=1e-9)
    with pytest.raises(FileExistsError):  # shape.json is an output like the others
        track_sequence(settings, tmp_path / "out")
