"""The skeleton layer: 12 joints, 20 degrees of freedom (paper §V-A, eq. 3, Table I, eq. 8),
and the seated body's legs beyond the paper (:data:`SEATED`: 18 joints, 28 DOF).

Conventions (also in docs/ARCHITECTURE.md)
------------------------------------------
Model frame
    Right-handed, metres. ``+y`` up along the spine, ``+z`` forward (the way the person
    faces), ``+x`` the subject's **left**. The model frame is placed in the world by the root
    location and by a fixed *base rotation* that maps model ``+y`` onto the world's up
    vector (:func:`base_rotation`); for the default z-up world the person faces ``-y`` at
    ``beta0 = 0``.
Joint frames
    Every joint's local ``y`` axis points along the bone to its child, so ``beta`` (about
    ``y``) always turns a segment about its own long axis (paper Fig. 4). At the zero pose
    the torso is upright, the head straight, the arms hang straight down with the palms
    facing the thighs and the elbows straight. Left arm frames: ``x`` medial (towards the
    body's midline), ``y`` down the arm, ``z`` forward.
Euler composition
    ``R = Rx(alpha) @ Rz(gamma) @ Ry(beta)``: intrinsic x, then z, then y, so the twist
    ``beta`` is innermost. A joint's transform relative to its parent is
    ``Trans(offset) @ R_rest @ R`` (eq. 3: ``T_i^j``), and world transforms are products down
    the tree (eq. 5). BVH channel order is therefore ``Xrotation Zrotation Yrotation``.
Left/right mirroring
    The right arm chain is the mirror image of the left through the sagittal plane
    ``x = 0``: its rest rotations are the mirrored ones and its ``beta`` and ``gamma`` enter
    with a negative sign, so equal values on both sides give a symmetric pose and every
    DOF has the same anatomical meaning on both sides (``alpha3``/``alpha6`` = shoulder
    flexion, ``gamma3``/``gamma6`` = abduction, ``beta3``/``beta6`` = internal rotation,
    ``alpha4``/``alpha7`` = elbow flexion).
Legs (the seated body, :data:`SEATED`)
    Six joints and eight DOF are appended after the paper's, so every index of the paper's
    skeleton means the same in both: ``l_hip, l_knee, l_ankle, r_hip, r_knee, r_ankle``
    (joints 12-17) and ``alpha8 beta8 gamma8`` (left hip: flexion, internal rotation,
    abduction), ``alpha9`` (left knee flexion), ``alpha10 beta10 gamma10 alpha11`` (right),
    DOF 20-27. A leg's frame at rest: ``y`` down the leg, ``x`` medial for the left leg,
    ``z`` forward; ``alpha8 = 90`` puts the thigh forward, level (seated), and
    ``alpha9 = 90`` then hangs the shank straight down. The right leg mirrors the left as the
    arms do. A pose's length says which skeleton it belongs to (:func:`skeleton_for`).
Units
    Angles are radians in arrays and degrees in files (pose JSON) and in
    :data:`DOF_BOUNDS_DEG`; the root location is in metres.
"""

import functools
import json
from dataclasses import dataclass

import numpy as np

from .errors import InputError
from .fileio import write_json

# --- joints ---------------------------------------------------------------------------
# (name, parent index). The clavicle has one location and three orientations, one per
# sub-chain (paper §V-A); they are the joints clavicle_neck, clavicle_left, clavicle_right.
JOINTS = (
    ("root", -1),  # 0 waist
    ("clavicle_neck", 0),  # 1
    ("head_base", 1),  # 2
    ("head_top", 2),  # 3
    ("clavicle_left", 0),  # 4
    ("l_shoulder", 4),  # 5
    ("l_elbow", 5),  # 6
    ("l_wrist", 6),  # 7
    ("clavicle_right", 0),  # 8
    ("r_shoulder", 8),  # 9
    ("r_elbow", 9),  # 10
    ("r_wrist", 10),  # 11
)
# --- degrees of freedom (Table I, in the order of eq. 8) -----------------------------
DOF_NAMES_UPPER = (
    "root_x", "root_y", "root_z",  # root location, metres (world frame)
    "alpha0", "beta0", "gamma0",  # root orientation: torso pitch, twist, side lean
    "alpha1", "gamma1",  # clavicle-neck: nod, side tilt
    "alpha2", "gamma2",  # clavicle-left: protraction, elevation
    "alpha3", "beta3", "gamma3",  # left shoulder: flexion, internal rotation, abduction
    "alpha4",  # left elbow: flexion (hinge)
    "alpha5", "gamma5",  # clavicle-right
    "alpha6", "beta6", "gamma6",  # right shoulder
    "alpha7",  # right elbow
)  # fmt: skip
# The seated body's legs, appended after the paper's joints and DOF (module docstring).
LEG_JOINTS = (
    ("l_hip", 0),  # 12
    ("l_knee", 12),  # 13
    ("l_ankle", 13),  # 14
    ("r_hip", 0),  # 15
    ("r_knee", 15),  # 16
    ("r_ankle", 16),  # 17
)
LEG_DOF_NAMES = (
    "alpha8", "beta8", "gamma8",  # left hip: flexion, internal rotation, abduction
    "alpha9",  # left knee: flexion (hinge)
    "alpha10", "beta10", "gamma10",  # right hip
    "alpha11",  # right knee
)  # fmt: skip
# The paper's Greek names are accepted as aliases: "α4" == "alpha4".
_GREEK = {"α": "alpha", "β": "beta", "γ": "gamma"}
DOF_DESCRIPTIONS = {
    "root_x": "root (waist) location x, metres",
    "root_y": "root (waist) location y, metres",
    "root_z": "root (waist) location z, metres",
    "alpha0": "torso pitch, + leans forward",
    "beta0": "torso twist about the spine, + turns the chest to the subject's left",
    "gamma0": "torso side lean, + leans to the subject's right",
    "alpha1": "neck nod, + chin down/forward",
    "gamma1": "neck side tilt, + towards the subject's right",
    "alpha2": "left clavicle protraction, + shoulder forward",
    "gamma2": "left clavicle elevation, + shrug",
    "alpha3": "left shoulder flexion, + arm forward",
    "beta3": "left shoulder internal rotation (about the upper arm), + forearm inward",
    "gamma3": "left shoulder abduction, + arm out to the side",
    "alpha4": "left elbow flexion, 0 = straight",
    "alpha5": "right clavicle protraction",
    "gamma5": "right clavicle elevation",
    "alpha6": "right shoulder flexion",
    "beta6": "right shoulder internal rotation",
    "gamma6": "right shoulder abduction",
    "alpha7": "right elbow flexion",
    "alpha8": "left hip flexion, + thigh forward (90 = seated)",
    "beta8": "left hip internal rotation (about the thigh), + knee's front inward",
    "gamma8": "left hip abduction, + thigh out to the side",
    "alpha9": "left knee flexion, 0 = straight",
    "alpha10": "right hip flexion",
    "beta10": "right hip internal rotation",
    "gamma10": "right hip abduction",
    "alpha11": "right knee flexion",
}

# Anatomically plausible ranges, degrees, for a seated person: the PSO search space.
# The root location has no anatomical bound; fitting derives it from the data.
DOF_BOUNDS_DEG = {
    "alpha0": (-30.0, 60.0),
    "beta0": (-180.0, 180.0),
    "gamma0": (-35.0, 35.0),
    "alpha1": (-40.0, 60.0),
    "gamma1": (-40.0, 40.0),
    "alpha2": (-20.0, 30.0),
    "gamma2": (-15.0, 35.0),
    "alpha3": (-60.0, 160.0),
    "beta3": (-90.0, 90.0),
    "gamma3": (-20.0, 150.0),
    "alpha4": (0.0, 150.0),
    "alpha5": (-20.0, 30.0),
    "gamma5": (-15.0, 35.0),
    "alpha6": (-60.0, 160.0),
    "beta6": (-90.0, 90.0),
    "gamma6": (-20.0, 150.0),
    "alpha7": (0.0, 150.0),
}
# The seated body sits: its hips flex at least 30 degrees, the thighs forward of the torso (a
# thigh behind that is a standing or kneeling leg, which this body does not fit). With the
# anatomical -20, a torso turned round with its thighs pulled back to -20 fitted the Utrecht
# chair better than the true facing in 8 of 18 fits (ARCHITECTURE, "Real footage").
LEG_BOUNDS_DEG = {
    "alpha8": (30.0, 130.0),
    "beta8": (-60.0, 60.0),
    "gamma8": (-30.0, 60.0),
    "alpha9": (0.0, 150.0),
    "alpha10": (30.0, 130.0),
    "beta10": (-60.0, 60.0),
    "gamma10": (-30.0, 60.0),
    "alpha11": (0.0, 150.0),
}

# Per joint: the DOF driving (alpha, beta, gamma) and its sign; None = none.
_JOINT_DOFS = {
    "root": (("alpha0", 1), ("beta0", 1), ("gamma0", 1)),
    "clavicle_neck": (("alpha1", 1), None, ("gamma1", 1)),
    "clavicle_left": (("alpha2", 1), None, ("gamma2", 1)),
    "l_shoulder": (("alpha3", 1), ("beta3", 1), ("gamma3", 1)),
    "l_elbow": (("alpha4", 1), None, None),
    "clavicle_right": (("alpha5", 1), None, ("gamma5", -1)),
    "r_shoulder": (("alpha6", 1), ("beta6", -1), ("gamma6", -1)),
    "r_elbow": (("alpha7", 1), None, None),
    "l_hip": (("alpha8", 1), ("beta8", 1), ("gamma8", 1)),
    "l_knee": (("alpha9", -1), None, None),  # flexion swings the shank backwards
    "r_hip": (("alpha10", 1), ("beta10", -1), ("gamma10", -1)),
    "r_knee": (("alpha11", -1), None, None),
}
_HALF_TURN = np.pi / 2
# Rest rotations (joint frame relative to parent frame at the zero pose); others identity.
_REST_Z = {
    "clavicle_left": -_HALF_TURN,  # y -> +x (outward)
    "l_shoulder": -_HALF_TURN,  # y -> down the arm
    "clavicle_right": _HALF_TURN,  # mirror images
    "r_shoulder": _HALF_TURN,
    "l_hip": 2 * _HALF_TURN,  # y -> down the leg, x -> medial, z stays forward
    "r_hip": 2 * _HALF_TURN,  # its own mirror image
}


class Skeleton:
    """A skeleton as data: joints with their parents, the DOF vector's names (eq. 8 order)
    and bounds, which DOF turns which joint axis, and the rest rotations.

    :data:`UPPER` is the paper's (12 joints, 20 DOF, Table I); :data:`SEATED` appends the
    legs (18 joints, 28 DOF). The module constants (:data:`JOINT_NAMES`, :data:`N_DOF`, ...)
    are :data:`UPPER`'s.
    """

    def __init__(self, name, joints, dof_names, bounds_deg):
        self.name = name
        self.joints = tuple(joints)
        self.joint_names = tuple(n for n, _ in self.joints)
        self.parents = np.array([p for _, p in self.joints], dtype=np.int64)
        self.n_joints = len(self.joints)
        # the child joints of every joint (the bones hanging from it), in joint order
        self.children = tuple(tuple(c for c in range(self.n_joints) if self.parents[c] == j)
                              for j in range(self.n_joints))
        self.joint_index = {n: i for i, n in enumerate(self.joint_names)}
        self.dof_names = tuple(dof_names)
        self.n_dof = len(self.dof_names)
        self.dof_index = {n: i for i, n in enumerate(self.dof_names)}
        self.bounds_deg = dict(bounds_deg)
        # per joint and axis the DOF index and sign; n_dof indexes a zero column
        self.dof_of = np.full((self.n_joints, 3), self.n_dof, dtype=np.int64)
        self.dof_sign = np.zeros((self.n_joints, 3))
        for joint, axes in _JOINT_DOFS.items():
            if joint not in self.joint_index:
                continue
            for k, axis in enumerate(axes):
                if axis is not None:
                    self.dof_of[self.joint_index[joint], k] = self.dof_index[axis[0]]
                    self.dof_sign[self.joint_index[joint], k] = axis[1]
        self.rest = np.tile(np.eye(3), (self.n_joints, 1, 1))
        for joint, angle in _REST_Z.items():
            if joint in self.joint_index:
                self.rest[self.joint_index[joint]] = rot_z(np.array(angle))

    def __repr__(self):
        return f"Skeleton({self.name!r}: {self.n_joints} joints, {self.n_dof} DOF)"

    @property
    def has_legs(self):
        return "l_hip" in self.joint_index


JOINT_NAMES = tuple(name for name, _ in JOINTS)
PARENTS = np.array([parent for _, parent in JOINTS], dtype=np.int64)
N_JOINTS = len(JOINTS)
JOINT_INDEX = {name: i for i, name in enumerate(JOINT_NAMES)}
DOF_NAMES = DOF_NAMES_UPPER
N_DOF = len(DOF_NAMES)
DOF_INDEX = {name: i for i, name in enumerate(DOF_NAMES)}
ROTATION_DOFS = DOF_NAMES[3:]
ALL_DOF_NAMES = DOF_NAMES_UPPER + LEG_DOF_NAMES


def canonical_dof_name(name, names=ALL_DOF_NAMES):
    """Map a DOF name or its Greek alias (``"α4"``) to the ASCII name (``"alpha4"``).

    Raises
    ------
    KeyError
        If the name is not one of ``names`` (default: the seated body's, which hold the
        paper's); the message lists the valid names.
    """
    ascii_name = name
    if name and name[0] in _GREEK:
        ascii_name = _GREEK[name[0]] + name[1:]
    if ascii_name not in names:
        raise KeyError(f"unknown DOF name {name!r}; valid names: {', '.join(names)}")
    return ascii_name


# --- rotations ----------------------------------------------------------------------
def rot_x(a):
    """Rotation matrices about x. ``a`` : (...) radians -> (..., 3, 3)."""
    c, s = np.cos(a), np.sin(a)
    o, z = np.ones_like(a), np.zeros_like(a)
    return np.stack([o, z, z, z, c, -s, z, s, c], axis=-1).reshape(*np.shape(a), 3, 3)


def rot_y(a):
    """Rotation matrices about y. ``a`` : (...) radians -> (..., 3, 3)."""
    c, s = np.cos(a), np.sin(a)
    o, z = np.ones_like(a), np.zeros_like(a)
    return np.stack([c, z, s, z, o, z, -s, z, c], axis=-1).reshape(*np.shape(a), 3, 3)


def rot_z(a):
    """Rotation matrices about z. ``a`` : (...) radians -> (..., 3, 3)."""
    c, s = np.cos(a), np.sin(a)
    o, z = np.ones_like(a), np.zeros_like(a)
    return np.stack([c, -s, z, s, c, z, z, z, o], axis=-1).reshape(*np.shape(a), 3, 3)


def euler_xzy(alpha, beta, gamma):
    """Joint rotation ``Rx(alpha) @ Rz(gamma) @ Ry(beta)``; radians, (...) -> (..., 3, 3).

    The product written out (one array built instead of three and two matrix products: the
    kinematics run for every particle of every batch)."""
    ca, sa = np.cos(alpha), np.sin(alpha)
    cb, sb = np.cos(beta), np.sin(beta)
    cg, sg = np.cos(gamma), np.sin(gamma)
    ca, sa, cb, sb, cg, sg = np.broadcast_arrays(ca, sa, cb, sb, cg, sg)
    return np.stack([cg * cb, -sg, cg * sb,
                     ca * sg * cb + sa * sb, ca * cg, ca * sg * sb - sa * cb,
                     sa * sg * cb - ca * sb, sa * cg, sa * sg * sb + ca * cb],
                    axis=-1).reshape(*ca.shape, 3, 3)


UPPER = Skeleton("upper", JOINTS, DOF_NAMES_UPPER, DOF_BOUNDS_DEG)
SEATED = Skeleton("seated", JOINTS + LEG_JOINTS, ALL_DOF_NAMES,
                  {**DOF_BOUNDS_DEG, **LEG_BOUNDS_DEG})
SKELETONS = {"upper": UPPER, "seated": SEATED}


def skeleton_for(n_dof):
    """The skeleton whose DOF vector has ``n_dof`` entries (20: :data:`UPPER`, 28:
    :data:`SEATED`).

    Raises
    ------
    ValueError
        For any other length.
    """
    for skeleton in SKELETONS.values():
        if skeleton.n_dof == n_dof:
            return skeleton
    sizes = " or ".join(str(k.n_dof) for k in SKELETONS.values())
    raise ValueError(f"a pose has {sizes} DOF, got {n_dof}")


def base_rotation(up=(0.0, 0.0, 1.0)):
    """Rotation (3, 3) from the model frame to the world frame for a given world up.

    Model ``+y`` goes to ``up``. For ``up = +z`` the person faces ``-y`` and their left is
    ``+x``; for any other up the z-up base is turned by the smallest rotation taking
    ``+z`` onto ``up`` (a half turn about ``x`` when ``up = -z``). Computed once per
    direction (the kinematics ask for it every batch); each call gets its own copy.

    Parameters
    ----------
    up : (3,) array_like
        World up direction (any length > 0).
    """
    up = np.asarray(up, dtype=np.float64)
    if up.shape != (3,) or not np.isfinite(up).all() or not np.any(up):
        raise ValueError(f"world up must be a finite non-zero 3-vector, got {up!r}")
    return _base_rotation(tuple(float(v) for v in up)).copy()


@functools.lru_cache(maxsize=64)
def _base_rotation(up):
    """:func:`base_rotation` of a checked ``up`` tuple, cached."""
    up = np.asarray(up, dtype=np.float64)
    up = up / np.linalg.norm(up)
    base_zup = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])
    z = np.array([0.0, 0.0, 1.0])
    axis = np.cross(z, up)
    s, c = np.linalg.norm(axis), float(np.dot(z, up))
    if s < 1e-12:
        align = np.eye(3) if c > 0 else np.diag([1.0, -1.0, -1.0])
    else:
        k = axis / s
        kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
        align = np.eye(3) + s * kx + (1 - c) * kx @ kx
    return align @ base_zup


def joint_offsets(shape, skeleton=None):
    """Bone offsets (J, 3), metres: each joint's origin in its parent's frame.

    Parameters
    ----------
    shape : glpose.shape.SubjectShape
    skeleton : Skeleton, optional
        Default :data:`UPPER` (J = 12); :data:`SEATED` adds the legs (J = 18).
    """
    skeleton = skeleton or UPPER
    off = np.zeros((skeleton.n_joints, 3))
    top = (0.0, shape.torso_length, 0.0)
    for name in ("clavicle_neck", "clavicle_left", "clavicle_right"):
        off[JOINT_INDEX[name]] = top
    off[JOINT_INDEX["head_base"]] = (0.0, shape.neck_length, 0.0)
    off[JOINT_INDEX["head_top"]] = (0.0, shape.head_height, 0.0)
    # The shoulder sits a little below the clavicle (clavicle-frame x points down).
    drop = shape.shoulder_drop
    off[JOINT_INDEX["l_shoulder"]] = (drop, 0.5 * shape.shoulder_width, 0.0)
    off[JOINT_INDEX["r_shoulder"]] = (-drop, 0.5 * shape.shoulder_width, 0.0)  # mirrored x
    for side in "lr":
        off[JOINT_INDEX[f"{side}_elbow"]] = (0.0, shape.upper_arm_length, 0.0)
        off[JOINT_INDEX[f"{side}_wrist"]] = (0.0, shape.forearm_length, 0.0)
    if skeleton.has_legs:
        index = skeleton.joint_index
        # the hips sit below the waist (root frame), left at +x
        off[index["l_hip"]] = (0.5 * shape.hip_width, -shape.hip_drop, 0.0)
        off[index["r_hip"]] = (-0.5 * shape.hip_width, -shape.hip_drop, 0.0)
        for side in "lr":
            off[index[f"{side}_knee"]] = (0.0, shape.thigh_length, 0.0)
            off[index[f"{side}_ankle"]] = (0.0, shape.shank_length, 0.0)
    return off


def forward_kinematics(poses, shape, up=(0.0, 0.0, 1.0), base=None):
    """Vectorised forward kinematics (eqs. 3 and 5).

    Parameters
    ----------
    poses : (P, D) or (D,) array_like, float
        DOF vectors in the order of eq. 8 (:data:`DOF_NAMES`); root location in metres,
        angles in **radians**. D = 20 is the paper's skeleton, D = 28 the seated body with
        legs (:func:`skeleton_for`).
    shape : glpose.shape.SubjectShape
        Fixed limb lengths.
    up : (3,) array_like
        World up direction (see :func:`base_rotation`).
    base : (3, 3) array_like, optional
        Explicit model-to-world rotation replacing ``base_rotation(up)``; the identity
        gives joint transforms in the model frame.

    Returns
    -------
    transforms : (P, J, 4, 4) float64
        World transform of every joint frame (joint -> world), in the skeleton's joint
        order (J = 12: :data:`JOINT_NAMES`; J = 18 with the legs).
    positions : (P, J, 3) float64
        World positions of the joints, metres.
    """
    poses = np.asarray(poses, dtype=np.float64)
    single = poses.ndim == 1
    poses = np.atleast_2d(poses)
    if poses.ndim != 2:
        raise ValueError(f"poses must have shape (P, {N_DOF}), got {poses.shape}")
    try:
        skeleton = skeleton_for(poses.shape[1])
    except ValueError:
        raise ValueError(f"poses must have shape (P, {N_DOF}) or (P, {SEATED.n_dof}), got "
                         f"{poses.shape}") from None
    n, n_joints = poses.shape[0], skeleton.n_joints
    # 1. per-joint Euler angles (P x J x 3), mirrored signs on the right chain
    padded = np.concatenate([poses, np.zeros((n, 1))], axis=1)
    angles = padded[:, skeleton.dof_of] * skeleton.dof_sign
    # 2. local rotations (P x J x 3 x 3): R_rest @ Rx(a) @ Rz(g) @ Ry(b)
    local_rot = skeleton.rest @ euler_xzy(angles[..., 0], angles[..., 1], angles[..., 2])
    base = base_rotation(up) if base is None else np.asarray(base, dtype=np.float64)
    local_rot[:, 0] = base @ local_rot[:, 0]
    local = np.zeros((n, n_joints, 4, 4))
    local[..., :3, :3] = local_rot
    local[..., :3, 3] = joint_offsets(shape, skeleton)
    local[..., 3, 3] = 1.0
    local[:, 0, :3, 3] = poses[:, :3]
    # 3. chain down the tree (loop over joints, never over particles)
    world = np.empty_like(local)
    parents = skeleton.parents
    for j in range(n_joints):
        world[:, j] = local[:, j] if parents[j] < 0 else world[:, parents[j]] @ local[:, j]
    positions = world[..., :3, 3].copy()
    if single:
        return world[0], positions[0]
    return world, positions


# --- poses --------------------------------------------------------------------------
@dataclass
class Pose:
    """One pose with named access, stored as the eq. 8 vector.

    ``pose["alpha4"]``, ``pose["α4"]`` and ``pose["root_x"]`` read and write single DOFs,
    angles in **degrees**, the root in metres (the units of pose files);
    :attr:`vector` holds the radians/metres array the kinematics take.

    Attributes
    ----------
    vector : (20,) or (28,) float64
        root location (metres) then 17 angles (radians), eq. 8 order; the seated body's
        pose has 8 leg angles after them (:data:`SEATED`).
    """

    vector: np.ndarray

    def __post_init__(self):
        self.vector = np.array(self.vector, dtype=np.float64).reshape(-1)
        skeleton_for(len(self.vector))  # 20 or 28 DOF
        if not np.isfinite(self.vector).all():
            raise ValueError("pose values must be finite")

    @property
    def skeleton(self):
        """:data:`UPPER` or :data:`SEATED`, by the vector's length."""
        return skeleton_for(len(self.vector))

    @classmethod
    def zeros(cls, skeleton=None):
        return cls(np.zeros((skeleton or UPPER).n_dof))

    def _index(self, name):
        names = self.skeleton.dof_names
        return self.skeleton.dof_index[canonical_dof_name(name, names)]

    def __getitem__(self, name):
        i = self._index(name)
        return float(self.vector[i] if i < 3 else np.degrees(self.vector[i]))

    def __setitem__(self, name, value):
        i = self._index(name)
        self.vector[i] = value if i < 3 else np.radians(value)

    def to_dict(self):
        """``{name: value}`` with angles in degrees and the root in metres."""
        return {name: self[name] for name in self.skeleton.dof_names}

    def with_legs(self, legs=None):
        """This pose on the seated body (:data:`SEATED`): the same 20 DOF, then the legs'
        ``legs`` (8 radians; default :func:`seated_legs`). A seated pose is returned as a
        copy with its own legs unless ``legs`` is given."""
        legs = seated_legs() if legs is None and len(self.vector) == N_DOF else legs
        if legs is None:
            return Pose(self.vector)
        return Pose(np.r_[self.vector[:N_DOF], np.asarray(legs, dtype=np.float64)])

    @classmethod
    def from_dict(cls, dof, path=None):
        """Build a pose from ``{name: value}`` (degrees / metres); all 20 names required,
        or all 28 of the seated body when any leg DOF is given.

        Raises
        ------
        InputError
            On missing, unknown or non-numeric entries; the message lists the valid names.
        """
        if not isinstance(dof, dict):
            raise InputError(f'"dof" must be an object of name: value, got '
                             f'{type(dof).__name__}', path)
        try:
            legs = any(canonical_dof_name(k) in LEG_DOF_NAMES for k in dof
                       if isinstance(k, str))
        except KeyError:
            legs = False
        pose = cls.zeros(SEATED if legs else UPPER)
        names = pose.skeleton.dof_names
        seen = set()
        for key, value in dof.items():
            try:
                name = canonical_dof_name(key, names)
            except KeyError:
                raise InputError(
                    f"unknown DOF name {key!r}; valid names: {', '.join(names)}", path
                ) from None
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise InputError(f"DOF {key!r} must be a number, got {value!r}", path)
            if not _finite(value):
                raise InputError(f"DOF {key!r} is not finite ({value!r})", path)
            pose[name] = float(value)
            seen.add(name)
        missing = [n for n in names if n not in seen]
        if missing:
            raise InputError(
                f"missing DOF {', '.join(missing)}; a pose file lists all of: "
                f"{', '.join(names)}",
                path,
            )
        return pose

    @classmethod
    def load(cls, path):
        """Read a pose file ``{"dof": {name: value, ...}}`` (degrees, metres)."""
        data = _read_json(path)
        if not isinstance(data, dict) or "dof" not in data:
            raise InputError('expected a JSON object with a "dof" entry', path)
        return cls.from_dict(data["dof"], path)

    def save(self, path, overwrite=False, **extra):
        """Write the pose file atomically; refuses to replace a file unless ``overwrite``."""
        write_json(path, {"dof": self.to_dict(), **extra}, overwrite=overwrite)


def neutral_seated_pose(root=(0.0, 0.0, 0.70)):
    """A neutral seated pose: upright, upper arms slightly forward, forearms forward on a
    table (elbows ~80°). ``root`` is the waist location in metres (default z-up scene)."""
    pose = Pose.zeros()
    pose["root_x"], pose["root_y"], pose["root_z"] = root
    pose["alpha0"] = 5.0
    pose["alpha1"] = 5.0
    for shoulder, elbow, twist, abduct in (("alpha3", "alpha4", "beta3", "gamma3"),
                                           ("alpha6", "alpha7", "beta6", "gamma6")):
        pose[shoulder], pose[elbow], pose[twist], pose[abduct] = 25.0, 80.0, 15.0, 12.0
    return pose


def seated_legs():
    """The legs of a person sitting on a chair, radians in :data:`LEG_DOF_NAMES` order:
    thighs forward and level, slightly apart, shanks hanging straight down."""
    values = {"alpha8": 90.0, "gamma8": 6.0, "alpha9": 90.0,
              "alpha10": 90.0, "gamma10": 6.0, "alpha11": 90.0}
    return np.radians([values.get(name, 0.0) for name in LEG_DOF_NAMES])


def dof_bounds(root_low, root_high, skeleton=None):
    """Search bounds (2, D) in radians/metres: the anatomical angle ranges plus a box for
    the root location.

    Parameters
    ----------
    root_low, root_high : (3,) array_like
        Lower and upper corner of the root location box, metres.
    skeleton : Skeleton, optional
        Default :data:`UPPER` (D = 20); :data:`SEATED` adds the legs' ranges (D = 28).
    """
    skeleton = skeleton or UPPER
    bounds = np.zeros((2, skeleton.n_dof))
    bounds[0, :3], bounds[1, :3] = root_low, root_high
    for name, (lo, hi) in skeleton.bounds_deg.items():
        bounds[:, skeleton.dof_index[name]] = np.radians([lo, hi])
    if not (bounds[0] <= bounds[1]).all():
        raise ValueError("root_low must not exceed root_high")
    return bounds


# --- JSON input shared by pose, shape and joint files ------------------------------
def _finite(value):
    """True if the number ``value`` is finite as a float (an int beyond 1e308 is not)."""
    try:
        return bool(np.isfinite(float(value)))
    except OverflowError:
        return False


def _read_json(path):
    """A JSON file's value; InputError naming the file when it is missing, not UTF-8 text,
    not JSON, nested absurdly deep, or holds NaN/Infinity (which JSON does not have)."""

    def refuse_constant(name):
        raise InputError(f"not valid JSON ({name} is not a JSON number)", path)

    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f, parse_constant=refuse_constant)
    except FileNotFoundError:
        raise InputError("file not found", path) from None
    except IsADirectoryError:
        raise InputError("is a folder, expected a JSON file", path) from None
    except UnicodeDecodeError:
        raise InputError("not a UTF-8 text file (expected JSON)", path) from None
    except json.JSONDecodeError as e:
        raise InputError(f"not valid JSON ({e})", path) from None
    except RecursionError:
        raise InputError("not valid JSON (nested too deeply)", path) from None
