"""motion.glb read back by loaders glpose did not write: pygltflib (PyPI) with a glTF
animation + skinning evaluation written here from the spec, three.js's GLTFLoader +
AnimationMixer + SkinnedMesh in node, and the Khronos glTF validator (npm)."""

import dataclasses
import json
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from glpose.body import BodyModel
from glpose.errors import InputError
from glpose.gltf import gltf_rotation, read_glb_json, write_motion_glb
from glpose.shape import SubjectShape
from glpose.skeleton import DOF_INDEX, JOINT_NAMES, N_DOF, PARENTS, dof_bounds, neutral_seated_pose

ROOT = Path(__file__).resolve().parents[1]
VIEWER_TOOLS = ROOT / "tools" / "viewer"
TOL = 1e-5  # metres: float32 storage of positions, matrices and quaternions


def motion(n=5, seed=0, root=(0.2, -0.1, 0.7)):
    """A neutral seated pose, then random in-bounds poses around ``root``."""
    lo, hi = dof_bounds(np.subtract(root, 0.3), np.add(root, 0.3))
    poses = np.random.default_rng(seed).uniform(lo, hi, size=(n, N_DOF))
    poses[0] = neutral_seated_pose(root).vector
    return poses


@pytest.fixture(scope="module")
def model():
    return BodyModel(max_level=1)


# --- an independent reader: pygltflib for the container, the spec's formulas here --------
_COMPONENTS = {5120: np.int8, 5121: np.uint8, 5122: np.int16, 5123: np.uint16,
               5125: np.uint32, 5126: np.float32}  # fmt: skip
_WIDTH = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}


def load(path):
    pygltflib = pytest.importorskip("pygltflib", reason="the test-only glTF reader pygltflib "
                                    "(PyPI) is not installed")
    gltf = pygltflib.GLTF2().load(str(path))
    blob = gltf.binary_blob()

    def accessor(i):
        a = gltf.accessors[i]
        view = gltf.bufferViews[a.bufferView]
        dtype = np.dtype(_COMPONENTS[a.componentType])
        width = _WIDTH[a.type]
        start = (view.byteOffset or 0) + (a.byteOffset or 0)
        stride = view.byteStride or dtype.itemsize * width
        assert stride == dtype.itemsize * width  # tightly packed
        data = np.frombuffer(blob, dtype, a.count * width, start).reshape(a.count, width)
        return data.astype(np.float64) if dtype == np.float32 else data.astype(np.int64)

    return gltf, accessor


def trs_matrices(t, q, s):
    """glTF node matrices ``T @ R @ S`` (F, 4, 4) from (F, 3) translations, (F, 4) unit
    quaternions ``(x, y, z, w)`` and (F, 3) scales."""
    M = np.tile(np.eye(4), (len(t), 1, 1))
    M[:, :3, :3] = Rotation.from_quat(q).as_matrix() * s[:, None, :]
    M[:, :3, 3] = t
    return M


def evaluate(path):
    """Per keyframe: every node's world matrix (composed down the hierarchy) and the skinned
    vertices ``sum_i w_i (J_i @ IBM_i) v`` (glTF 2.0 spec, 3.7 Skins), glTF frame."""
    gltf, accessor = load(path)
    anim = gltf.animations[0]
    times = accessor(anim.samplers[0].input)[:, 0]
    keyed = {}
    for ch in anim.channels:
        sampler = anim.samplers[ch.sampler]
        assert sampler.interpolation == "LINEAR"
        np.testing.assert_array_equal(accessor(sampler.input)[:, 0], times)
        keyed[ch.target.node, ch.target.path] = accessor(sampler.output)
    n, F = len(gltf.nodes), len(times)
    world = np.zeros((F, n, 4, 4))

    def visit(i, parent_world):  # depth first from the scene roots
        nd = gltf.nodes[i]
        rest = {"translation": nd.translation or [0, 0, 0], "rotation": nd.rotation or [0, 0, 0, 1],
                "scale": nd.scale or [1, 1, 1]}  # fmt: skip
        trs = [keyed.get((i, k), np.tile(np.array(v, float), (F, 1))) for k, v in rest.items()]
        world[:, i] = parent_world @ trs_matrices(*trs)
        for c in nd.children or []:
            visit(c, world[:, i])

    for root in gltf.scenes[gltf.scene].nodes:
        visit(root, np.eye(4))
    skin = gltf.skins[0]
    ibm = accessor(skin.inverseBindMatrices).reshape(-1, 4, 4).transpose(0, 2, 1)  # column-major
    prim = gltf.meshes[0].primitives[0]
    v = accessor(prim.attributes.POSITION)
    joints = accessor(prim.attributes.JOINTS_0)
    weights = accessor(prim.attributes.WEIGHTS_0)
    M = world[:, np.array(skin.joints)] @ ibm  # F x E x 4 x 4 joint matrices
    vh = np.c_[v, np.ones(len(v))]
    skinned = np.einsum("ki,fkiab,kb->fka", weights, M[:, joints], vh)[..., :3]
    return gltf, times, world, skinned


def names_index(gltf):
    return {nd.name: i for i, nd in enumerate(gltf.nodes)}


@pytest.mark.parametrize("case", ["z-up, level 1", "y-up custom, level 0",
                                  "reshaped, z-down, level 0"])
def test_animated_joints_and_skin_reproduce_the_model(model, tmp_path, case):
    level, poses, to_gltf, m = 1, motion(5), None, model
    if case == "y-up custom, level 0":
        m, level = BodyModel(up=(0.0, 1.0, 0.0), max_level=1), 0
        poses = motion(4, seed=1, root=(0.0, 0.7, 0.0))
        to_gltf = Rotation.from_euler("y", 30, degrees=True).as_matrix()  # a turned y-up world
    elif case == "reshaped, z-down, level 0":
        s0 = SubjectShape()
        shape = dataclasses.replace(s0, torso_length=0.55, upper_arm_length=0.33,
                                    chest_girth=1.1 * s0.chest_girth,
                                    waist_girth=1.1 * s0.waist_girth, head_girth=0.62)
        m = BodyModel(up=(0.0, 0.0, -1.0), max_level=1).reshaped(shape)
        poses, level = motion(3, seed=2, root=(0.0, 0.0, -0.7)), 0
    times = 3.2 + 0.04 * np.arange(len(poses))  # not starting at 0
    path = write_motion_glb(tmp_path / "motion.glb", m, poses, times, level=level,
                            to_gltf=to_gltf)
    G = gltf_rotation(m.up) if to_gltf is None else to_gltf
    gltf, keys, worlds, skinned = evaluate(path)
    np.testing.assert_allclose(keys, times, rtol=1e-6)
    index = names_index(gltf)
    assert [gltf.nodes[i].name for i in range(12)] == list(JOINT_NAMES)
    for j, name in enumerate(JOINT_NAMES):  # the glpose hierarchy
        parent = [i for i, nd in enumerate(gltf.nodes) if index[name] in (nd.children or [])]
        assert parent == ([] if PARENTS[j] < 0 else [index[JOINT_NAMES[PARENTS[j]]]])
    expected_joints = m.joint_positions(poses) @ G.T
    np.testing.assert_allclose(worlds[:, :12, :3, 3], expected_joints, atol=TOL)
    np.testing.assert_allclose(skinned, m.vertices(poses, level) @ G.T, atol=TOL)
    tris = np.array(gltf.accessors[gltf.meshes[0].primitives[0].indices].count) // 3
    assert tris == len(m.triangles_at(level))


def test_default_frame_is_y_up_with_the_person_facing_plus_z(model, tmp_path):
    G = gltf_rotation((0.0, 0.0, 1.0))
    np.testing.assert_allclose(G, [[1, 0, 0], [0, 0, 1], [0, -1, 0]], atol=1e-12)
    for up in ([0.3, -0.2, 0.9], [0, -1, 0], [0, 1, 0], [-1, 0, 0]):
        R = gltf_rotation(up)
        np.testing.assert_allclose(R @ np.divide(up, np.linalg.norm(up)), [0, 1, 0], atol=1e-12)
        np.testing.assert_allclose(R.T @ R, np.eye(3), atol=1e-12)
    pose = neutral_seated_pose((0.0, 0.0, 0.7)).vector
    pose[DOF_INDEX["alpha4"]] = pose[DOF_INDEX["alpha7"]] = 0.0
    pose[DOF_INDEX["alpha3"]] = pose[DOF_INDEX["alpha6"]] = np.pi / 2  # arms straight forward
    _, _, worlds, _ = evaluate(write_motion_glb(tmp_path / "m.glb", model, pose, [0.0], level=0))
    X = worlds[0, :12, :3, 3]
    root, head, l_sh, l_wr = (X[JOINT_NAMES.index(n)] for n in
                              ("root", "head_top", "l_shoulder", "l_wrist"))
    assert head[1] - root[1] > 0.6  # up the spine is +y
    assert l_sh[0] > 0.1  # the subject's left is +x
    assert l_wr[2] - l_sh[2] > 0.4  # the arms point forward: +z


def test_exact_skin_needs_helper_joints_and_the_plain_skin_is_only_approximate(model, tmp_path):
    poses, times = motion(4, seed=3), np.arange(4) / 25.0
    exact = write_motion_glb(tmp_path / "exact.glb", model, poses, times, level=0)
    plain = write_motion_glb(tmp_path / "plain.glb", model, poses, times, level=0, exact=False)
    gltf_exact, _, _, v_exact = evaluate(exact)
    gltf_plain, _, worlds, v_plain = evaluate(plain)
    G = gltf_rotation(model.up)
    truth = model.vertices(poses, 0) @ G.T
    assert len(gltf_plain.skins[0].joints) == 12 < len(gltf_exact.skins[0].joints)
    helpers = gltf_exact.nodes[13:]
    assert all(not (h.translation or h.rotation or h.children) for h in helpers)
    np.testing.assert_allclose(v_exact, truth, atol=TOL)
    np.testing.assert_allclose(worlds[:, :12, :3, 3], model.joint_positions(poses) @ G.T,
                               atol=TOL)
    assert np.abs(v_plain - truth).max() > 1e-3  # why the helpers exist (module docstring)


def test_refuses_bad_input_and_existing_files(model, tmp_path):
    poses = motion(3)
    path = tmp_path / "m.glb"
    for times, match in (([0.0, 0.1], "3 numbers"), ([0.0, 0.1, 0.1], "strictly increasing"),
                         ([-0.1, 0.0, 0.1], ">= 0"), ([0.0, np.nan, 1.0], "finite"),
                         ([1000.0, 1000.00001, 1000.00002], "float32")):  # fmt: skip
        with pytest.raises(ValueError, match=match):
            write_motion_glb(path, model, poses, times)
    bad = poses.copy()
    bad[1, 4] = np.nan
    with pytest.raises(ValueError, match="non-finite"):
        write_motion_glb(path, model, bad, [0, 1, 2])
    with pytest.raises(ValueError, match="rotation"):
        write_motion_glb(path, model, poses, [0, 1, 2], to_gltf=np.diag([1.0, 1.0, -1.0]))
    assert not path.exists()
    write_motion_glb(path, model, poses, [0, 1, 2])
    before = path.read_bytes()
    with pytest.raises(FileExistsError):
        write_motion_glb(path, model, poses[:1], [0])
    assert path.read_bytes() == before
    write_motion_glb(path, model, poses[:1], [0], overwrite=True)
    assert read_glb_json(path.read_bytes())["asset"]["extras"]["glpose"]["frames"] == 1
    with pytest.raises(InputError, match="bad GLB header"):
        read_glb_json(b"x" * 40, "x.glb")


# --- node: three.js and the Khronos validator (tools/viewer, `npm ci`) -------------------
def _node_tool(script, *args):
    node = shutil.which("node")
    if node is None:
        pytest.skip("node (Node.js) is not installed")
    if not (VIEWER_TOOLS / "node_modules" / "three").is_dir():
        pytest.skip("tools/viewer has no node_modules: run `npm ci` in tools/viewer")
    done = subprocess.run([node, str(VIEWER_TOOLS / script), *map(str, args)],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout)


def test_three_js_plays_and_skins_the_motion_like_glpose(model, tmp_path):
    poses, times = motion(4, seed=4), 0.5 + np.arange(4) / 30.0
    path = write_motion_glb(tmp_path / "motion.glb", model, poses, times, level=1)
    out = _node_tool("skin_oracle.mjs", path, *JOINT_NAMES)
    G = gltf_rotation(model.up)
    np.testing.assert_allclose(out["times"], times, rtol=1e-6)
    np.testing.assert_allclose(out["joints"], model.joint_positions(poses) @ G.T, atol=TOL)
    np.testing.assert_allclose(out["vertices"], model.vertices(poses, 1) @ G.T, atol=TOL)


@pytest.mark.parametrize("exact", [True, False])
def test_khronos_validator_finds_no_issue(model, tmp_path, exact):
    path = write_motion_glb(tmp_path / "motion.glb", model, motion(3), [1.0, 1.04, 1.08],
                            exact=exact)
    report = _node_tool("validate.mjs", path)
    issues = report["issues"]
    assert issues["numErrors"] == issues["numWarnings"] == 0, issues["messages"]
    assert issues["numInfos"] == issues["numHints"] == 0, issues["messages"]
    assert report["info"]["animationCount"] == 1 and report["info"]["hasSkins"]
