"""Search bounds for the root location from the silhouettes themselves (no per-scene tuning).

1. Triangulate the silhouettes' centroids: the least-squares point closest to every camera's
   back-projected centroid ray.
2. Carve a voxel visual hull around it: a voxel is kept when it projects inside the silhouette
   (dilated by a few pixels for segmentation noise) in every camera that sees it, and all
   cameras but one (at least two) see it: space outside most views is unknown, not occupied.
3. The body is the hull's connected part nearest the triangulated centroid (a few cameras
   leave "ghost" blobs apart from the body that every view explains: 3 voxels 1.4 m from the
   body and 0.6 m above the head on a random 3-camera rig; on random 3- and 4-camera rigs,
   ghosts larger than the body 0.9-1.3 m from it). The head top is its highest point along
   world up.
   An upright to leaning seated torso puts the root (waist) ``H = torso + neck + head`` below
   it, give or take the lean: the root height band is ``[top - H - 0.15, top - H + 0.15]`` m.
   A hand raised above the head lifts the top, and a torso bent far forward lowers the head:
   for silhouettes of the upper body alone, the band also reaches over where the centroid puts
   the waist, ``0.15 H`` to ``0.60 H`` below it (the upper body's silhouette centroid lay
   0.20-0.53 H above the waist over 300 poses of ``benchmarks/random_rigs.py``, arms raised and
   torsos bent included, and 0.57 H with both arms straight overhead; the top's band missed the
   waist in 15 of those poses, and a ghost larger than the body in 2 more). Horizontally the root
   lies within the body's footprint in the band's lower part (the lower torso), plus a 5 cm
   margin, and within 0.45 m of the triangulated centroid (four views leave "ghost" volumes in
   a visual hull; the upper body's centroid is never far from the waist, though a torso bent
   50 degrees forward with a hand raised puts it 0.4 m ahead).
"""

import itertools

import cv2
import numpy as np
from scipy import ndimage

VOXEL = 0.03  # metres: hull voxel size
HALF_EXTENT = 1.2  # metres: half side of the carved cube around the triangulated centroid
DILATE_PX = 3  # pixels: tolerance of the carving to silhouette noise
HEIGHT_SLACK = 0.15  # metres: root height band half-width (short of a 40 deg forward bend)
CENTROID_RADIUS = 0.45  # metres: max horizontal distance of the root from the centroid
CENTROID_HEIGHT = (0.15, 0.60)  # the waist lies this much (times H) below an upper body's centroid
MARGIN = 0.05  # metres: added around the horizontal footprint
HIPS_MARGIN = 0.10  # metres: the root box around 2-D keypoints' hip centre (hips_box)
COARSE = 3  # visual_hull: fine voxels per side of the coarse cells it rules out first
SPLAT_DILATE_MAX_PX = 8  # splat: disks up to this radius by one dilation per radius (measured
# 5-10x faster than drawing each at the 1-3 px of a hull voxel; slower for large disks)


def _pixels_to_rays(camera, uv):
    """Unit world directions (N, 3) of the rays through pixels ``uv`` (N, 2)."""
    pts = cv2.undistortPoints(np.asarray(uv, np.float64).reshape(-1, 1, 2), camera.K,
                              camera.dist).reshape(-1, 2)
    d = np.c_[pts, np.ones(len(pts))] @ camera.R  # R^T @ d_cam for each row
    return d / np.linalg.norm(d, axis=1, keepdims=True)


def triangulate_centroids(rig, masks):
    """Least-squares 3-D point (3,) closest to the rays through each silhouette's centroid."""
    A, b = np.zeros((3, 3)), np.zeros(3)
    for camera, mask in zip(rig, masks):
        v, u = np.nonzero(mask)
        if len(u) == 0:
            raise ValueError(f"camera {camera.name!r}: the silhouette is empty")
        d = _pixels_to_rays(camera, [[u.mean(), v.mean()]])[0]
        P = np.eye(3) - np.outer(d, d)
        A += P
        b += P @ camera.center
    return np.linalg.solve(A, b)


class SilhouetteTest:
    """Is a 3-D point consistent with the silhouettes? The visual hull as a function.

    A point passes in a camera when it projects inside the silhouette (dilated by
    ``dilate_px`` for segmentation noise) or outside the image; it is consistent when it
    passes in every camera. Used to screen candidate limb poses before the swarm starts
    (:class:`glpose.fitting.Stage` ``screen``): a limb whose bones leave the hull cannot be
    right, whatever the other limbs do. Masks are in rig order, in the cameras' image space
    (points are projected with :meth:`~glpose.camera.Camera.project`, distortion included).
    """

    def __init__(self, rig, masks, dilate_px=DILATE_PX):
        kernel = np.ones((2 * dilate_px + 1,) * 2, np.uint8)
        self.cameras = list(rig)
        self.masks = [cv2.dilate(np.asarray(m, np.uint8), kernel) > 0 for m in masks]
        if len(self.masks) != len(self.cameras):
            raise ValueError(f"{len(self.masks)} masks for {len(self.cameras)} cameras")

    def lookup(self, points):
        """(N, C) bools ``hit`` (inside camera c's dilated silhouette) and ``seen`` (in front
        of camera c and inside its image) for world points (N, 3)."""
        pairs = [self.lookup_camera(c, points) for c in range(len(self.cameras))]
        return (np.stack([h for h, _ in pairs], axis=1).reshape(len(points), -1),
                np.stack([s for _, s in pairs], axis=1).reshape(len(points), -1))

    def lookup_camera(self, c, points):
        """:meth:`lookup` for camera ``c`` alone: (N,) bools ``hit`` and ``seen``."""
        camera, mask = self.cameras[c], self.masks[c]
        depth = camera.world_to_camera(points)[:, 2]
        u, v = np.round(camera.project(points)).astype(np.int64).T
        h, w = mask.shape
        seen = (depth > 0) & (u >= 0) & (u < w) & (v >= 0) & (v < h)
        hit = np.zeros(len(points), bool)
        hit[seen] = mask[v[seen], u[seen]]
        return hit, seen

    def hits(self, points):
        """(..., C) bool: the world point (..., 3) projects inside camera c's silhouette;
        False behind the camera or outside its image."""
        points = np.asarray(points, np.float64)
        hit, _ = self.lookup(points.reshape(-1, 3))
        return hit.reshape(*points.shape[:-1], len(self.cameras))

    def consistent(self, points):
        """(...,) bool for world points (..., 3), metres: inside the silhouette of every
        camera that sees them."""
        points = np.asarray(points, np.float64)
        hit, seen = self.lookup(points.reshape(-1, 3))
        return (hit | ~seen).all(axis=1).reshape(points.shape[:-1])


def visual_hull(rig, masks, centre=None, voxel=VOXEL, half_extent=HALF_EXTENT, coarse=COARSE):
    """Voxel centres (N, 3) of the silhouettes' visual hull around ``centre`` (metres).

    A voxel is kept when it is inside the (dilated) silhouette of every camera that sees it
    and at least ``max(2, C - 1)`` cameras see it. The cameras are applied one after another
    to the voxels still alive: one that a camera sees outside its silhouette can never be
    kept, so it is not projected into the others (the same hull as testing every voxel in
    every camera, a few times faster).

    Before that, cells of ``coarse`` x ``coarse`` x ``coarse`` voxels are ruled out whole
    where a camera sees all of them outside its silhouette (:func:`_coarse_cells`, one
    projection per cell); only the voxels of the other cells are tested one by one. The
    rule-out is conservative, so the hull is exactly the voxel-by-voxel one (tested), in grid
    order; ``coarse=1`` skips it."""
    centre = triangulate_centroids(rig, masks) if centre is None else np.asarray(centre)
    axis = np.arange(-half_extent, half_extent + 1e-9, voxel)
    test = SilhouetteTest(rig, masks)
    n = len(axis)
    if coarse > 1:
        alive = _coarse_cells(test, axis, centre, int(coarse))
    else:
        alive = np.arange(n**3)
    i, j, k = np.unravel_index(alive, (n, n, n))
    grid = np.stack([axis[i], axis[j], axis[k]], axis=-1) + centre
    alive = np.arange(len(grid))
    seen_count = np.zeros(len(grid), np.int64)
    for c in range(len(test.cameras)):
        hit, seen = test.lookup_camera(c, grid[alive])
        seen_count[alive] += seen
        alive = alive[hit | ~seen]
    keep = alive[seen_count[alive] >= max(2, len(masks) - 1)]
    return grid[keep]


def _coarse_cells(test, axis, centre, coarse):
    """Flat indices (sorted) into the ``len(axis)**3`` voxel grid of the voxels that no
    camera rules out by cell: for a cell of up to ``coarse**3`` voxels, a camera rules out
    all of them when every one is in front of it, inside its image and at least a pixel off
    its dilated silhouette. That is decided from the cell's centre: the voxel centres lie
    within ``rho`` (the half-diagonal) of it, so their pixels lie within ``r`` of its pixel,
    ``r = stretch * rho * sqrt(1 + t^2) / (z - rho)`` (the pinhole Jacobian's bound over the
    ball, ``t`` the largest normalised radius there; ``stretch`` bounds lens distortion and
    K, :func:`_pixel_stretch`), plus a pixel of rounding each way."""
    n = len(axis)
    blocks = np.arange(0, n, coarse)
    lo, hi = axis[blocks], axis[np.minimum(blocks + coarse - 1, n - 1)]
    mid, half = 0.5 * (lo + hi), 0.5 * (hi - lo)
    nb = len(blocks)
    b = np.stack(np.meshgrid(*(np.arange(nb),) * 3, indexing="ij"), -1).reshape(-1, 3)
    cells = mid[b] + centre
    rho = np.linalg.norm(half[b], axis=1)
    alive = np.arange(len(cells))
    for camera, mask in zip(test.cameras, test.masks):
        h, w = mask.shape
        distance = cv2.distanceTransform((~mask).astype(np.uint8), cv2.DIST_L2,
                                         cv2.DIST_MASK_PRECISE)
        cam = camera.world_to_camera(cells[alive])
        z, r_ball = cam[:, 2], rho[alive]
        near = z - r_ball
        front = near > 1e-6
        t = (np.hypot(cam[:, 0], cam[:, 1]) + r_ball) / np.where(front, near, 1.0)
        r = _pixel_stretch(camera) * r_ball * np.sqrt(1.0 + t * t) / np.where(front, near, 1.0)
        r += 1.5  # the rounding of the voxels' and the centre's pixels
        u, v = camera.project(cells[alive]).T
        inside = front & (u - r >= 0) & (u + r <= w - 1) & (v - r >= 0) & (v + r <= h - 1)
        ui = np.clip(np.round(u), 0, w - 1).astype(np.int64)
        vi = np.clip(np.round(v), 0, h - 1).astype(np.int64)
        out = inside & (distance[vi, ui] > r)
        alive = alive[~out]
    # the voxels of the remaining cells, as flat grid indices in grid order
    offsets = np.arange(coarse)
    voxels = b[alive][:, :, None] * coarse + offsets  # (M, 3, coarse) voxel indices per axis
    ii = voxels[:, 0, :, None, None]
    jj = voxels[:, 1, None, :, None]
    kk = voxels[:, 2, None, None, :]
    valid = (ii < n) & (jj < n) & (kk < n)
    flat = (ii * n + jj) * n + kk
    return np.sort(np.broadcast_to(flat, valid.shape)[valid])


def _pixel_stretch(camera, samples=24, safety=1.25):
    """A bound on how far pixels move per unit of normalised image coordinates (X/Z, Y/Z)
    anywhere in the image: the largest spectral norm of the Jacobian of K and the lens
    distortion, over a ``samples`` x ``samples`` grid of the image, times ``safety`` for the
    places between the samples."""
    key = (camera.name, camera.size, camera.K.tobytes(), np.asarray(camera.dist).tobytes())
    if key in _STRETCH:
        return _STRETCH[key]
    w, h = camera.size
    uv = np.stack(np.meshgrid(np.linspace(0, w - 1, samples), np.linspace(0, h - 1, samples)),
                  -1).reshape(-1, 2)
    xy = cv2.undistortPoints(uv.reshape(-1, 1, 2), camera.K, camera.dist).reshape(-1, 2)
    step = 1e-6

    def pixels(q):  # normalised -> distorted pixels, through the camera's own projection
        cam = np.c_[q, np.ones(len(q))]
        return camera.project((cam - camera.t) @ camera.R)

    base = pixels(xy)
    jac = np.stack([(pixels(xy + [step, 0.0]) - base) / step,
                    (pixels(xy + [0.0, step]) - base) / step], axis=-1)  # (N, 2, 2)
    stretch = safety * float(np.linalg.norm(jac, ord=2, axis=(1, 2)).max())
    _STRETCH[key] = stretch
    return stretch


_STRETCH = {}  # camera -> _pixel_stretch


def largest_component(points, voxel=VOXEL):
    """The points (M, 3) of the largest 26-connected part of voxel centres ``points`` (N, 3)
    on a grid of side ``voxel`` (:func:`scipy.ndimage.label`), in their order."""
    points = np.asarray(points, float)
    if len(points) == 0:
        return points
    label = _labels(points, voxel)
    return points[label == np.argmax(np.bincount(label)[1:]) + 1]


def nearest_component(points, centre, voxel=VOXEL):
    """The points (M, 3) of the 26-connected part of voxel centres ``points`` (N, 3) on a
    grid of side ``voxel`` that holds the point nearest ``centre`` (3,), in their order."""
    points = np.asarray(points, float)
    if len(points) == 0:
        return points
    label = _labels(points, voxel)
    return points[label == label[np.argmin(np.linalg.norm(points - centre, axis=1))]]


def _labels(points, voxel):
    """Connected-part label (N,) of each voxel centre (:func:`scipy.ndimage.label`)."""
    index = np.rint((points - points.min(axis=0)) / voxel).astype(np.int64)
    grid = np.zeros(index.max(axis=0) + 1, bool)
    grid[tuple(index.T)] = True
    labels, _ = ndimage.label(grid, structure=np.ones((3, 3, 3), bool))
    return labels[tuple(index.T)]


def root_bounds(rig, masks, shape, up=(0.0, 0.0, 1.0), legs=False):
    """Root location search box from the silhouettes (module docstring).

    Parameters
    ----------
    rig : glpose.calibration.Rig
    masks : list of (h, w) bool, in rig order, at the cameras' resolution
    shape : glpose.shape.SubjectShape
    up : (3,) world up
    legs : bool
        The silhouettes show the legs too (the seated body): their centroid says nothing
        about the waist's height, and only the head top's band is used.

    Returns
    -------
    low, high : (3,) float64
        Corners of an axis-aligned world box (metres) that contains the root.
    """
    up = np.asarray(up, float) / np.linalg.norm(up)
    centre = triangulate_centroids(rig, masks)
    hull = nearest_component(visual_hull(rig, masks, centre), centre)
    if len(hull) < 10:
        raise ValueError("the silhouettes do not intersect in 3-D: check the calibration, its "
                         "units and the masks' camera names")
    height = hull @ up
    H = shape.torso_length + shape.neck_length + shape.head_height
    top = height.max()
    z_lo, z_hi = top - H - HEIGHT_SLACK, top - H + HEIGHT_SLACK
    if not legs:  # where the centroid puts the waist: a raised hand or a deep bend
        c = centre @ up
        z_lo, z_hi = min(z_lo, c - CENTROID_HEIGHT[1] * H), max(z_hi, c - CENTROID_HEIGHT[0] * H)
    band = (height >= z_lo) & (height <= z_hi - HEIGHT_SLACK + 0.3)  # the lower torso
    footprint = hull[band] if band.sum() >= 5 else hull
    # horizontal extent of the footprint, height band along up; combine in world axes
    flat = footprint - np.outer(footprint @ up, up)
    c_flat = centre - (centre @ up) * up
    lo_h = np.maximum(flat.min(0) - MARGIN, c_flat - CENTROID_RADIUS)
    hi_h = np.minimum(flat.max(0) + MARGIN, c_flat + CENTROID_RADIUS)
    return _world_box(lo_h, hi_h, z_lo, z_hi, up)


def _world_box(lo_flat, hi_flat, z_lo, z_hi, up):
    """The world-axis box (low, high) around (the box ``lo_flat``..``hi_flat`` flattened
    across unit ``up``) x (the band ``z_lo``..``z_hi`` along it)."""
    corners = np.array(list(itertools.product(*zip(lo_flat, hi_flat))))  # 8 x 3
    corners -= np.outer(corners @ up, up)
    corners = np.concatenate([corners + z_lo * up, corners + z_hi * up])
    return corners.min(0), corners.max(0)


def hips_box(hips, shape, up=(0.0, 0.0, 1.0)):
    """World box (low, high) that holds the root given the person's hip centre (3,), metres
    (:meth:`glpose.keypoints.Keypoints.hip_centre`). The root (waist) lies ``hip_drop`` above
    the hip joints along a torso that may lean any way but not hang below the hips: the box
    reaches ``hip_drop +`` :data:`HIPS_MARGIN` across ``up`` and from :data:`HIPS_MARGIN`
    below the hips to that much above them along it. :func:`glpose.pipeline.search_bounds`
    joins it to :func:`root_bounds`' box: the head top's band misses the root of a seated
    body whose torso bends far forward or whose hand is raised above the head (the seated
    body has no centroid fallback), and the hips say where the root is whatever the arms
    and the torso do."""
    up = np.asarray(up, float) / np.linalg.norm(up)
    hips = np.asarray(hips, np.float64)
    reach = shape.hip_drop + HIPS_MARGIN
    flat, height = hips - (hips @ up) * up, hips @ up
    return _world_box(flat - reach, flat + reach, height - HIPS_MARGIN, height + reach, up)


def crop_to_upper_body(rig, masks, shape, up=(0.0, 0.0, 1.0), below=0.12, voxel=VOXEL):
    """Remove silhouette pixels explained only by the hull below the waist (legs, chair).

    The body model ends at the waist, real silhouettes do not. The highest point of the visual
    hull's largest connected part is taken as the head top; its voxels higher than ``top - H -
    below`` (``H`` = torso + neck + head, the root height band's lower edge) are splatted back
    into every camera, and the silhouette is kept only where that splat (dilated by a voxel)
    covers it. Pixels where the legs or chair are seen *through* the upper body stay, as they
    must.

    Returns
    -------
    list of (h, w) bool, and the cut height (metres along up)
    """
    up = np.asarray(up, float) / np.linalg.norm(up)
    hull = largest_component(visual_hull(rig, masks, voxel=voxel), voxel)
    if len(hull) < 10:
        return [np.asarray(m, bool) for m in masks], None
    height = hull @ up
    cut = height.max() - (shape.torso_length + shape.neck_length + shape.head_height) - below
    keep = hull[height >= cut]
    out = [np.asarray(mask, bool) & splat(camera, keep, voxel, np.asarray(mask).shape)
           for camera, mask in zip(rig, masks)]
    return out, float(cut)


def splat(camera, points, radius, shape, max_px=50):
    """Pixels (h, w) bool of ``shape`` covered by disks at the projections of ``points``
    (N, 3), metres: each of ``radius`` metres at its depth (at least 1, at most ``max_px``
    pixels); points behind the camera or outside the image are skipped."""
    h, w = shape
    roi = np.zeros((h, w), bool)
    uv = np.round(camera.project(points)).astype(np.int64)
    depth = camera.world_to_camera(points)[:, 2]
    px = np.clip(np.ceil(camera.K[0, 0] * radius / np.maximum(depth, 1e-3)), 1, max_px)
    ok = (depth > 0) & (uv[:, 0] >= 0) & (uv[:, 0] < w) & (uv[:, 1] >= 0) & (uv[:, 1] < h)
    uv, px = uv[ok], px[ok].astype(int)
    for r in np.unique(px):
        u, v = uv[px == r].T
        if r > SPLAT_DILATE_MAX_PX:  # few large disks: drawn one by one
            one = np.zeros((h, w), np.uint8)
            for x, y in zip(u, v):
                cv2.circle(one, (int(x), int(y)), int(r), 1, -1)
            roi |= one > 0
            continue
        centres = np.zeros((h, w), np.uint8)  # many small disks: the centres dilated by one
        centres[v, u] = 1
        disk = np.zeros((2 * r + 1, 2 * r + 1), np.uint8)
        cv2.circle(disk, (int(r), int(r)), int(r), 1, -1)  # the disk cv2.circle would fill
        roi |= cv2.dilate(centres, disk, borderType=cv2.BORDER_CONSTANT, borderValue=0) > 0
    return roi
