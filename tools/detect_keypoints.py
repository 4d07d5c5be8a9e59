"""Detect 2-D body keypoints in each camera's video with MediaPipe Pose and write them as
OpenPose JSON, for ``glpose track --keypoints DIR`` (or ``fit``/``shape``).

    python -m venv kp-env && kp-env/bin/pip install mediapipe==0.10.14
    kp-env/bin/python tools/detect_keypoints.py --video-dir ../shared/data/utrecht \\
        --frames 0:426:5 --out utrecht-keypoints

It runs in an environment of its own: MediaPipe needs ``opencv-contrib-python``, which would
replace the ``opencv-python-headless`` glpose installs (both provide ``cv2``), and its
0.10.14 wheel carries the pose models itself, so nothing is downloaded when it runs
(``mp.solutions.pose``, ``model_complexity=1``; later releases dropped the bundled models).
This script imports nothing of glpose; any detector that writes OpenPose JSON (OpenPose,
Pose2Sim's RTMPose, MMPose) serves as well.

``--video-dir DIR`` reads ``DIR/<camera>/video.*`` for every camera folder (a folder holding a
``video.*``), ``--videos cam1=PATH ...`` names them. Each selected frame's best detection is
written as ``OUT/<camera>/<camera>_<frame, 12 digits>_keypoints.json`` in OpenPose's layout:
``{"version": 1.3, "people": [{"pose_keypoints_2d": [x, y, c] * 25}]}`` in the BODY_25 order,
pixel coordinates of the recorded (distorted) image with OpenCV's convention (the centre of
the top-left pixel is (0, 0)), ``c`` MediaPipe's visibility; the neck and the mid-hip are the
midpoints of the shoulders and the hips, and a frame without a person has ``"people": []``.
An existing file is never overwritten unless ``--overwrite``.
"""

import argparse
import json
import os
import sys
import tempfile
from pathlib import Path

import cv2
import numpy as np

# BODY_25 index -> MediaPipe Pose landmark index (None: derived, see _body25)
BODY25_FROM_MEDIAPIPE = (
    0,      # 0 nose
    None,   # 1 neck: the shoulders' midpoint
    12,     # 2 right shoulder
    14,     # 3 right elbow
    16,     # 4 right wrist
    11,     # 5 left shoulder
    13,     # 6 left elbow
    15,     # 7 left wrist
    None,   # 8 mid hip: the hips' midpoint
    24,     # 9 right hip
    26,     # 10 right knee
    28,     # 11 right ankle
    23,     # 12 left hip
    25,     # 13 left knee
    27,     # 14 left ankle
    5,      # 15 right eye
    2,      # 16 left eye
    8,      # 17 right ear
    7,      # 18 left ear
    31,     # 19 left big toe (MediaPipe's left foot index)
    31,     # 20 left small toe (the same: MediaPipe has one toe point)
    29,     # 21 left heel
    32,     # 22 right big toe
    32,     # 23 right small toe
    30,     # 24 right heel
)


def parse_frames(text):
    """``A:B:C`` (B exclusive, C default 1) or ``A:B`` -> range."""
    parts = [int(p) if p else None for p in text.split(":")]
    if len(parts) not in (2, 3) or parts[0] is None or parts[1] is None:
        raise argparse.ArgumentTypeError(f"--frames {text!r}: expected A:B or A:B:C")
    return range(parts[0], parts[1], parts[2] if len(parts) == 3 and parts[2] else 1)


def find_videos(video_dir):
    out = {}
    for folder in sorted(Path(video_dir).iterdir()):
        if folder.is_dir():
            found = sorted(folder.glob("video.*"))
            if found:
                out[folder.name] = found[0]
    if not out:
        sys.exit(f"{video_dir}: no <camera>/video.* in it")
    return out


def _body25(landmarks, width, height):
    """(25, 3) BODY_25 keypoints of MediaPipe's 33 normalised landmarks."""
    lm = np.array([[p.x * width - 0.5, p.y * height - 0.5, p.visibility] for p in landmarks])
    out = np.zeros((25, 3))
    for k, i in enumerate(BODY25_FROM_MEDIAPIPE):
        if i is not None:
            out[k] = lm[i]
    for k, (a, b) in ((1, (11, 12)), (8, (23, 24))):
        out[k, :2] = (lm[a, :2] + lm[b, :2]) / 2
        out[k, 2] = min(lm[a, 2], lm[b, 2])
    return out


def write_json(path, keypoints, overwrite):
    people = [] if keypoints is None else [
        {"person_id": [-1], "pose_keypoints_2d": [round(float(v), 3) for v in keypoints.ravel()]}]
    text = json.dumps({"version": 1.3, "people": people}) + "\n"
    if path.exists() and not overwrite:
        sys.exit(f"{path}: exists; pass --overwrite to replace it")
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=".kp-")
    with os.fdopen(fd, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    src = p.add_mutually_exclusive_group(required=True)
    src.add_argument("--video-dir", help="DIR/<camera>/video.* per camera")
    src.add_argument("--videos", nargs="+", metavar="CAM=PATH")
    p.add_argument("--frames", type=parse_frames, required=True, help="A:B[:C], B exclusive")
    p.add_argument("--out", required=True, type=Path)
    p.add_argument("--overwrite", action="store_true")
    args = p.parse_args(argv)
    import mediapipe as mp  # the tool's own environment (module docstring)

    videos = find_videos(args.video_dir) if args.video_dir else dict(
        v.split("=", 1) for v in args.videos)
    pose = mp.solutions.pose.Pose(static_image_mode=True, model_complexity=1,
                                  min_detection_confidence=0.1)
    for cam, path in videos.items():
        folder = args.out / cam
        folder.mkdir(parents=True, exist_ok=True)
        cap = cv2.VideoCapture(str(path))
        if not cap.isOpened():
            sys.exit(f"{path}: cannot be read as a video")
        found = 0
        for frame in args.frames:
            cap.set(cv2.CAP_PROP_POS_FRAMES, frame)
            ok, image = cap.read()
            if not ok:
                sys.exit(f"{path}: has no frame {frame}")
            h, w = image.shape[:2]
            result = pose.process(cv2.cvtColor(image, cv2.COLOR_BGR2RGB))
            kp = None if result.pose_landmarks is None else _body25(
                result.pose_landmarks.landmark, w, h)
            found += kp is not None
            write_json(folder / f"{cam}_{frame:012d}_keypoints.json", kp, args.overwrite)
        cap.release()
        print(f"{cam}: a person in {found} of {len(args.frames)} frames -> {folder}",
              file=sys.stderr)


if __name__ == "__main__":
    main()
