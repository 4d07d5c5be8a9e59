"""``glpose calib check``: a camera whose calibration is off stands out from the others' hull.
Silhouettes come from the tests' CPU rasteriser (no GL)."""

import json

import numpy as np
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
