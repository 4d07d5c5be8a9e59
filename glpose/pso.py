"""Particle swarm optimisation with inertia weight (paper §III-A eq. 1, §V-B, §V-D eq. 10).

Minimises a vectorised objective ``f(X: (P, d)) -> (P,)``. Velocity and position update
(Shi & Eberhart 1998)::

    V <- w V + phi1 (P_i - X_i) + phi2 (P_g - X_i),   phi = c * rand()   (per particle, per DOF)
    X <- X + V

with ``c1 = c2 = 2`` (the paper's choice). Boundary rule: a coordinate that leaves the search
box is clamped onto the bound and its velocity component set to zero. Velocities are limited to
``velocity_limit`` times each dimension's range.

The swarm is a small state object with an ask/tell interface (:class:`PSO`) so several swarms
can be evaluated in one batch (the independent sub-chains of the hierarchical schedule);
:func:`minimize` is the plain loop.
"""

from dataclasses import dataclass, field

import numpy as np

C1 = C2 = 2.0  # cognitive and social constants (paper §V-B, after Shi & Eberhart)
SWARM_SIZE = 10  # particles (paper §VI)
# max |v| per iteration, as a fraction of each dimension's range (tuned on test functions)
VELOCITY_LIMIT = 0.2
MAX_ITERATIONS = 2000  # safety cap; reported when reached


# --- inertia schedules ------------------------------------------------------------------
class ConstantInertia:
    """``w`` fixed; the run ends at ``iterations``."""

    def __init__(self, w=0.7, iterations=100):
        self.w, self.iterations, self.t = float(w), int(iterations), 0

    def step(self, improved):
        self.t += 1

    @property
    def done(self):
        return self.t >= self.iterations


class LinearInertia:
    """``w`` falls linearly from ``w_start`` to ``w_end`` over ``iterations`` (Shi & Eberhart)."""

    def __init__(self, w_start=0.9, w_end=0.4, iterations=100):
        self.w_start, self.w_end, self.iterations, self.t = w_start, w_end, int(iterations), 0

    @property
    def w(self):
        frac = min(self.t / max(self.iterations - 1, 1), 1.0)
        return self.w_start + (self.w_end - self.w_start) * frac

    def step(self, improved):
        self.t += 1

    @property
    def done(self):
        return self.t >= self.iterations


class ExponentialInertia:
    """The paper's schedule (eq. 10): ``w(x) = A / e^x``, ``x in [0, ln(10 A)]``.

    ``x`` starts at ``ln(A / w_start)`` (``x = 0``, ``w = A`` by default) and advances by
    ``dx = ln(10 A) / N`` only after an iteration that did not improve the global best; the
    swarm keeps ``w`` as long as every iteration improves it. The run ends as soon as
    ``w < 0.1``: after ``N + 1`` non-improving iterations from ``x = 0``.

    Parameters
    ----------
    n_changes : int
        ``N``, the number of inertia changes sampling ``[0, ln(10 A)]``.
    A : float
        Amplitude (paper: 2).
    w_start : float, optional
        Starting inertia (the combined step uses 0.5); default ``A``.
    """

    W_STOP = 0.1

    def __init__(self, n_changes=20, A=2.0, w_start=None):
        if n_changes < 1:
            raise ValueError(f"n_changes must be >= 1, got {n_changes}")
        self.A, self.n_changes = float(A), int(n_changes)
        self.dx = np.log(10.0 * self.A) / self.n_changes
        w_start = self.A if w_start is None else float(w_start)
        if not 0 < w_start <= self.A:
            raise ValueError(f"w_start must be in (0, A={self.A}], got {w_start}")
        self.x0 = np.log(self.A / w_start)
        self.k = 0  # inertia changes so far

    @property
    def x(self):
        return self.x0 + self.k * self.dx

    @property
    def w(self):
        return self.A * np.exp(-self.x)

    def step(self, improved):
        if not improved:
            self.k += 1

    @property
    def done(self):
        return self.x > np.log(10.0 * self.A) + 1e-9  # w < 0.1 (rounding-safe)


SCHEDULES = {"exponential": ExponentialInertia, "linear": LinearInertia,
             "constant": ConstantInertia}


def make_schedule(name, **kwargs):
    """An inertia schedule by name; unknown names list the valid ones."""
    if name not in SCHEDULES:
        raise ValueError(f"unknown inertia schedule {name!r}; valid: {', '.join(SCHEDULES)}")
    return SCHEDULES[name](**kwargs)


# --- swarm --------------------------------------------------------------------------------
@dataclass
class PSOResult:
    """Outcome of one run.

    Attributes
    ----------
    best_position : (d,) float64
    best_cost : float
    iterations : int
        Velocity updates performed (the initial evaluation is iteration 0).
    evaluations : int
        Objective evaluations (particles evaluated).
    gbest_trace, w_trace : (iterations + 1,) float64
        Global best cost after each iteration, and the inertia used for the next update.
    hit_iteration_cap : bool
        True if the run stopped at ``max_iterations`` before the schedule ended.
    stage : str
        The fitting stage it ran (:mod:`glpose.fitting`).
    coarse : bool
        The stage ran at the coarse fidelity (``Stage.coarse``): its costs are the coarse
        evaluator's.
    """

    best_position: np.ndarray
    best_cost: float
    iterations: int
    evaluations: int
    gbest_trace: np.ndarray
    w_trace: np.ndarray
    hit_iteration_cap: bool = False
    stage: str = ""
    coarse: bool = False


@dataclass
class PSO:
    """One swarm as ask/tell state. ``ask()`` gives positions (P, d) to evaluate and
    ``tell(costs)`` (P,) advances the swarm; ``done`` says when to stop.

    Parameters
    ----------
    bounds : (2, d) array_like
        Lower and upper bounds of the search box.
    n_particles : int
    schedule : inertia schedule (see :data:`SCHEDULES`), default exponential with N = 20
    rng : numpy.random.Generator or int seed
    init : (P, d) array_like, optional
        Initial positions (clipped to the bounds); default uniform in the box.
    """

    bounds: np.ndarray
    n_particles: int = SWARM_SIZE
    schedule: object = None
    rng: object = None
    init: np.ndarray = None
    velocity_limit: float = VELOCITY_LIMIT
    max_iterations: int = MAX_ITERATIONS
    c1: float = C1
    c2: float = C2
    gbest_trace: list = field(default_factory=list)
    w_trace: list = field(default_factory=list)

    def __post_init__(self):
        self.bounds = np.asarray(self.bounds, dtype=np.float64)
        if self.bounds.ndim != 2 or self.bounds.shape[0] != 2:
            raise ValueError(f"bounds must have shape (2, d), got {self.bounds.shape}")
        if not (self.bounds[0] <= self.bounds[1]).all():
            raise ValueError("every lower bound must be <= its upper bound")
        self.rng = np.random.default_rng(self.rng)
        self.schedule = self.schedule or ExponentialInertia()
        lo, hi = self.bounds
        self.vmax = self.velocity_limit * (hi - lo)
        d = self.bounds.shape[1]
        if self.init is None:
            self.X = self.rng.uniform(lo, hi, size=(self.n_particles, d))
        else:
            self.X = np.clip(np.array(self.init, dtype=np.float64).reshape(-1, d), lo, hi)
            self.n_particles = len(self.X)
        self.V = self.rng.uniform(-self.vmax, self.vmax, size=self.X.shape) * 0.1
        self.pbest_pos, self.pbest_cost = self.X.copy(), np.full(self.n_particles, np.inf)
        self.gbest_pos, self.gbest_cost = self.X[0].copy(), np.inf
        self.iterations = self.evaluations = 0

    @property
    def done(self):
        return self.schedule.done or self.iterations >= self.max_iterations

    def ask(self):
        """Positions (P, d) to evaluate next."""
        return self.X.copy()

    def tell(self, costs):
        """Record the costs (P,) of the positions from :meth:`ask` and move the swarm."""
        costs = np.asarray(costs, dtype=np.float64).reshape(-1)
        if costs.shape != (self.n_particles,):
            raise ValueError(f"expected {self.n_particles} costs, got {costs.shape}")
        costs = np.where(np.isfinite(costs), costs, np.inf)
        self.evaluations += self.n_particles
        better = costs < self.pbest_cost  # personal bests
        self.pbest_pos[better], self.pbest_cost[better] = self.X[better], costs[better]
        i = int(np.argmin(self.pbest_cost))
        improved = self.pbest_cost[i] < self.gbest_cost
        if improved:
            self.gbest_pos, self.gbest_cost = self.pbest_pos[i].copy(), float(self.pbest_cost[i])
        first = not self.gbest_trace
        if not first:  # the initial evaluation does not count as an iteration (eq. 10)
            self.schedule.step(improved)
        self.gbest_trace.append(self.gbest_cost)
        self.w_trace.append(self.schedule.w)
        if not self.done:
            self._move(self.schedule.w)

    def _move(self, w):
        """Eq. 1: velocity and position update, then the boundary rule."""
        shape = self.X.shape
        phi1 = self.c1 * self.rng.random(shape)
        phi2 = self.c2 * self.rng.random(shape)
        V = w * self.V + phi1 * (self.pbest_pos - self.X) + phi2 * (self.gbest_pos - self.X)
        V = np.clip(V, -self.vmax, self.vmax)
        X = self.X + V
        lo, hi = self.bounds
        out = (X < lo) | (X > hi)
        self.X = np.clip(X, lo, hi)
        self.V = np.where(out, 0.0, V)
        self.iterations += 1

    def result(self, stage=""):
        return PSOResult(
            best_position=self.gbest_pos.copy(), best_cost=self.gbest_cost,
            iterations=self.iterations, evaluations=self.evaluations,
            gbest_trace=np.array(self.gbest_trace), w_trace=np.array(self.w_trace),
            hit_iteration_cap=self.iterations >= self.max_iterations and not self.schedule.done,
            stage=stage,
        )


def minimize(f, bounds, n_particles=SWARM_SIZE, schedule=None, rng=None, init=None, **kwargs):
    """Minimise ``f(X: (P, d)) -> (P,)`` over the box ``bounds`` (2, d); returns PSOResult."""
    swarm = PSO(bounds, n_particles, schedule, rng, init, **kwargs)
    while True:
        swarm.tell(f(swarm.ask()))
        if swarm.done:
            return swarm.result()


def run_swarms_batched(f_batch, swarms):
    """Run several swarms in lockstep, evaluating all their particles in one call per step.

    Parameters
    ----------
    f_batch : callable
        ``f_batch(list of (i, X_i)) -> list of costs``: evaluates every active swarm's
        positions together (e.g. one GPU batch for independent body sub-chains).
    swarms : list of PSO

    Returns
    -------
    list of PSOResult, in the order of ``swarms``.
    """
    active = list(range(len(swarms)))
    while active:
        costs = f_batch([(i, swarms[i].ask()) for i in active])
        for i, c in zip(active, costs):
            swarms[i].tell(c)
        active = [i for i in active if not swarms[i].done]
    return [s.result() for s in swarms]
