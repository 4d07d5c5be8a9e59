"""Undistortion against an independent oracle: cv2.projectPoints puts bright dots where the lens
does, the undistorted image must show them where the pinhole projection puts them."""

from pathlib import Path

import cv2
import numpy as np
import pytest

from glpose.camera import Camera, look_at
from glpose.undistort import Undistorter

UTRECHT = Path(__file__).resolve().parents[2] / "shared" / "data" / "utrecht"
TOLERANCE_PX = 0.5  # the bound on the undistorted dot position
SIGMA_PX = 1.2  # dot radius (Gaussian sigma), pixels
WINDOW_PX = 5  # half side of the centroid window around the expected position


def synthetic_camera(skew=0.0):
    R, t = look_at((0.3, -3.0, 1.2), (0.0, 0.0, 0.9))
    K = [[520.0, skew, 322.0], [0.0, 515.0, 236.5], [0.0, 0.0, 1.0]]
    return Camera("synthetic", K, [-0.32, 0.12, 8e-4, -6e-4, -0.02], R, t, (640, 480))


def utrecht_cameras():
    if not UTRECHT.is_dir():
        pytest.skip(f"Utrecht data not found at {UTRECHT} (optional; see shared/data)")
    from glpose.calibration import load_rig

    return list(load_rig(UTRECHT, units="mm"))


def dot_targets(camera, step=40, margin=2 * WINDOW_PX):
    """World points on a grid of pinhole pixels, their pinhole pixels and distorted pixels."""
    w, h = camera.size
    u, v = np.meshgrid(np.arange(margin, w - margin, step, dtype=float),
                       np.arange(margin, h - margin, step, dtype=float))
    pinhole = np.c_[u.ravel(), v.ravel()]
    rays = np.c_[pinhole, np.ones(len(pinhole))] @ np.linalg.inv(camera.K).T
    world = (rays * 3.0 - camera.t) @ camera.R  # 3 m deep along each pixel's ray
    distorted, _ = cv2.projectPoints(world, camera.rotation_vector, camera.t, camera.K, camera.dist)
    distorted = distorted.reshape(-1, 2)
    if camera.K[0, 1] != 0:  # cv2.projectPoints ignores skew; Camera.project is the oracle then
        distorted = camera.project(world)
    inside = np.all((distorted > margin) & (distorted < np.array([w, h]) - 1 - margin), axis=1)
    return pinhole[inside], distorted[inside]


def render_dots(size, centres):
    """Float32 image of Gaussian dots at sub-pixel ``centres`` (N, 2), OpenCV pixel convention."""
    w, h = size
    image = np.zeros((h, w), np.float32)
    r = int(np.ceil(4 * SIGMA_PX))
    for cu, cv in centres:
        u0, v0 = int(round(cu)), int(round(cv))
        us, vs = np.arange(u0 - r, u0 + r + 1), np.arange(v0 - r, v0 + r + 1)
        g = np.exp(-((us[None] - cu) ** 2 + (vs[:, None] - cv) ** 2) / (2 * SIGMA_PX**2))
        image[vs[0]:vs[-1] + 1, us[0]:us[-1] + 1] += 200 * g.astype(np.float32)
    return image


def centroids(image, expected):
    found = []
    for eu, ev in expected:
        u0, v0 = int(round(eu)), int(round(ev))
        patch = image[v0 - WINDOW_PX:v0 + WINDOW_PX + 1, u0 - WINDOW_PX:u0 + WINDOW_PX + 1]
        patch = patch.astype(np.float64)
        vs, us = np.mgrid[v0 - WINDOW_PX:v0 + WINDOW_PX + 1, u0 - WINDOW_PX:u0 + WINDOW_PX + 1]
        found.append([(patch * us).sum() / patch.sum(), (patch * vs).sum() / patch.sum()])
    return np.array(found)


def check_camera(camera, dtype=np.float32):
    pinhole, distorted = dot_targets(camera)
    assert len(pinhole) > 50
    image = render_dots(camera.size, distorted)
    if dtype == np.uint8:
        image = np.clip(image, 0, 255).astype(np.uint8)
    und = Undistorter(camera)
    error = np.linalg.norm(centroids(und.image(image), pinhole) - pinhole, axis=1)
    assert error.max() <= TOLERANCE_PX, f"{camera.name}: max error {error.max():.3f} px"
    # without undistortion the dots are far off (the test can fail)
    assert np.linalg.norm(distorted - pinhole, axis=1).max() > 5
    return error


def test_synthetic_camera_dots_land_on_pinhole_projection():
    error = check_camera(synthetic_camera())
    assert np.median(error) < 0.1


def test_synthetic_camera_uint8_image():
    check_camera(synthetic_camera(), dtype=np.uint8)


def test_skewed_camera_uses_camera_model():
    error = check_camera(synthetic_camera(skew=3.0))
    assert np.median(error) < 0.1


def test_utrecht_cameras_dots_land_on_pinhole_projection():
    for camera in utrecht_cameras():
        assert camera.dist[0] < -0.3  # the strong barrel distortion the test is about
        check_camera(camera)


def test_pinhole_camera_and_mask():
    camera = synthetic_camera()
    und = Undistorter(camera)
    assert np.array_equal(und.camera.K, camera.K) and not np.any(und.camera.dist)
    assert und.camera.size == camera.size and np.array_equal(und.camera.R, camera.R)
    mask = np.zeros((480, 640), bool)
    mask[200:260, 300:380] = True
    out = und.mask(mask)
    assert out.dtype == bool and out.shape == mask.shape
    assert set(np.unique(und.mask(mask.astype(np.uint8) * 255))) <= {False, True}
    # the rectangle's centre maps where the lens model says
    (cu, cv), = und.points([[339.5, 229.5]])
    v, u = np.nonzero(out)
    assert abs(u.mean() - cu) < 1.5 and abs(v.mean() - cv) < 1.5


def test_points_inverse_of_projection():
    camera = synthetic_camera()
    pinhole, distorted = dot_targets(camera)
    assert np.abs(Undistorter(camera).points(distorted) - pinhole).max() < 1e-3


def test_wrong_size_is_refused():
    und = Undistorter(synthetic_camera())
    with pytest.raises(ValueError, match="expected \\(480, 640\\)"):
        und.image(np.zeros((100, 100), np.uint8))


def test_mask_preparation_of_fit_and_track_puts_a_distorted_skewed_mask_on_the_pinhole():
    """fit, track and shape prepare masks through one owner (pipeline.MaskPreparation): a
    binary disk at the distorted projection of a 3-D point lands on its pinhole projection,
    skew included, and pixels sampled outside the observed image are background."""
    from glpose.calibration import Rig
    from glpose.pipeline import MaskPreparation

    camera = synthetic_camera(skew=3.0)
    pinhole, distorted = dot_targets(camera, step=80)
    w, h = camera.size
    vs, us = np.mgrid[0:h, 0:w]
    mask = np.zeros((h, w), bool)
    for cu, cv in distorted:
        mask |= (us - cu) ** 2 + (vs - cv) ** 2 <= 4.0**2
    prepare = MaskPreparation(Rig([camera]))
    (out,) = prepare([mask])
    assert prepare.rig[0].dist.tolist() == [0.0] * 5 and prepare.rig[0].K[0, 1] == 3.0
    error = np.linalg.norm(centroids(out.astype(np.float32), pinhole) - pinhole, axis=1)
    # nearest-neighbour sampling moves each boundary pixel of a binary disk by up to 0.5 px
    assert error.max() < 0.6 and np.median(error) < 0.3, error
    assert np.linalg.norm(distorted - pinhole, axis=1).max() > 5  # the test can fail
    assert prepare({camera.name: mask})[0].tolist() == out.tolist()  # dict or list
    # a pincushion lens: the pinhole image's corners sample outside the observed image
    pincushion = Camera("pin", camera.K, [0.25, 0.0, 0.0, 0.0, 0.0], camera.R, camera.t,
                        camera.size)
    prepare = MaskPreparation(Rig([pincushion]))
    (full,) = prepare([np.ones((h, w), bool)])
    valid = prepare.undistorters["pin"].valid
    assert not valid.all() and not full[~valid].any() and full[valid].all()
