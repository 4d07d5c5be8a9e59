"""Exports: BVH checked against an independent reader (PyPI ``bvh``) and an FK written here."""

import csv

import numpy as np
import pytest

bvh = pytest.importorskip("bvh", reason="the test-only BVH reader `bvh` (PyPI) is not installed")

from glpose.body import BodyModel  # noqa: E402
from glpose.export import (  # noqa: E402
    TRC_MARKERS,
    euler_xzy_degrees,
    export_rotation,
    write_bvh,
    write_c3d,
    write_joints_csv,
    write_mesh_sequence,
    write_trc,
)
from glpose.resources import asset_path  # noqa: E402
from glpose.shape import SubjectShape  # noqa: E402
from glpose.skeleton import (  # noqa: E402
    DOF_INDEX,
    JOINT_NAMES,
    PARENTS,
    Pose,
    dof_bounds,
    forward_kinematics,
)
from glpose.tracking import smooth_poses  # noqa: E402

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


# --- export axes, TRC, C3D, smoothing --------------------------------------------------
@pytest.mark.parametrize("up", [(0.0, 0.0, 1.0), (0.0, 0.0, -1.0), (0.3, -0.5, 0.8)])
@pytest.mark.parametrize("target", ["y", "z"])
def test_export_rotation_takes_up_to_the_axis(up, target):
    R = export_rotation(up, target)
    u = np.asarray(up) / np.linalg.norm(up)
    assert np.allclose(R @ R.T, np.eye(3)) and np.linalg.det(R) == pytest.approx(1.0)
    assert np.allclose(R @ u, {"y": [0, 1, 0], "z": [0, 0, 1]}[target])
    assert np.allclose(export_rotation(up, "keep"), np.eye(3))


def test_export_rotation_z_up_to_y_up_is_blenders_inverse():
    """Blender imports a Y-up file into Z-up with (x, y, z) -> (x, -z, y); the export must be
    its inverse so a round trip lands where the calibration had the person."""
    R = export_rotation((0, 0, 1), "y")
    blender_import = np.array([[1, 0, 0], [0, 0, -1], [0, 1, 0]], float)
    assert np.allclose(blender_import @ R, np.eye(3))


def test_bvh_in_the_y_up_export_frame_stands_upright(tmp_path):
    """A Utrecht-like world (up = -z) written Y-up: read back by the bvh package and an FK
    written here, every joint is the world joint turned by the export rotation, and the
    head is above the waist along +Y."""
    up = (0.0, 0.0, -1.0)
    model = BodyModel(ODD_SHAPE, up=up)
    poses = random_poses(4, seed=5, root_low=(-0.5, -0.5, -1.5), root_high=(0.5, 0.5, -0.2))
    seated = Pose.load(asset_path("poses", "seated_ground_truth.json")).vector
    poses[:, 3:] = seated[3:]  # upright: the head above the waist
    R = export_rotation(up, "y")
    path = write_bvh(tmp_path / "m.bvh", poses, ODD_SHAPE, up=up, axes=R, units="m")
    X, names, _ = bvh_positions(open(path).read(), 1.0)
    want = model.joint_positions(poses) @ R.T
    for j, name in enumerate(JOINT_NAMES):
        assert np.allclose(X[:, names.index(name)], want[:, j], atol=1e-4), name
    head, root = X[:, names.index("head_top")], X[:, names.index("root")]
    assert (head[:, 1] - root[:, 1] > 0.4).all()  # poses stay near upright: head above


def _opensim():
    return pytest.importorskip("opensim", reason="OpenSim's Python package (the test "
                               "extra's TRC reader, Linux x86_64) is not installed")


def test_trc_reads_back_in_opensim(tmp_path):
    """OpenSim's own TRCFileAdapter (strict about header keys, X1.. labels and row length)
    reads the file: rate, units, times, marker names and every position."""
    osim = _opensim()
    model = BodyModel(ODD_SHAPE)
    poses = random_poses(6, seed=2)
    X = model.joint_positions(poses)
    times = 4.0 + 0.1 * np.arange(6)
    path = write_trc(tmp_path / "m.trc", X, times, 10.0, units="mm")
    table = osim.TimeSeriesTableVec3(path)
    assert table.getTableMetaDataAsString("DataRate") == "10"
    assert table.getTableMetaDataAsString("Units") == "mm"
    assert list(table.getColumnLabels()) == [m for m, _ in TRC_MARKERS]
    assert np.allclose(list(table.getIndependentColumn()), times)
    for f in range(6):
        row = table.getRowAtIndex(f)
        for k, (_, joint) in enumerate(TRC_MARKERS):
            got = [row[k].get(i) for i in range(3)]
            assert np.allclose(got, 1000 * X[f, JOINT_NAMES.index(joint)], atol=1e-5)


def test_c3d_reads_back_in_ezc3d(tmp_path):
    """ezc3d (the C++ reader, not the `c3d` package that wrote it) reads labels, rate, units,
    the first frame, the screen axes and every point."""
    ezc3d = pytest.importorskip("ezc3d", reason="the test extra's C3D reader is not installed")
    model = BodyModel(ODD_SHAPE)
    poses = random_poses(5, seed=3)
    X = model.joint_positions(poses)
    path = write_c3d(tmp_path / "m.c3d", X, 10.0, first_frame=201, up=(0, 1, 0))
    c = ezc3d.c3d(path)
    point = c["parameters"]["POINT"]
    assert point["LABELS"]["value"] == [m for m, _ in TRC_MARKERS]
    assert point["RATE"]["value"][0] == pytest.approx(10.0)
    assert point["UNITS"]["value"][0].strip() == "mm"
    assert point["Y_SCREEN"]["value"][0] == "+Y"
    assert c["header"]["points"]["first_frame"] == 200  # ezc3d counts from 0
    pts = c["data"]["points"]  # (4, markers, frames), homogeneous
    for k, (_, joint) in enumerate(TRC_MARKERS):
        assert np.allclose(pts[:3, k].T, 1000 * X[:, JOINT_NAMES.index(joint)], atol=0.05)
    assert (c["data"]["meta_points"]["residuals"] == 0).all()  # valid, not "missing"
    path = write_c3d(tmp_path / "down.c3d", X, 10.0, up=(0, 0, -1))  # --export-up keep, z down
    assert [ezc3d.c3d(path)["parameters"]["POINT"][k]["value"][0]
            for k in ("X_SCREEN", "Y_SCREEN")] == ["+X", "-Z"]


def test_joint_csv_confidence_columns(tmp_path):
    X = BodyModel().joint_positions(random_poses(2, seed=1))
    path = write_joints_csv(tmp_path / "j.csv", X, [3, 4], columns={
        "poor": [True, False], "head_precision": [0.5, None]})
    rows = list(csv.DictReader(open(path)))
    assert rows[0]["poor"] == "1" and rows[1]["poor"] == "0"
    assert float(rows[0]["head_precision"]) == 0.5 and rows[1]["head_precision"] == ""
    with pytest.raises(ValueError, match="column 'poor'"):
        write_joints_csv(tmp_path / "k.csv", X, columns={"poor": [True]})


def test_smoothing_is_zero_phase_low_pass():
    """A slow sine passes without lag, a fast one is removed, angles wrap across ±180°."""
    rate, t = 50.0, np.arange(200) / 50.0
    poses = np.zeros((200, 20))
    slow = np.sin(2 * np.pi * 0.5 * t)
    poses[:, 0] = slow + 0.2 * np.sin(2 * np.pi * 20.0 * t)
    poses[:, 4] = np.radians(np.where(np.arange(200) % 2, 179.0, -179.0))  # across ±180°
    out = smooth_poses(poses, 6.0, rate)
    assert np.abs(out[20:-20, 0] - slow[20:-20]).max() < 0.01  # no lag, no 20 Hz left
    assert np.all(np.abs(np.degrees(out[:, 4])) > 178.9)  # stays near ±180°, not 0
    assert np.allclose(smooth_poses(poses[:3], 6.0, rate).shape, (3, 20))  # short: padded less
    with pytest.raises(ValueError, match="Nyquist"):
        smooth_poses(poses, 30.0, rate)
