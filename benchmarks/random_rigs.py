"""Fitting accuracy on random rigs, facings, subjects' poses, rendered by an independent rasteriser.

    python benchmarks/random_rigs.py [--poses 50] [--seed 0] [--method combined]
        [--scale 0.5] [--noise 1.5] [--particles 10] [--json FILE] [--only I,J,...]
        [--body upper|seated] [--coarse] [--repeats K] [--attempts K] [--keypoints SIGMA_MM]

Nothing here is tuned to glpose's studio: for every pose (seeded by ``--seed`` and the pose
number, so a second seed draws a different set of rigs, facings and poses)

* **a random rig** (:func:`random_rig`): 3-8 cameras at azimuths uniform over the full circle,
  elevations -10 to 60 degrees, 1.8-5 m from the person, focal lengths drawn in 400-1500 px
  (reduced, 10% at a time, until the whole body is in the picture), image sizes from 640x480 to
  1920x1080, principal points up to 8% off centre, and with probability 0.3 one camera overhead
  (elevation 75-88 degrees); world up +z, as ``glpose fit --up 0 0 1`` is told;
* **the facing** uniform over 360 degrees (``beta0``);
* **a seated pose** (:func:`sample_pose`) from one of eight families: near neutral, hands on
  the lap, hands on the knees, arms crossed, reaching forward, a hand at the face, leaning
  (with one of the arm families), and uniform within the anatomical bounds;
* with ``--body seated``, **legs** (the seated body, :data:`glpose.skeleton.SEATED`): thighs
  forward 60-115 degrees, apart -5 to 25, twisted -20 to 20, knees bent 45-120 degrees (each
  leg drawn on its own), and the whole person, legs and feet, in every camera;
* **silhouettes** rasterised on the CPU by the tests' rasteriser (``tests/_cpu_raster.py``, no
  GL, no code shared with the evaluator) from the level-2 subdivided skin, then damaged as in
  ``glpose demo`` (``--noise`` px of boundary noise, 3 holes, 6 specks).

With ``--keypoints SIGMA_MM`` the fit also gets 2-D keypoint detections of the true joints
(:func:`simulated_keypoints`: normal errors of that size at the person, misses, outliers and
views with left and right swapped), as ``glpose track --keypoints`` gives it a detector's.

Each pose is fitted exactly as ``glpose fit`` fits it (:func:`glpose.pipeline.fit_silhouettes`,
default options; ``--coarse`` as ``glpose fit --coarse``, ``--attempts`` as ``glpose fit
--attempts``, each attempt's worst joint in the JSON). Reported: mean and median
MPJPE (mm), the share of poses with every joint within 50 mm, evaluations and seconds per
pose, and every failure (worst joint > 50 mm) with its cause (:func:`failure_cause`) and its
kind: ``search`` when the true pose costs less than the fit (the optimiser missed it), ``cost``
when the fit costs less (the fitness itself prefers the wrong pose, and no search can fix it).
Where the fit reports a quality figure (``FitResult.quality``), how well its ``poor`` flag,
and the warning (``poor`` or ``doubtful``), separate the failures from the good fits; and how
many failures and good fits end with a forearm at a bound (:func:`forearms_at_bounds`).

The share within 50 mm comes with its 95 % (Wilson) interval: over 50 poses it is about
+-11 points wide, so a change that moves a seed by two or three poses has not been shown to
help. The fit itself is seeded (``--seed`` + the pose number); ``--repeats K`` fits every
pose K times with other fitter seeds (the rig, pose and masks the same; repeat 0 is the
plain run) and reports how many poses succeed in every repeat, in none, and in some: those
last are the poses a change can flip by chance, without being better or worse.
"""

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np
from scipy.stats import binomtest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tests"))

from _cpu_raster import silhouette  # noqa: E402

from glpose.body import BodyModel  # noqa: E402
from glpose.calibration import Rig  # noqa: E402
from glpose.camera import Camera, look_at  # noqa: E402
from glpose.evaluator import Evaluator  # noqa: E402
from glpose.fitness import get_fitness  # noqa: E402
from glpose.glcontext import create_context  # noqa: E402
from glpose.keypoints import (  # noqa: E402
    KEYPOINT_JOINTS,
    KEYPOINT_WEIGHT,
    MIRROR,
    Keypoints,
    model_keypoint_joints,
)
from glpose.pipeline import fit_silhouettes, mpjpe  # noqa: E402
from glpose.skeleton import DOF_BOUNDS_DEG, N_DOF, SEATED, Pose  # noqa: E402
from glpose.synthetic import damage_mask  # noqa: E402

DOF_INDEX = SEATED.dof_index  # the paper's DOF keep their indices with legs
REPEAT_SEED_STEP = 1000  # --repeats: repeat r fits with the fitter seed + r times this
UP = np.array([0.0, 0.0, 1.0])  # world up of every random scene
SEAT = np.array([0.0, 0.0, 0.70])  # metres: the waist of the seated person, before jitter
SIZES = ((640, 480), (800, 600), (1024, 768), (1280, 720), (1280, 960), (1920, 1080))
TRUTH_LEVEL = 2  # subdivision level of the rasterised truth (the fit draws level 1)
MARGIN = 0.03  # share of the image side kept free around the body

# Seated pose families: uniform ranges in degrees per DOF; DOF not named keep NEUTRAL's range.
# Arm ranges are given once and used for both arms (mirrored by the model's conventions).
NEUTRAL = {
    "alpha0": (-5, 20), "gamma0": (-8, 8), "alpha1": (-10, 30), "gamma1": (-15, 15),
    "alpha2": (-5, 15), "gamma2": (-5, 15),
    "alpha3": (-10, 60), "beta3": (-20, 50), "gamma3": (0, 45), "alpha4": (20, 120),
}
ARM_FAMILIES = {
    "hands on lap": {"alpha3": (5, 30), "beta3": (10, 40), "gamma3": (0, 20),
                     "alpha4": (50, 85)},
    "hands on knees": {"alpha3": (30, 60), "beta3": (0, 30), "gamma3": (0, 15),
                       "alpha4": (10, 45)},
    "arms crossed": {"alpha3": (25, 50), "beta3": (55, 85), "gamma3": (0, 15),
                     "alpha4": (95, 130)},
    "reaching forward": {"alpha3": (70, 105), "beta3": (-10, 20), "gamma3": (0, 25),
                         "alpha4": (0, 25)},
}
FAMILIES = ("neutral", "hands on lap", "hands on knees", "arms crossed", "reaching forward",
            "hand at face", "leaning", "uniform")
HAND_AT_FACE = {"alpha3": (50, 80), "beta3": (30, 60), "gamma3": (10, 35), "alpha4": (125, 145)}
ARM_DOFS = {"alpha3": "alpha6", "beta3": "beta6", "gamma3": "gamma6", "alpha4": "alpha7",
            "alpha2": "alpha5", "gamma2": "gamma5"}


LEGS = {"alpha8": (60, 115), "gamma8": (-5, 25), "beta8": (-20, 20), "alpha9": (45, 120)}
RIGHT_LEG = {"alpha8": "alpha10", "gamma8": "gamma10", "beta8": "beta10", "alpha9": "alpha11"}


def seated_legs(rng):
    """The 8 leg angles (radians, :data:`glpose.skeleton.LEG_DOF_NAMES` order) of a seated
    person, each leg drawn on its own from :data:`LEGS`."""
    deg = _draw(rng, LEGS)
    deg.update({RIGHT_LEG[k]: v for k, v in _draw(rng, LEGS).items()})
    legs = np.zeros(SEATED.n_dof - N_DOF)
    for name, value in deg.items():
        legs[DOF_INDEX[name] - N_DOF] = np.radians(value)
    return legs


def _draw(rng, ranges):
    return {name: rng.uniform(*r) for name, r in ranges.items()}


def sample_pose(rng, family):
    """One pose (20,) of a family (:data:`FAMILIES`): radians and metres, facing uniform."""
    deg = {}
    if family == "uniform":
        for name, (lo, hi) in DOF_BOUNDS_DEG.items():
            deg[name] = rng.uniform(lo, hi)
    else:
        base = dict(NEUTRAL)
        deg.update(_draw(rng, base))
        left = right = base
        if family in ARM_FAMILIES:
            left = right = {**base, **ARM_FAMILIES[family]}
        elif family == "hand at face":
            left, right = ({**base, **HAND_AT_FACE}, base)[:: 1 if rng.random() < 0.5 else -1]
        elif family == "leaning":
            arms = ARM_FAMILIES[list(ARM_FAMILIES)[rng.integers(len(ARM_FAMILIES))]]
            left = right = {**base, **arms}
            deg["alpha0"] = rng.choice([-1, 1]) * rng.uniform(15, 30) + 5
            deg["gamma0"] = rng.choice([-1, 1]) * rng.uniform(10, 25)
        deg.update(_draw(rng, {k: left[k] for k in ARM_DOFS}))
        deg.update({ARM_DOFS[k]: v for k, v in _draw(rng, {k: right[k] for k in ARM_DOFS}).items()})
        deg["beta0"] = rng.uniform(-180, 180)
    pose = np.zeros(N_DOF)
    for name, value in deg.items():
        lo, hi = DOF_BOUNDS_DEG[name]
        pose[DOF_INDEX[name]] = np.radians(np.clip(value, lo, hi))
    pose[:3] = SEAT + rng.uniform(-0.05, 0.05, 3)
    return pose


def _fits(camera, vertices):
    """True if every vertex projects inside the image with :data:`MARGIN` to spare."""
    z = camera.world_to_camera(vertices)[:, 2]
    if np.any(z < 0.3):
        return False
    uv = camera.project_pinhole(vertices)
    w, h = camera.size
    m = MARGIN * np.array([w, h])
    return bool(np.all(uv >= m) and np.all(uv <= np.array([w, h]) - 1 - m))


def random_rig(rng, vertices, name_prefix="cam"):
    """3-8 cameras around ``vertices`` (the posed body, (K, 3) metres), module docstring."""
    centre = 0.5 * (vertices.min(axis=0) + vertices.max(axis=0))
    n = int(rng.integers(3, 9))
    overhead = rng.random() < 0.3
    cameras = []
    while len(cameras) < n:
        top = overhead and len(cameras) == n - 1
        azimuth = rng.uniform(0, 2 * np.pi)
        elevation = np.radians(rng.uniform(75, 88) if top else rng.uniform(-10, 60))
        distance = rng.uniform(2.0, 3.5) if top else rng.uniform(1.8, 5.0)
        eye = centre + distance * np.array([np.cos(elevation) * np.cos(azimuth),
                                            np.cos(elevation) * np.sin(azimuth),
                                            np.sin(elevation)])
        target = centre + rng.uniform(-0.1, 0.1, 3)
        R, t = look_at(eye, target, UP)
        w, h = SIZES[rng.integers(len(SIZES))]
        f = rng.uniform(400, 1500)
        c = np.array([w, h]) / 2 - 0.5 + rng.uniform(-0.08, 0.08, 2) * [w, h]
        for _ in range(30):
            K = np.array([[f, 0, c[0]], [0, f, c[1]], [0, 0, 1.0]])
            camera = Camera(f"{name_prefix}{len(cameras)}", K, None, R, t, (w, h))
            if _fits(camera, vertices):
                cameras.append(camera)
                break
            f *= 0.9
    return Rig(cameras, up=UP)


def failure_cause(pose, truth, errors):
    """Why a fit failed (worst joint > 50 mm): ``facing`` (beta0 off by more than 90 degrees),
    ``root`` (waist > 50 mm off), ``arm`` (an elbow or wrist > 100 mm off), else ``other``."""
    d_beta = np.degrees(np.angle(np.exp(1j * (pose[DOF_INDEX["beta0"]]
                                             - truth[DOF_INDEX["beta0"]]))))
    if abs(d_beta) > 90:
        return f"facing (beta0 off by {d_beta:+.0f} deg)"
    if errors["root"] > 50:
        return f"root ({errors['root']:.0f} mm)"
    limbs = {n: e for n, e in errors.items() if n.endswith(("elbow", "wrist"))}
    worst = max(limbs, key=limbs.get)
    if limbs[worst] > 100:
        return f"arm ({worst} {limbs[worst]:.0f} mm)"
    legs = {n: e for n, e in errors.items() if n.endswith(("knee", "ankle"))}
    if legs and max(legs.values()) > 100:
        worst = max(legs, key=legs.get)
        return f"leg ({worst} {legs[worst]:.0f} mm)"
    name = max(errors, key=errors.get)
    return f"other ({name} {errors[name]:.0f} mm)"


def make_case(i, seed, model, noise):
    """Truth pose, rig and damaged masks of pose ``i`` of seed ``seed``."""
    rng = np.random.default_rng([seed, i])
    family = FAMILIES[i % len(FAMILIES)]
    truth = sample_pose(rng, family)
    if model.skeleton.has_legs:  # drawn after the upper body: its poses stay the same
        truth = np.r_[truth, seated_legs(rng)]
    vertices = model.vertices(truth, TRUTH_LEVEL)[0]
    triangles = model.triangles_at(TRUTH_LEVEL) if hasattr(model, "triangles_at") else None
    if triangles is None:
        from glpose.subdivision import triangulate

        triangles = triangulate(model.faces_at(TRUTH_LEVEL))
    rig = random_rig(rng, vertices)
    masks = [damage_mask(silhouette(c, vertices, triangles), rng, boundary_noise=noise,
                         holes=3 if noise else 0, specks=6 if noise else 0) for c in rig]
    return family, truth, rig, masks


KEYPOINT_DROP = 0.1  # simulated detections (--keypoints): this share of keypoints missing, ...
KEYPOINT_OUTLIER = 0.05  # ... this share anywhere in the image, ...
KEYPOINT_SWAP = 0.1  # ... and in this share of the views the person's left and right swapped


def simulated_keypoints(rig, model, truth, sigma_mm, rng, weight=KEYPOINT_WEIGHT):
    """Detections of the true joints in every camera, as a 2-D detector errs
    (:class:`glpose.keypoints.Keypoints`): each keypoint off by a normal error of
    ``sigma_mm`` at the joint's depth (each axis), its confidence uniform in 0.5-1;
    :data:`KEYPOINT_DROP` of them missing, :data:`KEYPOINT_OUTLIER` anywhere in the image, and
    in :data:`KEYPOINT_SWAP` of the views every left keypoint given the right's place."""
    joints = model_keypoint_joints(model, truth)
    J = len(KEYPOINT_JOINTS)
    points = np.zeros((len(rig), J, 3))
    for i, cam in enumerate(rig):
        uv = cam.project_pinhole(np.nan_to_num(joints))
        depth = cam.world_to_camera(np.nan_to_num(joints))[:, 2]
        uv = uv + rng.normal(0.0, 1.0, (J, 2)) * (sigma_mm / 1000 * cam.K[0, 0] / depth)[:, None]
        if rng.random() < KEYPOINT_SWAP:
            uv = uv[MIRROR]
        wild = rng.random(J) < KEYPOINT_OUTLIER
        uv[wild] = rng.uniform([0, 0], cam.size, (int(wild.sum()), 2))
        conf = rng.uniform(0.5, 1.0, J)
        conf[(rng.random(J) < KEYPOINT_DROP) | ~np.isfinite(joints[:, 0])] = 0.0
        points[i, :, :2], points[i, :, 2] = uv, conf
    return Keypoints(rig, points, weight)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--poses", type=int, default=50)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--method", default="combined")
    p.add_argument("--scale", type=float, default=0.5)
    p.add_argument("--noise", type=float, default=1.5)
    p.add_argument("--particles", type=int, default=10, help="swarm size (glpose fit's default)")
    p.add_argument("--only", default=None, help="comma-separated pose numbers to run")
    p.add_argument("--draw-everything", action="store_true",
                   help="draw every triangle of every particle (Evaluator draw_fixed_once=False)")
    p.add_argument("--body", choices=("upper", "seated"), default="upper",
                   help="the paper's upper body (default) or the seated body with legs")
    p.add_argument("--coarse", action="store_true",
                   help="combined's coarse stages one level down at half the scale "
                   "(glpose fit --coarse)")
    p.add_argument("--repeats", type=int, default=1,
                   help="fit every pose this many times with other fitter seeds (default 1)")
    p.add_argument("--attempts", type=int, default=1,
                   help="fit a pose still poor after its recovery from scratch again, up to "
                   "this many times in all (glpose fit --attempts; default 1)")
    p.add_argument("--keypoints", type=float, default=None, metavar="SIGMA_MM",
                   help="also give the fit simulated 2-D keypoint detections of the true "
                   "joints, off by this much at the person (simulated_keypoints)")
    p.add_argument("--keypoint-weight", type=float, default=KEYPOINT_WEIGHT,
                   help="their term's weight (glpose track --keypoint-weight)")
    p.add_argument("--json", type=Path)
    args = p.parse_args()
    if args.repeats < 1:
        p.error("--repeats must be at least 1")
    if args.attempts < 1:
        p.error("--attempts must be at least 1")
    model = BodyModel(up=UP, body=args.body)
    ctx = create_context()
    rows = []
    only = [int(k) for k in args.only.split(",")] if args.only else range(args.poses)
    for i, repeat in ((i, r) for i in only for r in range(args.repeats)):
        if repeat == 0:
            family, truth, rig, masks = make_case(i, args.seed, model, args.noise)
        t0 = time.perf_counter()
        with Evaluator(model, rig, scale=args.scale, ctx=ctx,
                       draw_fixed_once=not args.draw_everything) as ev:
            ev.set_observed(masks)
            kp = None if args.keypoints is None else simulated_keypoints(
                rig, model, truth, args.keypoints, np.random.default_rng([args.seed, i, 1]),
                args.keypoint_weight)
            fit, _, bounds = fit_silhouettes(ev, model, rig, masks, args.method,
                                             seed=args.seed + i + REPEAT_SEED_STEP * repeat,
                                             particles=args.particles, coarse=args.coarse,
                                             attempts=args.attempts, keypoints=kp)
            m, o = ev.evaluate_transforms(model.joint_transforms(truth[None], model.part_names))
            truth_cost = float(get_fitness("xor")(m, o, ev.observed_pixels)[0])
            if kp is not None:  # the fit's cost has the keypoint term: the truth's too
                joints = model_keypoint_joints(model, truth[None])
                truth_cost += kp.weight * float(kp.cost(np.nan_to_num(joints),
                                                        np.isfinite(joints[..., 0]))[0])
        seconds = time.perf_counter() - t0
        true_joints = model.joint_positions(truth)
        error, per = mpjpe(model.joint_positions(fit.pose), true_joints)
        worst = max(per.values())
        quality = getattr(fit, "quality", None)
        row = {"pose": i, "repeat": repeat, "family": family, "cameras": len(rig),
               "sizes": [list(c.size) for c in rig],
               "focal_px": [round(float(c.K[0, 0])) for c in rig],
               "facing_deg": float(np.degrees(truth[DOF_INDEX["beta0"]])),
               "mpjpe_mm": error, "worst_joint_mm": worst, "joint_errors_mm": per,
               "fit_dof": Pose(fit.pose).to_dict(), "truth_dof": Pose(truth).to_dict(),
               "hypotheses": fit.hypotheses, "restarts": fit.restarts,
               "polish": fit.polish, "fine": fit.fine,
               "attempts": [dict(a, worst_joint_mm=max(
                   mpjpe(model.joint_positions(q), true_joints)[1].values()))
                            for a, q in zip(fit.attempts, fit.attempt_poses)],
               "evaluations": int(fit.evaluations),
               "coarse_evaluations": int(fit.coarse_evaluations),
               "fine_evaluations": int(fit.fine_evaluations), "seconds": seconds,
               "cost": fit.cost,
               "quality": quality,
               "truth_cost": truth_cost,
               "root_in_box": bool(np.all((bounds[0, :3] <= truth[:3])
                                          & (truth[:3] <= bounds[1, :3]))),
               "cause": failure_cause(fit.pose, truth, per) if worst > 50 else None}
        if row["cause"]:  # which of the two: the search missed, or the fitness misleads
            row["kind"] = "search" if truth_cost < fit.cost else "cost"
        rows.append(row)
        flag = "" if quality is None else f" quality {quality['score']:.3f}" + (
            f" piece {quality['residual_share']:.1%}" if "residual_share" in quality else "") + (
            f" slack {min(quality['arm_slack'].values()):.2f}" if "arm_slack" in quality
            else "") + (
            " POOR" if quality["poor"] else " doubtful" if quality.get("doubtful") else "")
        print(f"pose {i:3d}{f' repeat {repeat}' if args.repeats > 1 else ''} {family:<17} "
              f"{len(rig)} cams: MPJPE {error:6.1f} mm, worst "
              f"{worst:6.1f} mm, {fit.evaluations:5d} evals, {seconds:5.1f} s, cost "
              f"{fit.cost:.3f} (truth {truth_cost:.3f}){flag}"
              + (f"  FAIL {row['cause']}" if row["cause"] else ""),
              flush=True)
    report(rows)
    ctx.release()
    if args.json:
        args.json.write_text(json.dumps({"seed": args.seed, "method": args.method,
                                         "scale": args.scale, "noise": args.noise,
                                         "coarse": args.coarse, "keypoints": args.keypoints,
                                         "keypoint_weight": args.keypoint_weight,
                                         "body": args.body, "repeats": args.repeats,
                                         "joints": list(model.skeleton.joint_names),
                                         "rows": rows}, indent=1))


def within_share(rows, limit_mm=50.0):
    """Fits with every joint within ``limit_mm``: (count, fits, 95 % Wilson interval low,
    high) of the share."""
    k = sum(r["worst_joint_mm"] <= limit_mm for r in rows)
    ci = binomtest(k, len(rows)).proportion_ci(method="wilson")
    return k, len(rows), float(ci.low), float(ci.high)


def repeat_agreement(rows, limit_mm=50.0):
    """Over the poses fitted more than once (``--repeats``): how many have every joint
    within ``limit_mm`` in every repeat, in none, and in some (``(always, never, some)``)."""
    by_pose = {}
    for r in rows:
        by_pose.setdefault(r["pose"], []).append(r["worst_joint_mm"] <= limit_mm)
    runs = [v for v in by_pose.values() if len(v) > 1]
    always = sum(all(v) for v in runs)
    never = sum(not any(v) for v in runs)
    return always, never, len(runs) - always - never


CLOSE_CALL = 1.2  # the beam's other hypothesis costing less than this times the kept one


def close_calls(rows, ratio=CLOSE_CALL, limit_mm=50.0):
    """Fits split by how close the beam's decision was (``hypotheses``: the other facing
    hypothesis's cost under ``ratio`` times the kept one's, or not): ``((close fits, of them
    failed), (other fits, of them failed))``, failed = a joint more than ``limit_mm`` off.
    Fits without two hypotheses are left out."""
    split = []
    for r in rows:
        costs = sorted(h["cost"] for h in r.get("hypotheses") or ())
        if len(costs) >= 2:
            split.append((costs[1] < ratio * costs[0], r["worst_joint_mm"] > limit_mm))
    return _tally(split)


def _tally(split):
    """``((members, of them marked), (others, of them marked))`` of ``(member, marked)``
    pairs: the counts :func:`close_calls` and :func:`forearms_at_bounds` report."""
    out = {True: [0, 0], False: [0, 0]}
    for member, marked in split:
        out[bool(member)][0] += 1
        out[bool(member)][1] += bool(marked)
    return tuple(out[True]), tuple(out[False])


FOLDED_DEG = 5.0  # an elbow flexed within this of its upper bound is folded back ...
TWISTED_DEG = 10.0  # ... and an upper arm twisted within this of either bound, at its end


def forearms_at_bounds(rows, limit_mm=50.0):
    """``(failures, of them with a forearm at a bound), (good fits, of them)``: a fit's
    forearm is at a bound where an elbow's flexion (``alpha4``/``alpha7``) lies within
    :data:`FOLDED_DEG` of its upper bound (folded back onto the upper arm) or an upper arm's
    twist (``beta3``/``beta6``) within :data:`TWISTED_DEG` of either bound (``fit_dof``,
    degrees). The upper arm is fitted with its forearm hidden and may sit in the Euler
    solution whose twist range cannot turn the forearm where it is (ARCHITECTURE, "Forearms
    from the other Euler solution"). Seeds 12-19 (the fits of 2026-12-24): 52 of the 88
    failures and 18 of the 312 good fits."""
    def at_bound(dof):
        return (any(DOF_BOUNDS_DEG[d][1] - dof[d] < FOLDED_DEG for d in ("alpha4", "alpha7"))
                or any(min(dof[d] - DOF_BOUNDS_DEG[d][0], DOF_BOUNDS_DEG[d][1] - dof[d])
                       < TWISTED_DEG for d in ("beta3", "beta6")))

    return _tally((r["worst_joint_mm"] > limit_mm, at_bound(r["fit_dof"])) for r in rows)


def report(rows):
    err = np.array([r["mpjpe_mm"] for r in rows])
    good = np.array([r["worst_joint_mm"] <= 50 for r in rows])
    k, n, lo, hi = within_share(rows)
    print(f"\n{len(rows)} fits: median MPJPE {np.median(err):.1f} mm, mean {err.mean():.1f} mm, "
          f"every joint within 50 mm {k}/{n} = {100 * k / n:.0f}% (95% interval "
          f"{100 * lo:.0f}-{100 * hi:.0f}%), evaluations per pose mean "
          f"{np.mean([r['evaluations'] for r in rows]):.0f} max "
          f"{max(r['evaluations'] for r in rows)}, seconds per pose "
          f"{np.mean([r['seconds'] for r in rows]):.1f}")
    always, never, some = repeat_agreement(rows)
    if always + never + some:
        print(f"over {always + never + some} poses fitted more than once: within 50 mm in every "
              f"repeat {always}, in none {never}, in some {some} (those a change can flip by "
              "chance)")
    for r in rows:
        if r["cause"]:
            repeat = f" repeat {r['repeat']}" if r.get("repeat") else ""
            print(f"  failure pose {r['pose']}{repeat} ({r['family']}, {r['cameras']} cameras): "
                  f"{r['cause']}, MPJPE {r['mpjpe_mm']:.0f} mm, {r['kind']} (cost "
                  f"{r['cost']:.3f}, truth {r['truth_cost']:.3f})")
    failed = [r for r in rows if r["cause"]]
    outside = [r for r in rows if not r.get("root_in_box", True)]
    print(f"the true root outside the search box (hull.root_bounds): {len(outside)} poses, "
          f"{sum(bool(r['cause']) for r in outside)} of them failed")
    if failed:
        search = sum(r["kind"] == "search" for r in failed)
        print(f"failures the search missed (the true pose costs less than the fit): {search}/"
              f"{len(failed)}; failures the fitness prefers (the fit costs less than the true "
              f"pose): {len(failed) - search}/{len(failed)}")
    (close, close_failed), (clear, clear_failed) = close_calls(rows)
    if close + clear:
        print(f"close calls at the beam (the other facing within {CLOSE_CALL:g} times the kept "
              f"one's cost): {close} fits, {close_failed} of them failed; the other {clear} "
              f"fits: {clear_failed} failed")
    (failures, failures_at), (fine, fine_at) = forearms_at_bounds(rows)
    print(f"a forearm at a bound (elbow flexion or upper-arm twist): {failures_at}/{failures} "
          f"failures, {fine_at}/{fine} good fits")
    if rows and rows[0]["quality"] is not None:
        poor = np.array([r["quality"]["poor"] for r in rows])
        warned = poor | np.array([bool(r["quality"].get("doubtful")) for r in rows])
        bad = ~good
        print(f"quality flag: {poor[bad].sum()}/{bad.sum()} failures flagged poor, "
              f"{poor[good].sum()}/{good.sum()} good fits flagged poor; poor or doubtful (the "
              f"warning): {warned[bad].sum()}/{bad.sum()} failures, {warned[good].sum()}/"
              f"{good.sum()} good fits")


if __name__ == "__main__":
    main()
