"""Property-based fuzzing of the input loaders: whatever bytes a user's file holds, a loader
returns a valid object or raises :class:`glpose.errors.InputError` naming the file; nothing
else escapes (no ``SystemError`` from OpenCV, no ``UnicodeDecodeError``, no
``RecursionError``, no NaN slipping into a camera)."""

import json

import numpy as np
import pytest

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

from glpose.calibration import load_rig  # noqa: E402
from glpose.errors import InputError  # noqa: E402
from glpose.shape import SubjectShape  # noqa: E402
from glpose.skeleton import DOF_NAMES, Pose  # noqa: E402

FUZZ = settings(max_examples=60, deadline=None, derandomize=True,
                suppress_health_check=[HealthCheck.function_scoped_fixture])

json_values = st.recursive(
    st.none() | st.booleans() | st.floats(allow_nan=True) | st.integers()
    | st.integers(10**300, 10**400) | st.text(max_size=8),
    lambda inner: st.lists(inner, max_size=4)
    | st.dictionaries(st.sampled_from(list(DOF_NAMES) + ["units", "dof", "torso_length", "x"]),
                      inner, max_size=6),
    max_leaves=20)


numbers = (st.floats(allow_nan=True, allow_infinity=True) | st.integers()
           | st.integers(10**300, 10**400) | st.booleans() | st.text(max_size=3))
pose_like = st.dictionaries(st.sampled_from(list(DOF_NAMES)), numbers, max_size=20).map(
    lambda d: {"dof": {**{n: 0.0 for n in DOF_NAMES}, **d}})
shape_like = st.dictionaries(st.sampled_from(["units", "torso_length", "head_girth"]),
                             numbers | st.sampled_from(["m", "mm", "cm", "ft"]), max_size=3)


def loads_or_input_error(load, path):
    try:
        return load(path)
    except InputError as e:
        assert str(path) in str(e)
        return None


@FUZZ
@given(data=st.binary(max_size=200) | (json_values | pose_like | shape_like).map(
    lambda v: json.dumps(v).encode()))
def test_pose_and_shape_files(tmp_path, data):
    path = tmp_path / "input.json"
    path.write_bytes(data)
    pose = loads_or_input_error(Pose.load, path)
    if pose is not None:
        assert np.isfinite(pose.vector).all()
    shape = loads_or_input_error(SubjectShape.load, path)
    if shape is not None:
        assert all(0.01 <= v <= 3.0 for v in shape.to_dict().values())


def _mutations(text):
    """Strategies for files that are a valid calibration with a few bytes changed or cut."""
    raw = text.encode()
    return st.tuples(st.integers(0, len(raw) - 1), st.binary(min_size=0, max_size=4),
                     st.booleans()).map(
        lambda t: raw[: t[0]] + t[1] + (raw[t[0] + len(t[1]):] if t[2] else b""))



def _studio_toml():
    from glpose.resources import asset_path

    with open(asset_path("rigs", "studio.toml"), encoding="utf-8") as f:
        return f.read()


XML = ('<?xml version="1.0"?>\n<opencv_storage>\n<CameraMatrix type_id="opencv-matrix">'
       "<rows>3</rows><cols>3</cols><dt>d</dt><data>600 0 320 0 600 240 0 0 1</data>"
       '</CameraMatrix>\n<DistortionCoeffs type_id="opencv-matrix"><rows>5</rows><cols>1</cols>'
       "<dt>d</dt><data>0 0 0 0 0</data></DistortionCoeffs>\n<Rotation type_id=\"opencv-matrix\">"
       "<rows>3</rows><cols>1</cols><dt>d</dt><data>0 0 0</data></Rotation>\n"
       '<Translation type_id="opencv-matrix"><rows>3</rows><cols>1</cols><dt>d</dt>'
       "<data>0 0 3</data></Translation>\n<ImageSize>640 480</ImageSize>\n</opencv_storage>\n")


@FUZZ
@given(data=st.one_of(st.binary(max_size=300), _mutations(_studio_toml())))
def test_toml_rig_files(tmp_path, data):
    path = tmp_path / "rig.toml"
    path.write_bytes(data)
    rig = loads_or_input_error(load_rig, path)
    if rig is not None:
        assert all(np.isfinite(c.K).all() and np.isfinite(c.t).all() for c in rig)


@FUZZ
@given(data=st.one_of(st.binary(max_size=300), _mutations(XML)))
def test_opencv_camera_files(tmp_path, data):
    path = tmp_path / "cam1.xml"
    path.write_bytes(data)
    rig = loads_or_input_error(load_rig, path)
    if rig is not None:
        assert rig.names == ["cam1"]


@FUZZ
@given(data=st.one_of(st.binary(max_size=120), _mutations("600 0 320 0\n0 600 240 0\n0 0 1 3\n")),
       res=st.one_of(st.none(), st.binary(max_size=20), st.just(b"640 480\n")))
def test_svoboda_files(tmp_path, data, res):
    (tmp_path / "camera1.Pmat.cal").write_bytes(data)
    if res is not None:
        (tmp_path / "Res.dat").write_bytes(res)
    elif (tmp_path / "Res.dat").exists():
        (tmp_path / "Res.dat").unlink()
    try:
        load_rig(tmp_path, size=(640, 480))
    except InputError as e:
        assert str(tmp_path) in str(e)
