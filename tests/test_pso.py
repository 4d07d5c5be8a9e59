"""PSO against test functions with known optima, and the paper's inertia schedule (eq. 10)."""

import numpy as np
import pytest

from glpose.pso import (
    PSO,
    ConstantInertia,
    ExponentialInertia,
    LinearInertia,
    make_schedule,
    minimize,
    run_swarms_batched,
)

SHIFT = 1.234567  # optima off the centre of the box: a clamped bound plus a clamped velocity
# can land exactly on the centre, which would flatter a centred optimum


def sphere(X):
    return ((X - SHIFT) ** 2).sum(1)


def rosenbrock(X):  # optimum 0 at (1, ..., 1)
    return (100 * (X[:, 1:] - X[:, :-1] ** 2) ** 2 + (1 - X[:, :-1]) ** 2).sum(1)


def rastrigin(X):
    Z = X - SHIFT
    return 10 * X.shape[1] + (Z**2 - 10 * np.cos(2 * np.pi * Z)).sum(1)


def box(d, lo, hi):
    return np.array([[lo] * d, [hi] * d], dtype=float)


@pytest.mark.parametrize("seed", range(5))
def test_sphere_2d_and_10d(seed):
    r = minimize(sphere, box(2, -5, 5), schedule=ExponentialInertia(20), rng=seed)
    assert r.best_cost < 1e-9
    np.testing.assert_allclose(r.best_position, SHIFT, atol=1e-4)
    r = minimize(sphere, box(10, -5, 5), schedule=ExponentialInertia(50), rng=seed)
    assert r.best_cost < 1e-2


@pytest.mark.parametrize("seed", range(5))
def test_rosenbrock(seed):
    r = minimize(rosenbrock, box(2, -2, 2), schedule=ExponentialInertia(100), rng=seed)
    assert r.best_cost < 1e-3
    np.testing.assert_allclose(r.best_position, 1.0, atol=0.05)
    r = minimize(rosenbrock, box(5, -2, 2), n_particles=40, schedule=ExponentialInertia(100),
                 rng=seed)
    assert r.best_cost < 0.5


@pytest.mark.parametrize("seed", range(5))
def test_rastrigin(seed):
    r = minimize(rastrigin, box(2, -5.12, 5.12), schedule=ExponentialInertia(100), rng=seed)
    assert r.best_cost < 1e-6  # the global optimum, not one of its ~100 local minima
    np.testing.assert_allclose(r.best_position, SHIFT, atol=1e-3)
    # 5-D: ~10^5 local minima; a 40-particle swarm ends within two basins of the optimum
    r = minimize(rastrigin, box(5, -5.12, 5.12), n_particles=40,
                 schedule=ExponentialInertia(100), rng=seed)
    assert r.best_cost < 2.5


@pytest.mark.parametrize("n_changes,w_start", [(10, None), (37, None), (20, 0.5)])
def test_exponential_schedule_follows_eq_10_step_by_step(n_changes, w_start):
    A = 2.0
    r = minimize(sphere, box(3, -5, 5), schedule=ExponentialInertia(n_changes, A, w_start), rng=3)
    dx = np.log(10 * A) / n_changes
    x0 = 0.0 if w_start is None else np.log(A / w_start)
    improved = np.diff(r.gbest_trace) < 0
    k = np.concatenate([[0], np.cumsum(~improved)])  # x advances only on failures
    np.testing.assert_allclose(r.w_trace, A * np.exp(-(x0 + k * dx)), rtol=1e-12)
    assert r.w_trace[0] == pytest.approx(A if w_start is None else w_start)
    assert r.w_trace[-1] < 0.1 <= r.w_trace[-2] + 1e-12  # stops as soon as w < 0.1
    assert k[-1] == int(np.floor((np.log(10 * A) - x0) / dx + 1e-9)) + 1  # first k with w < 0.1
    assert r.iterations == len(r.gbest_trace) - 1
    assert r.evaluations == 10 * len(r.gbest_trace)
    assert not r.hit_iteration_cap


def test_other_schedules_and_unknown_name():
    lin = LinearInertia(0.9, 0.4, iterations=11)
    ws = []
    while not lin.done:
        ws.append(lin.w)
        lin.step(True)
    np.testing.assert_allclose(ws, np.linspace(0.9, 0.4, 11))
    r = minimize(sphere, box(2, -5, 5), schedule=ConstantInertia(0.7, 30), rng=0)
    assert r.iterations == 30 and np.all(r.w_trace == 0.7)
    with pytest.raises(ValueError, match="valid: exponential, linear, constant"):
        make_schedule("cosine")


def test_positions_stay_in_bounds_and_runs_are_reproducible():
    seen = []

    def f(X):
        seen.append(X.copy())
        return sphere(X)

    b = box(4, -1, 3)
    r1 = minimize(f, b, rng=42)
    X = np.concatenate(seen)
    assert (X >= b[0]).all() and (X <= b[1]).all()
    r2 = minimize(sphere, b, rng=42)
    np.testing.assert_array_equal(r1.best_position, r2.best_position)
    np.testing.assert_array_equal(r1.gbest_trace, r2.gbest_trace)
    assert np.all(np.diff(r1.gbest_trace) <= 0)  # the global best never gets worse


def test_initialisation_around_a_pose_is_clipped():
    b = box(2, 0, 1)
    init = np.array([[0.5, 0.5], [2.0, -1.0]])
    swarm = PSO(b, init=init, rng=0)
    np.testing.assert_array_equal(swarm.ask(), [[0.5, 0.5], [1.0, 0.0]])
    assert swarm.n_particles == 2


def test_batched_swarms_equal_sequential_runs():
    b = [box(2, -5, 5), box(3, -2, 2), box(4, -5.12, 5.12)]
    fs = [sphere, rosenbrock, rastrigin]
    alone = [minimize(f, bb, schedule=ExponentialInertia(15), rng=i)
             for i, (f, bb) in enumerate(zip(fs, b))]
    calls = []

    def f_batch(items):
        calls.append(len(items))
        return [fs[i](X) for i, X in items]

    swarms = [PSO(bb, schedule=ExponentialInertia(15), rng=i) for i, bb in enumerate(b)]
    together = run_swarms_batched(f_batch, swarms)
    for a, t in zip(alone, together):
        np.testing.assert_array_equal(a.best_position, t.best_position)
        assert a.evaluations == t.evaluations
    assert len(calls) == max(len(a.gbest_trace) for a in alone)  # one batch per step


def test_bad_bounds():
    with pytest.raises(ValueError, match="shape"):
        PSO(np.zeros(3))
    with pytest.raises(ValueError, match="lower bound"):
        PSO(np.array([[1.0], [0.0]]))


def test_fitness_functions():
    from glpose.fitness import get_fitness

    T = np.array([100, 200])
    model = np.array([[100, 200], [150, 200], [50, 100]])
    overlap = np.array([[100, 200], [100, 200], [50, 100]])
    np.testing.assert_allclose(get_fitness("paper")(model, overlap, T), [-2, -2, -1])
    np.testing.assert_allclose(get_fitness("xor")(model, overlap, T), [0, 0.5, 1.0])
    np.testing.assert_allclose(get_fitness("iou")(model, overlap, T), [-2, -(100 / 150 + 1), -1])
    with pytest.raises(ValueError, match="valid: paper, xor, iou"):
        get_fitness("dice")
