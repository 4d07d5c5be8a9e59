"""Forward kinematics, DOF conventions (Table I, eq. 8), poses and shapes."""

import json

import numpy as np
import pytest

from glpose.errors import InputError
from glpose.shape import SubjectShape
from glpose.skeleton import (
    DOF_BOUNDS_DEG,
    DOF_NAMES,
    JOINT_INDEX,
    N_DOF,
    PARENTS,
    Pose,
    base_rotation,
    dof_bounds,
    euler_xzy,
    forward_kinematics,
    neutral_seated_pose,
    rot_x,
    rot_y,
    rot_z,
)

SHAPE = SubjectShape()
J = JOINT_INDEX


def random_poses(rng, n):
    b = dof_bounds([-1, -1, 0], [1, 1, 2])
    return rng.uniform(b[0], b[1], size=(n, N_DOF))


def test_dof_order_is_table_one():
    assert DOF_NAMES == ("root_x", "root_y", "root_z", "alpha0", "beta0", "gamma0", "alpha1",
                         "gamma1", "alpha2", "gamma2", "alpha3", "beta3", "gamma3", "alpha4",
                         "alpha5", "gamma5", "alpha6", "beta6", "gamma6", "alpha7")
    assert len(PARENTS) == 12


def test_rotation_helpers_match_right_handed_axes():
    a = 0.3
    np.testing.assert_allclose(rot_x(np.array(a)) @ [0, 1, 0], [0, np.cos(a), np.sin(a)])
    np.testing.assert_allclose(rot_y(np.array(a)) @ [0, 0, 1], [np.sin(a), 0, np.cos(a)])
    np.testing.assert_allclose(rot_z(np.array(a)) @ [1, 0, 0], [np.cos(a), np.sin(a), 0])
    R = euler_xzy(np.array(0.1), np.array(0.2), np.array(0.3))
    np.testing.assert_allclose(R, rot_x(np.array(0.1)) @ rot_z(np.array(0.3))
                               @ rot_y(np.array(0.2)))
    # the written-out product, batched and broadcast, against the three factors
    a, b, g = np.random.default_rng(3).uniform(-np.pi, np.pi, (3, 5, 12))
    np.testing.assert_allclose(euler_xzy(a, b, g), rot_x(a) @ rot_z(g) @ rot_y(b), atol=1e-15)
    np.testing.assert_allclose(euler_xzy(a, 0.0, g[0]),
                               rot_x(a) @ rot_z(np.broadcast_to(g[0], a.shape))
                               @ rot_y(np.zeros_like(a)), atol=1e-15)


def test_batched_fk_equals_single_pose_fk_and_has_shapes():
    rng = np.random.default_rng(0)
    poses = random_poses(rng, 7)
    T, X = forward_kinematics(poses, SHAPE)
    assert T.shape == (7, 12, 4, 4) and X.shape == (7, 12, 3)
    for p in range(7):
        T1, X1 = forward_kinematics(poses[p], SHAPE)
        np.testing.assert_allclose(T1, T[p], atol=1e-12)
        np.testing.assert_allclose(X1, X[p], atol=1e-12)
    R = T[..., :3, :3]
    np.testing.assert_allclose(R @ np.swapaxes(R, -1, -2), np.broadcast_to(np.eye(3), R.shape),
                               atol=1e-12)


def test_bone_lengths_are_fixed_for_any_pose():
    rng = np.random.default_rng(1)
    _, X = forward_kinematics(random_poses(rng, 50), SHAPE)
    d = lambda a, b: np.linalg.norm(X[:, J[a]] - X[:, J[b]], axis=1)  # noqa: E731
    np.testing.assert_allclose(d("root", "clavicle_neck"), SHAPE.torso_length)
    np.testing.assert_allclose(d("clavicle_neck", "head_base"), SHAPE.neck_length)
    np.testing.assert_allclose(d("head_base", "head_top"), SHAPE.head_height)
    np.testing.assert_allclose(d("l_shoulder", "l_elbow"), SHAPE.upper_arm_length)
    np.testing.assert_allclose(d("r_elbow", "r_wrist"), SHAPE.forearm_length)
    np.testing.assert_allclose(d("clavicle_left", "l_shoulder"),
                               np.hypot(0.5 * SHAPE.shoulder_width, SHAPE.shoulder_drop))
    # the clavicle is one location with three orientations
    np.testing.assert_allclose(X[:, J["clavicle_left"]], X[:, J["clavicle_neck"]])
    np.testing.assert_allclose(X[:, J["clavicle_right"]], X[:, J["clavicle_neck"]])


def test_zero_pose_in_z_up_world():
    # z-up world: the person stands upright, faces -y, left is +x, arms hang down.
    _, X = forward_kinematics(np.zeros(N_DOF), SHAPE)
    s = SHAPE
    np.testing.assert_allclose(X[J["head_top"]],
                               [0, 0, s.torso_length + s.neck_length + s.head_height])
    np.testing.assert_allclose(X[J["l_shoulder"]],
                               [s.shoulder_width / 2, 0, s.torso_length - s.shoulder_drop])
    np.testing.assert_allclose(X[J["r_shoulder"]],
                               [-s.shoulder_width / 2, 0, s.torso_length - s.shoulder_drop])
    np.testing.assert_allclose(X[J["l_wrist"]],
                               X[J["l_shoulder"]] - [0, 0, s.upper_arm_length + s.forearm_length])


def test_dof_semantics():
    def joints(**dof):
        pose = Pose.zeros()
        for k, v in dof.items():
            pose[k] = v
        return forward_kinematics(pose.vector, SHAPE)[1]

    zero = joints()
    forward = np.array([0, -1, 0])  # the z-up world's facing direction
    # alpha0 leans the torso forward, gamma0 to the subject's right (-x)
    assert (joints(alpha0=30)[J["head_top"]] - zero[J["head_top"]]) @ forward > 0.2
    assert joints(gamma0=30)[J["head_top"]][0] < -0.2
    # beta0 turns the chest to the left: the right shoulder comes forward
    assert (joints(beta0=30)[J["r_shoulder"]] - zero[J["r_shoulder"]]) @ forward > 0.05
    # shoulder flexion raises the arm forward, abduction sideways, elbow flexion forward
    raised = joints(alpha3=90)[J["l_wrist"]] - zero[J["l_shoulder"]]
    assert raised @ forward == pytest.approx(0.55)
    assert joints(gamma3=90)[J["l_wrist"]][0] == pytest.approx(SHAPE.shoulder_width / 2 + 0.55)
    assert joints(gamma6=90)[J["r_wrist"]][0] == pytest.approx(-SHAPE.shoulder_width / 2 - 0.55)
    bent = joints(alpha4=90)
    forearm = bent[J["l_wrist"]] - bent[J["l_elbow"]]
    assert forearm @ forward == pytest.approx(SHAPE.forearm_length)
    # beta3 turns the upper arm about its own axis: elbow fixed, a bent forearm swings inward
    twisted = joints(alpha4=90, beta3=45)
    np.testing.assert_allclose(twisted[J["l_elbow"]], bent[J["l_elbow"]], atol=1e-12)
    assert twisted[J["l_wrist"]][0] < bent[J["l_wrist"]][0] - 0.1
    # neck nod moves the head forward, clavicle elevation raises the shoulder
    assert (joints(alpha1=30)[J["head_top"]] - zero[J["head_top"]]) @ forward > 0.1
    assert joints(gamma2=20)[J["l_shoulder"]][2] > zero[J["l_shoulder"]][2] + 0.05
    assert joints(gamma5=20)[J["r_shoulder"]][2] > zero[J["r_shoulder"]][2] + 0.05


def test_left_and_right_are_mirror_images():
    rng = np.random.default_rng(2)
    for _ in range(10):
        pose = Pose.zeros()
        for side_l, side_r in (("alpha2", "alpha5"), ("gamma2", "gamma5"), ("alpha3", "alpha6"),
                               ("beta3", "beta6"), ("gamma3", "gamma6"), ("alpha4", "alpha7")):
            lo, hi = DOF_BOUNDS_DEG[side_l]
            pose[side_l] = pose[side_r] = rng.uniform(lo, hi)
        pose["alpha0"], pose["alpha1"] = rng.uniform(-20, 40, 2)  # sagittal-plane DOF only
        _, X = forward_kinematics(pose.vector, SHAPE)
        for left, right in (("l_shoulder", "r_shoulder"), ("l_elbow", "r_elbow"),
                            ("l_wrist", "r_wrist")):
            np.testing.assert_allclose(X[J[right]], X[J[left]] * [-1, 1, 1], atol=1e-12)


def test_world_up_from_base_rotation():
    for up in ([0, 0, 1], [0, 0, -1], [0, 1, 0], [1, 2, 3]):
        R = base_rotation(up)
        np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-12)
        assert np.linalg.det(R) == pytest.approx(1.0)
        np.testing.assert_allclose(R @ [0, 1, 0], np.array(up) / np.linalg.norm(up), atol=1e-12)
        _, X = forward_kinematics(np.zeros(N_DOF), SHAPE, up=up)
        np.testing.assert_allclose(X[J["head_top"]] @ (R @ [0, 1, 0]), 0.78)
    with pytest.raises(ValueError):
        base_rotation([0, 0, 0])


def test_pose_named_access_and_greek_aliases():
    pose = Pose.zeros()
    pose["α4"] = 45.0
    assert pose["alpha4"] == pytest.approx(45.0)
    assert pose.vector[DOF_NAMES.index("alpha4")] == pytest.approx(np.pi / 4)
    pose["root_z"] = 0.7
    assert pose.vector[2] == 0.7  # metres, not converted
    with pytest.raises(KeyError, match="valid names"):
        pose["elbow"]


def test_pose_file_round_trip_and_errors(tmp_path):
    pose = neutral_seated_pose()
    path = tmp_path / "pose.json"
    pose.save(path)
    np.testing.assert_allclose(Pose.load(path).vector, pose.vector)
    with pytest.raises(FileExistsError):
        pose.save(path)
    dof = pose.to_dict()
    del dof["alpha7"]
    (tmp_path / "missing.json").write_text(json.dumps({"dof": dof}))
    with pytest.raises(InputError, match=r"missing\.json.*missing DOF alpha7"):
        Pose.load(tmp_path / "missing.json")
    dof["elbow"] = 3
    (tmp_path / "unknown.json").write_text(json.dumps({"dof": dof}))
    with pytest.raises(InputError, match="unknown DOF name 'elbow'; valid names: root_x"):
        Pose.load(tmp_path / "unknown.json")
    (tmp_path / "nan.json").write_text('{"dof": {"root_x": NaN}}')
    with pytest.raises(InputError, match=r"nan.json: not valid JSON \(NaN is not a JSON number"):
        Pose.load(tmp_path / "nan.json")
    with pytest.raises(InputError, match="not finite"):
        Pose.from_dict({**{n: 0.0 for n in DOF_NAMES}, "root_x": float("inf")})
    with pytest.raises(InputError, match="file not found"):
        Pose.load(tmp_path / "absent.json")


def test_neutral_pose_within_bounds():
    b = dof_bounds([-1, -1, 0], [1, 1, 2])
    v = neutral_seated_pose().vector
    assert ((b[0] <= v) & (v <= b[1])).all()


def test_shape_json_round_trip_and_validation(tmp_path):
    shape = SubjectShape(upper_arm_length=0.33, chest_girth=1.05)
    shape.save(tmp_path / "s.json")
    assert SubjectShape.load(tmp_path / "s.json") == shape
    (tmp_path / "bad.json").write_text('{"arm": 0.3}')
    with pytest.raises(InputError, match="unknown shape entries arm; valid: torso_length"):
        SubjectShape.load(tmp_path / "bad.json")
    (tmp_path / "neg.json").write_text('{"neck_length": -0.1}')
    with pytest.raises(InputError, match="positive"):
        SubjectShape.load(tmp_path / "neg.json")
    _, X = forward_kinematics(np.zeros(N_DOF), shape)
    assert np.linalg.norm(X[J["l_elbow"]] - X[J["l_shoulder"]]) == pytest.approx(0.33)
