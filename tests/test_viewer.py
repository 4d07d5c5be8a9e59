"""viewer.html: its embedded data read back by hand, and the page rendered offline by a
headless Chromium (Debian's ``chromium``; skipped when no Chromium/Chrome is found)."""

import base64
import html.parser
import json
import shutil
import subprocess
from pathlib import Path

import cv2
import numpy as np
import pytest

from glpose.body import BodyModel
from glpose.calibration import load_rig
from glpose.errors import InputError
from glpose.gltf import gltf_rotation, write_motion_glb
from glpose.resources import asset_path
from glpose.skeleton import DOF_INDEX, neutral_seated_pose
from glpose.viewer import LICENSE, viewer_cameras, write_viewer

BACKGROUND = (30, 34, 40)  # RGB of the viewer's background, 0x1e2228 (tools/viewer/src)
POOR_RED = (255, 107, 107)  # RGB of the "poor fit" text, #ff6b6b (glpose/viewer/viewer.html)
DOUBTFUL_AMBER = (255, 194, 102)  # of the "may be wrong" text, #ffc266
SIZE = (800, 600)  # browser window, pixels
BROWSERS = ("chromium", "chromium-browser", "google-chrome", "google-chrome-stable", "chrome")


def arm_motion():
    """Three frames: seated, the left arm raised out to the side, seated again."""
    seated = neutral_seated_pose((0.0, 0.0, 0.70)).vector
    raised = seated.copy()
    raised[DOF_INDEX["gamma3"]], raised[DOF_INDEX["alpha4"]] = np.radians(95.0), 0.0
    raised[DOF_INDEX["alpha3"]] = 0.0
    return np.array([seated, raised, seated]), np.array([2.0, 2.04, 2.08])


@pytest.fixture(scope="module")
def scene(tmp_path_factory):
    folder = tmp_path_factory.mktemp("viewer")
    model = BodyModel(max_level=1)
    poses, times = arm_motion()
    glb = write_motion_glb(folder / "motion.glb", model, poses, times, level=1)
    rig = load_rig(asset_path("rigs", "studio.toml"))
    cameras = viewer_cameras(rig, gltf_rotation(model.up))
    quality = [{"iou": 0.91, "poor": False}, {"iou": 0.42, "poor": True},
               {"iou": 0.89, "poor": False, "doubtful": True}]
    page = write_viewer(folder / "viewer.html", glb, cameras, quality, title="arm <test>")
    return folder, glb, rig, cameras, page


class _Scripts(html.parser.HTMLParser):
    """Collects the text of every <script> element by id, as a browser's parser splits them."""

    def __init__(self):
        super().__init__()
        self.scripts, self._id, self.comments = {}, None, []

    def handle_starttag(self, tag, attrs):
        if tag == "script":
            self._id = dict(attrs).get("id", "bundle")
            self.scripts[self._id] = ""

    def handle_endtag(self, tag):
        if tag == "script":
            self._id = None

    def handle_data(self, data):
        if self._id is not None:
            self.scripts[self._id] += data

    def handle_comment(self, data):
        self.comments.append(data)


def scripts_of(page):
    parser = _Scripts()
    parser.feed(open(page, encoding="utf-8").read())
    return parser


def test_the_page_embeds_the_glb_cameras_quality_and_licence(scene):
    folder, glb, rig, cameras, page = scene
    parser = scripts_of(page)
    assert set(parser.scripts) == {"glpose-data", "glpose-glb", "bundle"}
    assert base64.b64decode(parser.scripts["glpose-glb"]) == open(glb, "rb").read()
    data = json.loads(parser.scripts["glpose-data"])
    assert [c["name"] for c in data["cameras"]] == rig.names
    assert data["quality"] == [{"iou": 0.91, "poor": False, "doubtful": False},
                               {"iou": 0.42, "poor": True, "doubtful": False},
                               {"iou": 0.89, "poor": False, "doubtful": True}]
    assert "three.js" in parser.comments[0] and LICENSE.read_text().strip() in parser.comments[0]
    assert "Permission is hereby granted" in parser.comments[0]
    assert "arm &lt;test&gt;" in open(page, encoding="utf-8").read()
    assert "http://" not in parser.scripts["glpose-data"] + parser.scripts["glpose-glb"]


def test_viewer_cameras_are_the_rig_in_the_gltf_frame(scene):
    _, _, rig, cameras, _ = scene
    G = gltf_rotation((0.0, 0.0, 1.0))
    for cam, d in zip(rig, cameras):
        R = np.array(d["rotation"])
        # a world point in front of the camera: its glTF image is along column 3 (z forward)
        X = cam.center + 1.7 * cam.viewing_direction
        np.testing.assert_allclose(np.array(d["centre"]) + 1.7 * R[:, 2], G @ X, atol=1e-12)
        np.testing.assert_allclose(R[:, 1], -(G @ cam.up_direction), atol=1e-12)  # y down
        assert (d["width"], d["height"]) == (cam.width, cam.height)


def test_hostile_names_cannot_close_the_script_and_bad_input_is_refused(scene, tmp_path):
    _, glb, _, cameras, _ = scene
    evil = dict(cameras[0], name="</script><script>alert(1)</script><!--")
    page = write_viewer(tmp_path / "v.html", glb, [evil])
    parser = scripts_of(page)
    assert set(parser.scripts) == {"glpose-data", "glpose-glb", "bundle"}
    assert json.loads(parser.scripts["glpose-data"])["cameras"][0]["name"] == evil["name"]
    with pytest.raises(FileExistsError):
        write_viewer(page, glb, [])
    gaps = scripts_of(write_viewer(tmp_path / "n.html", glb, cameras, [None, None, None]))
    assert json.loads(gaps.scripts["glpose-data"])["quality"] == [None, None, None]
    with pytest.raises(ValueError, match="one entry per frame of the motion \\(3\\)"):
        write_viewer(tmp_path / "q.html", glb, cameras, [None, None])
    with pytest.raises(ValueError, match="finite"):
        write_viewer(tmp_path / "q.html", glb, cameras, [None, {"iou": float("nan"),
                                                                 "poor": False}, None])
    with pytest.raises(ValueError, match="rotation"):
        write_viewer(tmp_path / "q.html", glb, [dict(cameras[0], rotation=np.eye(3) * 2)])
    with pytest.raises(ValueError, match="lacks K"):
        write_viewer(tmp_path / "q.html", glb, [{k: v for k, v in cameras[0].items()
                                                 if k != "K"}])  # fmt: skip
    with pytest.raises(InputError, match="not found"):
        write_viewer(tmp_path / "q.html", tmp_path / "missing.glb", [])
    with pytest.raises(InputError, match="not a binary glTF"):
        write_viewer(tmp_path / "q.html", b"PK\x03\x04 not a glb at all", [])
    assert not (tmp_path / "q.html").exists()


# --- the page in a browser -----------------------------------------------------------
def screenshots(page, frames, folder):
    """PNG screenshots (RGB arrays) of the page opened at ``#frame=N`` for each frame, taken
    by headless Chromium (software WebGL through SwiftShader), two browsers at a time."""
    browser = next((b for b in map(shutil.which, BROWSERS) if b), None)
    if browser is None:
        pytest.skip(f"no Chromium/Chrome found (tried {', '.join(BROWSERS)}); Debian: "
                    "apt-get install chromium")
    runs = []
    for f in frames:
        out = folder / f"frame{f}.png"
        cmd = [browser, "--headless=new", "--disable-gpu", "--no-sandbox",
               "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--hide-scrollbars",
               "--no-first-run", "--no-default-browser-check", f"--user-data-dir={folder}/p{f}",
               f"--window-size={SIZE[0]},{SIZE[1]}", "--virtual-time-budget=2000",
               f"--screenshot={out}", f"{page.as_uri()}#frame={f}"]  # fmt: skip
        runs.append((out, subprocess.Popen(cmd, stdout=subprocess.PIPE,
                                           stderr=subprocess.STDOUT)))
    images = []
    for out, proc in runs:
        log = proc.communicate(timeout=90)[0].decode(errors="replace")
        assert proc.returncode == 0 and out.exists(), log[-2000:]
        images.append(cv2.imread(str(out))[..., ::-1])
    return images


def body_mask(image):
    """Pixels of the orange body (glpose.gltf.BODY_COLOUR, lit): red well above blue."""
    r, g, b = (image[..., i].astype(int) for i in range(3))
    return (r > 120) & (r - b > 60) & (r >= g)


def near(image, rgb, tol=12):
    return np.abs(image.astype(int) - rgb).max(axis=-1) <= tol


def test_the_browser_shows_the_body_centred_and_the_frame_parameter_moves_the_arm(scene):
    folder, _, _, _, page = scene
    first, raised, doubtful = screenshots(Path(page), [0, 1, 2], folder)
    h, w = first.shape[:2]
    assert (w, h) == SIZE
    centre = (slice(int(0.2 * h), int(0.8 * h)), slice(int(0.25 * w), int(0.75 * w)))
    scene_area = (slice(0, int(0.9 * h)), slice(None))  # above the control bar
    for image in (first, raised):
        body = body_mask(image)
        assert body[centre].mean() > 0.04, "the body is not in the middle of the view"
        border = body[scene_area].copy()
        border[centre] = False
        assert border.mean() < 0.01, "body-coloured pixels far from the middle"
        top = image[: int(0.15 * h), int(0.3 * w) :]  # no title, no grid, no body up there
        assert near(top, BACKGROUND).mean() > 0.95, "the background is not the viewer's"
    moved = body_mask(first)[scene_area] ^ body_mask(raised)[scene_area]
    assert moved.sum() > 500, "frame 1 (arm raised) looks like frame 0"
    bar = (slice(int(0.9 * h), h), slice(None))
    assert near(raised[bar], POOR_RED, 40).sum() > 30, "frame 1's 'poor fit' label is missing"
    assert near(first[bar], POOR_RED, 40).sum() == 0, "frame 0 is not poor but shows red"
    assert near(doubtful[bar], DOUBTFUL_AMBER, 30).sum() > 30, "frame 2's 'may be wrong' is missing"
    assert near(doubtful[bar], POOR_RED, 40).sum() == 0, "frame 2 is doubtful, not poor"
    assert near(raised[bar], DOUBTFUL_AMBER, 30).sum() == 0, "frame 1 is poor, not doubtful"
