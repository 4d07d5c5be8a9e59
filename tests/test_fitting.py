"""Fitting on synthetic silhouettes: root bounds from the hull, schedules, tracking, CLI."""

import argparse
import dataclasses
import json
from contextlib import contextmanager

import cv2
import numpy as np
import pytest

from glpose.body import PART_NAMES, BodyModel
from glpose.cli import main
from glpose.evaluator import COARSE_CAGE_SHARE, Evaluator, coarse_fidelity
from glpose.fitting import (
    ARM_HYPOTHESES,
    COMPASS,
    FIT_BUDGET,
    HIERARCHICAL,
    REFINEMENT,
    SCHEDULES,
    Fitter,
    coarse_stages,
    euler_twin,
    get_schedule,
    hold_joints,
)
from glpose.hull import HEIGHT_SLACK, SilhouetteTest, root_bounds, triangulate_centroids
from glpose.pipeline import fit_silhouettes, mpjpe, search_bounds
from glpose.resources import asset_path
from glpose.skeleton import DOF_INDEX, DOF_NAMES, JOINT_INDEX, Pose, dof_bounds
from glpose.synthetic import damage_mask
from glpose.tracking import TRACK_STAGES, Tracker, still_frame, tracking_bounds

pytestmark = pytest.mark.gl


@pytest.fixture(scope="module")
def model(rig):
    return BodyModel(up=rig.up, max_level=2)


@pytest.fixture(scope="module")
def truth():
    return Pose.load(asset_path("poses", "seated_ground_truth.json"))


def render(gl_session, model, rig, poses, seed=0, noise=1.5):
    with Evaluator(model, rig, scale=1.0, ctx=gl_session) as ev:
        clean = ev.render_masks(np.atleast_2d(poses))
    rng = np.random.default_rng(seed)
    return [[damage_mask(m[: c.height, : c.width], rng, boundary_noise=noise) for m, c in
             zip(frame, rig)] for frame in clean]


def test_schedules_are_data_with_table_two_stages():
    dofs = [s.dofs for s in HIERARCHICAL]
    assert dofs == [("root_x", "root_y", "root_z"), ("alpha0", "beta0", "gamma0"),
                    ("alpha1", "gamma1"), ("alpha2", "gamma2", "alpha3", "gamma3"),
                    ("alpha5", "gamma5", "alpha6", "gamma6"), ("beta3", "alpha4"),
                    ("beta6", "alpha7")]
    assert sorted(sum(dofs, ())) == sorted(DOF_NAMES)  # every DOF exactly once
    combined = get_schedule("combined")
    # every stage but the last compass at the coarse fidelity (coarse_stages)
    assert all(s.coarse for s in combined[:-1]) and not combined[-1].coarse
    assert combined[: len(HIERARCHICAL)] == coarse_stages(HIERARCHICAL)
    assert combined[-3].w_start == 0.5
    assert set(combined[-3].dofs) == set(DOF_NAMES)  # the paper's 20-D step, other forearms,
    assert combined[-2] == dataclasses.replace(ARM_HYPOTHESES, coarse=True)  # then the compass
    assert combined[-1] == COMPASS and set(COMPASS.dofs) == set(DOF_NAMES)
    assert all(len(m.dofs) == 1 for m in COMPASS.moves)
    assert combined[len(HIERARCHICAL)].moves == COMPASS.moves  # each hypothesis polished
    refine = combined[len(HIERARCHICAL) + 1 : -3]  # a block pass: same DOF, all parts seen
    assert [s.dofs for s in refine] == dofs and refine == coarse_stages(REFINEMENT)
    assert all(s.init_sigma and s.parts == tuple(PART_NAMES) for s in refine)
    assert min(s.n_changes for s in HIERARCHICAL if len(s.dofs) == 4) > max(
        s.n_changes for s in HIERARCHICAL if len(s.dofs) < 4)  # denser for the 4-DOF stages
    with pytest.raises(ValueError, match="valid: hierarchical, full, combined"):
        get_schedule("greedy")
    assert set(SCHEDULES) == {"hierarchical", "full", "combined", "paper-hierarchical",
                              "paper-combined"}
    # the paper's variant: the same stages as printed (one uniform swarm each, waist fixed)
    paper = get_schedule("paper-hierarchical")
    assert [s.dofs for s in paper] == dofs and [s.parts for s in paper] == [
        s.parts for s in HIERARCHICAL]
    assert all(s.restarts == 1 and not s.screen and not s.preselect and not s.pivot
               for s in paper)
    assert get_schedule("paper-combined")[:-1] == paper
    for name in ("hierarchical", "full", "paper-hierarchical", "paper-combined"):
        assert not any(s.coarse for s in get_schedule(name))  # one fidelity throughout


def test_the_seated_schedules_add_the_legs_to_every_step():
    """The seated body's schedules: the paper's stages with each leg a sub-chain batched with
    the arms, every leg DOF exactly once in the hierarchy, and the whole-body steps (the
    refinement, the 28-D step, the compass) over every part and DOF; no paper-* form."""
    from glpose.body import ALL_PARTS
    from glpose.fitting import LEG_STAGES, SEATED_COMPASS, SEATED_HIERARCHICAL
    from glpose.skeleton import SEATED

    assert [s for s in SEATED_HIERARCHICAL if s not in LEG_STAGES] == list(HIERARCHICAL)
    assert sorted(d for s in SEATED_HIERARCHICAL for d in s.dofs) == sorted(SEATED.dof_names)
    groups = [s.group for s in SEATED_HIERARCHICAL]
    assert groups == sorted(groups, key=groups.index)  # a group's stages are contiguous
    assert {s.group for s in LEG_STAGES} == {"upper", "lower"}  # batched with the arms
    combined = get_schedule("combined", "seated")
    assert all(s.coarse for s in combined[:-1]) and not combined[-1].coarse
    assert combined[-1] == SEATED_COMPASS and set(SEATED_COMPASS.dofs) == set(SEATED.dof_names)
    assert set(combined[-3].dofs) == set(SEATED.dof_names) and combined[-3].w_start == 0.5
    assert all(s.parts == tuple(ALL_PARTS) for s in combined[len(SEATED_HIERARCHICAL) + 1 : -3])
    torso = next(m for m in SEATED_COMPASS.moves if m.name == "move root_z (hands held)")
    assert {"l_ankle", "r_knee", "l_wrist"} <= set(torso.hold)  # the feet stay as well
    assert {"alpha9", "gamma10"} <= set(torso.hold_by)
    with pytest.raises(ValueError, match="paper-combined.*seated body"):
        get_schedule("paper-combined", "seated")


def test_root_bounds_from_silhouettes_contain_the_root(gl_session, model, rig, truth):
    rng = np.random.default_rng(3)
    poses = np.repeat(truth.vector[None], 4, axis=0)
    poses[:, :3] += rng.uniform(-0.15, 0.15, (4, 3))
    poses[:, 4] = np.radians(rng.uniform(-40, 40, 4))
    for masks, pose in zip(render(gl_session, model, rig, poses), poses):
        lo, hi = root_bounds(rig, masks, model.shape, model.up)
        assert (lo <= pose[:3]).all() and (pose[:3] <= hi).all()
        assert (hi - lo).max() < 0.95  # a useful box, not the whole room
        c = triangulate_centroids(rig, masks)
        assert np.linalg.norm((c - pose[:3])[:2]) < 0.25


@pytest.mark.parametrize("name, dofs", [
    ("both arms straight overhead", {"alpha3": 160, "alpha4": 0, "gamma3": 0, "alpha6": 160,
                                     "alpha7": 0, "gamma6": 0}),
    ("the torso bent 45 degrees forward", {"alpha0": 45}),
    ("bent 50 degrees, a hand raised", {"alpha0": 50, "alpha3": 150, "alpha4": 0}),
])
def test_root_bounds_hold_the_waist_when_the_head_is_not_the_top(gl_session, model, rig, truth,
                                                                  name, dofs):
    """A raised hand lifts the hull's top above the head, and a deep bend lowers the head: the
    head top's band alone missed the waist in all three (by 4 mm, 86 mm and 157 mm); the
    band then reaches over where the upper body's centroid puts the waist."""
    pose = truth.vector.copy()
    for dof, degrees in dofs.items():
        pose[DOF_INDEX[dof]] = np.radians(degrees)
    masks = render(gl_session, model, rig, pose)[0]
    lo, hi = root_bounds(rig, masks, model.shape, model.up)
    assert (lo <= pose[:3]).all() and (pose[:3] <= hi).all(), name
    assert (hi - lo).max() < 0.95  # a useful box, not the whole room
    # silhouettes with legs (the seated body): their centroid is no guide, the band is the top's
    lo, hi = root_bounds(rig, masks, model.shape, model.up, legs=True)
    assert hi[2] - lo[2] == pytest.approx(2 * HEIGHT_SLACK)


def test_nearest_component_is_the_body_not_a_larger_ghost():
    """On random 3- and 4-camera rigs the visual hull held ghosts larger than the body, 0.9 to
    1.3 m from it: the root box takes the connected part nearest the silhouettes' centroid."""
    from glpose.hull import VOXEL, largest_component, nearest_component

    axis = np.arange(0, 0.3, VOXEL)
    body = np.stack(np.meshgrid(axis, axis, axis[:5], indexing="ij"), -1).reshape(-1, 3)
    ghost = np.stack(np.meshgrid(axis, axis, axis, indexing="ij"), -1).reshape(-1, 3) + [1.2, 0, 0]
    points = np.concatenate([ghost, body])
    assert len(largest_component(points)) == len(ghost)
    near = nearest_component(points, centre=np.array([0.1, 0.1, 0.05]))
    np.testing.assert_array_equal(near, body)
    assert len(nearest_component(points[:0], np.zeros(3))) == 0


@pytest.mark.parametrize("coarse", [False, True], ids=["fine", "coarse"])
def test_combined_fit_recovers_the_pose(gl_session, model, rig, truth, coarse):
    masks = render(gl_session, model, rig, truth.vector)[0]
    with Evaluator(model, rig, scale=0.25, ctx=gl_session) as ev:
        ev.set_observed(masks)
        fit, counts, bounds = fit_silhouettes(ev, model, rig, masks, "combined", "xor", seed=1,
                                              coarse=coarse)
    error, per_joint = mpjpe(model.joint_positions(fit.pose), model.joint_positions(truth.vector))
    assert error < 45.0, per_joint  # mm, at a quarter of the resolution (160 x 120)
    assert fit.evaluations <= FIT_BUDGET, fit.evaluations  # the 8,000 per pose
    ran = [r for r in fit.stages if not r.stage.startswith(("polish", "fine"))]
    assert [r.stage for r in ran][-3:] == ["combined", "arm hypotheses", "compass"]
    after = [r.stage.split()[0] for r in fit.stages[len(ran):]]  # then the polish, then the
    assert after == sorted(after, key=["polish", "fine"].index)  # step at the cameras' scale
    assert after[-1] == "fine" and fit.fine["kept"] and fit.fine_evaluations > 0
    assert np.all((fit.pose >= bounds[0] - 1e-12) & (fit.pose <= bounds[1] + 1e-12))
    if not coarse:  # the default: every stage at the evaluator's fidelity
        assert not any(r.coarse for r in fit.stages) and fit.coarse_evaluations == 0
        return
    # all but the last compass (and the polish after it) at the coarse fidelity (level 0; 60
    # rows would be too few to halve the scale), the result's cost and counts at the fidelity
    # asked for
    assert [r.coarse for r in fit.stages] == [True] * (len(ran) - 1) + [False] * (
        len(fit.stages) - len(ran) + 1)
    assert 0 < fit.coarse_evaluations < fit.evaluations
    with Evaluator(model, rig, scale=0.25, ctx=gl_session) as ev:
        ev.set_observed(masks)
        m, o = ev.evaluate(fit.pose[None])
        assert np.array_equal(m[0], counts[0]) and np.array_equal(o[0], counts[1])


def test_the_coarse_fidelity_is_a_level_down_at_half_the_scale(rig):
    """coarse_fidelity: one subdivision level down, half the scale while every image keeps
    COARSE_MIN_ROWS rows (the studio's 480-row images: 120 at a quarter), None where
    nothing is coarser."""
    assert coarse_fidelity(1, 0.5, rig) == (0, 0.25)
    assert coarse_fidelity(2, 1.0, rig) == (1, 0.5)
    assert coarse_fidelity(1, 0.25, rig) == (0, 0.25)  # 60 rows: the scale is kept
    assert coarse_fidelity(0, 0.5, rig) == (0, 0.25)
    assert coarse_fidelity(0, 0.25, rig) is None


def test_the_coarse_skin_covers_what_the_fine_skin_covers(gl_session, model, rig, truth):
    """The coarse evaluator's level-0 skin, COARSE_CAGE_SHARE of the way from the limit
    points to the cage, covers about the pixels the level-1 skin covers; at the limit points
    (a polyhedron inside the limit surface) it covers several per cent fewer."""
    with Evaluator(model, rig, scale=0.5, ctx=gl_session) as ev:
        fine = [m[: c.height, : c.width] for m, c in
                zip(ev.render_masks(truth.vector[None])[0], ev.cameras)]
        with (ev.coarser(fine) as coarse,
              Evaluator(model, rig, level=0, scale=0.25, ctx=gl_session) as plain):
            assert (coarse.level, coarse.scale, coarse.cage_share) == (0, 0.25, COARSE_CAGE_SHARE)
            plain.set_observed(fine)
            ratio = {}
            for name, e in (("coarse", coarse), ("plain", plain)):
                m, o = e.evaluate(truth.vector[None])
                ratio[name] = m.sum() / e.observed_pixels.sum()
                assert o.sum() / e.observed_pixels.sum() > 0.9
    assert abs(ratio["coarse"] - 1) < 0.025 < abs(ratio["plain"] - 1), ratio


def test_only_a_schedule_with_coarse_stages_gets_a_coarse_evaluator(gl_session, model, rig,
                                                                    truth):
    """fit_silhouettes' coarse evaluator exists for combined only (the paper's schedules and
    hierarchical run at one fidelity), and ``--coarse`` asks for it in fit, demo and track
    (FitOptions.coarse)."""
    from glpose.commands.fit import add_parser, settings_from_args
    from glpose.pipeline import coarse_evaluator

    masks = render(gl_session, model, rig, truth.vector)[0]
    with Evaluator(model, rig, scale=0.5, ctx=gl_session) as ev:
        for method in ("hierarchical", "full", "paper-combined"):
            assert coarse_evaluator(ev, masks, method) is None
        with coarse_evaluator(ev, masks, "combined") as coarse:
            assert coarse.level == 0 and np.all(coarse.observed_pixels > 0)
    parser = argparse.ArgumentParser()
    add_parser(parser.add_subparsers())
    base = ["fit", "--calib", "r.toml", "--masks", "m", "--out", "o.json"]
    assert settings_from_args(parser.parse_args(base)).coarse is False
    assert settings_from_args(parser.parse_args(base + ["--coarse"])).coarse is True


def test_coarse_stages_run_on_the_coarse_evaluator_and_report_at_the_fine(
        gl_session, model, rig, truth):
    """A Fitter with a coarse evaluator runs the stages marked coarse on it and the others on
    its evaluator, and every cost it reports (the run's cost and counts, assess) on its
    evaluator; without one, every stage runs on its evaluator."""
    masks = render(gl_session, model, rig, truth.vector)[0]
    start = truth.vector.copy()
    start[:3] += 0.03
    location = dataclasses.replace(HIERARCHICAL[0], parts=tuple(PART_NAMES), n_changes=5)
    stages = coarse_stages((location,)) + (dataclasses.replace(location, name="fine", group="f"),)
    calls = {}

    def spy(ev, name):
        inner = ev.evaluate_transforms

        def evaluate_transforms(T, groups=None):
            calls[name] = calls.get(name, 0) + len(T)
            return inner(T, groups)
        ev.evaluate_transforms = evaluate_transforms

    with Evaluator(model, rig, scale=0.5, ctx=gl_session) as ev, ev.coarser(masks) as coarse:
        ev.set_observed(masks)
        assert (coarse.level, coarse.scale) == (0, 0.25)
        spy(ev, "fine")
        spy(coarse, "coarse")
        fitter = Fitter(ev, model, search_bounds(rig, masks, model), seed=0, coarse=coarse)
        fit = fitter.run_stages(stages, start)
        assert [r.coarse for r in fit.stages] == [True, False]
        assert calls["coarse"] == fitter.coarse_evaluations == fit.stages[0].evaluations
        assert calls["fine"] == fit.stages[1].evaluations + 1  # + the run's own cost
        want = float(fitter.costs(fit.pose[None], PART_NAMES)[0])
        assert fit.cost == want and calls["fine"] == fit.stages[1].evaluations + 2
        quality_calls = calls["fine"]
        fitter.assess(fit.pose)
        assert calls["coarse"] == fitter.coarse_evaluations  # assess ran on the fine one
        assert calls["fine"] > quality_calls
        alone = Fitter(ev, model, search_bounds(rig, masks, model), seed=0)
        calls.clear()
        plain = alone.run_stages(stages, start)
        assert "coarse" not in calls and alone.coarse_evaluations == 0
        assert not any(r.coarse for r in plain.stages)


def test_tracking_follows_a_smooth_motion(gl_session, model, rig, truth):
    frames = np.repeat(truth.vector[None], 3, axis=0)
    for k in range(3):
        frames[k, 0] += 0.01 * k
        frames[k, DOF_NAMES.index("alpha4")] += np.radians(4.0 * k)
    sequence = render(gl_session, model, rig, frames, seed=5)
    with Evaluator(model, rig, scale=0.25, ctx=gl_session) as ev:
        tracker = Tracker(ev, model, rig, seed=2)
        out = [tracker.fit_frame(m) for m in sequence]
    errors = [mpjpe(model.joint_positions(f.pose), model.joint_positions(t))[0]
              for (f, _, _), t in zip(out, frames)]
    assert errors[0] < 60.0  # mm: the first frame is a combined fit at 160 x 120
    assert max(errors[1:]) < errors[0] + 10.0  # tracked frames keep the pose, no drift
    assert all(e < out[0][0].evaluations / 2
               for e in [f.evaluations for f, _, re in out[1:] if not re])


def test_a_still_frame_runs_the_compass_alone(gl_session, model, rig, truth):
    """Silhouettes the previous pose explains as well as its own frame's skip the swarm; a
    forearm swung by 12 degrees brings it back, and the tracker follows the swing."""
    swung = truth.vector.copy()
    swung[DOF_INDEX["alpha4"]] += np.radians(12.0)
    still, moved = render(gl_session, model, rig, np.stack([truth.vector, swung]), seed=5)
    swarm, compass = (s.name for s in TRACK_STAGES)
    with Evaluator(model, rig, scale=0.25, ctx=gl_session) as ev:
        ev.set_observed(still)
        fitter = Fitter(ev, model, search_bounds(rig, still, model))
        own_cost = float(fitter.costs(truth.vector[None], fitter.whole)[0])
        names, extra = [], []
        for rise in (0.005, 0.0):
            tracker = Tracker(ev, model, rig, seed=2, still_rise=rise)
            # as if the truth had been fitted on these silhouettes (no re-fit from scratch)
            tracker.previous, tracker.previous_cost = truth.vector.copy(), own_cost
            tracker.reference_iou = 0.0
            fit, _, reinit = tracker.fit_frame(still)
            names.append([r.stage for r in fit.stages])
            assert not reinit and fit.cost <= own_cost
            extra.append(fit.evaluations - sum(r.evaluations for r in fit.stages))
        assert names == [[compass], [swarm, compass]]  # still_rise=0: the swarm every frame
        assert extra[0] == extra[1] + 1  # the still test's evaluation is counted
        fit, _, _ = tracker.fit_frame(moved)
        assert [r.stage for r in fit.stages] == [swarm, compass]
        wrist = JOINT_INDEX["l_wrist"]
        error = np.linalg.norm(model.joint_positions(fit.pose)[wrist]
                               - model.joint_positions(swung)[wrist])
        moved_by = np.linalg.norm(model.joint_positions(truth.vector)[wrist]
                                  - model.joint_positions(swung)[wrist])
        assert moved_by > 0.04 and error < 0.2 * moved_by  # metres (seen: 54 and 1.2 mm)
    assert still_frame(0.0199, 4) and not still_frame(0.0201, 4)
    assert still_frame(-0.1, 2) and not still_frame(-0.1, 2, still_rise=0.0)


def test_tracking_box():
    b = np.array([[-1.0] * 20, [1.0] * 20])
    box = tracking_bounds(np.full(20, 0.98), b)
    assert (box[1] <= 1.0).all() and (box[0] < box[1]).all()


def test_fit_command_writes_result_and_dumps(gl_session, model, rig, truth, tmp_path, capsys):
    import cv2

    masks = render(gl_session, model, rig, truth.vector)[0]
    folder = tmp_path / "masks"
    folder.mkdir()
    for cam, m in zip(rig, masks):
        cv2.imwrite(str(folder / f"{cam.name}.png"), m.astype(np.uint8) * 255)
    out = tmp_path / "result.json"
    argv = ["fit", "--calib", str(asset_path("rigs", "studio.toml")), "--masks", str(folder),
            "--method", "hierarchical", "--scale", "0.25", "--quiet", "--out", str(out),
            "--dump", str(tmp_path / "dump")]
    assert main(argv) == 0
    result = json.loads(out.read_text())
    assert set(result["dof"]) == set(DOF_NAMES) and len(result["joints"]) == 12
    assert set(result["cameras"]) == set(rig.names)
    for c in result["cameras"].values():
        assert 0.6 < c["iou"] <= 1.0 and c["overlap_pixels"] <= c["model_pixels"]
    assert result["paper_fitness"] < -2.4 and result["evaluations"] > 0
    assert result["glpose_version"] and result["seed"] == 0
    quality = result["quality"]
    assert not quality["poor"] and quality["score"] > 0.8 and set(quality["parts"]) == set(
        PART_NAMES)
    assert [h["kept"] for h in result["facing_hypotheses"]].count(True) == 1
    for r in result["restarts"]:  # a hierarchical fit at 160 x 120 may get an arm restarted
        assert {"parts", "evaluations", "cost_before", "cost_after", "kept"} <= set(r)
        assert r["kept"] == (r["cost_after"] < r["cost_before"])
    assert len(result["polish"]) == 2  # not poor, within the budget: both clavicles again
    (attempt,) = result["attempts"]  # not poor: one attempt (--attempts 1, the default)
    assert attempt["kept"] and attempt["evaluations"] == result["evaluations"]
    for r in result["polish"]:
        assert {"parts", "clavicle_deg", "evaluations", "cost_before", "cost_after",
                "kept"} <= set(r)
        assert r["kept"] == (r["cost_after"] < r["cost_before"] and not r.get("poor"))
    assert (tmp_path / "dump" / "convergence.png").exists()
    assert (tmp_path / "dump" / "overlap_sheet.png").exists()
    assert main(argv) == 2  # never overwrites without --overwrite
    assert "already exists" in capsys.readouterr().err
    (folder / "top.png").unlink()
    assert main(argv + ["--overwrite"]) == 2
    assert "no mask for camera 'top'" in capsys.readouterr().err


def test_demo_and_boundary_commands(tmp_path, capsys):
    assert main(["demo", "--out", str(tmp_path / "demo"), "--quiet"]) == 0  # as the README runs it
    result = json.loads((tmp_path / "demo" / "result.json").read_text())
    assert result["mpjpe_mm"] < 40.0 and len(result["joint_errors_mm"]) == 12
    assert result["coarse_evaluations"] == 0 and not any(s["coarse"] for s in result["stages"])
    assert (tmp_path / "demo" / "model.glb").exists()
    assert len(list((tmp_path / "demo" / "masks").glob("*.png"))) == 4
    assert "MPJPE" in capsys.readouterr().out
    out = tmp_path / "boundary"
    assert main(["boundary", "--runs", "3", "--grid", "10", "--scale", "0.25", "--quiet",
                 "--out", str(out)]) == 0
    summary = json.loads((out / "boundary.json").read_text())
    assert summary["runs"] == 3 and len(summary["optima_deg"]) == 3
    assert summary["optimum_mean"] < -3.0  # close to a perfect cover of four cameras (-4)
    assert (out / "surface.png").exists()


def test_silhouette_test_passes_the_true_bones_and_rejects_points_off_the_body(
        gl_session, model, rig, truth):
    masks = render(gl_session, model, rig, truth.vector, noise=0.0)[0]
    hull = SilhouetteTest(rig, masks)
    J = model.joint_positions(truth.vector)
    t = np.linspace(0.25, 1.0, 4)[:, None, None]
    bones = [(JOINT_INDEX["l_shoulder"], JOINT_INDEX["l_elbow"]),
             (JOINT_INDEX["l_elbow"], JOINT_INDEX["l_wrist"]),
             (JOINT_INDEX["r_shoulder"], JOINT_INDEX["r_elbow"])]
    points = np.concatenate([J[a] + t * (J[b] - J[a]) for a, b in bones]).reshape(-1, 3)
    assert hull.consistent(points).all()
    up = np.asarray(model.up, float)
    beside = J[JOINT_INDEX["l_shoulder"]] + 0.5 * np.cross(up, [1.0, 0.0, 0.0])
    above = J[JOINT_INDEX["head_top"]] + 0.3 * up
    assert not hull.consistent(np.array([beside, above])).any()
    far = rig[0].center + 100.0 * (rig[0].center - J[0])  # behind camera 0, outside the others
    assert hull.consistent(far[None]).shape == (1,)


def test_visual_hull_carved_camera_by_camera_equals_the_all_camera_test(gl_session, model,
                                                                        rig, truth):
    """Dropping voxels a camera rejects before projecting into the next, and whole coarse
    cells first, must keep exactly the voxels of the plain rule (inside every seeing camera's
    silhouette, seen by C - 1), also with a camera that sees only part of the person, with
    strong lens distortion (the Utrecht cameras' k1 = -0.37) and a half-metre grid offset
    that puts the person at the edge of some images."""
    from glpose.calibration import Rig
    from glpose.camera import Camera
    from glpose.hull import HALF_EXTENT, VOXEL, visual_hull

    masks = render(gl_session, model, rig, truth.vector)[0]
    cut = [m.copy() for m in masks]
    cut[1][:, : cut[1].shape[1] // 2] = False  # one camera's silhouette half gone
    barrel = Rig([Camera(c.name, c.K, [-0.37, 0.2, 0.001, -0.002, -0.07], c.R, c.t, c.size)
                  for c in rig])
    for cameras, case, shift in ((rig, masks, 0.0), (rig, cut, 0.0), (barrel, masks, 0.0),
                                 (rig, masks, 0.5)):
        centre = triangulate_centroids(cameras, case) + shift
        axis = np.arange(-HALF_EXTENT, HALF_EXTENT + 1e-9, VOXEL)
        grid = np.stack(np.meshgrid(axis, axis, axis, indexing="ij"), -1).reshape(-1, 3)
        grid += centre
        hit, seen = SilhouetteTest(cameras, case).lookup(grid)
        plain = grid[(hit | ~seen).all(axis=1) & (seen.sum(axis=1) >= len(rig) - 1)]
        assert len(plain) > 100
        for coarse in (1, 2, 3, 4):
            np.testing.assert_array_equal(visual_hull(cameras, case, centre, coarse=coarse),
                                          plain)


def test_splat_equals_drawing_every_disk(rig):
    """hull.splat groups disks by radius (one dilation each for small ones): the pixels must be
    those of drawing every disk with cv2.circle, at every radius, near and far points, points
    behind the camera and outside the image included."""
    import cv2

    from glpose.hull import splat

    rng = np.random.default_rng(4)
    points = np.concatenate([rng.normal([0, 0, 1.0], 0.4, (300, 3)),
                             rng.normal([0, 0, 1.0], 4.0, (60, 3))])
    for camera in rig:
        for radius in (0.01, 0.03, 0.08, 0.3):
            want = np.zeros((camera.height, camera.width), np.uint8)
            uv = np.round(camera.project(points)).astype(int)
            depth = camera.world_to_camera(points)[:, 2]
            for (u, v), z in zip(uv, depth):
                if z > 0 and 0 <= u < camera.width and 0 <= v < camera.height:
                    r = int(np.clip(np.ceil(camera.K[0, 0] * radius / max(z, 1e-3)), 1, 50))
                    cv2.circle(want, (int(u), int(v)), r, 1, -1)
            got = splat(camera, points, radius, (camera.height, camera.width))
            np.testing.assert_array_equal(got, want > 0)


def test_hull_screen_starts_the_arm_swarm_inside_the_silhouettes(gl_session, model, rig, truth):
    masks = render(gl_session, model, rig, truth.vector, noise=0.0)[0]
    stage = dataclasses.replace(next(s for s in HIERARCHICAL if s.name == "left upper arm"),
                                screen=1000)
    with Evaluator(model, rig, scale=0.5, ctx=gl_session) as ev:
        ev.set_observed(masks)
        fitter = Fitter(ev, model, search_bounds(rig, masks, model),
                        hull=SilhouetteTest(rig, masks))
        init = fitter._hull_screen(stage, truth.vector)
        assert fitter.evaluations == 0  # the screen itself spends no fitness evaluations
        residual = fitter._residual(truth.vector, {"torso", "head"})  # one render
        assert fitter.evaluations == 1
        with_residual = fitter._hull_screen(stage, truth.vector, residual)
        random = Fitter(ev, model, fitter.bounds)._swarm(stage, truth.vector)[1].X
    idx = [DOF_INDEX[n] for n in stage.dofs]
    assert init.shape == with_residual.shape == (fitter.n_particles, len(idx))
    # the residual (observed minus torso and head) holds the arms, in every camera
    arm = model.joint_positions(truth.vector)[[JOINT_INDEX["l_elbow"], JOINT_INDEX["l_wrist"]]]
    assert residual.hits(arm).mean() > 0.5

    def elbow_error(X):
        poses = np.repeat(truth.vector[None], len(X), axis=0)
        poses[:, idx] = X
        elbow = model.joint_positions(poses)[:, JOINT_INDEX["l_elbow"]]
        return np.linalg.norm(elbow - model.joint_positions(truth.vector)[JOINT_INDEX["l_elbow"]],
                              axis=1)

    assert np.median(elbow_error(init)) < 0.5 * np.median(elbow_error(random))
    assert np.median(elbow_error(with_residual)) < 0.5 * np.median(elbow_error(random))


def test_preselect_starts_the_forearm_swarm_from_the_fittest_screened_candidates(
        gl_session, model, rig, truth):
    masks = render(gl_session, model, rig, truth.vector, noise=0.0)[0]
    stage = next(s for s in HIERARCHICAL if s.name == "left lower arm")
    fitted = {"torso", "head", "left_upper_arm", "right_upper_arm"}
    visible = tuple(sorted(fitted | set(stage.parts)))
    idx = [DOF_INDEX[n] for n in stage.dofs]
    with Evaluator(model, rig, scale=0.5, ctx=gl_session) as ev:
        ev.set_observed(masks)

        def fitter():  # the same seed draws the same screen candidates
            return Fitter(ev, model, search_bounds(rig, masks, model), seed=4,
                          hull=SilhouetteTest(rig, masks))

        starts, spent = {}, {}
        for n in (0, 60):
            f = fitter()
            st = dataclasses.replace(stage, preselect=n)
            starts[n] = f._screened_swarms([st], truth.vector, fitted, [visible])[0][1].X
            spent[n] = f.evaluations
        f = fitter()
        screened = f._hull_screen(stage, truth.vector, f._residual(truth.vector, fitted), 60)
        poses = np.repeat(truth.vector[None], len(screened), axis=0)
        poses[:, idx] = screened
        costs = f.costs(poses, visible)
    assert spent == {0: 1, 60: 61}  # the residual render, plus the preselected candidates
    np.testing.assert_allclose(starts[0], screened[:10])  # the screen's ten best
    best = np.argsort(costs, kind="stable")[:10]  # the ten fittest of its sixty best
    np.testing.assert_allclose(starts[60], screened[best])
    assert costs[best].mean() < costs[:10].mean()  # here it swaps some of them out


def test_euler_twin_turns_the_bone_the_same_way_within_the_bounds(model):
    bounds = dof_bounds([-1, -1, -1], [1, 1, 1])
    rng = np.random.default_rng(0)
    found = 0
    for pose in rng.uniform(*bounds, (300, len(DOF_NAMES))):
        for names in (("alpha3", "gamma3", "beta3"), ("alpha6", "gamma6", "beta6")):
            idx = [DOF_INDEX[n] for n in names]
            twin = euler_twin(pose, idx, bounds)
            a, g = np.degrees(pose[idx[:2]])
            # the other solution is (a +- 180, 180 - g): within the bounds only for an arm
            # flexed beyond 120 or extended beyond -20 degrees, abducted at least 30
            assert (twin is None) == (not ((a >= 120 or a <= -20) and g >= 30))
            if twin is None:
                continue
            found += 1
            assert (bounds[0][idx[:2]] <= twin[idx[:2]]).all()
            assert (twin[idx[:2]] <= bounds[1][idx[:2]]).all()
            np.testing.assert_allclose(np.cos(twin[idx[2]] - pose[idx[2]]), -1)
            np.testing.assert_allclose(model.joint_positions(twin), model.joint_positions(pose),
                                       atol=1e-12)
    assert found > 50


def test_orientation_stage_turns_the_torso_about_its_centre(model, truth):
    stage = next(s for s in HIERARCHICAL if s.name == "root orientation")
    assert stage.pivot
    bounds = dof_bounds([-5, -5, -5], [5, 5, 5])
    fitter = Fitter(None, model, bounds)
    rng = np.random.default_rng(0)
    X = rng.uniform(*bounds[:, [DOF_INDEX[n] for n in stage.dofs]], (8, 3))
    poses = fitter._place(stage, truth.vector, X)
    pivot = [JOINT_INDEX[j] for j in stage.pivot]
    centre = model.joint_positions(truth.vector)[pivot].mean(axis=0)
    np.testing.assert_allclose(model.joint_positions(poses)[:, pivot].mean(axis=1),
                               np.broadcast_to(centre, (8, 3)), atol=1e-12)
    np.testing.assert_allclose(poses[:, 3:6], X)  # the stage's own DOF as given
    assert np.abs(poses[:, :3] - truth.vector[:3]).max() > 0.05  # the waist moved
    paper = dataclasses.replace(stage, pivot=())
    np.testing.assert_allclose(fitter._place(paper, truth.vector, X)[:, :3],
                               np.broadcast_to(truth.vector[:3], (8, 3)))


def test_refinement_blocks_hold_the_parts_below_them():
    blocks = {s.name: s for s in REFINEMENT}
    limbs = ("head_base", "head_top", "l_shoulder", "l_elbow", "l_wrist", "r_shoulder",
             "r_elbow", "r_wrist")
    torso_dofs = {"root_x", "root_y", "root_z", "alpha0", "beta0", "gamma0"}
    for name in ("refine root location", "refine root orientation"):
        assert set(limbs) <= set(blocks[name].hold)
        assert set(blocks[name].hold_by) == set(DOF_NAMES) - torso_dofs  # every limb DOF
    assert blocks["refine left upper arm"].hold == ("l_elbow", "l_wrist")
    assert blocks["refine left upper arm"].hold_by == ("beta3", "alpha4")
    assert blocks["refine right upper arm"].hold_by == ("beta6", "alpha7")
    for name in ("refine neck and head", "refine left lower arm", "refine right lower arm"):
        assert blocks[name].hold == () and blocks[name].hold_by == ()  # nothing hangs below
    assert all(not set(s.hold_by) & set(s.dofs) for s in REFINEMENT)
    assert all(not s.hold for s in HIERARCHICAL)  # the hierarchy itself is Table II's


def test_hold_joints_recovers_reachable_joint_positions(model, truth):
    """Oracle: joint positions of a known pose are reachable, so the solve must find them."""
    arm = [DOF_INDEX[n] for n in ("alpha2", "gamma2", "alpha3", "beta3", "gamma3", "alpha4")]
    joints = [JOINT_INDEX[j] for j in ("l_shoulder", "l_elbow", "l_wrist")]
    target = model.joint_positions(truth.vector)[joints]
    rng = np.random.default_rng(3)
    start = np.repeat(truth.vector[None], 6, axis=0)
    start[:, arm] += rng.normal(0.0, np.radians(4.0), (6, len(arm)))
    bounds = dof_bounds([-5, -5, -5], [5, 5, 5])
    solved = hold_joints(model, start, joints, target, arm, bounds, iterations=8)
    assert np.abs(model.joint_positions(start)[:, joints] - target).max() > 0.01
    np.testing.assert_allclose(model.joint_positions(solved)[:, joints],
                               np.broadcast_to(target, (6, 3, 3)), atol=1e-5)
    other = np.setdiff1d(np.arange(len(DOF_NAMES)), arm)
    np.testing.assert_array_equal(solved[:, other], start[:, other])  # nothing else moves


def test_torso_refinement_moves_the_torso_and_holds_the_arms(model, truth):
    stage = next(s for s in REFINEMENT if s.name == "refine root location")
    bounds = dof_bounds([-5, -5, -5], [5, 5, 5])
    fitter = Fitter(None, model, bounds)
    X = truth.vector[:3] + np.random.default_rng(1).uniform(-0.03, 0.03, (8, 3))
    held = [JOINT_INDEX[j] for j in ("l_elbow", "l_wrist", "r_elbow", "r_wrist", "head_top")]
    before = model.joint_positions(truth.vector)[held]
    rigid = fitter._place(dataclasses.replace(stage, hold=(), hold_by=()), truth.vector, X)
    poses = fitter._place(stage, truth.vector, X)
    np.testing.assert_allclose(poses[:, :3], X)  # the stage's own DOF as given
    moved = np.linalg.norm(model.joint_positions(rigid)[:, held] - before, axis=-1)
    kept = np.linalg.norm(model.joint_positions(poses)[:, held] - before, axis=-1)
    assert moved.min() > 0.02
    assert np.all(kept < moved)  # every held joint of every pose closer than a rigid move
    # the arms (fully held up to the clavicle's fixed length) much closer; the head has
    # only nod and tilt, so a shifted neck can move it only part of the way back
    assert kept[:, :4].mean() < 0.25 * moved[:, :4].mean()
    lo, hi = bounds
    assert np.all(poses >= lo) and np.all(poses <= hi)


def test_convergence_plot_legend_names_every_stage():
    from types import SimpleNamespace

    from glpose.plot import LEGEND_WIDTH, convergence_plot, legend_rows

    runs = [SimpleNamespace(stage=f"stage {i}", gbest_trace=np.linspace(2, 1, 5) - 0.01 * i,
                            w_trace=np.geomspace(2, 0.1, 5)) for i in range(30)]
    few = convergence_plot(runs[:3])
    many = convergence_plot(runs)
    assert legend_rows(320) < 30  # one column cannot hold them: the image grows instead
    columns = -(-30 // legend_rows(320))
    assert many.shape == (640, few.shape[1] + (columns - 1) * LEGEND_WIDTH, 3)
    for k in range(columns):  # every legend column has text in it
        x = many.shape[1] - LEGEND_WIDTH * (columns - k)
        assert (many[30:320, x : x + LEGEND_WIDTH - 10] < 200).any()


def test_a_start_facing_backwards_recovers_through_the_mirror_hypothesis(
        gl_session, model, rig, truth):
    """Stage 2 is kept from turning the torso (beta0 not among its DOF) and the fit starts
    facing backwards: only the mirror hypothesis of the beam can face the right way, and the
    whole-body cost must pick it."""
    masks = render(gl_session, model, rig, truth.vector, noise=0.0)[0]
    stages = list(HIERARCHICAL)
    stages[1] = dataclasses.replace(stages[1], dofs=("alpha0", "gamma0"))
    assert stages[1].mirror
    beta0 = DOF_INDEX["beta0"]
    with Evaluator(model, rig, scale=0.25, ctx=gl_session) as ev:
        ev.set_observed(masks)
        bounds = search_bounds(rig, masks, model)
        assert np.allclose(np.degrees(bounds[:, beta0]), [-180, 180])  # no facing prior
        start = np.clip(np.zeros(len(DOF_NAMES)), *bounds)
        start[:3] = bounds[:, :3].mean(axis=0)
        start[beta0] = truth.vector[beta0] + np.pi
        fitter = Fitter(ev, model, bounds, seed=3, hull=SilhouetteTest(rig, masks))
        fit = fitter.run_stages(tuple(stages), start)
    kept = [h for h in fit.hypotheses if h["kept"]]
    assert len(fit.hypotheses) == 2 and len(kept) == 1 and not fit.hypotheses[0]["kept"]
    assert kept[0]["cost"] < fit.hypotheses[0]["cost"]
    turn = np.angle(np.exp(1j * (fit.pose[beta0] - truth.vector[beta0])))
    assert abs(np.degrees(turn)) < 15
    error, _ = mpjpe(model.joint_positions(fit.pose), model.joint_positions(truth.vector))
    assert error < 40


def clavicle_moved(model, truth, bounds, **degrees):
    """``truth`` (D,) with the left clavicle's DOF moved by ``degrees`` (``alpha2=22``) and the
    upper arm and elbow re-solved to keep the elbow and wrist where they were."""
    arm = [DOF_INDEX[n] for n in ("alpha3", "gamma3", "beta3", "alpha4")]
    held = [JOINT_INDEX[j] for j in ("l_elbow", "l_wrist")]
    start = truth.copy()
    for name, value in degrees.items():
        start[DOF_INDEX[name]] += np.radians(value)
    return hold_joints(model, start[None], held, model.joint_positions(truth)[held], arm, bounds,
                       iterations=6)[0]


def test_compass_takes_the_coupled_clavicle_step_the_blocks_miss(gl_session, model, rig, truth):
    """The failure the swarms leave on random rigs: the clavicle pushed forward (alpha2 up)
    with the upper arm re-solved to put the elbow and wrist where they were. The compass's
    arm-held clavicle move undoes it in one step; its cost never rises, it keeps to its
    budget and to the bounds."""
    masks = render(gl_session, model, rig, truth.vector, noise=0.0)[0]
    shoulder = JOINT_INDEX["l_shoulder"]
    with Evaluator(model, rig, scale=0.5, ctx=gl_session) as ev:
        ev.set_observed(masks)
        bounds = search_bounds(rig, masks, model)
        fitter = Fitter(ev, model, bounds, hull=SilhouetteTest(rig, masks))
        start = clavicle_moved(model, truth.vector, bounds, alpha2=22)
        want = model.joint_positions(truth.vector)
        off = np.linalg.norm(model.joint_positions(start)[shoulder] - want[shoulder])
        assert off > 0.04  # the shoulder 40+ mm forward, the hand (nearly) where it was
        before = float(fitter.costs(start[None], PART_NAMES)[0])
        stage = dataclasses.replace(COMPASS, budget=600)
        pose, out = fitter._compass(stage, start)
    assert out.best_cost < before and np.all(np.diff(out.gbest_trace) <= 0)
    assert out.evaluations <= stage.budget + 2 * len(stage.moves) + 1  # one batch past it
    assert np.all((pose >= bounds[0] - 1e-12) & (pose <= bounds[1] + 1e-12))
    assert np.linalg.norm(model.joint_positions(pose)[shoulder] - want[shoulder]) < 0.2 * off
    error, per_joint = mpjpe(model.joint_positions(pose), want)
    assert error < 4.0, per_joint  # mm (measured 0.1; the moves without holds leave 6)


def test_polish_moves_a_clavicle_the_compass_leaves_in_the_wrong_basin(gl_session, model, rig,
                                                                      truth):
    """The near miss the quality figure cannot flag: the left clavicle pulled back and down
    with the upper arm re-solved to keep the elbow and wrist in place. The compass stops
    with the shoulder still 20+ mm off; from there Fitter.polish (a grid over each clavicle,
    the arm held, then a compass from its best) brings it back, keeps to FIT_BUDGET and
    logs both arms' tries."""
    from glpose.fitting import CLAVICLE_GRID, FitResult

    masks = render(gl_session, model, rig, truth.vector, noise=1.0)[0]
    shoulder = JOINT_INDEX["l_shoulder"]
    want = model.joint_positions(truth.vector)
    with Evaluator(model, rig, scale=0.25, ctx=gl_session) as ev:
        ev.set_observed(masks)
        bounds = search_bounds(rig, masks, model)
        fitter = Fitter(ev, model, bounds, hull=SilhouetteTest(rig, masks))
        start = clavicle_moved(model, truth.vector, bounds, alpha2=-20, gamma2=-14)
        pose, out = fitter._compass(dataclasses.replace(COMPASS, budget=600), start)
        off = np.linalg.norm(model.joint_positions(pose)[shoulder] - want[shoulder])
        assert off > 0.02  # the compass alone leaves the shoulder in the wrong basin
        quality = fitter.assess(pose)
        assert not quality["poor"]  # and the quality figure cannot tell
        evaluations = FIT_BUDGET - 800
        fit = fitter.polish(FitResult(pose.copy(), out.best_cost, quality=quality,
                                      evaluations=evaluations))
    assert [p["parts"] for p in fit.polish] == [["left_lower_arm", "left_upper_arm"],
                                                ["right_lower_arm", "right_upper_arm"]]
    assert fit.polish[0]["kept"] and fit.cost < out.best_cost
    assert all(p["evaluations"] > CLAVICLE_GRID ** 2 for p in fit.polish)
    assert evaluations < fit.evaluations <= FIT_BUDGET
    assert np.linalg.norm(model.joint_positions(fit.pose)[shoulder] - want[shoulder]) < 0.4 * off
    assert not fit.quality["poor"]


def test_polish_within_a_spent_budget_does_nothing_and_never_keeps_a_poor_pose(
        gl_session, model, rig, truth):
    """A fit that has spent its budget is not polished: no evaluation, no record. And what
    a polish keeps must leave the fit not poor: a cheaper pose that is poor (here an arm
    swung out of the silhouettes, offered as if it cost less) is refused and logged so."""
    from glpose.fitting import FitResult

    masks = render(gl_session, model, rig, truth.vector, noise=1.0)[0]
    with Evaluator(model, rig, scale=0.25, ctx=gl_session) as ev:
        ev.set_observed(masks)
        fitter = Fitter(ev, model, search_bounds(rig, masks, model),
                        hull=SilhouetteTest(rig, masks))
        fit = fitter.polish(FitResult(truth.vector.copy(), 0.2, evaluations=FIT_BUDGET - 100))
        assert fit.polish == [] and fitter.evaluations == 0
        assert fit.evaluations == FIT_BUDGET - 100 and np.array_equal(fit.pose, truth.vector)
        good = fitter.assess(truth.vector)
        wrong = truth.vector.copy()
        wrong[DOF_INDEX["alpha3"]] += np.radians(100)
        for keep_poor in (False, True):
            fit = FitResult(truth.vector.copy(), 0.2, quality=good)
            kept = fitter._keep_if_better(fit, wrong, 0.1, [], {"parts": []}, log=fit.polish,
                                          keep_poor=keep_poor)
            assert kept == keep_poor and fit.polish[0]["kept"] == keep_poor
            assert fit.polish[0].get("poor", False) != keep_poor
            assert fit.quality["poor"] == keep_poor and (fit.cost == 0.1) == keep_poor


def test_the_finer_evaluator_counts_as_one_made_at_the_cameras_resolution(gl_session, model,
                                                                          rig, truth):
    """Evaluator.finer: the same rig and level at scale 1, whose counts are those of an
    evaluator made at scale 1 with the same masks; none for one at scale 1 already; and
    fit_silhouettes' fine evaluator only for the schedules that recover and polish."""
    from glpose.pipeline import fine_evaluator

    masks = render(gl_session, model, rig, truth.vector)[0]
    bent = truth.vector.copy()
    bent[DOF_INDEX["alpha4"]] += np.radians(20)
    T = model.joint_transforms(np.stack([truth.vector, bent]), PART_NAMES)
    with Evaluator(model, rig, scale=0.5, ctx=gl_session) as ev, \
            Evaluator(model, rig, scale=1.0, ctx=gl_session) as full:
        ev.set_observed(masks)
        full.set_observed(masks)
        with ev.finer(masks) as fine:
            assert (fine.level, fine.scale) == (ev.level, 1.0)
            for a, b in zip(fine.evaluate_transforms(T), full.evaluate_transforms(T)):
                np.testing.assert_array_equal(a, b)
            np.testing.assert_array_equal(fine.observed_pixels, full.observed_pixels)
            assert fine.finer(masks) is None
        for method in ("full", "paper-combined", "paper-hierarchical"):
            assert fine_evaluator(ev, masks, method) is None
        for method in ("combined", "hierarchical"):
            with fine_evaluator(ev, masks, method) as fine:
                assert fine.scale == 1.0
        assert fine_evaluator(full, masks, "combined") is None


def test_the_fine_compass_runs_at_the_cameras_resolution_within_the_budget(gl_session, model,
                                                                          rig, truth):
    """Fitter.fine_compass: from a forearm bent 12 degrees off and twisted, a compass on the
    fine evaluator (its costs those of an evaluator at scale 1, an oracle made apart) that
    brings the wrist back, keeps to FIT_BUDGET, and leaves the fit's cost, counts and
    quality on the Fitter's own evaluator; skipped where the budget is spent or there is no
    fine evaluator."""
    from glpose.fitting import (
        FINE_ARM_HYPOTHESES,
        FINE_COMPASS,
        FINE_LAST_COMPASS,
        FitResult,
        arm_hypotheses_cost,
        compass_overrun,
    )

    masks = render(gl_session, model, rig, truth.vector, seed=3)[0]
    start = truth.vector.copy()
    start[DOF_INDEX["alpha4"]] += np.radians(12)
    start[DOF_INDEX["beta3"]] -= np.radians(10)
    wrist = JOINT_INDEX["l_wrist"]
    want = model.joint_positions(truth.vector)[wrist]
    off = np.linalg.norm(model.joint_positions(start)[wrist] - want)
    assert off > 0.03
    with Evaluator(model, rig, scale=0.5, ctx=gl_session) as ev, ev.finer(masks) as fine, \
            Evaluator(model, rig, scale=1.0, ctx=gl_session) as full:
        ev.set_observed(masks)
        full.set_observed(masks)
        bounds = search_bounds(rig, masks, model)
        fitter = Fitter(ev, model, bounds, fine=fine)
        quality = fitter.assess(start)
        cost = float(fitter.costs(start[None], PART_NAMES)[0])
        fitter.evaluations = 0
        evaluations = FIT_BUDGET - 2000
        fit = fitter.fine_compass(FitResult(start.copy(), cost, quality=quality,
                                            evaluations=evaluations))
        record = fit.fine
        assert record["kept"] and record["cost_before"] == cost
        most = (FINE_COMPASS + FINE_LAST_COMPASS + 2 * compass_overrun(COMPASS.moves)
                + arm_hypotheses_cost(FINE_ARM_HYPOTHESES))
        assert 0 < record["evaluations"] == fitter.fine_evaluations <= most
        assert evaluations + record["evaluations"] < fit.evaluations <= FIT_BUDGET
        oracle = Fitter(full, model, bounds)
        before, after = oracle.costs(np.stack([start, fit.pose]), PART_NAMES)
        assert (record["fine_cost_before"], record["fine_cost_after"]) == (before, after)
        assert after < before
        assert fit.cost == record["cost_after"] == float(
            Fitter(ev, model, bounds).costs(fit.pose[None], PART_NAMES)[0])
        assert fit.quality == fitter.assess(fit.pose) and not fit.quality["poor"]
        assert np.linalg.norm(model.joint_positions(fit.pose)[wrist] - want) < 0.5 * off
        spent = FitResult(start.copy(), cost, quality=quality, evaluations=FIT_BUDGET - 50)
        fitter.evaluations = 0
        assert fitter.fine_compass(spent).fine is None and fitter.evaluations == 0
        assert np.array_equal(spent.pose, start) and spent.evaluations == FIT_BUDGET - 50
        alone = Fitter(ev, model, bounds).fine_compass(
            FitResult(start.copy(), cost, quality=quality))
        assert alone.fine is None and np.array_equal(alone.pose, start)


def test_the_fine_step_tries_other_forearms_where_its_budget_holds_them(gl_session, model, rig,
                                                                        truth, monkeypatch):
    """After the fine compass (cut short here to 45 evaluations, so that it cannot bring back
    an upper arm twisted 60 degrees on its own), the fine step tries other forearms at the
    cameras' resolution (FINE_ARM_HYPOTHESES) and polishes the one that pays: the wrist
    comes back. With 300 evaluations left, less than the hypotheses may cost, it stops after
    the compass and the wrist stays off."""
    import glpose.fitting as fitting
    from glpose.fitting import FitResult

    monkeypatch.setattr(fitting, "FINE_COMPASS", 45)
    masks = render(gl_session, model, rig, truth.vector, seed=3)[0]
    start = truth.vector.copy()
    start[DOF_INDEX["beta3"]] += np.radians(60)
    wrist = JOINT_INDEX["l_wrist"]
    want = model.joint_positions(truth.vector)[wrist]
    assert np.linalg.norm(model.joint_positions(start)[wrist] - want) > 0.2
    with Evaluator(model, rig, scale=0.5, ctx=gl_session) as ev, ev.finer(masks) as fine:
        ev.set_observed(masks)
        fitter = Fitter(ev, model, search_bounds(rig, masks, model), fine=fine)
        quality = fitter.assess(start)
        cost = float(fitter.costs(start[None], PART_NAMES)[0])
        errors = {}
        for left in (2000, 300):
            fit = fitter.fine_compass(FitResult(start.copy(), cost, quality=quality,
                                                evaluations=FIT_BUDGET - left))
            errors[left] = np.linalg.norm(model.joint_positions(fit.pose)[wrist] - want)
            assert fit.evaluations <= FIT_BUDGET
            assert fit.fine["arm_hypotheses"] == (left == 2000)
    assert errors[2000] < 0.02 and errors[300] > 0.1


def test_arm_hypotheses_unfold_a_forearm_folded_onto_the_upper_arm(gl_session, model, rig,
                                                                   truth):
    """The arm failure random rigs leave: the elbow where it should be, the forearm folded
    back along the upper arm (elbow flexion near its bound) and twisted. The arm hypotheses'
    grid puts the wrist back round the elbow, the arm's compass polishes it, and it is kept
    because the whole body costs less; the other arm is left where it was."""
    masks = render(gl_session, model, rig, truth.vector, noise=1.0)[0]
    wrong = truth.vector.copy()
    wrong[DOF_INDEX["alpha7"]] = np.radians(148)
    wrong[DOF_INDEX["beta6"]] += np.radians(50)
    want = model.joint_positions(truth.vector)
    wrist = JOINT_INDEX["r_wrist"]
    assert np.linalg.norm(model.joint_positions(wrong)[wrist] - want[wrist]) > 0.2
    with Evaluator(model, rig, scale=0.5, ctx=gl_session) as ev:
        ev.set_observed(masks)
        bounds = search_bounds(rig, masks, model)
        fitter = Fitter(ev, model, bounds)
        before = float(fitter.costs(wrong[None], PART_NAMES)[0])
        pose, out = fitter._arm_hypotheses(ARM_HYPOTHESES, wrong)
    assert out.best_cost < before and np.all(np.diff(out.gbest_trace) <= 0)
    arms = len(ARM_HYPOTHESES.twists_deg) * len(ARM_HYPOTHESES.flexions_deg) * 2
    moves = 8  # an arm's compass moves: its six DOF, and the clavicle's two with the arm held
    assert out.evaluations <= 1 + arms + 2 * (1 + ARM_HYPOTHESES.budget + 2 * moves + 1)
    joints = model.joint_positions(pose)
    for name in ("r_elbow", "r_wrist"):
        assert np.linalg.norm(joints[JOINT_INDEX[name]] - want[JOINT_INDEX[name]]) < 0.05
    left = [DOF_INDEX[n] for n in ("alpha2", "gamma2", "alpha3", "gamma3", "beta3", "alpha4")]
    assert np.allclose(pose[left], wrong[left])  # the left arm's grid found nothing better


def test_arm_hypotheses_reach_the_forearm_of_the_other_euler_solution(gl_session, model, rig,
                                                                      truth):
    """An upper arm in the Euler solution whose bounded twist cannot turn the forearm where
    it is: the grid from the other solution (euler_twin) puts the wrist back; the grid of
    the fitted solution alone cannot."""
    d = [DOF_INDEX[n] for n in ("alpha6", "gamma6", "beta6", "alpha7")]
    true = truth.vector.copy()
    true[d] = np.radians([140, 60, -50, 90])  # the right arm raised forward, elbow bent
    wrong = true.copy()
    wrong[d] = np.radians([-40, 120, 90, 20])  # the same upper arm, the twist at its bound
    wrist = JOINT_INDEX["r_wrist"]
    masks = render(gl_session, model, rig, true, noise=1.0)[0]
    errors = {}
    with Evaluator(model, rig, scale=0.5, ctx=gl_session) as ev:
        ev.set_observed(masks)
        for twin in (True, False):
            fitter = Fitter(ev, model, search_bounds(rig, masks, model))
            stage = dataclasses.replace(ARM_HYPOTHESES, twin=twin)
            pose, out = fitter._arm_hypotheses(stage, wrong)
            errors[twin] = np.linalg.norm(model.joint_positions(pose)[wrist]
                                          - model.joint_positions(true)[wrist])
            grid = len(stage.twists_deg) * len(stage.flexions_deg)
            assert out.evaluations >= 1 + grid * (3 if twin else 2)  # the twin's grid too
    assert errors[True] < 0.03
    assert errors[False] > 0.1


def test_outline_distance_is_the_mean_gap_between_outlines_in_camera_pixels(gl_session):
    """A disc model 3 px wider all round than a disc silhouette scores about 3 px; at half
    the resolution the same gap is 1.5 evaluated pixels, reported as 3 camera pixels; a
    silhouette cut by the image's edge has no outline there."""
    import cv2

    from glpose.evaluator import outline_pixels
    from glpose.fitness import POOR_OUTLINE_PX, outline_distances, quality_report

    def disc(size, radius, centre):  # radius in pixels, to 1/8 px
        m = np.zeros((size, size), np.uint8)
        cv2.circle(m, (8 * centre[0], 8 * centre[1]), round(8 * radius), 1, -1, shift=3)
        return m > 0

    for size, radius, gap, scale in ((200, 60, 3, 1.0), (100, 30, 1.5, 0.5)):
        silhouette = disc(size, radius, (size // 2, size // 2))
        model = disc(size, radius + gap, (size // 2, size // 2))
        m, o, t = model.sum(), (model & silhouette).sum(), silhouette.sum()
        d = outline_distances([m], [o], [t], [outline_pixels(silhouette)], scale)[0]
        assert d == pytest.approx(3.0, rel=0.15)
    assert outline_pixels(np.ones((20, 30), bool)) == 0  # the edge is not an outline
    # nor the edge of a camera smaller than the evaluator's tiles (a rig of two sizes)
    from glpose.calibration import Rig, load_rig

    studio = load_rig(asset_path("rigs", "studio.toml"))
    small = studio.cameras[1].resized((320, 240))
    two = Rig([studio.cameras[0], small] + list(studio.cameras[2:]), up=studio.up)
    with Evaluator(BodyModel(up=two.up), two, scale=0.5, ctx=gl_session) as ev:
        ev.set_observed([np.ones((c.height, c.width), bool) for c in two])
        assert ev.tile_size[0] > small.width // 2 and list(ev.observed_outline) == [0] * 4
    half = disc(200, 60, (0, 100))  # cut in half by the left edge
    assert outline_pixels(half) < 0.6 * outline_pixels(disc(200, 60, (100, 100)))
    names, parts = ["a", "b"], ["torso"]
    m, o, t = np.array([1000, 1000]), np.array([950, 950]), np.array([1000, 1000])
    close = quality_report(names, m, o, t, parts, m[None], o[None], outline=[100, 100])
    far = quality_report(names, m, o, t, parts, m[None], o[None], outline=[20, 20])
    # 100 pixels of XOR along 100 or 20 outline pixels (of pi / 4 each): 1.27 or 6.37 px
    assert close["outline_px"] == pytest.approx(4 / np.pi) and not close["poor"]
    assert far["outline_px"] == pytest.approx(20 / np.pi) and far["poor"]
    assert far["outline_px"] > POOR_OUTLINE_PX > close["outline_px"]
    assert far["outline_px_cameras"] == pytest.approx({"a": 20 / np.pi, "b": 20 / np.pi})
    assert "outline" in far["reasons"][0]
    assert "outline_px" not in quality_report(names, m, o, t, parts, m[None], o[None])


def test_the_schedule_compasses_stop_at_the_fits_budget(gl_session, model, rig, truth):
    """Fitter.compass_limit (set by fit() to keep the whole fit within FIT_BUDGET) cuts a
    schedule's compass short: the same compass from the same start spends hundreds of
    evaluations without it and no more than the limit allows with it."""
    masks = render(gl_session, model, rig, truth.vector)[0]
    start = truth.vector.copy()
    start[[DOF_INDEX["alpha3"], DOF_INDEX["alpha6"]]] += np.radians(25.0)
    with Evaluator(model, rig, scale=0.25, ctx=gl_session) as ev:
        ev.set_observed(masks)
        bounds = search_bounds(rig, masks, model)
        free = Fitter(ev, model, bounds, seed=0).run_stages((COMPASS,), start)
        fitter = Fitter(ev, model, bounds, seed=0)
        fitter.evaluations = 500  # as if the schedule's swarms had spent that much
        fitter.compass_limit = 560
        capped = fitter.run_stages((COMPASS,), start)
    assert free.evaluations > 150, free.evaluations
    assert capped.evaluations <= 61 and fitter.evaluations <= 561  # + the final counts
    assert free.cost < capped.cost  # it did stop early


def test_a_fit_between_poor_and_good_is_doubtful_and_warned_about(caplog):
    """quality_report: a mean IoU under POOR_MEAN_IOU is poor, one in [POOR_MEAN_IOU,
    DOUBTFUL_MEAN_IOU) doubtful (a weaker warning, never both), above it neither; the
    commands' warning line says which."""
    import logging

    from glpose.commands.fit import warn_if_poor
    from glpose.fitness import (
        DOUBTFUL_MEAN_IOU,
        POOR_MEAN_IOU,
        quality_report,
        quality_warning,
    )

    names, parts, t = ["a", "b"], ["torso"], np.array([1000, 1000])

    def report(target_iou):  # model = silhouette in size, overlap o: IoU = o / (2000 - o)
        o = np.full(2, round(2000 * target_iou / (1 + target_iou)))
        return quality_report(names, t, o, t, parts, t[None], o[None])

    good, doubtful, poor = (report(v) for v in (DOUBTFUL_MEAN_IOU + 0.01,
                                                (POOR_MEAN_IOU + DOUBTFUL_MEAN_IOU) / 2,
                                                POOR_MEAN_IOU - 0.01))
    assert good["score"] > DOUBTFUL_MEAN_IOU > doubtful["score"] > POOR_MEAN_IOU > poor["score"]
    assert (good["poor"], good["doubtful"], good["doubts"]) == (False, False, [])
    assert not doubtful["poor"] and doubtful["doubtful"] and "mean IoU" in doubtful["doubts"][0]
    assert poor["poor"] and not poor["doubtful"] and poor["doubts"] == []
    assert quality_warning(good) is None and quality_warning(None) is None
    assert "may be wrong" in quality_warning(doubtful)
    assert "looks poor" in quality_warning(poor)
    with caplog.at_level(logging.WARNING, logger="glpose"):
        warn_if_poor(doubtful, "frame 3: ")
    assert caplog.records[-1].getMessage().startswith("frame 3: the fit may be wrong (mean IoU")


def test_with_outlines_the_doubt_is_the_outlines_distance_not_the_iou():
    """quality_report with the silhouettes' outlines: a fit that is not poor is doubtful where
    its outlines lie more than DOUBTFUL_OUTLINE_PX apart on average, whatever its IoU (a
    slender silhouette's IoU is low under the same boundary damage), and poor beyond
    POOR_OUTLINE_PX; the mean IoU judges doubt only without outlines."""
    from glpose.fitness import (
        DOUBTFUL_MEAN_IOU,
        DOUBTFUL_OUTLINE_PX,
        POOR_MEAN_IOU,
        POOR_OUTLINE_PX,
        quality_report,
    )

    names, parts, t = ["a", "b"], ["torso"], np.array([1000, 1000])

    def report(px, overlap):  # the outline length that puts the outlines px apart
        outline = (2 * (1000 - overlap)) / px / (np.pi / 4)
        return quality_report(names, t, overlap, t, parts, t[None], overlap[None],
                              outline=outline)

    o = np.array([920, 920])  # model = silhouette in size: IoU 0.85, doubtful by the IoU alone
    assert POOR_MEAN_IOU <= 920 / 1080 < DOUBTFUL_MEAN_IOU
    slender = report(1.3, o)
    assert slender["outline_px"] == pytest.approx(1.3)
    assert not slender["poor"] and not slender["doubtful"]
    ragged = report((DOUBTFUL_OUTLINE_PX + POOR_OUTLINE_PX) / 2, o)
    assert not ragged["poor"] and ragged["doubtful"] and "outlines" in ragged["doubts"][0]
    assert report(POOR_OUTLINE_PX + 0.1, o)["poor"]
    plain = quality_report(names, t, o, t, parts, t[None], o[None])  # no outlines: the IoU
    assert plain["doubtful"] and "mean IoU" in plain["doubts"][0]


def test_residual_pieces_keep_a_limb_and_drop_the_boundary_noise():
    """residual_pieces: a band of boundary disagreement a pixel or two wide is opened away; a
    limb-sized piece of silhouette the model leaves out, or of model outside the silhouette,
    survives with its area as a share of the silhouette; ignored pixels are neither."""
    from glpose.fitness import RESIDUAL_OPEN_PX, residual_pieces

    rng = np.random.default_rng(3)
    body = np.zeros((120, 160), bool)
    body[20:100, 50:90] = True  # 3,200 pixels
    noisy = body.copy()
    for _ in range(4):  # a ragged outline: pixels flipped along the edges, one or two deep
        edge = body ^ cv2.erode(body.astype(np.uint8), np.ones((3, 3), np.uint8)).astype(bool)
        noisy[np.roll(edge, rng.integers(-1, 2), axis=int(rng.integers(0, 2)))] ^= (
            rng.random(edge.sum()) < 0.5)
    arm = np.zeros_like(body)
    arm[30:40, 90:130] = True  # 400 pixels, 10 wide
    scale = 0.5  # the opening's radius is then RESIDUAL_OPEN_PX / 2 pixels here
    assert max(1, round(RESIDUAL_OPEN_PX * scale)) < 5
    assert np.allclose(residual_pieces([noisy], [body], scale=scale), 0.0)
    (unexplained, outside), = residual_pieces([noisy], [body | arm], scale=scale)
    assert outside == 0.0 and abs(unexplained - 400 / 3600) < 0.02
    (unexplained, outside), = residual_pieces([noisy | arm], [body], scale=scale)
    assert unexplained == 0.0 and abs(outside - 400 / 3200) < 0.02
    assert np.allclose(residual_pieces([noisy], [body | arm], [arm], scale=scale), 0.0)
    # two pieces: the larger is the camera's figure
    small = np.zeros_like(body)
    small[105:115, 10:30] = True
    (unexplained, _), = residual_pieces([noisy], [body | arm | small], scale=scale)
    assert abs(unexplained - 400 / 3800) < 0.02


def test_a_fit_with_a_piece_left_over_is_doubtful():
    """quality_report with residual pieces: above DOUBTFUL_RESIDUAL_SHARE a fit that is not
    poor is doubtful, and the doubt names the piece and the camera; a poor fit stays poor."""
    from glpose.fitness import DOUBTFUL_RESIDUAL_SHARE, quality_report

    names, parts, t = ["a", "b"], ["torso"], np.array([1000, 1000])
    o = np.array([960, 960])  # IoU 0.92: not doubtful by the IoU

    def report(pieces, overlap=o):
        return quality_report(names, t, overlap, t, parts, t[None], overlap[None], pieces=pieces)

    clean = report([[0.0, 0.001], [0.002, 0.0]])
    assert not clean["doubtful"] and clean["residual_share"] == 0.002
    piece = report([[0.0, 0.001], [0.0, 2 * DOUBTFUL_RESIDUAL_SHARE]])
    assert piece["doubtful"] and not piece["poor"]
    assert piece["residual_camera"] == "b"
    assert piece["residual_kind"] == "model outside the silhouette"
    assert "camera b" in piece["doubts"][0] and "model outside" in piece["doubts"][0]
    poor = report([[0.3, 0.0], [0.0, 0.0]], overlap=np.array([700, 700]))
    assert poor["poor"] and not poor["doubtful"]
    assert "residual_share" not in report(None)
    none = report([[0.0, 0.0], [0.0, 0.0]])
    assert (none["residual_share"], none["residual_kind"], none["residual_camera"]) == (
        0.0, None, None)


def test_assess_finds_the_piece_a_bent_forearm_leaves(gl_session, model, rig, truth):
    """Fitter.assess: the true pose against its own damaged silhouettes leaves no piece; with
    a forearm bent 45 degrees from the truth, the forearm's piece is left over."""
    from glpose.fitness import DOUBTFUL_RESIDUAL_SHARE

    masks = render(gl_session, model, rig, truth.vector)[0]
    bent = truth.vector.copy()
    bent[DOF_INDEX["alpha7"]] += np.radians(45)
    with Evaluator(model, rig, scale=0.5, ctx=gl_session) as ev:
        ev.set_observed(masks)
        fitter = Fitter(ev, model, search_bounds(rig, masks, model), seed=0)
        good, bad = fitter.assess(truth.vector), fitter.assess(bent)
    assert good["residual_share"] < DOUBTFUL_RESIDUAL_SHARE / 2 and not good["doubtful"]
    assert bad["residual_share"] > 2 * DOUBTFUL_RESIDUAL_SHARE
    assert bad["poor"] or bad["doubtful"]


def test_the_arm_probe_moves_one_arm_its_distance_and_nothing_else(model, truth):
    """arm_probe_poses: each move carries the farthest of its arm's shoulder, elbow and wrist
    ARM_PROBE_MM away, leaves every other joint where it was, and the moves differ."""
    from glpose.fitness import ARM_PROBE_MM
    from glpose.fitting import ARM_PROBE_MOVES, arm_probe_poses

    J0 = model.joint_positions(truth.vector)
    probes = arm_probe_poses(model, truth.vector)
    assert [p.shape for p in probes] == [(ARM_PROBE_MOVES, len(DOF_NAMES))] * 2
    for side, moved in zip("lr", probes):
        away = 1000 * np.linalg.norm(model.joint_positions(moved) - J0, axis=-1)  # mm
        arm = [JOINT_INDEX[f"{side}_{j}"] for j in ("shoulder", "elbow", "wrist")]
        assert np.allclose(away[:, arm].max(axis=1), ARM_PROBE_MM, atol=0.1)
        rest = [j for j in range(away.shape[1]) if j not in arm]
        assert away[:, rest].max() < 1e-6
        assert len(np.unique(np.round(moved, 6), axis=0)) == ARM_PROBE_MOVES


def test_an_arm_one_camera_cannot_place_in_depth_has_little_slack(gl_session, model, rig, truth):
    """Fitter.arm_slack: in the studio's four cameras the true pose's arms are pinned (a move
    of ARM_PROBE_MM costs far more than DOUBTFUL_ARM_SLACK); seen by one camera alone, the
    right arm can move along that camera's rays at little cost, and with_arm_slack makes the
    fit doubtful, naming that arm (a poor fit stays poor, with no doubt added)."""
    from glpose.calibration import Rig
    from glpose.fitness import DOUBTFUL_ARM_SLACK, with_arm_slack

    masks = render(gl_session, model, rig, truth.vector)[0]
    bounds = search_bounds(rig, masks, model)
    slack = {}
    for cams in ((0, 1, 2, 3), (1,)):
        with Evaluator(model, Rig([rig[c] for c in cams], rig.up), scale=0.5,
                       ctx=gl_session) as ev:
            ev.set_observed([masks[c] for c in cams])
            fitter = Fitter(ev, model, bounds, seed=0)
            slack[cams] = fitter.arm_slack(truth.vector)
            quality = fitter.assess(truth.vector)
    assert min(slack[0, 1, 2, 3].values()) > 3 * DOUBTFUL_ARM_SLACK, slack
    assert slack[1,]["right"] < DOUBTFUL_ARM_SLACK < slack[1,]["left"], slack
    assert not quality["doubtful"] and not quality["poor"]  # the outlines alone see nothing
    judged = with_arm_slack(quality, slack[1,])
    assert judged["doubtful"] and len(judged["doubts"]) == 1 and "right arm" in judged["doubts"][0]
    assert judged["arm_slack"] == slack[1,] and "arm_slack" not in quality
    poor = with_arm_slack({**quality, "poor": True, "reasons": ["x"]}, slack[1,])
    assert poor["poor"] and not poor["doubtful"] and poor["doubts"] == []


@pytest.mark.parametrize("body", ["upper", "seated"])
def test_the_upper_body_keeps_the_probe_back_and_the_seated_body_probes_with_room_left(
        model, truth, body, monkeypatch):
    """Fitter._attempt: the upper body's search stops short of the budget by the probe's
    evaluations (1 + 2 x ARM_PROBE_MOVES) and every fit is probed; the seated body's search
    may spend them, and its fit is probed only where the budget still holds the probe."""
    from glpose.fitting import ARM_PROBE_MOVES, SEATED_FIT_BUDGET, FitResult

    seated = body == "seated"
    if seated:
        model = BodyModel(up=model.up, body="seated", max_level=1)
    budget, probe = (SEATED_FIT_BUDGET if seated else FIT_BUDGET), 1 + 2 * ARM_PROBE_MOVES
    closing = len(model.part_names) + 2 + (0 if seated else probe)
    seen = {}

    def run_stages(self, stages, start_pose, batched=True, fitted=()):
        seen["limit"] = self.compass_limit
        self.evaluations += seen["spend"]
        return FitResult(np.zeros(model.n_dof), 0.5, evaluations=seen["spend"])

    def arm_slack(self, pose):
        self.evaluations += probe
        return {"left": 0.5, "right": 0.05}

    monkeypatch.setattr(Fitter, "run_stages", run_stages)
    monkeypatch.setattr(Fitter, "arm_slack", arm_slack)
    monkeypatch.setattr(Fitter, "assess", lambda self, pose: {
        "poor": False, "doubtful": False, "doubts": [], "reasons": []})
    bounds = np.stack([np.full(model.n_dof, -1.0), np.full(model.n_dof, 1.0)])
    for spend, probed in ((budget - closing, not seated), (budget - closing - probe, True)):
        fitter = Fitter(None, model, bounds, restart_budget=0)
        seen["spend"] = spend
        fit = fitter._attempt((), None, True)
        assert seen["limit"] == budget - closing
        assert ("arm_slack" in fit.quality) == probed and fit.quality["doubtful"] == probed
        assert fit.evaluations == fitter.evaluations <= budget


def test_a_fit_facing_backwards_is_turned_round(gl_session, model, rig, truth):
    """turned_round turns the torso half round with each limb where the other side's was and
    the head top where it was; recover() tries it first on a poor fit, and a fit facing
    backwards (the truth turned round) comes back to the truth."""
    from glpose.fitting import BETA0, FIT_BUDGET, FitResult, turned_round, wrap_angle

    masks = render(gl_session, model, rig, truth.vector, noise=1.0)[0]
    J = model.joint_positions(truth.vector)
    with Evaluator(model, rig, scale=0.25, ctx=gl_session) as ev:
        ev.set_observed(masks)
        bounds = search_bounds(rig, masks, model)
        # facing backwards (hands in front of the truth's torso are behind this one's: its
        # shoulders cannot reach them all, so it is a pose a fit could settle in, not the truth)
        back = turned_round(model, truth.vector, bounds)
        assert abs(wrap_angle(back[BETA0] - truth.vector[BETA0])) == pytest.approx(np.pi)
        Jb = model.joint_positions(back)
        front = turned_round(model, back, bounds)  # those limbs are reachable from the front
        Jf = model.joint_positions(front)
        assert abs(wrap_angle(front[BETA0] - truth.vector[BETA0])) < 1e-9
        for a, b in (("l_elbow", "r_elbow"), ("l_wrist", "r_wrist"), ("head_top", "head_top")):
            assert np.linalg.norm(Jf[JOINT_INDEX[a]] - Jb[JOINT_INDEX[b]]) < 0.03
            assert np.linalg.norm(Jf[JOINT_INDEX[b]] - Jb[JOINT_INDEX[a]]) < 0.03
        fitter = Fitter(ev, model, bounds, seed=5, hull=SilhouetteTest(rig, masks))
        bad = fitter.assess(back)
        assert bad["poor"]
        cost = float(fitter.costs(back[None], PART_NAMES)[0])
        # as a fit near the end of its budget: no room to fit the arms again first
        fit = fitter.recover(FitResult(back.copy(), cost, quality=bad,
                                       evaluations=FIT_BUDGET - 1000))
    assert fit.restarts[0]["turned"] and fit.restarts[0]["kept"] and fit.cost < cost
    assert abs(np.degrees(wrap_angle(fit.pose[BETA0] - truth.vector[BETA0]))) < 15.0
    assert mpjpe(model.joint_positions(fit.pose), J)[0] < 40.0  # mm


def test_a_turned_fit_given_up_has_its_arms_screened_on_the_turned_torso(
        gl_session, model, rig, truth, monkeypatch):
    """Where the turned fit's probe is not kept (its arms, moved to where the wrong torso's
    were, cost more than the fit), recover() screens both arms again on the turned torso
    (its torso moves polished with the hands held first), and that faces the right way. The
    fit here faces backwards with its arms fitted to that torso; the probe is made to give up
    (TURNED_PROMISING 1.0 and the fit's cost given as twice the truth's)."""
    from glpose import fitting
    from glpose.fitting import ARMS, BETA0, FIT_BUDGET, FitResult, turned_round, wrap_angle

    monkeypatch.setattr(fitting, "TURNED_PROMISING", 1.0)
    masks = render(gl_session, model, rig, truth.vector, noise=1.0)[0]
    with Evaluator(model, rig, scale=0.25, ctx=gl_session) as ev:
        ev.set_observed(masks)
        bounds = search_bounds(rig, masks, model)
        fitter = Fitter(ev, model, bounds, seed=5, hull=SilhouetteTest(rig, masks))
        back = turned_round(model, truth.vector, bounds)
        back, _, _, _, _ = fitter._limb_screen(back, np.inf, ARMS, lambda: 1500)
        quality = fitter.assess(back)
        assert quality["poor"]
        cost = 2 * float(fitter.costs(truth.vector[None], PART_NAMES)[0])
        evals0 = fitter.evaluations
        fit = fitter.recover(FitResult(back.copy(), cost, quality=quality,
                                       evaluations=FIT_BUDGET - 1500))
    probe, screen = fit.restarts[:2]
    assert probe["turned"] and not probe["kept"] and not probe.get("screened")
    assert screen["turned"] and screen["screened"] and screen["kept"]
    assert fit.cost < cost and fitter.evaluations - evals0 <= 1500
    assert abs(np.degrees(wrap_angle(fit.pose[BETA0] - truth.vector[BETA0]))) < 15.0
    assert mpjpe(model.joint_positions(fit.pose), model.joint_positions(truth.vector))[0] < 30


def test_a_torso_a_quarter_off_is_swept_back(gl_session, model, rig, truth):
    """A poor fit whose torso faces a quarter round from the truth, its arms fitted to that
    torso, is brought back by recover()'s torso sweep: the torso turned by each of
    SWEEP_TURNS, both arms screened on each, the fittest polished. The sweep is logged and
    kept, the recovery stays within its budget, and the pose comes back to the truth."""
    from glpose.fitting import ARMS, BETA0, FIT_BUDGET, FitResult, turned_round, wrap_angle

    masks = render(gl_session, model, rig, truth.vector, noise=1.0)[0]
    with hull_fitter(gl_session, model, rig, masks, seed=5) as fitter:
        off = turned_round(model, truth.vector, fitter.bounds, np.pi / 2)
        off, cost, _, _, _ = fitter._limb_screen(off, np.inf, ARMS, lambda: 1500)
        quality = fitter.assess(off)
        assert quality["poor"]
        evals0 = fitter.evaluations
        fit = fitter.recover(FitResult(off.copy(), cost, quality=quality,
                                       evaluations=FIT_BUDGET - 2500))
    swept = [r for r in fit.restarts if r.get("sweep")]
    assert len(swept) == 1 and swept[0]["kept"]
    assert fit.cost < cost and fitter.evaluations - evals0 <= 2500
    assert abs(np.degrees(wrap_angle(fit.pose[BETA0] - truth.vector[BETA0]))) < 15.0
    assert mpjpe(model.joint_positions(fit.pose), model.joint_positions(truth.vector))[0] < 30


def test_the_sweep_screen_scores_each_torso_with_both_arms_at_their_best(gl_session, model,
                                                                        rig, truth):
    """The torso sweep's screen with ``pairs`` (_limbs_paired): the right torso carrying both
    arms wrong (as the arms fitted to another torso are), set against a torso a quarter round
    off with its arms fitted to it. Every screened candidate of one arm still carries the other
    arm wrong, and with the same random draws the screen without pairs keeps the decoy; scored
    with both arms at their best candidates together, the right torso wins and returns a pose
    near the truth, cheaper than that."""
    from glpose.fitting import ARMS, turned_round

    masks = render(gl_session, model, rig, truth.vector, noise=1.0)[0]
    with hull_fitter(gl_session, model, rig, masks, seed=3) as fitter:
        decoy = turned_round(model, truth.vector, fitter.bounds, np.pi / 2)
        decoy = fitter._limb_screen(decoy, np.inf, ARMS, lambda: 1500)[0]
        right = left_arm_swung_out(truth.vector)
        right[DOF_INDEX["alpha6"]] += np.radians(100)  # the right arm swung out as well
        right[DOF_INDEX["gamma6"]] -= np.radians(40)
        state = fitter.rng.bit_generator.state
        alone = fitter._limb_screen(decoy, np.inf, ARMS, lambda: 0, 10, [right])
        fitter.rng.bit_generator.state = state
        paired = fitter._limb_screen(decoy, np.inf, ARMS, lambda: 0, 10, [right], pairs=True)
    pose, cost, _, moved, h = paired
    assert alone[4] == 0
    assert h == 1 and set(moved) == set(PART_NAMES)
    assert cost < alone[1]
    assert mpjpe(model.joint_positions(pose), model.joint_positions(truth.vector))[0] < 50


def test_the_turned_fit_reaches_a_raised_arm_through_the_other_euler_solution(model, truth):
    """Turned round, the left arm takes the right arm's angles and is re-solved to put its
    elbow and wrist where the right's were; for an arm raised forward that needs the other
    Euler solution (euler_twin), which the angles as they are cannot reach within the twist's
    bounds (from them alone the elbow and wrist ended 124 and 163 mm off)."""
    from glpose.fitting import turned_round

    pose = truth.vector.copy()
    d = [DOF_INDEX[n] for n in ("alpha6", "gamma6", "beta6", "alpha7")]
    pose[d] = np.radians([151, 41, 37, 54])
    bounds = dof_bounds(pose[:3] - 1, pose[:3] + 1)
    turned = turned_round(model, pose, bounds)
    J, Jt = model.joint_positions(pose), model.joint_positions(turned)
    for a, b in (("l_elbow", "r_elbow"), ("l_wrist", "r_wrist")):
        assert np.linalg.norm(Jt[JOINT_INDEX[a]] - J[JOINT_INDEX[b]]) < 0.015
    # the left shoulder is in the other solution of the right one's angles it started from
    assert abs(np.degrees(turned[DOF_INDEX["alpha3"]]) - 151) > 90


def test_a_quarter_turn_keeps_each_limb_where_it_was(model, truth):
    """turned_round by a quarter turn turns the torso by 90 degrees and re-solves each arm to
    bring its own elbow and wrist back towards where they were (no side swap: that is the half
    turn's), as near as the turned shoulder lets them: much nearer than the torso turned with
    the arms' angles as they were; the head top kept."""
    from glpose.fitting import BETA0, turned_round, wrap_angle

    bounds = dof_bounds(truth.vector[:3] - 1, truth.vector[:3] + 1)
    J = model.joint_positions(truth.vector)
    for turn in (np.pi / 2, -np.pi / 2):
        turned = turned_round(model, truth.vector, bounds, turn)
        assert wrap_angle(turned[BETA0] - truth.vector[BETA0]) == pytest.approx(turn)
        rigid = truth.vector.copy()
        rigid[BETA0] = turned[BETA0]
        moved = np.linalg.norm(model.joint_positions(turned) - J, axis=1)
        swung = np.linalg.norm(model.joint_positions(rigid) - J, axis=1)
        assert moved[JOINT_INDEX["head_top"]] < 0.02
        hands = [JOINT_INDEX[j] for j in ("l_elbow", "l_wrist", "r_elbow", "r_wrist")]
        assert moved[hands].sum() < 0.5 * swung[hands].sum()


def test_the_facing_scan_turns_a_torso_a_quarter_off_back(gl_session, model, rig, truth):
    """A first hypothesis facing a quarter round off (the truth turned by 90 degrees, its
    limbs re-solved where they were): the mirrored hypothesis would face a quarter off the
    other way, the facing scan's (Fitter._facing_scan) faces the truth, costs less, and the
    beam keeps it over the first."""
    from glpose.fitting import BETA0, HYPOTHESIS_COMPASS, FitResult, turned_round, wrap_angle

    masks = render(gl_session, model, rig, truth.vector, noise=1.0)[0]
    with Evaluator(model, rig, scale=0.25, ctx=gl_session) as ev:
        ev.set_observed(masks)
        bounds = search_bounds(rig, masks, model)
        off = turned_round(model, truth.vector, bounds, np.pi / 2)
        fitter = Fitter(ev, model, bounds, seed=2, hull=SilhouetteTest(rig, masks))
        cost = float(fitter.costs(off[None], PART_NAMES)[0])
        evals0 = fitter.evaluations
        other = fitter._facing_scan(FitResult(off, cost), HYPOTHESIS_COMPASS)
    assert other.cost < cost
    assert other.evaluations == fitter.evaluations - evals0 < 1500
    assert abs(np.degrees(wrap_angle(other.pose[BETA0] - truth.vector[BETA0]))) < 20.0
    assert mpjpe(model.joint_positions(other.pose), model.joint_positions(truth.vector))[0] < 60


@contextmanager
def hull_fitter(gl_session, model, rig, masks, seed):
    """A Fitter with the visual hull of ``masks`` (``seed``), on an evaluator at a quarter
    of the resolution that observes them."""
    with Evaluator(model, rig, scale=0.25, ctx=gl_session) as ev:
        ev.set_observed(masks)
        yield Fitter(ev, model, search_bounds(rig, masks, model), seed=seed,
                     hull=SilhouetteTest(rig, masks))


def left_arm_swung_out(truth):
    """``truth`` (D,) with the left upper arm swung 100 degrees forward and 40 out: an arm
    outside the silhouettes, the rest of the body right."""
    wrong = truth.copy()
    wrong[DOF_INDEX["alpha3"]] += np.radians(100)
    wrong[DOF_INDEX["gamma3"]] += np.radians(40)
    return wrong


def test_a_failing_arm_is_flagged_and_restarted(gl_session, model, rig, truth):
    """A fit whose left arm points away from the silhouettes is poor by its own quality
    figure; recover() fits that arm again (and only that arm) and puts it back."""
    masks = render(gl_session, model, rig, truth.vector, noise=1.0)[0]
    wrong = left_arm_swung_out(truth.vector)
    with hull_fitter(gl_session, model, rig, masks, seed=5) as fitter:
        good = fitter.assess(truth.vector)
        assert not good["poor"] and good["score"] > 0.85
        bad = fitter.assess(wrong)
        assert bad["poor"] and bad["parts"]["left_upper_arm"] < 0.7
        assert bad["parts"]["right_upper_arm"] > 0.9
        cost = float(fitter.costs(wrong[None], PART_NAMES)[0])
        from glpose.fitting import FitResult

        fit = fitter.recover(FitResult(wrong.copy(), cost, quality=bad))
    # with the budget for both, the arm first; then the fit is no longer poor and is not
    # turned round
    assert not any(r.get("turned") for r in fit.restarts)
    assert [r["parts"] for r in fit.restarts][0] == ["left_lower_arm", "left_upper_arm"]
    assert fit.restarts[0]["kept"] and fit.cost < cost
    assert not fit.quality["poor"]
    assert fit.evaluations <= fitter.restart_budget
    joints = model.joint_positions(fit.pose)
    want = model.joint_positions(truth.vector)
    for name in ("l_elbow", "l_wrist"):
        assert np.linalg.norm(joints[JOINT_INDEX[name]] - want[JOINT_INDEX[name]]) < 0.05
    right = [DOF_INDEX[n] for n in ("alpha6", "gamma6", "beta6", "alpha7")]
    assert np.allclose(fit.pose[right], wrong[right])  # the good arm was left alone


def test_a_doubtful_fit_is_recovered_too_and_keeps_no_poor_pose(gl_session, model, rig, truth):
    """recover(doubtful=True), which a fit doubtful after its polish gets (Fitter._attempt):
    the same restarts as for a poor fit, while the fit is poor or doubtful, and a pose kept
    only if it is not poor. Here the left arm swung out of the silhouettes with its quality
    report marked doubtful rather than poor (the near misses random rigs leave are doubtful
    and not poor): recover() alone does nothing with it, recover(doubtful=True) puts the arm
    back within 5 cm and leaves a fit that is neither."""
    from glpose.fitting import FitResult

    masks = render(gl_session, model, rig, truth.vector, noise=1.0)[0]
    wrong = left_arm_swung_out(truth.vector)
    with hull_fitter(gl_session, model, rig, masks, seed=5) as fitter:
        doubtful = dict(fitter.assess(wrong), poor=False, doubtful=True)
        cost = float(fitter.costs(wrong[None], PART_NAMES)[0])
        evals0 = fitter.evaluations
        fit = fitter.recover(FitResult(wrong.copy(), cost, quality=dict(doubtful)))
        assert fit.restarts == [] and fitter.evaluations == evals0  # poor fits only
        fit = fitter.recover(FitResult(wrong.copy(), cost, quality=dict(doubtful)),
                             doubtful=True)
    kept = [r for r in fit.restarts if r["kept"]]
    assert kept and kept[0]["parts"] == ["left_lower_arm", "left_upper_arm"]
    assert fit.cost < cost and not fit.quality["poor"] and not fit.quality["doubtful"]
    assert all(not r.get("poor") for r in kept)
    joints = model.joint_positions(fit.pose)
    want = model.joint_positions(truth.vector)
    for name in ("l_elbow", "l_wrist"):
        assert np.linalg.norm(joints[JOINT_INDEX[name]] - want[JOINT_INDEX[name]]) < 0.05


def _screen_swung_arms(gl_session, model, rig, truth, swings_deg, *preselect):
    """Both arms screened again (Fitter._limb_screen, a budget of 1,500) from the true pose
    with the DOF in ``swings_deg`` moved by so many degrees, against the true pose's masks:
    the swung pose, its cost, the evaluations spent and what _limb_screen returned."""
    from glpose.fitting import ARMS

    masks = render(gl_session, model, rig, truth.vector, noise=1.0)[0]
    wrong = truth.vector.copy()
    for name, degrees in swings_deg.items():
        wrong[DOF_INDEX[name]] += np.radians(degrees)
    with hull_fitter(gl_session, model, rig, masks, seed=4) as fitter:
        before = float(fitter.costs(wrong[None], PART_NAMES)[0])
        evals0 = fitter.evaluations
        out = fitter._limb_screen(wrong, before, ARMS, lambda: 1500, *preselect)
    return wrong, before, fitter.evaluations - evals0, out


@pytest.mark.parametrize("preselect", ["usual", "least"])
def test_the_limb_screen_fits_the_arm_that_is_wrong(gl_session, model, rig, truth, preselect):
    """Screened together, the arms' candidates pick the arm that is wrong by what the
    fitness finds for it, not by which arm the quality figure singles out: with the right
    arm swung away (its elbow and wrist off), _limb_screen moves the right arm back to within
    5 cm and leaves the left arm as it was; with the usual screen and with the smallest a
    short budget allows (LIMB_PRESELECT_MIN candidates per arm)."""
    from glpose.fitting import (
        ARMS,
        LIMB_CHAINS,
        LIMB_PRESELECT,
        LIMB_PRESELECT_MIN,
        LIMB_STARTS,
        limb_restart_estimate,
    )

    preselect = {"usual": LIMB_PRESELECT, "least": LIMB_PRESELECT_MIN}[preselect]

    wrong, before, spent, (pose, cost, records, moved, _) = _screen_swung_arms(
        gl_session, model, rig, truth, {"alpha6": -80, "alpha7": 60}, preselect)
    assert moved == ARMS[1] and cost < before
    # each compass may pass its cap by one batch of its arm's 8 moves (2 * 8 + 1)
    assert spent <= limb_restart_estimate(2) + LIMB_STARTS * 17
    assert cost == pytest.approx(min(r.best_cost for r in records))
    joints, want = model.joint_positions(pose), model.joint_positions(truth.vector)
    for name in ("r_elbow", "r_wrist"):
        assert np.linalg.norm(joints[JOINT_INDEX[name]] - want[JOINT_INDEX[name]]) < 0.05
    left = [DOF_INDEX[n] for n in LIMB_CHAINS[ARMS[0]][0]]
    assert np.array_equal(pose[left], wrong[left])


def test_the_limb_screen_puts_back_both_arms_that_are_wrong(gl_session, model, rig, truth):
    """With both arms swung away, each arm's compass finds its own arm again, and the two
    gains are kept together (one evaluation more), not only the larger: _limb_screen moves
    both elbows and wrists back to within 5 cm in one call. With only the best limb kept (as
    before), the other arm stays where it was swung."""
    from glpose.fitting import ARMS, LIMB_STARTS, limb_restart_estimate

    _, before, spent, (pose, cost, records, moved, _) = _screen_swung_arms(
        gl_session, model, rig, truth, {"alpha3": 100, "gamma3": 40, "alpha6": -80,
                                        "alpha7": 60})
    assert sorted(moved) == sorted(ARMS[0] + ARMS[1]) and cost < before
    assert records[-1].stage == "restart limbs together" and cost == records[-1].best_cost
    assert cost < min(r.best_cost for r in records[:-1])  # better than either arm alone
    assert spent <= limb_restart_estimate(2) + LIMB_STARTS * 17
    joints, want = model.joint_positions(pose), model.joint_positions(truth.vector)
    for name in ("l_elbow", "l_wrist", "r_elbow", "r_wrist"):
        assert np.linalg.norm(joints[JOINT_INDEX[name]] - want[JOINT_INDEX[name]]) < 0.05


def test_a_short_budget_screens_fewer_limb_candidates():
    """limb_preselect: the usual LIMB_PRESELECT per limb where the budget holds it and a
    compass, fewer where it is short (a poor fit left with 250-400 evaluations after its
    turned fit), none below LIMB_PRESELECT_MIN; never more than the budget."""
    from glpose.fitting import (
        LIMB_PRESELECT,
        LIMB_PRESELECT_MIN,
        RESTART_COMPASS_MIN,
        limb_preselect,
    )

    full = 2 * (1 + LIMB_PRESELECT) + RESTART_COMPASS_MIN
    assert limb_preselect(full, 2) == LIMB_PRESELECT
    assert limb_preselect(full + 1000, 2) == LIMB_PRESELECT
    assert limb_preselect(full - 1, 2) == LIMB_PRESELECT - 1
    assert limb_preselect(300, 2) == 99 and limb_preselect(300, 1) == LIMB_PRESELECT
    least = 2 * (1 + LIMB_PRESELECT_MIN) + RESTART_COMPASS_MIN
    assert limb_preselect(least, 2) == LIMB_PRESELECT_MIN
    assert limb_preselect(least - 1, 2) == 0 and limb_preselect(0, 2) == 0
    for left in range(0, 800, 7):
        for n in (1, 2, 4):
            p = limb_preselect(left, n)
            assert p == 0 or n * (1 + p) + RESTART_COMPASS_MIN <= left


def test_a_poor_fit_tries_the_facing_the_beam_did_not_keep(gl_session, model, rig, truth,
                                                           monkeypatch):
    """A poor fit whose torso faces backwards, with the budget for everything: after the arm
    restarts (which cannot turn the torso), recover() turns the fit round (kept: it faces
    the right way), then polishes the beam's other hypothesis (a rough pose facing the
    right way) with the compass and keeps it, for its lower cost. The torso sweep, which
    turns this fit round before the turned fit does (test_a_torso_a_quarter_off_is_swept_back),
    is left out by a SWEEP_MIN no budget holds."""
    from glpose import fitting
    from glpose.fitting import FitResult

    monkeypatch.setattr(fitting, "SWEEP_MIN", 10 ** 9)

    masks = render(gl_session, model, rig, truth.vector, noise=1.0)[0]
    beta0 = DOF_INDEX["beta0"]
    wrong = truth.vector.copy()
    wrong[beta0] = np.angle(np.exp(1j * (wrong[beta0] + np.pi)))
    rough = truth.vector.copy()
    for name, degrees in (("beta0", 12), ("alpha3", -15), ("alpha6", 12), ("alpha4", 15)):
        rough[DOF_INDEX[name]] += np.radians(degrees)
    with Evaluator(model, rig, scale=0.25, ctx=gl_session) as ev:
        ev.set_observed(masks)
        fitter = Fitter(ev, model, search_bounds(rig, masks, model), seed=2,
                        hull=SilhouetteTest(rig, masks), restart_budget=5000)
        bad = fitter.assess(wrong)
        assert bad["poor"]
        cost = float(fitter.costs(wrong[None], PART_NAMES)[0])
        fit = fitter.recover(FitResult(wrong.copy(), cost, quality=bad, alternatives=[rough]))
    *arms, turned, facing = fit.restarts  # the arms first, then turned, the other facing last
    assert arms and all("facing_deg" not in r for r in arms)
    facing_deg = np.degrees(truth.vector[beta0])
    assert turned.get("turned") and turned["kept"] and abs(turned["facing_deg"] - facing_deg) < 20
    assert "facing_deg" in facing and not facing.get("turned")
    assert facing["kept"] and facing["cost_after"] < turned["cost_after"] < cost
    assert not fit.quality["poor"]
    turn = np.degrees(np.angle(np.exp(1j * (fit.pose[beta0] - truth.vector[beta0]))))
    assert abs(turn) < 8
    error, per_joint = mpjpe(model.joint_positions(fit.pose), model.joint_positions(truth.vector))
    assert error < 20, per_joint


def test_a_fit_still_poor_is_fitted_again_and_the_cheapest_attempt_kept(model, truth,
                                                                        monkeypatch):
    """Fitter.fit with attempts: an attempt that stays poor is followed by another from
    scratch (drawn from the Fitter's random state, not repeated), up to ``attempts`` in all;
    it stops at the first attempt that is not poor, keeps the cheapest, and reports every
    attempt and all their evaluations. attempts=1 runs one attempt whatever its quality."""
    from glpose.fitting import FitResult

    def scripted(costs_poor):
        calls = []

        def attempt(self, stages, start_pose, batched):
            cost, poor = costs_poor[len(calls)]
            calls.append(self.rng.random())  # what a fresh screen would draw
            self.evaluations += 100
            return FitResult(truth.vector + cost, cost, evaluations=100,
                             quality={"poor": poor})
        return attempt, calls

    bounds = dof_bounds(np.full(3, -1.0), np.full(3, 1.0))

    def fit(attempts, script):
        attempt, calls = scripted(script)
        monkeypatch.setattr(Fitter, "_attempt", attempt)
        fitter = Fitter(None, model, bounds, seed=1, attempts=attempts)
        return fitter.fit(), calls

    out, calls = fit(3, [(0.9, True), (0.5, True), (0.7, True)])  # all poor: all three
    assert [a["cost"] for a in out.attempts] == [0.9, 0.5, 0.7]
    assert out.cost == 0.5 and [a["kept"] for a in out.attempts] == [False, True, False]
    assert np.allclose(out.pose, truth.vector + 0.5) and out.evaluations == 300
    assert len(set(calls)) == 3  # each attempt drew afresh
    out, calls = fit(3, [(0.9, True), (0.95, False), (0.1, False)])  # stops when not poor
    assert len(out.attempts) == 2 and out.cost == 0.9 and out.evaluations == 200
    out, calls = fit(1, [(0.9, True), (0.1, False)])  # the default: one attempt
    assert len(out.attempts) == 1 and out.cost == 0.9 and out.evaluations == 100
    with pytest.raises(ValueError, match="attempts"):
        Fitter(None, model, bounds, attempts=0)


def test_a_limb_restart_fits_its_own_budget():
    """What a restart of one limb may spend (each limb's residual render and preselection,
    the compasses from its starts: limb_restart_estimate) fits with the turned fit and the
    other facing's compass within RESTART_BUDGET, and after a typical fit (6,400-6,900
    evaluations on random rigs; the seated body's about 10,000) within FIT_BUDGET
    (SEATED_FIT_BUDGET); a compass from each start is worth running."""
    from glpose.fitting import (
        FACING_COMPASS_MIN,
        FIT_BUDGET,
        LIMB_COMPASS,
        LIMB_PRESELECT,
        LIMB_STARTS,
        RESTART_BUDGET,
        RESTART_COMPASS_MIN,
        SEATED_FIT_BUDGET,
        TURNED_BUDGET,
        limb_restart_estimate,
    )

    arms, limbs = limb_restart_estimate(2), limb_restart_estimate(4)
    assert arms == 2 * (1 + LIMB_PRESELECT) + LIMB_STARTS * LIMB_COMPASS + 1  # + together
    assert limbs - arms == 2 * (1 + LIMB_PRESELECT)
    assert limb_restart_estimate(4, together=False) == limbs - 1  # the seated body's
    assert arms + TURNED_BUDGET + FACING_COMPASS_MIN <= RESTART_BUDGET
    assert limbs + TURNED_BUDGET <= RESTART_BUDGET
    assert 6900 + arms <= FIT_BUDGET
    assert 10000 + limbs <= SEATED_FIT_BUDGET
    assert LIMB_COMPASS >= RESTART_COMPASS_MIN


def test_a_screen_without_a_hull_is_an_error_not_a_silent_no_op(model, truth):
    from glpose.tracking import TRACK_STAGES

    bounds = dof_bounds(truth.vector[:3] - 0.1, truth.vector[:3] + 0.1)
    screened = next(s for s in HIERARCHICAL if s.screen)
    with pytest.raises(ValueError, match="no hull"):
        Fitter(None, model, bounds).run_stages((screened,), truth.vector)
    # the tracker's local stages fit around the previous pose without screens
    assert all(s.screen == 0 and s.preselect == 0 for s in TRACK_STAGES)


def test_a_ghost_blob_above_the_head_does_not_lift_the_root_box(gl_session, model, rig, truth):
    """Few cameras leave visual-hull "ghosts": blobs apart from the body that every view
    explains. A 6 cm cube 0.25 m above the head, drawn into every silhouette, is such a
    ghost; the root box comes from the body's connected hull and still holds the waist."""
    from glpose.hull import largest_component, splat, visual_hull

    masks = render(gl_session, model, rig, truth.vector, noise=0.0)[0]
    head = model.joint_positions(truth.vector)[JOINT_INDEX["head_top"]]
    ghost = head + np.array([0.0, 0.0, 0.25]) + 0.03 * np.array(
        [[i, j, k] for i in (0, 1) for j in (0, 1) for k in (0, 1)], float)
    haunted = [m | splat(c, ghost, 0.03, m.shape) for m, c in zip(masks, rig)]
    hull = visual_hull(rig, haunted)
    assert hull[:, 2].max() > head[2] + 0.2  # the ghost is in the hull ...
    body = largest_component(hull)
    assert body[:, 2].max() < head[2] + 0.1  # ... and not in its largest part
    lo, hi = root_bounds(rig, haunted, model.shape, rig.up)
    assert np.all(truth.vector[:3] >= lo) and np.all(truth.vector[:3] <= hi)
    assert hi[2] - lo[2] < 0.45


@pytest.mark.parametrize("body", ["upper", "seated"])
def test_compass_moves_placed_together_equal_one_at_a_time(body):
    """Fitter._place_many solves the holds of the compass's moves that share one in a single
    hold_joints call: every pose must be bit for bit what _place gives for its move alone,
    and what hold_joints gives for that move's poses alone."""
    from glpose.fitting import SEATED_COMPASS, hold_joints
    from glpose.skeleton import dof_bounds

    model = BodyModel(body=body, max_level=1)
    bounds = dof_bounds(np.zeros(3), np.ones(3), skeleton=model.skeleton)
    fitter = Fitter(None, model, bounds)
    moves = (COMPASS if body == "upper" else SEATED_COMPASS).moves
    assert len({(m.hold, m.hold_by) for m in moves if m.hold}) < sum(bool(m.hold) for m in moves)
    rng = np.random.default_rng(3)
    for _ in range(3):
        pose = rng.uniform(bounds[0], bounds[1])
        tried = [(m, rng.uniform(-0.5, 0.5, (2, 1))) for m in moves]
        together = fitter._place_many(tried, pose)
        for (move, x), poses in zip(tried, together):
            assert np.array_equal(poses, fitter._place(move, pose, x)), move.name
            alone = np.repeat(pose[None], len(x), axis=0)
            alone[:, [model.skeleton.dof_index[n] for n in move.dofs]] = x
            if move.hold:
                joints = [model.skeleton.joint_index[j] for j in move.hold]
                alone = hold_joints(model, alone, joints, model.joint_positions(pose)[joints],
                                    [model.skeleton.dof_index[n] for n in move.hold_by], bounds)
            assert np.array_equal(poses, alone), move.name
