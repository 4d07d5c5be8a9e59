"""Render shaded pictures of the subdivided body model to check by eye that it reads as a person.

    python tools/render_model_picture.py [--out out/model.png] [--pose POSE.json] [--level 3]

Draws the base cage (level 0) and the subdivided skin in the bind pose and in the neutral
seated pose (or ``--pose``), each from the front, the side and three-quarters, into one
PNG sheet. Uses pyrender's offscreen EGL renderer (PYOPENGL_PLATFORM=egl).
"""

import argparse
import os
import sys
from pathlib import Path

os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # run from a checkout

import cv2  # noqa: E402
import numpy as np  # noqa: E402
import pyrender  # noqa: E402
import trimesh  # noqa: E402

from glpose.body import BodyModel, load_base_mesh  # noqa: E402
from glpose.skeleton import Pose, neutral_seated_pose  # noqa: E402


def look_at(eye, target, up=(0.0, 0.0, 1.0)):
    """Camera-to-world pose (4, 4) for pyrender (camera looks down its -z)."""
    eye, target, up = map(np.asarray, (eye, target, up))
    back = eye - target
    back = back / np.linalg.norm(back)
    right = np.cross(up, back)
    right /= np.linalg.norm(right)
    pose = np.eye(4)
    pose[:3, 0], pose[:3, 1], pose[:3, 2], pose[:3, 3] = right, np.cross(back, right), back, eye
    return pose


def render(renderer, vertices, tris, eye, target, colour):
    scene = pyrender.Scene(bg_color=[1.0, 1.0, 1.0, 1.0], ambient_light=[0.25, 0.25, 0.25])
    mesh = trimesh.Trimesh(vertices, tris, process=False)
    material = pyrender.MetallicRoughnessMaterial(baseColorFactor=colour, roughnessFactor=0.7)
    scene.add(pyrender.Mesh.from_trimesh(mesh, material=material, smooth=False))
    cam_pose = look_at(eye, target)
    scene.add(pyrender.PerspectiveCamera(yfov=np.radians(35.0)), pose=cam_pose)
    scene.add(pyrender.DirectionalLight(intensity=3.0), pose=cam_pose)
    colour_im, _ = renderer.render(scene)
    return colour_im


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=Path("out/model.png"))
    parser.add_argument("--pose", type=Path)
    parser.add_argument("--level", type=int, default=3)
    args = parser.parse_args()
    model = BodyModel()
    _, _, _, bind_pose, _ = load_base_mesh()
    seated = Pose.load(args.pose) if args.pose else neutral_seated_pose()
    bind = Pose(bind_pose.vector.copy())
    bind["root_z"] = seated["root_z"]
    target = np.array([0.0, 0.0, seated["root_z"] + 0.35])
    views = {"front": (0, -2.6, 0.3), "side": (2.6, 0.0, 0.3), "3/4": (1.8, -1.8, 0.6)}
    renderer = pyrender.OffscreenRenderer(480, 560)
    rows = []
    for label, pose in (("bind", bind), ("seated", seated)):
        for level, colour in ((0, [0.55, 0.65, 0.8, 1.0]), (args.level, [0.85, 0.7, 0.6, 1.0])):
            verts = model.vertices(pose.vector, level=level)[0]
            tris = model.triangles_at(level)
            row = []
            for name, offset in views.items():
                im = render(renderer, verts, tris, target + offset, target, colour).copy()
                cv2.putText(im, f"{label} L{level} {name}", (8, 24), cv2.FONT_HERSHEY_SIMPLEX,
                            0.7, (0, 0, 0), 2)
                row.append(im)
            rows.append(np.hstack(row))
    renderer.delete()
    args.out.parent.mkdir(parents=True, exist_ok=True)
    cv2.imwrite(str(args.out), cv2.cvtColor(np.vstack(rows), cv2.COLOR_RGB2BGR))
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
