"""Shared fixtures: one headless GL context for the session (moderngl's CI pattern), the
default studio rig, and ``--runslow`` for tests marked ``slow``."""

import pytest


def pytest_addoption(parser):
    parser.addoption("--runslow", action="store_true", default=False,
                     help="also run tests marked slow")


def pytest_collection_modifyitems(config, items):
    if config.getoption("--runslow"):
        return
    skip = pytest.mark.skip(reason="slow: run with --runslow")
    for item in items:
        if "slow" in item.keywords:
            item.add_marker(skip)


@pytest.fixture(scope="session")
def gl_session():
    """The session's OpenGL 4.3 context (EGL), or a skip naming what is missing."""
    from glpose.errors import GlposeError
    from glpose.glcontext import create_context

    try:
        ctx = create_context()
    except GlposeError as e:
        pytest.skip(f"no OpenGL 4.3 context: {e}")
    yield ctx
    ctx.release()


@pytest.fixture
def gl_ctx(gl_session):
    """The session context made current; the test must leave no GL error behind."""
    from glpose.glcontext import activate

    activate(gl_session)
    gl_session.clear_errors()
    yield gl_session
    activate(gl_session)
    assert gl_session.error == "GL_NO_ERROR"


@pytest.fixture(scope="module")
def rig():
    """The default studio rig (``assets/rigs/studio.toml``: four 640x480 cameras, z up)."""
    from glpose.calibration import load_rig
    from glpose.resources import asset_path

    return load_rig(asset_path("rigs", "studio.toml"))
