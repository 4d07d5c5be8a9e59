"""Synthetic camera images: silhouettes rendered by glpose, and realistic damage for them
(boundary noise, holes and specks).

Used by ``glpose demo``, ``glpose boundary`` and the benchmarks so that a fit is never judged
on the exact silhouettes it renders itself: the images come from the finest skin
(:data:`glpose.body.SYNTHETIC_LEVEL`), the fit draws :data:`glpose.body.DEFAULT_LEVEL`.
"""

import cv2
import numpy as np

from .body import SYNTHETIC_LEVEL
from .evaluator import Evaluator


def camera_images(model, rig, poses, ctx=None):
    """Clean silhouettes of poses seen by every camera, at full resolution.

    Parameters
    ----------
    model : glpose.body.BodyModel
        With ``max_level >= SYNTHETIC_LEVEL``.
    rig : glpose.calibration.Rig or sequence of Camera
    poses : (P, D) or (D,) array_like
    ctx : moderngl.Context, optional

    Returns
    -------
    list (P) of list (C) of (h, w) bool
        One mask per pose and camera, the camera's own image size.
    """
    with Evaluator(model, rig, level=SYNTHETIC_LEVEL, scale=1.0, ctx=ctx) as ev:
        rendered = ev.render_masks(np.atleast_2d(poses))
    return [[m[: c.height, : c.width] for m, c in zip(frame, rig)] for frame in rendered]


def damage_mask(mask, rng, boundary_noise=1.5, holes=3, specks=6, hole_radius=(2, 5),
                speck_radius=(1, 4)):
    """A damaged copy of a binary mask.

    Parameters
    ----------
    mask : (h, w) bool
    rng : numpy.random.Generator
    boundary_noise : float
        Standard deviation (pixels) of the smooth random displacement of the boundary; 0 = none.
    holes, specks : int
        Number of random discs cleared inside / set outside the silhouette.
    hole_radius, speck_radius : (int, int)
        Radius ranges, pixels.

    Returns
    -------
    (h, w) bool
    """
    mask = np.asarray(mask, bool)
    h, w = mask.shape
    out = mask.copy()
    if boundary_noise > 0:
        # signed distance to the boundary, perturbed by smooth noise of the given amplitude
        inside = cv2.distanceTransform(mask.astype(np.uint8), cv2.DIST_L2, 3)
        outside = cv2.distanceTransform((~mask).astype(np.uint8), cv2.DIST_L2, 3)
        sdf = inside - outside
        noise = cv2.GaussianBlur(rng.standard_normal((h, w)).astype(np.float32), (0, 0), 4.0)
        noise *= boundary_noise / max(float(noise.std()), 1e-6)
        out = sdf + noise > 0.5
    ys, xs = np.nonzero(mask)
    canvas = out.astype(np.uint8)
    for _ in range(holes if len(ys) else 0):
        i = rng.integers(len(ys))
        cv2.circle(canvas, (int(xs[i]), int(ys[i])),
                   int(rng.integers(*hole_radius, endpoint=True)), 0, -1)
    oys, oxs = np.nonzero(~mask)
    for _ in range(specks if len(oys) else 0):
        i = rng.integers(len(oys))
        cv2.circle(canvas, (int(oxs[i]), int(oys[i])),
                   int(rng.integers(*speck_radius, endpoint=True)), 1, -1)
    return canvas.astype(bool)
