"""The layered subdivision body model: skeleton + Catmull-Clark skin (paper §V-A, eqs. 3-7).

Skinning is exact and linear. Every base vertex ``i`` follows one joint ``j(i)`` (eq. 4) and
is stored in that joint's frame as ``v_i`` (homogeneous, w = 1). Because subdivision is the
linear operator ``S`` (eq. 7), the subdivided vertex ``k`` of a posed cage is

    p_k = sum_i S_ki T_j(i) v_i = sum_j T_j u_kj,   u_kj = sum_i S_ki [j(i) = j] v_i,

so the fixed blend vectors ``u`` (K, 12, 4) per level are precomputed once and a pose
costs one (12 x 4 x 4) contraction per vertex: "skin the cage, then subdivide" without
subdividing at run time. This is what the GL evaluator computes on the GPU.

Hiding parts (§VI-D, "setting the unwanted limb lengths to zero"): the transform of every
joint of a hidden part is replaced by a *collapse* transform (zero linear part, translation
at an anchor inside the visible body), so the part's vertices all land on one point and it
adds no area; a hidden part hides its descendants too.
"""

import copy
import json
import os

import numpy as np

from .errors import InputError
from .fileio import check_writable, write_bytes_atomic, write_json
from .resources import asset_path
from .shape import SubjectShape
from .skeleton import SEATED, SKELETONS, Pose, forward_kinematics, skeleton_for
from .subdivision import limit_operator, subdivision_levels, topology_report, triangulate

# Subdivision level used for fitting: 1,952 triangles with every vertex on the limit surface
# (limit=True); its silhouettes differ from the finest level's by about 1% of their area (a
# mean boundary offset of ~0.2 px at 640x480), less than segmentation noise, at a quarter of
# the triangles of level 2. Synthetic "camera images" are rendered at SYNTHETIC_LEVEL.
DEFAULT_LEVEL = 1
MAX_LEVEL = 3
SYNTHETIC_LEVEL = MAX_LEVEL

# Body parts: their joints and the part they hang from (paper §VI-D hides them by stage).
PARTS = {
    "torso": (("root", "clavicle_left", "clavicle_right"), None),
    "head": (("clavicle_neck", "head_base", "head_top"), "torso"),
    "left_upper_arm": (("l_shoulder",), "torso"),
    "left_lower_arm": (("l_elbow", "l_wrist"), "left_upper_arm"),
    "right_upper_arm": (("r_shoulder",), "torso"),
    "right_lower_arm": (("r_elbow", "r_wrist"), "right_upper_arm"),
}
# The seated body's legs (glpose.skeleton.SEATED): a shank holds its foot.
LEG_PARTS = {
    "left_thigh": (("l_hip",), "torso"),
    "left_shank": (("l_knee", "l_ankle"), "left_thigh"),
    "right_thigh": (("r_hip",), "torso"),
    "right_shank": (("r_knee", "r_ankle"), "right_thigh"),
}
ALL_PARTS = {**PARTS, **LEG_PARTS}
# The paper's joints are the first 12 of the seated body's, so one index serves both.
JOINT_INDEX, JOINT_NAMES = SEATED.joint_index, SEATED.joint_names
BODIES = {"upper": "body", "seated": "body_seated"}  # body -> its folder under assets/


def parts_of(skeleton):
    """The body parts of a skeleton: :data:`PARTS`, plus :data:`LEG_PARTS` with legs."""
    return ALL_PARTS if skeleton.has_legs else PARTS


def collapse_anchor(part, shape):
    """Where a hidden part collapses: (joint name, point (3,) in that joint's frame, metres).

    Each anchor lies inside the visible parent: the chest below the clavicle for the head,
    the top of the chest medial of the shoulder for an upper arm, the elbow for a forearm.
    """
    if part == "torso":
        return "root", np.zeros(3)
    if part == "head":
        return "root", np.array([0.0, shape.torso_length - 0.08, 0.0])
    if part.endswith("upper_arm"):
        side = "left" if part.startswith("left") else "right"
        drop = shape.shoulder_drop if side == "left" else -shape.shoulder_drop
        return f"clavicle_{side}", np.array([drop, 0.35 * shape.shoulder_width, 0.0])
    if part.endswith("lower_arm"):
        return ("l_elbow" if part.startswith("left") else "r_elbow"), np.zeros(3)
    if part.endswith("thigh"):  # inside the pelvis, between the hip and the midline
        side = 1.0 if part.startswith("left") else -1.0
        return "root", np.array([side * 0.25 * shape.hip_width, -0.5 * shape.hip_drop, 0.0])
    if part.endswith("shank"):
        return ("l_knee" if part.startswith("left") else "r_knee"), np.zeros(3)
    raise ValueError(f"unknown body part {part!r}")


PART_NAMES = tuple(PARTS)
JOINT_PART = {j: part for part, (joints, _) in ALL_PARTS.items() for j in joints}


def _check_parts(parts, known=PARTS):
    unknown = sorted(set(parts) - set(known))
    if unknown:
        raise ValueError(f"unknown body parts {unknown}; parts: {', '.join(known)}")


def hidden_closure(visible, parts=PARTS):
    """Parts that are hidden given the visible set: a part shows only when it and all its
    ancestors are visible. Returns a tuple in the order of ``parts`` (default the paper's
    :data:`PARTS`; :data:`ALL_PARTS` for the seated body)."""
    visible = set(parts if visible is None else visible)
    _check_parts(visible, parts)
    hidden = []
    for part in parts:  # parents come before children
        parent = parts[part][1]
        if part not in visible or (parent is not None and parent in hidden):
            hidden.append(part)
    return tuple(hidden)


def apply_visibility(transforms, visible=None, shape=None):
    """Collapse the joints of hidden parts (see module docstring).

    Parameters
    ----------
    transforms : (P, J, 4, 4) float
        World joint transforms from :func:`glpose.skeleton.forward_kinematics`; J = 18
        (the seated body) has the leg parts too.
    visible : iterable of str, optional
        Visible parts (default all); unknown names are an error.
    shape : SubjectShape, optional
        Places the anchors (:func:`collapse_anchor`); default the average adult.

    Returns
    -------
    (P, J, 4, 4) float64
        A copy with every hidden joint's transform replaced by ``[[0, anchor], [0, 1]]``.
        A hidden subtree collapses onto the anchor of its topmost hidden part.
    """
    out = np.array(transforms, dtype=np.float64, copy=True)
    parts = ALL_PARTS if out.shape[1] == SEATED.n_joints else PARTS
    hidden = hidden_closure(visible, parts)
    shape = shape or SubjectShape()
    for part in hidden:
        parent = parts[part][1]
        if parent in hidden:
            continue  # collapsed with its ancestor below
        anchor_joint, point = collapse_anchor(part, shape)
        anchor = transforms[:, JOINT_INDEX[anchor_joint]] @ np.append(point, 1.0)
        subtree = [part] + [p for p in hidden if descends(p, part)]
        for p in subtree:
            for j in parts[p][0]:
                out[:, JOINT_INDEX[j], :3, :3] = 0.0
                out[:, JOINT_INDEX[j], :3, 3] = anchor[:, :3]
    return out


def descends(part, ancestor):
    """True if ``part`` hangs (directly or further down) from ``ancestor``."""
    parent = ALL_PARTS[part][1]
    while parent is not None:
        if parent == ancestor:
            return True
        parent = ALL_PARTS[parent][1]
    return False


def load_base_mesh(obj_path=None, binding_path=None, body="upper"):
    """Read the base mesh (OBJ, quads) and its joint binding (JSON) from ``assets/body``
    (``body="seated"``: ``assets/body_seated``, with legs).

    Returns
    -------
    vertices : (N, 3) float64
        Model-frame positions in the bind pose for the reference shape, metres.
    faces : (F, 4) int64
    vertex_joint : (N,) int64
        Joint index of every vertex (eq. 4).
    bind_pose : Pose
    reference_shape : SubjectShape
    """
    obj_path = obj_path or asset_path(BODIES[body], "base_mesh.obj")
    binding_path = binding_path or asset_path(BODIES[body], "binding.json")
    skeleton = SKELETONS[body]
    vertices, faces = [], []
    with open(obj_path, encoding="utf-8") as f:
        for line_no, line in enumerate(f, 1):
            parts = line.split()
            if not parts or parts[0].startswith("#"):
                continue
            if parts[0] == "v":
                vertices.append([float(x) for x in parts[1:4]])
            elif parts[0] == "f":
                if len(parts) != 5:
                    raise InputError(f"line {line_no}: the base mesh must be all quads", obj_path)
                faces.append([int(x.split("/")[0]) - 1 for x in parts[1:]])
    with open(binding_path, encoding="utf-8") as f:
        binding = json.load(f)
    names = binding["vertex_joint"]
    if len(names) != len(vertices):
        raise InputError(
            f"binds {len(names)} vertices but {obj_path} has {len(vertices)}", binding_path
        )
    unknown = sorted(set(names) - set(skeleton.joint_names))
    if unknown:
        raise InputError(f"unknown joints {unknown} for the {body} body", binding_path)
    bind_pose = Pose.from_dict(binding["bind_pose"]["dof"], binding_path)
    if bind_pose.skeleton is not skeleton:
        raise InputError(f"the bind pose has {len(bind_pose.vector)} DOF; the {body} body has "
                         f"{skeleton.n_dof}", binding_path)
    return (
        np.array(vertices, dtype=np.float64),
        np.array(faces, dtype=np.int64),
        np.array([JOINT_INDEX[n] for n in names], dtype=np.int64),
        bind_pose,
        SubjectShape.from_dict(binding["reference_shape"], binding_path),
    )


class BodyModel:
    """Skeleton, base mesh and the precomputed skinning of every subdivision level.

    Parameters
    ----------
    shape : SubjectShape, optional
        Limb lengths and girths (default: average adult).
    up : (3,) array_like
        World up direction; model ``+y`` is mapped onto it (see
        :func:`glpose.skeleton.base_rotation`).
    max_level : int
        Highest subdivision level to precompute (0..3).
    limit : bool
        Put every vertex of every level on the Catmull-Clark limit surface
        (:func:`glpose.subdivision.limit_operator`): a level is then a polygon inscribed in
        the one smooth skin, not a control polygon that shrinks towards it level by level.
    body : {"upper", "seated"}
        The paper's upper body (12 joints, 20 DOF; default) or the seated body with legs,
        feet and hands (18 joints, 28 DOF; :data:`glpose.skeleton.SEATED`; a hand follows its
        wrist, which has no DOF). Poses must have the
        body's number of DOF.

    Attributes
    ----------
    skeleton : glpose.skeleton.Skeleton
    parts : dict
        The body's parts (:data:`PARTS` or :data:`ALL_PARTS`); ``part_names`` their names.
    faces : (F, 4) int64
        Base mesh quads.
    vertex_joint : (N,) int64
        Joint of each base vertex.
    local_vertices : (N, 3) float64
        Base vertices in their joint's frame for ``skin_shape`` (``shape`` unless reshaped), metres.
    """

    def __init__(self, shape=None, up=(0.0, 0.0, 1.0), max_level=MAX_LEVEL, limit=True,
                 body="upper"):
        if body not in BODIES:
            raise ValueError(f"unknown body {body!r}; bodies: {', '.join(BODIES)}")
        self.shape, self.limit, self.body = shape or SubjectShape(), bool(limit), body
        self.skeleton = SKELETONS[body]
        self.parts = parts_of(self.skeleton)
        self.part_names = tuple(self.parts)
        self.up = np.asarray(up, dtype=np.float64)
        bind_vertices, self.faces, self.vertex_joint, bind_pose, reference = \
            load_base_mesh(body=body)
        bind_T, _ = forward_kinematics(bind_pose.vector, reference, base=np.eye(3))
        inv = np.linalg.inv(bind_T)[self.vertex_joint]  # N x 4 x 4
        local = np.einsum("nab,nb->na", inv[:, :3, :3], bind_vertices) + inv[:, :3, 3]
        for j, name in enumerate(self.skeleton.joint_names):
            mask = self.vertex_joint == j
            if mask.any():
                local[mask] = self.shape.local_scale(name, local[mask], reference)
        self.local_vertices = local
        self.skin_shape = self.shape  # the shape ``local_vertices`` and the blend weights are for
        self._skin_scale = None  # (J, 3) per-joint scale of a reshaped view (:meth:`reshaped`)
        self.levels = subdivision_levels(self.faces, len(local), max_level)
        self._blend = {}

    @property
    def n_base_vertices(self):
        return len(self.local_vertices)

    @property
    def n_joints(self):
        return self.skeleton.n_joints

    @property
    def n_dof(self):
        return self.skeleton.n_dof

    def blend_weights(self, level=DEFAULT_LEVEL, limit=None):
        """Precomputed skinning of a level: ``u`` (K, J, 4) float64 with
        ``p_k = sum_j T_j @ u[k, j]`` (module docstring). ``u[k, j, 3]`` is the share of
        joint ``j`` in vertex ``k``; the shares of a vertex sum to 1. ``limit`` overrides
        :attr:`limit` (``blend_weights(0, limit=False)`` is the control cage itself, one
        joint per vertex, whose convex hull holds every level's skin)."""
        limit = self.limit if limit is None else bool(limit)
        if (level, limit) not in self._blend:
            S = self.surface_operator(level, limit)
            homogeneous = np.c_[self.local_vertices, np.ones(self.n_base_vertices)]
            u = np.zeros((S.shape[0], self.n_joints, 4))
            for j in range(self.n_joints):
                mask = self.vertex_joint == j
                if mask.any():
                    u[:, j] = S[:, mask] @ homogeneous[mask]
            self._blend[level, limit] = u
        return self._blend[level, limit]

    def surface_operator(self, level=DEFAULT_LEVEL, limit=None):
        """Sparse (K, N) map from base vertices to the skin vertices of a level: the
        subdivision operator ``S`` (eq. 7), followed by the limit operator when ``limit``
        (default :attr:`limit`)."""
        lv = self._level(level)
        if self.limit if limit is None else limit:
            return (limit_operator(lv.faces, lv.S.shape[0]) @ lv.S).tocsr()
        return lv.S

    def faces_at(self, level=DEFAULT_LEVEL):
        """Quads (F, 4) of a subdivision level."""
        return self._level(level).faces

    def triangles_at(self, level=DEFAULT_LEVEL):
        """Triangles (2 F, 3) of a subdivision level."""
        return triangulate(self._level(level).faces)

    def _level(self, level):
        if not 0 <= level < len(self.levels):
            raise ValueError(f"subdivision level must be 0..{len(self.levels) - 1}, got {level}")
        return self.levels[level]

    def reshaped(self, shape):
        """This model for another subject ``shape``, sharing its skin (and so an evaluator
        built on it): the bones take the new lengths and every joint transform is followed
        by the skin scale of :meth:`glpose.shape.SubjectShape.local_scale` from
        :attr:`skin_shape` to ``shape``, a diagonal matrix in the joint's frame. Skinning is
        linear (module docstring), so the skin is exactly that of ``BodyModel(shape)``
        provided waist and chest girth keep the ratio they have in :attr:`skin_shape` (the
        torso blends the two by height; :func:`glpose.shapefit.shape_from_vector` keeps it).

        Raises
        ------
        ValueError
            If the waist-to-chest ratio differs.
        """
        base = self.skin_shape
        waist, chest = shape.waist_girth / base.waist_girth, shape.chest_girth / base.chest_girth
        if abs(waist - chest) > 1e-9 * chest:
            raise ValueError("a reshaped model scales waist and chest girth by the same ratio "
                             f"(got {waist:.6g} and {chest:.6g}); build BodyModel(shape) instead")
        view = copy.copy(self)  # shares levels, blend weights and the base mesh
        view.shape = shape
        one = np.ones((1, 3))
        view._skin_scale = np.array([shape.local_scale(name, one, base)[0]
                                     for name in self.skeleton.joint_names])
        return view

    def check_poses(self, poses):
        """``poses`` as a float array (P, D) or (D,), checked to have this body's D DOF."""
        poses = np.asarray(poses, dtype=np.float64)
        if poses.ndim not in (1, 2) or poses.shape[-1] != self.n_dof:
            other = ""
            if poses.ndim in (1, 2):
                try:
                    other = f" (a pose of the {skeleton_for(poses.shape[-1]).name} body)"
                except ValueError:
                    pass
            raise ValueError(f"the {self.body} body takes poses of {self.n_dof} DOF, got shape "
                             f"{poses.shape}{other}")
        return poses

    def joint_transforms(self, poses, visible=None):
        """World joint transforms (P, J, 4, 4) with hidden parts collapsed."""
        T, _ = forward_kinematics(self.check_poses(poses), self.shape, up=self.up)
        if T.ndim == 3:
            T = T[None]
        T = apply_visibility(T, visible, self.shape)
        if self._skin_scale is not None:  # T_j diag(s_j): the skin scale in the joint frame
            hidden = hidden_closure(visible, self.parts)
            shown = [JOINT_INDEX[j] for p in self.part_names if p not in hidden
                     for j in self.parts[p][0]]
            T[:, shown, :3, :3] *= self._skin_scale[shown][None, :, None, :]
        return T

    def joint_positions(self, poses):
        """World joint positions (P, J, 3) or (J, 3), metres."""
        return forward_kinematics(self.check_poses(poses), self.shape, up=self.up)[1]

    def cage(self, poses, visible=None):
        """Posed base mesh vertices (P, N, 3), metres (eq. 5 for every skin point)."""
        T = self.joint_transforms(poses, visible)[:, self.vertex_joint]
        return np.einsum("pnab,nb->pna", T[..., :3, :3], self.local_vertices) + T[..., :3, 3]

    def vertices(self, poses, level=DEFAULT_LEVEL, visible=None):
        """Posed, subdivided vertices (P, K, 3) float64, metres, for poses (P, D) or (D,)."""
        T = self.joint_transforms(poses, visible)
        return np.einsum("pjab,kjb->pka", T[:, :, :3, :], self.blend_weights(level))

    def vertex_parts(self, level=DEFAULT_LEVEL):
        """Index into :attr:`part_names` of the dominant part of each vertex (K,)."""
        share = self.blend_weights(level)[:, :, 3]
        part_of_joint = np.array([self.part_names.index(JOINT_PART[j])
                                  for j in self.skeleton.joint_names])
        totals = np.zeros((len(share), len(self.part_names)))
        np.add.at(totals.T, part_of_joint, share.T)
        return totals.argmax(axis=1)

    def topology(self, level=DEFAULT_LEVEL):
        """:func:`glpose.subdivision.topology_report` of a level."""
        lv = self._level(level)
        return topology_report(lv.faces, lv.S.shape[0])


def export_mesh(path, vertices, faces, overwrite=False):
    """Write a mesh as OBJ, PLY or GLB (by extension) through trimesh, atomically.

    Parameters
    ----------
    path : str or os.PathLike
    vertices : (K, 3) float
        Metres, world frame.
    faces : (F, 4) or (F, 3) int
        Quads are split into triangles.
    """
    import trimesh

    path = os.fspath(path)
    ext = os.path.splitext(path)[1].lower().lstrip(".")
    if ext not in ("obj", "ply", "glb"):
        raise InputError("unsupported mesh format; use .obj, .ply or .glb", path)
    check_writable(path, overwrite)
    if not np.isfinite(np.asarray(vertices, dtype=np.float64)).all():
        raise ValueError(f"{path}: refusing to write non-finite vertices (NaN or Infinity)")
    faces = np.asarray(faces)
    tris = triangulate(faces) if faces.shape[1] == 4 else faces
    mesh = trimesh.Trimesh(np.asarray(vertices), tris, process=False)
    data = mesh.export(file_type=ext)
    write_bytes_atomic(path, data if isinstance(data, bytes) else data.encode("utf-8"), overwrite)


def save_joints(path, positions, pose=None, overwrite=False):
    """Write joint positions (J, 3) metres (12 joints, or 18 with legs) as
    ``{"units": "m", "joints": {name: [x, y, z]}}``."""
    positions = np.asarray(positions)
    data = {
        "units": "m",
        "joints": {n: [float(c) for c in p] for n, p in zip(JOINT_NAMES, positions)},
    }
    if pose is not None:
        data["dof"] = pose.to_dict()
    write_json(path, data, overwrite=overwrite)
