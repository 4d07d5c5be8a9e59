"""Generate the coarse all-quad base mesh of the body model (paper Fig. 1) into assets/body/.

Run once by a developer (the package never generates the mesh at import time):

    python tools/make_base_mesh.py                  # the paper's upper body -> assets/body
    python tools/make_base_mesh.py --body seated    # with legs -> assets/body_seated

Construction ("box modelling"): the torso is a rounded box with a 4 x 5 x 2 quad grid
(across x height x depth); the neck and head are extruded ring by ring from the middle 2x2
patch of its top, each arm from a 2x2 patch at the top of a side. Extrusion keeps the mesh
all-quad, closed and manifold. Limb rings are placed in their joint's local frame in the
bind pose (arms abducted 60 deg, elbows straight), so each ring follows the bone; every
vertex is bound to exactly one joint (eq. 4). The seated body adds each leg as its own closed
tube (thigh and shank, rings bound to the hip, knee and ankle, capped at both ends; its top
inside the pelvis), each foot as a closed tube forward from the ankle and each hand as a flat
closed tube on from the wrist (wide along the elbow's hinge axis), so the upper body's mesh is
unchanged and every component stays all-quad, closed and manifold. Writes
``base_mesh.obj`` (model frame, metres, bind pose) and ``binding.json`` (joint per vertex,
bind pose, reference shape).
"""

import argparse
import json
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # run from a checkout

from glpose.shape import SubjectShape
from glpose.skeleton import SEATED, SKELETONS, Pose, forward_kinematics

JOINT_INDEX, JOINT_NAMES = SEATED.joint_index, SEATED.joint_names  # the upper body's are a prefix

NX, NY, NZ = 4, 5, 2  # torso grid: across, up, depth
# torso levels: height y, half width a, half depth b, forward offset dz (metres, model frame)
TORSO_LEVELS = [
    (-0.05, 0.145, 0.110, 0.000),
    (0.08, 0.142, 0.108, 0.005),
    (0.20, 0.152, 0.115, 0.015),
    (0.31, 0.165, 0.120, 0.020),
    (0.40, 0.175, 0.105, 0.010),
    (0.47, 0.155, 0.070, -0.010),
]
SUPERELLIPSE = 2.6  # > 2 makes the torso cross-section boxier than an ellipse
RING_SHRINK = 0.92  # Catmull-Clark pulls an 8-vertex ring in by about this factor

# rings: (joint, local y, half width x, half depth z, centre x, centre z), in joint frames
NECK_HEAD = [
    ("clavicle_neck", 0.035, 0.062, 0.062, 0.0, -0.012),
    ("clavicle_neck", 0.085, 0.058, 0.060, 0.0, -0.010),
    ("head_base", -0.020, 0.066, 0.078, 0.0, 0.030),
    ("head_base", 0.040, 0.082, 0.098, 0.0, 0.018),
    ("head_base", 0.100, 0.088, 0.106, 0.0, 0.006),
    ("head_base", 0.155, 0.078, 0.092, 0.0, 0.000),
    ("head_top", -0.012, 0.048, 0.058, 0.0, -0.002),
]
HEAD_CAP = ("head_top", 0.004)
ARM = [  # left arm; the right one is its mirror image (x negated in the local frame)
    ("clavicle_left", 0.020, 0.062, 0.062, 0.0, 0.0),
    ("l_shoulder", 0.090, 0.054, 0.054, 0.0, 0.0),
    ("l_shoulder", 0.190, 0.049, 0.049, 0.0, 0.0),
    ("l_elbow", -0.005, 0.043, 0.045, 0.0, 0.0),
    ("l_elbow", 0.070, 0.046, 0.041, 0.0, 0.0),
    ("l_elbow", 0.160, 0.040, 0.033, 0.0, 0.0),
    ("l_wrist", -0.015, 0.032, 0.023, 0.0, 0.0),
]
ARM_CAP = ("l_wrist", 0.012)
BIND_POSE = {"gamma3": 60.0, "gamma6": 60.0}  # the legs hang straight down
# left leg rings in the leg joints' frames (y down the leg, x medial, z forward); the top
# one lies inside the pelvis. The right leg is its mirror image.
LEG = [
    ("l_hip", -0.030, 0.080, 0.085, 0.0, 0.000),
    ("l_hip", 0.100, 0.085, 0.088, 0.0, 0.000),
    ("l_hip", 0.260, 0.068, 0.070, 0.0, 0.000),
    ("l_knee", -0.030, 0.054, 0.054, 0.0, 0.000),
    ("l_knee", 0.100, 0.052, 0.058, 0.0, -0.012),  # the calf bulges backwards
    ("l_knee", 0.280, 0.036, 0.040, 0.0, -0.005),
    ("l_ankle", -0.010, 0.033, 0.038, 0.0, 0.000),
]
LEG_CAPS = (("l_hip", -0.060), ("l_ankle", 0.025))
# left foot rings along the ankle frame's forward z: (forward z, half width x, half height,
# centre x, centre y (down)); capped behind the heel and in front of the toes
FOOT = [
    (-0.050, 0.040, 0.040, 0.000, 0.045),
    (0.050, 0.046, 0.035, 0.005, 0.055),
    (0.150, 0.046, 0.024, 0.010, 0.068),
]
FOOT_CAPS = (-0.075, 0.190)
# left hand rings along the wrist frame's y (down the forearm and on): (y, half width x along
# the elbow's hinge axis, half thickness z, centre x, centre z); capped behind the wrist and
# beyond the fingertips. A flat mitten: the fingers are not modelled.
HAND = [
    (0.000, 0.034, 0.020, 0.0, 0.0),
    (0.075, 0.045, 0.016, 0.0, 0.0),
    (0.145, 0.040, 0.011, 0.0, 0.0),
]
HAND_CAPS = (-0.020, 0.190)


class QuadBuilder:
    """Vertices, quads and joint bindings with face-region extrusion."""

    def __init__(self):
        self.v, self.faces, self.joint = [], [], []

    def add(self, p, joint):
        self.v.append(np.asarray(p, float))
        self.joint.append(JOINT_INDEX[joint])
        return len(self.v) - 1

    def boundary_loop(self, region):
        """Ordered boundary loop of the faces ``region``, following their orientation."""
        rf = [self.faces[f] for f in region]
        directed = {(f[i], f[(i + 1) % 4]) for f in rf for i in range(4)}
        boundary = {a: b for a, b in directed if (b, a) not in directed}
        loop = [min(boundary)]
        while boundary[loop[-1]] != loop[0]:
            loop.append(boundary[loop[-1]])
        return loop

    def extrude(self, region):
        """Extrude the faces ``region`` by one ring of side quads.

        Returns the map old vertex -> new vertex for the region's vertices; the region's
        faces now use the new vertices, the old interior vertices become unused.
        """
        loop = self.boundary_loop(region)
        verts = sorted({v for f in region for v in self.faces[f]})
        new = {v: self.add(self.v[v], JOINT_NAMES[self.joint[v]]) for v in verts}
        for a, b in zip(loop, loop[1:] + loop[:1]):
            self.faces.append([a, b, new[b], new[a]])
        for f in region:
            self.faces[f] = [new[v] for v in self.faces[f]]
        return new

    def compact(self):
        used = sorted({v for f in self.faces for v in f})
        remap = {v: i for i, v in enumerate(used)}
        self.v = [self.v[v] for v in used]
        self.joint = [self.joint[v] for v in used]
        self.faces = [[remap[v] for v in f] for f in self.faces]


def _torso(builder, root_joint_for):
    """Rounded box torso; returns a dict (face name) -> {(a, b): face index}."""
    index = {}

    def vid(i, j, k):
        key = (i, j, k)
        if key not in index:
            y, a, b, dz = TORSO_LEVELS[j]
            u, w = 2 * i / NX - 1, 2 * k / NZ - 1
            if j in (0, NY) and 0 < i < NX and 0 < k < NZ:  # cap interior
                p = (0.85 * a * u, y + (0.01 if j == NY else -0.02), dz + 0.85 * b * w)
            else:
                t = np.arctan2(w, u)
                c, s = np.cos(t), np.sin(t)
                e = 2.0 / SUPERELLIPSE
                p = (a * np.sign(c) * abs(c) ** e, y, dz + b * np.sign(s) * abs(s) ** e)
            index[key] = builder.add(p, root_joint_for(i, j, k))
        return index[key]

    grids = {}

    def grid(name, na, nb, point):
        cells = {}
        for a in range(na):
            for b in range(nb):
                quad = [point(a, b), point(a + 1, b), point(a + 1, b + 1), point(a, b + 1)]
                cells[(a, b)] = len(builder.faces)
                builder.faces.append([vid(*q) for q in quad])
        grids[name] = cells

    # outward orientation: first grid axis x second grid axis = outward normal
    grid("+x", NY, NZ, lambda a, b: (NX, a, b))
    grid("-x", NZ, NY, lambda a, b: (0, b, a))
    grid("+y", NZ, NX, lambda a, b: (b, NY, a))
    grid("-y", NX, NZ, lambda a, b: (a, 0, b))
    grid("+z", NX, NY, lambda a, b: (a, b, NZ))
    grid("-z", NY, NX, lambda a, b: (b, a, 0))
    return grids


def _ring_angles(points_local):
    """Uniform angles matched to the loop's own angles around the limb axis."""
    c = points_local[:, [0, 2]] - points_local[:, [0, 2]].mean(0)
    phi = np.arctan2(c[:, 1], c[:, 0])
    step = np.angle(np.exp(1j * np.diff(np.r_[phi, phi[0]])))
    direction = np.sign(step.sum())
    m = np.arange(len(phi))
    offset = np.angle(np.exp(1j * (phi - direction * 2 * np.pi * m / len(phi))).mean())
    return offset + direction * 2 * np.pi * m / len(phi)


def _limb(builder, region, rings, cap, bind_T, mirror=False):
    """Extrude ``region`` ring by ring along a limb and close it with a cap."""
    ring = builder.boundary_loop(region)
    inv = np.linalg.inv(bind_T[JOINT_INDEX[rings[0][0]]])
    local = np.array([builder.v[v] for v in ring]) @ inv[:3, :3].T + inv[:3, 3]
    phi = _ring_angles(local)
    sx = -1.0 if mirror else 1.0
    for joint, y, rx, rz, cx, cz in rings:
        new = builder.extrude(region)
        ring = [new[v] for v in ring]
        T = bind_T[JOINT_INDEX[joint]]
        for m, v in enumerate(ring):
            p = np.array([sx * cx + rx / RING_SHRINK * np.cos(phi[m]), y,
                          cz + rz / RING_SHRINK * np.sin(phi[m])])
            builder.v[v] = T[:3, :3] @ p + T[:3, 3]
            builder.joint[v] = JOINT_INDEX[joint]
    cap_joint, cap_y = cap
    T = bind_T[JOINT_INDEX[cap_joint]]
    last = rings[-1]
    for v in {v for f in region for v in builder.faces[f]} - set(ring):
        builder.v[v] = T[:3, :3] @ np.array([sx * last[4], cap_y, last[5]]) + T[:3, 3]
        builder.joint[v] = JOINT_INDEX[cap_joint]


def _tube(builder, joints, points, caps, bind_T):
    """A closed all-quad tube: rings of 8 points, each cap a 2x2 patch round a centre.

    ``joints`` names each ring's joint (and the caps' joints as its first and last),
    ``points`` (R, 8, 3) the rings in those joints' frames, ``caps`` the two cap centres
    (2, 3) in the first and last joint's frames. The quads face outwards."""
    first = len(builder.faces)

    def world(joint, p):
        T = bind_T[JOINT_INDEX[joint]]
        return T[:3, :3] @ np.asarray(p, float) + T[:3, 3]

    rings = [[builder.add(world(j, p), j) for p in ring] for j, ring in zip(joints, points)]
    for a, b in zip(rings, rings[1:]):
        for m in range(8):
            builder.faces.append([a[m], a[(m + 1) % 8], b[(m + 1) % 8], b[m]])
    for ring, joint, centre, flip in ((rings[0], joints[0], caps[0], True),
                                      (rings[-1], joints[-1], caps[1], False)):
        c = builder.add(world(joint, centre), joint)
        for i in range(4):
            quad = [c, ring[2 * i], ring[2 * i + 1], ring[(2 * i + 2) % 8]]
            builder.faces.append(quad[::-1] if flip else quad)
    # orient outwards: the signed volume of the closed tube must be positive
    v = np.array(builder.v)
    volume = sum(np.dot(v[a], np.cross(v[b], v[c])) + np.dot(v[a], np.cross(v[c], v[d]))
                 for a, b, c, d in builder.faces[first:])
    if volume < 0:
        builder.faces[first:] = [q[::-1] for q in builder.faces[first:]]


def _legs(builder, bind_T):
    """Both legs and feet as separate closed tubes (module docstring)."""
    phi = 2 * np.pi * np.arange(8) / 8
    for side, sx in (("l", 1.0), ("r", -1.0)):
        def name(joint):
            return joint.replace("l_", f"{side}_", 1)

        joints = [name(j) for j, *_ in LEG]
        points = [np.stack([sx * cx + rx / RING_SHRINK * np.cos(phi), np.full(8, y),
                            cz + rz / RING_SHRINK * np.sin(phi)], axis=1)
                  for _, y, rx, rz, cx, cz in LEG]
        caps = [(sx * LEG[0][4], LEG_CAPS[0][1], LEG[0][5]),
                (sx * LEG[-1][4], LEG_CAPS[1][1], LEG[-1][5])]
        _tube(builder, joints, points, caps, bind_T)
        _tube(builder, [name("l_ankle")] * len(FOOT),
              *_mirrored_rings(FOOT, FOOT_CAPS, sx, along=2), bind_T)


def _hands(builder, bind_T):
    """Both hands as separate closed tubes bound to the wrists (module docstring)."""
    for side, sx in (("l", 1.0), ("r", -1.0)):
        _tube(builder, [f"{side}_wrist"] * len(HAND),
              *_mirrored_rings(HAND, HAND_CAPS, sx, along=1), bind_T)


def _mirrored_rings(rows, caps, sx, along):
    """The rings (R, 8, 3) and the two cap centres of a tube of one joint's frame for the side
    ``sx`` (+1 left, -1 right; the whole ring mirrored in x): ``rows`` are ``(t, half width
    x, half size across, centre x, centre across)`` with ``t`` along the frame's axis
    ``along`` (1: y, 2: z) and "across" the remaining axis; ``caps`` the caps' ``t``."""
    phi = 2 * np.pi * np.arange(8) / 8
    across = 3 - along
    points = np.zeros((len(rows), 8, 3))
    for ring, (t, rx, ra, cx, ca) in zip(points, rows):
        ring[:, 0] = sx * (cx + rx / RING_SHRINK * np.cos(phi))
        ring[:, along] = t
        ring[:, across] = ca + ra / RING_SHRINK * np.sin(phi)
    centres = np.zeros((2, 3))
    for centre, (_, _, _, cx, ca), t in zip(centres, (rows[0], rows[-1]), caps):
        centre[[0, along, across]] = sx * cx, t, ca
    return list(points), [tuple(c) for c in centres]


def build(shape=None, body="upper"):
    shape = shape or SubjectShape()
    skeleton = SKELETONS[body]
    pose = Pose.zeros(skeleton)
    for name, value in BIND_POSE.items():
        pose[name] = value
    bind_T, _ = forward_kinematics(pose.vector, shape, base=np.eye(3))
    b = QuadBuilder()

    def torso_joint(i, j, k):
        if j >= NY - 1 and i == NX:
            return "clavicle_left"
        if j >= NY - 1 and i == 0:
            return "clavicle_right"
        return "root"

    grids = _torso(b, torso_joint)
    neck_region = [grids["+y"][(k, i)] for k in range(NZ) for i in (1, 2)]
    left_region = [grids["+x"][(j, k)] for j in (NY - 2, NY - 1) for k in range(NZ)]
    right_region = [grids["-x"][(k, j)] for j in (NY - 2, NY - 1) for k in range(NZ)]
    _limb(b, neck_region, NECK_HEAD, HEAD_CAP, bind_T)
    _limb(b, left_region, ARM, ARM_CAP, bind_T)
    right = [(j.replace("l_", "r_").replace("_left", "_right"), *rest) for j, *rest in ARM]
    _limb(b, right_region, right, ("r_wrist", ARM_CAP[1]), bind_T, mirror=True)
    b.compact()
    if skeleton.has_legs:
        _legs(b, bind_T)
        _hands(b, bind_T)
    return np.array(b.v), np.array(b.faces), np.array(b.joint), pose, shape


def write(out, body="upper"):
    vertices, faces, joint, pose, shape = build(body=body)
    out.mkdir(parents=True, exist_ok=True)
    with open(out / "base_mesh.obj", "w") as f:
        f.write("# glpose base mesh: model frame (x left, y up, z forward), metres, bind pose\n")
        f.write("# generated by tools/make_base_mesh.py; joint binding in binding.json\n")
        for p in vertices:
            f.write(f"v {p[0]:.6f} {p[1]:.6f} {p[2]:.6f}\n")
        for q in faces + 1:
            f.write(f"f {q[0]} {q[1]} {q[2]} {q[3]}\n")
    binding = {
        "description": "joint of every base-mesh vertex (eq. 4), in OBJ vertex order",
        "joints": list(SKELETONS[body].joint_names),
        "vertex_joint": [JOINT_NAMES[j] for j in joint],
        "bind_pose": {"dof": pose.to_dict()},
        "reference_shape": shape.to_dict(),
    }
    (out / "binding.json").write_text(json.dumps(binding, indent=1) + "\n")
    print(f"{len(vertices)} vertices, {len(faces)} quads -> {out}")


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--body", choices=sorted(SKELETONS), default="upper",
                        help="the paper's upper body (default) or the seated body with legs")
    parser.add_argument("--out", type=Path,
                        help="default assets/body (upper) or assets/body_seated (seated)")
    args = parser.parse_args()
    assets = Path(__file__).parents[1] / "assets"
    default = assets / ("body" if args.body == "upper" else f"body_{args.body}")
    write(args.out or default, args.body)
