"""Silhouettes (glpose.segment) and frame sources (glpose.video).

Synthetic oracle: glpose's body model, projected into a studio camera and filled triangle by
triangle (cv2.fillConvexPoly, painter's order, flat Lambert shading, skin and shirt colours),
gives the true silhouette; the shaded person is composited over (a) a blue or green backdrop
with vignetting and a soft shadow, (b) a textured plate with a global exposure change and a soft
shadow beside the person, then blurred (sigma 0.7 px, optics) and given Gaussian sensor noise
(sigma 4 grey levels). Masks must reach IoU >= 0.97 against the true silhouette (measured with
the defaults: chroma blue 0.993-0.994, green 0.988, background 0.982-0.985).

Real footage (skipped without ../shared/data/utrecht): ``background`` with the per-pixel median
of 40 frames of ``camN/background.avi`` as plate, frame 200 of ``camN/video.avi``. "One blob
and little else" is measured as: after clean-up exactly one 8-connected component; at least
99 % of its pixels inside the projection (with distortion) of a generous box around the
person (x -300..1000, y -800..900, z -2300..0 mm; the README's voxel carving finds the person
in x -80..760, y -600..680); its bounding box contains the projection of the README's person
location (340, 40, -800) mm; it reaches down to the floor there (its bottom row is at most
10 px above the floor point's projection: the feet); and its top row, read as a height on the
vertical line through that location, lies between 1.3 and 2.2 m in every camera with the four
cameras agreeing within 0.25 m (measured 1.79-1.94 m: the horse-head mask's ears; taller than a
seated person usually is, so the rig's scale or floor may deserve a look).
"""

from pathlib import Path

import cv2
import numpy as np
import pytest

from glpose.body import PART_NAMES, BodyModel
from glpose.calibration import load_rig
from glpose.errors import InputError
from glpose.resources import asset_path
from glpose.segment import (
    Segmenter,
    background_difference,
    clean_mask,
    load_mask_sequence,
    mask_frames,
    save_masks,
)
from glpose.skeleton import neutral_seated_pose
from glpose.video import (
    MultiCameraFrames,
    background_plate,
    layout_paths,
    open_sources,
    parse_frames,
    parse_video_args,
    select_frames,
)

UTRECHT = Path(__file__).resolve().parents[2] / "shared" / "data" / "utrecht"
NOISE_SIGMA = 4.0  # grey levels: sensor noise
OPTICS_SIGMA = 0.7  # pixels: lens/sensor blur of the composite
EXPOSURE = 1.04  # global gain of the frame against the plate
SKIN, SHIRT = np.array([120, 150, 205.0]), np.array([70, 60, 150.0])  # BGR
IOU_MIN = 0.97


def iou(a, b):
    return (a & b).sum() / max((a | b).sum(), 1)


# --- synthetic scene --------------------------------------------------------------------------


@pytest.fixture(scope="module")
def person():
    """{camera name: (true mask (h, w) bool, colour (h, w, 3) float32)} for two studio cameras."""
    rig = load_rig(asset_path("rigs", "studio.toml"))
    model = BodyModel()
    vertices = model.vertices(neutral_seated_pose().vector, level=2)[0]
    triangles = model.triangles_at(2)
    parts = np.array(PART_NAMES)[model.vertex_parts(2)[triangles[:, 0]]]
    skin = np.isin(parts, ["head", "left_lower_arm", "right_lower_arm"])
    light = np.array([0.3, -0.6, 0.75]) / np.linalg.norm([0.3, -0.6, 0.75])
    out = {}
    for camera in (rig["centre"], rig["left"]):
        w, h = camera.size
        tri = vertices[triangles]  # T x 3 x 3
        normal = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
        normal /= np.linalg.norm(normal, axis=1, keepdims=True)
        centre = tri.mean(axis=1)
        normal *= np.sign(np.einsum("ta,ta->t", normal, camera.center - centre))[:, None]
        shade = 0.45 + 0.55 * np.clip(normal @ light, 0, 1)
        depth = camera.world_to_camera(centre)[:, 2]
        uv = np.round(camera.project(tri) * 16).astype(np.int32)  # 4 fractional bits
        colour = np.zeros((h, w, 3), np.float32)
        mask = np.zeros((h, w), np.uint8)
        for t in np.argsort(-depth):  # painter's order, far to near
            c = (SKIN if skin[t] else SHIRT) * shade[t]
            cv2.fillConvexPoly(colour, uv[t], c.tolist(), cv2.LINE_8, 4)
            cv2.fillConvexPoly(mask, uv[t], 1, cv2.LINE_8, 4)
        out[camera.name] = (mask.astype(bool), colour)
    return out


def soft_shadow(shape, centre, axes, depth=0.4):
    """Multiplicative (h, w) float32 shadow: 1 - depth in an ellipse, blurred edges."""
    s = np.zeros(shape, np.float32)
    cv2.ellipse(s, centre, axes, 0, 0, 360, depth, -1)
    return 1 - cv2.GaussianBlur(s, (0, 0), 12)


def vignette(shape, strength=0.25):
    h, w = shape
    y, x = np.mgrid[0:h, 0:w]
    r2 = ((x - w / 2) / w) ** 2 + ((y - h / 2) / h) ** 2
    return (1 - strength * r2 / 0.5).astype(np.float32)


def textured_plate(shape, seed):
    """A room-like (h, w, 3) float32 plate: walls, tiled floor, furniture, fine texture.

    Its colours are neutral or cool (greys, white, blue, green, teal) so that the person (skin,
    red shirt) differs in chromaticity, as a shadow-tolerant method needs; brightness alone
    never separates them (dark tiles are as dark as the shirt's shaded side)."""
    rng = np.random.default_rng(seed)
    h, w = shape
    plate = np.zeros((h, w, 3), np.float32)
    plate[: h // 2] = (175, 180, 180)  # pale wall
    plate[h // 2:] = (120, 125, 115)  # floor
    y, x = np.mgrid[h // 2:h, 0:w]
    tiles = ((x // 40 + y // 25) % 2).astype(bool)
    plate[h // 2:][tiles] = (55, 60, 50)
    palette = [(230, 230, 230), (40, 40, 40), (150, 90, 40), (60, 140, 60), (140, 140, 60),
               (200, 160, 120), (90, 90, 90)]
    for _ in range(8):  # furniture-like blocks
        x0, y0 = rng.integers(0, w - 80), rng.integers(h // 4, h - 60)
        colour = np.array(palette[rng.integers(len(palette))]) + rng.normal(0, 8, 3)
        cv2.rectangle(plate, (int(x0), int(y0)), (int(x0 + rng.integers(30, 120)),
                      int(y0 + rng.integers(20, 90))), colour.tolist(), -1)
    low = cv2.resize(rng.normal(0, 10, (6, 8, 3)).astype(np.float32), (w, h),
                     interpolation=cv2.INTER_LINEAR)  # smooth colour variation
    fine = cv2.GaussianBlur(rng.normal(0, 10, (h, w, 3)).astype(np.float32), (0, 0), 1.0)
    return np.clip(cv2.GaussianBlur(plate, (0, 0), 1.2) + low + fine, 0, 255)


def compose(scene, mask, colour, rng, gain=1.0, shadow=None):
    out = scene * gain * (1 if shadow is None else shadow[..., None])
    out = np.where(mask[..., None], colour, out)
    out = cv2.GaussianBlur(out.astype(np.float32), (0, 0), OPTICS_SIGMA)
    out += rng.normal(0, NOISE_SIGMA, out.shape)
    return np.clip(out + 0.5, 0, 255).astype(np.uint8)


def backdrop(shape, bgr):
    return np.broadcast_to(np.array(bgr, np.float32), (*shape, 3)) * vignette(shape)[..., None]


def shadow_beside(mask):
    v, u = np.nonzero(mask)
    return soft_shadow(mask.shape, (int(u.max()) + 30, int(v.max()) - 40), (70, 35))


# --- synthetic silhouettes --------------------------------------------------------------------


@pytest.mark.parametrize("name, colour", [("blue", (170, 90, 30)), ("green", (60, 150, 40))])
def test_chroma_key_iou(person, name, colour):
    rng = np.random.default_rng(1)
    seg = Segmenter("chroma", backdrop=name)
    for camera, (mask, paint) in person.items():
        image = compose(backdrop(mask.shape, colour), mask, paint, rng, shadow=shadow_beside(mask))
        found = seg.mask(image, camera)
        assert found.dtype == bool and found.shape == mask.shape
        assert iou(found, mask) >= IOU_MIN, f"{name} {camera}: IoU {iou(found, mask):.4f}"


def test_chroma_wrong_preset_fails(person):
    """The test can fail: keying a blue backdrop as green keeps the whole frame."""
    mask, paint = person["centre"]
    image = compose(backdrop(mask.shape, (170, 90, 30)), mask, paint, np.random.default_rng(2))
    assert iou(Segmenter("chroma", backdrop="green").mask(image, "centre"), mask) < 0.5


def test_background_iou_with_exposure_and_shadow(person, tmp_path):
    rng = np.random.default_rng(3)
    for k, (camera, (mask, paint)) in enumerate(person.items()):
        scene = textured_plate(mask.shape, seed=10 + k)
        folder = tmp_path / camera
        folder.mkdir()
        for i in range(9):  # a noisy background recording; its median is the plate
            noisy = scene + rng.normal(0, NOISE_SIGMA, scene.shape)
            cv2.imwrite(str(folder / f"bg{i}.png"), np.clip(noisy + 0.5, 0, 255).astype(np.uint8))
        seg = Segmenter("background", plates={camera: background_plate(folder)})
        image = compose(scene, mask, paint, rng, gain=EXPOSURE, shadow=shadow_beside(mask))
        found = seg.mask(image, camera)
        assert iou(found, mask) >= IOU_MIN, f"{camera}: IoU {iou(found, mask):.4f}"
        # the shadow is no part of the silhouette, and plain differencing would have kept it
        shadow = (shadow_beside(mask) < 0.8) & ~mask
        assert found[shadow].mean() < 0.01
        core = (shadow_beside(mask) < 0.7) & ~mask
        plain = np.abs(image.astype(int) - background_plate(folder)).max(axis=2) > 20
        assert plain[core].mean() > 0.5


def test_mog2_sequence(person):
    """MOG2 without a clean plate: 25 empty frames, then the person moves in 3 px steps for 10
    frames and holds still for 20 (a shadow beside them throughout); every one of those 30
    masks reaches IoU >= 0.95 (measured: 0.986 or better; a pixel covered for ~50 frames
    fades, see glpose.segment)."""
    rng = np.random.default_rng(4)
    mask0, paint0 = person["centre"]
    scene = textured_plate(mask0.shape, seed=20)
    seg = Segmenter("mog2")
    for _ in range(25):
        seg.mask(compose(scene, np.zeros_like(mask0), paint0, rng), "centre")
    scores = []
    for step in range(30):
        shift = np.float32([[1, 0, 3 * min(step, 9)], [0, 1, 0]])
        mask = cv2.warpAffine(mask0.astype(np.uint8), shift, mask0.shape[::-1]).astype(bool)
        paint = cv2.warpAffine(paint0, shift, mask0.shape[::-1])
        found = seg.mask(compose(scene, mask, paint, rng, shadow=shadow_beside(mask)), "centre")
        scores.append(iou(found, mask))
    assert min(scores) >= 0.95, f"IoU per frame {np.round(scores, 3)}"


def test_background_difference_is_horprasert_per_pixel():
    """The plane-wise form against the decomposition written out per pixel (float64): the
    brightness ratio, the chromaticity distortion and the dark plate pixels' colour distance."""
    rng = np.random.default_rng(3)
    plate = rng.integers(0, 256, (60, 80, 3)).astype(np.float32)
    plate[:10] = rng.integers(0, 12, (10, 80, 3))  # |B| < dark: the colour distance rules
    image = np.clip(plate * rng.uniform(0.3, 1.5, (60, 80, 1))
                    + rng.normal(0, 15, (60, 80, 3)), 0, 255).astype(np.uint8)
    got = background_difference(image, plate)
    I, B = image.astype(np.float64), plate.astype(np.float64)  # noqa: E741
    want = np.zeros(got.shape, bool)
    for y, x in np.ndindex(got.shape):
        i, b = I[y, x], B[y, x]
        if np.linalg.norm(b) < 30.0:
            want[y, x] = np.linalg.norm(i - b) > 30.0
            continue
        alpha = i @ b / max(b @ b, 1.0)
        distortion = np.linalg.norm(i - alpha * b)
        want[y, x] = (distortion > max(12.0, 0.07 * alpha * np.linalg.norm(b))
                      or not 0.5 <= alpha <= 1.3)
    assert 0.2 < want.mean() < 0.8 and want[:10].any() and not want[:10].all()
    assert (got != want).sum() <= 2  # float32 rounding at a threshold, at most


def test_clean_mask_rules():
    raw = np.zeros((200, 200), bool)
    raw[40:160, 60:140] = True  # the person
    raw[90:95, 90:95] = False  # a small hole: filled
    raw[60:130, 75:80] = False  # a large gap inside: 350 px > 5e-4 * 40000, kept
    raw[10:14, 10:14] = True  # debris: dropped (< 0.3 of the largest)
    raw[180:183, 180:183] = True
    out = clean_mask(raw)
    assert out[92, 92] and not out[100, 77] and not out[12, 12] and not out[181, 181]
    n = cv2.connectedComponents(out.astype(np.uint8), connectivity=8)[0] - 1
    assert n == 1
    two = raw.copy()
    two[20:180, 150:195] = True  # a second body as large: kept
    assert cv2.connectedComponents(clean_mask(two).astype(np.uint8))[0] - 1 == 2


def test_segmenter_errors():
    with pytest.raises(ValueError, match="chroma, background, mog2"):
        Segmenter("grabcut")
    with pytest.raises(TypeError, match="sat_min"):
        Segmenter("chroma", history=3)
    with pytest.raises(ValueError, match="blue, green"):
        Segmenter("chroma", backdrop="red")
    with pytest.raises(InputError, match="no background plate for camera 'a'"):
        Segmenter("background").mask(np.zeros((4, 4, 3), np.uint8), "a")


# --- mask files and frame sources -------------------------------------------------------------


def tiny_rig(size=(32, 24)):
    rig = load_rig(asset_path("rigs", "studio.toml"))
    from glpose.calibration import Rig

    return Rig([cam.resized(size) for cam in list(rig)[:2]])


def test_save_and_load_masks(tmp_path):
    rig = tiny_rig()
    rng = np.random.default_rng(5)
    written = {}
    for frame in (0, 5, 10):
        masks = {name: rng.random((24, 32)) > 0.5 for name in rig.names}
        paths = save_masks(tmp_path, frame, masks)
        assert paths[0] == tmp_path / rig.names[0] / f"{frame:06d}.png"
        written[frame] = masks
    with pytest.raises(FileExistsError, match="overwrite"):
        save_masks(tmp_path, 5, written[5])
    save_masks(tmp_path, 5, written[5], overwrite=True)
    assert mask_frames(tmp_path, rig) == [0, 5, 10]
    got = dict(load_mask_sequence(tmp_path, rig))
    assert sorted(got) == [0, 5, 10]
    for frame, masks in written.items():
        for name in rig.names:
            assert np.array_equal(got[frame][name], masks[name])
    assert [i for i, _ in load_mask_sequence(tmp_path, rig, "5:")] == [5, 10]
    with pytest.raises(InputError, match="000007.png"):
        list(load_mask_sequence(tmp_path, rig, [7]))
    cv2.imwrite(str(tmp_path / rig.names[1] / "000010.png"), np.zeros((10, 10), np.uint8))
    with pytest.raises(InputError, match="mask is 10x10"):
        list(load_mask_sequence(tmp_path, rig, [10]))


def test_frame_selection():
    assert parse_frames("0:428:5") == slice(0, 428, 5)
    assert select_frames("0:1000:100", 426) == [0, 100, 200, 300, 400]  # STOP clipped
    assert select_frames("420:", 426) == list(range(420, 426))
    assert select_frames("::200", 426) == [0, 200, 400]
    assert select_frames("7", 426) == [7] and select_frames(None, 3) == [0, 1, 2]
    assert select_frames("-2:", 426) == [424, 425]
    for bad in ("a:b", "1:2:3:4", "::0"):
        with pytest.raises(InputError, match="--frames"):
            parse_frames(bad)
    with pytest.raises(InputError, match="picks none"):
        select_frames("500:", 426)
    assert parse_video_args(["cam1=a.avi", "cam2=b/"]) == {"cam1": "a.avi", "cam2": "b/"}
    with pytest.raises(InputError, match="CAMERA=PATH"):
        parse_video_args(["cam1"])


def write_video(path, frames):
    writer = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"MJPG"), 25, frames[0].shape[1::-1])
    for frame in frames:
        writer.write(frame)
    writer.release()


def test_multi_camera_frames(tmp_path):
    rig = tiny_rig()
    a, b = rig.names
    frames = [np.full((24, 32, 3), 10 * i, np.uint8) for i in range(12)]
    write_video(tmp_path / f"{a}.avi", frames)  # rig layout DIR/<camera>.avi
    (tmp_path / b).mkdir()
    for i, frame in enumerate(frames[:9]):  # DIR/<camera>/ images, natural order
        cv2.imwrite(str(tmp_path / b / f"f{i}.png"), frame)
    with MultiCameraFrames(tmp_path, rig, frames="0:100:4") as multi:
        assert multi.n_available == 9 and multi.frames == [0, 4, 8]  # the shortest source
        seen = [(i, {k: int(v.mean()) for k, v in images.items()}) for i, images in multi]
    assert [i for i, _ in seen] == [0, 4, 8]
    for i, means in seen:
        assert abs(means[a] - 10 * i) <= 3 and means[b] == 10 * i
    with MultiCameraFrames(tmp_path, rig) as multi:  # backward seeks read the right frames
        assert abs(int(multi.read(7)[a].mean()) - 70) <= 3
        assert abs(int(multi.read(2)[a].mean()) - 20) <= 3
    with pytest.raises(InputError, match="no video for camera"):
        open_sources({a: tmp_path / f"{a}.avi"}, rig)
    with pytest.raises(InputError, match="unknown camera"):
        open_sources({a: tmp_path / f"{a}.avi", b: tmp_path / b, "x": "y"}, rig)
    big = Path(tmp_path / "big")
    big.mkdir()
    cv2.imwrite(str(big / "0.png"), np.zeros((48, 64, 3), np.uint8))
    with pytest.raises(InputError, match="calibrated for 32x24"):
        MultiCameraFrames({a: tmp_path / f"{a}.avi", b: big}, rig)
    (tmp_path / "broken.avi").write_bytes(b"not a video")
    with pytest.raises(InputError, match="broken.avi"):
        MultiCameraFrames({a: tmp_path / "broken.avi", b: tmp_path / b}, rig)


# --- the Utrecht recording --------------------------------------------------------------------


@pytest.fixture(scope="module")
def utrecht():
    if not UTRECHT.is_dir():
        pytest.skip(f"Utrecht data not found at {UTRECHT} (optional; see shared/data)")
    rig = load_rig(UTRECHT, units="mm")
    seg = Segmenter("background", plates=layout_paths(UTRECHT, rig, stem="background"))
    with MultiCameraFrames(UTRECHT, rig, frames=[200]) as frames:
        (_, images), = list(frames)
    return rig, seg, images


def test_utrecht_frame_200_one_blob(utrecht):
    rig, seg, images = utrecht
    corners = np.array([[x, y, z] for x in (-300, 1000) for y in (-800, 900) for z in (-2300, 0)])
    tops = []
    for camera in rig:
        mask = seg.mask(images[camera.name], camera.name)
        n, labels, stats, _ = cv2.connectedComponentsWithStats(mask.astype(np.uint8),
                                                               connectivity=8)
        assert n - 1 == 1, f"{camera.name}: {n - 1} components"
        box = np.zeros_like(mask, np.uint8)
        cv2.fillConvexPoly(box, cv2.convexHull(camera.project(corners / 1000.0)
                                               .astype(np.int32)), 1)
        inside = mask[box.astype(bool)].sum() / mask.sum()
        assert inside >= 0.99, f"{camera.name}: {inside:.3f} of the mask near the person"
        x, y, w, h = stats[1, :4]
        u, v = camera.project(np.array([340.0, 40.0, -800.0]) / 1000.0)
        assert x <= u <= x + w and y <= v <= y + h, f"{camera.name}: ({u:.0f}, {v:.0f}) outside"
        tops.append(height_at_row(camera, y))
        foot_v = camera.project(np.array([340.0, 40.0, 0.0]) / 1000.0)[1]
        assert y + h >= foot_v - 10, f"{camera.name}: the blob does not reach the floor"
    tops = np.array(tops)
    assert np.all((tops > 1.3) & (tops < 2.2)), f"blob tops at {tops.round(2)} m"
    assert np.ptp(tops) <= 0.25, f"the cameras disagree on the blob's top: {tops.round(2)} m"


def height_at_row(camera, v):
    """Height (m above the floor, up = -z) of the point on the vertical line through the person
    location (340, 40) mm that projects (with distortion) to image row ``v``."""
    heights = np.linspace(0.0, 3.0, 3001)
    line = np.c_[np.full_like(heights, 0.34), np.full_like(heights, 0.04), -heights]
    return heights[np.argmin(np.abs(camera.project(line)[:, 1] - v))]
