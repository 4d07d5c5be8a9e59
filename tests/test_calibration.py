"""Rig loaders and writer: TOML, OpenCV FileStorage, EasyMocap, Svoboda, and the shipped rigs."""

from pathlib import Path

import cv2
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from glpose.calibration import (
    Rig,
    average_up,
    describe_rig,
    detect_format,
    load_rig,
    load_toml,
    save_toml,
)
from glpose.camera import Camera
from glpose.errors import InputError
from glpose.resources import asset_path

UTRECHT = Path(__file__).resolve().parents[2] / "shared" / "data" / "utrecht"


def make_rig(seed=0, n=3, skew=0.0, up=(0.1, 0.2, 0.97)):
    rng = np.random.default_rng(seed)
    cameras = []
    for i in range(n):
        K = [[rng.uniform(400, 900), skew, rng.uniform(300, 340)],
             [0, rng.uniform(400, 900), rng.uniform(220, 260)], [0, 0, 1]]
        dist = rng.normal(0, 0.05, 5)
        R = Rotation.random(random_state=rng).as_matrix()
        cameras.append(Camera(f"cam{i}", K, dist, R, rng.uniform(-3, 3, 3), (640 + i, 480 - i)))
    return Rig(cameras, up=up)


def assert_same_cameras(a, b, atol=1e-12, t_scale=1.0):
    assert a.names == b.names
    for ca, cb in zip(a, b):
        assert ca.size == cb.size
        np.testing.assert_allclose(ca.K, cb.K, atol=atol * 1000, rtol=0)
        np.testing.assert_allclose(ca.dist, cb.dist, atol=atol, rtol=0)
        np.testing.assert_allclose(ca.R, cb.R, atol=atol, rtol=0)
        np.testing.assert_allclose(ca.t, cb.t * t_scale, atol=atol, rtol=0)


# --- TOML ------------------------------------------------------------------------------------


def test_toml_round_trip(tmp_path):
    rig = make_rig(skew=0.7)
    path = tmp_path / "rig.toml"
    save_toml(rig, path)
    back = load_rig(path)
    assert_same_cameras(rig, back)
    np.testing.assert_allclose(back.up, rig.up, atol=1e-12)
    np.testing.assert_allclose(np.linalg.norm(back.up), 1.0)
    assert back.source == str(path)
    assert [p.name for p in tmp_path.iterdir()] == ["rig.toml"]  # no temp file left behind


def test_toml_without_up(tmp_path):
    save_toml(make_rig(up=None), tmp_path / "rig.toml")
    assert load_toml(tmp_path / "rig.toml").up is None


def test_save_refuses_to_overwrite(tmp_path):
    path = tmp_path / "rig.toml"
    path.write_text("keep me")
    with pytest.raises(FileExistsError, match="overwrite=True"):
        save_toml(make_rig(), path)
    assert path.read_text() == "keep me"
    save_toml(make_rig(), path, overwrite=True)
    assert len(load_toml(path)) == 3


ANIPOSE = """
[cam_0]
name = "A"
size = [ 1920.0, 1080.0,]
matrix = [ [ 1000.0, 0.0, 959.5,], [ 0.0, 1000.0, 539.5,], [ 0.0, 0.0, 1.0,],]
distortions = [ -0.1, 0.01, 0.0, 0.0, 0.0,]
rotation = [ 0.1, -0.2, 0.3,]
translation = [ 100.0, -250.0, 3000.0,]

[cam_1]
name = "B"
size = [ 1920.0, 1080.0,]
matrix = [ [ 1000.0, 0.0, 959.5,], [ 0.0, 1000.0, 539.5,], [ 0.0, 0.0, 1.0,],]
distortions = [ 0.0, 0.0, 0.0, 0.0, 0.0,]
rotation = [ 0.0, 0.0, 0.0,]
translation = [ 0.0, 0.0, 2000.0,]

[metadata]
adjusted = false
error = 0.3
"""


def test_toml_units(tmp_path):
    path = tmp_path / "calibration.toml"
    path.write_text(ANIPOSE)
    metres = load_rig(path)
    assert metres.names == ["A", "B"] and metres["A"].size == (1920, 1080)
    np.testing.assert_allclose(metres["A"].t, [100, -250, 3000])
    np.testing.assert_allclose(load_rig(path, units="mm")["A"].t, [0.1, -0.25, 3.0], rtol=1e-15)
    np.testing.assert_allclose(load_rig(path, units="cm")["B"].t, [0, 0, 20.0], rtol=1e-15)
    np.testing.assert_allclose(load_rig(path, units="metres")["B"].t, [0, 0, 2000.0])
    np.testing.assert_allclose(metres["A"].R, Rotation.from_rotvec([0.1, -0.2, 0.3]).as_matrix())
    # the file's own glpose_units is the default, an explicit argument wins
    path.write_text(ANIPOSE + 'glpose_units = "mm"\n')
    np.testing.assert_allclose(load_rig(path)["B"].t, [0, 0, 2.0])
    np.testing.assert_allclose(load_rig(path, units="m")["B"].t, [0, 0, 2000.0])


def test_unknown_unit(tmp_path):
    path = tmp_path / "calibration.toml"
    path.write_text(ANIPOSE)
    with pytest.raises(InputError, match="valid units are m, metres, meters, cm, mm"):
        load_rig(path, units="inch")


@pytest.mark.parametrize(
    "text, message",
    [
        ("[metadata]\nerror = 1\n", "no camera tables"),
        ("", "no camera tables"),
        (ANIPOSE.replace("100.0, -250.0", "nan, -250.0"), "'A': translation has non-finite"),
        (ANIPOSE.replace(", [ 0.0, 0.0, 1.0,],]", "]", 1), r"camera 'A': matrix must be 3x3"),
        (ANIPOSE.replace("rotation = [ 0.1, -0.2, 0.3,]", ""), r"lacks \['rotation'\]"),
        (ANIPOSE.replace("[ 0.1, -0.2, 0.3,]", "[0.1, 0.2]"), "Rodrigues 3-vector or a 3x3"),
        (ANIPOSE.replace('"A"', '"B"'), "duplicates"),
        (ANIPOSE.replace("size = [ 1920.0", "size = [ -1920.0", 1), "camera 'A': size"),
        ("[cam_0\nname=", "not valid TOML"),
    ],
)
def test_malformed_toml(tmp_path, text, message):
    path = tmp_path / "bad.toml"
    path.write_text(text)
    with pytest.raises(InputError, match=message) as info:
        load_rig(path)
    assert str(path) in str(info.value)


def test_missing_and_unrecognised_paths(tmp_path):
    with pytest.raises(InputError, match="no such"):
        load_rig(tmp_path / "nothing.toml")
    (tmp_path / "notes.txt").write_text("hello")
    with pytest.raises(InputError, match="tried TOML.*OpenCV.*EasyMocap.*Svoboda") as info:
        load_rig(tmp_path)
    assert str(tmp_path) in str(info.value)


def test_rig_lookup_and_describe():
    rig = make_rig(n=2)
    assert rig["cam1"] is rig[1] and len(rig) == 2 and [c.name for c in rig] == rig.names
    with pytest.raises(KeyError, match="cam0"):
        rig["nope"]
    text = describe_rig(rig)
    c = rig["cam1"].center
    assert "cam1" in text and "641x479" in text and f"{c[0]:.3f}" in text and "world up" in text
    with pytest.raises(ValueError, match="unique"):
        Rig([rig[0], rig[0]])


# --- OpenCV FileStorage ----------------------------------------------------------------------


def write_opencv(path, cam, t_scale=1.0, size=True, rotation_matrix=False):
    fs = cv2.FileStorage(str(path), cv2.FILE_STORAGE_WRITE)
    fs.write("CameraMatrix", cam.K)
    fs.write("DistortionCoeffs", cam.dist.reshape(1, 5))
    fs.write("Rotation", cam.R if rotation_matrix else cam.rotation_vector.reshape(3, 1))
    fs.write("Translation", (cam.t * t_scale).reshape(3, 1))
    if size:
        fs.write("image_width", cam.width)
        fs.write("image_height", cam.height)
    fs.release()


def test_opencv_nested_folders_in_mm(tmp_path):
    rig = make_rig(n=3)
    names = ["cam10", "cam2", "cam1"]  # natural order: cam1, cam2, cam10
    for name, cam in zip(names, rig):
        (tmp_path / name).mkdir()
        write_opencv(tmp_path / name / "config.xml", cam, t_scale=1000.0, rotation_matrix=True)
    (tmp_path / "checkerboard.xml").write_text("<?xml version='1.0'?><opencv_storage/>")
    back = load_rig(tmp_path, units="mm")
    assert back.names == ["cam1", "cam2", "cam10"]
    expected = Rig([Camera(n, c.K, c.dist, c.R, c.t, c.size) for n, c in zip(names, rig)])
    by_name = Rig([expected[n] for n in back.names])
    assert_same_cameras(by_name, back, atol=1e-12)


def test_opencv_flat_yaml_and_size_sources(tmp_path):
    rig = make_rig(n=2)
    write_opencv(tmp_path / "front.yml", rig[0], size=False)
    write_opencv(tmp_path / "side.yaml", rig[1], size=False)
    (tmp_path / "board.yml").write_text("%YAML:1.0\n---\nsquare: 0.1\n")  # not a camera
    with pytest.raises(InputError, match="--size W H") as info:
        load_rig(tmp_path)
    assert "front" in str(info.value)
    back = load_rig(tmp_path, size=(800, 600))
    assert back.names == ["front", "side"] and back["side"].size == (800, 600)
    np.testing.assert_allclose(back["side"].t, rig[1].t, atol=1e-12)
    # an image with the camera's stem beside the file gives its size
    cv2.imwrite(str(tmp_path / "front.png"), np.zeros((123, 321, 3), np.uint8))
    back = load_rig(tmp_path, size=(800, 600))
    assert back["front"].size == (321, 123) and back["side"].size == (800, 600)
    assert load_rig(tmp_path / "front.yml").names == ["front"]


def test_opencv_missing_node(tmp_path):
    fs = cv2.FileStorage(str(tmp_path / "c.xml"), cv2.FILE_STORAGE_WRITE)
    fs.write("CameraMatrix", np.eye(3))
    fs.release()
    with pytest.raises(InputError, match="DistortionCoeffs is missing") as info:
        load_rig(tmp_path / "c.xml", size=(10, 10))
    assert "c.xml" in str(info.value)


# --- EasyMocap -------------------------------------------------------------------------------


def write_easymocap(folder, rig, with_size=False):
    intri = cv2.FileStorage(str(folder / "intri.yml"), cv2.FILE_STORAGE_WRITE)
    extri = cv2.FileStorage(str(folder / "extri.yml"), cv2.FILE_STORAGE_WRITE)
    for fs in (intri, extri):  # as EasyMocap's FileStorage.write(key, value, dt="list")
        fs.startWriteStruct("names", cv2.FileNode_SEQ)
        for name in rig.names:
            fs.write("", name)
        fs.endWriteStruct()
    for cam in rig:
        intri.write(f"K_{cam.name}", cam.K)
        intri.write(f"dist_{cam.name}", cam.dist.reshape(1, 5))
        if with_size:
            intri.write(f"W_{cam.name}", cam.width)
            intri.write(f"H_{cam.name}", cam.height)
        extri.write(f"R_{cam.name}", cam.rotation_vector.reshape(3, 1))
        extri.write(f"Rot_{cam.name}", cam.R)
        extri.write(f"T_{cam.name}", cam.t.reshape(3, 1))
    intri.release()
    extri.release()


def test_easymocap_round_trip(tmp_path):
    rig = Rig([Camera(c.name, c.K, c.dist, c.R, c.t, (1024, 768)) for c in make_rig(n=3)])
    write_easymocap(tmp_path, rig)
    assert detect_format(tmp_path) == "easymocap"
    with pytest.raises(InputError, match="--size"):
        load_rig(tmp_path)
    assert_same_cameras(rig, load_rig(tmp_path, size=(1024, 768)))
    assert_same_cameras(rig, load_rig(tmp_path / "extri.yml", size=(1024, 768)))


def test_easymocap_sizes_in_file(tmp_path):
    rig = make_rig(n=2)
    write_easymocap(tmp_path, rig, with_size=True)
    assert_same_cameras(rig, load_rig(tmp_path / "intri.yml"))


# --- Svoboda MultiCamSelfCal -----------------------------------------------------------------


def test_svoboda_round_trip(tmp_path):
    rig = make_rig(n=3, skew=0.9)
    for i, (cam, scale) in enumerate(zip(rig, (1.0, -2.5, 1e-3)), start=1):
        P = scale * cam.projection_matrix()
        (tmp_path / f"camera{i}.Pmat.cal").write_text(
            "\n".join(" ".join(f"{x:.17g}" for x in row) for row in P) + "\n"
        )
    with pytest.raises(InputError, match="Res.dat"):
        load_rig(tmp_path)
    (tmp_path / "Res.dat").write_text("".join(f"{c.width} {c.height}\n" for c in rig))
    back = load_rig(tmp_path)
    assert back.names == ["camera1", "camera2", "camera3"]
    for cam, got in zip(rig, back):
        assert got.size == cam.size
        np.testing.assert_allclose(got.K, cam.K, atol=1e-9, rtol=0)
        np.testing.assert_allclose(got.R, cam.R, atol=1e-9, rtol=0)
        np.testing.assert_allclose(got.t, cam.t, atol=1e-9, rtol=0)
        np.testing.assert_array_equal(got.dist, np.zeros(5))
    single = load_rig(tmp_path / "camera2.Pmat.cal", units="mm")
    assert single.names == ["camera2"] and single[0].size == rig[1].size
    np.testing.assert_allclose(single[0].t, rig[1].t / 1000, atol=1e-12)


def test_svoboda_malformed(tmp_path):
    (tmp_path / "camera1.Pmat.cal").write_text("1 0 0 0\n0 1 0 0\n")
    with pytest.raises(InputError, match="camera 'camera1': P") as info:
        load_rig(tmp_path, size=(640, 480))
    assert "camera1.Pmat.cal" in str(info.value)


# --- shipped and real rigs -------------------------------------------------------------------


def test_studio_rig_asset_frames_the_upper_body():
    rig = load_rig(asset_path("rigs", "studio.toml"))
    assert rig.names == ["left", "centre", "right", "top"]
    np.testing.assert_allclose(rig.up, [0, 0, 1])
    box = np.array(np.meshgrid([-0.5, 0.5], [-0.55, 0.3], [0.6, 1.55], indexing="ij"))
    corners = box.reshape(3, -1).T
    for cam in rig:
        assert cam.size == (640, 480)
        np.testing.assert_allclose(cam.K, [[600, 0, 319.5], [0, 600, 239.5], [0, 0, 1]])
        assert np.all(cam.world_to_camera(corners)[:, 2] > 0)
        uv = cam.project(corners)
        assert np.all(uv >= 0) and np.all(uv <= [639, 479]), cam.name
    assert rig["left"].center[0] > 1.0 and rig["right"].center[0] < -1.0  # left = person's +x
    assert rig["top"].center[2] > 2.4
    assert average_up(rig) @ [0, 0, 1] > 0.9


@pytest.mark.skipif(not UTRECHT.is_dir(), reason=f"Utrecht recording not found at {UTRECHT}")
def test_utrecht_rig():
    rig = load_rig(UTRECHT, units="mm")
    assert rig.names == ["cam1", "cam2", "cam3", "cam4"]
    centres_mm = {"cam1": (3485, 4446, -1803), "cam2": (314, 4607, -1683),
                  "cam3": (-3480, 139, -2107), "cam4": (-3040, 4143, -1651)}
    for name, expected in centres_mm.items():
        cam = rig[name]
        assert cam.size == (644, 486)  # read from video.avi
        assert np.abs(cam.center * 1000 - expected).max() < 2.0, name
        assert cam.dist[0] < -0.3  # strong barrel distortion read from the file
        # the common volume of the silhouettes is in front of and inside every image
        volume = np.array(np.meshgrid([-80, 760], [-600, 680], [-1500, 0])).reshape(3, -1).T
        assert np.all(cam.world_to_camera(volume / 1000)[:, 2] > 0), name
        u, v = cam.project(np.array([[0.340, 0.040, -0.800]]))[0]
        assert 0 <= u <= 643 and 0 <= v <= 485, name
    assert average_up(rig) @ [0, 0, -1] > 0.95  # up is -z in this recording
    single = load_rig(UTRECHT / "cam2" / "config.xml", units="mm")
    assert single.names == ["cam2"] and single[0].size == (644, 486)
