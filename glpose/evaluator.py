"""The GL silhouette evaluator: many poses x all cameras -> exact pixel counts (paper eq. 9).

Per batch of P poses the CPU computes the (P, J, 4, 4) joint transforms (J = 12, or 18 for the
seated body with legs) and uploads them
(the only per-batch upload besides a few bytes of counter resets); the rest stays on the GPU.
The joint transforms and the cameras are uniform blocks, not storage buffers: every vertex
reads them at indices that vary, and llvmpipe reads dynamically indexed storage buffers
several times slower (measured back to back: stage batches 1.9-2.4x faster at P = 10, scale
1/2, than with storage buffers).
A chunk is then at most ``GL_MAX_UNIFORM_BLOCK_SIZE / 768`` particles (85 with 64 KiB).

1. **Skinning, once per particle** (``shaders/skin.comp``): a compute shader evaluates the
   skinned subdivision surface ``p_k = sum_j T_j u_kj`` (:mod:`glpose.body`) from a fixed sparse
   blend table (at most ``BLEND_SLOTS`` joints per vertex) into a (P * K) vec4 buffer;
   ``bounds.comp`` bounds every (particle, camera) silhouette in pixels from the posed cage.
2. **A few instanced draws per chunk** (``silhouette.vert``): instance = (particle, camera);
   each instance is projected with its camera's ``P @ V`` into its own tile of an atlas
   framebuffer (tiles of the largest camera size, several rows), clip distances keeping it in
   its tile. The chunk is split into at most ``DRAWS_PER_CHUNK`` draws with a ``glFlush``
   after each: llvmpipe bins triangles on the calling thread and rasterises a flushed scene on
   its worker threads, so the split overlaps the two (about 15 % faster at P = 10 on two
   cores than one draw per chunk).
   The atlas is depth-only: every fragment has the same depth ``d``, the test is LESS with
   ``early_fragment_tests``, so a covered pixel holds ``d`` and any other an older, larger
   depth. Draw ``e`` uses ``d = 1 - e 2^-16``, so the atlas is cleared once per 65,535 draws.
3. **Exact reduction** (``count.comp``): a compute pass counts, inside each instance's box,
   the pixels at depth ``d`` (each pixel once, however many triangles covered it) and those
   of them inside the observed silhouette. Only the (P, C, 2) counters are read back.

**The compute rasteriser** (``raster="compute"``; ``"auto"``, the default, picks it on Mesa's
software rasterisers): steps 2 and 3 without GL's draw pipeline. ``raster.comp`` runs one
invocation per (triangle, instance), projects, clips at the near plane, culls back faces and
ORs every pixel whose centre the triangle covers into a coverage bitmask (one bit per pixel,
a tile per instance); ``count_bits.comp`` counts each row's words inside the instance's box
with ``bitCount``, against bitmasks of the observed and ignored pixels, and clears them for the
next chunk. On llvmpipe the draw sets up and bins every triangle of every view on the calling
thread; the compute pass spreads them over all of its threads, 8 to a SIMD row (measured on
two cores: a batch of 10 whole bodies 2.1x faster at scale 1, 2.4x at 1/2). The two rasters
differ only at pixel centres on an edge (GL's fill rule, its 1/256 px vertex snapping). The
compute raster works in each camera's own pixels, so a pose's counts depend on the pose alone
(the draw's also on its tile), and a fixed part's bits are the same in any slot. The GL draw
stays the path for GPUs, whose rasteriser is hardware.

Why not count in the fragment shader (``atomicAdd`` per surviving fragment)? It is exact too,
but on llvmpipe the per-fragment atomics (and the varyings they need) cost more than the whole
depth-only draw; the compute pass touches each box pixel once with no atomics per pixel.

Back faces are culled: the subdivision surface is closed and consistently oriented
(``BodyModel.topology``), so its front faces alone cover its silhouette (tested against
``cull=False``). :meth:`Evaluator.render_masks` adds an R8 colour attachment written by the
fragment shader, for tests and dumps. Lens distortion is not modelled: cameras are used
:meth:`~glpose.camera.Camera.undistorted`, so masks must come from undistorted images.
"""

import logging
import math
import os
import time

import cv2
import moderngl
import numpy as np

from .body import DEFAULT_LEVEL
from .camera import DEFAULT_Z_FAR, DEFAULT_Z_NEAR
from .glcontext import activate, create_context, flush
from .overlap import prepare_mask
from .shaders import load_program, release_programs

log = logging.getLogger(__name__)

ATLAS_MEMORY_LIMIT = 256 * 2**20  # bytes of depth buffer per atlas (4 B/pixel): caps tiles/draw
DEPTH_STEP = 2.0**-16  # depth decrement per draw, far above the 2^-24 step of a D24 buffer
GROUP = 64  # local_size_x of skin.comp and count.comp
DRAWS_PER_CHUNK = 16  # instanced draws per chunk, each flushed: binning overlaps rasterising
FIXED_SLOTS = 8  # groups per batch whose fixed parts are drawn once (fixed-part atlas tiles / C)
FIXED_MEMORY_LIMIT = 64 * 2**20  # bytes of the fixed-part atlas's depth buffer
IGNORED_TEXEL = 128  # observed-texture value of an ignored pixel (set_ignored; count.comp)
FIXED_DEPTH = 0.5  # depth of every fixed-part fragment (the fixed atlas is cleared to 1)
COARSE_MIN_ROWS = 120  # the coarse fidelity halves the scale only while every image keeps these
# The coarse fidelity's level-0 skin lies this share of the way from its limit points (which
# span a polyhedron inside the limit surface) to the control cage (outside it): its
# silhouettes then cover what level 1's cover. Measured on 6 random poses, studio rig, 1/4
# scale, against level-3 silhouettes: area ratio 0.949 at the limit points, 0.992 at 0.3,
# 1.007 at 0.4; IoU 0.947, 0.975 and 0.974 (level 1: 0.980, 0.980).
COARSE_CAGE_SHARE = 0.3
# How silhouettes are rasterised (Evaluator(raster=...), $GLPOSE_RASTER): "draw", GL's own
# pipeline (instanced draws into a depth atlas, count.comp); "compute", raster.comp's coverage
# bitmasks counted by count_bits.comp; "auto", compute on Mesa's software rasterisers (llvmpipe,
# softpipe), where setting up and binning each triangle on the calling thread is most of a
# draw, and draw elsewhere (a GPU's rasteriser is hardware). ARCHITECTURE.md, "The compute
# rasteriser".
RASTERS = ("auto", "draw", "compute")
RASTER_ENV = "GLPOSE_RASTER"
SOFTWARE_RENDERERS = ("llvmpipe", "softpipe")
_GL_CLIP_DISTANCE0 = 0x3000
_N_CLIP = 5  # clip distances written by silhouette.vert


def blend_table(u):
    """The sparse form of the blend vectors that ``skin.comp`` reads.

    Parameters
    ----------
    u : (K, J, 4) float
        ``BodyModel.blend_weights(level)``; joint ``j`` takes part in vertex ``k`` when
        ``u[k, j, 3] != 0``.

    Returns
    -------
    joints : (K, M) int32
        The joints of each vertex, padded with joint 0.
    weights : (K, M, 4) float32
        The matching ``u[k, j]``, padded with zeros (which add nothing). ``M`` is the largest
        number of joints of any vertex.
    """
    u = np.asarray(u, dtype=np.float64)
    if u.ndim != 3 or u.shape[2] != 4:
        raise ValueError(f"blend weights must have shape (K, J, 4), found {u.shape}")
    used = u[:, :, 3] != 0
    M = max(int(used.sum(axis=1).max()), 1)
    joints = np.zeros((len(u), M), dtype=np.int32)
    weights = np.zeros((len(u), M, 4), dtype=np.float32)
    for k, row in enumerate(used):
        js = np.flatnonzero(row)
        joints[k, : len(js)] = js
        weights[k, : len(js)] = u[k, js]
    return joints, weights


def triangle_joints(joints, weights, triangles, n_joints):
    """Which joints each triangle's vertices follow.

    Parameters
    ----------
    joints, weights
        :func:`blend_table` of the drawn level.
    triangles : (T, 3) int
        Vertex indices of the drawn triangles.

    Returns
    -------
    (T, n_joints) bool
        ``out[t, j]``: joint ``j`` has a share in some vertex of triangle ``t``, so the
        triangle moves when joint ``j``'s transform changes (and only then).
    """
    used = np.zeros((len(joints), n_joints), dtype=bool)
    nonzero = weights[..., 3] != 0
    rows = np.repeat(np.arange(len(joints)), joints.shape[1]).reshape(joints.shape)
    used[rows[nonzero], joints[nonzero]] = True
    return used[np.asarray(triangles)].any(axis=1)


def outline_pixels(mask, ignored=None):
    """Pixels of a (h, w) bool mask with one of their 8 neighbours outside it; the image's
    edge is not an outline (a silhouette cut by it is cut for the model too: OpenCV's
    erosion treats what lies beyond the border as inside), nor is the edge of the
    ``ignored`` pixels (:meth:`Evaluator.set_ignored`): only a neighbour outside both counts."""
    inside = np.asarray(mask, bool)
    if ignored is None:
        outside = ~inside
    else:
        ignored = np.asarray(ignored, bool)
        inside, outside = inside & ~ignored, ~inside & ~ignored
    near = cv2.dilate(outside.astype(np.uint8), np.ones((3, 3), np.uint8)) > 0
    return int(np.count_nonzero(inside & near))


def split_triangles(transforms, tri_joints):
    """The triangles of a group of poses that move, that stay and that cover nothing.

    Parameters
    ----------
    transforms : (P, J, 4, 4) float
        World joint transforms of the group's poses, hidden parts collapsed
        (:func:`glpose.body.apply_visibility`).
    tri_joints : (T, J) bool
        :func:`triangle_joints`.

    Returns
    -------
    moving, fixed : (T,) bool
        ``fixed``: every joint of the triangle has the same transform in every pose of the
        group, so the triangle covers the same pixels in all of them. ``moving``: the others,
        less the degenerate ones.
    degenerate : (T,) bool
        Every joint of the triangle is collapsed (hidden) onto one and the same point in every
        pose: all three vertices lie there and the triangle covers no pixel centre. Neither
        moving nor fixed; drawing it would add nothing.
    """
    T = np.asarray(transforms)
    same = np.all(T == T[:1], axis=(0, 2, 3))
    collapsed = list(np.flatnonzero(np.all(T[:, :, :3, :3] == 0, axis=(0, 2, 3))))
    degenerate = np.zeros(len(tri_joints), dtype=bool)
    while collapsed:  # classes of collapsed joints sitting on one point in every pose
        anchor = T[:, collapsed[0], :3, 3]
        members = [j for j in collapsed if np.array_equal(T[:, j, :3, 3], anchor)]
        collapsed = [j for j in collapsed if j not in members]
        outside = np.ones(tri_joints.shape[1], dtype=bool)
        outside[members] = False
        degenerate |= ~(tri_joints & outside).any(axis=1)
    moving = ~degenerate & (tri_joints & ~same).any(axis=1)
    return moving, ~degenerate & ~moving, degenerate


def atlas_layout(n_tiles, tile_size, max_size, memory_limit=ATLAS_MEMORY_LIMIT, bytes_per_px=4):
    """How many tiles an atlas holds and how they are arranged.

    Parameters
    ----------
    n_tiles : int
        Tiles wanted (instances of one draw).
    tile_size : (2,) int
        (width, height) of a tile, pixels.
    max_size : int
        Largest framebuffer side the driver allows, pixels (GL_MAX_TEXTURE_SIZE etc.).
    memory_limit : int
        Bytes the atlas may take at ``bytes_per_px``.

    Returns
    -------
    tiles_per_row, rows : int
        ``tiles_per_row * rows`` tiles (at least 1), no more than ``n_tiles`` rounded up to a
        full row, within ``max_size`` and ``memory_limit``.
    """
    tw, th = int(tile_size[0]), int(tile_size[1])
    if tw > max_size or th > max_size:
        raise ValueError(f"a {tw}x{th} camera image exceeds the GL limit of {max_size} pixels")
    by_memory = max(memory_limit // (tw * th * bytes_per_px), 1)
    capacity = max(min(n_tiles, by_memory, (max_size // tw) * (max_size // th)), 1)
    per_row = min(capacity, max_size // tw)
    return per_row, math.ceil(capacity / per_row)


class Evaluator:
    """Silhouette pixel counts of many poses in every camera of a rig, on the GPU.

    Parameters
    ----------
    model : glpose.body.BodyModel
    rig : glpose.calibration.Rig or sequence of glpose.camera.Camera
        Used undistorted and :meth:`~glpose.camera.Camera.scaled` by ``scale``.
    level : int
        Subdivision level drawn (default :data:`glpose.body.DEFAULT_LEVEL`).
    scale : float
        Resolution scale, e.g. 1, 0.5 or 0.25 of the camera images.
    ctx : moderngl.Context, optional
        Default: a context from :func:`glpose.glcontext.create_context`, owned (and released)
        by the evaluator.
    max_tiles : int, optional
        Most (particle, camera) instances per draw; default as many as ``memory_limit`` bytes
        of depth buffer and the GL size limit allow.
    memory_limit : int
        Bytes of atlas depth buffer (4 per pixel; +1 per pixel in :meth:`render_masks`).
    cull : bool
        Cull back faces (exact for the closed body surface; about half the fragments).
    draw_fixed_once : bool
        Draw the parts that do not move within a group of poses once per group, not once per
        pose (see "Drawing only what moves" below); False draws every triangle of every pose.
    cage_share : float
        Draw each skin vertex this share of the way from where the model puts it (the limit
        surface, for a model with ``limit``) to its place on the subdivided control mesh
        (0: where the model puts it). :meth:`coarser` uses :data:`COARSE_CAGE_SHARE` at
        level 0.
    raster : {"auto", "draw", "compute"}, optional
        How silhouettes are rasterised (:data:`RASTERS`): GL's draw into a depth atlas, or the
        compute rasteriser's bitmasks; ``"auto"`` picks compute on Mesa's software
        rasterisers (:func:`choose_raster`). Default: ``$GLPOSE_RASTER``, else ``"auto"``.
        ``cull=False`` always draws.

    Attributes
    ----------
    raster : str
        The rasteriser in use, ``"draw"`` or ``"compute"``.
    cameras : list of Camera
        The scaled, undistorted cameras rendered, in rig order (C).
    tile_size : (2,) int
        (width, height) of the largest camera image, pixels.
    n_triangles : int
        Triangles per view (per particle and camera).
    observed_pixels : (C,) int64
        Observed silhouette pixels T_c at the evaluated resolution (:meth:`set_observed`).
    observed_masks : (C, h, w) bool or None
        The observed silhouettes as counted (OpenCV rows, ``(w, h)`` = :attr:`tile_size`),
        ignored pixels left out.
    ignore_masks : (C, h, w) bool or None
        The pixels neither count judges (:meth:`set_ignored`), as :attr:`observed_masks`.
    profile : bool
        When True, :meth:`evaluate` waits for the GPU after each stage and stores seconds per
        stage in :attr:`last_timings`: ``kinematics`` (CPU), ``upload_skin``, ``draw``,
        ``count`` and ``readback``.

    Notes
    -----
    **Drawing only what moves.** In a hierarchical stage most of the body is the same in every
    particle: the parts fitted before are fixed, those not yet fitted hidden. For a group of
    poses (:meth:`evaluate_transforms` ``groups``; by default the whole batch) the triangles
    split three ways (:func:`split_triangles`): *degenerate* ones, whose joints are all
    collapsed onto one point, are never drawn; *fixed* ones, all of whose joints have the same
    transform in every pose of the group, are drawn once per camera into a tile of a second,
    fixed-part atlas (depth :data:`FIXED_DEPTH`); only the *moving* ones are drawn per pose.
    ``count.comp`` counts a pixel of a pose as covered when this draw covered it **or** the
    group's fixed tile did: the union of two rasters of disjoint triangle sets is the raster
    of all of them, so each pixel is still counted once. A group's fixed tiles are kept while
    the next batch's group in the same place has bit-identical fixed transforms (a swarm's
    stage): then the fixed parts are not drawn again at all. The fixed tile of a group is its
    place among the batch's groups, never a cache slot chosen by history, so a pose's counts
    stay a function of its batch. The fixed parts are drawn in another tile than the pose's
    own, which moves float rounding: a pixel whose centre lies within about 1e-4 px of a
    fixed edge can flip (a few pixels in a million, as between two tiles of the atlas).

    Examples
    --------
    >>> with Evaluator(BodyModel(up=rig.up), rig, scale=0.5) as ev:  # doctest: +SKIP
    ...     ev.set_observed(masks)
    ...     model_px, overlap_px = ev.evaluate(poses)
    """

    def __init__(self, model, rig, level=DEFAULT_LEVEL, scale=1.0, ctx=None, max_tiles=None,
                 memory_limit=ATLAS_MEMORY_LIMIT, cull=True, draw_fixed_once=True,
                 cage_share=0.0, raster=None):
        self.model, self.level, self.scale, self.cull = model, int(level), float(scale), cull
        raster = requested_raster(raster)
        if raster == "compute" and not cull:
            raise ValueError("the compute rasteriser always culls back faces: use raster='draw'")
        self.draw_fixed_once = bool(draw_fixed_once)
        rig = list(rig)
        if not rig:
            raise ValueError("the rig has no cameras")
        self._rig = rig  # the cameras as given (coarser)
        self.cameras = [cam.undistorted().scaled(scale) for cam in rig]
        if any(np.any(cam.dist != 0) for cam in rig):
            log.warning("the GL evaluator ignores lens distortion: use undistorted masks")
        if max_tiles is not None and int(max_tiles) < 1:
            raise ValueError(f"max_tiles must be a positive integer, found {max_tiles}")
        self.max_tiles, self.memory_limit = max_tiles, int(memory_limit)
        self.tile_size = (max(c.width for c in self.cameras), max(c.height for c in self.cameras))
        self.cage_share = float(cage_share)
        u = model.blend_weights(self.level)
        if self.cage_share:
            u = ((1.0 - self.cage_share) * u
                 + self.cage_share * model.blend_weights(self.level, limit=False))
        joints, weights = blend_table(u)
        # the control cage, one joint per vertex: its hull holds the skin (bounds.comp)
        cage_joint, cage = blend_table(model.blend_weights(0, limit=False))
        if cage_joint.shape[1] != 1:
            raise ValueError("every base-mesh vertex must follow exactly one joint")
        triangles = model.triangles_at(self.level).astype(np.uint32)
        self.n_vertices, self.n_triangles = len(joints), len(triangles)
        self._triangles = triangles
        self._tri_joints = triangle_joints(joints, weights, triangles, model.n_joints)
        self._subsets = {}  # triangle mask bytes -> (vao, triangles) of that subset
        self._fixed = None  # (tiles per row, rows, depth, fbo, slots) of the fixed-part atlas
        self._fixed_keys = {}  # slot -> what its tiles hold (fixed triangles and transforms)
        self.profile, self.last_timings = False, {}
        self.observed_pixels = np.zeros(len(self.cameras), dtype=np.int64)
        self.observed_outline = np.zeros(len(self.cameras), dtype=np.int64)
        self.observed_masks = self.ignore_masks = None
        self._ignore_source = self._observed_source = None
        self._owns_ctx = ctx is None
        self.ctx = create_context() if ctx is None else ctx
        info = self.ctx.info
        self._max_size = min(int(info["GL_MAX_TEXTURE_SIZE"]),
                             int(info["GL_MAX_RENDERBUFFER_SIZE"]),
                             *map(int, info["GL_MAX_VIEWPORT_DIMS"]))
        # the compute rasteriser's bitmask tiles: rows of 32-pixel words (raster.comp)
        self._words_per_row = -(-self.tile_size[0] // 32)
        self._tile_words = self.tile_size[1] * self._words_per_row
        self.raster = choose_raster(raster, info) if cull else "draw"
        self._max_block = block = storage_block_size(info)
        if self.raster == "compute" and 2 * len(self.cameras) * self._tile_words * 4 > block:
            message = (f"the compute rasteriser's bitmasks of {len(self.cameras)} cameras of "
                       f"{self.tile_size[0]}x{self.tile_size[1]} px exceed this GL's storage "
                       f"block limit of {block} bytes")
            if raster != "auto":
                raise ValueError(message + ": use raster='draw' or a smaller scale")
            log.info("%s: drawing with GL instead", message)
            self.raster = "draw"
        self._objects, self._atlas, self._mask_fbo, self._epoch = [], None, None, 0
        self._layout = None  # (tiles per row, rows) of the current batch
        self._chunk, self._counts_size, self._has_observed = 0, 0, False
        self._joints = self._skinned = self._boxes = self._counts = self._slots = None
        ctx = activate(self.ctx)
        # the joint transforms are a uniform block (skin.comp): at most this many particles
        self.n_joints = model.n_joints
        J = {"N_JOINTS": self.n_joints}
        self._max_chunk = max(int(info["GL_MAX_UNIFORM_BLOCK_SIZE"]) // (self.n_joints * 64), 1)
        self._skin = load_program(ctx, compute="skin.comp",
                                  defines={"BLEND_SLOTS": joints.shape[1],
                                           "MAX_CHUNK": self._max_chunk, **J})
        C = {"N_CAMERAS": len(self.cameras)}
        self._bounds = load_program(ctx, compute="bounds.comp",
                                    defines={"MAX_CHUNK": self._max_chunk, **C, **J})
        self._count = load_program(ctx, compute="count.comp", defines=C)
        programs = [load_program(ctx, "silhouette.vert", "silhouette.frag", defines=C),
                    load_program(ctx, "silhouette.vert", "silhouette.frag",
                                 defines={"WRITE_MASK": 1, **C})]
        self._blend_joint = self._new(ctx.buffer(joints.tobytes()))
        self._blend_u = self._new(ctx.buffer(weights.tobytes()))
        self._cage_joint = self._new(ctx.buffer(cage_joint.tobytes()))
        self._cage = self._new(ctx.buffer(cage.tobytes()))
        self.n_cage = len(cage)
        self._cameras_buf = self._new(ctx.buffer(self._camera_records().tobytes()))
        self._programs = programs
        tw, th = self.tile_size
        self._observed = self._new(ctx.texture_array((tw, th, len(self.cameras)), 1))
        self._coverage = self._fixed_bits = self._observed_bits = None
        if self.raster == "compute":
            try:
                self._raster = load_program(ctx, compute="raster.comp", defines=C)
                self._count_bits = load_program(ctx, compute="count_bits.comp", defines=C)
            except moderngl.Error as error:
                if raster != "auto":
                    raise
                log.warning("the compute rasteriser does not compile here (%s): drawing "
                            "with GL instead", str(error).splitlines()[0] if str(error) else
                            type(error).__name__)
                self.raster = "draw"
        if self.raster == "compute":
            self._observed_bits = self._new(ctx.buffer(reserve=2 * len(self.cameras)
                                                       * self._tile_words * 4))
            self._observed_bits.clear()

    # --- resources ------------------------------------------------------------------------

    def _new(self, obj):
        self._objects.append(obj)
        return obj

    def _free(self, *objs):
        for obj in objs:
            if obj is not None:
                self._objects.remove(obj)
                obj.release()

    def _camera_records(self):
        """CameraGL records (glpose_common.glsl): clip_from_world, size."""
        rec = np.zeros(len(self.cameras), dtype=[("pv", "<f4", (4, 4)), ("size", "<i4", 4)])
        for i, cam in enumerate(self.cameras):
            pv = cam.projection_matrix_gl(DEFAULT_Z_NEAR, DEFAULT_Z_FAR) @ cam.view_matrix_gl()
            rec[i]["pv"] = pv.T  # GLSL mat4 is column-major
            rec[i]["size"] = (cam.width, cam.height, 0, 0)
        return rec

    def _park(self):
        """Bind framebuffer 0 so no released framebuffer stays bound (moderngl rebinds the
        bound framebuffer after creating another: a GL error once it is deleted)."""
        self.ctx.detect_framebuffer(0).use()

    def _prepare(self, n_particles):
        """Particles per draw for a batch; (re)allocates the atlas and buffers to fit.

        The batch's tile layout (``self._layout``) and viewport depend only on the batch size,
        never on the atlas texture left by a larger batch before: a pose's counts are then a
        function of the batch alone, so a seeded fit gives the same result whatever the
        evaluator did earlier. (Moving an instance to another tile or rescaling the viewport
        changes float rounding, which flips pixels whose centres lie within about 1e-4 px of
        an edge: a few pixels in a million, enough to send a swarm down another path.)"""
        C, ctx = len(self.cameras), self.ctx
        if self.raster == "compute":
            return self._prepare_buffers(n_particles, self._compute_chunk(n_particles))
        want = max(min(n_particles * C, self.max_tiles or n_particles * C), C)
        per_row, rows = atlas_layout(want, self.tile_size, self._max_size, self.memory_limit)
        if per_row * rows < C:
            raise ValueError(f"an atlas of {per_row * rows} tiles cannot hold the {C} cameras of "
                             "one particle; raise memory_limit or max_tiles")
        self._layout = (per_row, rows)
        if self._atlas is None or self._atlas[0] < per_row or self._atlas[1] < rows:
            if self._atlas is not None:  # a layout for more tiles is wider and taller
                per_row, rows = max(per_row, self._atlas[0]), max(rows, self._atlas[1])
            size = (per_row * self.tile_size[0], rows * self.tile_size[1])
            depth = ctx.depth_texture(size)
            depth.compare_func = ""  # plain depth values for texelFetch in count.comp
            fbo = ctx.framebuffer(depth_attachment=depth)
            fbo.clear(depth=1.0)
            self._park()
            self._free(*(self._atlas[2:] if self._atlas else ()), *(self._mask_fbo or ()))
            self._mask_fbo = None
            self._atlas, self._epoch = (per_row, rows, self._new(depth), self._new(fbo)), 0
            log.debug("atlas %dx%d px: %d tiles of %s", *size, per_row * rows, self.tile_size)
        chunk = min(self._layout[0] * self._layout[1] // C, n_particles, self._max_chunk)
        return self._prepare_buffers(n_particles, chunk)

    def _compute_chunk(self, n_particles):
        """Particles per chunk of the compute rasteriser: what a uniform block of joints, the
        tile limit and the bitmask's share of the memory limit allow, at least one."""
        C, tile = len(self.cameras), self._tile_words * 4
        by_memory = min(self.memory_limit, self._max_block) // (C * tile)
        by_tiles = (self.max_tiles or n_particles * C) // C
        return max(min(n_particles, self._max_chunk, by_memory, by_tiles), 1)

    def _prepare_buffers(self, n_particles, chunk):
        """(Re)allocate the per-chunk buffers for ``chunk`` particles and the counters for
        ``n_particles``; returns ``chunk``."""
        C, ctx = len(self.cameras), self.ctx
        if chunk > self._chunk:
            self._free(self._joints, self._skinned, self._boxes, self._slots, self._coverage)
            self._coverage = None
            # the whole declared uniform block, whatever the chunk
            self._joints = self._new(ctx.buffer(reserve=self._max_chunk * self.n_joints * 64))
            self._slots = self._new(ctx.buffer(reserve=chunk * 4))  # per particle
            self._skinned = self._new(ctx.buffer(reserve=chunk * self.n_vertices * 16))
            self._boxes = self._new(ctx.buffer(reserve=chunk * C * 16))
            if self.raster == "compute":  # empty: count_bits.comp clears what it counted
                self._coverage = self._new(ctx.buffer(reserve=chunk * C * self._tile_words * 4))
                self._coverage.clear()
            self._chunk = chunk
        if 8 * n_particles * C > self._counts_size:
            self._free(self._counts)
            self._counts_size = 8 * n_particles * C
            self._counts = self._new(ctx.buffer(reserve=self._counts_size))
        self._counts.clear(size=8 * n_particles * C)
        return chunk

    def release(self):
        """Free every GL object of the evaluator (and its context when it made it).

        The compiled programs stay in :mod:`glpose.shaders`' cache of a context passed in.
        Calling it twice is harmless; other methods afterwards raise RuntimeError.
        """
        if self.ctx is None:
            return
        activate(self.ctx)
        self._park()
        for obj in reversed(self._objects):
            obj.release()
        self._objects.clear()
        if self._owns_ctx:
            release_programs(self.ctx)
            self.ctx.release()
        self.ctx = None

    def coarser(self, masks):
        """An evaluator of the same rig at the coarse fidelity (:func:`coarse_fidelity`),
        on the same context, with the same options and with ``masks`` (as for
        :meth:`set_observed`, the silhouettes this one observes) observed; None where there
        is no coarser fidelity. At level 0 its skin lies :data:`COARSE_CAGE_SHARE` of the
        way from the limit points to the cage. The caller releases it."""
        self._check_open()
        fidelity = coarse_fidelity(self.level, self.scale, self._rig)
        if fidelity is None:
            return None
        level, scale = fidelity
        share = COARSE_CAGE_SHARE if level == 0 and self.model.limit else 0.0
        return self._sibling(level, scale, masks, share)

    def finer(self, masks):
        """An evaluator of the same rig, level and options at the cameras' own resolution
        (scale 1), on the same context, with ``masks`` observed (as :meth:`coarser`); None
        where this one is at scale 1 already. The fit's fine compass runs on it
        (``Fitter(fine=...)``). The caller releases it."""
        self._check_open()
        if self.scale >= 1.0:
            return None
        return self._sibling(self.level, 1.0, masks, self.cage_share)

    def _sibling(self, level, scale, masks, cage_share):
        """An evaluator of the same rig and options at ``level`` and ``scale``, on the same
        context, with this one's ignored pixels and ``masks`` observed."""
        out = Evaluator(self.model, self._rig, level=level, scale=scale, ctx=self.ctx,
                        max_tiles=self.max_tiles, memory_limit=self.memory_limit,
                        cull=self.cull, draw_fixed_once=self.draw_fixed_once,
                        cage_share=cage_share, raster=self.raster)
        try:
            out.set_ignored(self._ignore_source)
            out.set_observed(masks)
        except BaseException:
            out.release()
            raise
        return out

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.release()

    def _check_open(self):
        if self.ctx is None:
            raise RuntimeError("the evaluator was released; create a new one")

    # --- observed silhouettes -------------------------------------------------------------

    def _per_camera(self, masks, what, allow_missing=False):
        """``masks`` (a dict by camera name or a sequence in rig order) as a list in rig order;
        with ``allow_missing`` a dict may leave cameras out (None for them)."""
        names = [c.name for c in self.cameras]
        if isinstance(masks, dict):
            missing, extra = [n for n in names if n not in masks], sorted(set(masks) - set(names))
            if (missing and not allow_missing) or extra:
                raise ValueError(f"{what} masks must be given for exactly the cameras {names}; "
                                 f"missing {missing}, unknown {extra}")
            return [masks.get(n) for n in names]
        masks = list(masks)
        if len(masks) != len(names):
            raise ValueError(f"expected {len(names)} {what} masks (cameras {names}), "
                             f"found {len(masks)}")
        return masks

    def set_ignored(self, masks):
        """Pixels of each camera that neither count judges (beyond the paper): a static
        object the segmentation keeps (a chair, a rig post) or one that hides the person.
        There the observed silhouette is not counted in ``T_c``, the model's pixels are not
        counted in its area, and so no pixel there enters the overlap either: eq. 9 and the
        ``xor`` cost are taken over the rest of the image. It applies to the silhouettes
        observed from then on and to those observed now (they are uploaded again).

        Parameters
        ----------
        masks : dict of str to (h, w) array, sequence of (h, w) arrays in rig order, or None
            As for :meth:`set_observed` (non-zero = ignored); a dict may leave cameras out,
            and a None entry (or ``masks`` None) ignores nothing in that camera.
        """
        self._check_open()
        if masks is None:
            self._ignore_source = self.ignore_masks = None
        else:
            masks = self._per_camera(masks, "ignore", allow_missing=True)
            tw, th = self.tile_size
            layers = np.zeros((len(self.cameras), th, tw), dtype=bool)
            for layer, mask, cam in zip(layers, masks, self.cameras):
                if mask is not None:
                    layer[: cam.height, : cam.width] = prepare_mask(mask, cam.size, cam.name)
            self._ignore_source = masks
            self.ignore_masks = layers if layers.any() else None
        if self._observed_source is not None:
            self.set_observed(self._observed_source)

    def set_observed(self, masks):
        """Upload the observed silhouettes, one per camera (once per frame).

        Parameters
        ----------
        masks : dict of str to (h, w) array, or sequence of (h, w) arrays in rig order
            Binary masks, OpenCV row order (row 0 = top): bool or integer (non-zero = inside)
            or float (>= 0.5 = inside), at the camera's resolution or any size of the same
            aspect ratio; resampled by area to the evaluated resolution and thresholded at 0.5
            (:func:`glpose.overlap.prepare_mask`).

        Returns
        -------
        (C,) int64
            :attr:`observed_pixels`.
        """
        self._check_open()
        masks = self._per_camera(masks, "observed")
        tw, th = self.tile_size
        inside = np.zeros((len(masks), th, tw), dtype=bool)
        for layer, mask, cam in zip(inside, masks, self.cameras):
            layer[: cam.height, : cam.width] = prepare_mask(mask, cam.size, cam.name)
        ignored = self.ignore_masks
        if ignored is not None:
            inside &= ~ignored
        # the texture: 255 = silhouette, IGNORED_TEXEL = ignored (count.comp), 0 = background
        layers = inside.astype(np.uint8) * 255
        if ignored is not None:
            layers[ignored] = IGNORED_TEXEL
        activate(self.ctx)
        self._observed.write(layers.tobytes())
        if self._observed_bits is not None:
            tiles = np.concatenate([inside, np.zeros_like(inside) if ignored is None else ignored])
            self._observed_bits.write(pack_rows(tiles, self._words_per_row).tobytes())
        self._has_observed = True
        self._observed_source = masks
        self.observed_masks = inside
        self.observed_pixels = inside.sum(axis=(1, 2)).astype(np.int64)
        self.observed_outline = np.array(  # within each camera's image, not its tile
            [outline_pixels(inside[k, : c.height, : c.width],
                            None if ignored is None else ignored[k, : c.height, : c.width])
             for k, c in enumerate(self.cameras)], dtype=np.int64)
        return self.observed_pixels

    # --- evaluation -----------------------------------------------------------------------

    def evaluate(self, poses, visible=None):
        """Silhouette pixel counts of every pose in every camera.

        Parameters
        ----------
        poses : (P, D) or (D,) array_like of float, or Pose
            Eq. 8 vectors: root location in metres, angles in radians.
        visible : iterable of str, optional
            Visible body parts (:data:`glpose.body.PART_NAMES`); hidden ones add no pixels.

        Returns
        -------
        model_pixels : (P, C) int64
            Pixels covered by the model silhouette, each counted once.
        overlap_pixels : (P, C) int64
            Pixels covered by both the model and the observed silhouette (zero before
            :meth:`set_observed`).
        """
        t0 = time.perf_counter()
        T = self.model.joint_transforms(_check_poses(poses, self.model), visible)
        counts, _ = self._run(T, write_mask=False)
        self.last_timings["kinematics"] = self._t_start - t0
        return counts[..., 0], counts[..., 1]

    def evaluate_transforms(self, transforms, groups=None):
        """:meth:`evaluate` for world joint transforms (P, J, 4, 4) float, metres, hidden
        parts already collapsed (:meth:`glpose.body.BodyModel.joint_transforms`).

        ``groups`` (sizes summing to P, in batch order) says which consecutive poses belong
        together, e.g. the particles of one swarm; each group's fixed parts are drawn once
        (class notes). Default: the whole batch is one group. The counts do not depend on
        the grouping beyond float rounding at fixed edges."""
        counts, _ = self._run(transforms, write_mask=False, groups=groups)
        return counts[..., 0], counts[..., 1]

    def render_masks(self, poses, visible=None, with_counts=False):
        """The model silhouettes of the counting draw, read back (tests, debug dumps).

        The fragment shader also writes an R8 colour attachment in this mode; the counts come
        from the depth buffer as in :meth:`evaluate`, so the two are independent records.

        Parameters
        ----------
        poses, visible
            As for :meth:`evaluate`.
        with_counts : bool
            Also return the counts of the same draw.

        Returns
        -------
        masks : (P, C, h, w) bool
            OpenCV row order (row 0 = top), ``(w, h)`` = :attr:`tile_size`; a camera smaller
            than the largest fills the top-left ``(height, width)`` corner.
        model_pixels, overlap_pixels : (P, C) int64
            Only with ``with_counts``.
        """
        T = self.model.joint_transforms(_check_poses(poses, self.model), visible)
        counts, masks = self._run(T, write_mask=True)
        return (masks, counts[..., 0], counts[..., 1]) if with_counts else masks

    def _run(self, transforms, write_mask, groups=None):
        self._check_open()
        T = np.asarray(transforms, dtype=np.float64)
        J = self.n_joints
        if T.ndim != 4 or T.shape[1:] != (J, 4, 4):
            raise ValueError(f"joint transforms must have shape (P, {J}, 4, 4), found {T.shape}")
        P, C, (tw, th) = len(T), len(self.cameras), self.tile_size
        groups = [P] if groups is None else [int(g) for g in groups]
        if any(g < 0 for g in groups) or sum(groups) != P:
            raise ValueError(f"group sizes {groups} must be non-negative and sum to the {P} poses")
        masks = np.zeros((P, C, th, tw), dtype=bool) if write_mask else None
        self._t_start = mark = time.perf_counter()
        self.last_timings = times = dict.fromkeys(("upload_skin", "draw", "count", "readback"), 0.0)
        if P == 0:
            return np.zeros((0, C, 2), dtype=np.int64), masks

        def lap(key):
            nonlocal mark
            if self.profile:
                self.ctx.finish()
                now = time.perf_counter()
                times[key] += now - mark
                mark = now

        gl_T = np.ascontiguousarray(T.transpose(0, 1, 3, 2), dtype=np.float32)  # column-major
        activate(self.ctx)
        previous = self.ctx.fbo  # rebound afterwards
        chunk = self._prepare(P)
        draws, slots, fixed = self._plan(T, groups, write_mask)
        compute = self.raster == "compute"
        for first in range(0, len(fixed), chunk):  # fixed parts not drawn for an earlier batch
            jobs = fixed[first : first + chunk]
            self._skin_chunk(gl_T[[p for p, _, _ in jobs]])
            lap("upload_skin")
            (self._raster_fixed if compute else self._draw_fixed)(jobs)
            lap("draw")
        for p0 in range(0, P, chunk):
            n = min(chunk, P - p0)
            self._skin_chunk(gl_T[p0 : p0 + n])
            lap("upload_skin")
            if compute:
                self._raster_chunk(p0, n, draws)
                lap("draw")
                if write_mask:
                    self._read_coverage(masks[p0 : p0 + n])
                self._count_chunk_bits(n, p0 * C, slots[p0 : p0 + n])
            else:
                self._draw_chunk(p0, n, draws, write_mask)
                lap("draw")
                self._count_chunk(n, p0 * C, slots[p0 : p0 + n])
                if write_mask:
                    self._read_masks(masks[p0 : p0 + n])
            lap("count")
        counts = np.frombuffer(self._counts.read(size=8 * P * C), dtype=np.uint32)
        if previous is None or isinstance(previous.mglo, moderngl.InvalidObject):
            self._park()
        else:
            previous.use()
        lap("readback")
        return counts.reshape(P, C, 2).astype(np.int64), masks

    def _plan(self, T, groups, write_mask):
        """What to draw for a batch: ``draws`` [(first pose, stop, vao, triangles)] covering
        the batch, ``slots`` (P,) int32, the fixed-part slot of each pose (-1: none), and
        ``fixed`` [(pose, slot, (vao, triangles))], the fixed parts to draw before the batch
        (those whose slot does not hold them already)."""
        draws, fixed = [], []
        slots = np.full(len(T), -1, dtype=np.int32)
        capacity = self._fixed_capacity() if self.draw_fixed_once and not write_mask else 0
        start, n_fixed = 0, 0
        for size in groups:
            if size == 0:
                continue
            group = T[start : start + size]
            moving, still, _ = split_triangles(group, self._tri_joints)
            if size > 1 and still.any() and n_fixed < capacity:
                slot, n_fixed = n_fixed, n_fixed + 1
                joints = np.flatnonzero(self._tri_joints[still].any(axis=0))
                key = (still.tobytes(), group[0, joints].tobytes())  # all the tiles depend on
                if self._fixed_keys.get(slot) != key:
                    self._fixed_keys[slot] = key
                    fixed.append((start, slot, self._subset(still)))
                slots[start : start + size] = slot
            else:
                moving = moving | still
            draws.append((start, start + size, *self._subset(moving)))
            start += size
        return draws, slots, fixed

    def _subset(self, mask):
        """(what draws them, number of triangles) for the triangles of ``mask`` (T,) bool,
        cached: the vertex arrays of the GL draw (plain, writing the mask), or for the compute
        rasteriser the buffer of their vertex indices (raster.comp's ``tri``); None for none."""
        key = mask.tobytes()
        if key not in self._subsets:
            tri = np.ascontiguousarray(self._triangles[mask])
            if len(tri) == 0:
                self._subsets[key] = (None, 0)
            else:
                ibo = self._new(self.ctx.buffer(tri.tobytes()))
                if self.raster == "compute":
                    self._subsets[key] = (ibo, len(tri))
                else:
                    vaos = tuple(self._new(self.ctx.vertex_array(p, [], index_buffer=ibo,
                                                                 index_element_size=4))
                                 for p in self._programs)
                    self._subsets[key] = (vaos, len(tri))
        return self._subsets[key]

    def _fixed_capacity(self):
        """Groups per batch whose fixed parts can have tiles (0: the fixed-part atlas does not
        fit its memory limit); allocates the fixed-part atlas on first use. Its layout is a
        constant of the evaluator (slots of C tiles, in order), so a slot's raster never
        depends on what was drawn before."""
        if self._fixed is None and self.raster == "compute":
            C = len(self.cameras)
            slots = min(FIXED_SLOTS, min(FIXED_MEMORY_LIMIT, self._max_block)
                        // (C * self._tile_words * 4))
            self._fixed_bits = self._new(self.ctx.buffer(reserve=max(slots, 1) * C
                                                         * self._tile_words * 4))
            self._fixed = (0, 0, None, None, slots)
        if self._fixed is None:
            C, (tw, th) = len(self.cameras), self.tile_size
            slots = min(FIXED_SLOTS, FIXED_MEMORY_LIMIT // (C * tw * th * 4))
            if slots < 1:  # (a tile larger than the GL limit failed in _prepare already)
                self._fixed = (0, 0, None, None, 0)
                return 0
            per_row, rows = atlas_layout(slots * C, self.tile_size, self._max_size,
                                         FIXED_MEMORY_LIMIT)
            slots = min(slots, per_row * rows // C)
            depth = self.ctx.depth_texture((per_row * tw, rows * th))
            depth.compare_func = ""
            fbo = self.ctx.framebuffer(depth_attachment=depth)
            fbo.clear(depth=1.0)
            self._park()
            self._fixed = (per_row, rows, self._new(depth), self._new(fbo), slots)
        return self._fixed[4]

    def _skin_chunk(self, gl_T):
        n, C = len(gl_T), len(self.cameras)
        self._joints.write(gl_T.tobytes())
        self._joints.bind_to_uniform_block(0)
        self._cameras_buf.bind_to_uniform_block(4)
        for binding, buf in enumerate((self._blend_joint, self._blend_u, self._skinned),
                                      start=1):
            buf.bind_to_storage_buffer(binding)
        for binding, buf in ((6, self._boxes), (7, self._cage_joint), (8, self._cage)):
            buf.bind_to_storage_buffer(binding)
        self._skin["n_vertices"].value = self.n_vertices
        self._skin.run(math.ceil(self.n_vertices / GROUP), n)
        uniforms = {"n_instances": n * C, "n_cameras": C, "n_cage": self.n_cage,
                    "z_near": DEFAULT_Z_NEAR}
        for name, value in uniforms.items():
            self._bounds[name].value = value
        self._bounds.run(math.ceil(n * C / GROUP))
        self.ctx.memory_barrier()

    def _set_draw_state(self, depth):
        ctx = self.ctx
        self._skinned.bind_to_storage_buffer(3)
        self._cameras_buf.bind_to_uniform_block(4)
        ctx.enable_only(moderngl.DEPTH_TEST | (moderngl.CULL_FACE if self.cull else 0))
        ctx.front_face, ctx.cull_face, ctx.depth_func = "ccw", "back", "<"
        ctx.depth_clamp_range = (depth, depth)  # every fragment at exactly this depth
        for i in range(_N_CLIP):
            ctx.enable_direct(_GL_CLIP_DISTANCE0 + i)

    def _reset_draw_state(self):
        ctx = self.ctx
        for i in range(_N_CLIP):
            ctx.disable_direct(_GL_CLIP_DISTANCE0 + i)
        ctx.depth_clamp_range = None
        ctx.enable_only(0)

    def _set_tiles(self, program, per_row, viewport, tile_shift=0):
        uniforms = {"n_vertices": self.n_vertices, "n_cameras": len(self.cameras),
                    "atlas_size": viewport, "z_near": DEFAULT_Z_NEAR,
                    "tile_size": self.tile_size, "tiles_per_row": per_row,
                    "tile_shift": tile_shift}
        for name, value in uniforms.items():
            if name in program:
                program[name].value = value

    def _draw_fixed(self, jobs):
        """Draw the fixed parts of ``jobs`` [(pose, slot, (vaos, triangles))], whose poses were
        just skinned in this order, each into its slot's C tiles of the fixed-part atlas."""
        C, (tw, th) = len(self.cameras), self.tile_size
        per_row, rows, _, fbo, _ = self._fixed
        for _, slot, _ in jobs:  # clear only the slots drawn again
            for tile in range(slot * C, (slot + 1) * C):
                x, y = (tile % per_row) * tw, (tile // per_row) * th
                fbo.clear(depth=1.0, viewport=(x, y, tw, th))
        fbo.use()
        viewport = (per_row * tw, rows * th)
        fbo.viewport = (0, 0, *viewport)
        self._set_draw_state(FIXED_DEPTH)
        try:
            for r, (_, slot, (vaos, n_tri)) in enumerate(jobs):
                if vaos is None:
                    continue
                program = vaos[0].program
                self._set_tiles(program, per_row, viewport, tile_shift=(slot - r) * C)
                program["first_instance"].value = r * C
                vaos[0].render(moderngl.TRIANGLES, vertices=3 * n_tri, instances=C)
            flush(self.ctx)
        finally:
            self._reset_draw_state()

    def _draw_chunk(self, p0, n, draws, write_mask):
        """Draw the moving triangles of the chunk's poses ``p0 .. p0 + n`` (``draws`` of
        :meth:`_plan`) into their tiles of the atlas."""
        C = len(self.cameras)
        per_row, rows = self._layout
        fbo = self._atlas[3]
        self._epoch += 1
        if self._epoch * DEPTH_STEP >= 1.0:  # out of depth values: start over
            fbo.clear(depth=1.0)
            self._epoch = 1
        depth = 1.0 - self._epoch * DEPTH_STEP
        viewport = (per_row * self.tile_size[0], rows * self.tile_size[1])  # the batch's layout
        if write_mask:  # the depth attachment is the atlas's: its draw depths stay valid
            fbo = self._mask_target()
            self._mask_fbo[0].write(bytes(viewport[0] * viewport[1]), viewport=(0, 0, *viewport),
                                    alignment=1)  # the colour of the batch's tiles only
        fbo.use()
        fbo.viewport = (0, 0, *viewport)
        self._set_draw_state(depth)
        try:
            step = math.ceil(n / min(n, DRAWS_PER_CHUNK))  # particles per draw
            for start, stop, vaos, n_tri in draws:
                start, stop = max(start, p0) - p0, min(stop, p0 + n) - p0  # chunk-local
                if vaos is None or start >= stop:
                    continue
                program = vaos[int(write_mask)].program
                self._set_tiles(program, per_row, viewport)
                for first in range(start, stop, step):
                    program["first_instance"].value = first * C
                    vaos[int(write_mask)].render(moderngl.TRIANGLES, vertices=3 * n_tri,
                                                 instances=min(step, stop - first) * C)
                    flush(self.ctx)  # rasterise these while the next ones are binned
        finally:
            self._reset_draw_state()
        self._covered_below = depth + DEPTH_STEP / 2

    def _count_chunk(self, n, count_offset, slots):
        ctx, C, prog = self.ctx, len(self.cameras), self._count
        ctx.memory_barrier()
        has_fixed = bool((slots >= 0).any())
        uniforms = {"tile_size": self.tile_size, "tiles_per_row": self._layout[0],
                    "has_observed": self._has_observed, "covered_below": self._covered_below,
                    "has_ignored": self._has_observed and self.ignore_masks is not None,
                    "n_cameras": C, "count_offset": count_offset, "depth": 0, "observed": 1,
                    "has_fixed": has_fixed, "fixed_depth": 2,
                    "fixed_tiles_per_row": self._fixed[0] if has_fixed else 1,
                    "fixed_covered_below": 0.5 * (FIXED_DEPTH + 1.0)}
        for name, value in uniforms.items():
            if name in prog:
                prog[name].value = value
        self._atlas[2].use(0)
        self._observed.use(1)
        (self._fixed[2] if has_fixed else self._atlas[2]).use(2)
        if has_fixed:
            self._slots.write(np.ascontiguousarray(slots, dtype=np.int32).tobytes())
        self._cameras_buf.bind_to_uniform_block(4)
        for binding, buf in ((5, self._counts), (6, self._boxes), (9, self._slots)):
            buf.bind_to_storage_buffer(binding)
        prog.run(math.ceil(self.tile_size[1] / (2 * GROUP)), n * C)  # 2 rows per invocation
        ctx.memory_barrier()

    # --- the compute rasteriser (raster="compute") ------------------------------------------

    def _dispatch_raster(self, triangles, n_tri, first_instance, n_instances, tile_shift=0):
        """raster.comp over ``n_tri`` triangles (index buffer ``triangles``) of the chunk-local
        instances ``first_instance ..`` + ``n_instances``, into the bound coverage tiles."""
        prog = self._raster
        triangles.bind_to_storage_buffer(10)
        uniforms = {"n_vertices": self.n_vertices, "n_cameras": len(self.cameras),
                    "n_triangles": n_tri, "first_instance": first_instance,
                    "tile_shift": tile_shift, "words_per_row": self._words_per_row,
                    "rows": self.tile_size[1], "z_near": DEFAULT_Z_NEAR}
        for name, value in uniforms.items():
            prog[name].value = value
        prog.run(math.ceil(n_tri / GROUP), n_instances)

    def _raster_fixed(self, jobs):
        """:meth:`_draw_fixed` for the compute rasteriser: each job's fixed triangles into its
        slot's C tiles of the fixed-part bitmask, cleared first."""
        C, words = len(self.cameras), self._tile_words * 4
        for _, slot, _ in jobs:
            self._fixed_bits.clear(size=C * words, offset=slot * C * words)
        self._skinned.bind_to_storage_buffer(3)
        self._cameras_buf.bind_to_uniform_block(4)
        self._fixed_bits.bind_to_storage_buffer(11)
        for r, (_, slot, (triangles, n_tri)) in enumerate(jobs):
            if triangles is not None:
                self._dispatch_raster(triangles, n_tri, r * C, C, tile_shift=(slot - r) * C)
        self.ctx.memory_barrier()

    def _raster_chunk(self, p0, n, draws):
        """:meth:`_draw_chunk` for the compute rasteriser: the moving triangles of the chunk's
        poses ``p0 .. p0 + n`` into their coverage tiles (left empty by the last count)."""
        C = len(self.cameras)
        self._skinned.bind_to_storage_buffer(3)
        self._cameras_buf.bind_to_uniform_block(4)
        self._coverage.bind_to_storage_buffer(11)
        for start, stop, triangles, n_tri in draws:
            start, stop = max(start, p0) - p0, min(stop, p0 + n) - p0  # chunk-local
            if triangles is not None and start < stop:
                self._dispatch_raster(triangles, n_tri, start * C, (stop - start) * C)
        self.ctx.memory_barrier()

    def _read_coverage(self, out):
        """The chunk's coverage tiles into ``out`` (n, C, h, w) bool, OpenCV rows."""
        n, C, th, tw = out.shape
        words = np.frombuffer(self._coverage.read(size=n * C * self._tile_words * 4),
                              dtype="<u4").reshape(n, C, th, self._words_per_row)
        bits = np.unpackbits(words.view(np.uint8), axis=-1, bitorder="little")
        out[:] = bits[..., :tw].astype(bool)

    def _count_chunk_bits(self, n, count_offset, slots):
        """:meth:`_count_chunk` for the compute rasteriser (count_bits.comp), which also
        clears the chunk's coverage tiles for the next chunk."""
        C, prog = len(self.cameras), self._count_bits
        has_fixed = bool((slots >= 0).any())
        if has_fixed:
            self._slots.write(np.ascontiguousarray(slots, dtype=np.int32).tobytes())
        uniforms = {"has_observed": self._has_observed,
                    "has_ignored": self._has_observed and self.ignore_masks is not None,
                    "has_fixed": has_fixed, "n_cameras": C, "count_offset": count_offset,
                    "words_per_row": self._words_per_row, "rows": self.tile_size[1]}
        for name, value in uniforms.items():
            prog[name].value = value
        self._cameras_buf.bind_to_uniform_block(4)
        for binding, buf in ((5, self._counts), (6, self._boxes), (9, self._slots),
                             (11, self._coverage), (13, self._observed_bits),
                             (12, self._fixed_bits if has_fixed else self._coverage)):
            buf.bind_to_storage_buffer(binding)
        prog.run(math.ceil(self.tile_size[1] / GROUP), n * C)
        self.ctx.memory_barrier()

    def _mask_target(self):
        if self._mask_fbo is None:
            depth = self._atlas[2]
            color = self._new(self.ctx.texture(depth.size, 1))
            fbo = self._new(self.ctx.framebuffer(color_attachments=[color],
                                                 depth_attachment=depth))
            self._mask_fbo = (color, fbo)
        return self._mask_fbo[1]

    def _read_masks(self, out):
        """Cut the chunk's tiles out of the R8 atlas into ``out`` (n, C, h, w), OpenCV rows."""
        (per_row, rows), (tw, th), C = self._layout, self.tile_size, len(out[0])
        width, height = per_row * tw, rows * th  # the batch's tiles, not the whole texture
        image = np.frombuffer(self._mask_fbo[1].read(viewport=(0, 0, width, height),
                                                     components=1, alignment=1),
                              np.uint8).reshape(height, width)
        for i in range(out.shape[0] * C):
            x0, y0, cam = (i % per_row) * tw, (i // per_row) * th, self.cameras[i % C]
            tile = image[y0 : y0 + cam.height, x0 : x0 + cam.width][::-1]
            out[i // C, i % C, : cam.height, : cam.width] = tile > 0


def requested_raster(raster=None):
    """The rasteriser asked for (:data:`RASTERS`): ``raster``, else ``$GLPOSE_RASTER``, else
    ``"auto"``; a ValueError names a bad one and where it came from."""
    source = f" (from ${RASTER_ENV})" if raster is None else ""
    raster = os.environ.get(RASTER_ENV, "auto") if raster is None else raster
    if raster not in RASTERS:
        raise ValueError(f"raster must be one of {', '.join(RASTERS)}, found {raster!r}"
                         + source)
    return raster


def choose_raster(raster, info):
    """``"draw"`` or ``"compute"`` for ``raster`` (:data:`RASTERS`) on the context whose
    ``ctx.info`` is ``info``: ``"auto"`` is compute on Mesa's software rasterisers
    (:data:`SOFTWARE_RENDERERS`) and draw on anything else."""
    if raster != "auto":
        return raster
    renderer = str(info.get("GL_RENDERER", "")).lower()
    return "compute" if any(name in renderer for name in SOFTWARE_RENDERERS) else "draw"


def storage_block_size(info):
    """Bytes a shader storage block may hold on the context whose ``ctx.info`` is ``info``
    (GL guarantees 16 MiB; llvmpipe allows 128 MiB)."""
    return int(info.get("GL_MAX_SHADER_STORAGE_BLOCK_SIZE", 2**24))


def pack_rows(masks, words_per_row):
    """(..., h, w) bool masks as (..., h, words_per_row) little-endian uint32 words, bit k of
    word j being pixel 32 j + k of its row (raster.comp's bitmask layout)."""
    masks = np.asarray(masks, dtype=bool)
    padded = np.zeros(masks.shape[:-1] + (32 * words_per_row,), dtype=bool)
    padded[..., : masks.shape[-1]] = masks
    return np.packbits(padded, axis=-1, bitorder="little").view("<u4")


def coarse_fidelity(level, scale, rig):
    """``(level, scale)`` of the coarse stages (``glpose.fitting.coarse_stages``) for an
    evaluator drawing subdivision ``level`` at resolution ``scale`` of the cameras ``rig``:
    one level down (not below the base mesh) at half the scale, the scale kept where half of
    it would leave an image fewer than :data:`COARSE_MIN_ROWS` rows; None where that is
    the fidelity itself (level 0 at a scale that cannot halve).

    On llvmpipe the triangles set up per view are what a batch costs, so the level is what
    pays; at level 1 half the scale gained nothing, at level 0 it did (ARCHITECTURE.md,
    "Coarse to fine")."""
    coarse_level = max(int(level) - 1, 0)
    half = float(scale) / 2.0
    rows = min(cam.height for cam in rig) * half
    coarse_scale = half if rows >= COARSE_MIN_ROWS else float(scale)
    if (coarse_level, coarse_scale) == (int(level), float(scale)):
        return None
    return coarse_level, coarse_scale


def _check_poses(poses, model):
    poses = model.check_poses(getattr(poses, "vector", poses))
    if poses.ndim == 1:
        poses = poses[None]
    if not np.isfinite(poses).all():
        raise ValueError("poses must be finite")
    return poses
