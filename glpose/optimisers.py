"""Stage optimisers: what :class:`glpose.fitting.Fitter` runs in each stage of a schedule.

An optimiser is a callable ``optimiser(stage, bounds, n_particles, seed, init)`` that returns
an ask/tell object for one stage:

* ``ask() -> X (P, d)`` positions to evaluate, ``tell(costs (P,))``, ``done``;
* ``result(stage="") -> glpose.pso.PSOResult`` (best position and cost, iterations,
  evaluations, traces for the convergence plot);
* ``gbest_cost``, ``iterations`` and ``schedule.w`` for the progress line.

``bounds`` (2, d) is the stage's search box (radians, metres), ``init`` (P, d) optional start
positions (particle 0 the current pose for local stages, or the hull screen's candidates),
``seed`` an integer. :class:`PSOOptimiser` (the default) is the paper's PSO;
:class:`CMAOptimiser` drives the same stages with CMA-ES (package ``cma``, extra ``bench``)
as a baseline, at a given evaluation budget per stage.
"""

import numpy as np

from .pso import PSO, ExponentialInertia, PSOResult


class PSOOptimiser:
    """Inertia-weight PSO with the exponential schedule of eq. 10, ``N`` and the starting
    inertia from the stage (``Stage.n_changes``, ``Stage.w_start``)."""

    name = "pso"

    def __call__(self, stage, bounds, n_particles, seed, init=None):
        schedule = ExponentialInertia(stage.n_changes, w_start=stage.w_start)
        return PSO(bounds, n_particles, schedule, seed, init)


class _Sigma:
    """Stands in for an inertia schedule on the progress line: CMA-ES's step size."""

    def __init__(self, es):
        self.es = es

    @property
    def w(self):
        return float(self.es.sigma)


class CMAStage:
    """One stage of CMA-ES as an ask/tell object (module docstring), in the unit box."""

    def __init__(self, bounds, x0, sigma, budget, seed, popsize):
        import cma

        self.lo, self.hi = np.asarray(bounds, dtype=np.float64)
        span = np.maximum(self.hi - self.lo, 1e-12)
        self.span = span
        x0 = (np.clip(x0, self.lo, self.hi) - self.lo) / span
        options = {"bounds": [0, 1], "seed": int(seed) % (2**31 - 1) + 1, "verbose": -9,
                   "maxfevals": int(budget)}
        if popsize:
            options["popsize"] = int(popsize)
        self.es = cma.CMAEvolutionStrategy(x0, sigma, options)
        self.schedule = _Sigma(self.es)
        self.gbest_cost, self.gbest_pos = np.inf, self.lo + x0 * span
        self.iterations = self.evaluations = 0
        self.gbest_trace, self.w_trace = [], []
        self._asked = None

    @property
    def done(self):
        return bool(self.es.stop())

    def ask(self):
        self._asked = np.array(self.es.ask())
        return self.lo + self._asked * self.span

    def tell(self, costs):
        costs = np.asarray(costs, dtype=np.float64).reshape(-1)
        costs = np.where(np.isfinite(costs), costs, 1e300)
        self.es.tell(list(self._asked), list(costs))
        self.evaluations += len(costs)
        i = int(np.argmin(costs))
        if costs[i] < self.gbest_cost:
            self.gbest_cost = float(costs[i])
            self.gbest_pos = self.lo + self._asked[i] * self.span
        self.iterations += 1
        self.gbest_trace.append(self.gbest_cost)
        self.w_trace.append(self.schedule.w)

    def result(self, stage=""):
        return PSOResult(best_position=self.gbest_pos.copy(), best_cost=self.gbest_cost,
                         iterations=self.iterations, evaluations=self.evaluations,
                         gbest_trace=np.array(self.gbest_trace),
                         w_trace=np.array(self.w_trace), stage=stage)


class CMAOptimiser:
    """CMA-ES for every stage, started at the stage's first start position (the current pose,
    or the hull screen's best candidate) with step size ``sigma_global`` of the range for
    global stages and ``sigma_local`` for local ones (``Stage.init_sigma`` set).

    Parameters
    ----------
    budgets : dict of str to int, optional
        Evaluations per stage name (e.g. what PSO spent there, for a comparison at equal
        cost); stages not named get ``default_budget``.
    default_budget : int
    popsize : int, optional
        CMA-ES population (default: its own, 4 + 3 ln d).
    """

    name = "cma"

    def __init__(self, budgets=None, default_budget=400, sigma_global=0.3, sigma_local=0.05,
                 popsize=None):
        try:
            import cma  # noqa: F401
        except ImportError:
            raise ImportError("the CMA-ES optimiser needs the package cma: "
                              'pip install ".[bench]"') from None
        self.budgets = dict(budgets or {})
        self.default_budget = int(default_budget)
        self.sigma_global, self.sigma_local = sigma_global, sigma_local
        self.popsize = popsize

    def __call__(self, stage, bounds, n_particles, seed, init=None):
        bounds = np.asarray(bounds, dtype=np.float64)
        x0 = (np.asarray(init, dtype=np.float64)[0] if init is not None
              else 0.5 * (bounds[0] + bounds[1]))
        sigma = self.sigma_local if stage.init_sigma is not None else self.sigma_global
        budget = self.budgets.get(stage.name, self.default_budget)
        return CMAStage(bounds, x0, sigma, budget, seed, self.popsize)
