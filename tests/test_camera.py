"""Camera: the OpenCV projection model, the OpenGL matrices, resizing, validation, look_at."""

import cv2
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from glpose.camera import Camera, decompose_projection, look_at


def random_camera(rng, skew=0.0, distortion=True, size=(640, 480)):
    """A random camera looking roughly at the world origin from 2-4 m, and its pose."""
    w, h = size
    fx, fy = rng.uniform(400, 900, 2)
    K = np.array([[fx, skew, w / 2 + rng.uniform(-20, 20)], [0, fy, h / 2 + rng.uniform(-20, 20)],
                  [0, 0, 1]])
    dist = np.array([-0.3, 0.1, 1e-3, -2e-3, -0.02]) * rng.uniform(0.2, 1.0, 5)
    R = Rotation.random(random_state=rng).as_matrix()
    t = np.array([0.0, 0.0, rng.uniform(2, 4)]) + rng.uniform(-0.2, 0.2, 3)
    return Camera("cam", K, dist if distortion else None, R, t, size)


def points_in_front(rng, cam, n=200):
    """(n, 3) world points between 1 and 6 m in front of ``cam``, within about +-35 degrees."""
    z = rng.uniform(1, 6, n)
    xy = rng.uniform(-0.7, 0.7, (n, 2)) * z[:, None]
    cam_pts = np.column_stack([xy, z])
    return (cam_pts - cam.t) @ cam.R  # R^T (X_c - t)


def pinhole_oracle(cam, X):
    """Homogeneous K (R X + t), dehomogenised: the textbook pinhole, skew included."""
    x = (cam.K @ (X @ cam.R.T + cam.t).T).T
    return x[:, :2] / x[:, 2:]


def test_project_matches_cv2_projectPoints():
    rng = np.random.default_rng(0)
    for _ in range(20):
        cam = random_camera(rng)
        X = points_in_front(rng, cam)
        expected, _ = cv2.projectPoints(X, cam.rotation_vector, cam.t, cam.K, cam.dist)
        assert np.abs(cam.project(X) - expected.reshape(-1, 2)).max() < 1e-6


def test_project_pinhole_is_K_R_t_with_skew_and_ignores_distortion():
    rng = np.random.default_rng(1)
    cam = random_camera(rng, skew=3.5)
    X = points_in_front(rng, cam)
    assert np.abs(cam.project_pinhole(X) - pinhole_oracle(cam, X)).max() < 1e-9
    assert np.abs(cam.undistorted().project(X) - pinhole_oracle(cam, X)).max() < 1e-9
    # distortion really changes the pixels for this camera
    assert np.abs(cam.project(X) - cam.project_pinhole(X)).max() > 1.0


def test_world_to_camera_and_directions():
    rng = np.random.default_rng(2)
    cam = random_camera(rng)
    np.testing.assert_allclose(cam.world_to_camera(cam.center), 0, atol=1e-12)
    np.testing.assert_allclose(cam.world_to_camera(cam.center + cam.viewing_direction), [0, 0, 1],
                               atol=1e-12)
    np.testing.assert_allclose(cam.world_to_camera(cam.center + cam.up_direction), [0, -1, 0],
                               atol=1e-12)
    np.testing.assert_allclose(cam.projection_matrix() @ np.append(cam.center, 1), 0, atol=1e-9)


def gl_pixels(cam, X, near, far):
    clip = (cam.projection_matrix_gl(near, far) @ cam.view_matrix_gl() @ np.column_stack(
        [X, np.ones(len(X))]).T).T
    ndc = clip[:, :3] / clip[:, 3:]
    W, H = cam.size
    uv = np.column_stack([(ndc[:, 0] + 1) * W / 2 - 0.5, (1 - ndc[:, 1]) * H / 2 - 0.5])
    return uv, ndc[:, 2]


def test_gl_projection_lands_on_pinhole_pixels_with_skew():
    rng = np.random.default_rng(3)
    for skew in (0.0, 4.0, -7.5):
        cam = random_camera(rng, skew=skew, size=(644, 486))
        X = points_in_front(rng, cam)
        uv, _ = gl_pixels(cam, X, 0.5, 10.0)
        assert np.abs(uv - pinhole_oracle(cam, X)).max() < 1e-6


def test_gl_view_matrix_looks_down_minus_z():
    rng = np.random.default_rng(4)
    cam = random_camera(rng)
    X = points_in_front(rng, cam, 10)
    eye = (cam.view_matrix_gl() @ np.column_stack([X, np.ones(10)]).T).T
    np.testing.assert_allclose(eye[:, 2], -cam.world_to_camera(X)[:, 2], atol=1e-12)
    np.testing.assert_allclose(eye[:, 1], -cam.world_to_camera(X)[:, 1], atol=1e-12)


def test_gl_depth_range_is_minus_one_to_one_and_monotonic():
    rng = np.random.default_rng(5)
    cam = random_camera(rng)
    near, far = 0.3, 7.0
    depths = np.linspace(near, far, 50)
    X = (np.column_stack([0.1 * depths, -0.05 * depths, depths]) - cam.t) @ cam.R
    _, ndc_z = gl_pixels(cam, X, near, far)
    assert ndc_z[0] == pytest.approx(-1, abs=1e-12)
    assert ndc_z[-1] == pytest.approx(1, abs=1e-12)
    assert np.all(np.diff(ndc_z) > 0)
    with pytest.raises(ValueError, match="near < far"):
        cam.projection_matrix_gl(2.0, 1.0)


@pytest.mark.parametrize("factor", [0.5, 0.37, 2.0])
def test_scaled_maps_pixels_about_the_corner(factor):
    rng = np.random.default_rng(6)
    cam = random_camera(rng, skew=2.0, size=(644, 486))
    small = cam.scaled(factor)
    assert small.size == (round(644 * factor), round(486 * factor))
    sx, sy = small.width / 644, small.height / 486
    X = points_in_front(rng, cam)
    expected = (cam.project(X) + 0.5) * [sx, sy] - 0.5
    assert np.abs(small.project(X) - expected).max() < 1e-9
    np.testing.assert_allclose(small.R, cam.R)
    np.testing.assert_allclose(small.dist, cam.dist)


def test_scaled_half_and_undistorted():
    cam = Camera("c", [[600, 0, 319.5], [0, 600, 239.5], [0, 0, 1]], [0.1, 0, 0, 0], np.eye(3),
                 [0, 0, 2], (640, 480))
    half = cam.scaled(0.5)
    assert half.size == (320, 240)
    np.testing.assert_allclose(half.K, [[300, 0, 159.5], [0, 300, 119.5], [0, 0, 1]])
    np.testing.assert_array_equal(cam.dist, [0.1, 0, 0, 0, 0])
    np.testing.assert_array_equal(cam.undistorted().dist, np.zeros(5))
    with pytest.raises(ValueError, match="positive"):
        cam.scaled(0)


GOOD = dict(name="c", K=np.diag([500.0, 500.0, 1.0]) + [[0, 0, 320], [0, 0, 240], [0, 0, 0]],
            dist=np.zeros(5), R=np.eye(3), t=np.zeros(3), size=(640, 480))


@pytest.mark.parametrize(
    "change, message",
    [
        (dict(K=np.eye(2)), r"K must have shape \(3, 3\)"),
        (dict(K=[[500, 0, 320], [0, -500, 240], [0, 0, 1]]), "focal lengths"),
        (dict(K=[[500, 0, 320], [0, 500, 240], [0, 0, 2]]), r"K must be \[\[fx"),
        (dict(K=[[500, 0, np.nan], [0, 500, 240], [0, 0, 1]]), "finite"),
        (dict(R=np.diag([1.0, 1.0, -1.0])), "det"),
        (dict(R=np.eye(3) * 1.001), "rotation"),
        (dict(t=[0, 0]), r"t must have shape \(3,\)"),
        (dict(t=[0, 0, np.inf]), "finite"),
        (dict(size=(640, 0)), "positive integers"),
        (dict(size=(640.5, 480)), "positive integers"),
        (dict(dist=[0.1, 0.2, 0.0]), "0, 4 or 5 coefficients"),
        (dict(dist=[0, 0, 0, 0, 0, 0.3, 0, 0]), "supports only k1 k2 p1 p2 k3"),
    ],
)
def test_validation_errors(change, message):
    with pytest.raises(ValueError, match=message) as info:
        Camera(**{**GOOD, **change})
    assert "camera 'c'" in str(info.value)


def test_distortion_lengths_accepted():
    assert Camera(**{**GOOD, "dist": [0.1, 0.2, 0.0, 0.0]}).dist.shape == (5,)
    cam = Camera(**{**GOOD, "dist": [0.1, 0.2, 0.0, 0.0, 0.05, 0, 0, 0]})
    np.testing.assert_array_equal(cam.dist, [0.1, 0.2, 0, 0, 0.05])
    assert Camera(**{**GOOD, "dist": None}).dist.tolist() == [0] * 5
    assert Camera(**{**GOOD, "t": [[1], [2], [3]]}).t.tolist() == [1, 2, 3]


def test_look_at():
    eye, target = np.array([1.4, -1.6, 1.3]), np.array([0.0, -0.15, 1.05])
    R, t = look_at(eye, target)
    cam = Camera("c", GOOD["K"], None, R, t, (640, 480))
    np.testing.assert_allclose(cam.center, eye, atol=1e-12)
    np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-12)
    assert np.linalg.det(R) == pytest.approx(1)
    np.testing.assert_allclose(cam.project(target[None])[0], [320, 240], atol=1e-9)
    # a point straight above the target appears straight above the principal point
    u, v = cam.project((target + [0, 0, 0.3])[None])[0]
    assert u == pytest.approx(320, abs=1e-9) and v < 240 - 50
    # image x points to the right: for a camera in front of the origin looking along +y, +x is right
    R, t = look_at([0, -2, 1], [0, 0, 1])
    right = Camera("c", GOOD["K"], None, R, t, (640, 480)).project(np.array([[0.5, 0, 1]]))[0]
    assert right[0] > 320
    with pytest.raises(ValueError, match="parallel"):
        look_at([0, 0, 3], [0, 0, 0])
    with pytest.raises(ValueError, match="coincide"):
        look_at([1, 1, 1], [1, 1, 1])


def test_decompose_projection_recovers_K_R_t_from_any_scale():
    rng = np.random.default_rng(7)
    cam = random_camera(rng, skew=1.5, distortion=False)
    for scale in (1.0, -3.7, 1e-3):
        K, R, t = decompose_projection(scale * cam.projection_matrix())
        np.testing.assert_allclose(K, cam.K, atol=1e-9, rtol=0)
        np.testing.assert_allclose(R, cam.R, atol=1e-12)
        np.testing.assert_allclose(t, cam.t, atol=1e-12)
