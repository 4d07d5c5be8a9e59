"""Generate assets/rigs/studio.toml, glpose's default four-camera studio rig.

World frame of the default scene: metres, z up, floor z = 0; the person sits at the origin
facing -y (their left is +x), waist at about (0, 0, 0.70), head top near z = 1.50, forearms on
a table in front reaching y = -0.45. As in the paper's cube setup, three cameras stand in front
of the person ("left" on the person's left, +x; "centre"; "right"), 45 degrees apart, and a
fourth ("top") looks down from above. Every camera is 640x480, fx = fy = 600 px, no distortion.

Run from the repository root: ``python tools/make_studio_rig.py [--check]``. The generator
asserts that the upper-body box projects inside every image with a margin; ``--check`` only
verifies that the committed asset equals what would be generated.
"""

import argparse
import sys
import tempfile
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from glpose.calibration import Rig, load_toml, save_toml  # noqa: E402
from glpose.camera import Camera, look_at  # noqa: E402

OUTPUT = Path(__file__).resolve().parents[1] / "assets" / "rigs" / "studio.toml"
SIZE = (640, 480)  # pixels, (width, height)
FOCAL = 600.0  # pixels: about 56 x 44 degrees field of view at 640 x 480
TARGET = np.array([0.0, -0.15, 1.05])  # metres: centre of the upper body and the table edge
RING_DISTANCE = 2.0  # metres: horizontal distance of the front cameras from the target
RING_HEIGHT = 1.3  # metres: height of the front cameras above the floor
TOP_EYE = np.array([0.0, -0.6, 2.7])  # metres: above and slightly in front of the person
TOP_TARGET = np.array([0.0, 0.0, 1.0])  # metres: centres the box in the top view
BOX = ((-0.5, 0.5), (-0.55, 0.3), (0.6, 1.55))  # metres: upper body + forearms on the table
MARGIN = 10  # pixels: the box corners must stay this far inside the image


def studio_rig():
    """The default studio rig, a :class:`glpose.calibration.Rig` with world up +z."""
    K = np.array([[FOCAL, 0.0, (SIZE[0] - 1) / 2], [0.0, FOCAL, (SIZE[1] - 1) / 2], [0, 0, 1]])
    cameras = []
    for name, azimuth_deg in (("left", 45.0), ("centre", 0.0), ("right", -45.0)):
        a = np.radians(azimuth_deg)  # measured from -y (in front) towards +x (person's left)
        eye = TARGET + RING_DISTANCE * np.array([np.sin(a), -np.cos(a), 0.0])
        eye[2] = RING_HEIGHT
        R, t = look_at(eye, TARGET)
        cameras.append(Camera(name, K, None, R, t, SIZE))
    R, t = look_at(TOP_EYE, TOP_TARGET)  # up +z: the person's head is up in the image
    cameras.append(Camera("top", K, None, R, t, SIZE))
    return Rig(cameras, up=(0.0, 0.0, 1.0), source="tools/make_studio_rig.py")


def box_corners():
    """(8, 3) float64: corners of :data:`BOX`, metres."""
    return np.array(np.meshgrid(*BOX, indexing="ij")).reshape(3, -1).T


def check_framing(rig, margin=MARGIN):
    """Raise AssertionError unless every box corner is in front of and inside every camera."""
    corners = box_corners()
    for cam in rig:
        depth = cam.world_to_camera(corners)[:, 2]
        uv = cam.project(corners)
        inside = (uv >= margin) & (uv <= np.array(cam.size) - 1 - margin)
        assert np.all(depth > 0) and inside.all(), f"{cam.name}: box corners at {uv.round(1)}"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="compare with the committed asset")
    args = parser.parse_args()
    rig = studio_rig()
    check_framing(rig)
    if args.check:
        with tempfile.TemporaryDirectory() as tmp:
            save_toml(rig, Path(tmp) / "studio.toml")
            same = (Path(tmp) / "studio.toml").read_text() == OUTPUT.read_text()
        print("up to date" if same else f"{OUTPUT} differs from the generator")
        return 0 if same else 1
    save_toml(rig, OUTPUT, overwrite=True)
    check_framing(load_toml(OUTPUT))
    for cam in rig:
        uv = cam.project(box_corners())
        print(f"{cam.name:7s} centre {cam.center.round(3)}  box u {uv[:, 0].min():.0f}..."
              f"{uv[:, 0].max():.0f}  v {uv[:, 1].min():.0f}...{uv[:, 1].max():.0f}")
    print(f"wrote {OUTPUT}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
