"""``glpose model``: write the posed, subdivided body model and its joint positions."""

from pathlib import Path

from ..body import BODIES, MAX_LEVEL, BodyModel, export_mesh, save_joints
from ..errors import InputError
from ..fileio import check_writable, refuse_existing
from ._common import add_shape_arg, add_up_arg, load_pose_arg, load_shape_arg, world_up


def add_parser(sub):
    p = sub.add_parser(
        "model", help="export the posed subdivision body model as a mesh",
        description="Pose the layered subdivision body model (skeleton + Catmull-Clark skin) "
        "and write it as OBJ, PLY or GLB, optionally with the joint positions as JSON.")
    add_shape_arg(p)
    p.add_argument("--pose", type=Path, metavar="POSE.json",
                   help='pose file {"dof": {name: value}}, degrees and metres '
                   "(default: the neutral seated pose); a pose with the leg DOF poses the "
                   "seated body")
    p.add_argument("--body", choices=tuple(BODIES), default=None,
                   help="the paper's upper body or the seated body with legs (default: the "
                   "pose's; a pose without legs on the seated body sits on a chair)")
    p.add_argument("--level", type=int, default=MAX_LEVEL, choices=range(MAX_LEVEL + 1),
                   help=f"Catmull-Clark subdivision level (default {MAX_LEVEL})")
    add_up_arg(p)
    p.add_argument("--export", type=Path, required=True, metavar="MESH.{obj,ply,glb}",
                   help="output mesh file (metres, world frame)")
    p.add_argument("--joints", type=Path, metavar="JOINTS.json", help="also write joint positions")
    p.add_argument("--overwrite", action="store_true", help="replace existing output files")
    p.set_defaults(func=run)


def run(args):
    refuse_existing([args.export, args.joints], args.overwrite)
    check_writable(args.export, args.overwrite)
    if args.joints:
        check_writable(args.joints, args.overwrite)
    shape = load_shape_arg(args)
    pose = load_pose_arg(args.pose)
    body = args.body or pose.skeleton.name
    if body == "seated":
        pose = pose.with_legs()
    elif pose.skeleton.has_legs:
        raise InputError("the pose has legs; the upper body has none (use --body seated)",
                         args.pose)
    model = BodyModel(shape, up=world_up(args), max_level=args.level, body=body)
    vertices = model.vertices(pose.vector, level=args.level)[0]
    faces = model.faces_at(args.level)
    export_mesh(args.export, vertices, faces, overwrite=args.overwrite)
    print(f"wrote {args.export}: level {args.level}, {len(vertices)} vertices, "
          f"{len(faces)} quads ({2 * len(faces)} triangles)")
    if args.joints:
        save_joints(args.joints, model.joint_positions(pose.vector), pose, overwrite=args.overwrite)
        print(f"wrote {args.joints}: {model.n_joints} joint positions (metres)")
    return 0
