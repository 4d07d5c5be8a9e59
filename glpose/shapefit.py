"""The subject's shape from the footage (beyond the paper, whose limb lengths are fixed, §V-B).

A default shape is an average adult; a real subject, or a calibration whose scale is off,
differs by tens of per cent (the Utrecht forearm is about 1.35x the default), and a model of
the wrong size hides inside the silhouette in a wrong pose. :class:`ShapeEstimator` fits the
segment lengths and girths (:data:`SHAPE_DOF`, within :data:`SHAPE_BOUNDS`) jointly with the
poses of several frames by alternation:

1. every frame's pose is fitted with the current shape (round 0: the ``combined`` schedule;
   round 1 keeps the better of a fresh ``combined`` fit and a refinement of the previous pose,
   because the first shape step can move far; later rounds refine);
2. the shape is fitted given those poses: one PSO over the 11 shape DOF (the seated body's:
   16, its legs' lengths and girths too, :func:`shape_dof`), its cost the mean of
   the frames' whole-body costs (``xor`` by default, which penalises a model too large as much
   as one too small; eq. 9's overlap alone would grow it without bound). The step starts
   with the overall size (one factor on every segment, poses held), then the proportions.
3. after the last round, the coupled step (:meth:`ShapeEstimator.couple`): the lengths whose
   change the held poses of step 2 absorb (the upper body's every length and the shoulder
   width; the seated body's split between thigh and shank), moved with every frame's pose
   polished again for each candidate.

Several frames with different poses separate what one frame cannot (an upper arm from the
forearm of a straight arm). Every candidate shape is drawn with the frame evaluators' skin
through :meth:`glpose.body.BodyModel.reshaped`, so a shape step needs no new GPU buffers.
"""

import itertools
import time
from dataclasses import dataclass, field, replace

import numpy as np

from .evaluator import Evaluator
from .fitness import get_fitness
from .fitting import (
    COMBINED_STEP,
    REFINEMENT,
    SEATED_COMBINED_STEP,
    SEATED_REFINEMENT,
    Fitter,
    hold_joints,
)
from .hull import SilhouetteTest
from .keypoints import model_keypoint_joints
from .pipeline import search_bounds
from .progress import open_task
from .pso import PSO, ExponentialInertia
from .shape import SubjectShape
from .skeleton import dof_bounds

# The shape DOF: every length and girth of SubjectShape except the two kept in proportion
# (waist girth follows chest girth, so the torso keeps its taper and ``reshaped`` stays exact;
# the shoulder drop, 3 cm, is below what silhouettes resolve).
SHAPE_DOF = ("torso_length", "shoulder_width", "neck_length", "head_height", "upper_arm_length",
             "forearm_length", "chest_girth", "neck_girth", "head_girth", "upper_arm_girth",
             "forearm_girth")
# The seated body's legs add their lengths and girths (the hip drop, 9 cm below the waist,
# stays: the waist is not a silhouette edge).
LEG_SHAPE_DOF = ("hip_width", "thigh_length", "shank_length", "thigh_girth", "calf_girth")
# Anatomical bounds, metres: adult ranges widened by about 10 % (anthropometric tables give
# forearm 0.22-0.32 m, upper arm 0.26-0.38 m for the 5th-95th percentile). The head's bounds
# include hair and headwear, which are part of the silhouette (the Utrecht subject wears a
# horse mask about twice the size of a head).
SHAPE_BOUNDS = {
    "torso_length": (0.34, 0.70),
    "shoulder_width": (0.26, 0.52),
    "neck_length": (0.05, 0.18),
    "head_height": (0.14, 0.42),
    "upper_arm_length": (0.20, 0.44),
    "forearm_length": (0.17, 0.42),
    "chest_girth": (0.70, 1.50),
    "neck_girth": (0.28, 0.55),
    "head_girth": (0.45, 1.15),
    "upper_arm_girth": (0.18, 0.48),
    "forearm_girth": (0.15, 0.40),
    # the legs (tables: thigh, hip to knee, 0.38-0.50 m; shank, knee to ankle, 0.36-0.48 m),
    # widened as the arms' are; girths include loose trousers
    "hip_width": (0.12, 0.30),
    "thigh_length": (0.30, 0.64),
    "shank_length": (0.30, 0.64),
    "thigh_girth": (0.38, 0.90),
    "calf_girth": (0.26, 0.60),
}
ROUNDS = 3  # pose / shape alternations
FRESH_ROUNDS = (1,)  # rounds whose pose step also fits every frame from scratch
SHAPE_CHANGES = 20  # N of the shape step's inertia schedule (eq. 10)
SHAPE_PARTICLES = 20  # the shape step's swarm: 11 (16) DOF, a particle costs only F evaluations
SHAPE_SIGMA = 0.05  # the shape swarm starts around the current shape, this share of each range
SCALE_BOUNDS = (0.7, 1.45)  # the overall size step: the whole shape times this factor
OUTLIER_RATIO = 1.5  # a frame whose cost exceeds this times the median sits out the shape step
# A later round's pose step, around the last pose, per body.
POSE_REFINE = {"upper": REFINEMENT + (COMBINED_STEP,),
               "seated": SEATED_REFINEMENT + (SEATED_COMBINED_STEP,)}
# The coupled step (ShapeEstimator.couple), after the last round: the shape DOF whose change the
# held poses absorb (a shoulder width against the clavicle angles, an upper arm against the
# forearm, a neck against the head), each moved by a share of its value, every frame's pose
# held and then polished by a compass of at most COUPLED_COMPASS evaluations, the move kept
# where the frames' mean cost falls; the steps halve from COUPLED_STEP to COUPLED_MIN_STEP.
# The upper body moves every length (with the shoulders and the arms alone the larger subject
# of the tests kept its neck 7 % short; with all of them both subjects have every length within
# 4.5 %, the step about twice as long). The seated body moves no single DOF: its arms and legs
# took the README's Utrecht track from 110 and 173 mm (seeds 0, 1) to 179 and 199 mm, the
# forearm to its bound (0.42 m; the hand reference's 0.33-0.38 m), and left the synthetic
# seated subject's shank 9.5 % long (ARCHITECTURE.md, "The subject's shape").
COUPLED_DOF = {"upper": ("shoulder_width", "upper_arm_length", "forearm_length",
                         "torso_length", "neck_length", "head_height"),
               "seated": ()}
# ... and the pairs of a chain whose split it moves, the first longer by what the second gets
# shorter, so their sum (the chain's reach, which the silhouettes pin) stays: a thigh against
# its shank, which no single move does better (the feet are on the floor and the hips in the
# chair, so a longer thigh alone pushes the knee and the feet on). The synthetic seated subject:
# thigh -3.8 % and shank +9.5 % without, -0.9 % and +5.9 % with it, at a cost below the true
# shape's (ARCHITECTURE.md).
COUPLED_SPLITS = {"upper": (), "seated": (("thigh_length", "shank_length"),)}
COUPLED_STEP = 0.04
COUPLED_MIN_STEP = 0.01
COUPLED_COMPASS = 300
# A shape step holds every joint of the body as close as it can to where the last pose step
# put it, re-solved by all its DOF (ShapeEstimator.held_poses; least squares: a segment that
# grows, grows about its middle).


def shape_dof(body="upper"):
    """The shape DOF a body's estimate fits: :data:`SHAPE_DOF`, and for the seated body
    :data:`LEG_SHAPE_DOF` after them."""
    return SHAPE_DOF + (LEG_SHAPE_DOF if body == "seated" else ())


def shape_vector(shape, names=SHAPE_DOF):
    """The shape DOF ``names`` of a shape, (len(names),) metres."""
    return np.array([getattr(shape, n) for n in names], dtype=np.float64)


def shape_from_vector(vector, base, names=SHAPE_DOF):
    """``base`` with the shape DOF ``names`` of ``vector``, metres; its waist girth keeps
    ``base``'s ratio to the chest girth, its shoulder and hip drops ``base``'s values."""
    values = dict(zip(names, (float(v) for v in vector)))
    values["waist_girth"] = values["chest_girth"] * base.waist_girth / base.chest_girth
    return replace(base, **values)


def coupled_candidates(x, step, bounds, moved, splits):
    """The coupled step's candidates around the shape vector ``x`` (:meth:`ShapeEstimator.couple`):
    for each index of ``moved`` that DOF times ``1 +- step``, then for each pair ``(a, b)`` of
    ``splits`` ``a`` longer by ``+-step * x[a]`` and ``b`` shorter by as much; all within
    ``bounds`` (2, d), a candidate the bounds leave at ``x`` skipped."""
    for k, sign in itertools.product(list(moved) + list(splits), (1.0, -1.0)):
        y = x.copy()
        if isinstance(k, tuple):  # the split: a longer by what b gets shorter
            a, b = k
            change = np.clip(sign * step * x[a], bounds[0, a] - x[a], bounds[1, a] - x[a])
            change = np.clip(change, x[b] - bounds[1, b], x[b] - bounds[0, b])
            y[a], y[b] = x[a] + change, x[b] - change
        else:
            y[k] = np.clip(x[k] * (1.0 + sign * step), *bounds[:, k])
        if not np.array_equal(y, x):
            yield y


def shape_bounds(names=SHAPE_DOF):
    """(2, len(names)) search box of the shape DOF ``names``, metres."""
    return np.array([SHAPE_BOUNDS[n] for n in names], dtype=np.float64).T


@dataclass
class ShapeFit:
    """Outcome of :meth:`ShapeEstimator.run`: the shape, the poses (F, D) fitted with it (eq. 8,
    radians and metres), their mean whole-body cost, one record per round, evaluations and
    seconds."""

    shape: SubjectShape
    poses: np.ndarray
    cost: float
    rounds: list = field(default_factory=list)
    evaluations: int = 0
    seconds: float = 0.0
    frames: list = None  # the frame indices of the poses, where a sequence gave them

    def summary(self):
        """JSON-ready record of the fit: the shape (metres), the frames and their poses (eq. 8
        vectors), the mean cost, evaluations, seconds and every round."""
        return {"units": "m", "shape": self.shape.to_dict(), "cost": self.cost,
                "frames": self.frames, "pose_vectors": [[float(v) for v in p]
                                                        for p in self.poses],
                "evaluations": int(self.evaluations), "seconds": float(self.seconds),
                "rounds": self.rounds}


class ShapeEstimator:
    """Fits a subject's shape jointly with the poses of several frames (module docstring).

    Parameters
    ----------
    model : glpose.body.BodyModel
        Its skin is drawn for every candidate shape (:meth:`~glpose.body.BodyModel.reshaped`).
    rig : glpose.calibration.Rig
        Pinhole cameras (masks already undistorted).
    frames : list of list of (h, w) bool
        Per frame, one observed mask per camera in rig order.
    scale, level : the evaluators' resolution and subdivision level.
    ctx : moderngl.Context, optional
    fitness : str
        Name in :data:`glpose.fitness.FITNESSES` (default ``xor``).
    seed : int
    progress : callable, optional
        ``progress(stage_name, iteration, gbest, w, evaluations)``, as for
        :class:`glpose.fitting.Fitter`. Where it has a ``task`` method
        (:class:`glpose.progress.StageProgress`), :meth:`run` also counts its
        :meth:`steps` on a bar with an ETA.
    particles : int
    ignore : list of (h, w) bool, optional
        Pixels no count judges, per camera (:meth:`glpose.evaluator.Evaluator.set_ignored`).
    keypoints : list of (glpose.keypoints.Keypoints or None), optional
        Per frame its 2-D detections: the pose fits and the shape step's costs then add the
        keypoint term (:class:`glpose.fitting.Fitter`'s ``keypoints``).
    """

    def __init__(self, model, rig, frames, scale=0.5, level=None, ctx=None, fitness="xor",
                 seed=0, progress=None, particles=10, ignore=None, keypoints=None):
        if not frames:
            raise ValueError("shape estimation needs at least one frame")
        self.model, self.rig, self.frames = model, rig, [list(f) for f in frames]
        self.keypoints = list(keypoints) if keypoints is not None else [None] * len(frames)
        if len(self.keypoints) != len(self.frames):
            raise ValueError(f"{len(self.keypoints)} frames of keypoints for "
                             f"{len(self.frames)} frames of masks")
        self.names = shape_dof(model.body)  # the shape DOF this body's estimate fits
        self.fitness_name, self.fitness = fitness, get_fitness(fitness)
        self.seed, self.progress, self.particles = int(seed), progress, int(particles)
        kwargs = {"scale": scale, "ctx": ctx}
        if level is not None:
            kwargs["level"] = level
        self.evaluators = []
        try:
            for masks in self.frames:  # one context for all: the first evaluator's
                ev = Evaluator(model, rig, **kwargs)
                kwargs["ctx"] = ev.ctx
                self.evaluators.append(ev)
                ev.set_ignored(ignore)
                ev.set_observed(masks)
        except BaseException:
            self.release()
            raise
        self.hulls = [SilhouetteTest(rig, masks) for masks in self.frames]
        self.evaluations = 0
        self._steps = open_task(None, 0)  # the bar of :meth:`run`'s steps (none outside it)

    def release(self):
        for ev in reversed(self.evaluators):  # the first may own the context
            ev.release()
        self.evaluators = []

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.release()

    # --- the two steps ---------------------------------------------------------------
    def _fitter(self, f, view, seed):
        bounds = search_bounds(self.rig, self.frames[f], view, self.keypoints[f])
        return Fitter(self.evaluators[f], view, bounds, fitness=self.fitness_name,
                      n_particles=self.particles, seed=seed, progress=self._progress(f),
                      hull=self.hulls[f], keypoints=self.keypoints[f])

    def _progress(self, f):
        if self.progress is None:
            return None
        return lambda stage, *rest: self.progress(f"frame {f + 1} {stage}", *rest)

    def fit_poses(self, shape, previous=None, fresh=True, round_index=0):
        """Step 1: every frame's pose with ``shape``. With ``previous`` (F, D) each frame is
        also refined from its previous pose (:data:`POSE_REFINE`); where ``fresh`` (a bool or
        one per frame) it is fitted from scratch with ``combined``; the lower whole-body cost
        wins.

        Returns
        -------
        poses : (F, D: 20, the seated body 28), costs : (F,)
        """
        view = self.model.reshaped(shape)
        fresh = np.broadcast_to(np.asarray(fresh, bool), (len(self.frames),))
        poses, costs = [], []
        for f in range(len(self.frames)):
            fitter = self._fitter(f, view, seed=[self.seed, round_index, f])
            candidates = []
            if fresh[f] or previous is None:
                candidates.append(fitter.fit("combined"))
            if previous is not None:
                candidates.append(fitter.run_stages(POSE_REFINE[self.model.body],
                                                    previous[f]))
            best = min(candidates, key=lambda c: c.cost)
            self.evaluations += fitter.evaluations
            self._steps.update()
            poses.append(best.pose)
            costs.append(best.cost)
        return np.array(poses), np.array(costs)

    def held_poses(self, view, poses, targets):
        """The poses (F, D) re-solved for the shape of ``view`` so that every joint of the
        body comes as close as it can to ``targets`` (F, J, 3), metres, by all the body's DOF
        (:func:`glpose.fitting.hold_joints`)."""
        skeleton = self.model.skeleton
        joints, dofs = np.arange(skeleton.n_joints), np.arange(skeleton.n_dof)
        bounds = dof_bounds(np.full(3, -np.inf), np.full(3, np.inf), skeleton)
        return np.array([hold_joints(view, pose[None], joints, target, dofs, bounds)[0]
                         for pose, target in zip(poses, targets)])

    def frame_costs(self, shapes, poses, targets=None, frames=None):
        """Whole-body costs (S, F) of each shape (S, len(:attr:`names`)) with the frames'
        poses (F, D); with ``targets`` (F, J, 3) each pose is first re-solved to hold every
        joint there (:meth:`held_poses`). ``frames`` (bool (F,) or indices) picks the frames the
        poses belong to (default all)."""
        shapes = np.atleast_2d(shapes)
        index = np.arange(len(self.frames))[slice(None) if frames is None else frames]
        out = np.empty((len(shapes), len(index)))
        views = [self.model.reshaped(shape_from_vector(x, self.model.shape, self.names))
                 for x in shapes]
        held = [poses if targets is None else self.held_poses(v, poses, targets) for v in views]
        for k, f in enumerate(index):
            ev = self.evaluators[f]
            T = np.concatenate([v.joint_transforms(h[k][None]) for v, h in zip(views, held)])
            model_px, overlap_px = ev.evaluate_transforms(T)
            out[:, k] = self.fitness(model_px, overlap_px, ev.observed_pixels)
            if self.keypoints[f] is not None:
                joints = np.stack([model_keypoint_joints(v, h[k]) for v, h in zip(views, held)])
                shown = np.isfinite(joints[..., 0])
                kp = self.keypoints[f]
                out[:, k] += kp.weight * kp.cost(np.nan_to_num(joints), shown)
        self.evaluations += out.size
        return out

    def fit_shape(self, shape, poses, round_index=0, frames=None):
        """Step 2: the shape (:attr:`names`) given the poses (F, D): one PSO with the
        inertia schedule of eq. 10 (N = :data:`SHAPE_CHANGES`, w from 0.5), started around
        ``shape``; the cost is the mean of the frames' whole-body costs, each pose re-solved
        for the candidate shape to hold every joint where ``poses`` put them
        (:meth:`held_poses`). ``frames`` (bool (F,) or indices) picks the frames ``poses``
        belong to (default all). Returns the shape, the held poses and the cost."""
        bounds = shape_bounds(self.names)
        rng = np.random.default_rng([self.seed, round_index, 7919])
        view = self.model.reshaped(shape)
        targets = view.joint_positions(poses)
        x0 = np.clip(shape_vector(shape, self.names), *bounds)
        def mean_cost(X):
            return self.frame_costs(X, poses, targets, frames).mean(axis=1)

        # the overall size first (the first poses were fitted without it), then the proportions
        size = PSO(np.array([SCALE_BOUNDS]).T, self.particles,
                   ExponentialInertia(SHAPE_CHANGES, w_start=0.5), rng,
                   np.r_[1.0, rng.uniform(*SCALE_BOUNDS, self.particles - 1)][:, None])
        self._minimise(size, lambda F: mean_cost(np.clip(x0 * F, *bounds)),
                       f"size round {round_index}")
        self._steps.update()
        x0 = np.clip(x0 * size.gbest_pos[0], *bounds)
        spread = SHAPE_SIGMA * (bounds[1] - bounds[0])
        n = SHAPE_PARTICLES
        init = np.vstack([x0, x0 + rng.normal(0.0, 1.0, (n - 1, len(x0))) * spread])
        swarm = PSO(bounds, n, ExponentialInertia(SHAPE_CHANGES, w_start=0.5), rng, init)
        self._minimise(swarm, mean_cost, f"shape round {round_index}")
        self._steps.update()
        best = shape_from_vector(swarm.gbest_pos, self.model.shape, self.names)
        held = self.held_poses(self.model.reshaped(best), poses, targets)
        return best, held, float(swarm.gbest_cost)

    def couple(self, shape, poses, frames=None):
        """The coupled step (beyond the paper): a compass over the body's :data:`COUPLED_DOF`
        and :data:`COUPLED_SPLITS` of ``shape`` in which every candidate's poses are fitted
        again, not only held.

        Where the body names neither, the shape, the poses and their costs as they are.

        The shape step scores a candidate with the poses (F, D) held where the last pose
        step put the joints (:meth:`held_poses`), and those joints were placed with the old
        shape: a shoulder width, an upper arm or a thigh that should grow is held back by
        the clavicles, the elbows and the knees of poses fitted without it, and the
        alternation stops short of the truth (a subject of the tests, shoulders x1.1, upper
        arms x1.12, forearms x0.9: after four rounds and after eight alike, the shoulders
        7 % narrow and the forearms 4 % long, at a mean cost 2 % above the truth's with
        poses fitted to it). Here each candidate, a DOF the body's :data:`COUPLED_DOF`
        names moved by ``+-step`` of its value, or a pair of :data:`COUPLED_SPLITS` moved
        apart by ``+-step`` of the first's value with their sum kept (within
        :data:`SHAPE_BOUNDS` either way), has each
        frame's pose held and then polished by a compass of at most
        :data:`COUPLED_COMPASS` evaluations (:meth:`glpose.fitting.Fitter.run_stages`);
        the best candidate that lowers the mean cost is kept, with its poses, and where
        none does the step halves, from :data:`COUPLED_STEP` to :data:`COUPLED_MIN_STEP`.
        The shape's own poses are
        polished by the same compass first, so that a candidate is not preferred for its
        compass alone. ``frames`` (bool (F,) or indices) picks the frames ``poses`` belong
        to. Returns the shape, the poses and their costs (F,)."""
        index = np.arange(len(self.frames))[slice(None) if frames is None else frames]
        bounds = shape_bounds(self.names)
        moved = [self.names.index(n) for n in COUPLED_DOF[self.model.body]]
        splits = [(self.names.index(a), self.names.index(b))
                  for a, b in COUPLED_SPLITS[self.model.body]]
        if not moved and not splits:
            return shape, poses, self.frame_costs(shape_vector(shape, self.names), poses,
                                                  frames=frames)[0]

        def view(x):
            return self.model.reshaped(shape_from_vector(x, self.model.shape, self.names))

        def polished(x, poses, targets):  # poses held at targets for shape x, then polished
            drawn = view(x)
            held = self.held_poses(drawn, poses, targets)
            out = []
            for k, f in enumerate(index):
                fitter = self._fitter(f, drawn, seed=[self.seed, f])
                out.append(fitter.run_stages((replace(fitter.compass,
                                                      budget=COUPLED_COMPASS),), held[k]))
                self.evaluations += fitter.evaluations
            return np.array([r.pose for r in out]), np.array([r.cost for r in out])

        x = shape_vector(shape, self.names)
        poses, costs = polished(x, poses, self.model.reshaped(shape).joint_positions(poses))
        targets = view(x).joint_positions(poses)  # where the kept poses put the joints
        step = COUPLED_STEP
        while step >= COUPLED_MIN_STEP:
            best = None
            for y in coupled_candidates(x, step, bounds, moved, splits):
                p, c = polished(y, poses, targets)
                if c.mean() < costs.mean() and (best is None or c.mean() < best[2].mean()):
                    best = (y, p, c)
            if self.progress is not None:
                self.progress("coupled shape", 0, float(costs.mean()), step, self.evaluations)
            if best is None:
                step /= 2.0
            else:
                x, poses, costs = best
                targets = view(x).joint_positions(poses)
        return shape_from_vector(x, self.model.shape, self.names), poses, costs

    def _minimise(self, swarm, cost, name):
        """Run ``swarm`` (:class:`glpose.pso.PSO`) on ``cost(X (P, d)) -> (P,)`` to its end,
        reporting each iteration to the progress callback as stage ``name``."""
        while not swarm.done:
            swarm.tell(cost(swarm.ask()))
            if self.progress is not None:
                self.progress(name, swarm.iterations, swarm.gbest_cost, swarm.schedule.w,
                              self.evaluations)

    # --- the alternation -------------------------------------------------------------
    def steps(self, rounds=ROUNDS):
        """The steps :meth:`run` counts on the progress bar: one per frame's pose fit in each
        of the ``rounds + 1`` pose steps, the two PSOs of each shape step (the overall
        size, then the proportions) and, where the body has one, the coupled step
        (:meth:`couple`)."""
        return len(self.frames) * (rounds + 1) + 2 * rounds + self._couples

    @property
    def _couples(self):
        """Whether :meth:`run` ends with :meth:`couple`: the body names DOF in
        :data:`COUPLED_DOF`."""
        return bool(COUPLED_DOF[self.model.body] or COUPLED_SPLITS[self.model.body])

    def run(self, start=None, rounds=ROUNDS):
        """Alternate the two steps ``rounds`` times from ``start`` (default the model's shape;
        its waist-to-chest ratio is the model's), then fit the poses once more with the final
        shape. Returns a :class:`ShapeFit`."""
        self._steps = open_task(self.progress, self.steps(rounds), "step", "shape")
        try:
            return self._run(start, rounds)
        finally:
            self._steps = open_task(None, 0)

    def _run(self, start, rounds):
        t0, evals0 = time.perf_counter(), self.evaluations
        shape = shape_from_vector(shape_vector(start or self.model.shape, self.names),
                                  self.model.shape, self.names)
        poses, costs = self.fit_poses(shape, round_index=0)
        records = [_record(0, "poses", costs, shape)]
        for r in range(1, rounds + 1):
            used = outlier_free(costs)
            shape, held, cost = self.fit_shape(shape, poses[used], round_index=r, frames=used)
            poses[used] = held
            records.append(_record(r, "shape", cost, shape, used))
            fresh = ~used | (r in FRESH_ROUNDS)  # a failed frame is fitted from scratch again
            poses, costs = self.fit_poses(shape, previous=poses, fresh=fresh, round_index=r)
            records.append(_record(r, "poses", costs, shape))
        if self._couples:
            used = outlier_free(costs)
            shape, poses[used], costs[used] = self.couple(shape, poses[used], frames=used)
            records.append(_record(rounds, "coupled", costs, shape, used))
            self._steps.update()
        return ShapeFit(shape, poses, float(costs[outlier_free(costs)].mean()), records,
                        self.evaluations - evals0, time.perf_counter() - t0)


def outlier_free(costs, ratio=OUTLIER_RATIO):
    """Frames (bool (F,)) whose cost is at most ``ratio`` times the median: the others are
    taken for failed pose fits (a facing turned round, an arm in a local minimum) and sit out
    the shape step, which they would pull towards whatever explains the wrong pose."""
    costs = np.asarray(costs, dtype=np.float64)
    return costs <= ratio * np.median(costs)


def _record(round_index, step, costs, shape, used=None):
    costs = np.atleast_1d(np.asarray(costs, dtype=np.float64))
    out = {"round": round_index, "step": step, "cost": float(costs.mean()),
           "shape": shape.to_dict()}
    if step == "poses":
        out["frame_costs"] = [float(c) for c in costs]
    if used is not None:
        out["frames_used"] = [int(i) for i in np.flatnonzero(used)]
    return out
