"""The tracked motion as one animated, skinned binary glTF 2.0 file (``motion.glb``).

Layout
------
Nodes ``0 .. J-1`` are the joints of the model's skeleton (J = 12, the joints of
:data:`glpose.skeleton.JOINT_NAMES`; 18 with the seated body's legs), under their glpose names
and parents; node J holds the skinned body mesh (one subdivision level, triangles, smooth
normals); ``skins[0]`` lists the joints. One animation (``"motion"``) has a rotation
channel (unit quaternions, ``(x, y, z, w)``) for every joint and a translation channel for
the root, LINEAR, keyed at the frames' ``times`` (seconds from the start of the recording,
so the first key need not be at 0). A child joint's translation is its constant bone offset
(:func:`glpose.skeleton.joint_offsets`), stored in the node. The nodes' own TRS and the
inverse bind matrices are the *bind pose*: the zero pose at the first frame's root location.

Frames
------
glTF is y-up, right-handed, metres. ``to_gltf`` (3, 3) rotates the glpose world frame into
the glTF frame: a world point ``X`` is ``to_gltf @ X`` in the file. The default,
:func:`gltf_rotation` of the model's world up, is the smallest rotation taking up to ``+y``;
for the default z-up world that is ``(x, y, z) -> (x, z, -y)`` (Blender's convention), and
the person, who faces world ``-y`` at ``beta0 = 0``, faces glTF ``+z`` (glTF's front). The
joint node frames are the glpose joint frames (local ``y`` along the bone), so node ``j``'s
world matrix is ``to_gltf @ W_j`` with ``W_j`` from :func:`glpose.skeleton.forward_kinematics`.

Exact skinning
--------------
The body's subdivided vertex ``k`` is ``p_k = sum_j W_j u_kj`` (:mod:`glpose.body`): a vertex
near a seam mixes up to three joints, each applied to *its own* point ``c_kj = u_kj / s_kj``
(``s_kj`` the joint's share). glTF's linear blend skinning applies every joint to one bind
position ``v_k``: ``sum_e w_e J_e IBM_e v_k``. With one inverse bind matrix per joint that
equals ``p_k`` only when all ``B_j c_kj`` coincide, which they do not (the error reaches
centimetres at the elbows and shoulders). So each (vertex, joint) pair of a mixed vertex
gets a *helper* joint: a node under joint ``j`` with identity TRS (it moves exactly like
``j``) whose inverse bind matrix ``Trans(c_kj - IBM_j v_k) @ IBM_j`` maps ``v_k`` to ``c_kj``.
Then ``w_e = s_kj`` and skinning reproduces ``model.vertices(poses, level)`` to float32
rounding in any glTF viewer (three.js, Blender, the Khronos sample viewer). Vertices that
follow one joint use that joint's own entry. ``exact=False`` writes the plain 12-joint skin
instead (one bind position per vertex, weights = shares): simpler to edit in a DCC tool,
but only an approximation of the glpose skin near the seams.

The file is written by hand with numpy, struct and json (format: the glTF 2.0
specification, section 4.4 "GLB File Format Specification").
"""

import json
import struct

import numpy as np
from scipy.spatial.transform import Rotation

from . import __version__
from .body import DEFAULT_LEVEL
from .errors import InputError
from .export import export_rotation
from .fileio import json_text, write_bytes_atomic
from .skeleton import N_DOF, SEATED, forward_kinematics

BODY_COLOUR = (0.89, 0.42, 0.16, 1.0)  # linear RGBA base colour of the body: a warm orange
MAX_INFLUENCES = 4  # joints per vertex in one JOINTS_0/WEIGHTS_0 set (what viewers support)
_ROTATION_TOLERANCE = 1e-6  # max |R^T R - I| and |det R - 1| accepted for to_gltf
_GLB_MAGIC, _GLB_VERSION = 0x46546C67, 2  # "glTF", container version
_CHUNK_JSON, _CHUNK_BIN = 0x4E4F534A, 0x004E4942  # "JSON", "BIN\0"
_FLOAT, _USHORT, _UINT = 5126, 5123, 5125  # accessor component types
_ARRAY_BUFFER, _ELEMENT_ARRAY_BUFFER = 34962, 34963  # bufferView targets


def gltf_rotation(up=(0.0, 0.0, 1.0)):
    """The default ``to_gltf``: the smallest rotation (3, 3) taking world ``up`` to glTF ``+y``.

    Parameters
    ----------
    up : (3,) array_like
        World up direction, any length > 0. For ``up = -y`` (no unique smallest rotation)
        the half turn about ``x`` is used.

    Returns
    -------
    (3, 3) float64
        Rotation from the glpose world frame to the glTF frame; ``+z`` up gives
        ``[[1, 0, 0], [0, 0, 1], [0, -1, 0]]``.
    """
    up = np.asarray(up, dtype=np.float64)
    if up.shape != (3,) or not np.isfinite(up).all() or not np.linalg.norm(up) > 0:
        raise ValueError(f"world up must be a finite non-zero 3-vector, got {up!r}")
    return export_rotation(up, "y")  # the rotation of every Y-up motion file


def _check_rotation(to_gltf):
    R = np.asarray(to_gltf, dtype=np.float64)
    if R.shape != (3, 3) or not np.isfinite(R).all():
        raise ValueError(f"to_gltf must be a finite (3, 3) rotation, got shape {R.shape}")
    if (np.abs(R.T @ R - np.eye(3)).max() > _ROTATION_TOLERANCE
            or abs(np.linalg.det(R) - 1) > _ROTATION_TOLERANCE):  # fmt: skip
        raise ValueError("to_gltf must be a rotation (orthonormal, det +1), got "
                         f"{R.round(6).tolist()}")
    return R


def _check_inputs(path, poses, times):
    poses = np.asarray(poses, dtype=np.float64)
    if poses.ndim == 1:
        poses = poses[None]
    if poses.ndim != 2 or poses.shape[1] not in (N_DOF, SEATED.n_dof) or len(poses) == 0:
        raise ValueError(f"{path}: poses must have shape (F, {N_DOF}) (or (F, {SEATED.n_dof}) "
                         f"with legs) with F >= 1, got {poses.shape}")
    if not np.isfinite(poses).all():
        raise ValueError(f"{path}: refusing to write non-finite poses (NaN or Infinity)")
    times = np.asarray(times, dtype=np.float64).reshape(-1)
    if times.shape != (len(poses),):
        raise ValueError(f"{path}: times must be {len(poses)} numbers (one per pose), got "
                         f"{times.size}")
    t32 = times.astype(np.float32)
    if not np.isfinite(times).all() or (times < 0).any() or (np.diff(t32) <= 0).any():
        raise ValueError(f"{path}: times must be finite, >= 0 seconds and strictly increasing "
                         "(also in float32, as glTF stores them)")
    return poses, t32


def _homogeneous(R, t=None):
    M = np.zeros(R.shape[:-2] + (4, 4))
    M[..., :3, :3], M[..., 3, 3] = R, 1.0
    if t is not None:
        M[..., :3, 3] = t
    return M


def _quaternions(R):
    """Unit quaternions (F, 4) ``(x, y, z, w)`` of rotations (F, 3, 3), each in the
    hemisphere of the one before, so that LINEAR keys take the short way even in a reader
    whose slerp does not choose it itself (the spec's and three.js's do)."""
    q = Rotation.from_matrix(R).as_quat()
    if len(q) > 1:
        flips = np.cumprod(np.where(np.sum(q[1:] * q[:-1], axis=1) < 0, -1.0, 1.0))
        q[1:] *= flips[:, None]
    return q


def skin_binding(model, level, bind_pose, to_gltf, exact=True):
    """The glTF skin of a level: bind mesh, joint entries, weights and inverse bind matrices.

    Parameters
    ----------
    model : glpose.body.BodyModel
    level : int
        Subdivision level.
    bind_pose : (D,) array_like
        The bind pose, radians / metres, eq. 8 order.
    to_gltf : (3, 3) array_like
        Rotation from the world frame to the glTF frame (module docstring).
    exact : bool
        Helper joints for mixed vertices (module docstring); else the plain 12-joint skin.

    Returns
    -------
    positions : (K, 3) float64
        Bind mesh ``v_k``, metres, glTF frame: the skin at ``bind_pose``.
    joints : (K, 4) int64
        Skin entry of each influence (0 where the weight is 0).
    weights : (K, 4) float64
        Influence weights; each row sums to 1.
    inverse_bind : (E, 4, 4) float64
        Inverse bind matrix of every skin entry (column vectors, glTF frame).
    entry_joint : (E,) int64
        The glpose joint each entry follows; entries ``0 .. 11`` are the joints themselves,
        the rest helpers.
    entry_vertex : (E,) int64
        The vertex a helper serves (-1 for the joints).
    """
    G = _homogeneous(_check_rotation(to_gltf))
    F_bind, _ = forward_kinematics(bind_pose, model.shape, up=model.up)
    T_bind = model.joint_transforms(bind_pose)[0]
    # 1. the model's joint transforms are the rigid FK ones followed by a constant per-joint
    #    linear map L_j (the skin scale of a reshaped model, identity otherwise): fold it in.
    L = np.linalg.inv(F_bind) @ T_bind  # 12 x 4 x 4
    u = np.einsum("jab,kjb->kja", L, model.blend_weights(level))  # K x 12 x 4
    share = u[..., 3]
    counts = (share > 0).sum(axis=1)
    if counts.max() > MAX_INFLUENCES:
        raise ValueError(f"level {level}: a vertex mixes {counts.max()} joints, more than the "
                         f"{MAX_INFLUENCES} a glTF skin set holds")
    # 2. bind mesh and the joints' own inverse bind matrices (glTF frame)
    B = G @ F_bind  # 12 x 4 x 4: joint node world matrices at the bind pose
    ibm = np.linalg.inv(B)
    v = np.einsum("jab,kjb->ka", B, u)[:, :3]  # K x 3 = to_gltf @ model.vertices(bind_pose)
    # 3. influences, strongest first; helper entries for the joints of mixed vertices
    order = np.argsort(-share, axis=1, kind="stable")[:, :MAX_INFLUENCES]
    K = len(u)
    joints = np.zeros((K, MAX_INFLUENCES), dtype=np.int64)
    weights = np.zeros((K, MAX_INFLUENCES))
    n_joints = model.n_joints
    entry_ibm, entry_joint, entry_vertex = list(ibm), list(range(n_joints)), [-1] * n_joints
    vh = np.c_[v, np.ones(K)]
    for k in range(K):
        for slot, j in enumerate(order[k, : counts[k]]):
            weights[k, slot] = share[k, j]
            if not exact or counts[k] == 1:
                joints[k, slot] = j
                continue
            c = u[k, j, :3] / share[k, j]  # this joint's point, in its frame
            helper = ibm[j].copy()
            helper[:3, 3] += c - (ibm[j] @ vh[k])[:3]  # Trans(c - IBM_j v_k) @ IBM_j
            joints[k, slot] = len(entry_ibm)
            entry_ibm.append(helper)
            entry_joint.append(j)
            entry_vertex.append(k)
    weights /= weights.sum(axis=1, keepdims=True)
    return (v, joints, weights, np.array(entry_ibm), np.array(entry_joint),
            np.array(entry_vertex))  # fmt: skip


def _normals(positions, triangles):
    """Area-weighted smooth vertex normals (K, 3), unit length."""
    a, b, c = (positions[triangles[:, i]] for i in range(3))
    face = np.cross(b - a, c - a)
    n = np.zeros_like(positions)
    for i in range(3):
        np.add.at(n, triangles[:, i], face)
    return n / np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-30)


class _Buffer:
    """Collects the binary chunk and the accessors/bufferViews that describe it."""

    def __init__(self):
        self.data = bytearray()
        self.views, self.accessors = [], []

    def add(self, array, ctype, kind, target=None, bounds=False):
        array = np.ascontiguousarray(array)
        self.data += b"\0" * (-len(self.data) % 4)  # every view starts 4-byte aligned
        view = {"buffer": 0, "byteOffset": len(self.data), "byteLength": array.nbytes}
        if target is not None:
            view["target"] = target
        self.data += array.tobytes()
        self.views.append(view)
        count = array.shape[0]
        accessor = {"bufferView": len(self.views) - 1, "componentType": ctype, "count": count,
                    "type": kind}
        if bounds:
            flat = array.reshape(count, -1)
            accessor["min"] = [float(x) for x in flat.min(axis=0)]
            accessor["max"] = [float(x) for x in flat.max(axis=0)]
        self.accessors.append(accessor)
        return len(self.accessors) - 1


def motion_gltf(model, poses, times, level=DEFAULT_LEVEL, to_gltf=None, exact=True):
    """The glTF JSON document and binary chunk of an animated skinned body (module docstring).

    Parameters are those of :func:`write_motion_glb`; ``poses`` and ``times`` must have been
    checked. Returns ``(gltf, binary)``: a dict and bytes.
    """
    to_gltf = gltf_rotation(model.up) if to_gltf is None else _check_rotation(to_gltf)
    G = _homogeneous(to_gltf)
    skeleton = model.skeleton
    if poses.shape[1] != skeleton.n_dof:
        raise ValueError(f"the {model.body} body's motion has poses of {skeleton.n_dof} DOF, got "
                         f"{poses.shape[1]}")
    names, parents, n_joints = skeleton.joint_names, skeleton.parents, skeleton.n_joints
    bind = np.zeros(skeleton.n_dof)
    bind[:3] = poses[0, :3]
    positions, joints, weights, ibm, entry_joint, entry_vertex = skin_binding(
        model, level, bind, to_gltf, exact)
    triangles = model.triangles_at(level)
    buf = _Buffer()
    f32 = np.float32
    attributes = {
        "POSITION": buf.add(positions.astype(f32), _FLOAT, "VEC3", _ARRAY_BUFFER, bounds=True),
        "NORMAL": buf.add(_normals(positions, triangles).astype(f32), _FLOAT, "VEC3",
                          _ARRAY_BUFFER),
        "JOINTS_0": buf.add(joints.astype(np.uint16), _USHORT, "VEC4", _ARRAY_BUFFER),
        "WEIGHTS_0": buf.add(weights.astype(f32), _FLOAT, "VEC4", _ARRAY_BUFFER),
    }
    index_type = (np.uint16, _USHORT) if len(positions) < 65535 else (np.uint32, _UINT)
    indices = buf.add(triangles.reshape(-1).astype(index_type[0]), index_type[1], "SCALAR",
                      _ELEMENT_ARRAY_BUFFER)
    # column-major 4x4 matrices, as glTF stores them
    ibm_accessor = buf.add(np.swapaxes(ibm, 1, 2).astype(f32).reshape(-1, 16), _FLOAT, "MAT4")

    # joint nodes: bind-pose TRS; the animation rotates them and moves the root
    F_bind, _ = forward_kinematics(bind, model.shape, up=model.up)
    W, _ = forward_kinematics(poses, model.shape, up=model.up)  # F x 12 x 4 x 4
    W_gltf = G @ W
    local = W_gltf.copy()
    local[:, 1:] = np.linalg.inv(W_gltf[:, parents[1:]]) @ W_gltf[:, 1:]
    bind_local = G @ F_bind
    bind_local[1:] = np.linalg.inv(bind_local[parents[1:]]) @ bind_local[1:]
    mesh_node = n_joints
    helpers = np.arange(n_joints, len(ibm))
    nodes = []
    for j, name in enumerate(names):
        quat = _quaternions(bind_local[j : j + 1, :3, :3])[0]
        node = {"name": name, "rotation": [float(x) for x in quat],
                "translation": [float(x) for x in bind_local[j, :3, 3]]}
        children = list(skeleton.children[j])
        children += [int(mesh_node + 1 + (e - n_joints)) for e in helpers if entry_joint[e] == j]
        if children:
            node["children"] = children
        nodes.append(node)
    nodes.append({"name": "body", "mesh": 0, "skin": 0})
    nodes += [{"name": f"{names[entry_joint[e]]}.skin_v{entry_vertex[e]}"}
              for e in helpers]  # identity TRS: each moves exactly like its joint
    skin_joints = list(range(n_joints)) + [int(mesh_node + 1 + (e - n_joints)) for e in helpers]

    time_accessor = buf.add(times, _FLOAT, "SCALAR", bounds=True)
    samplers, channels = [], []
    root_t = buf.add(local[:, 0, :3, 3].astype(f32), _FLOAT, "VEC3")
    samplers.append({"input": time_accessor, "output": root_t, "interpolation": "LINEAR"})
    channels.append({"sampler": 0, "target": {"node": 0, "path": "translation"}})
    for j in range(n_joints):
        q = buf.add(_quaternions(local[:, j, :3, :3]).astype(f32), _FLOAT, "VEC4")
        samplers.append({"input": time_accessor, "output": q, "interpolation": "LINEAR"})
        channels.append({"sampler": len(samplers) - 1, "target": {"node": j, "path": "rotation"}})

    gltf = {
        "asset": {"version": "2.0", "generator": f"glpose {__version__}",
                  "extras": {"glpose": {"level": int(level), "exact_skin": bool(exact),
                                        "frames": len(poses),
                                        "to_gltf": to_gltf.round(12).tolist(),
                                        "world_up": [float(x) for x in model.up]}}},
        "scene": 0,
        "scenes": [{"name": "glpose motion", "nodes": [0, mesh_node]}],
        "nodes": nodes,
        "meshes": [{"name": "body", "primitives": [
            {"attributes": attributes, "indices": indices, "material": 0, "mode": 4}]}],
        "materials": [{"name": "body", "doubleSided": False, "pbrMetallicRoughness": {
            "baseColorFactor": list(BODY_COLOUR), "metallicFactor": 0.0,
            "roughnessFactor": 0.65}}],
        "skins": [{"name": "glpose skeleton", "joints": skin_joints, "skeleton": 0,
                   "inverseBindMatrices": ibm_accessor}],
        "animations": [{"name": "motion", "channels": channels, "samplers": samplers}],
        "accessors": buf.accessors,
        "bufferViews": buf.views,
        "buffers": [{"byteLength": len(buf.data)}],
    }
    return gltf, bytes(buf.data)


def glb_bytes(gltf, binary):
    """Pack a glTF JSON document and its binary chunk as GLB (spec 4.4): header, JSON chunk
    padded with spaces, BIN chunk padded with zeros, both to 4 bytes."""
    text = json_text(gltf).encode("utf-8")
    text += b" " * (-len(text) % 4)
    binary = binary + b"\0" * (-len(binary) % 4)
    total = 12 + 8 + len(text) + 8 + len(binary)
    return b"".join([struct.pack("<III", _GLB_MAGIC, _GLB_VERSION, total),
                     struct.pack("<II", len(text), _CHUNK_JSON), text,
                     struct.pack("<II", len(binary), _CHUNK_BIN), binary])  # fmt: skip


def read_glb_json(data, path=None):
    """The JSON document of GLB ``data`` (bytes).

    Raises
    ------
    InputError
        Naming ``path`` (the file, or a description), if ``data`` is not binary glTF 2.0.
    """
    if len(data) < 20:
        raise InputError("not a binary glTF file (too short)", path)
    magic, version, _ = struct.unpack_from("<III", data, 0)
    length, kind = struct.unpack_from("<II", data, 12)
    if magic != _GLB_MAGIC or version != _GLB_VERSION or kind != _CHUNK_JSON \
            or 20 + length > len(data):  # fmt: skip
        raise InputError("not a binary glTF 2.0 file (bad GLB header)", path)
    try:
        return json.loads(data[20 : 20 + length].decode("utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise InputError(f"the GLB's JSON chunk is not valid JSON ({exc})", path) from None


def write_motion_glb(path, model, poses, times, level=DEFAULT_LEVEL, to_gltf=None, exact=True,
                     overwrite=False):  # fmt: skip
    """Write the motion as an animated, skinned binary glTF 2.0 file (layout: module docstring).

    Parameters
    ----------
    path : str or os.PathLike
        Output ``.glb`` file; written atomically.
    model : glpose.body.BodyModel
        Body model: shape, world up and skin.
    poses : (F, D) or (D,) array_like, float
        One pose per frame, eq. 8 order: root location in metres (world frame), angles in
        **radians**.
    times : (F,) array_like, float
        Time of each pose, seconds from the start of the recording; >= 0 and strictly
        increasing (the first need not be 0).
    level : int
        Subdivision level of the mesh (0 .. ``model.levels`` - 1).
    to_gltf : (3, 3) array_like, optional
        Rotation from the glpose world frame into the glTF frame (y-up, metres); default
        :func:`gltf_rotation` ``(model.up)``.
    exact : bool
        Helper joints so that skinning reproduces ``model.vertices`` exactly (default);
        False writes the plain 12-joint, approximate skin (module docstring).
    overwrite : bool
        Replace an existing file; otherwise :class:`FileExistsError`.

    Returns
    -------
    path : str
    """
    path = str(path)
    poses, times = _check_inputs(path, poses, times)
    gltf, binary = motion_gltf(model, poses, times, level, to_gltf, exact)
    return write_bytes_atomic(path, glb_bytes(gltf, binary), overwrite)
