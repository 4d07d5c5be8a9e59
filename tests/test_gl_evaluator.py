"""The GL silhouette evaluator against independent oracles: a numpy count of its own read-back
masks (exact), a CPU rasteriser of the same triangles (boundary pixels only), hidden parts,
resolution scaling, and resource release."""

import numpy as np
import pytest
from _cpu_raster import boundary, edge_distance, silhouette

from glpose.body import DEFAULT_LEVEL, PART_NAMES, BodyModel
from glpose.evaluator import (
    DEPTH_STEP,
    Evaluator,
    atlas_layout,
    blend_table,
    choose_raster,
    split_triangles,
    triangle_joints,
)
from glpose.skeleton import DOF_INDEX, JOINT_INDEX, neutral_seated_pose

pytestmark = pytest.mark.gl


@pytest.fixture(scope="module")
def model(rig):
    return BodyModel(up=rig.up)


def random_poses(n, seed, spread_deg=25.0, root_spread=0.05):
    """Poses around the neutral seated pose (radians/metres), in view of the studio rig."""
    rng = np.random.default_rng(seed)
    base = neutral_seated_pose().vector
    poses = np.repeat(base[None], n, axis=0)
    poses[:, 3:] += np.radians(rng.uniform(-spread_deg, spread_deg, (n, 17)))
    poses[:, :3] += rng.uniform(-root_spread, root_spread, (n, 3))
    return poses


RASTERS = ("draw", "compute")  # both rasterisers face every oracle; "auto" picks one
EDGE_PIXELS = 4  # per silhouette: pixel centres on an edge, where the two rasterisers may differ


@pytest.fixture(scope="module", params=RASTERS)
def raster(request):
    return request.param


@pytest.fixture(scope="module")
def evaluator(gl_session, rig, model, raster):
    with Evaluator(model, rig, ctx=gl_session, raster=raster) as ev:
        yield ev


def test_counts_equal_numpy_count_of_read_back_masks(gl_ctx, rig, model, raster):
    """Exactness: every covered pixel counted once, in every tile, chunked or not."""
    observed_pose = random_poses(1, seed=99)
    for P, max_tiles in ((1, None), (7, None), (23, 12)):  # 12 tiles: 3 particles per draw
        poses = random_poses(P, seed=P)
        with Evaluator(model, rig, raster=raster, ctx=gl_ctx, max_tiles=max_tiles) as ev:
            observed = ev.render_masks(observed_pose)[0]
            ev.set_observed(list(observed))
            assert np.array_equal(ev.observed_pixels, observed.sum(axis=(1, 2)))
            masks, model_px, overlap_px = ev.render_masks(poses, with_counts=True)
            assert masks.shape == (P, 4, 480, 640)
            assert np.array_equal(model_px, masks.sum(axis=(2, 3)))
            assert np.array_equal(overlap_px, (masks & observed[None]).sum(axis=(2, 3)))
            assert model_px.min() > 5000  # the body is in view of every camera
            fit_model, fit_overlap = ev.evaluate(poses)  # the depth-only fitting path
            assert np.array_equal(fit_model, model_px)
            assert np.array_equal(fit_overlap, overlap_px)
            assert fit_model.dtype == np.int64


def test_more_particles_than_one_uniform_block_holds(gl_ctx, rig, model, raster):
    """The chunk's joint transforms are a uniform block (at most ``_max_chunk`` particles):
    a larger batch is skinned and counted chunk by chunk, exactly."""
    with Evaluator(model, rig, raster=raster, ctx=gl_ctx, scale=0.25) as ev:
        P = ev._max_chunk + 7
        assert 1 < ev._max_chunk < P <= 2 * ev._max_chunk
        poses = random_poses(P, seed=61)
        masks, model_px, _ = ev.render_masks(poses, with_counts=True)
        assert np.array_equal(model_px, masks.sum(axis=(2, 3)))
        assert np.array_equal(ev.evaluate(poses)[0], model_px)
        assert np.array_equal(ev.evaluate(poses[-3:])[0],
                              ev.render_masks(poses[-3:]).sum(axis=(2, 3)))
        assert model_px.min() > 300


def test_count_boxes_are_tight_around_the_silhouettes(gl_ctx, rig, model, raster):
    """bounds.comp boxes each silhouette from the control cage (its convex hull holds the
    limit-surface skin): every covered pixel inside, and no more than a few pixels of slack
    beyond the silhouette's own bounding box (a loose box costs count.comp time)."""
    poses = random_poses(5, seed=7)
    with Evaluator(model, rig, raster=raster, ctx=gl_ctx) as ev:
        masks = ev.render_masks(poses)
        boxes = np.frombuffer(ev._boxes.read(size=5 * 4 * 16), np.int32).reshape(5, 4, 4)
    for p in range(5):
        for c, cam in enumerate(ev.cameras):
            rows, cols = np.nonzero(masks[p, c][::-1])  # GL rows: 0 = bottom
            x0, y0, x1, y1 = boxes[p, c]
            assert x0 <= cols.min() and cols.max() <= x1 and y0 <= rows.min() and rows.max() <= y1
            slack = max(cols.min() - x0, x1 - cols.max(), rows.min() - y0, y1 - rows.max())
            assert slack < 0.1 * max(cam.width, cam.height), (p, c, boxes[p, c])


def test_many_draws_reuse_depth_epochs_and_restart(gl_ctx, rig, model):
    poses = random_poses(3, seed=5)
    with Evaluator(model, rig, ctx=gl_ctx, raster="draw") as evaluator:  # the depth atlas's
        expected = evaluator.evaluate(poses)
        evaluator._epoch = int(1 / DEPTH_STEP) - 2  # two draws before the depth values run out
        for _ in range(4):
            got = evaluator.evaluate(poses)
            assert np.array_equal(got[0], expected[0]) and np.array_equal(got[1], expected[1])
        assert evaluator._epoch < 5  # the atlas was cleared and the epochs restarted


def test_counts_do_not_depend_on_earlier_larger_batches(gl_ctx, rig, model, raster):
    """Reproducibility: a larger batch grows the atlas, but a later small batch is drawn in
    its own layout, so its counts are the same as before (a seeded fit must not depend on
    what the evaluator evaluated earlier)."""
    poses = random_poses(10, seed=11)
    with Evaluator(model, rig, scale=0.5, ctx=gl_ctx, raster=raster) as ev:
        ev.set_observed(list(ev.render_masks(poses[:1])[0]))
        before = ev.evaluate(poses)
        small_atlas, small_chunk = (ev._atlas or (1, 1))[:2], ev._chunk
        ev.evaluate(random_poses(300, seed=12))  # more tiles than one row holds
        if raster == "draw":
            assert ev._atlas[0] * ev._atlas[1] > small_atlas[0] * small_atlas[1]
        else:  # the bitmask holds a larger chunk
            assert ev._chunk > small_chunk
        after = ev.evaluate(poses)
        ev.render_masks(random_poses(40, seed=13))  # masks left in more tiles than the next
        masks = ev.render_masks(poses)
        again = ev.evaluate(poses)
    assert np.array_equal(before[0], after[0]) and np.array_equal(before[1], after[1])
    assert np.array_equal(masks.sum(axis=(2, 3)), after[0])  # read back from the same layout
    assert np.array_equal(again[0], after[0]) and np.array_equal(again[1], after[1])


def stage_group(model, base, dofs, visible, n, seed, spread_deg=30):
    """Joint transforms of ``n`` particles of a stage: ``base`` (20,) with only ``dofs``
    varied (by up to ``spread_deg``), the parts outside ``visible`` hidden."""
    poses = np.repeat(np.asarray(base)[None], n, axis=0)
    idx = [DOF_INDEX[d] for d in dofs]
    poses[:, idx] += np.radians(np.random.default_rng(seed).uniform(-spread_deg, spread_deg,
                                                                    (n, len(idx))))
    return model.joint_transforms(poses, visible)


def record_fixed_draws(ev):
    """Record the slots of every fixed-part draw of ``ev`` in the returned list."""
    name = "_raster_fixed" if ev.raster == "compute" else "_draw_fixed"
    slots, draw = [], getattr(ev, name)

    def recording(jobs):
        slots.extend(slot for _, slot, _ in jobs)
        return draw(jobs)

    setattr(ev, name, recording)
    return slots


def test_fixed_parts_drawn_once_count_what_drawing_everything_counts(gl_ctx, rig, model, raster):
    """Drawing only what moves: a batch of sub-chain swarms (head, left upper arm with the
    forearm hidden, right lower arm with all visible), a single-particle group and an empty
    one. Oracle: the numpy count of the read-back masks of the same poses, every triangle
    drawn in its own tile (``render_masks`` never uses the fixed-part atlas). The GL draw
    rasterises the fixed parts in another tile, so a pixel whose centre is within float
    rounding of a fixed edge may flip: at most 2 per silhouette; the compute rasteriser works
    in each camera's own pixels, so its union is exact. Chunked (2 particles per chunk) and
    not."""
    base = random_poses(1, seed=41)[0]
    groups = [stage_group(model, base, ("alpha1", "gamma1"), ("torso", "head"), 6, 1),
              stage_group(model, base, ("alpha2", "gamma2", "alpha3", "gamma3"),
                          ("torso", "left_upper_arm"), 7, 2),
              stage_group(model, base, ("beta6", "alpha7"), PART_NAMES, 5, 3),
              stage_group(model, base, ("beta6",), PART_NAMES, 1, 4),
              np.zeros((0, 12, 4, 4))]
    T, sizes = np.concatenate(groups), [len(g) for g in groups]
    for max_tiles in (None, 8):
        with Evaluator(model, rig, raster=raster, ctx=gl_ctx, scale=0.5,
                       max_tiles=max_tiles) as ev:
            ev.set_observed(list(ev.render_masks(random_poses(1, seed=42))[0]))
            observed = ev.observed_masks
            masks = ev._run(T, write_mask=True)[1]
            drawn = record_fixed_draws(ev)
            flips = 0 if raster == "compute" else 2
            for _ in range(2):  # the second time every slot holds its fixed parts already
                model_px, overlap_px = ev.evaluate_transforms(T, groups=sizes)
                assert np.abs(model_px - masks.sum(axis=(2, 3))).max() <= flips
                assert np.abs(overlap_px - (masks & observed).sum(axis=(2, 3))).max() <= flips
                assert model_px.min() > 500
            assert drawn == [0, 1, 2]  # one slot per group of two or more, drawn once
            drawn_all = Evaluator(model, rig, raster=raster, ctx=gl_ctx, scale=0.5,
                                  max_tiles=max_tiles, draw_fixed_once=False)
            with drawn_all:
                drawn_all.set_observed(list(observed))
                every = drawn_all.evaluate_transforms(T, groups=sizes)
            assert np.array_equal(every[0], masks.sum(axis=(2, 3)))  # the same layout
            assert np.abs(every[1] - overlap_px).max() <= flips


def test_fixed_parts_are_drawn_again_when_they_move(gl_ctx, rig, model, raster):
    """A slot's fixed tiles are reused only for bit-identical fixed transforms: the next
    stage (the torso moved, the same arm DOF varied) is counted against the new torso, and
    a pose's counts do not depend on what the evaluator counted before."""
    arm = ("alpha3", "gamma3")
    first = stage_group(model, random_poses(1, seed=43)[0], arm, PART_NAMES, 6, 5)
    moved = random_poses(1, seed=43)[0]
    moved[:3] += [0.05, 0.0, 0.0]
    moved[DOF_INDEX["beta0"]] += np.radians(20)
    second = stage_group(model, moved, arm, PART_NAMES, 6, 5)
    root = JOINT_INDEX["root"]
    assert np.abs(first[0, root] - second[0, root]).max() > 0.01  # the torso moved
    with Evaluator(model, rig, raster=raster, ctx=gl_ctx, scale=0.5) as ev:
        fresh = ev.evaluate_transforms(second)[0]
        expected = ev._run(second, write_mask=True)[1].sum(axis=(2, 3))
        drawn = record_fixed_draws(ev)
        ev.evaluate_transforms(first)
        again = ev.evaluate_transforms(second)[0]
        assert drawn == [0, 0]  # the first stage's torso, then the second's again
    assert np.array_equal(again, fresh)
    assert np.abs(again - expected).max() <= (0 if raster == "compute" else 2)


def test_split_triangles_moving_fixed_and_degenerate(model):
    """Every triangle is exactly one of moving, fixed and degenerate; moving ones touch a
    joint that differs between the poses; degenerate ones follow hidden joints only."""
    joints, weights = blend_table(model.blend_weights(DEFAULT_LEVEL))
    triangles = model.triangles_at(DEFAULT_LEVEL)
    tri_joints = triangle_joints(joints, weights, triangles, model.n_joints)
    assert tri_joints.any(axis=1).all()
    base = random_poses(1, seed=44)[0]
    left_arm = [JOINT_INDEX[j] for j in ("l_shoulder", "l_elbow", "l_wrist")]
    T = stage_group(model, base, ("alpha3", "gamma3"), ("torso", "left_upper_arm"), 5, 6)
    moving, fixed, degenerate = split_triangles(T, tri_joints)
    assert np.array_equal(moving.astype(int) + fixed + degenerate, np.ones(len(triangles)))
    assert moving.any() and fixed.any() and degenerate.any()
    assert tri_joints[moving][:, left_arm].any(axis=1).all()
    assert not tri_joints[fixed][:, left_arm].any()
    shown = [JOINT_INDEX[j] for j in ("root", "clavicle_left", "clavicle_right", "l_shoulder")]
    assert not tri_joints[degenerate][:, shown].any()
    # all visible and one pose: nothing moves, nothing is degenerate
    moving, fixed, degenerate = split_triangles(model.joint_transforms(base[None]), tri_joints)
    assert fixed.all() and not moving.any() and not degenerate.any()


def assert_matches_cpu(ev, model, poses, visible=None, min_pixels=1):
    """Tolerance: GL and the CPU rasteriser may only disagree on silhouette-boundary pixels
    whose centres lie within 0.05 px of a CPU-projected triangle edge (GL's top-left rule,
    llvmpipe's 1/256 px vertex snapping and float rounding decide those), at most 0.1 % of the
    silhouette. That bounds the GPU projection's error against Camera.project_pinhole well
    below the required 0.5 px: an error e would leave differing centres up to e from an edge."""
    tri = model.triangles_at(ev.level)
    masks = ev.render_masks(poses, visible)
    verts = model.vertices(poses, ev.level, visible)
    worst = 0.0
    for p in range(len(poses)):
        for c, cam in enumerate(ev.cameras):
            gl = masks[p, c, : cam.height, : cam.width]
            cpu = silhouette(cam, verts[p], tri)
            assert cpu.sum() >= min_pixels
            diff = np.argwhere(gl != cpu)
            assert len(diff) <= 0.001 * cpu.sum() + 2
            assert np.all(boundary(cpu)[gl != cpu])
            if len(diff):
                d = edge_distance(cam.project_pinhole(verts[p]), tri, diff[:, ::-1])
                worst = max(worst, d.max())
    assert worst <= 0.05
    return masks


def test_agrees_with_cpu_rasteriser_and_cpu_projection(gl_ctx, evaluator, model):
    assert_matches_cpu(evaluator, model, random_poses(3, seed=11), min_pixels=5000)


def test_partly_outside_the_image_stays_in_its_tile(gl_ctx, evaluator, model):
    """Clip distances: a body crossing the image border spills nothing into the neighbour
    tiles (particles 0 and 2 are in view, particle 1 is pushed sideways out of the frame)."""
    poses = random_poses(3, seed=3, spread_deg=10)
    poses[1, 0] += 0.9  # 0.9 m along world x: out of the centre camera's frame, partly
    masks = assert_matches_cpu(evaluator, model, poses)
    centre = [c.name for c in evaluator.cameras].index("centre")
    assert masks[1, centre, :, -1].any()  # it really crosses the border


def test_back_face_culling_changes_no_count(gl_ctx, rig, model, raster):
    """The GL draw of every face counts what the front faces alone count (the compute
    rasteriser culls always: it is held to that draw up to pixels on an edge)."""
    poses = random_poses(6, seed=21, spread_deg=40)
    with Evaluator(model, rig, ctx=gl_ctx, cull=False) as ev:
        assert ev.raster == "draw"
        both = ev.evaluate(poses)[0]
    with Evaluator(model, rig, raster=raster, ctx=gl_ctx, cull=True) as ev:
        front = ev.evaluate(poses)[0]
    assert np.abs(both - front).max() <= (0 if raster == "draw" else EDGE_PIXELS)


def test_hidden_parts_contribute_no_pixels(gl_ctx, evaluator, model):
    """A hidden part's DOF change nothing. Compared tile by tile (particle i against the
    base pose drawn as particle i): the same silhouette drawn in another tile of the atlas may
    differ by a pixel whose centre lies on an edge (float rounding of the tile offset)."""
    visible = ["torso", "head", "left_upper_arm", "right_upper_arm", "right_lower_arm"]
    base = np.repeat(random_poses(1, seed=8), 5, axis=0)
    poses = base.copy()
    poses[:, DOF_INDEX["alpha4"]] = np.radians([0, 30, 60, 90, 140])  # the hidden elbow
    model_px, _ = evaluator.evaluate(poses, visible)
    assert np.array_equal(model_px, evaluator.evaluate(base, visible)[0])
    assert np.abs(model_px - model_px[0]).max() <= 2
    full_px, _ = evaluator.evaluate(poses)
    assert np.abs(full_px - full_px[0]).max() > 100  # ... while it moves the full model
    assert np.all(model_px < full_px)
    # the hidden-arm silhouette is the CPU rasterisation of the collapsed mesh
    assert_matches_cpu(evaluator, model, poses[:1], visible, min_pixels=5000)
    # torso and head alone: no shoulder or elbow DOF matters (the clavicles are torso joints)
    arms = [DOF_INDEX[n] for n in ("alpha3", "beta3", "gamma3", "alpha4", "alpha6", "beta6",
                                   "gamma6", "alpha7")]
    torso_base = np.repeat(random_poses(1, seed=9), 4, axis=0)
    torso = torso_base.copy()
    torso[:, arms] += np.radians(np.random.default_rng(0).uniform(-40, 40, (4, len(arms))))
    torso_px, _ = evaluator.evaluate(torso, ["torso", "head"])
    assert np.array_equal(torso_px, evaluator.evaluate(torso_base, ["torso", "head"])[0])
    assert np.all(torso_px < evaluator.evaluate(torso)[0])


@pytest.mark.parametrize("scale,tolerance", [(0.5, 0.02), (0.25, 0.05)])
def test_counts_scale_with_resolution(gl_ctx, rig, model, evaluator, scale, tolerance, raster):
    """At scale s the silhouette has s^2 as many pixels up to sampling along its boundary:
    for these ~18,000-pixel silhouettes that is within 2 % at 1/2 and 5 % at 1/4."""
    poses = random_poses(4, seed=31)
    full_masks = evaluator.render_masks(poses[:1])[0]
    full, _ = evaluator.evaluate(poses)
    with Evaluator(model, rig, raster=raster, ctx=gl_ctx, scale=scale) as ev:
        assert ev.tile_size == (round(640 * scale), round(480 * scale))
        small, _ = ev.evaluate(poses)
        np.testing.assert_allclose(small / (full * scale**2), 1.0, atol=tolerance)
        T = ev.set_observed(list(full_masks))  # full-size masks, area-downsampled
        np.testing.assert_allclose(T / (full[0] * scale**2), 1.0, atol=tolerance)
        m, o = ev.evaluate(poses[:1])
        assert np.all(o / np.maximum(m, T) > 1 - 2 * tolerance)  # the same silhouette
        assert_matches_cpu(ev, model, poses[1:2])


def test_the_two_rasterisers_agree_but_on_edge_pixels(gl_ctx, rig, model):
    """The compute rasteriser against the GL draw, two independent rasters of the same
    triangles: wide poses, full and half scale, a body partly out of frame. They may differ
    only where a pixel centre lies on an edge (GL's fill rule and 1/256 px vertex snapping
    against a float test), so every differing pixel lies on both silhouettes' boundary band."""
    poses = random_poses(12, seed=71, spread_deg=45)
    poses[3, 0] += 0.9  # partly out of the centre camera's frame
    for scale in (1.0, 0.5):
        with (Evaluator(model, rig, ctx=gl_ctx, scale=scale, raster="draw") as gl,
              Evaluator(model, rig, ctx=gl_ctx, scale=scale, raster="compute") as compute):
            assert (gl.raster, compute.raster) == ("draw", "compute")
            drawn, mine = gl.render_masks(poses), compute.render_masks(poses)
            differ = drawn ^ mine
            assert differ.sum(axis=(2, 3)).max() <= EDGE_PIXELS
            assert drawn.sum() > 12 * 4 * 3000 * scale**2
            for p, c in zip(*np.nonzero(differ.any(axis=(2, 3)))):
                band = boundary(drawn[p, c]) | boundary(mine[p, c])
                assert band[differ[p, c]].all()
            assert np.array_equal(compute.evaluate(poses)[0], mine.sum(axis=(2, 3)))


def test_choose_raster(gl_ctx, rig, model, monkeypatch):
    """auto: compute on Mesa's software rasterisers, the GL draw on anything else; the
    environment variable stands in for the argument; a bad name is refused."""
    assert choose_raster("auto", {"GL_RENDERER": "llvmpipe (LLVM 15.0.6, 256 bits)"}) == "compute"
    assert choose_raster("auto", {"GL_RENDERER": "softpipe"}) == "compute"
    assert choose_raster("auto", {"GL_RENDERER": "NVIDIA H100 80GB HBM3/PCIe/SSE2"}) == "draw"
    assert choose_raster("draw", {"GL_RENDERER": "llvmpipe"}) == "draw"
    monkeypatch.setenv("GLPOSE_RASTER", "draw")
    with Evaluator(model, rig, ctx=gl_ctx, scale=0.25) as ev:
        assert ev.raster == "draw"
    monkeypatch.setenv("GLPOSE_RASTER", "fast")
    with pytest.raises(ValueError, match=r"one of auto, draw, compute.*GLPOSE_RASTER"):
        Evaluator(model, rig, ctx=gl_ctx, scale=0.25)
    monkeypatch.delenv("GLPOSE_RASTER")
    with pytest.raises(ValueError, match="always culls back faces"):
        Evaluator(model, rig, ctx=gl_ctx, raster="compute", cull=False)
    # bitmasks larger than a storage block: auto draws with GL, compute is refused
    monkeypatch.setattr("glpose.evaluator.storage_block_size", lambda info: 4096)
    with Evaluator(model, rig, ctx=gl_ctx, scale=0.25) as ev:
        assert ev.raster == "draw"
    with pytest.raises(ValueError, match="exceed this GL's storage block limit of 4096 bytes"):
        Evaluator(model, rig, ctx=gl_ctx, scale=0.25, raster="compute")


def test_blend_table_and_atlas_layout(model):
    joints, weights = blend_table(model.blend_weights(DEFAULT_LEVEL))
    u = model.blend_weights(DEFAULT_LEVEL)
    dense = np.zeros_like(u)
    np.add.at(dense, (np.arange(len(u))[:, None].repeat(joints.shape[1], 1), joints), weights)
    np.testing.assert_allclose(dense, u, atol=1e-6)
    assert atlas_layout(40, (640, 480), 16384, 2**40) == (25, 2)
    per_row, rows = atlas_layout(640, (640, 480), 16384, 256 * 2**20)
    assert per_row * rows * 640 * 480 * 4 <= 256 * 2**20 + 25 * 640 * 480 * 4
    with pytest.raises(ValueError, match="exceeds the GL limit"):
        atlas_layout(1, (20000, 10), 16384)


def test_input_errors(gl_ctx, evaluator):
    with pytest.raises(ValueError, match=r"takes poses of 20 DOF, got shape \(3, 19\)"):
        evaluator.evaluate(np.zeros((3, 19)))
    with pytest.raises(ValueError, match=r"takes poses of 20 DOF.*\(a pose of the seated body\)"):
        evaluator.evaluate(np.zeros((3, 28)))
    with pytest.raises(ValueError, match="finite"):
        evaluator.evaluate(np.full(20, np.nan))
    with pytest.raises(ValueError, match="missing \\['top'\\]"):
        evaluator.set_observed({n: np.zeros((480, 640)) for n in ("left", "centre", "right")})
    with pytest.raises(ValueError, match="aspect"):
        evaluator.set_observed([np.zeros((480, 480))] * 4)
    with pytest.raises(ValueError, match="expected 4 observed masks"):
        evaluator.set_observed([np.zeros((480, 640))] * 3)
    m, o = evaluator.evaluate(np.zeros((0, 20)))
    assert m.shape == o.shape == (0, 4)


def test_release_frees_gl_objects_and_the_context_stays_usable(gl_ctx, rig, model, raster):
    poses = random_poses(2, seed=1)
    ev = Evaluator(model, rig, raster=raster, ctx=gl_ctx)
    expected = ev.evaluate(poses)
    ev.render_masks(poses)
    objects = list(ev._objects)
    assert len(objects) >= 10
    ev.release()
    ev.release()  # twice is harmless
    assert all(type(o.mglo).__name__ == "InvalidObject" for o in objects)
    assert gl_ctx.error == "GL_NO_ERROR"
    with pytest.raises(RuntimeError, match="released"):
        ev.evaluate(poses)
    for _ in range(3):  # the context is reusable, and nothing lingers between evaluators
        with Evaluator(model, rig, raster=raster, ctx=gl_ctx) as again:
            got = again.evaluate(poses)
        assert np.array_equal(got[0], expected[0])
    # an evaluator that makes its own context releases it
    with Evaluator(model, rig, level=1, raster=raster) as own:
        own.evaluate(poses)
        own_ctx = own.ctx
    assert own.ctx is None and type(own_ctx.mglo).__name__ == "InvalidObject"


def test_cameras_of_different_sizes_and_a_body_at_the_near_plane(gl_ctx, rig, model, raster):
    """Tiles take the largest camera; a smaller camera fills the corner of its tile. A body
    reaching behind a camera is clipped at the near plane, and its box covers the image.
    (Culling assumes no camera inside the body: from inside, every face is a back face.)"""
    from glpose.calibration import Rig

    left = rig["left"]
    small = Rig([left, rig["centre"].resized((320, 240))])
    poses = random_poses(3, seed=51)
    centre = -left.R.T @ left.t  # most of the body behind the left camera, beside it
    poses[2, :3] = centre + 0.1 * left.R[2] + 0.3 * left.R[0] + np.array([0.0, 0.0, -0.3])
    depth = left.world_to_camera(model.vertices(poses[2], DEFAULT_LEVEL)[0])[:, 2]
    assert (depth < 0.05).mean() > 0.5  # nearer than the near plane
    with Evaluator(model, small, ctx=gl_ctx, raster=raster) as ev:
        assert ev.tile_size == (640, 480)
        masks, m, o = ev.render_masks(poses, with_counts=True)
        assert np.array_equal(m, masks.sum(axis=(2, 3)))
        assert not masks[:, 1, 240:].any() and not masks[:, 1, :, 320:].any()
        assert m[2, 0] > 0
        assert_matches_cpu(ev, model, poses[:2])
        ev.set_observed([np.ones((480, 640), bool), np.ones((480, 640), bool)])
        assert np.array_equal(ev.observed_pixels, [640 * 480, 320 * 240])
        assert np.array_equal(ev.evaluate(poses)[1], m)
    with Evaluator(model, small, ctx=gl_ctx, cull=False) as ev:  # the GL draw, every face
        assert np.abs(ev.evaluate(poses)[0] - m).max() <= (0 if raster == "draw" else EDGE_PIXELS)
