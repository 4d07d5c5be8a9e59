"""``glpose demo``: the main job on the embedded default data."""

from pathlib import Path

import cv2
import numpy as np

from ..body import DEFAULT_LEVEL, BodyModel, export_mesh, save_joints
from ..calibration import load_rig
from ..resources import asset_path
from ..skeleton import PARENTS, Pose


def add_parser(sub):
    p = sub.add_parser(
        "demo", help="run glpose on the embedded default data",
        description="Pose the default body model in the embedded ground-truth seated pose, "
        "view it through the default four-camera studio rig and write the results.")
    p.add_argument("--out", type=Path, default=Path("glpose-demo"), help="output folder")
    p.add_argument("--overwrite", action="store_true", help="replace files in --out")
    p.add_argument("--quiet", action="store_true", help="no progress output")
    p.set_defaults(func=run)


def preview(camera, vertices, triangles, joints):
    """CPU preview (h, w, 3) uint8: filled projected triangles and the skeleton."""
    w, h = camera.size
    image = np.full((h, w, 3), 255, np.uint8)
    uv = camera.project(vertices)
    pts = np.round(uv[triangles] * 16).astype(np.int32)  # 4 fractional bits
    for tri in pts:
        cv2.fillConvexPoly(image, tri, (190, 170, 150), lineType=cv2.LINE_8, shift=4)
    ju = np.round(camera.project(joints)).astype(int)
    for j, parent in enumerate(PARENTS):
        if parent >= 0:
            cv2.line(image, tuple(ju[parent]), tuple(ju[j]), (40, 40, 200), 2, cv2.LINE_AA)
    cv2.putText(image, camera.name, (8, 24), cv2.FONT_HERSHEY_SIMPLEX, 0.7, (0, 0, 0), 2)
    return image


def run(args):
    rig = load_rig(asset_path("rigs", "studio.toml"))
    pose = Pose.load(asset_path("poses", "seated_ground_truth.json"))
    model = BodyModel(up=rig.up if rig.up is not None else (0, 0, 1), max_level=DEFAULT_LEVEL)
    args.out.mkdir(parents=True, exist_ok=True)
    vertices = model.vertices(pose.vector)[0]
    joints = model.joint_positions(pose.vector)
    export_mesh(args.out / "model.glb", vertices, model.faces_at(), overwrite=args.overwrite)
    save_joints(args.out / "joints.json", joints, pose, overwrite=args.overwrite)
    sheet = np.hstack([preview(c, vertices, model.triangles_at(), joints) for c in rig])
    path = args.out / "views.png"
    if path.exists() and not args.overwrite:
        raise FileExistsError(f"{path}: already exists (pass --overwrite to replace it)")
    cv2.imwrite(str(path), sheet)
    print(f"wrote {args.out}/model.glb, joints.json, views.png ({len(rig)} cameras)")
    return 0
