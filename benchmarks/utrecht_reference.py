"""A hand-made reference on the real Utrecht recording (issue: real subjects, §6).

    python benchmarks/utrecht_reference.py triangulate
    python benchmarks/utrecht_reference.py compare TRACK_DIR [TRACK_DIR ...]
    python benchmarks/utrecht_reference.py held-out --masks MASKS --out DIR [--frames 100:301:100]
                                               [--fit-shape 3] [--no-crop] [--body seated]
                                               [--shape SHAPE.json] [--ignore-masks DIR]
                                               [--keypoints DIR]
    python benchmarks/utrecht_reference.py oracle --masks MASKS [--frame 200] [--size 1.3]
                                               [--shape SHAPE.json] [--body seated]
                                               [--below 0.12 | --no-crop]
    python benchmarks/utrecht_reference.py ignore-masks [--out DIR]

``triangulate`` reads the hand-marked joints of ``utrecht_reference/annotations.json`` (elbows,
wrists and the top of the neck in frames 100, 200 and 300, every camera where they are
visible; how they were made: ``utrecht_reference/README.md``), undistorts the marks with each
camera's OpenCV model (``cv2.undistortPoints``), triangulates each joint by linear DLT, and
prints the points (mm, the calibration's world) with each mark's reprojection residual in
pixels (distorted image, ``cv2.projectPoints``) and, for joints seen by three cameras or more,
where the other cameras put the point in the one left out. Nothing of glpose is used: the
calibration is read with OpenCV from ``camN/config.xml``.

``compare`` reads the ``results.jsonl`` of ``glpose track`` runs on the recording (joints in
metres, the calibration's world scaled by ``--units mm``) and prints, per annotated frame
present in the run, each joint's distance to the reference, the mean over the elbows and
wrists, and the worst of them. The person keeps the same pose from the first frame to the last
(the three triangulations agree within a few mm), so it also scores every tracked frame against
the mean of the three references: the issue's targets are a mean within 60 mm and every
tracked frame within 120 mm. Each joint's mean offset along the subject's left, forward and up
(:func:`subject_offsets`) tells an error that points the same way in every frame from scatter.

``held-out`` leaves each camera out in turn: it tracks ``--frames`` from the saved masks of the
three other cameras (``glpose track --save-masks`` wrote them; the rig is the recording's with
the fourth camera marked ``ignore = true``), renders the fitted model into the camera left out,
and prints precision and recall there against that camera's own silhouette, undistorted the
way the fit prepares masks. Two silhouettes are scored: the whole person (legs and chair count;
the upper-body model cannot explain them, so recall is bounded well below 1) and the upper body
above the waist as ``track``'s crop keeps it. A run already in ``--out/without_<camera>`` is
reused as it is (remove the folder to fit again with other options).

``ignore-masks`` writes the chair's ignore masks (``utrecht_reference/chair.json``: rectangles
drawn by hand where the chair shows beside the person) as ``utrecht_reference/ignore/<camera>.png``
for ``glpose track --ignore-masks``; ``held-out`` and ``oracle`` take ``--ignore-masks`` too, and
``held-out`` then leaves those pixels out of its scores as well.

``oracle`` asks whether a failure is the search's or the model's, as ``random_rigs.py`` does
with the true pose: on one frame's saved masks it poses the default shape (or a ``--shape``
file, e.g. the ``shape.json`` of ``track --fit-shape``) scaled by ``--size`` onto the
reference by inverse kinematics (least squares on the five reference joints, within the DOF
bounds). The reference fixes only the arms and the neck, so the rest of that pose is a guess:
the torso and (``--body seated``) the legs are then fitted *with the arms held* at the reference
(the legs' hierarchy stages with the upper body visible, then three passes of the root blocks
of the refinement, holding the neck, head and arm joints where they are, and of the leg
blocks). A compass of every DOF (``combined``'s last stage) then refines that pose freely, and
a full ``combined`` fit runs from scratch. When the free compass pulls the arms more than 120 mm
off the reference, or the full fit ends at a lower cost far from it, the cost itself prefers a
wrong pose: the model (or the silhouettes), not the search, is what fails.
"""

import argparse
import json
import sys
import tempfile
import tomllib
from pathlib import Path

import cv2
import numpy as np
import tomli_w

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

HERE = Path(__file__).resolve().parent / "utrecht_reference"
DATA = Path(__file__).resolve().parents[2] / "shared" / "data" / "utrecht"
CAMERAS = ("cam1", "cam2", "cam3", "cam4")
ARM_JOINTS = ("l_elbow", "l_wrist", "r_elbow", "r_wrist")
UP = (0.0, 0.0, -1.0)
# The subject's own axes in the calibration's world, rows: left (+x, towards cam1), forward
# (+y, towards cam2), up (-z); see utrecht_reference/README.md
SUBJECT_AXES = np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]])


def opencv_camera(folder):
    """(K, distortion, rvec, tvec) of one ``config.xml``, read with OpenCV alone."""
    fs = cv2.FileStorage(str(folder / "config.xml"), cv2.FILE_STORAGE_READ)
    try:
        return (fs.getNode("CameraMatrix").mat(), fs.getNode("DistortionCoeffs").mat().ravel(),
                fs.getNode("Rotation").mat().reshape(3), fs.getNode("Translation").mat().reshape(3))
    finally:
        fs.release()


def dlt(marks, cams):
    """Linear DLT of ``{camera: (x, y)}`` (OpenCV pixel centres, distorted) -> (3,) world."""
    rows = []
    for c, p in marks.items():
        K, d, r, t = cams[c]
        u = cv2.undistortPoints(np.array([[p]], float), K, d, P=K).ravel()
        P = K @ np.hstack([cv2.Rodrigues(r)[0], t.reshape(3, 1)])
        rows += [u[0] * P[2] - P[0], u[1] * P[2] - P[1]]
    X = np.linalg.svd(np.asarray(rows))[2][-1]
    return X[:3] / X[3]


def project(X, cam):
    K, d, r, t = cam
    return cv2.projectPoints(np.asarray(X, float).reshape(1, 3), r, t, K, d)[0].ravel()


def reference(data=DATA):
    """``{frame: {joint: {"point": (3,) mm, "residuals": {cam: px}, "marks": {...}}}}``."""
    cams = {c: opencv_camera(data / c) for c in CAMERAS}
    notes = json.loads((HERE / "annotations.json").read_text())
    out = {}
    for frame, joints in notes["frames"].items():
        out[int(frame)] = {}
        for joint, marks in joints.items():
            centred = {c: np.asarray(p, float) - 0.5 for c, p in marks.items()}
            X = dlt(centred, cams)
            res = {c: float(np.linalg.norm(project(X, cams[c]) - p)) for c, p in centred.items()}
            loo = {}
            if len(centred) >= 3:
                for c in centred:
                    Y = dlt({k: v for k, v in centred.items() if k != c}, cams)
                    loo[c] = float(np.linalg.norm(project(Y, cams[c]) - centred[c]))
            out[int(frame)][joint] = {"point": X, "residuals": res, "left_out": loo,
                                      "cameras": sorted(centred)}
    return out


def cmd_triangulate(args):
    ref = reference()
    print("joint      frame  point (mm)                 residual px per camera "
          "[others' prediction in the left-out camera, px]")
    allres, allloo = [], []
    for frame, joints in ref.items():
        for joint, r in joints.items():
            res = "  ".join(f"{c} {v:4.1f}" + (f" [{r['left_out'][c]:4.1f}]" if r["left_out"]
                                                else "") for c, v in r["residuals"].items())
            print(f"{joint:10s} {frame:5d}  {np.array2string(r['point'], precision=0):26s} {res}")
            allres += list(r["residuals"].values())
            allloo += list(r["left_out"].values())
    print(f"\nreprojection residual: mean {np.mean(allres):.1f} px, max {np.max(allres):.1f} px "
          f"({len(allres)} marks); others' prediction in the left-out camera: mean "
          f"{np.mean(allloo):.1f} px, max {np.max(allloo):.1f} px")
    pts = {j: np.array([ref[f][j]["point"] for f in ref]) for j in next(iter(ref.values()))}
    spread = {j: float(np.linalg.norm(p - p.mean(0), axis=1).max()) for j, p in pts.items()}
    print("largest distance of a frame's point from the joint's mean over the frames (mm): "
          + ", ".join(f"{j} {v:.0f}" for j, v in spread.items()))
    forearm = {s: float(np.mean([np.linalg.norm(ref[f][f"{s}_elbow"]["point"]
                                                - ref[f][f"{s}_wrist"]["point"]) for f in ref]))
               for s in ("l", "r")}
    print(f"forearm (elbow to wrist) mean: left {forearm['l']:.0f} mm, right {forearm['r']:.0f} mm")


def track_rows(folder):
    rows = [json.loads(line) for line in (Path(folder) / "results.jsonl").read_text().splitlines()
            if line.strip()]
    return {int(r["frame"]): r for r in rows}


def joint_errors(row, points):
    """``{joint: mm}`` between a result row (metres) and reference points (mm)."""
    return {j: float(np.linalg.norm(np.asarray(row["joints"][j]) * 1000.0 - p))
            for j, p in points.items()}


def subject_offsets(rows, points):
    """``{joint: (3,) mm}``: the mean over result ``rows`` (metres) of each joint's offset from
    the reference ``points`` (mm), along the subject's left, forward and up
    (:data:`SUBJECT_AXES`). An error that points the same way in every frame is a bias of the
    fit (or of the reference), not noise."""
    return {j: SUBJECT_AXES @ np.mean([np.asarray(r["joints"][j]) * 1000.0 - p for r in rows],
                                      axis=0) for j, p in points.items()}


def cmd_compare(args):
    ref = reference()
    mean_ref = {j: np.mean([ref[f][j]["point"] for f in ref], axis=0) for j in ref[200]}
    for folder in args.track:
        rows = track_rows(folder)
        print(f"\n{folder}: {len(rows)} tracked frames")
        print("frame  " + "  ".join(f"{j:>9s}" for j in mean_ref) + "  arms mean  arms worst")
        for frame in sorted(ref):
            near = min(rows, key=lambda k: abs(k - frame))
            if abs(near - frame) > 2:
                continue
            e = joint_errors(rows[near], {j: r["point"] for j, r in ref[frame].items()})
            arms = [e[j] for j in ARM_JOINTS]
            print(f"{near:5d}  " + "  ".join(f"{e[j]:9.0f}" for j in mean_ref)
                  + f"  {np.mean(arms):9.0f}  {np.max(arms):10.0f}")
        every = [joint_errors(r, mean_ref) for r in rows.values()]
        arms = np.array([[e[j] for j in ARM_JOINTS] for e in every])
        print(f"every tracked frame against the mean reference: elbows and wrists mean "
              f"{arms.mean():.0f} mm, worst frame's mean {arms.mean(1).max():.0f} mm, worst joint "
              f"{arms.max():.0f} mm; frames with every arm joint within 120 mm: "
              f"{int((arms.max(1) <= 120).sum())}/{len(arms)}; top of the neck mean "
              f"{np.mean([e['head_base'] for e in every]):.0f} mm")
        per_joint = dict(zip(ARM_JOINTS, arms.mean(0)))
        print("  per joint mean: " + ", ".join(f"{j} {v:.0f}" for j, v in per_joint.items()))
        offsets = subject_offsets(list(rows.values()), mean_ref)
        print("  mean offset from the reference (mm, along the subject's left, forward, up): "
              + ", ".join(f"{j} ({', '.join(f'{v:+.0f}' for v in o)})"
                          for j, o in offsets.items()))


def scores(model_mask, observed):
    both = np.logical_and(model_mask, observed).sum()
    return both / max(model_mask.sum(), 1), both / max(observed.sum(), 1)


def cmd_held_out(args):
    from glpose.body import BodyModel
    from glpose.calibration import Rig, load_rig, save_toml
    from glpose.evaluator import Evaluator
    from glpose.glcontext import create_context
    from glpose.hull import crop_to_upper_body
    from glpose.pipeline import MaskPreparation, load_ignore_masks
    from glpose.segment import load_mask, mask_path
    from glpose.sequence import TrackSettings, track_sequence
    from glpose.shape import SubjectShape

    rig = load_rig(DATA, units="mm")
    prepare = MaskPreparation(rig, UP)
    ignore = load_ignore_masks(args.ignore_masks, rig)  # None without --ignore-masks
    ignored = MaskPreparation(rig, UP, ignore=ignore).ignore
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    ctx = create_context()
    table = []
    for held in CAMERAS:
        run = out / f"without_{held}"
        if not (run / "results.jsonl").exists():
            with tempfile.TemporaryDirectory() as tmp:
                calib = Path(tmp) / "rig.toml"
                save_toml(rig, calib)
                tables = tomllib.loads(calib.read_text())
                for entry in tables.values():
                    if entry.get("name") == held:
                        entry["ignore"] = True
                calib.write_text(tomli_w.dumps(tables))
                folder = None
                if ignore:  # the three cameras' ignore masks
                    folder = Path(tmp) / "ignore"
                    folder.mkdir()
                    for name, mask in ignore.items():
                        if name != held:
                            cv2.imwrite(str(folder / f"{name}.png"), mask.astype(np.uint8) * 255)
                track_sequence(TrackSettings(calib=str(calib), masks=args.masks, up=UP,
                                             frames=args.frames, body=args.body,
                                             shape=args.shape,
                                             fit_shape=args.fit_shape, no_crop=args.no_crop,
                                             ignore_masks=folder, no_overlay=True,
                                             keypoints=args.keypoints), str(run))
        rows = track_rows(run)
        frames = sorted(rows)
        shape_file = run / "shape.json"
        shape = SubjectShape.load(shape_file) if shape_file.exists() else (
            SubjectShape.load(args.shape) if args.shape else SubjectShape())
        model = BodyModel(shape, up=UP, body=args.body)
        i = rig.names.index(held)
        for frame in frames:
            raw = [load_mask(mask_path(args.masks, c.name, frame), c) for c in rig]
            whole = prepare(raw)
            upper, _ = crop_to_upper_body(prepare.rig, whole, shape, prepare.up)
            pose = np.asarray(rows[frame]["pose_vector"])
            pinhole = prepare.rig.cameras[i]
            with Evaluator(model, Rig([pinhole], up=UP), scale=1.0, ctx=ctx) as ev:
                m = ev.render_masks(pose[None])[0, 0, : pinhole.height, : pinhole.width]
            if ignored is not None:  # the chair's pixels in neither silhouette
                keep = ~ignored[i]
                m, whole, upper = m & keep, [w & keep for w in whole], [u & keep for u in upper]
            pw, rw = scores(m, whole[i])
            pu, ru = scores(m, upper[i])
            table.append((held, frame, pw, rw, pu, ru))
            print(f"{held} left out, frame {frame}: whole person precision {pw:.3f} recall "
                  f"{rw:.3f}; upper body precision {pu:.3f} recall {ru:.3f}", flush=True)
    left = " (the ignored pixels left out)" if ignored is not None else ""
    print(f"\nin the camera left out{left}:")
    print("camera  precision (whole)  recall (whole)  precision (upper)  recall (upper)")
    for held in CAMERAS:
        t = np.array([r[2:] for r in table if r[0] == held])
        print(f"{held:6s}  {t[:, 0].mean():17.3f}  {t[:, 1].mean():14.3f}  "
              f"{t[:, 2].mean():17.3f}  {t[:, 3].mean():14.3f}")


def held_reference(fitter, pose, seated, passes=3):
    """The torso (and the seated body's legs) fitted to the silhouettes with the neck, head
    and arm joints held where ``pose`` puts them: the legs' hierarchy stages (the upper body
    visible), then ``passes`` of the refinement's root blocks, holding only their upper-body
    joints (not the legs'), and of its leg blocks. Returns the last FitResult."""
    import dataclasses

    from glpose.body import PART_NAMES
    from glpose.fitting import LEG_STAGES, REFINEMENT, SEATED_REFINEMENT
    from glpose.skeleton import DOF_INDEX, JOINT_INDEX

    blocks = {s.name: s for s in (SEATED_REFINEMENT if seated else REFINEMENT)}
    root = tuple(dataclasses.replace(
        blocks[name], hold=tuple(j for j in blocks[name].hold if j in JOINT_INDEX),
        hold_by=tuple(d for d in blocks[name].hold_by if d in DOF_INDEX))  # the upper body's
        for name in ("refine root location", "refine root orientation"))
    legs = tuple(blocks[name] for name in blocks if name.endswith(("thigh", "shank")))
    if seated:
        pose = fitter.run_stages(LEG_STAGES, pose, fitted=PART_NAMES).pose
    for _ in range(passes):
        fit = fitter.run_stages(root + legs, pose)
        pose = fit.pose
    return fit


def cmd_oracle(args):
    import dataclasses

    from scipy.optimize import least_squares

    from glpose.body import BodyModel
    from glpose.calibration import load_rig
    from glpose.evaluator import Evaluator
    from glpose.fitting import COMPASS, SEATED_COMPASS, Fitter
    from glpose.hull import SilhouetteTest, crop_to_upper_body
    from glpose.pipeline import (
        MaskPreparation,
        fit_silhouettes,
        load_ignore_masks,
        search_bounds,
    )
    from glpose.segment import load_mask, mask_path
    from glpose.shape import SubjectShape
    from glpose.skeleton import SEATED, seated_legs

    points = {j: r["point"] / 1000.0 for j, r in reference()[args.frame].items()}
    rig = load_rig(DATA, units="mm")
    prepare = MaskPreparation(rig, UP, ignore=load_ignore_masks(args.ignore_masks, rig))
    masks = prepare([load_mask(mask_path(args.masks, c.name, args.frame), c) for c in rig])
    base = SubjectShape.load(args.shape) if args.shape else SubjectShape()
    shape = SubjectShape(**{k: v * args.size * (args.head if k.startswith("head") else 1.0)
                            for k, v in dataclasses.asdict(base).items()})
    seated = args.body == "seated"
    if not args.no_crop and not seated:  # the seated body explains the legs: no crop
        masks, _ = crop_to_upper_body(prepare.rig, masks, shape, prepare.up, below=args.below)
    model = BodyModel(shape, up=UP, body=args.body)
    names = list(points)
    rows = [SEATED.joint_index[j] for j in names]
    target = np.array([points[j] for j in names])

    def errors(pose):
        J = model.joint_positions(np.asarray(pose)[None])[0][rows] * 1000.0
        e = dict(zip(names, np.linalg.norm(J - target * 1000.0, axis=1)))
        return "  ".join(f"{j} {e[j]:4.0f}" for j in ARM_JOINTS)

    with Evaluator(model, prepare.rig, scale=0.5) as ev:
        ev.set_ignored(prepare.ignore)
        ev.set_observed(masks)
        lo, hi = search_bounds(prepare.rig, masks, model)
        best = None
        for facing in np.radians([0.0, 90.0, 180.0, -90.0]):
            x0 = np.r_[target.mean(0), 0.0, facing, np.zeros(15)]
            x0 = np.clip(np.r_[x0, seated_legs()] if seated else x0, lo, hi)
            fit = least_squares(
                lambda x: (model.joint_positions(x[None])[0][rows] - target).ravel(),
                x0, bounds=(lo, hi))
            best = fit if best is None or fit.cost < best.cost else best
        fitter = Fitter(ev, model, (lo, hi), fitness="xor", seed=0,
                        hull=SilhouetteTest(prepare.rig, masks))
        held = held_reference(fitter, best.x, seated)
        refined = fitter.run_stages((SEATED_COMPASS if seated else COMPASS,), held.pose)
        full, _, _ = fit_silhouettes(ev, model, prepare.rig, masks)
        print(f"frame {args.frame}, {args.body} body, "
              f"{'the shape of ' + args.shape if args.shape else 'default shape'} x{args.size}"
              + (f" (head x{args.head})" if args.head != 1 else "") + ", "
              + ("no crop" if args.no_crop or seated
                 else f"crop {args.below:+.2f} m below the waist")
              + (f", {args.ignore_masks} ignored" if args.ignore_masks else ""))
        rows_out = [("reference by IK", fitter.costs(best.x[None], None)[0], best.x),
                    (f"torso{' and legs' if seated else ''} fitted, arms held", held.cost,
                     held.pose),
                    ("free compass from there", refined.cost, refined.pose),
                    ("combined from scratch", full.cost, full.pose)]
        print(f"{'pose':34s}xor cost   elbow and wrist errors (mm)")
        for label, cost, pose in rows_out:
            print(f"{label:34s}{cost:8.3f}   {errors(pose)}")
        J = model.joint_positions(refined.pose[None])[0][rows]
        drift = 1000.0 * max(np.linalg.norm(J[names.index(j)] - points[j]) for j in ARM_JOINTS)
        if drift > 120.0:
            verdict = (f"the cost pulls the arms off the reference (up to {drift:.0f} mm in a "
                       "free compass): the model fails, not the search")
        elif full.cost <= refined.cost:
            verdict = "the cost prefers the wrong pose: the model fails, not the search"
        else:
            verdict = "the reference pose stays and costs less: the search fails"
        print(verdict)


def cmd_ignore_masks(args):
    """``utrecht_reference/chair.json``'s polygons as ``<camera>.png`` ignore masks for
    ``glpose track --ignore-masks`` (white = ignored, the recording's 644x486 images)."""
    spec = json.loads((HERE / "chair.json").read_text())
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    for camera, polygons in spec["polygons"].items():
        mask = np.zeros((486, 644), np.uint8)
        for polygon in polygons:
            cv2.fillPoly(mask, [np.array(polygon, np.int32)], 255)
        cv2.imwrite(str(out / f"{camera}.png"), mask)
        print(f"{out / (camera + '.png')}: {int((mask > 0).sum())} pixels ignored")


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = p.add_subparsers(dest="command", required=True)
    sub.add_parser("triangulate", help="the reference points and their residuals")
    c = sub.add_parser("compare", help="glpose track results against the reference")
    c.add_argument("track", nargs="+", help="output folders of glpose track on the recording")
    h = sub.add_parser("held-out", help="fit on three cameras, score in the fourth")
    h.add_argument("--masks", required=True, help="masks saved by glpose track --save-masks")
    h.add_argument("--out", required=True, help="folder for the four runs")
    h.add_argument("--frames", default="100:301:100", help="frames to track, A:B:C")
    h.add_argument("--fit-shape", type=int, default=0)
    h.add_argument("--no-crop", action="store_true")
    h.add_argument("--ignore-masks", help="ignore masks (the chair: `ignore-masks` writes "
                   "them), used by the three cameras' fits and left out of the scores")
    o = sub.add_parser("oracle", help="is a failure the search's or the model's?")
    o.add_argument("--masks", required=True, help="masks saved by glpose track --save-masks")
    o.add_argument("--frame", type=int, default=200, help="an annotated frame")
    o.add_argument("--size", type=float, default=1.3,
                   help="the default shape (or --shape) times this")
    o.add_argument("--below", type=float, default=0.12,
                   help="crop this far below the waist, metres (track's crop: 0.12)")
    o.add_argument("--no-crop", action="store_true")
    o.add_argument("--ignore-masks", help="ignore masks (the chair: `ignore-masks` writes "
                   "them)")
    o.add_argument("--head", type=float, default=1.0,
                   help="the head's height and girth times this as well (a mask, a hat)")
    for q in (h, o):
        q.add_argument("--body", choices=("upper", "seated"), default="upper",
                       help="the paper's upper body (default) or the seated body with legs")
    h.add_argument("--shape", help="a shape JSON file for the fits (default: the average)")
    h.add_argument("--keypoints", help="2-D keypoint files (glpose track --keypoints); the "
                   "camera left out's are not used")
    o.add_argument("--shape", help="a shape JSON file (default: the average), times --size")
    g = sub.add_parser("ignore-masks", help="the chair's ignore masks from chair.json")
    g.add_argument("--out", default=str(HERE / "ignore"),
                   help="folder for <camera>.png (default utrecht_reference/ignore)")
    args = p.parse_args()
    if not DATA.is_dir():
        raise SystemExit(f"the Utrecht recording is not at {DATA}")
    {"triangulate": cmd_triangulate, "compare": cmd_compare,
     "held-out": cmd_held_out, "oracle": cmd_oracle,
     "ignore-masks": cmd_ignore_masks}[args.command](args)


if __name__ == "__main__":
    main()
