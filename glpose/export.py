"""Motion-capture exports of a fitted pose sequence: BVH, joint CSV and mesh sequences.

BVH layout
----------
The BVH skeleton has the 12 joints of :data:`glpose.skeleton.JOINTS`, under their glpose
names and with the same parents; the three clavicle orientations are three sibling joints
(``clavicle_neck``, ``clavicle_left``, ``clavicle_right``) with the same offset from the
root. The leaves ``head_top``, ``l_wrist`` and ``r_wrist`` are full ``JOINT`` entries (three
rotation channels, always zero) each ending in an ``End Site`` :data:`END_SITE_LENGTH`
further along its incoming bone, so every one of the 12 joint positions is a named BVH
joint that a reader can recover.

Rest rotations are folded into the channels. Let ``C_j`` be joint ``j``'s rest orientation
in the model frame (the product of the rest rotations from the root down to ``j``;
``C_root = I``) and ``W_j`` its world rotation from
:func:`glpose.skeleton.forward_kinematics`. The BVH joint frame is ``B_j = W_j C_j^-1``,
axis-aligned with the model frame at the zero pose, so

* the ``OFFSET`` of ``j`` is ``C_parent @ offset_j`` (the HIERARCHY is the zero pose in the
  model frame: ``+y`` up the spine, ``+x`` the subject's left, ``+z`` forward);
* the local rotation is ``Q_j = B_parent^-1 B_j = C_j Rdof_j C_j^-1``; at the root
  ``Q_root = base_rotation(up) @ Rdof_root`` and the position channels are the root
  location, so the MOTION is in the world frame given by ``up`` (pass ``up=(0, 1, 0)`` for
  tools that expect a y-up BVH).

Every ``Q_j`` is written as Euler angles in degrees in the channel order ``Xrotation
Zrotation Yrotation``: ``Q = Rx(x) @ Rz(z) @ Ry(y)`` (BVH applies the listed channels
left to right, which is the glpose Euler convention of :func:`glpose.skeleton.euler_xzy`).
Lengths are written in centimetres by default (``units="cm"``, what most BVH tools
expect); ``"m"`` and ``"mm"`` are accepted too.
"""

import os

import numpy as np

from .body import DEFAULT_LEVEL, export_mesh
from .fileio import write_text_atomic
from .shape import SubjectShape
from .skeleton import (
    JOINT_NAMES,
    N_DOF,
    N_JOINTS,
    PARENTS,
    forward_kinematics,
    joint_offsets,
)

UNIT_SCALE = {"m": 1.0, "cm": 100.0, "mm": 1000.0}  # BVH length units, per metre
END_SITE_LENGTH = 0.05  # End Site beyond each leaf joint along its bone, metres
DEFAULT_FRAME_TIME = 1.0 / 25.0  # seconds per frame (25 fps video)
MESH_FORMATS = ("obj", "ply", "glb")
_GIMBAL_EPS = 1e-9  # |cos| of the middle Euler angle below which the twist is set to 0
_CHILDREN = [[c for c in range(N_JOINTS) if PARENTS[c] == j] for j in range(N_JOINTS)]


def _check_poses(poses, path=None):
    where = "" if path is None else f"{os.fspath(path)}: "
    poses = np.asarray(poses, dtype=np.float64)
    if poses.ndim == 1:
        poses = poses[None]
    if poses.ndim != 2 or poses.shape[1] != N_DOF or poses.shape[0] == 0:
        raise ValueError(f"{where}poses must have shape (F, {N_DOF}) with F >= 1, got "
                         f"{poses.shape}")
    if not np.isfinite(poses).all():
        raise ValueError(f"{where}refusing to write non-finite poses (NaN or Infinity)")
    return poses


# --- rotations ------------------------------------------------------------------------
def euler_xzy_degrees(rotations):
    """Decompose rotations as ``R = Rx(x) @ Rz(z) @ Ry(y)`` (BVH ``Xrotation Zrotation
    Yrotation``).

    Parameters
    ----------
    rotations : (..., 3, 3) array_like
        Rotation matrices.

    Returns
    -------
    angles : (..., 3) float64
        ``(x, z, y)`` in **degrees**, in channel order; ``z`` in [-90, 90]. At gimbal lock
        (``|z| = 90``) ``y`` is set to 0 and ``x`` carries the whole remaining rotation.
    """
    R = np.asarray(rotations, dtype=np.float64)
    # R = [[cz cy, -sz, cz sy], [., cx cz, .], [., sx cz, .]]
    z = np.arcsin(np.clip(-R[..., 0, 1], -1.0, 1.0))
    locked = np.cos(z) < _GIMBAL_EPS
    x = np.where(locked, np.arctan2(-R[..., 1, 2], R[..., 2, 2]),
                 np.arctan2(R[..., 2, 1], R[..., 1, 1]))  # fmt: skip
    y = np.where(locked, 0.0, np.arctan2(R[..., 0, 2], R[..., 0, 0]))
    return np.degrees(np.stack([x, z, y], axis=-1))


def bvh_rest_rotations():
    """Rest orientation ``C_j`` (12, 3, 3) of every joint frame in the model frame
    (the zero pose with an identity base); ``C_root = I``."""
    T, _ = forward_kinematics(np.zeros(N_DOF), SubjectShape(), base=np.eye(3))  # any lengths
    return T[:, :3, :3]


def bvh_channels(poses, shape, up=(0.0, 0.0, 1.0)):
    """BVH joint offsets and per-frame channel values (module docstring), metres/degrees.

    Parameters
    ----------
    poses : (F, 20) array_like
        Radians / metres, eq. 8 order.
    shape : glpose.shape.SubjectShape
    up : (3,) array_like
        World up direction (see :func:`glpose.skeleton.base_rotation`).

    Returns
    -------
    offsets : (12, 3) float64
        BVH ``OFFSET`` of each joint in its parent's BVH frame, metres (root: zeros).
    end_sites : (12, 3) float64
        ``End Site`` offset of each leaf joint, metres; zeros for inner joints.
    root_position : (F, 3) float64
        Root location, metres, world frame.
    angles : (F, 12, 3) float64
        ``(Xrotation, Zrotation, Yrotation)`` of every joint, degrees.
    """
    poses = _check_poses(poses)
    C = bvh_rest_rotations()
    W, X = forward_kinematics(poses, shape, up=up)
    B = W[..., :3, :3] @ np.swapaxes(C, -1, -2)  # F x 12 x 3 x 3: B_j = W_j C_j^-1
    Q = B.copy()
    Q[:, 1:] = np.swapaxes(B[:, PARENTS[1:]], -1, -2) @ B[:, 1:]  # B_parent^-1 B_j
    local = joint_offsets(shape)
    offsets = np.zeros((N_JOINTS, 3))
    offsets[1:] = np.einsum("jab,jb->ja", C[PARENTS[1:]], local[1:])
    end_sites = np.zeros((N_JOINTS, 3))
    for j in range(N_JOINTS):
        if not _CHILDREN[j]:
            d = C[j] @ local[j]
            end_sites[j] = END_SITE_LENGTH * d / np.linalg.norm(d)
    return offsets, end_sites, X[:, 0].copy(), euler_xzy_degrees(Q)


def _fmt(values):
    values = np.round(np.ravel(values), 6) + 0.0  # + 0.0: no "-0.000000"
    return " ".join(f"{v:.6f}" for v in values)


def _hierarchy(j, depth, offsets, end_sites, lines, order):
    """Append joint ``j``'s HIERARCHY block (and its subtree) to ``lines``, depth first."""
    pad = "\t" * depth
    order.append(j)
    if j == 0:
        lines.append(f"ROOT {JOINT_NAMES[j]}")
        channels = "CHANNELS 6 Xposition Yposition Zposition Xrotation Zrotation Yrotation"
    else:
        lines.append(f"{pad}JOINT {JOINT_NAMES[j]}")
        channels = "CHANNELS 3 Xrotation Zrotation Yrotation"
    lines.extend([f"{pad}{{", f"{pad}\tOFFSET {_fmt(offsets[j])}", f"{pad}\t{channels}"])
    for c in _CHILDREN[j]:
        _hierarchy(c, depth + 1, offsets, end_sites, lines, order)
    if not _CHILDREN[j]:
        lines.extend([f"{pad}\tEnd Site", f"{pad}\t{{",
                      f"{pad}\t\tOFFSET {_fmt(end_sites[j])}", f"{pad}\t}}"])  # fmt: skip
    lines.append(f"{pad}}}")


def write_bvh(path, poses, shape, up=(0.0, 0.0, 1.0), frame_time=DEFAULT_FRAME_TIME,
              units="cm", overwrite=False):  # fmt: skip
    """Write a pose sequence as a BVH motion-capture file (layout: module docstring).

    Parameters
    ----------
    path : str or os.PathLike
        Output ``.bvh`` file; written atomically.
    poses : (F, 20) or (20,) array_like, float
        One pose per frame, eq. 8 order: root location in metres, angles in **radians**.
    shape : glpose.shape.SubjectShape
        Limb lengths of the subject (the HIERARCHY offsets).
    up : (3,) array_like
        World up direction of the motion (see :func:`glpose.skeleton.base_rotation`).
    frame_time : float
        Seconds per frame (default 1/25 s).
    units : {"cm", "m", "mm"}
        Length unit of offsets and root positions in the file.
    overwrite : bool
        Replace an existing file; otherwise :class:`FileExistsError`.

    Returns
    -------
    path : str
    """
    if units not in UNIT_SCALE:
        raise ValueError(f"unknown BVH units {units!r}; valid: {', '.join(UNIT_SCALE)}")
    frame_time = float(frame_time)
    if not np.isfinite(frame_time) or frame_time <= 0:
        raise ValueError(f"frame_time must be a positive number of seconds, got {frame_time}")
    offsets, end_sites, root_position, angles = bvh_channels(_check_poses(poses, path), shape, up)
    scale = UNIT_SCALE[units]
    lines = ["HIERARCHY"]
    order = []  # joints in file (depth-first) order: the order of the MOTION columns
    _hierarchy(0, 0, offsets * scale, end_sites * scale, lines, order)
    n = len(root_position)
    lines += ["MOTION", f"Frames: {n}", f"Frame Time: {frame_time:.8f}"]
    motion = np.concatenate([root_position * scale, angles[:, order].reshape(n, -1)], axis=1)
    lines += [_fmt(row) for row in motion]
    path = os.fspath(path)
    write_text_atomic(path, "\n".join(lines) + "\n", overwrite)
    return path


# --- joint positions ------------------------------------------------------------------
def write_joints_csv(path, joint_positions, frame_indices=None, overwrite=False, times=None):
    """Write joint positions as CSV: ``frame[,time_s],root_x,root_y,root_z,...`` (metres).

    Parameters
    ----------
    path : str or os.PathLike
        Output ``.csv`` file; written atomically.
    joint_positions : (F, 12, 3) or (12, 3) array_like, float
        World joint positions, metres, in :data:`glpose.skeleton.JOINT_NAMES` order.
    frame_indices : (F,) array_like of int, optional
        Frame number of each row (default ``0 .. F-1``).
    overwrite : bool
        Replace an existing file; otherwise :class:`FileExistsError`.
    times : (F,) array_like of float, optional
        Seconds from the start of the recording of each row: adds a ``time_s`` column.

    Returns
    -------
    path : str
    """
    X = np.asarray(joint_positions, dtype=np.float64)
    if X.ndim == 2:
        X = X[None]
    if X.ndim != 3 or X.shape[1:] != (N_JOINTS, 3):
        raise ValueError(f"joint_positions must have shape (F, {N_JOINTS}, 3), got {X.shape}")
    if not np.isfinite(X).all():
        raise ValueError(f"{os.fspath(path)}: refusing to write non-finite joint positions "
                         "(NaN or Infinity)")
    if frame_indices is None:
        frames = np.arange(len(X))
    else:
        frames = np.asarray(frame_indices)
        if frames.shape != (len(X),) or not np.issubdtype(frames.dtype, np.integer):
            raise ValueError(
                f"frame_indices must be {len(X)} integers, got {frames.dtype} {frames.shape}"
            )
    stamps = [] if times is None else [f"{float(t):.6f}," for t in times]
    if times is not None and len(stamps) != len(X):
        raise ValueError(f"times must be {len(X)} numbers, got {len(stamps)}")
    header = ["frame"] + (["time_s"] if stamps else []) + [
        f"{name}_{axis}" for name in JOINT_NAMES for axis in "xyz"]
    rows = [",".join(header)]
    rows += [f"{int(i)}," + (stamps[k] if stamps else "") + ",".join(f"{v:.6f}" for v in x.ravel())
             for k, (i, x) in enumerate(zip(frames, X))]
    path = os.fspath(path)
    write_text_atomic(path, "\n".join(rows) + "\n", overwrite)
    return path


# --- meshes ---------------------------------------------------------------------------
def write_mesh_sequence(folder, model, poses, level=DEFAULT_LEVEL, fmt="obj", overwrite=False,
                        chunk=64):  # fmt: skip
    """Write one posed, subdivided mesh per frame: ``folder/frame_000000.<fmt>``, ...

    Existing files are checked before anything is written, so a refused call leaves the
    folder untouched. Each file is written atomically by :func:`glpose.body.export_mesh`.

    Parameters
    ----------
    folder : str or os.PathLike
        Output folder; created if missing.
    model : glpose.body.BodyModel
        Body model (shape and world up).
    poses : (F, 20) or (20,) array_like, float
        Radians / metres, eq. 8 order.
    level : int
        Subdivision level (0 .. ``model.levels`` - 1).
    fmt : {"obj", "ply", "glb"}
    overwrite : bool
        Replace existing frame files; otherwise :class:`FileExistsError`.
    chunk : int
        Frames posed per batch (bounds memory).

    Returns
    -------
    paths : list of str
        The written files, in frame order; vertices in metres, world frame.
    """
    if fmt not in MESH_FORMATS:
        raise ValueError(f"unknown mesh format {fmt!r}; valid: {', '.join(MESH_FORMATS)}")
    poses = _check_poses(poses, folder)
    folder = os.fspath(folder)
    if os.path.exists(folder) and not os.path.isdir(folder):
        raise NotADirectoryError(f"{folder}: exists and is not a folder")
    paths = [os.path.join(folder, f"frame_{i:06d}.{fmt}") for i in range(len(poses))]
    existing = [p for p in paths if os.path.exists(p)]
    if existing and not overwrite:
        more = f" and {len(existing) - 1} more" if len(existing) > 1 else ""
        raise FileExistsError(
            f"{existing[0]}{more}: already exist (pass overwrite=True to replace them)"
        )
    faces = model.faces_at(level)
    os.makedirs(folder, exist_ok=True)
    for start in range(0, len(poses), chunk):
        vertices = model.vertices(poses[start : start + chunk], level)
        for k, v in enumerate(vertices):
            export_mesh(paths[start + k], v, faces, overwrite=overwrite)
    return paths
