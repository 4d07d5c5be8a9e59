"""2-D keypoints beside the silhouettes: OpenPose files, the lens, the cost and the fit."""

import importlib.util
import json
import math
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from glpose.body import BodyModel
from glpose.calibration import Rig, load_rig
from glpose.camera import Camera, look_at
from glpose.errors import InputError
from glpose.keypoints import (
    KEYPOINT_CAP,
    KEYPOINT_JOINTS,
    KEYPOINT_SIGMA,
    KEYPOINT_WEIGHT,
    Keypoints,
    KeypointSource,
    keypoint_files,
    model_keypoint_joints,
    read_openpose,
)
from glpose.pipeline import MaskPreparation
from glpose.resources import asset_path
from glpose.skeleton import DOF_NAMES, Pose

TOOL = Path(__file__).resolve().parents[1] / "tools" / "detect_keypoints.py"
# BODY_25 and COCO-17 indices of each KEYPOINT_JOINTS entry, written out from the two
# layouts' published lists (OpenPose's output doc, the COCO keypoint order)
BODY25 = {"l_shoulder": 5, "r_shoulder": 2, "l_elbow": 6, "r_elbow": 3, "l_wrist": 7,
          "r_wrist": 4, "l_hip": 12, "r_hip": 9, "l_knee": 13, "r_knee": 10, "l_ankle": 14,
          "r_ankle": 11}
COCO17 = {"l_shoulder": 5, "r_shoulder": 6, "l_elbow": 7, "r_elbow": 8, "l_wrist": 9,
          "r_wrist": 10, "l_hip": 11, "r_hip": 12, "l_knee": 13, "r_knee": 14, "l_ankle": 15,
          "r_ankle": 16}


def _write(path, people):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps({"version": 1.3, "people": [
        {"pose_keypoints_2d": np.asarray(p, float).ravel().tolist()} for p in people]}))
    return path


def _person(n, layout, conf=0.9):
    """n points, each joint's x its KEYPOINT_JOINTS index * 10 + 100, y its index + 200."""
    points = np.zeros((n, 3))
    for k, j in enumerate(KEYPOINT_JOINTS):
        points[layout[j]] = (100 + 10 * k, 200 + k, conf)
    return points


@pytest.mark.parametrize("n, layout", [(25, BODY25), (17, COCO17)])
def test_openpose_files_are_read_in_either_layout_taking_the_surest_person(tmp_path, n, layout):
    faint = _person(n, layout, conf=0.2) + [5, 5, 0]
    path = _write(tmp_path / "a_000000000007_keypoints.json", [faint, _person(n, layout)])
    got = read_openpose(path)
    assert got[:, 0] == pytest.approx(100 + 10 * np.arange(len(KEYPOINT_JOINTS)))
    assert got[:, 1] == pytest.approx(200 + np.arange(len(KEYPOINT_JOINTS)))
    assert got[:, 2] == pytest.approx(0.9)
    nobody = read_openpose(_write(tmp_path / "b_keypoints.json", []))
    assert not nobody[:, 2].any()


@pytest.mark.parametrize("text, what", [
    ("{not json", "cannot be read as OpenPose JSON"),
    ('{"persons": []}', 'has no "people" list'),
    ('{"people": [{"pose_keypoints_2d": [1, 2, 3, 4, 5, 6]}]}', "2 keypoints; known layouts"),
    ('{"people": [{"pose_keypoints_2d": [1, 2]}]}', "is not a list of (x, y, c)"),
])
def test_a_bad_keypoint_file_is_an_error_that_names_it(tmp_path, text, what):
    path = tmp_path / "cam1" / "x_000000000001_keypoints.json"
    path.parent.mkdir()
    path.write_text(text)
    with pytest.raises(InputError, match="cam1") as err:
        read_openpose(path)
    assert what in str(err.value) and str(path) in str(err.value)


def test_keypoint_files_are_found_per_camera_by_their_frame_number(tmp_path):
    rig = load_rig(asset_path("rigs", "studio.toml"))
    a, b = rig.names[:2]
    _write(tmp_path / a / f"{a}_000000000012_keypoints.json", [])
    _write(tmp_path / a / f"{a}_000000000003_keypoints.json", [])
    _write(tmp_path / f"{b}_json" / "take_000000000012_keypoints.json", [])  # Pose2Sim's layout
    (tmp_path / a / "notes.json").write_text("{}")
    files = keypoint_files(tmp_path, rig)
    assert sorted(files) == sorted([a, b])
    assert sorted(files[a]) == [3, 12] and list(files[b]) == [12]
    source = KeypointSource(tmp_path, rig)
    assert source.missing([3, 5, 12]) == [5] and sorted(source.frame(12)) == sorted([a, b])
    with pytest.raises(InputError, match="holds no keypoint folder"):
        keypoint_files(tmp_path / a, rig)
    with pytest.raises(InputError, match="is not a folder"):
        keypoint_files(tmp_path / "nowhere", rig)


def _camera(dist=None):
    eye = np.array([0.3, -2.5, 1.4])
    R, t = look_at(eye, (0.0, 0.0, 1.0))
    K = np.array([[700.0, 0.0, 330.0], [0.0, 690.0, 235.0], [0.0, 0.0, 1.0]])
    return Camera("c1", K, dist, R, t, (640, 480))


def test_detections_in_a_distorted_image_land_on_the_pinhole_projection():
    cam = _camera(dist=[-0.25, 0.08, 0.001, -0.0005, 0.0])
    rig = Rig([cam], up=(0, 0, 1))
    prep = MaskPreparation(rig)
    rng = np.random.default_rng(3)
    X = rng.uniform([-0.3, -0.3, 0.6], [0.3, 0.3, 1.5], (len(KEYPOINT_JOINTS), 3))
    recorded = np.column_stack([cam.project(X), np.full(len(X), 0.8)])  # through the lens
    recorded[3, 2] = 0.1  # below MIN_CONFIDENCE: not used
    kp = Keypoints.from_recorded({"c1": recorded, "elsewhere": recorded}, prep)
    pinhole = prep.rig[0]
    use = np.arange(len(X)) != 3
    assert np.abs(kp.points[0, use, :2] - pinhole.project_pinhole(X[use])).max() < 1e-4
    assert kp.points[0, 3, 2] == 0 and kp.points[0, use, 2] == pytest.approx(0.8)
    assert kp.used == len(X) - 1


def test_the_cost_is_rho_of_the_distance_at_the_person():
    cams = [_camera(), Camera("c2", *(lambda c: (c.K, None, c.R, c.t + [0.2, 0, 0.5],
                                                  c.size))(_camera()))]
    rig = Rig(cams, up=(0, 0, 1))
    X = np.array([[0.1, 0.05, 1.1]] * len(KEYPOINT_JOINTS))
    points = np.zeros((2, len(KEYPOINT_JOINTS), 3))
    offsets = (0.03, 0.09)  # metres at the person, sideways in each camera
    for i, (cam, d) in enumerate(zip(cams, offsets)):
        z = cam.world_to_camera(X[0])[2]
        points[i, :, :2] = cam.project_pinhole(X) + [d * 0.5 * (cam.K[0, 0] + cam.K[1, 1]) / z, 0]
        points[i, :, 2] = 1.0
    points[0, 5, 2] = 0.5  # a weaker detection counts half, at the same distance
    kp = Keypoints(rig, points)
    counted = np.ones((1, len(KEYPOINT_JOINTS)), bool)
    rho = [math.log(1 + (d / KEYPOINT_SIGMA) ** 2) for d in offsets]  # Cauchy
    assert kp.cost(X[None], counted) == pytest.approx(sum(rho), rel=1e-9)
    assert kp.cost(X[None], ~counted) == pytest.approx(0.0)
    exact = Keypoints(rig, points.copy())
    exact.points[..., :2] = [c.project_pinhole(X) for c in cams]
    assert exact.cost(X[None], counted) == pytest.approx(0.0, abs=1e-12)
    far = exact.points.copy()
    far[:, 0, :2] += 5000.0  # an outlier costs at most its share of the cap, never more
    n = len(KEYPOINT_JOINTS)  # cam c1's weights sum to n - 0.5 (the half-sure detection)
    cap = math.log(1 + KEYPOINT_CAP ** 2)
    assert Keypoints(rig, far).cost(X[None], counted) == pytest.approx(
        cap / (n - 0.5) + cap / n, rel=1e-9)
    behind = X.copy()
    behind[:] = cams[0].center + 2 * (cams[0].center - X[0])
    one = Rig(cams[:1], up=(0, 0, 1))  # a joint behind the camera costs the most
    assert Keypoints(one, points[:1]).cost(behind[None], counted) == pytest.approx(cap)


@pytest.mark.gl
def test_the_fitter_adds_the_keypoints_of_the_parts_it_shows(gl_session, rig):
    from glpose.evaluator import Evaluator
    from glpose.fitting import Fitter
    from glpose.skeleton import dof_bounds

    model = BodyModel(up=rig.up, max_level=1)
    truth = Pose.load(asset_path("poses", "seated_ground_truth.json")).vector
    joints = model_keypoint_joints(model, truth)
    points = np.zeros((len(rig), len(KEYPOINT_JOINTS), 3))
    for i, cam in enumerate(rig):
        points[i, :, :2] = np.nan_to_num(cam.project_pinhole(np.nan_to_num(joints)))
        points[i, :, 2] = np.where(np.isfinite(joints[:, 0]), 1.0, 0.0)
    kp = Keypoints(rig, points)
    moved = truth.copy()
    moved[DOF_NAMES.index("alpha3")] += 0.5  # the left shoulder: elbow and wrist move
    poses = np.stack([truth, moved])
    with Evaluator(model, rig, scale=0.25, level=1, ctx=gl_session) as ev:
        ev.set_observed(ev.render_masks(truth[None])[0])
        bounds = dof_bounds(np.full(3, -5.0), np.full(3, 5.0))
        plain = Fitter(ev, model, bounds)
        cued = Fitter(ev, model, bounds, keypoints=kp)
        for visible in (None, ("torso",), ("torso", "left_upper_arm")):
            extra = cued.costs(poses, visible) - plain.costs(poses, visible)
            shown = ["l_shoulder", "r_shoulder"] if visible == ("torso",) else \
                ["l_shoulder", "r_shoulder", "l_elbow"] if visible else \
                [j for j in KEYPOINT_JOINTS if np.isfinite(joints[KEYPOINT_JOINTS.index(j), 0])]
            counted = np.array([j in shown for j in KEYPOINT_JOINTS])[None].repeat(2, 0)
            J = np.nan_to_num(np.stack([model_keypoint_joints(model, p) for p in poses]))
            assert extra == pytest.approx(KEYPOINT_WEIGHT * kp.cost(J, counted), abs=1e-9)
            half = Fitter(ev, model, bounds, keypoints=Keypoints(rig, points, 0.2))
            assert half.costs(poses, visible) - plain.costs(poses, visible) == pytest.approx(
                0.2 * kp.cost(J, counted), abs=1e-9)
            assert extra[0] == pytest.approx(0.0, abs=1e-9)  # the truth has no keypoint cost
            assert (extra[1] > 0.1) == (visible != ("torso",))  # the arm counts once shown


def test_the_detector_tool_writes_body25_that_glpose_reads_back(tmp_path):
    spec = importlib.util.spec_from_file_location("detect_keypoints", TOOL)
    tool = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(tool)  # imports cv2 and numpy only; mediapipe when it runs
    w, h = 640, 480
    marks = [SimpleNamespace(x=(10 + i) / w, y=(100 + 2 * i) / h, visibility=0.5 + i / 100)
             for i in range(33)]
    path = tmp_path / "cam1_000000000004_keypoints.json"
    tool.write_json(path, tool._body25(marks, w, h), overwrite=False)
    got = read_openpose(path)
    mediapipe = {"l_shoulder": 11, "r_shoulder": 12, "l_elbow": 13, "r_elbow": 14,
                 "l_wrist": 15, "r_wrist": 16, "l_hip": 23, "r_hip": 24, "l_knee": 25,
                 "r_knee": 26, "l_ankle": 27, "r_ankle": 28}  # MediaPipe Pose's landmark list
    for k, j in enumerate(KEYPOINT_JOINTS):
        i = mediapipe[j]
        assert got[k] == pytest.approx([10 + i - 0.5, 100 + 2 * i - 0.5, 0.5 + i / 100],
                                       abs=1e-3)
    with pytest.raises(SystemExit, match="exists"):
        tool.write_json(path, None, overwrite=False)
    tool.write_json(path, None, overwrite=True)
    assert not read_openpose(path)[:, 2].any()


@pytest.mark.gl
def test_track_takes_keypoints_and_reports_them_per_frame(gl_session, tmp_path, caplog):
    from _truth_sequence import save_truth_sequence

    from glpose.cli import main

    rig, model, truth = save_truth_sequence(gl_session, tmp_path / "masks", step=10)
    joints = model_keypoint_joints(model, truth)
    for cam in rig:  # detections of frame 0 only, at the true joints; hips and legs unseen
        flat = np.zeros((25, 3))
        for k, j in enumerate(KEYPOINT_JOINTS):
            if np.isfinite(joints[k, 0]):
                flat[BODY25[j]] = (*cam.project(joints[k]), 0.9)
        _write(tmp_path / "kp" / cam.name / f"{cam.name}_000000000000_keypoints.json", [flat])
    out = tmp_path / "out"
    argv = ["track", "--calib", str(asset_path("rigs", "studio.toml")), "--masks",
            str(tmp_path / "masks"), "--scale", "0.25", "--quiet", "--no-overlay",
            "--keypoints", str(tmp_path / "kp"), "--out", str(out)]
    assert main(argv) == 0
    assert "no keypoint file for 1 of the 2 selected frames (10)" in caplog.text
    rows = [json.loads(line) for line in (out / "results.jsonl").read_text().splitlines()]
    assert rows[0]["keypoints"]["used"] == 6 * len(rig)  # shoulders, elbows, wrists
    assert max(rows[0]["keypoints"]["residual_px"].values()) < 3.0
    assert rows[1]["keypoints"]["used"] == 0
    assert set(rows[1]["keypoints"]["residual_px"].values()) == {None}
    assert str(tmp_path / "kp") in (out / "config.toml").read_text()
    for f in (tmp_path / "kp").rglob("*.json"):
        f.rename(f.with_name(f.name.replace("_000000000000_", "_000000000005_")))
    assert main(argv[:-1] + [str(tmp_path / "none")]) == 2  # no file for any frame
    assert not (tmp_path / "none").exists()


def test_a_view_with_left_and_right_swapped_costs_at_most_its_swap_cost():
    from glpose.keypoints import KEYPOINT_SWAP_COST, MIRROR

    cam = _camera()
    rig = Rig([cam], up=(0, 0, 1))
    rng = np.random.default_rng(5)
    X = rng.uniform([-0.3, -0.1, 0.7], [0.3, 0.1, 1.4], (len(KEYPOINT_JOINTS), 3))
    counted = np.ones((1, len(X)), bool)
    right = np.column_stack([cam.project_pinhole(X), np.ones(len(X))])
    assert [KEYPOINT_JOINTS[m] for m in MIRROR[:4]] == ["r_shoulder", "l_shoulder",
                                                         "r_elbow", "l_elbow"]
    swapped = right[MIRROR]
    assert Keypoints(rig, swapped[None]).cost(X[None], counted) == pytest.approx(
        KEYPOINT_SWAP_COST, abs=1e-9)  # swapped, exactly: the swap's cost alone
    shifted = right.copy()
    shifted[:, 0] += 3.0  # a small error: the labels as given are the cheaper reading
    d = 3.0 * cam.world_to_camera(X)[:, 2] / (0.5 * (cam.K[0, 0] + cam.K[1, 1]))
    assert Keypoints(rig, shifted[None]).cost(X[None], counted) == pytest.approx(
        np.mean(np.log1p((d / KEYPOINT_SIGMA) ** 2)), rel=1e-9)


def test_one_frames_keypoints_are_found_in_either_layout(tmp_path):
    from glpose.keypoints import one_frame_keypoints

    rig = load_rig(asset_path("rigs", "studio.toml"))
    a, b, c = rig.names[:3]
    _write(tmp_path / f"{a}_keypoints.json", [_person(25, BODY25)])
    _write(tmp_path / b / f"{b}_000000000042_keypoints.json", [_person(17, COCO17)])
    found = one_frame_keypoints(tmp_path, rig)
    assert sorted(found) == sorted([a, b])  # the others have no file: left out
    assert found[a] == pytest.approx(found[b])
    _write(tmp_path / f"{c}_json" / "x_000000000001_keypoints.json", [])
    _write(tmp_path / f"{c}_json" / "x_000000000002_keypoints.json", [])
    with pytest.raises(InputError, match="holds 2 keypoint files; fitting one frame"):
        one_frame_keypoints(tmp_path, rig)
    with pytest.raises(InputError, match="holds no keypoint file"):
        one_frame_keypoints(tmp_path / b, rig)  # a file, no camera's layout


@pytest.mark.gl
def test_fit_takes_one_frames_keypoints(gl_session, tmp_path):
    import cv2

    from glpose.cli import main
    from glpose.evaluator import Evaluator

    rig = load_rig(asset_path("rigs", "studio.toml"))
    model = BodyModel(up=rig.up, max_level=2)
    truth = Pose.load(asset_path("poses", "seated_ground_truth.json")).vector
    with Evaluator(model, rig, ctx=gl_session) as ev:
        masks = ev.render_masks(truth[None])[0]
    (tmp_path / "masks").mkdir()
    joints = model_keypoint_joints(model, truth)
    for i, cam in enumerate(rig):
        cv2.imwrite(str(tmp_path / "masks" / f"{cam.name}.png"),
                    masks[i, : cam.height, : cam.width].astype(np.uint8) * 255)
        if i:  # the first camera has no detections
            flat = np.zeros((25, 3))
            for k, j in enumerate(KEYPOINT_JOINTS):
                if np.isfinite(joints[k, 0]):
                    flat[BODY25[j]] = (*cam.project(joints[k]), 0.9)
            _write(tmp_path / "kp" / f"{cam.name}_keypoints.json", [flat])
    out = tmp_path / "result.json"
    assert main(["fit", "--calib", str(asset_path("rigs", "studio.toml")), "--masks",
                 str(tmp_path / "masks"), "--method", "hierarchical", "--scale", "0.25",
                 "--quiet", "--keypoints", str(tmp_path / "kp"), "--out", str(out)]) == 0
    result = json.loads(out.read_text())
    assert result["keypoints"]["used"] == 6 * (len(rig) - 1)
    residual = result["keypoints"]["residual_px"]
    assert residual[rig.names[0]] is None and max(v for v in residual.values() if v) < 4.0
    assert main(["fit", "--calib", str(asset_path("rigs", "studio.toml")), "--masks",
                 str(tmp_path / "masks"), "--keypoints", str(tmp_path / "masks"), "--quiet",
                 "--out", str(tmp_path / "other.json")]) == 2  # no keypoint file there
    assert not (tmp_path / "other.json").exists()


def _exact_keypoints(rig, model, pose):
    """Keypoints at the projections of the pose's joints, every one sure."""
    joints = model_keypoint_joints(model, pose)
    points = np.zeros((len(rig), len(KEYPOINT_JOINTS), 3))
    for i, cam in enumerate(rig):
        points[i, :, :2] = cam.project_pinhole(np.nan_to_num(joints))
        points[i, :, 2] = np.isfinite(joints).all(axis=1)
    return Keypoints(rig, points)


def test_the_hips_are_triangulated_where_the_views_agree(rig):
    from glpose.hull import SilhouetteTest

    model = BodyModel(up=rig.up, body="seated")
    from glpose.skeleton import neutral_seated_pose

    pose = Pose(np.r_[neutral_seated_pose().vector, np.zeros(8)])
    pose["alpha8"] = pose["alpha10"] = 90.0  # seated: the thighs forward
    pose["alpha0"], pose["beta0"], pose["root_x"] = 20.0, 35.0, 0.1
    joints = model_keypoint_joints(model, pose.vector)
    hips = joints[[KEYPOINT_JOINTS.index("l_hip"), KEYPOINT_JOINTS.index("r_hip")]].mean(0)
    kp = _exact_keypoints(rig, model, pose.vector)
    exact = kp.hip_centre()  # perspective: the 2-D midpoints are not quite the projections
    assert np.abs(exact - hips).max() < 0.003  # of the 3-D one (1 mm here)
    left, r = KEYPOINT_JOINTS.index("l_hip"), KEYPOINT_JOINTS.index("r_hip")
    kp.points[0, [left, r]] = kp.points[0, [r, left]]  # left and right swapped: the same midpoint
    kp.points[1, r, :2] = (5.0, 470.0)  # a detection far off: its view agrees with nothing
    assert np.abs(kp.hip_centre() - hips).max() < 0.003
    two = Keypoints(Rig(list(rig)[:2], up=rig.up), kp.points[:2].copy())
    assert two.hip_centre() is None  # two views that disagree place nothing
    kp.points[2:, r, 2] = 0.0  # one view left with both hips
    assert kp.hip_centre() is None
    empty = [np.zeros((c.height, c.width), bool) for c in rig]
    assert _exact_keypoints(rig, model, pose.vector).hip_centre(SilhouetteTest(rig, empty)) is None


def test_keypoints_widen_the_root_box_to_a_leaning_seated_bodys_hips():
    """Pose 15 of benchmarks/random_rigs.py's seed 1 (the seated body bent 56 degrees forward,
    its neck 58 more, on four random cameras): the head top's band puts the root box below
    the root, and that fit failed (the root 202 mm off). The hips of exact detections put
    the root inside a box that holds the old one."""
    import sys

    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))
    from random_rigs import make_case

    from glpose.pipeline import search_bounds

    model = BodyModel(up=(0, 0, 1), body="seated")
    _, truth, rig, masks = make_case(15, 1, model, 1.5)

    def holds(b, point):
        return bool(np.all((b[0, :3] <= point) & (point <= b[1, :3])))

    before = search_bounds(rig, masks, model)
    assert not holds(before, truth[:3])  # what the test is about
    after = search_bounds(rig, masks, model, _exact_keypoints(rig, model, truth))
    assert holds(after, truth[:3])
    assert holds(after, before[0, :3]) and holds(after, before[1, :3])
    np.testing.assert_array_equal(after[:, 3:], before[:, 3:])  # the angles as they were
    far = _exact_keypoints(rig, model, truth)
    far.points[..., 2] = 0.0  # no hips detected: the silhouettes' box alone
    np.testing.assert_array_equal(search_bounds(rig, masks, model, far), before)
