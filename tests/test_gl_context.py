"""Context creation (EGL, device choice, clear errors, OSMesa fallback) and the shader loader."""

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from glpose import shaders
from glpose.glcontext import (
    GLContextError,
    activate,
    context_info,
    create_context,
    osmesa_library,
)

ROOT = Path(__file__).resolve().parents[1]
pytestmark = pytest.mark.gl


def run_python(code, **env):
    """Run ``code`` in a fresh interpreter that imports this checkout (isolated GL state)."""
    full_env = {**os.environ, **env,
                "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")])}
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          env=full_env, timeout=120)


def test_session_context_is_gl43_and_described(gl_ctx):
    info = context_info(gl_ctx)
    assert info["backend"] == "egl" and info["version_code"] >= 430
    assert info["renderer"] and info["vendor"] and info["max_texture_size"] >= 4096
    assert gl_ctx.extra["device"] == 0


def test_activate_makes_a_context_current(gl_ctx):
    other = create_context()
    try:
        activate(other)
        buf = other.buffer(b"abcd")
        activate(gl_ctx)
        own = gl_ctx.buffer(b"efgh")
        assert own.read() == b"efgh"
        own.release()
        activate(other)
        assert buf.read() == b"abcd"
        buf.release()
    finally:
        other.release()


@pytest.mark.parametrize("device,message", [("x", "non-negative integer"), ("-1", "non-negative")])
def test_bad_device_index_is_a_value_error(device, message):
    with pytest.raises(ValueError, match=message):
        create_context(device=device)


def test_missing_device_says_so(monkeypatch):
    monkeypatch.setenv("GLPOSE_EGL_DEVICE", "7")
    with pytest.raises(GLContextError, match="EGL device 7 does not exist.*GLPOSE_EGL_DEVICE"):
        create_context()


def test_unknown_backend():
    with pytest.raises(ValueError, match="valid backends: auto, egl, osmesa"):
        create_context(backend="vulkan")


def test_no_egl_vendor_explains_the_fix():
    """With no EGL vendor registered the message names it and the Debian/Ubuntu packages."""
    done = run_python(
        "from glpose.glcontext import create_context\n"
        "try:\n    create_context(backend='egl')\nexcept Exception as e:\n"
        "    print(type(e).__name__, e)\n",
        __EGL_VENDOR_LIBRARY_FILENAMES="/nonexistent/vendor.json")
    assert "GLContextError" in done.stdout, done.stderr
    assert "no rendering device" in done.stdout
    assert "apt-get install libegl1 libegl-mesa0 libgl1-mesa-dri" in done.stdout


def test_osmesa_fallback():
    """OSMesa through moderngl's loader: counts agree with EGL's, or a clear message when
    libOSMesa is absent (Debian's libosmesa6; $GLPOSE_OSMESA_LIBRARY names another file)."""
    code = (
        "import numpy as np\n"
        "from glpose.body import BodyModel\nfrom glpose.calibration import load_rig\n"
        "from glpose.resources import asset_path\nfrom glpose.evaluator import Evaluator\n"
        "from glpose.glcontext import create_context, context_info\n"
        "from glpose.skeleton import neutral_seated_pose\n"
        "rig = load_rig(asset_path('rigs', 'studio.toml'))\n"
        "ctx = create_context()\nprint(context_info(ctx)['backend'])\n"
        "with Evaluator(BodyModel(up=rig.up), rig, level=1, ctx=ctx) as ev:\n"
        "    print(ev.evaluate(neutral_seated_pose())[0].tolist(), ctx.error)\n")
    if osmesa_library() is None:
        done = run_python(code, GLPOSE_GL_BACKEND="osmesa")
        assert "libOSMesa was not found" in done.stderr and "libosmesa6" in done.stderr
        pytest.skip("libOSMesa not installed: only the error message was checked")
    osm = run_python(code, GLPOSE_GL_BACKEND="osmesa")
    egl = run_python(code, GLPOSE_GL_BACKEND="egl")
    assert osm.returncode == 0, osm.stderr
    assert osm.stdout.splitlines()[0] == "osmesa" and egl.stdout.splitlines()[0] == "egl"
    assert osm.stdout.splitlines()[1] == egl.stdout.splitlines()[1]


def test_shader_loader_caches_per_context_files_and_defines(gl_ctx):
    cams = {"N_CAMERAS": 4}  # the uniform-block sizes the evaluator defines
    a = shaders.load_program(gl_ctx, "silhouette.vert", "silhouette.frag", defines=cams)
    assert shaders.load_program(gl_ctx, "silhouette.vert", "silhouette.frag",
                                defines=cams) is a
    b = shaders.load_program(gl_ctx, "silhouette.vert", "silhouette.frag",
                             defines={"WRITE_MASK": 1, **cams})
    assert b is not a
    assert "glpose_common.glsl" in gl_ctx.includes
    skin = {"BLEND_SLOTS": 2, "MAX_CHUNK": 8}
    c = shaders.load_program(gl_ctx, compute="skin.comp", defines=skin)
    assert shaders.load_program(gl_ctx, compute="skin.comp", defines=dict(skin)) is c
    other = create_context()
    try:
        assert shaders.load_program(other, "silhouette.vert", "silhouette.frag",
                                    defines=cams) is not a
        n = shaders.cached_program_count(other)
        shaders.release_programs(other)
        assert n == 1 and shaders.cached_program_count(other) == 0
    finally:
        other.release()
        activate(gl_ctx)


def test_shader_loader_errors(gl_ctx):
    with pytest.raises(FileNotFoundError, match="nope.vert"):
        shaders.load_program(gl_ctx, "nope.vert", "silhouette.frag")
    with pytest.raises(ValueError, match="compute shader cannot be combined"):
        shaders.load_program(gl_ctx, "silhouette.vert", compute="skin.comp")
    with pytest.raises(ValueError, match="identifier"):
        shaders.load_program(gl_ctx, "silhouette.vert", defines={"not valid": 1})


def test_defines_and_version_go_after_the_version_line():
    src = "#version 430\nvoid main() {}\n"
    out = shaders._with_defines(src, (("A", "1"),), "x", version=450)
    assert out.splitlines()[:2] == ["#version 450", "#define A 1"]
    assert shaders._with_defines(src, (), "x", version=330).startswith("#version 430")


def test_shaders_ship_with_the_package():
    names = {p.name for p in (ROOT / "shaders").iterdir()}
    assert {"glpose_common.glsl", "skin.comp", "bounds.comp", "count.comp",
            "silhouette.vert", "silhouette.frag"} <= names
    assert np.all([n.rsplit(".", 1)[1] in ("glsl", "vert", "frag", "comp") for n in names])
