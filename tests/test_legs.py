"""The seated body: the legs' skeleton (joints 12-17, DOF 20-27) and skin, beyond the paper."""

import json

import numpy as np
import pytest
import trimesh

from glpose.body import ALL_PARTS, LEG_PARTS, PART_NAMES, BodyModel, apply_visibility
from glpose.errors import InputError
from glpose.shape import SubjectShape
from glpose.skeleton import (
    DOF_NAMES,
    LEG_DOF_NAMES,
    SEATED,
    UPPER,
    Pose,
    dof_bounds,
    forward_kinematics,
    neutral_seated_pose,
    skeleton_for,
)

SHAPE = SubjectShape()
J = SEATED.joint_index
FORWARD = np.array([0.0, -1.0, 0.0])  # the z-up world's facing direction at beta0 = 0


@pytest.fixture(scope="module")
def seated():
    return BodyModel(body="seated")


def random_seated(rng, n):
    b = dof_bounds([-1, -1, 0], [1, 1, 2], SEATED)
    return rng.uniform(b[0], b[1], size=(n, SEATED.n_dof))


def joints(**dof):
    pose = Pose.zeros(SEATED)
    for k, v in dof.items():
        pose[k] = v
    return forward_kinematics(pose.vector, SHAPE)[1]


def test_the_legs_extend_the_papers_skeleton_without_renumbering_it():
    assert SEATED.dof_names[:20] == DOF_NAMES and SEATED.dof_names[20:] == LEG_DOF_NAMES
    assert SEATED.joint_names[:12] == UPPER.joint_names and SEATED.n_joints == 18
    assert skeleton_for(20) is UPPER and skeleton_for(28) is SEATED
    with pytest.raises(ValueError, match="20 or 28 DOF"):
        skeleton_for(21)
    rng = np.random.default_rng(5)
    poses = random_seated(rng, 20)
    T_seated, X_seated = forward_kinematics(poses, SHAPE)
    T_upper, X_upper = forward_kinematics(poses[:, :20], SHAPE)
    assert T_seated.shape == (20, 18, 4, 4) and T_upper.shape == (20, 12, 4, 4)
    np.testing.assert_array_equal(T_seated[:, :12], T_upper)  # the legs change nothing above
    # bones keep their lengths in any pose
    for child, parent, length in (("l_knee", "l_hip", SHAPE.thigh_length),
                                  ("r_ankle", "r_knee", SHAPE.shank_length)):
        np.testing.assert_allclose(np.linalg.norm(X_seated[:, J[child]] - X_seated[:, J[parent]],
                                                  axis=1), length)
    np.testing.assert_allclose(np.linalg.norm(X_seated[:, J["l_hip"]] - X_seated[:, J["r_hip"]],
                                              axis=1), SHAPE.hip_width)


def test_leg_dof_semantics():
    zero = joints()
    # at rest the legs hang straight down below the hips, the left one at +x
    np.testing.assert_allclose(zero[J["l_ankle"]] - zero[J["l_hip"]],
                               [0, 0, -SHAPE.thigh_length - SHAPE.shank_length], atol=1e-12)
    assert zero[J["l_hip"]][0] == pytest.approx(SHAPE.hip_width / 2)
    assert zero[J["l_hip"]][2] == pytest.approx(-SHAPE.hip_drop)
    # hip flexion brings the thigh forward; knee flexion swings the shank back under it
    sitting = joints(alpha8=90, alpha9=90)
    np.testing.assert_allclose(sitting[J["l_knee"]] - sitting[J["l_hip"]],
                               SHAPE.thigh_length * FORWARD, atol=1e-12)
    np.testing.assert_allclose(sitting[J["l_ankle"]] - sitting[J["l_knee"]],
                               [0, 0, -SHAPE.shank_length], atol=1e-12)
    # abduction takes each knee out to its own side
    assert joints(gamma8=30)[J["l_knee"]][0] > zero[J["l_knee"]][0] + 0.15
    assert joints(gamma10=30)[J["r_knee"]][0] < zero[J["r_knee"]][0] - 0.15
    # internal rotation turns the thigh about itself, its front inwards: the knee stays, and
    # a shank bent back under the knee swings out (as in a clinician's seated test)
    bent = joints(alpha9=90)
    turned = joints(alpha9=90, beta8=40)
    np.testing.assert_allclose(turned[J["l_knee"]], bent[J["l_knee"]], atol=1e-12)
    assert turned[J["l_ankle"]][0] > bent[J["l_ankle"]][0] + 0.15
    sitting_turned = joints(alpha8=90, alpha9=90, beta8=40)  # seated: the foot goes out too
    assert sitting_turned[J["l_ankle"]][0] > sitting[J["l_ankle"]][0] + 0.15
    # a straight knee bends only one way: flexion within the bounds never goes forward
    for knee in np.linspace(0, 150, 7):
        x = joints(alpha9=knee)
        assert (x[J["l_ankle"]] - x[J["l_knee"]]) @ FORWARD <= 1e-12


def test_left_and_right_legs_are_mirror_images():
    rng = np.random.default_rng(6)
    for _ in range(10):
        pose = Pose.zeros(SEATED)
        for left, right in (("alpha8", "alpha10"), ("beta8", "beta10"), ("gamma8", "gamma10"),
                            ("alpha9", "alpha11")):
            lo, hi = SEATED.bounds_deg[left]
            pose[left] = pose[right] = rng.uniform(lo, hi)
        _, X = forward_kinematics(pose.vector, SHAPE)
        for left, right in (("l_hip", "r_hip"), ("l_knee", "r_knee"), ("l_ankle", "r_ankle")):
            np.testing.assert_allclose(X[J[right]], X[J[left]] * [-1, 1, 1], atol=1e-12)


def test_seated_pose_files(tmp_path):
    pose = neutral_seated_pose().with_legs()
    assert pose.skeleton is SEATED and pose["alpha8"] == pytest.approx(90.0)
    np.testing.assert_array_equal(pose.vector[:20], neutral_seated_pose().vector)
    path = tmp_path / "seated.json"
    pose.save(path)
    np.testing.assert_allclose(Pose.load(path).vector, pose.vector)
    assert Pose.load(path).skeleton is SEATED
    dof = pose.to_dict()
    del dof["alpha11"]
    (tmp_path / "partial.json").write_text(json.dumps({"dof": dof}))
    with pytest.raises(InputError, match=r"partial\.json.*missing DOF alpha11"):
        Pose.load(tmp_path / "partial.json")
    with pytest.raises(KeyError, match="valid names"):
        neutral_seated_pose()["alpha8"]  # the paper's pose has no legs


def test_seated_mesh_is_closed_all_quad_and_keeps_the_upper_body(seated):
    upper = BodyModel()
    for level in range(3):
        report = seated.topology(level)
        assert report["closed"] and report["oriented"] and report["manifold_vertices"]
        assert report["euler"] == 2 * 7  # the body, two legs, two feet, two hands: 7 spheres
    n = upper.n_base_vertices
    np.testing.assert_array_equal(seated.local_vertices[:n], upper.local_vertices)
    np.testing.assert_array_equal(seated.faces[: len(upper.faces)], upper.faces)
    leg_joints = {J[j] for p in LEG_PARTS.values() for j in p[0]}
    wrists = {J["l_wrist"], J["r_wrist"]}  # the hands follow the wrists, the rest the legs
    assert set(seated.vertex_joint[n:]) == leg_joints | wrists
    # outward faces, and each closed piece has a plausible volume (m^3)
    pose = neutral_seated_pose().with_legs().vector
    mesh = trimesh.Trimesh(seated.vertices(pose, level=2)[0], seated.triangles_at(2),
                           process=False)
    volumes = sorted(p.volume for p in mesh.split(only_watertight=True))
    assert len(volumes) == 7 and all(v > 0 for v in volumes)
    assert 0.0002 < volumes[0] and volumes[1] < 0.0004  # hands (mittens)
    assert 0.0004 < volumes[2] and volumes[3] < 0.002  # feet
    assert 0.006 < volumes[4] and volumes[5] < 0.013  # legs
    assert 0.03 < volumes[6] < 0.08  # the upper body


def test_hands_lie_flat_across_the_elbows_hinge(seated):
    """Each hand is a mitten on from its wrist, about 0.19 m long for the average adult, wide
    along the elbow's hinge axis and thin across it, so a forearm bent forward onto a thigh
    lays its hand flat on the knee. Checked on the posed cage against the hinge axis found
    from two elbow flexions (the axis the wrist turns about), not from the mesh's frames."""
    n = BodyModel().n_base_vertices
    for side, flexion in (("l", "alpha4"), ("r", "alpha7")):
        hand = np.flatnonzero(seated.vertex_joint == J[f"{side}_wrist"])
        hand = hand[hand >= n]  # the forearm's own end cap is bound to the wrist too
        assert len(hand) == 3 * 8 + 2  # three rings and two cap centres
        poses = []
        for angle in (30.0, 90.0):
            pose = neutral_seated_pose().with_legs()
            pose[flexion] = angle
            poses.append(pose.vector)
        poses = np.array(poses)
        P = seated.joint_positions(poses)
        elbow, wrist = P[:, J[f"{side}_elbow"]], P[:, J[f"{side}_wrist"]]
        np.testing.assert_allclose(elbow[0], elbow[1], atol=1e-12)
        hinge = np.cross(wrist[0] - elbow[0], wrist[1] - elbow[1])
        hinge /= np.linalg.norm(hinge)
        for k, cage in enumerate(seated.cage(poses)):
            H = cage[hand]
            forearm = (wrist[k] - elbow[k]) / np.linalg.norm(wrist[k] - elbow[k])
            across = np.cross(forearm, hinge)
            along = (H - wrist[k]) @ forearm
            assert -0.03 < along.min() < 0.0 and 0.17 < along.max() < 0.21
            width, thickness = np.ptp(H @ hinge), np.ptp(H @ across)
            assert 0.07 < width < 0.12 and width > 2.0 * thickness


def test_hidden_legs_leave_the_papers_body(seated):
    """With the legs hidden, the seated body's cage is the paper's body's cage, and the legs'
    vertices collapse onto points inside the pelvis."""
    upper = BodyModel()
    rng = np.random.default_rng(8)
    poses = random_seated(rng, 4)
    cage = seated.cage(poses, visible=PART_NAMES)
    n = upper.n_base_vertices
    np.testing.assert_allclose(cage[:, :n], upper.cage(poses[:, :20]), atol=1e-12)
    hips = seated.joint_positions(poses)[:, [J["l_hip"], J["r_hip"]]]
    legs = cage[:, n:][:, np.isin(seated.vertex_joint[n:], [J["l_wrist"], J["r_wrist"]],
                                   invert=True)]
    assert np.linalg.norm(legs - hips.mean(axis=1, keepdims=True), axis=2).max() < 0.1
    T = apply_visibility(forward_kinematics(poses, SHAPE)[0], set(ALL_PARTS) - {"left_shank"})
    knee = forward_kinematics(poses, SHAPE)[1][:, J["l_knee"]]
    np.testing.assert_allclose(T[:, J["l_ankle"], :3, 3], knee, atol=1e-12)
    np.testing.assert_array_equal(T[:, J["l_ankle"], :3, :3], 0.0)


def test_a_body_takes_only_its_own_poses(seated):
    with pytest.raises(ValueError, match="seated body takes poses of 28 DOF.*upper body"):
        seated.vertices(neutral_seated_pose().vector)
    with pytest.raises(ValueError, match="upper body takes poses of 20 DOF.*seated body"):
        BodyModel().vertices(neutral_seated_pose().with_legs().vector)
    with pytest.raises(ValueError, match="unknown body"):
        BodyModel(body="legs")
    from glpose.fitting import Fitter

    with pytest.raises(ValueError, match=r"seated body's search bounds have shape \(2, 28\)"):
        Fitter(None, seated, dof_bounds(np.zeros(3), np.ones(3)))


def test_shape_scales_the_legs():
    long = SubjectShape(thigh_length=0.5, thigh_girth=0.6)
    model, base = BodyModel(long, body="seated"), BodyModel(body="seated")
    pose = Pose.zeros(SEATED).vector  # legs straight down
    X = model.joint_positions(pose)
    assert np.linalg.norm(X[J["l_knee"]] - X[J["l_hip"]]) == pytest.approx(0.5)
    thigh = base.vertex_joint == J["l_hip"]
    width = [np.ptp(m.cage(pose)[0][thigh][:, 0]) for m in (model, base)]
    assert width[0] == pytest.approx(width[1] * 0.6 / SubjectShape().thigh_girth)
    # reshaping the model built for the default shape gives the model built for the new one
    np.testing.assert_allclose(base.reshaped(long).vertices(pose), model.vertices(pose),
                               atol=1e-12)


# --- the seated body drawn and fitted -------------------------------------------------------
def ring_rig(n=4, distance=3.2, size=(640, 480), focal=560.0):
    """``n`` cameras on a ring round a seated person (1.1 m high, looking at the lap), each
    seeing the whole body, legs and feet included; z up."""
    from glpose.calibration import Rig
    from glpose.camera import Camera, look_at

    cameras = []
    for k in range(n):
        azimuth = 2 * np.pi * k / n + 0.4
        eye = np.array([distance * np.cos(azimuth), distance * np.sin(azimuth), 1.1])
        R, t = look_at(eye, [0.0, -0.15, 0.6])
        K = np.array([[focal, 0, size[0] / 2 - 0.5], [0, focal, size[1] / 2 - 0.5], [0, 0, 1]])
        cameras.append(Camera(f"cam{k}", K, None, R, t, size))
    return Rig(cameras, up=(0.0, 0.0, 1.0))


def seated_truth():
    pose = neutral_seated_pose().with_legs()
    for name, value in {"beta0": 35.0, "alpha8": 80.0, "gamma8": 12.0, "alpha9": 95.0,
                        "alpha10": 100.0, "beta10": -10.0, "alpha11": 70.0}.items():
        pose[name] = value
    return pose


@pytest.mark.gl
def test_the_evaluator_draws_the_seated_body_as_an_independent_rasteriser_does(gl_ctx):
    from _cpu_raster import boundary, silhouette

    from glpose.evaluator import Evaluator

    rig, model = ring_rig(), BodyModel(up=(0, 0, 1), body="seated")
    pose = seated_truth().vector
    with Evaluator(model, rig, ctx=gl_ctx) as ev:
        masks = ev.render_masks(pose)[0]
        counts = ev.evaluate(pose)[0][0]
        vertices = model.vertices(pose, ev.level)[0]
        for c, camera in enumerate(ev.cameras):
            ref = silhouette(camera, vertices, model.triangles_at(ev.level))
            differ = ref != masks[c, : camera.height, : camera.width]
            assert ref.sum() > 8000 and np.all(boundary(ref)[differ])
            assert counts[c] == masks[c].sum()
        # the legs add what they cover: hidden, the silhouettes lose thighs, shanks and feet
        upper = ev.evaluate(pose, visible=PART_NAMES)[0][0]
        assert np.all(upper < 0.8 * counts)


@pytest.mark.gl
def test_track_the_seated_body_writes_its_legs_everywhere(gl_session, tmp_path, monkeypatch):
    """``glpose track --body seated`` on rendered masks: the fitted legs where they are, and
    every motion file with the leg joints (BVH read back by the bvh package, glTF by
    pygltflib and the node transforms composed here)."""
    from bvh import Bvh
    from test_gltf import evaluate, load, names_index

    from glpose.calibration import save_toml
    from glpose.cli import main
    from glpose.evaluator import Evaluator
    from glpose.segment import save_masks

    rig = ring_rig()
    save_toml(rig, tmp_path / "ring.toml")
    model = BodyModel(up=(0, 0, 1), body="seated", max_level=2)
    truth = seated_truth().vector
    frames = np.repeat(truth[None], 2, axis=0)
    frames[1, SEATED.dof_index["alpha9"]] += np.radians(6)
    with Evaluator(model, rig, ctx=gl_session, level=2) as ev:
        masks = ev.render_masks(frames)
    for k in range(2):
        save_masks(tmp_path / "masks", k, {c.name: masks[k, i, : c.height, : c.width]
                                           for i, c in enumerate(rig)})
    out = tmp_path / "out"
    argv = ["track", "--calib", str(tmp_path / "ring.toml"), "--masks", str(tmp_path / "masks"),
            "--body", "seated", "--quiet", "--fps", "25", "--no-overlay", "--out", str(out)]
    assert main(argv) == 0
    rows = [json.loads(line) for line in (out / "results.jsonl").read_text().splitlines()]
    assert [len(r["pose_vector"]) for r in rows] == [28, 28] and rows[0]["body"] == "seated"
    assert {"left_thigh", "right_shank"} <= set(rows[0]["quality"]["parts"])
    fitted = model.joint_positions(np.array([r["pose_vector"] for r in rows]))
    errors = np.linalg.norm(fitted - model.joint_positions(frames), axis=2)
    legs = [J[n] for n in ("l_knee", "l_ankle", "r_knee", "r_ankle")]
    assert errors.mean() < 0.03 and errors[:, legs].max() < 0.06  # metres
    with open(out / "motion.bvh") as f:
        bvh = Bvh(f.read())
    assert {"l_hip", "l_knee", "l_ankle", "r_ankle"} <= set(bvh.get_joints_names())
    assert len(bvh.get_joints_names()) == 18 and bvh.nframes == 2
    trc = (out / "motion.trc").read_text().splitlines()
    assert trc[2].split("\t")[3] == "16" and "LKnee" in trc[3] and "RAnkle" in trc[3]
    header = (out / "joints.csv").read_text().splitlines()[0].split(",")
    assert "r_ankle_z" in header and "left_shank_precision" in header
    _, _, world, _ = evaluate(out / "motion.glb")
    index = names_index(load(out / "motion.glb")[0])
    rows_csv = (out / "joints.csv").read_text().splitlines()[1:]
    first = dict(zip(header, rows_csv[0].split(",")))
    for name in ("l_knee", "r_ankle"):
        np.testing.assert_allclose(world[0, index[name], :3, 3],
                                   [float(first[f"{name}_{a}"]) for a in "xyz"], atol=1e-5)
    # interrupted after its first frame and resumed: the rows of the uninterrupted run
    from glpose import tracking

    real = tracking.Tracker.fit_frame

    def fit_frame(self, frame_masks, *args, **kwargs):
        if self.frames_done == 1:
            raise KeyboardInterrupt
        return real(self, frame_masks, *args, **kwargs)

    again = argv[:-1] + [str(tmp_path / "again")]
    monkeypatch.setattr(tracking.Tracker, "fit_frame", fit_frame)
    assert main(again) == 130
    monkeypatch.setattr(tracking.Tracker, "fit_frame", real)
    assert (tmp_path / "again" / "results.jsonl.part").exists()
    assert main(again + ["--resume"]) == 0
    resumed = [json.loads(line) for line in
               (tmp_path / "again" / "results.jsonl").read_text().splitlines()]
    assert [r["pose_vector"] for r in resumed] == [r["pose_vector"] for r in rows]
    # the paper's experiments and a crop have no seated form: refused before any work
    assert main(argv[:-1] + [str(tmp_path / "paper"), "--method", "paper-combined"]) == 2
    assert not (tmp_path / "paper").exists()
    fit = ["fit", "--calib", str(tmp_path / "ring.toml"), "--masks", str(tmp_path / "masks"),
           "--body", "seated", "--crop", "--out", str(tmp_path / "fit.json")]
    assert main(fit) == 2 and not (tmp_path / "fit.json").exists()


def test_model_command_poses_the_seated_body(tmp_path):
    from glpose.cli import main

    joints, mesh = tmp_path / "joints.json", tmp_path / "body.obj"
    assert main(["model", "--body", "seated", "--level", "1", "--export", str(mesh),
                 "--joints", str(joints)]) == 0
    data = json.loads(joints.read_text())
    assert list(data["joints"]) == list(SEATED.joint_names) and len(data["dof"]) == 28
    assert data["dof"]["alpha8"] == pytest.approx(90.0)  # the neutral pose, sitting
    knee, hip = np.array(data["joints"]["l_knee"]), np.array(data["joints"]["l_hip"])
    assert np.linalg.norm(knee - hip) == pytest.approx(SHAPE.thigh_length)
    written = trimesh.load(mesh, process=False)
    assert written.is_watertight and len(written.split(only_watertight=True)) == 7
    pose = tmp_path / "seated.json"
    Pose.load(joints).save(pose)  # the joints file carries the pose
    assert main(["model", "--pose", str(pose), "--export", str(tmp_path / "b.obj")]) == 0
    assert main(["model", "--pose", str(pose), "--body", "upper",
                 "--export", str(tmp_path / "c.obj")]) == 2  # a pose with legs, no legs
    assert not (tmp_path / "c.obj").exists()


@pytest.mark.gl
def test_a_failing_leg_is_flagged_and_restarted(gl_ctx):
    """A seated fit whose left thigh points away from the silhouettes is poor by its own
    quality figure; recover() fits that leg again (and only that leg) and puts it back."""
    from glpose.evaluator import Evaluator
    from glpose.fitting import FitResult, Fitter
    from glpose.hull import SilhouetteTest
    from glpose.pipeline import search_bounds

    rig, model = ring_rig(), BodyModel(up=(0, 0, 1), body="seated", max_level=1)
    truth = seated_truth().vector
    with Evaluator(model, rig, ctx=gl_ctx, level=1) as ev:
        masks = [m[: c.height, : c.width] for m, c in zip(ev.render_masks(truth)[0], rig)]
    wrong = truth.copy()
    wrong[SEATED.dof_index["alpha8"]] -= np.radians(100)  # the thigh straight down
    wrong[SEATED.dof_index["gamma8"]] += np.radians(40)
    with Evaluator(model, rig, scale=0.25, ctx=gl_ctx) as ev:
        ev.set_observed(masks)
        fitter = Fitter(ev, model, search_bounds(rig, masks, model), seed=3,
                        hull=SilhouetteTest(rig, masks))
        bad = fitter.assess(wrong)
        assert bad["poor"] and bad["parts"]["left_thigh"] < 0.7
        cost = float(fitter.costs(wrong[None], model.part_names)[0])
        fit = fitter.recover(FitResult(wrong.copy(), cost, quality=bad))
    assert fit.restarts[0]["parts"] == ["left_shank", "left_thigh"]
    assert fit.restarts[0]["kept"] and fit.cost < cost
    fitted, want = model.joint_positions(fit.pose), model.joint_positions(truth)
    for name in ("l_knee", "l_ankle"):
        assert np.linalg.norm(fitted[J[name]] - want[J[name]]) < 0.05
    right = [SEATED.dof_index[n] for n in ("alpha10", "beta10", "gamma10", "alpha11")]
    assert np.allclose(fit.pose[right], wrong[right])  # the good leg was left alone
