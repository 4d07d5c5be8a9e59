"""A short synthetic mask sequence for the track tests: no test of its own."""

import numpy as np

from glpose.body import BodyModel
from glpose.calibration import load_rig
from glpose.evaluator import Evaluator
from glpose.resources import asset_path
from glpose.segment import save_masks
from glpose.skeleton import DOF_NAMES, Pose


def save_truth_sequence(ctx, folder, step=1):
    """Two frames of masks of the studio rig's seated ground-truth pose, the second with the
    right elbow bent 5 degrees more, written as :func:`glpose.segment.save_masks` lays them
    out (frames 0 and ``step``) into ``folder``. Returns ``(rig, model, truth pose)``."""
    rig = load_rig(asset_path("rigs", "studio.toml"))
    model = BodyModel(up=rig.up, max_level=2)
    truth = Pose.load(asset_path("poses", "seated_ground_truth.json")).vector
    frames = np.repeat(truth[None], 2, axis=0)
    frames[1, DOF_NAMES.index("alpha7")] += np.radians(5)
    with Evaluator(model, rig, ctx=ctx) as ev:
        masks = ev.render_masks(frames)
    for k in range(2):
        save_masks(folder, step * k, {c.name: masks[k, i, : c.height, : c.width]
                                      for i, c in enumerate(rig)})
    return rig, model, truth
