"""An independent CPU rasteriser for the GL tests: pixel-centre sampling of triangles projected
with :meth:`glpose.camera.Camera.project_pinhole` (no GL, no shared code with the evaluator).

A pixel (u, v) (OpenCV: centre at integer coordinates) is covered when its centre lies inside
or on the edge of some projected triangle; no top-left rule, so pixels whose centres lie
exactly on an edge may differ from GL. Callers compare up to the silhouette boundary.
"""

import numpy as np


def rasterize(points, triangles, size):
    """Silhouette of triangles given in pixel coordinates.

    Parameters
    ----------
    points : (K, 2) float
        Projected vertices (u, v), OpenCV pixels.
    triangles : (F, 3) int
    size : (2,) int
        Image (width, height).

    Returns
    -------
    (height, width) bool
    """
    w, h = size
    mask = np.zeros((h, w), bool)
    tri = points[triangles]  # F x 3 x 2
    lo = np.clip(np.ceil(tri.min(axis=1)), 0, [w - 1, h - 1]).astype(int)
    hi = np.clip(np.floor(tri.max(axis=1)), 0, [w - 1, h - 1]).astype(int)
    keep = np.all(hi >= lo, axis=1) & np.all(tri.max(axis=1) >= 0, axis=1) \
        & np.all(tri.min(axis=1) <= [w - 1, h - 1], axis=1)
    for (a, b, c), (x0, y0), (x1, y1) in zip(tri[keep], lo[keep], hi[keep]):
        if abs(_edge(a, b, c[None])[0]) < 1e-12:  # degenerate (collapsed parts): no area
            continue
        xs, ys = np.meshgrid(np.arange(x0, x1 + 1), np.arange(y0, y1 + 1))
        p = np.stack([xs, ys], axis=-1).astype(float)
        d0 = _edge(b, c, p)
        d1 = _edge(c, a, p)
        d2 = _edge(a, b, p)
        inside = ((d0 >= 0) & (d1 >= 0) & (d2 >= 0)) | ((d0 <= 0) & (d1 <= 0) & (d2 <= 0))
        mask[ys[inside], xs[inside]] = True
    return mask


def _edge(a, b, p):
    return (b[0] - a[0]) * (p[..., 1] - a[1]) - (b[1] - a[1]) * (p[..., 0] - a[0])


def silhouette(camera, vertices, triangles):
    """CPU silhouette of a posed mesh in one camera: (height, width) bool, OpenCV rows."""
    cam_z = camera.world_to_camera(vertices)[:, 2]
    if np.any(cam_z <= 0.05):
        raise ValueError("the CPU rasteriser does not clip: keep the mesh in front of the camera")
    return rasterize(camera.project_pinhole(vertices), triangles, camera.size)


def edge_distance(points, triangles, pixels):
    """Distance (pixels) from each pixel centre (n, 2) (u, v) to the nearest triangle edge."""
    edges = np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]])
    a, b = points[edges[:, 0]], points[edges[:, 1]]
    ab = b - a
    length2 = np.maximum((ab * ab).sum(axis=1), 1e-18)
    out = np.empty(len(pixels))
    for i, p in enumerate(np.asarray(pixels, float)):
        t = np.clip(((p - a) * ab).sum(axis=1) / length2, 0.0, 1.0)
        out[i] = np.sqrt((((a + t[:, None] * ab) - p) ** 2).sum(axis=1).min())
    return out


def boundary(mask):
    """Pixels of ``mask`` or its complement that touch the other (4-neighbourhood)."""
    m = np.pad(mask, 1, mode="edge")
    differs = np.zeros_like(mask)
    for dy, dx in ((0, 1), (0, -1), (1, 0), (-1, 0)):
        differs |= m[1 + dy : m.shape[0] - 1 + dy, 1 + dx : m.shape[1] - 1 + dx] != mask
    return differs
