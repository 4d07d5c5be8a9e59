"""Debug dumps and observed-mask preparation (glpose.overlap), and the render / info / bench
commands."""

import json

import cv2
import numpy as np
import pytest

from glpose.body import BodyModel
from glpose.calibration import load_rig
from glpose.evaluator import Evaluator
from glpose.overlap import (
    BOTH,
    MODEL_ONLY,
    OBSERVED_ONLY,
    dump_overlaps,
    dump_pose,
    overlap_figures,
    overlap_image,
    prepare_mask,
)
from glpose.resources import asset_path
from glpose.skeleton import Pose, neutral_seated_pose

pytestmark = pytest.mark.gl


def test_prepare_mask_is_area_downsampling_thresholded_at_half():
    rng = np.random.default_rng(0)
    mask = rng.random((480, 640)) < 0.5
    half = prepare_mask(mask, (320, 240))
    blocks = mask.reshape(240, 2, 320, 2).mean(axis=(1, 3))
    assert np.array_equal(half, blocks >= 0.5)
    assert np.array_equal(prepare_mask(mask.astype(np.uint8) * 255, (640, 480)), mask)
    assert np.array_equal(prepare_mask(mask * 0.9, (640, 480)), mask)  # float: >= 0.5
    with pytest.raises(ValueError, match="aspect ratio"):
        prepare_mask(mask, (640, 640))
    with pytest.raises(ValueError, match="2-D"):
        prepare_mask(np.zeros((4, 4, 3)), (4, 4))
    with pytest.raises(TypeError, match="bool, integer or float"):
        prepare_mask(np.zeros((4, 4), dtype=object), (4, 4))


def test_overlap_picture_has_three_colours_and_figures():
    model = np.zeros((40, 60), bool)
    observed = np.zeros((40, 60), bool)
    model[30:, :20] = True
    observed[30:, 10:30] = True
    f = overlap_figures(model, observed)
    assert f == {"overlap": 100, "model": 200, "observed": 200, "iou": 100 / 300}
    picture = overlap_image(model, observed)  # no name: no text drawn
    assert tuple(picture[35, 5]) == MODEL_ONLY
    assert tuple(picture[35, 15]) == BOTH
    assert tuple(picture[35, 25]) == OBSERVED_ONLY
    assert tuple(picture[10, 50]) == (0, 0, 0)
    assert len({MODEL_ONLY, BOTH, OBSERVED_ONLY, (0, 0, 0)}) == 4
    labelled = overlap_image(model, observed, "left")
    assert (labelled[:25] != picture[:25]).any()  # the name and figures are written


def test_dump_pose_writes_every_camera_and_a_sheet_and_never_overwrites(gl_ctx, tmp_path):
    rig = load_rig(asset_path("rigs", "studio.toml"))
    with Evaluator(BodyModel(up=rig.up), rig, ctx=gl_ctx, scale=0.5) as ev:
        observed = ev.render_masks(neutral_seated_pose())[0]
        pose = neutral_seated_pose()
        pose["alpha3"] = 60.0
        images = {"left": np.full((480, 640, 3), 90, np.uint8)}  # any size: resized
        files = dump_pose(ev, pose, tmp_path / "dump", observed=list(observed), images=images)
        names = sorted(p.rsplit("/", 1)[1] for p in files)
        assert names == sorted([f"overlap_{n}.png" for n in rig.names]
                               + ["overlap_left_outline.png", "overlap_sheet.png"])
        left = cv2.imread(str(tmp_path / "dump" / "overlap_left.png"))[..., ::-1]
        assert left.shape == (240, 320, 3)
        colours = {tuple(c) for c in left.reshape(-1, 3)}
        assert {MODEL_ONLY, BOTH, OBSERVED_ONLY} <= colours
        sheet = cv2.imread(str(tmp_path / "dump" / "overlap_sheet.png"))
        assert sheet.shape[1] >= 4 * 320 and sheet.shape[0] >= 2 * 240
        outline = cv2.imread(str(tmp_path / "dump" / "overlap_left_outline.png"))
        assert (outline[..., 1] == 255).any()  # the green outline over the grey image
        before = (tmp_path / "dump" / "overlap_top.png").read_bytes()
        with pytest.raises(FileExistsError, match="already exists"):
            dump_pose(ev, neutral_seated_pose(), tmp_path / "dump", observed=list(observed))
        assert (tmp_path / "dump" / "overlap_top.png").read_bytes() == before
        dump_pose(ev, neutral_seated_pose(), tmp_path / "dump", observed=list(observed),
                  overwrite=True)
        assert (tmp_path / "dump" / "overlap_top.png").read_bytes() != before
        assert not [p for p in (tmp_path / "dump").iterdir() if ".tmp" in p.name]
    with pytest.raises(ValueError, match="differ in number"):
        dump_overlaps(tmp_path / "x", ["a", "b"], [observed[0]], [observed[0]])


def write_pose(path, pose):
    Pose(pose.vector).save(path)
    return path


def test_render_command_writes_masks_and_overlaps(gl_ctx, tmp_path, capsys):
    from glpose.cli import main

    rig = str(asset_path("rigs", "studio.toml"))
    pose = write_pose(tmp_path / "pose.json", neutral_seated_pose())
    assert main(["render", "--calib", rig, "--pose", str(pose), "--out",
                 str(tmp_path / "truth")]) == 0
    names = load_rig(rig).names
    truth = {n: cv2.imread(str(tmp_path / "truth" / f"{n}.png"), cv2.IMREAD_UNCHANGED)
             for n in names}
    assert all(m.shape == (480, 640) and m.dtype == np.uint8 for m in truth.values())
    assert all(set(np.unique(m)) == {0, 255} for m in truth.values())
    moved = neutral_seated_pose()
    moved["root_x"] += 0.05
    write_pose(tmp_path / "moved.json", moved)
    assert main(["render", "--calib", rig, "--pose", str(tmp_path / "moved.json"), "--scale",
                 "0.5", "--observed", str(tmp_path / "truth"), "--out",
                 str(tmp_path / "fit")]) == 0
    out = capsys.readouterr().out
    assert "IoU" in out and "overlap pictures" in out
    assert (tmp_path / "fit" / "overlap_sheet.png").exists()
    assert cv2.imread(str(tmp_path / "fit" / "left.png")).shape[:2] == (240, 320)
    # never overwrites; the error names the file
    assert main(["render", "--calib", rig, "--pose", str(pose), "--out",
                 str(tmp_path / "truth")]) == 2
    assert "already exists" in capsys.readouterr().err
    assert main(["render", "--calib", rig, "--pose", str(pose), "--out", str(tmp_path / "x"),
                 "--observed", str(tmp_path / "nowhere")]) == 2
    assert "no image named left.png" in capsys.readouterr().err


def test_info_command(gl_ctx, capsys):
    from glpose.cli import main

    assert main(["info"]) == 0
    out = capsys.readouterr().out
    assert "GL renderer:" in out and "max texture size:" in out and "device 0" in out
    assert "rasteriser:        compute (auto)" in out or "rasteriser:        draw (auto)" in out


@pytest.mark.slow
def test_bench_quick_prints_the_table_and_json(gl_ctx, tmp_path, capsys):
    from glpose.cli import main

    assert main(["bench", "--quick", "--quiet", "--json", str(tmp_path / "b.json"),
                 "--soak", "20"]) == 0
    out = capsys.readouterr().out
    assert "pyrender ev/s" in out and "time split" in out and "VmRSS" in out
    report = json.loads((tmp_path / "b.json").read_text())
    assert len(report["results"]) == 9 and report["triangles_per_view"] == 1952
    assert all(r["ratio"] > 1 for r in report["results"])
    assert {(r["raster"], r["other_raster"]) for r in report["results"]} in (
        {("compute", "draw")}, {("draw", "compute")})  # both rasterisers, side by side
    assert all(r["other_raster_evals_per_s"] > 0 for r in report["results"])
    assert "other ev/s" in out
    stages = {r["stage"] for r in report["stages"]}
    assert {"root location", "combined"} <= stages and len(report["stages"]) == 2 * len(stages)
    assert all(r["draw_fixed_once_evals_per_s"] > 0 for r in report["stages"])
    assert all(r["coarse_evals_per_s"] > 0 for r in report["stages"])
    assert {(r["scale"], r["coarse_level"], r["coarse_scale"]) for r in report["stages"]} == {
        (1.0, 0, 0.5), (0.5, 0, 0.25)}
    assert "coarse" in out
