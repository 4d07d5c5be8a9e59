"""Fitting schedules: full, hierarchical (paper §VI-D, Table II) and combined (§VI-E).

A schedule is data: a tuple of :class:`Stage`, each naming the DOF it optimises, the body
parts it makes visible and its inertia sampling ``N`` (eq. 10). The same loop runs every
schedule (:meth:`Fitter.run_stages`). Stages with the same ``group`` depend only on earlier
groups — the head, left-arm and right-arm sub-chains are independent given the torso — and
are run in lockstep with all their particles in one GPU batch (beyond the paper, its §VII);
``batched=False`` runs them one after another as the paper does.

Visibility: a stage sees the parts fitted by earlier groups plus its own; parts not yet fitted
are hidden (§VI-D). In sequential mode a stage also sees the siblings fitted before it.
"""

import time
from dataclasses import dataclass, field

import numpy as np

from .body import PART_NAMES
from .fitness import get_fitness
from .pso import PSO, ExponentialInertia, run_swarms_batched
from .skeleton import DOF_INDEX, DOF_NAMES, N_DOF


@dataclass(frozen=True)
class Stage:
    """One optimisation stage.

    Attributes
    ----------
    name : str
    dofs : tuple of str
        DOF names optimised (the rest stay at their current values).
    parts : tuple of str
        Body parts this stage makes visible (added to those already fitted).
    n_changes : int
        ``N`` of the exponential inertia schedule (eq. 10): more for harder stages.
    group : str
        Stages sharing a group are independent and may run in one batch.
    w_start : float or None
        Starting inertia (the combined step uses 0.5); None = ``A``.
    init_sigma : float or None
        If set, the swarm starts around the current pose: Gaussian with this standard deviation
        as a fraction of each DOF's range (clipped), the current pose itself is particle 0.
    restarts : int
        Independent swarms run together in the same batch; the best one is kept.
    """

    name: str
    dofs: tuple
    parts: tuple
    n_changes: int
    group: str
    w_start: float = None
    init_sigma: float = None
    restarts: int = 1


# N per stage: the paper samples the 4-DOF upper-arm stages more densely (§VI-D); we use
# N = 20 for 2-3 DOF stages and N = 35 for the 4-DOF ones, and run two independent swarms for
# each 4-DOF stage in the same batch, keeping the better (beyond the paper: on the accuracy
# benchmark this removed most upper-arm local minima for ~1,100 more evaluations per pose).
HIERARCHICAL = (
    Stage("root location", ("root_x", "root_y", "root_z"), ("torso",), 20, "torso-location"),
    Stage("root orientation", ("alpha0", "beta0", "gamma0"), ("torso",), 20, "torso-orientation"),
    Stage("neck and head", ("alpha1", "gamma1"), ("head",), 20, "upper"),
    Stage("left upper arm", ("alpha2", "gamma2", "alpha3", "gamma3"), ("left_upper_arm",), 35,
          "upper", restarts=2),
    Stage("right upper arm", ("alpha5", "gamma5", "alpha6", "gamma6"), ("right_upper_arm",), 35,
          "upper", restarts=2),
    Stage("left lower arm", ("beta3", "alpha4"), ("left_lower_arm",), 20, "lower"),
    Stage("right lower arm", ("beta6", "alpha7"), ("right_lower_arm",), 20, "lower"),
)
FULL = (Stage("full", DOF_NAMES, PART_NAMES, 60, "full"),)
COMBINED_STEP = Stage("combined", DOF_NAMES, PART_NAMES, 40, "combined", w_start=0.5,
                      init_sigma=0.03)
SCHEDULES = {
    "hierarchical": HIERARCHICAL,
    "full": FULL,
    "combined": HIERARCHICAL + (COMBINED_STEP,),
}


def get_schedule(name):
    """Stages of a named schedule; unknown names list the valid ones."""
    try:
        return SCHEDULES[name]
    except KeyError:
        raise ValueError(f"unknown method {name!r}; valid: {', '.join(SCHEDULES)}") from None


@dataclass
class FitResult:
    """Outcome of a fit: the pose vector (radians, metres), its cost, per-stage PSO runs and
    the final pose's pixel counts ``(model (C,), overlap (C,))`` with every part visible."""

    pose: np.ndarray
    cost: float
    stages: list = field(default_factory=list)
    evaluations: int = 0
    seconds: float = 0.0
    counts: tuple = None


class Fitter:
    """Runs fitting schedules against an evaluator.

    Parameters
    ----------
    evaluator : glpose.evaluator.Evaluator
        With observed silhouettes set; provides ``evaluate_transforms(T) -> (model, overlap)``
        and ``observed_pixels``.
    model : glpose.body.BodyModel
    bounds : (2, 20) float
        Search box (radians, metres), e.g. :func:`glpose.skeleton.dof_bounds`.
    fitness : str
        Name in :data:`glpose.fitness.FITNESSES`.
    n_particles : int
    seed : int
    progress : callable, optional
        ``progress(stage_name, iteration, gbest, w, evaluations)`` after every iteration.
    """

    def __init__(self, evaluator, model, bounds, fitness="xor", n_particles=10, seed=0,
                 progress=None):
        self.evaluator, self.model = evaluator, model
        self.bounds = np.asarray(bounds, dtype=np.float64)
        self.fitness_name = fitness
        self.fitness = get_fitness(fitness)
        self.n_particles = n_particles
        self.rng = np.random.default_rng(seed)
        self.progress = progress
        self.evaluations = 0

    # --- objective -------------------------------------------------------------------
    def costs(self, poses, visible):
        """Costs (P,) of full poses (P, 20) with the given visible parts."""
        return self.costs_batch([(poses, visible)])[0]

    def costs_batch(self, items, counts=False):
        """Costs of several (poses (P_i, 20), visible) groups in one evaluator call; with
        ``counts`` also the pixel counts ``(model (P, C), overlap (P, C))`` of all of them."""
        T = np.concatenate([self.model.joint_transforms(p, v) for p, v in items])
        model_px, overlap_px = self.evaluator.evaluate_transforms(T)
        cost = self.fitness(model_px, overlap_px, self.evaluator.observed_pixels)
        self.evaluations += len(cost)
        if counts:
            return cost, (model_px, overlap_px)
        out, start = [], 0
        for poses, _ in items:
            out.append(cost[start : start + len(poses)])
            start += len(poses)
        return out

    # --- schedules -------------------------------------------------------------------
    def _swarm(self, stage, pose):
        idx = np.array([DOF_INDEX[n] for n in stage.dofs])
        bounds = self.bounds[:, idx]
        init = None
        if stage.init_sigma is not None:
            sigma = stage.init_sigma * (bounds[1] - bounds[0])
            centre = pose[idx]
            init = centre + sigma * self.rng.standard_normal((self.n_particles, len(idx)))
            init[0] = centre
        schedule = ExponentialInertia(stage.n_changes, w_start=stage.w_start)
        return idx, PSO(bounds, self.n_particles, schedule, self.rng.integers(2**63), init)

    def _evaluate_swarms(self, items, pose, swarms, visible, names):
        """Costs of the active swarms' positions ``items`` [(i, X_i)], in one batch."""
        evaluated = []
        for i, X in items:
            poses = np.repeat(pose[None], len(X), axis=0)
            poses[:, swarms[i][0]] = X
            evaluated.append((poses, visible[i]))
        costs = self.costs_batch(evaluated)
        if self.progress:  # one line per batch: the best of its active swarms
            live = [swarms[i][1] for i, _ in items]
            best = min(min(sw.gbest_cost, float(c.min())) for sw, c in zip(live, costs))
            label = sorted({names[i] for i, _ in items}, key=names.index)
            self.progress(" + ".join(label) if len(label) < 3 else f"{len(label)} sub-chains",
                          max(sw.iterations for sw in live), best,
                          max(sw.schedule.w for sw in live), self.evaluations)
        return costs

    def run_stages(self, stages, start_pose, batched=True):
        """Run ``stages`` from ``start_pose`` (20,); returns a :class:`FitResult`."""
        t0, evals0 = time.perf_counter(), self.evaluations
        pose = np.array(start_pose, dtype=np.float64).copy()
        fitted = set()
        results = []
        groups = []
        for stage in stages:
            if groups and groups[-1][0].group == stage.group and batched:
                groups[-1].append(stage)
            else:
                groups.append([stage])
        for group in groups:
            before = set(fitted)
            # batched: the whole group in one lockstep batch; sequential: stage by stage
            for unit in ([group] if batched else [[s] for s in group]):
                members = [k for k, st in enumerate(unit) for _ in range(st.restarts)]
                swarms = [self._swarm(unit[k], pose) for k in members]
                visible = [tuple(sorted((before if batched else fitted) | set(unit[k].parts)))
                           for k in members]
                out = run_swarms_batched(
                    lambda items, sw=swarms, vis=visible, names=[unit[k].name for k in members]:
                    self._evaluate_swarms(items, pose, sw, vis, names), [sw for _, sw in swarms])
                for k, st in enumerate(unit):  # keep the best restart of every stage
                    best = min((j for j, m in enumerate(members) if m == k),
                               key=lambda j: out[j].best_cost)
                    pose[swarms[best][0]] = out[best].best_position
                    out[best].stage = st.name
                    results.append(out[best])
                if not batched:
                    fitted |= {p for st in unit for p in st.parts}
            fitted |= {p for st in group for p in st.parts}
        cost, (m, o) = self.costs_batch([(pose[None], PART_NAMES)], counts=True)
        return FitResult(pose, float(cost[0]), results, self.evaluations - evals0,
                         time.perf_counter() - t0, (m[0], o[0]))

    def fit(self, method="combined", start_pose=None, batched=True):
        """Fit with a named schedule (:data:`SCHEDULES`). ``start_pose`` (20,) gives the values
        of DOF not yet optimised (default: the centre of the bounds for the root, zero angles
        clipped to the bounds)."""
        stages = get_schedule(method)
        if start_pose is None:
            start_pose = default_start(self.bounds)
        return self.run_stages(stages, start_pose, batched=batched)


def default_start(bounds):
    """Start pose (20,): root at the centre of its box, every angle 0 clipped to its bounds."""
    start = np.zeros(N_DOF)
    start[:3] = 0.5 * (bounds[0, :3] + bounds[1, :3])
    return np.clip(start, bounds[0], bounds[1])
