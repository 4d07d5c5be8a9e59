"""2-D body keypoints as a second cue beside the silhouettes (beyond the paper).

Silhouettes do not place a limb that lies over the body or inside silhouette the model cannot
explain (the Utrecht recording's horse-mask head and chair: ``docs/ARCHITECTURE.md``, "Real
footage against a hand reference"); a 2-D keypoint detector does. glpose does not run one: any
detector that writes OpenPose JSON serves (OpenPose, Pose2Sim's RTMPose, MMPose;
``tools/detect_keypoints.py`` runs MediaPipe Pose in an environment of its own). This module
reads those files, maps each detection into the fit's pinhole cameras and scores poses
against them.

Files (:func:`keypoint_files`): ``DIR/<camera>/`` (or ``DIR/<camera>_json/``, Pose2Sim's
layout) holds one ``*_keypoints.json`` per frame, the frame number being the last run of
digits before ``_keypoints.json`` (OpenPose's ``<video>_000000000123_keypoints.json``).
Each file is OpenPose's ``{"people": [{"pose_keypoints_2d": [x, y, c, ...]}]}``; the layout
is told by the count of points: 25 is BODY_25, 17 is COCO-17 (RTMPose, MMPose, YOLO-pose).
Of several people the one with the highest total confidence is taken (one subject per
recording). Coordinates are pixels of the recorded (distorted) image, OpenCV's convention
(the centre of the top-left pixel is (0, 0)); ``c`` is the detector's confidence in [0, 1]
and points below :data:`MIN_CONFIDENCE` are not used.

The cost (:meth:`Keypoints.cost`): for each camera and each used keypoint, the distance in
pixels between the detection and the model joint's projection, times the joint's depth over
the focal length (so about the distance at the person, in metres, whatever the camera's
resolution), through the robust function ``rho(d) = log(1 + d^2 / sigma^2)`` (Cauchy,
:data:`KEYPOINT_SIGMA`) with ``d`` capped at :data:`KEYPOINT_CAP` sigmas (:func:`robust`):
a detection far off, or a left and right swapped, costs at most ``log 101`` times its
confidence and does not drag the fit further, while a limb well away from its detections
still feels their pull (a bounded Geman-McClure ``d^2 / (d^2 + sigma^2)``, measured first,
left a limb that had gone 0.9 m astray with no pull back: ``docs/ARCHITECTURE.md``, "2-D
keypoints"). Per camera the confidence-weighted mean, or, where less, the mean with the
person's left and right labels swapped plus :data:`KEYPOINT_SWAP_COST` (detectors swap them,
in back views most); summed over the cameras like eq. 9's per-camera terms, and weighted by
:attr:`Keypoints.weight` (:data:`KEYPOINT_WEIGHT`) in :class:`glpose.fitting.Fitter`.
"""

import json
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .errors import InputError

# The glpose joints a detector's keypoints stand for, in this order throughout
KEYPOINT_JOINTS = ("l_shoulder", "r_shoulder", "l_elbow", "r_elbow", "l_wrist", "r_wrist",
                   "l_hip", "r_hip", "l_knee", "r_knee", "l_ankle", "r_ankle")
# Each KEYPOINT_JOINTS entry's other side (l_ <-> r_)
MIRROR = [KEYPOINT_JOINTS.index(("r_" + j[2:]) if j.startswith("l_") else "l_" + j[2:])
          for j in KEYPOINT_JOINTS]
# The part whose bone ends at each keypoint's joint: the keypoint counts in a stage only
# where that part is visible (the hierarchical stages hide the parts not yet fitted)
KEYPOINT_PART = {"l_shoulder": "torso", "r_shoulder": "torso",
                 "l_elbow": "left_upper_arm", "r_elbow": "right_upper_arm",
                 "l_wrist": "left_lower_arm", "r_wrist": "right_lower_arm",
                 "l_hip": "torso", "r_hip": "torso", "l_knee": "left_thigh",
                 "r_knee": "right_thigh", "l_ankle": "left_shank", "r_ankle": "right_shank"}
# Layouts by point count: each KEYPOINT_JOINTS entry's index in the detector's list
LAYOUTS = {
    25: ("BODY_25", (5, 2, 6, 3, 7, 4, 12, 9, 13, 10, 14, 11)),
    17: ("COCO-17", (5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16)),
}
MIN_CONFIDENCE = 0.3  # keypoints below this confidence are not used
KEYPOINT_SIGMA = 0.06  # metres at the person: rho's scale (a detection this far off costs
# log 2, about 0.69) ...
KEYPOINT_CAP = 10.0  # ... and no detection costs more than one this many sigmas off (log 101)
# A view whose detections fit with the person's left and right swapped costs what they cost
# swapped plus this (about rho of 1.3 sigmas on every joint): a detector that swaps them in a
# few views pulls the fit no further than that
KEYPOINT_SWAP_COST = 1.0
KEYPOINT_WEIGHT = 0.1  # the keypoint term's weight beside the silhouette cost (Fitter)
HIPS_TOLERANCE = 0.10  # metres at the person: a view agrees with a hip centre this close
_FRAME = re.compile(r"(\d+)_keypoints\.json$")


def read_openpose(path):
    """One OpenPose JSON file -> (len(KEYPOINT_JOINTS), 3) float64 ``(x, y, confidence)``,
    confidence 0 where the file has no person; errors name the file."""
    path = Path(path)
    try:
        data = json.loads(path.read_text())
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise InputError(f"cannot be read as OpenPose JSON ({exc})", path) from None
    people = data.get("people") if isinstance(data, dict) else None
    if not isinstance(people, list):
        raise InputError('has no "people" list (OpenPose JSON expected)', path)
    best, best_score = np.zeros((len(KEYPOINT_JOINTS), 3)), -1.0
    for k, person in enumerate(people):
        flat = person.get("pose_keypoints_2d") if isinstance(person, dict) else None
        try:
            points = np.asarray(flat, dtype=np.float64).reshape(-1, 3)
        except (TypeError, ValueError):
            raise InputError(f'person {k}: "pose_keypoints_2d" is not a list of (x, y, c) '
                             "numbers", path) from None
        if len(points) not in LAYOUTS:
            raise InputError(f"person {k}: {len(points)} keypoints; known layouts have "
                             + ", ".join(f"{n} ({LAYOUTS[n][0]})" for n in LAYOUTS), path)
        if not np.all(np.isfinite(points)):
            raise InputError(f"person {k}: keypoints that are not finite numbers", path)
        chosen = points[list(LAYOUTS[len(points)][1])]
        if chosen[:, 2].sum() > best_score:
            best, best_score = chosen, chosen[:, 2].sum()
    best = best.copy()
    best[:, 2] = np.clip(best[:, 2], 0.0, 1.0)
    return best


def _camera_folder(folder, name):
    """A camera's keypoint folder in ``folder``: ``<name>/``, else Pose2Sim's ``<name>_json/``,
    else None."""
    for sub in (folder / name, folder / f"{name}_json"):
        if sub.is_dir():
            return sub
    return None


def _keypoint_folder(folder):
    """``folder`` as a Path; an error naming it where it is not a folder."""
    folder = Path(folder)
    if not folder.is_dir():
        raise InputError("is not a folder of keypoint files", folder)
    return folder


def keypoint_files(folder, rig):
    """``{camera name: {frame: path}}`` of a keypoint folder (module docstring) for the rig's
    cameras; a camera without a folder is left out, and a folder holding none of them is an
    error."""
    folder = _keypoint_folder(folder)
    out = {}
    for cam in rig:
        sub = _camera_folder(folder, cam.name)
        if sub is not None:
            files = {}
            for p in sorted(sub.glob("*_keypoints.json")):
                m = _FRAME.search(p.name)
                if m is not None:
                    files.setdefault(int(m.group(1)), p)
            out[cam.name] = files
    if not out:
        raise InputError("holds no keypoint folder of the rig's cameras (expected "
                         f"<camera>/ or <camera>_json/ for {', '.join(rig.names)})", folder)
    return out


def robust(d, sigma=KEYPOINT_SIGMA):
    """``rho`` of distances ``d`` (metres at the person, inf for a joint behind the camera):
    Cauchy's ``log(1 + d^2 / sigma^2)``, with ``d`` capped at :data:`KEYPOINT_CAP` sigmas."""
    d = np.minimum(np.asarray(d, dtype=np.float64), KEYPOINT_CAP * sigma)
    return np.log1p((d / sigma) ** 2)


def one_frame_keypoints(folder, rig):
    """``{camera: (J, 3)}`` of one frame (``glpose fit``): per camera
    ``folder/<camera>_keypoints.json``, else the one ``*_keypoints.json`` of
    ``folder/<camera>/`` (or ``<camera>_json/``); a camera with neither is left out, a
    camera folder holding several files is an error, and so is a folder with none for any
    camera."""
    folder = _keypoint_folder(folder)
    out = {}
    for cam in rig:
        direct = folder / f"{cam.name}_keypoints.json"
        if direct.is_file():
            out[cam.name] = read_openpose(direct)
            continue
        sub = _camera_folder(folder, cam.name)
        files = sorted(sub.glob("*_keypoints.json")) if sub is not None else []
        if len(files) > 1:
            raise InputError(f"holds {len(files)} keypoint files; fitting one frame takes one "
                             "per camera", sub)
        if files:
            out[cam.name] = read_openpose(files[0])
    if not out:
        raise InputError("holds no keypoint file for the rig's cameras (expected "
                         f"<camera>_keypoints.json or <camera>/ for {', '.join(rig.names)})",
                         folder)
    return out


class KeypointSource:
    """The keypoint files of a recording, read frame by frame (:meth:`frame`)."""

    def __init__(self, folder, rig):
        self.folder, self.rig = Path(folder), rig
        self.files = keypoint_files(folder, rig)

    def missing(self, indices):
        """The frames of ``indices`` without a file in any camera."""
        return [i for i in indices if not any(i in f for f in self.files.values())]

    def paths(self, indices):
        """Every file of the frames ``indices``, camera by camera (for the inputs digest)."""
        return [f[i] for f in self.files.values() for i in indices if i in f]

    def frame(self, index):
        """``{camera name: (J, 3)}`` of the recorded images for one frame (cameras without
        a file for it left out)."""
        return {c: read_openpose(f[index]) for c, f in self.files.items() if index in f}


@dataclass
class Keypoints:
    """One frame's detections in a rig's pinhole cameras.

    Attributes
    ----------
    rig : glpose.calibration.Rig
        The pinhole cameras (no distortion) the points belong to, at their own resolution.
    points : (C, J, 3) float64
        ``(x, y, confidence)`` per camera (rig order) and :data:`KEYPOINT_JOINTS` entry;
        confidence 0 where there is no usable detection.
    weight : float
        The keypoint term's weight beside the silhouette cost in every fit that uses them
        (default :data:`KEYPOINT_WEIGHT`; ``track --keypoint-weight``).
    """

    rig: object
    points: np.ndarray
    weight: float = KEYPOINT_WEIGHT

    @classmethod
    def from_recorded(cls, detections, preparation, weight=KEYPOINT_WEIGHT):
        """Map ``{camera: (J, 3)}`` of the recorded images (:meth:`KeypointSource.frame`)
        into the pinhole cameras of a :class:`glpose.pipeline.MaskPreparation` (its
        undistorters; a point outside the lens model's valid image is dropped)."""
        rig = preparation.rig
        points = np.zeros((len(rig), len(KEYPOINT_JOINTS), 3))
        for i, cam in enumerate(rig):
            found = detections.get(cam.name)
            if found is None:
                continue
            und = preparation.undistorters[cam.name]
            xy = und.points(found[:, :2])
            conf = np.where(found[:, 2] >= MIN_CONFIDENCE, found[:, 2], 0.0)
            inside = ((xy[:, 0] >= -0.5) & (xy[:, 0] <= cam.width - 0.5)
                      & (xy[:, 1] >= -0.5) & (xy[:, 1] <= cam.height - 0.5))
            points[i, :, :2] = xy
            points[i, :, 2] = np.where(inside & np.all(np.isfinite(xy), axis=1), conf, 0.0)
        return cls(rig, points, float(weight))

    @property
    def used(self):
        """How many keypoints the cost uses (confidence above 0), over all cameras."""
        return int(np.count_nonzero(self.points[..., 2]))

    def cost(self, joints, counted, sigma=KEYPOINT_SIGMA):
        """The keypoint term (module docstring) of posed joints.

        Parameters
        ----------
        joints : (P, J, 3) float
            World positions of :data:`KEYPOINT_JOINTS` (NaN where the model has no such
            joint), metres.
        counted : (P, J) bool
            Which joints count for each pose (their part is visible in the stage).

        Returns
        -------
        (P,) float64
            The sum over cameras of each camera's confidence-weighted mean ``rho``.
        """
        joints = np.asarray(joints, dtype=np.float64)
        out = np.zeros(len(joints))
        for i, cam in enumerate(self.rig):
            depth = cam.world_to_camera(joints)[..., 2]
            uv = cam.project_pinhole(joints)
            f = 0.5 * (cam.K[0, 0] + cam.K[1, 1])
            means = []
            for order in (slice(None), MIRROR):  # the labels as detected, and swapped
                found = self.points[i, order]
                conf = found[:, 2][None] * counted
                total = conf.sum(axis=1)
                d = np.linalg.norm(uv - found[None, :, :2], axis=-1) * np.abs(depth) / f
                rho = np.where(conf > 0, robust(np.where(depth > 0, d, np.inf), sigma), 0.0)
                means.append(np.divide((conf * rho).sum(axis=1), total,
                                       out=np.zeros_like(total), where=total > 0))
            out += np.minimum(means[0], means[1] + KEYPOINT_SWAP_COST)
        return out

    def hip_centre(self, test=None, tolerance=HIPS_TOLERANCE):
        """The midpoint of the person's hips triangulated from the detections (3,), metres, or
        None where no two views agree on it.

        Each camera that detects both hips gives their 2-D midpoint (left and right swapped
        alike). Every pair of those views is triangulated (DLT); a candidate counts the views
        whose midpoint it reprojects to within ``tolerance`` at the person (pixels times depth
        over focal length, as :meth:`cost` measures), and is ruled out behind a camera of its
        pair or, given ``test`` (a :class:`glpose.hull.SilhouetteTest`), outside the
        silhouettes. The candidate agreed by the most views (then the smallest mean error)
        wins, and its agreeing views are triangulated together: a detection anywhere in the
        image leaves its own pairs' rays apart and agrees with no candidate."""
        hips = [KEYPOINT_JOINTS.index("l_hip"), KEYPOINT_JOINTS.index("r_hip")]
        views = [(cam, self.points[i, hips, :2].mean(axis=0)) for i, cam in enumerate(self.rig)
                 if np.all(self.points[i, hips, 2] > 0)]

        def dlt(chosen):
            rows = [views[v][1][k] * P[2] - P[k] for v in chosen
                    for P in (views[v][0].projection_matrix(),) for k in (0, 1)]
            X = np.linalg.svd(np.array(rows))[2][-1]
            return None if abs(X[3]) < 1e-12 else X[:3] / X[3]

        def errors(X):  # (V,) metres at the person; inf behind a camera
            out = []
            for cam, uv in views:
                depth = cam.world_to_camera(X)[2]
                f = 0.5 * (cam.K[0, 0] + cam.K[1, 1])
                out.append(np.linalg.norm(cam.project_pinhole(X) - uv) * depth / f
                           if depth > 0 else np.inf)
            return np.array(out)

        best = None
        for a in range(len(views)):
            for b in range(a + 1, len(views)):
                X = dlt((a, b))
                if X is None:
                    continue
                e = errors(X)
                if not np.all(np.isfinite(e[[a, b]])):
                    continue
                if test is not None and not test.consistent(X[None])[0]:
                    continue
                agree = e < tolerance
                key = (int(agree.sum()), -float(e[agree].mean()) if agree.any() else 0.0)
                if agree.sum() >= 2 and (best is None or key > best[0]):
                    best = (key, np.flatnonzero(agree))
        return None if best is None else dlt(best[1])

    def residuals_px(self, joints):
        """Per camera name the mean distance in pixels between the used detections and the
        projections of ``joints`` ((J, 3), one pose), or None where the camera has none."""
        out = {}
        for i, cam in enumerate(self.rig):
            use = self.points[i, :, 2] > 0
            use &= np.all(np.isfinite(joints), axis=1)
            if not use.any():
                out[cam.name] = None
                continue
            uv = cam.project_pinhole(joints[use])
            out[cam.name] = float(np.linalg.norm(uv - self.points[i, use, :2], axis=1).mean())
        return out


def model_keypoint_joints(model, poses):
    """World positions (..., len(KEYPOINT_JOINTS), 3) of the keypoint joints of poses (D,) or
    (P, D), NaN where the model has no such joint (the upper body's hips, knees and ankles)."""
    names = model.skeleton.joint_names
    index = np.array([names.index(j) if j in names else -1 for j in KEYPOINT_JOINTS])
    P = model.joint_positions(np.asarray(poses, dtype=np.float64))
    return np.where((index >= 0)[:, None], P[..., np.maximum(index, 0), :], np.nan)


def keypoint_report(keypoints, model, pose):
    """What a result row says of a frame's keypoints: how many were used, and per camera
    the mean distance in pixels (the camera's own resolution) between them and the fitted
    joints' projections."""
    joints = model_keypoint_joints(model, pose)
    used = (keypoints.points[..., 2] > 0) & np.all(np.isfinite(joints), axis=1)[None]
    return {"used": int(used.sum()), "residual_px": keypoints.residuals_px(joints)}
