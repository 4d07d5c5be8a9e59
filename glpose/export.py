"""Motion-capture exports of a fitted pose sequence: BVH, TRC, C3D, joint CSV and meshes.

Export axes
-----------
Poses are fitted in the calibration's world frame, whose up is any direction (``+z`` for
the studio rig, ``-z`` for Utrecht). The motion files are written in an *export frame*
(:func:`export_rotation`): ``"y"`` turns the world by the smallest rotation that takes its
up onto ``+Y`` (Blender's BVH importer, OpenSim and glTF expect Y-up; for a z-up world it
is ``(x, y, z) -> (x, z, -y)``, the inverse of Blender's Y-up-to-Z-up conversion),
``"z"`` onto ``+Z`` (Vicon/Visual3D's convention), ``"keep"`` leaves the world frame as it
is. Positions and the root orientation are turned together, so joint angles below the root
do not change. A half turn about ``x`` is used when up is exactly opposite the target
axis, as in :func:`glpose.skeleton.base_rotation`.

BVH layout
----------
The BVH skeleton has the 12 joints of :data:`glpose.skeleton.JOINTS` (18 with the seated
body's legs, :data:`glpose.skeleton.SEATED`, whose poses have 28 DOF), under their glpose
names and with the same parents; the three clavicle orientations are three sibling joints
(``clavicle_neck``, ``clavicle_left``, ``clavicle_right``) with the same offset from the
root. The leaves ``head_top``, ``l_wrist`` and ``r_wrist`` are full ``JOINT`` entries (three
rotation channels, always zero) each ending in an ``End Site`` :data:`END_SITE_LENGTH`
further along its incoming bone, so every one of the joint positions is a named BVH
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
from scipy.spatial.transform import Rotation

from .body import DEFAULT_LEVEL, export_mesh
from .fileio import write_bytes_atomic, write_text_atomic
from .shape import SubjectShape
from .skeleton import (
    N_DOF,
    N_JOINTS,
    SEATED,
    SKELETONS,
    forward_kinematics,
    joint_offsets,
    skeleton_for,
)

UNIT_SCALE = {"m": 1.0, "cm": 100.0, "mm": 1000.0}  # BVH length units, per metre
END_SITE_LENGTH = 0.05  # End Site beyond each leaf joint along its bone, metres
DEFAULT_FRAME_TIME = 1.0 / 25.0  # seconds per frame (25 fps video)
MESH_FORMATS = ("obj", "ply", "glb")
_GIMBAL_EPS = 1e-9  # |cos| of the middle Euler angle below which the twist is set to 0


def _joint_skeleton(n_joints):
    """The skeleton with ``n_joints`` joints (12: the paper's; 18: the seated body)."""
    for skeleton in SKELETONS.values():
        if skeleton.n_joints == n_joints:
            return skeleton
    return None


EXPORT_UPS = ("y", "z", "keep")
_AXES = {"y": np.array([0.0, 1.0, 0.0]), "z": np.array([0.0, 0.0, 1.0])}
# Pose2Sim's marker names (its HALPE_26 / COCO skeletons) where a glpose joint has one;
# the three clavicle joints share one location and give one marker, the chest point
# between the shoulders that Pose2Sim calls Neck.
TRC_MARKERS = (("Hip", "root"), ("Neck", "clavicle_neck"), ("HeadBase", "head_base"),
               ("Head", "head_top"), ("LShoulder", "l_shoulder"), ("LElbow", "l_elbow"),
               ("LWrist", "l_wrist"), ("RShoulder", "r_shoulder"), ("RElbow", "r_elbow"),
               ("RWrist", "r_wrist"))
TRC_LEG_MARKERS = (("LHip", "l_hip"), ("LKnee", "l_knee"), ("LAnkle", "l_ankle"),
                   ("RHip", "r_hip"), ("RKnee", "r_knee"), ("RAnkle", "r_ankle"))


def trc_markers(n_joints=N_JOINTS):
    """(marker, joint) pairs written for joint positions of ``n_joints`` joints: the
    :data:`TRC_MARKERS`, and with the seated body's legs :data:`TRC_LEG_MARKERS` too."""
    return TRC_MARKERS + (TRC_LEG_MARKERS if n_joints == SEATED.n_joints else ())


def export_rotation(up, export_up="y"):
    """Rotation (3, 3) from the world frame into the export frame (module docstring).

    Parameters
    ----------
    up : (3,) array_like
        World up direction of the fitted poses (any length > 0).
    export_up : {"y", "z", "keep"}
        The export frame's up axis; ``"keep"`` returns the identity.

    Returns
    -------
    R : (3, 3) float64
        ``x_export = R @ x_world``; ``R @ up`` is the export up axis.
    """
    if export_up not in EXPORT_UPS:
        raise ValueError(f"unknown export up {export_up!r}; valid: {', '.join(EXPORT_UPS)}")
    if export_up == "keep":
        return np.eye(3)
    u = np.asarray(up, dtype=np.float64)
    u = u / np.linalg.norm(u)
    a = _AXES[export_up]
    axis, c = np.cross(u, a), float(u @ a)
    if np.linalg.norm(axis) < 1e-12:
        return np.eye(3) if c > 0 else np.diag([1.0, -1.0, -1.0])  # half turn about x
    return Rotation.from_rotvec(axis / np.linalg.norm(axis) * np.arccos(np.clip(c, -1, 1))
                                ).as_matrix()


def _check_poses(poses, path=None):
    where = "" if path is None else f"{os.fspath(path)}: "
    poses = np.asarray(poses, dtype=np.float64)
    if poses.ndim == 1:
        poses = poses[None]
    if poses.ndim != 2 or poses.shape[1] not in (N_DOF, SEATED.n_dof) or poses.shape[0] == 0:
        raise ValueError(f"{where}poses must have shape (F, {N_DOF}) (or (F, {SEATED.n_dof}) "
                         f"with legs) with F >= 1, got {poses.shape}")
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


def bvh_rest_rotations(skeleton=None):
    """Rest orientation ``C_j`` (J, 3, 3) of every joint frame in the model frame
    (the zero pose with an identity base); ``C_root = I``. Default the paper's skeleton."""
    skeleton = skeleton or SKELETONS["upper"]
    T, _ = forward_kinematics(np.zeros(skeleton.n_dof), SubjectShape(),
                              base=np.eye(3))  # any lengths
    return T[:, :3, :3]


def bvh_channels(poses, shape, up=(0.0, 0.0, 1.0), axes=None):
    """BVH joint offsets and per-frame channel values (module docstring), metres/degrees.

    Parameters
    ----------
    poses : (F, D) array_like
        Radians / metres, eq. 8 order (D = 20, or 28 with the seated body's legs).
    shape : glpose.shape.SubjectShape
    up : (3,) array_like
        World up direction (see :func:`glpose.skeleton.base_rotation`).
    axes : (3, 3) array_like, optional
        Rotation from the world into the file's frame (:func:`export_rotation`); default none.

    Returns
    -------
    offsets : (J, 3) float64
        BVH ``OFFSET`` of each joint in its parent's BVH frame, metres (root: zeros).
    end_sites : (J, 3) float64
        ``End Site`` offset of each leaf joint, metres; zeros for inner joints.
    root_position : (F, 3) float64
        Root location, metres, world (or export) frame.
    angles : (F, J, 3) float64
        ``(Xrotation, Zrotation, Yrotation)`` of every joint, degrees.
    """
    poses = _check_poses(poses)
    skeleton = skeleton_for(poses.shape[1])
    parents, n_joints = skeleton.parents, skeleton.n_joints
    C = bvh_rest_rotations(skeleton)
    W, X = forward_kinematics(poses, shape, up=up)
    if axes is not None:  # the whole motion turned into the export frame
        A = np.asarray(axes, dtype=np.float64)
        W = W.copy()
        W[..., :3, :3] = A @ W[..., :3, :3]
        X = X @ A.T
    B = W[..., :3, :3] @ np.swapaxes(C, -1, -2)  # F x J x 3 x 3: B_j = W_j C_j^-1
    Q = B.copy()
    Q[:, 1:] = np.swapaxes(B[:, parents[1:]], -1, -2) @ B[:, 1:]  # B_parent^-1 B_j
    local = joint_offsets(shape, skeleton)
    offsets = np.zeros((n_joints, 3))
    offsets[1:] = np.einsum("jab,jb->ja", C[parents[1:]], local[1:])
    end_sites = np.zeros((n_joints, 3))
    children = skeleton.children
    for j in range(n_joints):
        if not children[j]:
            d = C[j] @ local[j]
            end_sites[j] = END_SITE_LENGTH * d / np.linalg.norm(d)
    return offsets, end_sites, X[:, 0].copy(), euler_xzy_degrees(Q)


def _fmt(values):
    values = np.round(np.ravel(values), 6) + 0.0  # + 0.0: no "-0.000000"
    return " ".join(f"{v:.6f}" for v in values)


def _hierarchy(j, depth, offsets, end_sites, lines, order, skeleton):
    """Append joint ``j``'s HIERARCHY block (and its subtree) to ``lines``, depth first."""
    pad = "\t" * depth
    order.append(j)
    children = skeleton.children[j]
    if j == 0:
        lines.append(f"ROOT {skeleton.joint_names[j]}")
        channels = "CHANNELS 6 Xposition Yposition Zposition Xrotation Zrotation Yrotation"
    else:
        lines.append(f"{pad}JOINT {skeleton.joint_names[j]}")
        channels = "CHANNELS 3 Xrotation Zrotation Yrotation"
    lines.extend([f"{pad}{{", f"{pad}\tOFFSET {_fmt(offsets[j])}", f"{pad}\t{channels}"])
    for c in children:
        _hierarchy(c, depth + 1, offsets, end_sites, lines, order, skeleton)
    if not children:
        lines.extend([f"{pad}\tEnd Site", f"{pad}\t{{",
                      f"{pad}\t\tOFFSET {_fmt(end_sites[j])}", f"{pad}\t}}"])  # fmt: skip
    lines.append(f"{pad}}}")


def write_bvh(path, poses, shape, up=(0.0, 0.0, 1.0), frame_time=DEFAULT_FRAME_TIME,
              units="cm", overwrite=False, axes=None):  # fmt: skip
    """Write a pose sequence as a BVH motion-capture file (layout: module docstring).

    Parameters
    ----------
    path : str or os.PathLike
        Output ``.bvh`` file; written atomically.
    poses : (F, D) or (D,) array_like, float
        One pose per frame, eq. 8 order: root location in metres, angles in **radians**
        (D = 20; 28 with the seated body's legs, which then get their joints in the file).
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
    axes : (3, 3) array_like, optional
        Rotation from the world into the file's frame (:func:`export_rotation`); default
        none: the MOTION is in the world frame given by ``up``.

    Returns
    -------
    path : str
    """
    if units not in UNIT_SCALE:
        raise ValueError(f"unknown BVH units {units!r}; valid: {', '.join(UNIT_SCALE)}")
    frame_time = float(frame_time)
    if not np.isfinite(frame_time) or frame_time <= 0:
        raise ValueError(f"frame_time must be a positive number of seconds, got {frame_time}")
    poses = _check_poses(poses, path)
    offsets, end_sites, root_position, angles = bvh_channels(poses, shape, up, axes)
    scale = UNIT_SCALE[units]
    lines = ["HIERARCHY"]
    order = []  # joints in file (depth-first) order: the order of the MOTION columns
    _hierarchy(0, 0, offsets * scale, end_sites * scale, lines, order,
               skeleton_for(poses.shape[1]))
    n = len(root_position)
    lines += ["MOTION", f"Frames: {n}", f"Frame Time: {frame_time:.8f}"]
    motion = np.concatenate([root_position * scale, angles[:, order].reshape(n, -1)], axis=1)
    lines += [_fmt(row) for row in motion]
    path = os.fspath(path)
    write_text_atomic(path, "\n".join(lines) + "\n", overwrite)
    return path


# --- joint positions ------------------------------------------------------------------
def _check_joints(joint_positions, path):
    X = np.asarray(joint_positions, dtype=np.float64)
    if X.ndim == 2:
        X = X[None]
    if X.ndim != 3 or X.shape[2] != 3 or _joint_skeleton(X.shape[1]) is None or len(X) == 0:
        raise ValueError(f"joint_positions must have shape (F, {N_JOINTS}, 3) (or "
                         f"(F, {SEATED.n_joints}, 3) with legs) with F >= 1, got {X.shape}")
    if not np.isfinite(X).all():
        raise ValueError(f"{os.fspath(path)}: refusing to write non-finite joint positions "
                         "(NaN or Infinity)")
    return X


def _check_column(values, n, what):
    values = list(values)
    if len(values) != n:
        raise ValueError(f"{what} must be {n} values, got {len(values)}")
    return values


def _cell(v):
    """A CSV cell: empty for a missing value, bools as 0/1, numbers with 6 decimals."""
    if v is None or (isinstance(v, float) and not np.isfinite(v)):
        return ""
    if isinstance(v, (bool, np.bool_)):
        return str(int(v))
    return f"{float(v):.6f}"


def write_joints_csv(path, joint_positions, frame_indices=None, overwrite=False, times=None,
                     columns=None):  # fmt: skip
    """Write joint positions as CSV: ``frame[,time_s],root_x,root_y,root_z,...`` (metres).

    Parameters
    ----------
    path : str or os.PathLike
        Output ``.csv`` file; written atomically.
    joint_positions : (F, J, 3) or (J, 3) array_like, float
        Joint positions, metres, in skeleton order (J = 12: :data:`glpose.skeleton.JOINT_NAMES`;
        18 with the seated body's legs after them).
    frame_indices : (F,) array_like of int, optional
        Frame number of each row (default ``0 .. F-1``).
    overwrite : bool
        Replace an existing file; otherwise :class:`FileExistsError`.
    times : (F,) array_like of float, optional
        Seconds from the start of the recording of each row: adds a ``time_s`` column.
    columns : dict of str to sequence, optional
        More columns after the joints, ``{name: F values}`` (numbers, bools as 0/1, None
        as an empty cell), e.g. the per-part confidence.

    Returns
    -------
    path : str
    """
    X = _check_joints(joint_positions, path)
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
    columns = {k: _check_column(v, len(X), f"column {k!r}") for k, v in (columns or {}).items()}
    header = ["frame"] + (["time_s"] if stamps else []) + [
        f"{name}_{axis}" for name in _joint_skeleton(X.shape[1]).joint_names for axis in "xyz"
    ] + list(columns)
    rows = [",".join(header)]
    for k, (i, x) in enumerate(zip(frames, X)):
        cells = [f"{v:.6f}" for v in x.ravel()] + [_cell(c[k]) for c in columns.values()]
        rows.append(f"{int(i)}," + (stamps[k] if stamps else "") + ",".join(cells))
    path = os.fspath(path)
    write_text_atomic(path, "\n".join(rows) + "\n", overwrite)
    return path


def _markers(X):
    """The :func:`trc_markers` positions (F, M, 3) of joint positions (F, J, 3)."""
    return X[:, [SEATED.joint_index[j] for _, j in trc_markers(X.shape[1])]]


def _check_rate(rate):
    rate = float(rate)
    if not np.isfinite(rate) or rate <= 0:
        raise ValueError(f"the data rate must be a positive number of frames per second, got "
                         f"{rate}")
    return rate


def write_trc(path, joint_positions, times, rate, units="mm", overwrite=False):
    """Write joint positions as an OpenSim / Pose2Sim marker file (``.trc``).

    The layout is the one OpenSim's ``TRCFileAdapter`` reads and writes: a
    ``PathFileType 4 (X/Y/Z)`` line, the eight keys ``DataRate CameraRate NumFrames
    NumMarkers Units OrigDataRate OrigDataStartFrame OrigNumFrames`` and their values, the
    ``Frame# Time`` and marker-name line, the ``X1 Y1 Z1 ...`` line, a blank line, then one
    tab-separated row per frame (``Frame#`` counts from 1). The markers are
    :func:`trc_markers` (Pose2Sim's names where it has one). OpenSim refuses rows with
    more columns than ``2 + 3 * NumMarkers``, so the file holds positions only; the
    per-part confidence is in ``joints.csv`` and ``results.jsonl``.

    Parameters
    ----------
    path : str or os.PathLike
        Output ``.trc`` file; written atomically.
    joint_positions : (F, 12, 3) array_like
        Joint positions, metres, in the file's frame (:func:`export_rotation`).
    times : (F,) array_like
        Seconds of each frame from the start of the recording.
    rate : float
        Frames per second of the rows (the ``DataRate``: video rate over the frame step).
    units : {"mm", "m", "cm"}
        Length unit of the file (Pose2Sim writes ``m``, OpenSim's examples ``mm``).
    overwrite : bool

    Returns
    -------
    path : str
    """
    if units not in UNIT_SCALE:
        raise ValueError(f"unknown TRC units {units!r}; valid: {', '.join(UNIT_SCALE)}")
    joints = _check_joints(joint_positions, path)
    X = _markers(joints) * UNIT_SCALE[units]
    times = _check_column(times, len(X), "times")
    rate = _check_rate(rate)
    names = [m for m, _ in trc_markers(joints.shape[1])]
    path = os.fspath(path)
    n, m = len(X), len(names)
    lines = [f"PathFileType\t4\t(X/Y/Z)\t{os.path.basename(path)}",
             "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\t"
             "OrigDataStartFrame\tOrigNumFrames",
             f"{rate:g}\t{rate:g}\t{n}\t{m}\t{units}\t{rate:g}\t1\t{n}",
             "Frame#\tTime\t" + "\t\t\t".join(names) + "\t\t",
             "\t\t" + "\t".join(f"{a}{k + 1}" for k in range(m) for a in "XYZ"),
             ""]
    lines += [f"{f + 1}\t{float(t):.6f}\t" + "\t".join(f"{v:.6f}" for v in
                                                       np.round(x.ravel(), 6) + 0.0)
              for f, (t, x) in enumerate(zip(times, X))]
    write_text_atomic(path, "\n".join(lines) + "\n", overwrite)
    return path


def c3d_screen_axes(up):
    """``POINT:X_SCREEN`` and ``Y_SCREEN`` for a file whose up is ``up`` (3,): ``Y_SCREEN`` is
    the signed coordinate axis closest to up (``"-Z"`` for a z-down world), ``X_SCREEN`` the
    first other axis, positive."""
    u = np.asarray(up, dtype=np.float64)
    k = int(np.argmax(np.abs(u)))
    y = ("+" if u[k] > 0 else "-") + "XYZ"[k]
    return "+" + "XYZ"[0 if k else 1], y


def write_c3d(path, joint_positions, rate, first_frame=1, up=(0.0, 1.0, 0.0), overwrite=False):
    """Write joint positions as a C3D file through the ``c3d`` package (millimetres).

    One point per :func:`trc_markers` entry, labelled with its name; residual 0 (a valid,
    reconstructed point) in every frame. ``POINT:X_SCREEN``/``Y_SCREEN`` declare the axes
    (:func:`c3d_screen_axes`: ``+X``/``+Y`` for a Y-up file, ``+X``/``+Z`` for Z-up), so C3D
    viewers show it upright.

    Parameters
    ----------
    path : str or os.PathLike
        Output ``.c3d`` file; written atomically.
    joint_positions : (F, 12, 3) array_like
        Joint positions, metres, in the file's frame.
    rate : float
        Frames per second (``POINT:RATE``).
    first_frame : int
        Number of the first frame at ``rate`` (C3D counts from 1), so that
        ``(first_frame - 1) / rate`` is the first frame's time.
    up : (3,) array_like
        The up direction in the file's frame, for the screen-axis parameters.
    overwrite : bool

    Returns
    -------
    path : str
    """
    import io
    import warnings

    import c3d

    joints = _check_joints(joint_positions, path)
    X = _markers(joints) * UNIT_SCALE["mm"]
    writer = c3d.Writer(point_rate=_check_rate(rate), point_units="mm  ")
    writer.set_point_labels([m for m, _ in trc_markers(joints.shape[1])])
    writer.set_start_frame(max(1, int(first_frame)))
    writer.set_screen_axis(*c3d_screen_axes(up))
    points = np.zeros((X.shape[1], 5), np.float32)  # x, y, z, residual, camera mask
    frames = []
    for x in X:
        p = points.copy()
        p[:, :3] = x
        frames.append((p, np.zeros((0, 0), np.float32)))
    writer.add_frames(frames)
    buffer = io.BytesIO()
    with warnings.catch_warnings():  # c3d notes that the file has no analog channels
        warnings.filterwarnings("ignore", "No analog data", UserWarning)
        writer.write(buffer)
    path = os.fspath(path)
    write_bytes_atomic(path, buffer.getvalue(), overwrite)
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
    poses : (F, D) or (D,) array_like, float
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
