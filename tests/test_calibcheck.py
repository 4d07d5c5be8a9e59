"""``glpose calib check``: a camera whose calibration is off stands out from the others' hull.
Silhouettes come from the tests' CPU rasteriser (no GL)."""

import json

import numpy as np
import pytest
from _cpu_raster import silhouette

from glpose.body import BodyModel
from glpose.calibration import Rig, save_toml
from glpose.camera import Camera
from glpose.cli import main
from glpose.resources import asset_path
from glpose.segment import save_masks
from glpose.skeleton import Pose


def test_a_camera_whose_principal_point_is_off_is_found_by_its_shift(rig, tmp_path, capsys):
    model = BodyModel(up=rig.up, max_level=2)
    pose = Pose.load(asset_path("poses", "seated_ground_truth.json")).vector
    vertices, triangles = model.vertices(pose, 2)[0], model.triangles_at(2)
    save_masks(tmp_path / "masks", 0, {c.name: silhouette(c, vertices, triangles) for c in rig})
    cams = list(rig)
    wrong = cams[1]
    K = wrong.K.copy()
    K[0, 2] += 8.0  # the calibration says the image centre lies 8 px further right
    cams[1] = Camera(wrong.name, K, wrong.dist, wrong.R, wrong.t, wrong.size)
    save_toml(Rig(cams, up=rig.up), tmp_path / "off.toml")
    reports = {}
    for name, calib in (("right", asset_path("rigs", "studio.toml")),
                        ("off", tmp_path / "off.toml")):
        out = tmp_path / f"{name}.json"
        assert main(["calib", "check", "--calib", str(calib), "--masks",
                     str(tmp_path / "masks"), "--out", str(out)]) == 0
        reports[name] = json.loads(out.read_text())["cameras"]
    assert wrong.name in capsys.readouterr().out
    for c in rig.names:  # the right calibration: every camera within 2 px
        assert np.abs(reports["right"][c]["shift_px"]).max() <= 2, (c, reports["right"][c])
        assert reports["right"][c]["recall"] > 0.97
    shift = reports["off"][wrong.name]["shift_px"]
    assert -10 <= shift[0] <= -5 and abs(shift[1]) <= 3, shift  # moved back onto the person
    plain = reports["off"][wrong.name]["shift_at_scale_1_px"]
    assert -10 <= plain[0] <= -5 and abs(plain[1]) <= 3, plain
    for c in ("left", "right"):  # cameras that see it from the side are not blamed
        assert np.abs(reports["off"][c]["shift_px"]).max() <= 2, (c, reports["off"][c])


def test_an_occluder_ignored_in_one_camera_blames_no_camera(rig, tmp_path):
    """A post in front of the person, in the background plate of one camera, cuts a band out of
    its silhouette: the hull of the others then overshoots that camera's silhouette and its own
    carving cuts the person for the others. With the post's pixels as that camera's ignore mask
    (``calib check --ignore-masks``) every camera's recall and shift are as without the post
    (measured: the top camera's recall 0.92 with the cut, 1.00 with it ignored)."""
    import cv2

    model = BodyModel(up=rig.up, max_level=2)
    pose = Pose.load(asset_path("poses", "seated_ground_truth.json")).vector
    vertices, triangles = model.vertices(pose, 2)[0], model.triangles_at(2)
    masks = {c.name: silhouette(c, vertices, triangles) for c in rig}
    post = np.zeros_like(masks[rig.names[1]])
    columns = np.nonzero(masks[rig.names[1]].any(axis=0))[0]
    middle = int(columns.mean())
    post[:, middle - 12 : middle + 12] = True
    save_masks(tmp_path / "clean", 0, masks)
    save_masks(tmp_path / "cut", 0, {**masks, rig.names[1]: masks[rig.names[1]] & ~post})
    (tmp_path / "ignore").mkdir()
    cv2.imwrite(str(tmp_path / "ignore" / f"{rig.names[1]}.png"), post.astype(np.uint8) * 255)
    reports = {}
    for name, folder, extra in (("clean", "clean", []), ("cut", "cut", []),
                                ("ignored", "cut", ["--ignore-masks", str(tmp_path / "ignore")])):
        out = tmp_path / f"{name}.json"
        assert main(["calib", "check", "--calib", str(asset_path("rigs", "studio.toml")),
                     "--masks", str(tmp_path / folder), "--out", str(out), *extra]) == 0
        reports[name] = json.loads(out.read_text())["cameras"]
    cut, ignored, clean = reports["cut"], reports["ignored"], reports["clean"]
    assert cut[rig.names[1]]["precision"] < clean[rig.names[1]]["precision"] - 0.05
    assert min(cut[c]["recall"] for c in rig.names if c != rig.names[1]) < 0.95
    for c in rig.names:
        assert ignored[c]["recall"] > 0.97 and np.abs(ignored[c]["shift_px"]).max() <= 2, (
            c, ignored[c])
        if c != rig.names[1]:  # the post's band above and below the person joins the hull
            assert ignored[c]["precision"] == pytest.approx(clean[c]["precision"], abs=0.05)
    # the band left out held the person, where the hull is right: a little less precise
    assert ignored[rig.names[1]]["precision"] > cut[rig.names[1]]["precision"] + 0.05
