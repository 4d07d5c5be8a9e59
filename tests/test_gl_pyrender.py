"""pyrender's SEG render as a second oracle, in a subprocess, and the evaluator still working
in this session afterwards."""

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from _cpu_raster import boundary
from test_gl_evaluator import random_poses

from glpose.body import BodyModel
from glpose.calibration import load_rig
from glpose.evaluator import Evaluator
from glpose.resources import asset_path

pytest.importorskip("pyrender")
pytestmark = pytest.mark.gl
HERE = Path(__file__).resolve().parent


def test_matches_pyrender_seg_and_both_work_in_one_session(gl_ctx, tmp_path):
    """Tolerance: the two rasterisers differ only on pixels along the silhouette boundary
    (pixel centres on an edge, float rounding, pyrender's own projection matrix): every
    differing pixel is a boundary pixel of the pyrender silhouette, at most 0.2 % of it."""
    rig = load_rig(asset_path("rigs", "studio.toml"))
    model = BodyModel(up=rig.up)
    poses = random_poses(2, seed=41)
    with Evaluator(model, rig, ctx=gl_ctx) as ev:
        before = ev.evaluate(poses)[0]
        masks = ev.render_masks(poses)
        cams = ev.cameras
        np.savez(tmp_path / "in.npz", vertices=model.vertices(poses, ev.level),
                 triangles=model.triangles_at(ev.level), K=np.array([c.K for c in cams]),
                 view=np.array([c.view_matrix_gl() for c in cams]),
                 size=np.array([c.size for c in cams]))
        done = subprocess.run([sys.executable, str(HERE / "_pyrender_oracle.py"),
                               str(tmp_path / "in.npz"), str(tmp_path / "out.npz")],
                              capture_output=True, text=True, timeout=300,
                              env={**os.environ, "PYOPENGL_PLATFORM": "egl"})
        assert done.returncode == 0, done.stderr[-2000:]
        oracle = np.load(tmp_path / "out.npz")["masks"]
        assert oracle.shape == masks.shape
        for p in range(len(poses)):
            for c in range(len(cams)):
                ref, got = oracle[p, c], masks[p, c]
                assert ref.sum() > 5000
                differ = ref != got
                assert np.all(boundary(ref)[differ])
                assert differ.sum() <= 0.002 * ref.sum() + 2
        # pyrender ran (and terminated its EGL display) meanwhile: the evaluator still works
        assert np.array_equal(ev.evaluate(poses)[0], before)
