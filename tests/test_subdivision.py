"""Catmull-Clark operator S against independent oracles (closed-form B-splines, a loop-based
implementation written here) and topology checks at every level."""

import numpy as np
import pytest
from scipy.spatial import cKDTree

from glpose.body import load_base_mesh
from glpose.subdivision import (
    catmull_clark_step,
    edge_table,
    limit_operator,
    subdivision_levels,
    topology_report,
)


def torus_grid(n, m, rng):
    """A closed all-quad torus control net, n x m vertices, every vertex of valence 4."""
    a, b = np.meshgrid(np.arange(n), np.arange(m), indexing="ij")
    R, r = 3.0, 1.0
    th, ph = 2 * np.pi * a / n, 2 * np.pi * b / m
    P = np.stack([(R + r * np.cos(ph)) * np.cos(th), (R + r * np.cos(ph)) * np.sin(th),
                  r * np.sin(ph)], axis=-1)
    P = P + 0.15 * rng.standard_normal(P.shape)  # generic control points
    idx = lambda i, j: (i % n) * m + (j % m)  # noqa: E731
    faces = np.array([[idx(i, j), idx(i + 1, j), idx(i + 1, j + 1), idx(i, j + 1)]
                      for i in range(n) for j in range(m)])
    params = np.stack([a, b], axis=-1).reshape(-1, 2).astype(float)
    return P.reshape(-1, 3), faces, params


def bspline_basis(t):
    """Uniform cubic B-spline basis centred at 0 (support [-2, 2])."""
    t = np.abs(t)
    return np.where(t < 1, (4 - 6 * t**2 + 3 * t**3) / 6,
                    np.where(t < 2, (2 - t) ** 3 / 6, 0.0))


def bspline_surface(P, n, m, uv):
    """Closed form: S(u, v) = sum_ab N(u - a) N(v - b) P_ab on the periodic grid."""
    out = np.zeros((len(uv), 3))
    grid = P.reshape(n, m, 3)
    for k, (u, v) in enumerate(uv):
        for a in range(int(np.floor(u)) - 2, int(np.floor(u)) + 3):
            wa = bspline_basis(u - a)
            for b in range(int(np.floor(v)) - 2, int(np.floor(v)) + 3):
                out[k] += wa * bspline_basis(v - b) * grid[a % n, b % m]
    return out


def refine_params(params, faces, n, m):
    """Parameters of the refined vertices: vertex points keep theirs, edge points take the
    edge's midpoint, face points the face centre (unwrapped on the periodic grid)."""
    edges, _ = edge_table(faces)
    period = np.array([n, m], float)

    def unwrap(p, ref):
        return ref + (p - ref + period / 2) % period - period / 2

    ep = 0.5 * (params[edges[:, 0]] + unwrap(params[edges[:, 1]], params[edges[:, 0]]))
    c0 = params[faces[:, 0]]
    fp = np.mean([unwrap(params[faces[:, i]], c0) for i in range(4)], axis=0)
    return np.concatenate([params, ep, fp]) % period


def limit_positions(V, faces):
    """Catmull-Clark limit mask at valence-4 vertices: (16 v + 4 sum e + sum f) / 36."""
    acc = 16 * V.copy()
    for c in range(4):
        v = faces[:, c]
        np.add.at(acc, v, 2 * (V[faces[:, (c + 1) % 4]] + V[faces[:, (c - 1) % 4]]))
        np.add.at(acc, v, V[faces[:, (c + 2) % 4]])
    return acc / 36.0


@pytest.mark.parametrize("level", [0, 1, 2, 3])
def test_regular_region_equals_bicubic_bspline(level):
    rng = np.random.default_rng(1)
    n, m = 7, 5
    P, faces, params = torus_grid(n, m, rng)
    levels = subdivision_levels(faces, len(P), level)
    for lv in levels[1:]:
        params = refine_params(params, levels[lv.level - 1].faces, n, m)
    top = levels[level]
    V = top.S @ P
    np.testing.assert_allclose(limit_positions(V, top.faces), bspline_surface(P, n, m, params),
                               atol=1e-12)


def test_limit_operator_matches_regular_mask_and_bspline():
    rng = np.random.default_rng(2)
    n, m = 6, 5
    P, faces, params = torus_grid(n, m, rng)
    np.testing.assert_allclose(limit_operator(faces, len(P)) @ P, limit_positions(P, faces),
                               atol=1e-12)
    np.testing.assert_allclose(limit_operator(faces, len(P)) @ P,
                               bspline_surface(P, n, m, params), atol=1e-12)


def test_limit_operator_is_where_vertex_points_converge_on_body_mesh():
    """At extraordinary vertices too (valence 3, 5, ...): the base vertices' descendants
    (the first n rows of every level) converge to the limit points, about 4x closer per
    level, and limit points are invariant under subdivision."""
    V, faces, *_ = load_base_mesh()
    n = len(V)
    limit = limit_operator(faces, n) @ V
    assert set(np.bincount(edge_table(faces)[0].ravel())) - {4}  # extraordinary vertices exist
    errors = []
    for lv in subdivision_levels(faces, n, 4):
        errors.append(np.abs(lv.S[:n] @ V - limit).max())
        own = limit_operator(lv.faces, lv.S.shape[0])[:n] @ (lv.S @ V)
        np.testing.assert_allclose(own, limit, atol=1e-12)
    ratios = np.array(errors[1:]) / np.array(errors[:-1])
    assert np.all((ratios > 0.2) & (ratios < 0.3)), ratios
    assert errors[-1] < 1e-3 * np.ptp(V, axis=0).max()


def test_limit_operator_rows_are_affine_and_nonnegative():
    V, faces, *_ = load_base_mesh()
    L = limit_operator(faces, len(V))
    np.testing.assert_allclose(np.asarray(L.sum(axis=1)).ravel(), 1.0, atol=1e-12)
    assert L.min() >= 0


def loop_catmull_clark(V, faces):
    """Textbook Catmull-Clark with dictionaries and loops; independent of glpose."""
    V = [np.asarray(p, float) for p in V]
    face_pt = [sum(V[i] for i in f) / 4 for f in faces]
    edge_faces, vert_faces, vert_edges = {}, {}, {}
    for fi, f in enumerate(faces):
        for c in range(4):
            e = frozenset((f[c], f[(c + 1) % 4]))
            edge_faces.setdefault(e, []).append(fi)
            vert_faces.setdefault(f[c], []).append(fi)
    for e in edge_faces:
        for v in e:
            vert_edges.setdefault(v, []).append(e)
    edge_pt = {}
    for e, fs in edge_faces.items():
        a, b = tuple(e)
        edge_pt[e] = (V[a] + V[b] + face_pt[fs[0]] + face_pt[fs[1]]) / 4
    new_v = {}
    for v, fs in vert_faces.items():
        n = len(fs)
        Q = sum(face_pt[f] for f in fs) / n
        R = sum((V[a] + V[b]) / 2 for a, b in (tuple(e) for e in vert_edges[v])) / n
        new_v[v] = (Q + 2 * R + (n - 3) * V[v]) / n
    points = {("v", v): p for v, p in new_v.items()}
    points.update({("e", e): p for e, p in edge_pt.items()})
    points.update({("f", fi): p for fi, p in enumerate(face_pt)})
    quads = []
    for fi, f in enumerate(faces):
        for c in range(4):
            quads.append((("v", f[c]), ("e", frozenset((f[c], f[(c + 1) % 4]))), ("f", fi),
                          ("e", frozenset((f[c - 1], f[c])))))
    keys = list(points)
    index = {k: i for i, k in enumerate(keys)}
    return np.array([points[k] for k in keys]), np.array([[index[k] for k in q] for q in quads])


def cyclic_key(face):
    i = int(np.argmin(face))
    return tuple(np.roll(face, -i))


def test_operator_matches_loop_based_catmull_clark_on_body_mesh():
    V, faces, *_ = load_base_mesh()
    levels = subdivision_levels(faces, len(V), 3)
    ref_V, ref_F = V, faces
    for lv in levels[1:]:
        ref_V, ref_F = loop_catmull_clark(ref_V, [tuple(f) for f in ref_F])
        ours = lv.S @ V
        assert ours.shape == ref_V.shape
        dist, match = cKDTree(ref_V).query(ours)
        assert dist.max() < 1e-12
        assert len(np.unique(match)) == len(ours)  # a bijection between the vertex sets
        ours_faces = {cyclic_key(match[f]) for f in lv.faces}
        assert ours_faces == {cyclic_key(f) for f in ref_F}


def test_operator_rows_are_affine_and_nonnegative():
    V, faces, *_ = load_base_mesh()
    for lv in subdivision_levels(faces, len(V), 3):
        np.testing.assert_allclose(np.asarray(lv.S.sum(axis=1)).ravel(), 1.0, atol=1e-12)
        assert lv.S.min() >= 0


def test_every_level_is_closed_manifold_with_expected_counts():
    V, faces, *_ = load_base_mesh()
    prev = topology_report(faces, len(V))
    assert prev["faces"] == len(faces) and prev["euler"] == 2
    for lv in subdivision_levels(faces, len(V), 3):
        rep = topology_report(lv.faces, lv.S.shape[0])
        assert rep["closed"] and rep["oriented"] and rep["manifold_vertices"]
        assert rep["all_vertices_used"]
        assert rep["euler"] == 2  # genus 0: a sphere-like closed surface
        if lv.level > 0:
            assert rep["vertices"] == prev["vertices"] + prev["edges"] + prev["faces"]
            assert rep["faces"] == 4 * prev["faces"]
            assert rep["edges"] == 2 * prev["edges"] + 4 * prev["faces"]
        prev = rep


def test_topology_report_detects_broken_meshes():
    V, faces, *_ = load_base_mesh()
    open_mesh = faces[1:]
    assert not topology_report(open_mesh, len(V))["closed"]
    flipped = faces.copy()
    flipped[0] = flipped[0][::-1]
    assert not topology_report(flipped, len(V))["oriented"]


def test_step_rejects_unused_vertices():
    _, faces, *_ = load_base_mesh()
    with pytest.raises(ValueError, match="not used"):
        catmull_clark_step(faces, faces.max() + 2)
