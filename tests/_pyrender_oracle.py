"""pyrender's SEG render of posed meshes, run as a script in a subprocess.

pyrender's EGL platform calls eglTerminate on the shared per-device display when its renderer
is deleted, which can break another context of the same process (the evaluator's); so the
tests run it in a separate interpreter:

    python tests/_pyrender_oracle.py IN.npz OUT.npz

IN.npz holds ``vertices`` (P, K, 3) metres, ``triangles`` (F, 3), ``K`` (C, 3, 3) OpenCV
intrinsics, ``view`` (C, 4, 4) world -> GL eye matrices and ``size`` (C, 2) (w, h). OUT.npz
gets ``masks`` (P, C, h, w) bool, OpenCV row order.
"""

import os
import sys

os.environ.setdefault("PYOPENGL_PLATFORM", "egl")


def render(data):
    import numpy as np
    import pyrender
    import trimesh

    P = len(data["vertices"])
    (w, h) = data["size"].max(axis=0)
    masks = np.zeros((P, len(data["K"]), h, w), bool)
    renderer = None
    try:
        for p in range(P):
            mesh = pyrender.Mesh.from_trimesh(
                trimesh.Trimesh(data["vertices"][p], data["triangles"], process=False))
            scene = pyrender.Scene()
            node = scene.add(mesh)
            for c, (K, view, (cw, ch)) in enumerate(zip(data["K"], data["view"], data["size"])):
                # pyrender puts pixel centres at half-integers: shift the principal point by
                # half a pixel to keep OpenCV's convention (centres at integers).
                cam = pyrender.IntrinsicsCamera(K[0, 0], K[1, 1], K[0, 2] + 0.5, K[1, 2] + 0.5,
                                                znear=0.05, zfar=20.0)
                cam_node = scene.add(cam, pose=np.linalg.inv(view))
                size = None if renderer is None else (renderer.viewport_width,
                                                      renderer.viewport_height)
                if size != (cw, ch):
                    if renderer is not None:
                        renderer.delete()
                    renderer = pyrender.OffscreenRenderer(int(cw), int(ch))
                seg, _ = renderer.render(scene, flags=pyrender.RenderFlags.SEG,
                                         seg_node_map={node: (255, 255, 255)})
                masks[p, c, :ch, :cw] = seg[..., 0] > 0
                scene.remove_node(cam_node)
    finally:
        if renderer is not None:
            renderer.delete()
    return masks


if __name__ == "__main__":
    import numpy as np

    data = dict(np.load(sys.argv[1]))
    np.savez_compressed(sys.argv[2], masks=render(data))
