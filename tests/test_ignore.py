"""Ignored pixels (``--ignore-masks``, :meth:`Evaluator.set_ignored`): what the cameras see that is
not the person (a chair) counts in neither the model's nor the observed silhouette. Oracles:
the numpy count of the evaluator's own read-back masks, and the cost of the true pose on
silhouettes without the object."""

import json

import cv2
import numpy as np
import pytest

from glpose.body import BodyModel
from glpose.cli import main
from glpose.errors import InputError
from glpose.evaluator import Evaluator, outline_pixels
from glpose.fitness import xor
from glpose.pipeline import MaskPreparation, load_ignore_masks, mpjpe
from glpose.resources import asset_path
from glpose.skeleton import DOF_INDEX, Pose, neutral_seated_pose
from glpose.synthetic import camera_images, damage_mask

pytestmark = pytest.mark.gl
STUDIO = str(asset_path("rigs", "studio.toml"))


@pytest.fixture(scope="module")
def model(rig):
    return BodyModel(up=rig.up, max_level=3)


def chair_back(camera):
    """(h, w) bool: a post 0.3 m behind-left of the seated person, from the floor to 1.1 m
    (the studio rig is z up, the person faces -y), projected into ``camera``."""
    x, y = np.meshgrid([0.25, 0.33], [0.22, 0.30])
    corners = np.array([[a, b, z] for a, b in zip(x.ravel(), y.ravel()) for z in (0.0, 1.1)])
    uv = camera.project(corners).astype(np.int32)
    out = np.zeros((camera.height, camera.width), np.uint8)
    cv2.fillConvexPoly(out, cv2.convexHull(uv), 1)
    return out > 0


@pytest.mark.parametrize("raster", ["draw", "compute"])
def test_ignored_pixels_count_in_neither_silhouette(gl_ctx, rig, model, raster):
    """Every count, through the full draw and through the fixed-part atlas of a swarm (one
    forearm moving), equals the numpy count of the read-back masks with the ignored pixels
    left out; clearing the ignore masks restores the counts before."""
    rng = np.random.default_rng(3)
    base = neutral_seated_pose().vector
    poses = np.repeat(base[None], 6, axis=0)
    poses[:, DOF_INDEX["alpha4"]] += np.radians(rng.uniform(-40, 40, 6))
    poses[:, DOF_INDEX["beta3"]] += np.radians(rng.uniform(-40, 40, 6))
    with Evaluator(model, rig, level=1, scale=0.5, ctx=gl_ctx, raster=raster) as ev:
        ev.set_observed(list(ev.render_masks(base)[0]))
        before = ev.evaluate(poses)
        ignored = []
        for cam in ev.cameras:  # the right half of every image below its middle row
            g = np.zeros((cam.height, cam.width), bool)
            g[cam.height // 2 :, cam.width // 2 :] = True
            ignored.append(g)
        ev.set_ignored({c.name: g for c, g in zip(ev.cameras, ignored)})
        masks = ev.render_masks(poses)
        keep = ~ev.ignore_masks[None]
        expected_model = (masks & keep).sum(axis=(2, 3))
        expected_overlap = (masks & keep & ev.observed_masks[None]).sum(axis=(2, 3))
        assert (expected_model < masks.sum(axis=(2, 3))).all()  # something is ignored
        model_px, overlap_px = ev.evaluate(poses)
        assert np.array_equal(model_px, expected_model)
        assert np.array_equal(overlap_px, expected_overlap)
        T = model.joint_transforms(poses)
        for _ in range(2):  # the forearm's swarm: the rest drawn once into the fixed atlas
            model_px, overlap_px = ev.evaluate_transforms(T, groups=[len(T)])
            assert np.abs(model_px - expected_model).max() <= 2
            assert np.abs(overlap_px - expected_overlap).max() <= 2
        assert not (ev.observed_masks & ev.ignore_masks).any()
        ev.set_ignored(None)
        after = ev.evaluate(poses)
    assert np.array_equal(after[0], before[0]) and np.array_equal(after[1], before[1])


@pytest.mark.parametrize("raster", ["draw", "compute"])
def test_an_ignored_object_costs_the_true_pose_nothing(gl_ctx, rig, model, raster):
    """A chair post beside the person is silhouette the body cannot explain: it raises the
    true pose's ``xor`` cost. Ignored, the cost is exactly the one on silhouettes without the
    post (the post's pixels count nowhere), and the observed outline no longer includes it."""
    truth = neutral_seated_pose().vector
    person = camera_images(model, rig, truth[None], ctx=gl_ctx)[0]
    post = [chair_back(c) for c in rig]
    assert all(p.sum() > 500 for p in post)
    with Evaluator(model, rig, level=1, scale=0.5, ctx=gl_ctx, raster=raster) as ev:
        def cost(masks, ignore=None):
            ev.set_ignored(ignore)
            ev.set_observed(masks)
            return float(xor(*ev.evaluate(truth[None]), ev.observed_pixels)[0])

        clean = cost(person, post)
        with_post = cost([m | p for m, p in zip(person, post)])
        ignored = cost([m | p for m, p in zip(person, post)], post)
        outline = ev.observed_outline.copy()
        cost(person, post)
        assert np.array_equal(ev.observed_outline, outline)
    assert with_post > clean + 0.2
    assert ignored == pytest.approx(clean, abs=1e-12)


def test_outline_pixels_skip_the_edge_of_ignored_pixels():
    square = np.zeros((40, 60), bool)
    square[10:30, 10:30] = True  # 20 x 20: 76 outline pixels
    assert outline_pixels(square) == 76
    ignored = np.zeros_like(square)
    ignored[:, 30:] = True  # beside the square's right side: that side (corners apart)
    assert outline_pixels(square, ignored) == 76 - 18  # is no outline
    ignored[:, 25:] = True  # over the square's right quarter: 15 x 20 left, its cut edge
    assert outline_pixels(square, ignored) == 15 + 15 + 18  # no outline either


def write_pngs(folder, masks, names):
    folder.mkdir(exist_ok=True)
    for name, m in zip(names, masks):
        cv2.imwrite(str(folder / f"{name}.png"), np.asarray(m, np.uint8) * 255)


def test_load_ignore_masks_and_their_errors(rig, tmp_path):
    names = rig.names
    empty = np.zeros((480, 640), bool)
    post = chair_back(rig[0])
    write_pngs(tmp_path / "ok", [post], names[:1])  # one camera only: the others ignore nothing
    loaded = load_ignore_masks(tmp_path / "ok", rig)
    assert list(loaded) == [names[0]] and np.array_equal(loaded[names[0]], post)
    prepare = MaskPreparation(rig, rig.up, ignore=loaded)
    silhouettes = prepare([empty] * len(rig))  # the ignored pixels join every silhouette
    assert np.array_equal(silhouettes[0], post) and not any(m.any() for m in silhouettes[1:])
    with pytest.raises(InputError, match="not found"):
        load_ignore_masks(tmp_path / "missing", rig)
    (tmp_path / "none").mkdir()
    with pytest.raises(InputError, match="no <camera>.png"):
        load_ignore_masks(tmp_path / "none", rig)
    write_pngs(tmp_path / "typo", [post], ["kam_0"])
    with pytest.raises(InputError, match="named for no camera") as err:
        load_ignore_masks(tmp_path / "typo", rig)
    assert "kam_0.png" in str(err.value)
    write_pngs(tmp_path / "small", [post[::2, ::2]], names[:1])
    with pytest.raises(InputError, match="320x240 but camera"):
        load_ignore_masks(tmp_path / "small", rig)
    write_pngs(tmp_path / "full", [~empty], names[:1])
    with pytest.raises(InputError, match="whole image"):
        load_ignore_masks(tmp_path / "full", rig)


def test_fit_with_a_chair_ignored(gl_session, rig, model, tmp_path):
    """``glpose fit --ignore-masks``: the person beside a chair post, damaged silhouettes. With the
    post ignored the fit lands on the person, the result's counts and quality leave the post
    out (without ``--ignore-masks`` the same fit is 10 mm off but flagged poor, at a mean IoU of
    0.77), and the dump paints it grey."""
    truth = neutral_seated_pose().vector.copy()
    truth[DOF_INDEX["gamma3"]] += np.radians(25)  # the left arm out, towards the post
    rng = np.random.default_rng(5)
    person = camera_images(model, rig, truth[None], ctx=gl_session)[0]
    post = [chair_back(c) for c in rig]
    write_pngs(tmp_path / "masks", [damage_mask(m | p, rng) for m, p in zip(person, post)],
               rig.names)
    write_pngs(tmp_path / "ignore", [cv2.dilate(p.astype(np.uint8), np.ones((7, 7))) > 0
                                     for p in post], rig.names)
    out = tmp_path / "result.json"
    argv = ["fit", "--calib", STUDIO, "--masks", str(tmp_path / "masks"), "--ignore-masks",
            str(tmp_path / "ignore"), "--scale", "0.25", "--quiet", "--out", str(out),
            "--dump", str(tmp_path / "dump")]
    assert main(argv) == 0
    result = json.loads(out.read_text())
    body = BodyModel(up=rig.up)
    error, _ = mpjpe(body.joint_positions(Pose.load(out).vector), body.joint_positions(truth))
    assert error < 30.0
    for cam in result["cameras"].values():
        assert cam["iou"] > 0.85  # the post is in no count
    assert not result["quality"]["poor"]
    dump = cv2.cvtColor(cv2.imread(str(tmp_path / "dump" / f"overlap_{rig.names[0]}.png")),
                        cv2.COLOR_BGR2RGB)
    grey = (dump == (96, 96, 96)).all(axis=2)
    assert grey.sum() > 100


def test_a_track_records_its_ignore_masks(rig, tmp_path):
    """``--resume`` must notice changed ignore masks: the run's recorded settings name the
    folder and the inputs digest covers its files."""
    from glpose.sequence import TrackSettings, ignore_files, result_settings

    write_pngs(tmp_path / "ignore", [chair_back(rig[1])], rig.names[1:2])
    settings = TrackSettings(calib=STUDIO, masks=str(tmp_path),
                             ignore_masks=str(tmp_path / "ignore"))
    files = ignore_files(settings, rig)
    assert files == [str(tmp_path / "ignore" / f"{rig.names[1]}.png")]
    before = result_settings(settings, rig, files=files)
    assert before["ignore_masks"] == str(tmp_path / "ignore")
    write_pngs(tmp_path / "ignore", [chair_back(rig[1]) | chair_back(rig[0])], rig.names[1:2])
    assert result_settings(settings, rig, files=files)["inputs"] != before["inputs"]
