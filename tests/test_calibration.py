"""Rig loaders and writer: TOML, OpenCV FileStorage, EasyMocap, Svoboda, and the shipped rigs."""

import re
import tomllib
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
    load_rig_checked,
    load_toml,
    save_toml,
    unit_problem,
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


def test_toml_writer_round_trips_exactly_and_escapes_names(tmp_path):
    rig = make_rig(seed=3, skew=0.3)
    odd = 'Kamera "Süd" \U0001f3a5'  # quotes, non-ASCII, a character outside the BMP
    rig = Rig([Camera(odd, c.K, c.dist, c.R, c.t, c.size) if i == 0 else c
               for i, c in enumerate(rig)], up=rig.up)
    path = tmp_path / "rig.toml"
    save_toml(rig, path)
    text = path.read_text(encoding="utf-8")
    assert text.startswith("# glpose camera rig, OpenCV conventions")
    data = tomllib.loads(text)  # the standard library's parser, not glpose's loader
    assert list(data) == ["cam_0", "cam_1", "cam_2", "metadata"]
    assert data["cam_0"]["name"] == odd and data["metadata"]["glpose_units"] == "m"
    back = load_toml(path)
    assert back.names == rig.names
    for a, b in zip(rig, back):
        np.testing.assert_array_equal(a.K, b.K)
        np.testing.assert_array_equal(a.dist, b.dist)
        np.testing.assert_array_equal(a.t, b.t)
        np.testing.assert_allclose(a.R, b.R, atol=1e-15, rtol=0)  # through a Rodrigues vector
        assert a.size == b.size


# Caliscope's camera_array.toml, as mprib/caliscope writes it (src/caliscope/persistence.py
# save_camera_array before 2026-02, port = N; src/caliscope/cameras/camera_array.py to_toml
# since, cam_id = N): one [cameras.<id>] table per camera, rotation a Rodrigues vector (a 3x3
# matrix in older files), translation world->camera in metres, an ignored camera without
# calibration. Numbers from its tests/reference/base_data and tests/sessions/post_optimization.
CALISCOPE = """
[cameras.0]
port = 0
rotation_count = 0
exposure = -7.0
ignore = true
size = [1280, 720]
verified_resolutions = [[640, 480], [1280, 720]]

[cameras.1]
port = 1
rotation_count = 0
error = 0.371
exposure = -9
grid_count = 59
ignore = false
size = [1280, 720]
matrix = [[707.7725380251087, 0.0, 630.6308487130314], [0.0, 708.187442792615, 373.44234818656673], [0.0, 0.0, 1.0]]
distortions = [0.19638278150771601, -0.3318919592446194, -0.0031676274251545623, -0.0015050307508214676, 0.2300194530965769]
translation = [0.36584121836550093, 0.42506578316829713, 0.8792906982181679]
rotation = [0.37663907020176496, 2.221571756653206, -1.8829501231820573]
verified_resolutions = [[640, 480], [1280, 720], [1920, 1080]]

[cameras.2]
port = 2
rotation_count = 0
error = 0.452
exposure = -9
grid_count = 62
ignore = false
size = [1280, 720]
matrix = [[639.5379835198916, 0.0, 646.1192472772418], [0.0, 635.4188041980192, 386.7544452963196], [0.0, 0.0, 1.0]]
distortions = [0.18631186394676608, -0.2820289601963493, 0.0012292000346047695, -0.0015547871010786183, 0.1503964049524072]
translation = [-0.6323898976656088, 0.28078454822456, 1.2220775343031682]
rotation = [0.49271759576674357, -2.1044542027880855, 1.854601712345459]
verified_resolutions = [[640, 480], [1280, 720], [1920, 1080]]

[cameras.3]
port = 3
rotation_count = 0
error = 0.541
exposure = -7
grid_count = 39
ignore = false
size = [1280, 720]
matrix = [[903.550124089999, 0.0, 618.3086297620227], [0.0, 907.8788668762852, 394.213230569746], [0.0, 0.0, 1.0]]
distortions = [-0.3320992998866297, 0.04641968621160267, -0.004295771569519648, 0.004113240100199701, 0.0665682301495769]
verified_resolutions = [[640, 480], [1280, 720]]
translation = [0.17125994082321383, -0.03234536459937444, 1.208386461814154]
rotation = [[-0.7070716153979968, 0.5639880775931625, -0.42657611165094056], [0.2085224389078015, -0.4101235314731174, -0.8878722213268985], [-0.6756982486068828, -0.716739936981879, 0.17238253845677978]]
fisheye = false
"""  # noqa: E501


def assert_projects_like_opencv(rig, tables, to_metres=1.0):
    """Every camera of ``rig`` maps world points as cv2.projectPoints does with the numbers
    of its parsed TOML table (``tables``: {camera name: table}, lengths in the file's unit)."""
    assert sorted(rig.names) == sorted(tables)
    for name, table in tables.items():
        K = np.array(table["matrix"], dtype=np.float64)
        dist = np.array(table["distortions"], dtype=np.float64)
        rot = np.array(table["rotation"], dtype=np.float64)
        R = cv2.Rodrigues(rot)[0] if rot.shape == (3,) else rot
        t = np.array(table["translation"], dtype=np.float64)
        centre, ahead = -R.T @ t, R[2]
        depth = 2.0 / to_metres  # 2 m in front, in the file's unit
        offsets = np.random.default_rng(7).uniform(-0.4, 0.4, (20, 3)) / to_metres
        points = centre + depth * ahead + offsets  # the file's unit
        expected = cv2.projectPoints(points, cv2.Rodrigues(R)[0], t, K, dist)[0][:, 0]
        got = rig[name].project(points * to_metres)
        assert np.all(np.abs(expected - [640, 360]) < 600), name  # in view, not extrapolated
        np.testing.assert_allclose(got, expected, atol=1e-6, rtol=0, err_msg=name)
        assert rig[name].size == tuple(table["size"])


@pytest.mark.parametrize("key", ["port", "cam_id"])
def test_caliscope_camera_array(tmp_path, caplog, key):
    path = tmp_path / "camera_array.toml"
    path.write_text(CALISCOPE.replace("port = ", f"{key} = "))
    with caplog.at_level("INFO", logger="glpose"):
        rig = load_rig(path)
    assert rig.names == ["cam_1", "cam_2", "cam_3"] and rig.ignored == ["cam_0"]
    assert "cam_0" in caplog.text and "ignore = true" in caplog.text
    assert "left out (ignore = true in the file): cam_0" in describe_rig(rig)
    tables = tomllib.loads(CALISCOPE)["cameras"]
    assert_projects_like_opencv(rig, {f"cam_{k}": v for k, v in tables.items() if k != "0"})


def test_caliscope_old_config_layout(tmp_path):
    """Caliscope's older config.toml: the same tables at the top level as [cam_N]."""
    path = tmp_path / "config.toml"
    path.write_text('fps_recording = 15\n' + CALISCOPE.replace("[cameras.", "[cam_"))
    rig = load_rig(path)
    assert rig.names == ["cam_1", "cam_2", "cam_3"] and rig.ignored == ["cam_0"]
    tables = tomllib.loads(CALISCOPE)["cameras"]
    assert_projects_like_opencv(rig, {f"cam_{k}": v for k, v in tables.items() if k != "0"})


_UNPOSED = CALISCOPE.replace(
    "translation = [-0.6323898976656088, 0.28078454822456, 1.2220775343031682]\n", "").replace(
    "rotation = [0.49271759576674357, -2.1044542027880855, 1.854601712345459]\n", "")


@pytest.mark.parametrize(
    "text, message",
    [
        (_UNPOSED, r"\[cameras.2\] \('cam_2'\) lacks \['rotation', 'translation'\].*ignore = true"),
        (CALISCOPE.replace("fisheye = false", "fisheye = true"), "'cam_3': fisheye"),
        (CALISCOPE.replace("ignore = false", 'ignore = "no"', 1), r"\[cameras.1\]: ignore must"),
        (CALISCOPE.replace("ignore = false", "ignore = true"), "every camera is marked ignore"),
        ("[cameras]\n", "no camera tables found"),  # Caliscope's array before any camera
    ],
)
def test_caliscope_refusals(tmp_path, text, message):
    path = tmp_path / "camera_array.toml"
    path.write_text(text)
    with pytest.raises(InputError, match=message) as info:
        load_rig(path)
    assert str(path) in str(info.value)


# FreeMoCap's <recording>_camera_calibration.toml from its anipose-based calibration, copied
# from the sample session's calibration that freemocap/freemocap shipped (freemocap/
# freemocap_test_data/freemocap_test_data_camera_calibration.toml): [cam_N] tables, portrait
# 720x1280 videos, translations in millimetres (the charuco square, 58 mm, sets the scale)
# though the file names no unit.
FREEMOCAP = """
[cam_0]
name = "sesh_2022-09-19_16_16_50_in_class_jsm_synced_Cam1"
size = [ 720, 1280,]
matrix = [ [ 912.7185631602041, 0.0, 359.5,], [ 0.0, 912.7185631602041, 639.5,], [ 0.0, 0.0, 1.0,],]
distortions = [ -0.33386554284114106, 0.0, 0.0, 0.0, 0.0,]
rotation = [ 0.040990486346589555, 0.018563829451591754, 0.0697635819789331,]
translation = [ 0.0, 0.0, 0.0,]

[cam_1]
name = "sesh_2022-09-19_16_16_50_in_class_jsm_synced_Cam2"
size = [ 720, 1280,]
matrix = [ [ 858.8874886553381, 0.0, 359.5,], [ 0.0, 858.8874886553381, 639.5,], [ 0.0, 0.0, 1.0,],]
distortions = [ -0.3151468594834493, 0.0, 0.0, 0.0, 0.0,]
rotation = [ 0.0984427376743765, 1.233779541414881, 0.6356801625857683,]
translation = [ -2512.748578975975, -645.7397803840619, 738.92329282478,]

[cam_2]
name = "sesh_2022-09-19_16_16_50_in_class_jsm_synced_Cam3"
size = [ 720, 1280,]
matrix = [ [ 878.9324172936297, 0.0, 359.5,], [ 0.0, 878.9324172936297, 639.5,], [ 0.0, 0.0, 1.0,],]
distortions = [ -0.33839764386253623, 0.0, 0.0, 0.0, 0.0,]
rotation = [ 0.11519234325206558, 0.5918393201599832, 0.5151146159989288,]
translation = [ -1406.6502854665096, -356.21891925430106, -138.63237853023026,]

[metadata]
charuco_square_size = 58.0
charuco_board_object = "CharucoBoardDefinition(number_of_squares_width=7, number_of_squares_height=5)"
path_to_recorded_videos = "C:\\\\Users\\\\freemocap_data\\\\recording_sessions\\\\freemocap_test_data\\\\synchronized_videos"
date_time_calibrated = "2025-03-11T14:19:33"
"""  # noqa: E501


def freemocap_tables(text):
    return {t["name"]: t for k, t in tomllib.loads(text).items() if k != "metadata"}


def test_freemocap_calibration_in_millimetres(tmp_path, caplog):
    path = tmp_path / "freemocap_test_data_camera_calibration.toml"
    path.write_text(FREEMOCAP)
    with pytest.raises(InputError, match="looks like millimetres, pass --units mm") as info:
        load_rig_checked(path)
    assert str(path) in str(info.value) and "2,6" in str(info.value)  # ~2,6xx "m" apart
    with caplog.at_level("WARNING", logger="glpose"):
        rig = load_rig_checked(path, strict=False)  # calib show / convert: a warning only
    assert len(rig) == 3
    [record] = [r for r in caplog.records if r.name == "glpose"]
    assert record.levelname == "WARNING" and str(path) in record.getMessage()
    assert "looks like millimetres, pass --units mm" in record.getMessage()
    caplog.clear()
    with caplog.at_level("WARNING", logger="glpose"):
        rig = load_rig_checked(path, units="mm")
    assert not caplog.records
    assert_projects_like_opencv(rig, freemocap_tables(FREEMOCAP), to_metres=1e-3)
    np.testing.assert_allclose(rig[1].t, [-2.512748578975975, -0.6457397803840619,
                                          0.73892329282478], rtol=1e-15)


# FreeMoCap's newer writer (freemocap/core/tasks/calibration/shared/calibration_result.py,
# CalibrationResult.dump_anipose_toml): tables keyed by camera id with its extra keys, and a
# [metadata.board] table whose square_length_mm says the lengths are millimetres.
FREEMOCAP_NEW = """
[0]
name = "0"
id = "0"
index = 0
size = [ 720, 1280,]
matrix = [ [ 912.7185631602041, 0.0, 359.5,], [ 0.0, 912.7185631602041, 639.5,], [ 0.0, 0.0, 1.0,],]
distortions = [ -0.33386554284114106, 0.0, 0.0, 0.0, 0.0,]
rotation = [ 0.040990486346589555, 0.018563829451591754, 0.0697635819789331,]
translation = [ 0.0, 0.0, 0.0,]
world_orientation = [ [ 1.0, 0.0, 0.0,], [ 0.0, 1.0, 0.0,], [ 0.0, 0.0, 1.0,],]
world_position = [ 0.0, 0.0, 0.0,]

[1]
name = "1"
id = "1"
index = 1
size = [ 720, 1280,]
matrix = [ [ 858.8874886553381, 0.0, 359.5,], [ 0.0, 858.8874886553381, 639.5,], [ 0.0, 0.0, 1.0,],]
distortions = [ -0.3151468594834493, 0.0, 0.0, 0.0, 0.0,]
rotation = [ 0.0984427376743765, 1.233779541414881, 0.6356801625857683,]
translation = [ -2512.748578975975, -645.7397803840619, 738.92329282478,]
world_orientation = [ [ 0.182549, 0.501074, -0.845932,], [ -0.39799, 0.824407, 0.402439,], [ 0.899044, 0.263208, 0.349917,],]
world_position = [ 1407.341, -765.068, 2170.473,]

[metadata]
solver_method = "anipose"
reprojection_error_px = 0.61
n_observations_used = 1200

[metadata.board]
squares_x = 7
squares_y = 5
square_length_mm = 58.0
marker_length_mm = 46.4
aruco_dictionary_enum = 2
"""  # noqa: E501


def test_freemocap_board_in_mm_sets_the_units(tmp_path):
    path = tmp_path / "recording_camera_calibration.toml"
    path.write_text(FREEMOCAP_NEW)
    rig = load_rig_checked(path)  # no unit error: the file says millimetres
    assert rig.names == ["0", "1"]
    assert_projects_like_opencv(rig, freemocap_tables(FREEMOCAP_NEW), to_metres=1e-3)
    with pytest.raises(InputError, match="looks like millimetres"):
        load_rig_checked(path, units="m")  # an explicit unit still wins


@pytest.mark.parametrize(
    "span, units, message",
    [
        (50.0, None, None),
        (300.0, None, "300 m apart.*looks like millimetres, pass --units mm \\(or --units cm"),
        (2600.0, None, "2,600 m apart.*looks like millimetres, pass --units mm$"),
        (2600.0, "mm", "not in --units mm; check its unit"),
        (5e6, None, "not in metres; check its unit"),
    ],
)
def test_unit_problem_wording(span, units, message):
    cams = [Camera(f"c{i}", np.diag([500.0, 500.0, 1.0]) + [[0, 0, 320], [0, 0, 240], [0, 0, 0]],
                   None, np.eye(3), [x, 0.0, 0.0], (640, 480)) for i, x in enumerate((0, span))]
    problem = unit_problem(Rig(cams), units)
    assert (problem is None) if message is None else re.search(message, problem), problem
    lone = unit_problem(Rig(cams[1:]), units)
    assert (lone is None) if message is None else "camera is" in lone and "origin" in lone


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
