"""Body model: exact precomputed skinning of the subdivided skin, hiding parts, exports."""

import dataclasses
import json

import numpy as np
import pytest
import trimesh

from glpose.body import (
    PART_NAMES,
    PARTS,
    BodyModel,
    apply_visibility,
    export_mesh,
    hidden_closure,
    save_joints,
)
from glpose.shape import SubjectShape
from glpose.skeleton import DOF_INDEX, JOINT_INDEX, N_DOF, dof_bounds, neutral_seated_pose


@pytest.fixture(scope="module")
def model():
    return BodyModel()


def random_poses(rng, n):
    b = dof_bounds([-1, -1, 0], [1, 1, 2])
    return rng.uniform(b[0], b[1], size=(n, N_DOF))


def test_every_base_vertex_is_bound_to_one_joint(model):
    assert model.vertex_joint.shape == (model.n_base_vertices,)
    assert set(np.unique(model.vertex_joint)) <= set(range(12))
    # joints with skin (the wrist owns the forearm cap, head_top the crown)
    assert {"root", "clavicle_neck", "head_base", "l_shoulder", "l_elbow", "r_elbow"} <= {
        n for n, j in JOINT_INDEX.items() if (model.vertex_joint == j).any()}


@pytest.mark.parametrize("level", [0, 1, 2, 3])
def test_skin_cage_then_subdivide_equals_precomputed_blend(model, level):
    rng = np.random.default_rng(level)
    poses = random_poses(rng, 5)
    cage = model.cage(poses)  # eq. 5 on every base vertex, then eq. 7
    S = model.surface_operator(level)
    expected = np.stack([S @ c for c in cage])
    got = model.vertices(poses, level=level)
    np.testing.assert_allclose(got, expected, atol=1e-12)
    np.testing.assert_allclose(model.blend_weights(level)[:, :, 3].sum(1), 1.0, atol=1e-12)


def signed_volume(V, tris):
    a, b, c = V[tris[:, 0]], V[tris[:, 1]], V[tris[:, 2]]
    return np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6


def test_skin_is_outward_oriented_with_a_plausible_volume(model):
    """Positive volume (outward faces) of an adult upper body. Control polygons shrink onto
    the limit surface level by level while polygons inscribed in it (``limit=True``) grow:
    the two sandwich the smooth skin's volume."""
    pose = neutral_seated_pose().vector
    control = BodyModel(limit=False)
    inscribed = [signed_volume(model.vertices(pose, level=lv)[0], model.triangles_at(lv))
                 for lv in range(4)]
    outer = [signed_volume(control.vertices(pose, level=lv)[0], control.triangles_at(lv))
             for lv in range(4)]
    assert all(0.03 < v < 0.08 for v in inscribed + outer)  # m^3
    assert np.all(np.diff(inscribed) > 0) and np.all(np.diff(outer) < 0)
    assert 0 < outer[3] - inscribed[3] < 0.005 * inscribed[3]


def test_subdivided_model_proportions(model):
    """The smooth skin spans the skeleton: crown near head_top, hands excluded at the wrist."""
    pose = np.zeros(N_DOF)
    V = model.vertices(pose, level=3)[0]
    _, X = model.joint_positions(pose)[None], model.joint_positions(pose)
    top = V[:, 2].max()
    assert abs(top - X[JOINT_INDEX["head_top"], 2]) < 0.02
    width = V[:, 0].max() - V[:, 0].min()  # arms down: shoulders are the widest part
    assert 0.38 < width < 0.55
    assert V[:, 2].min() > X[JOINT_INDEX["l_wrist"], 2] - 0.04  # no hands below the wrist


def test_shape_scales_the_skin():
    base = BodyModel(max_level=1)
    long_arms = BodyModel(SubjectShape(upper_arm_length=0.35, forearm_length=0.31), max_level=1)
    broad = BodyModel(SubjectShape(chest_girth=1.15, waist_girth=1.0), max_level=1)
    pose = np.zeros(N_DOF)
    lowest = lambda m: m.vertices(pose, level=1)[0][:, 2].min()  # noqa: E731
    assert lowest(long_arms) < lowest(base) - 0.09
    depth = lambda m: np.ptp(m.vertices(pose, level=1)[0][:, 1])  # noqa: E731
    assert depth(broad) > 1.1 * depth(base)


def test_hidden_closure_propagates_to_descendants():
    assert hidden_closure(None) == ()
    assert hidden_closure(["torso", "head"]) == (
        "left_upper_arm", "left_lower_arm", "right_upper_arm", "right_lower_arm")
    assert "left_lower_arm" in hidden_closure(["torso", "left_lower_arm"])
    with pytest.raises(ValueError, match="unknown body parts"):
        hidden_closure(["tail"])


@pytest.mark.parametrize("hidden_part,dofs", [
    ("left_lower_arm", ["alpha4"]),  # beta3 still twists the visible upper arm
    ("right_upper_arm", ["alpha6", "beta6", "gamma6", "alpha7"]),
    ("head", ["alpha1", "gamma1"]),
])
def test_hidden_part_collapses_and_ignores_its_dofs(model, hidden_part, dofs):
    rng = np.random.default_rng(5)
    visible = [p for p in PART_NAMES if p != hidden_part]
    poses = np.repeat(neutral_seated_pose().vector[None], 6, axis=0)
    b = dof_bounds([-1, -1, 0], [1, 1, 2])
    for name in dofs:
        i = DOF_INDEX[name]
        poses[:, i] = rng.uniform(b[0, i], b[1, i], 6)
    V = model.vertices(poses, level=2, visible=visible)
    np.testing.assert_allclose(V, np.broadcast_to(V[0], V.shape), atol=1e-12)
    # vertices driven only by hidden joints (the part and its descendants) sit on one anchor
    hidden_joints = [JOINT_INDEX[j] for part in hidden_closure(visible) for j in PARTS[part][0]]
    share = model.blend_weights(2)[:, :, 3]
    pure = share[:, hidden_joints].sum(1) > 1 - 1e-12
    assert pure.sum() > 50
    assert np.ptp(V[0][pure], axis=0).max() < 1e-12
    # and that anchor lies inside the bounding box of the visible body
    rest = V[0][~pure]
    assert (V[0][pure][0] > rest.min(0)).all() and (V[0][pure][0] < rest.max(0)).all()


def test_apply_visibility_leaves_visible_joints_untouched(model):
    T = model.joint_transforms(neutral_seated_pose().vector)
    out = apply_visibility(T, ["torso", "head"])
    np.testing.assert_array_equal(out[:, JOINT_INDEX["head_top"]], T[:, JOINT_INDEX["head_top"]])
    assert np.abs(out[:, JOINT_INDEX["l_elbow"], :3, :3]).max() == 0
    anchor = T[:, JOINT_INDEX["clavicle_left"]] @ [0.03, 0.35 * 0.36, 0, 1]
    np.testing.assert_allclose(out[:, JOINT_INDEX["l_elbow"], :3, 3], anchor[:, :3])
    np.testing.assert_allclose(out[:, JOINT_INDEX["l_shoulder"], :3, 3], anchor[:, :3])


@pytest.mark.parametrize("ext", ["obj", "ply", "glb"])
def test_export_mesh_round_trip(model, tmp_path, ext):
    V = model.vertices(neutral_seated_pose().vector, level=1)[0]
    path = tmp_path / f"body.{ext}"
    export_mesh(path, V, model.faces_at(1))
    loaded = trimesh.load(path, force="mesh", process=False)
    assert len(loaded.faces) == 2 * len(model.faces_at(1))
    np.testing.assert_allclose(np.sort(loaded.vertices, axis=0), np.sort(V, axis=0), atol=1e-5)
    with pytest.raises(FileExistsError):
        export_mesh(path, V, model.faces_at(1))


def test_save_joints(model, tmp_path):
    pose = neutral_seated_pose()
    save_joints(tmp_path / "j.json", model.joint_positions(pose.vector), pose)
    data = json.loads((tmp_path / "j.json").read_text())
    assert data["units"] == "m" and len(data["joints"]) == 12 and len(data["dof"]) == 20
    np.testing.assert_allclose(data["joints"]["root"], [0, 0, 0.70])


@pytest.mark.parametrize("visible", [None, ("torso", "head"), ("torso", "left_upper_arm")])
def test_a_reshaped_model_is_the_model_built_for_that_shape(visible):
    """reshaped() keeps the skin (and an evaluator built on it) and scales the joint
    transforms; its vertices must be those of BodyModel(shape), hidden parts included."""
    base = BodyModel(max_level=1)
    s0 = base.shape
    shape = dataclasses.replace(
        s0, torso_length=0.55, shoulder_width=0.40, neck_length=0.12, head_height=0.23,
        upper_arm_length=0.33, forearm_length=0.22, chest_girth=1.2 * s0.chest_girth,
        waist_girth=1.2 * s0.waist_girth, neck_girth=0.4, head_girth=0.7,
        upper_arm_girth=0.26, forearm_girth=0.2)
    poses = np.random.default_rng(3).normal(0.0, 0.4, (4, N_DOF))
    built = BodyModel(shape, max_level=1)
    view = base.reshaped(shape)
    assert view.shape == shape and base.shape == s0  # the original is untouched
    np.testing.assert_allclose(view.vertices(poses, 1, visible), built.vertices(poses, 1, visible),
                               atol=1e-12)
    np.testing.assert_allclose(view.joint_positions(poses), built.joint_positions(poses))
    # the torso blends waist and chest girth: a view cannot change their ratio
    with pytest.raises(ValueError, match="same ratio"):
        base.reshaped(dataclasses.replace(shape, waist_girth=s0.waist_girth))
