"""Exports: BVH checked against an independent reader (PyPI ``bvh``) and an FK written here."""

import csv

import numpy as np
import pytest

bvh = pytest.importorskip("bvh", reason="the test-only BVH reader `bvh` (PyPI) is not installed")

from glpose.body import BodyModel  # noqa: E402
from glpose.export import (  # noqa: E402
    euler_xzy_degrees,
    write_bvh,
    write_joints_csv,
    write_mesh_sequence,
)
from glpose.shape import SubjectShape  # noqa: E402
from glpose.skeleton import (  # noqa: E402
    DOF_INDEX,
    JOINT_NAMES,
    PARENTS,
    dof_bounds,
    forward_kinematics,
)

ODD_SHAPE = SubjectShape(torso_length=0.55, shoulder_width=0.41, shoulder_drop=0.045,
                         neck_length=0.08, head_height=0.23, upper_arm_length=0.33,
                         forearm_length=0.24)  # fmt: skip


# --- an independent BVH forward kinematics -------------------------------------------
def _axis_rotation(axis, degrees):
    a = np.radians(degrees)
    c, s = np.cos(a), np.sin(a)
    i, j = {"X": (1, 2), "Y": (2, 0), "Z": (0, 1)}[axis]
    m = np.eye(3)
    m[i, i], m[i, j], m[j, i], m[j, j] = c, -s, s, c
    return m


def bvh_positions(text, scale):
    """Joint positions (F, J, 3) in metres and names, from parsed HIERARCHY + MOTION.

    Per joint: ``T = T_parent @ Trans(OFFSET + position channels) @ R(1st) @ R(2nd) @ ...``
    with the rotation channels multiplied in the order they are listed.
    """
    mocap = bvh.Bvh(text)
    names = mocap.get_joints_names()
    out = np.zeros((mocap.nframes, len(names), 3))
    for f in range(mocap.nframes):
        world = {}
        for k, name in enumerate(names):
            channels = mocap.joint_channels(name)
            values = mocap.frame_joint_channels(f, name, channels)
            t = np.array(mocap.joint_offset(name))
            R = np.eye(3)
            for ch, v in zip(channels, values):
                if ch.endswith("position"):
                    t = t + v * (np.array(["X", "Y", "Z"]) == ch[0])
                else:
                    R = R @ _axis_rotation(ch[0], v)
            local = np.eye(4)
            local[:3, :3], local[:3, 3] = R, t
            parent = mocap.joint_parent(name)
            world[name] = local if parent is None else world[parent.name] @ local
            out[f, k] = world[name][:3, 3] / scale
    return out, names, mocap


def random_poses(n, seed, root_low=(-1.0, -1.0, 0.2), root_high=(1.0, 1.0, 1.5)):
    rng = np.random.default_rng(seed)
    lo, hi = dof_bounds(root_low, root_high)
    poses = rng.uniform(lo, hi, size=(n, len(lo)))
    corners = rng.integers(0, 2, size=(n // 4, len(lo)))  # some poses at the bounds
    poses[: n // 4] = np.where(corners, hi, lo)
    return poses


@pytest.mark.parametrize("up", [(0.0, 0.0, 1.0), (0.0, 0.0, -1.0)])
@pytest.mark.parametrize("shape", [SubjectShape(), ODD_SHAPE], ids=["default", "odd"])
def test_bvh_positions_match_forward_kinematics(tmp_path, up, shape):
    poses = random_poses(40, seed=7)
    path = tmp_path / "motion.bvh"
    write_bvh(path, poses, shape, up=up)
    got, names, mocap = bvh_positions(path.read_text(), scale=100.0)  # default units: cm
    assert sorted(names) == sorted(JOINT_NAMES)
    for name, parent in zip(JOINT_NAMES, PARENTS):
        node = mocap.joint_parent(name)
        assert (node.name if node is not None else None) == (
            JOINT_NAMES[parent] if parent >= 0 else None
        )
    assert mocap.nframes == len(poses)
    assert mocap.frame_time == pytest.approx(1 / 25)
    _, expected = forward_kinematics(poses, shape, up=up)
    order = [JOINT_NAMES.index(n) for n in names]
    err = np.abs(got - expected[:, order]).max()
    assert err < 1e-3, f"max joint error {err * 1000:.3f} mm"


def test_bvh_layout_units_and_leaves(tmp_path):
    shape = ODD_SHAPE
    path = tmp_path / "m.bvh"
    pose = random_poses(4, seed=3)
    write_bvh(path, pose, shape, units="m", frame_time=0.04)
    text = path.read_text()
    got, names, mocap = bvh_positions(text, scale=1.0)
    _, expected = forward_kinematics(pose, shape)
    assert np.abs(got - expected[:, [JOINT_NAMES.index(n) for n in names]]).max() < 1e-3
    assert text.count("End Site") == 3
    assert mocap.joint_channels("root") == [
        "Xposition", "Yposition", "Zposition", "Xrotation", "Zrotation", "Yrotation"
    ]  # fmt: skip
    for name in JOINT_NAMES[1:]:
        assert mocap.joint_channels(name) == ["Xrotation", "Zrotation", "Yrotation"]
    # rest pose in the HIERARCHY: y up the spine, arms hanging down, left arm at +x
    neck = np.array(mocap.joint_offset("clavicle_neck"))
    assert np.allclose(neck, [0, shape.torso_length, 0], atol=1e-6)
    assert np.allclose(mocap.joint_offset("clavicle_left"), neck, atol=1e-6)
    assert np.allclose(mocap.joint_offset("clavicle_right"), neck, atol=1e-6)
    assert np.allclose(mocap.joint_offset("l_shoulder"),
                       [shape.shoulder_width / 2, -shape.shoulder_drop, 0], atol=1e-6)  # fmt: skip
    assert np.allclose(mocap.joint_offset("l_elbow"), [0, -shape.upper_arm_length, 0], atol=1e-6)
    # joints without DOF have zero rotation channels
    for name in ("head_base", "head_top", "l_wrist", "r_wrist"):
        values = mocap.frames_joint_channels(name, ["Xrotation", "Zrotation", "Yrotation"])
        assert np.allclose(values, 0, atol=1e-5)


def test_bvh_units_scale(tmp_path):
    pose = random_poses(2, seed=5)
    write_bvh(tmp_path / "cm.bvh", pose, ODD_SHAPE)
    write_bvh(tmp_path / "mm.bvh", pose, ODD_SHAPE, units="mm")
    cm = bvh.Bvh((tmp_path / "cm.bvh").read_text())
    mm = bvh.Bvh((tmp_path / "mm.bvh").read_text())
    assert np.allclose(np.array(mm.joint_offset("l_elbow")),
                       10 * np.array(cm.joint_offset("l_elbow")))  # fmt: skip
    with pytest.raises(ValueError, match="units"):
        write_bvh(tmp_path / "x.bvh", pose, ODD_SHAPE, units="inch")


def test_euler_decomposition_including_gimbal_lock():
    rng = np.random.default_rng(0)
    q, _ = np.linalg.qr(rng.normal(size=(200, 3, 3)))
    q = q * np.sign(np.linalg.det(q))[:, None, None]
    locked = [_axis_rotation("X", a) @ _axis_rotation("Z", z) @ _axis_rotation("Y", b)
              for a, z, b in [(30, 90, 40), (-120, -90, 75), (0, 90, 0), (170, -90, -170)]]
    R = np.concatenate([q, np.array(locked)])
    angles = euler_xzy_degrees(R)
    rebuilt = np.array([_axis_rotation("X", x) @ _axis_rotation("Z", z) @ _axis_rotation("Y", y)
                        for x, z, y in angles])  # fmt: skip
    assert np.abs(rebuilt - R).max() < 1e-9


def test_bvh_refuses_to_overwrite(tmp_path):
    path = tmp_path / "m.bvh"
    pose = np.zeros(20)
    pose[DOF_INDEX["root_z"]] = 0.7
    write_bvh(path, pose, SubjectShape())
    before = path.read_text()
    with pytest.raises(FileExistsError, match="m.bvh"):
        write_bvh(path, random_poses(3, 1), SubjectShape())
    assert path.read_text() == before
    write_bvh(path, random_poses(3, 1), SubjectShape(), overwrite=True)
    assert bvh.Bvh(path.read_text()).nframes == 3
    assert [p.name for p in tmp_path.iterdir()] == ["m.bvh"]  # no temporary left behind
    with pytest.raises(FileNotFoundError, match="does not exist"):
        write_bvh(tmp_path / "missing" / "m.bvh", pose, SubjectShape())
    with pytest.raises(ValueError, match="shape"):
        write_bvh(tmp_path / "bad.bvh", np.zeros((2, 19)), SubjectShape())


def test_joints_csv_round_trip(tmp_path):
    poses = random_poses(6, seed=11)
    _, X = forward_kinematics(poses, ODD_SHAPE)
    path = tmp_path / "joints.csv"
    frames = np.arange(10, 16)
    write_joints_csv(path, X, frame_indices=frames)
    with open(path, newline="") as f:
        header = next(csv.reader(f))
    assert header == ["frame"] + [f"{n}_{a}" for n in JOINT_NAMES for a in "xyz"]
    data = np.loadtxt(path, delimiter=",", skiprows=1)
    assert np.array_equal(data[:, 0], frames)
    assert np.abs(data[:, 1:].reshape(-1, 12, 3) - X).max() < 1e-6
    with pytest.raises(FileExistsError, match="joints.csv"):
        write_joints_csv(path, X)
    write_joints_csv(path, X[0], overwrite=True)  # a single (12, 3) frame
    assert np.loadtxt(path, delimiter=",", skiprows=1).shape == (37,)
    with pytest.raises(ValueError, match="frame_indices"):
        write_joints_csv(tmp_path / "b.csv", X, frame_indices=[1, 2])


def test_mesh_sequence(tmp_path):
    trimesh = pytest.importorskip("trimesh")
    model = BodyModel(shape=ODD_SHAPE, max_level=1)
    poses = random_poses(3, seed=2)
    folder = tmp_path / "meshes"
    paths = write_mesh_sequence(folder, model, poses, level=1)
    names = sorted(p.name for p in folder.iterdir())
    assert names == [f"frame_{i:06d}.obj" for i in range(3)]
    expected = model.vertices(poses, 1)
    for path, v in zip(paths, expected):
        mesh = trimesh.load(path, process=False, force="mesh")
        assert mesh.vertices.shape == v.shape
        assert np.abs(mesh.vertices - v).max() < 1e-5
        assert len(mesh.faces) == 2 * len(model.faces_at(1))
    stamp = [p.stat().st_mtime_ns for p in sorted(folder.iterdir())]
    with pytest.raises(FileExistsError, match="frame_000000.obj"):
        write_mesh_sequence(folder, model, poses, level=1)
    assert [p.stat().st_mtime_ns for p in sorted(folder.iterdir())] == stamp
    write_mesh_sequence(folder, model, poses[:2], level=1, fmt="ply")
    assert len(list(folder.glob("*.ply"))) == 2
    write_mesh_sequence(folder, model, poses, level=1, overwrite=True)
    with pytest.raises(ValueError, match="format"):
        write_mesh_sequence(folder, model, poses, level=1, fmt="stl")
