"""The skeleton layer: 12 joints, 20 degrees of freedom (paper §V-A, eq. 3, Table I, eq. 8).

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
JOINT_NAMES = tuple(name for name, _ in JOINTS)
PARENTS = np.array([parent for _, parent in JOINTS], dtype=np.int64)
N_JOINTS = len(JOINTS)
JOINT_INDEX = {name: i for i, name in enumerate(JOINT_NAMES)}

# --- degrees of freedom (Table I, in the order of eq. 8) -----------------------------
DOF_NAMES = (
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
N_DOF = len(DOF_NAMES)
DOF_INDEX = {name: i for i, name in enumerate(DOF_NAMES)}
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
ROTATION_DOFS = DOF_NAMES[3:]

# Per joint: the DOF index driving (alpha, beta, gamma) and its sign; -1 = none.
_JOINT_DOFS = {
    "root": ((3, 1), (4, 1), (5, 1)),
    "clavicle_neck": ((6, 1), (-1, 0), (7, 1)),
    "clavicle_left": ((8, 1), (-1, 0), (9, 1)),
    "l_shoulder": ((10, 1), (11, 1), (12, 1)),
    "l_elbow": ((13, 1), (-1, 0), (-1, 0)),
    "clavicle_right": ((14, 1), (-1, 0), (15, -1)),
    "r_shoulder": ((16, 1), (17, -1), (18, -1)),
    "r_elbow": ((19, 1), (-1, 0), (-1, 0)),
}
_DOF_OF = np.full((N_JOINTS, 3), N_DOF, dtype=np.int64)  # N_DOF indexes a zero column
_DOF_SIGN = np.zeros((N_JOINTS, 3))
for _name, _axes in _JOINT_DOFS.items():
    for _k, (_idx, _sign) in enumerate(_axes):
        if _idx >= 0:
            _DOF_OF[JOINT_INDEX[_name], _k] = _idx
            _DOF_SIGN[JOINT_INDEX[_name], _k] = _sign


def canonical_dof_name(name):
    """Map a DOF name or its Greek alias (``"α4"``) to the ASCII name (``"alpha4"``).

    Raises
    ------
    KeyError
        If the name is not one of :data:`DOF_NAMES`; the message lists the valid names.
    """
    ascii_name = name
    if name and name[0] in _GREEK:
        ascii_name = _GREEK[name[0]] + name[1:]
    if ascii_name not in DOF_INDEX:
        raise KeyError(f"unknown DOF name {name!r}; valid names: {', '.join(DOF_NAMES)}")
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


_HALF_TURN = np.pi / 2
# Rest rotations (joint frame relative to parent frame at the zero pose).
_REST = np.tile(np.eye(3), (N_JOINTS, 1, 1))
_REST[JOINT_INDEX["clavicle_left"]] = rot_z(np.array(-_HALF_TURN))  # y -> +x (outward)
_REST[JOINT_INDEX["l_shoulder"]] = rot_z(np.array(-_HALF_TURN))  # y -> down the arm
_REST[JOINT_INDEX["clavicle_right"]] = rot_z(np.array(_HALF_TURN))  # mirror images
_REST[JOINT_INDEX["r_shoulder"]] = rot_z(np.array(_HALF_TURN))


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


def joint_offsets(shape):
    """Bone offsets (12, 3), metres: each joint's origin in its parent's frame.

    Parameters
    ----------
    shape : glpose.shape.SubjectShape
    """
    off = np.zeros((N_JOINTS, 3))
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
    return off


def forward_kinematics(poses, shape, up=(0.0, 0.0, 1.0), base=None):
    """Vectorised forward kinematics (eqs. 3 and 5).

    Parameters
    ----------
    poses : (P, 20) or (20,) array_like, float
        DOF vectors in the order of eq. 8 (:data:`DOF_NAMES`); root location in metres,
        angles in **radians**.
    shape : glpose.shape.SubjectShape
        Fixed limb lengths.
    up : (3,) array_like
        World up direction (see :func:`base_rotation`).
    base : (3, 3) array_like, optional
        Explicit model-to-world rotation replacing ``base_rotation(up)``; the identity
        gives joint transforms in the model frame.

    Returns
    -------
    transforms : (P, 12, 4, 4) float64
        World transform of every joint frame (joint -> world), in :data:`JOINT_NAMES` order.
    positions : (P, 12, 3) float64
        World positions of the joints, metres.
    """
    poses = np.asarray(poses, dtype=np.float64)
    single = poses.ndim == 1
    poses = np.atleast_2d(poses)
    if poses.ndim != 2 or poses.shape[1] != N_DOF:
        raise ValueError(f"poses must have shape (P, {N_DOF}), got {poses.shape}")
    n = poses.shape[0]
    # 1. per-joint Euler angles (P x 12 x 3), mirrored signs on the right chain
    padded = np.concatenate([poses, np.zeros((n, 1))], axis=1)
    angles = padded[:, _DOF_OF] * _DOF_SIGN
    # 2. local rotations (P x 12 x 3 x 3): R_rest @ Rx(a) @ Rz(g) @ Ry(b)
    local_rot = _REST @ euler_xzy(angles[..., 0], angles[..., 1], angles[..., 2])
    base = base_rotation(up) if base is None else np.asarray(base, dtype=np.float64)
    local_rot[:, 0] = base @ local_rot[:, 0]
    local = np.zeros((n, N_JOINTS, 4, 4))
    local[..., :3, :3] = local_rot
    local[..., :3, 3] = joint_offsets(shape)
    local[..., 3, 3] = 1.0
    local[:, 0, :3, 3] = poses[:, :3]
    # 3. chain down the tree (loop over joints, never over particles)
    world = np.empty_like(local)
    for j in range(N_JOINTS):
        world[:, j] = local[:, j] if PARENTS[j] < 0 else world[:, PARENTS[j]] @ local[:, j]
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
    vector : (20,) float64
        root location (metres) then 17 angles (radians), eq. 8 order.
    """

    vector: np.ndarray

    def __post_init__(self):
        self.vector = np.array(self.vector, dtype=np.float64).reshape(-1)
        if self.vector.shape != (N_DOF,):
            raise ValueError(f"a pose has {N_DOF} DOF, got {self.vector.shape[0]}")
        if not np.isfinite(self.vector).all():
            raise ValueError("pose values must be finite")

    @classmethod
    def zeros(cls):
        return cls(np.zeros(N_DOF))

    def __getitem__(self, name):
        i = DOF_INDEX[canonical_dof_name(name)]
        return float(self.vector[i] if i < 3 else np.degrees(self.vector[i]))

    def __setitem__(self, name, value):
        i = DOF_INDEX[canonical_dof_name(name)]
        self.vector[i] = value if i < 3 else np.radians(value)

    def to_dict(self):
        """``{name: value}`` with angles in degrees and the root in metres."""
        return {name: self[name] for name in DOF_NAMES}

    @classmethod
    def from_dict(cls, dof, path=None):
        """Build a pose from ``{name: value}`` (degrees / metres); all 20 names required.

        Raises
        ------
        InputError
            On missing, unknown or non-numeric entries; the message lists the valid names.
        """
        if not isinstance(dof, dict):
            raise InputError(f'"dof" must be an object of name: value, got '
                             f'{type(dof).__name__}', path)
        pose = cls.zeros()
        seen = set()
        for key, value in dof.items():
            try:
                name = canonical_dof_name(key)
            except KeyError:
                raise InputError(
                    f"unknown DOF name {key!r}; valid names: {', '.join(DOF_NAMES)}", path
                ) from None
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise InputError(f"DOF {key!r} must be a number, got {value!r}", path)
            if not _finite(value):
                raise InputError(f"DOF {key!r} is not finite ({value!r})", path)
            pose[name] = float(value)
            seen.add(name)
        missing = [n for n in DOF_NAMES if n not in seen]
        if missing:
            raise InputError(
                f"missing DOF {', '.join(missing)}; a pose file lists all of: "
                f"{', '.join(DOF_NAMES)}",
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


def dof_bounds(root_low, root_high):
    """Search bounds (2, 20) in radians/metres: the anatomical angle ranges plus a box for
    the root location.

    Parameters
    ----------
    root_low, root_high : (3,) array_like
        Lower and upper corner of the root location box, metres.
    """
    bounds = np.zeros((2, N_DOF))
    bounds[0, :3], bounds[1, :3] = root_low, root_high
    for name, (lo, hi) in DOF_BOUNDS_DEG.items():
        bounds[:, DOF_INDEX[name]] = np.radians([lo, hi])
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
