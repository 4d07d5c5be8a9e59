"""Catmull-Clark subdivision of closed quad meshes as sparse linear operators (paper §IV, eq. 7).

One subdivision step maps the vertices ``V`` (n, 3) of a closed, oriented, all-quad mesh
to ``S @ V`` with ``S`` a sparse (n + e + f, n) matrix; rows are ordered

    [ vertex points (n) | edge points (e, in :func:`edge_table` order) | face points (f) ]

and the refined faces follow from the topology alone, so ``S`` and the faces of every level
are computed once and reused for every pose. Rules (Catmull & Clark 1978):

* face point   ``= mean of the face's 4 vertices``
* edge point   ``= (a + b + f1 + f2) / 4`` (edge ends and the two adjacent face points)
* vertex point ``= (Q + 2 R + (n - 3) P) / n`` with ``n`` the valence, ``Q`` the mean of the
  adjacent face points and ``R`` the mean of the incident edges' midpoints.
"""

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp


def edge_table(faces):
    """Unique undirected edges of a quad mesh.

    Parameters
    ----------
    faces : (F, 4) int
        Quads, vertex indices in counter-clockwise order seen from outside.

    Returns
    -------
    edges : (E, 2) int64
        Sorted vertex pairs, lexicographic order.
    face_edges : (F, 4) int64
        ``face_edges[f, i]`` is the edge from corner ``i`` to corner ``i + 1`` of face ``f``.
    """
    faces = np.asarray(faces, dtype=np.int64)
    directed = np.stack([faces, np.roll(faces, -1, axis=1)], axis=-1).reshape(-1, 2)
    edges, inverse = np.unique(np.sort(directed, axis=1), axis=0, return_inverse=True)
    return edges, inverse.reshape(faces.shape)


def catmull_clark_step(faces, n_vertices):
    """One Catmull-Clark step as a sparse operator.

    Parameters
    ----------
    faces : (F, 4) int
        A closed, consistently oriented quad mesh.
    n_vertices : int
        Number of vertices ``n`` (vertices not used by any face are an error).

    Returns
    -------
    S : scipy.sparse.csr_matrix, (n + E + F, n) float64
        Refined vertices ``= S @ vertices``; every row sums to 1.
    new_faces : (4 F, 4) int64
        The refined quads, same orientation as the input.
    """
    faces = np.asarray(faces, dtype=np.int64)
    n_faces = len(faces)
    edges, face_edges = edge_table(faces)
    n_edges = len(edges)
    valence = np.bincount(edges.ravel(), minlength=n_vertices).astype(np.float64)
    if (valence == 0).any():
        raise ValueError(f"{int((valence == 0).sum())} vertices are not used by any face")
    rows, cols, vals = [], [], []

    # 1. vertex points: Q / n + 2 R / n + (n - 3) P / n
    nv = valence[faces]  # F x 4, valence of each corner's vertex
    rows.append(np.repeat(faces, 4, axis=1).ravel())  # corner vertex, repeated per face vertex
    cols.append(np.tile(faces, (1, 4)).ravel())
    vals.append(np.repeat(1.0 / (4.0 * nv**2), 4, axis=1).ravel())
    for end, other in ((0, 1), (1, 0)):  # R: each incident edge's midpoint, weight 2/n * 1/n
        a, b = edges[:, end], edges[:, other]
        w = 1.0 / valence[a] ** 2
        rows += [a, a]
        cols += [a, b]
        vals += [w, w]
    rows.append(np.arange(n_vertices))
    cols.append(np.arange(n_vertices))
    vals.append((valence - 3.0) / valence)

    # 2. edge points: (a + b) / 4 + (face point 1 + face point 2) / 4
    erow = n_vertices + np.arange(n_edges)
    rows += [erow, erow]
    cols += [edges[:, 0], edges[:, 1]]
    vals += [np.full(n_edges, 0.25), np.full(n_edges, 0.25)]
    rows.append(n_vertices + np.repeat(face_edges, 4, axis=1).ravel())
    cols.append(np.tile(faces, (1, 4)).ravel())
    vals.append(np.full(16 * n_faces, 1.0 / 16.0))

    # 3. face points: mean of the face's vertices
    frow = n_vertices + n_edges + np.arange(n_faces)
    rows.append(np.repeat(frow, 4))
    cols.append(faces.ravel())
    vals.append(np.full(4 * n_faces, 0.25))

    n_new = n_vertices + n_edges + n_faces
    S = sp.coo_matrix(
        (np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
        shape=(n_new, n_vertices),
    ).tocsr()  # duplicate entries are summed

    # 4. refined faces: corner i -> (v_i, edge_i, face, edge_{i-1})
    fp = n_vertices + n_edges + np.arange(n_faces)
    ep = n_vertices + face_edges
    new_faces = np.stack(
        [faces, ep, np.repeat(fp[:, None], 4, axis=1), np.roll(ep, 1, axis=1)], axis=-1
    ).reshape(-1, 4)
    return S, new_faces


def limit_operator(faces, n_vertices):
    """Catmull-Clark limit positions of a closed quad mesh's vertices as a sparse operator.

    The point a vertex converges to under endless subdivision (Halstead, Kass & DeRose 1993):

        v_inf = (n^2 v + 4 sum_i e_i + sum_i f_i) / (n (n + 5))

    with ``n`` the valence, ``e_i`` the ``n`` edge neighbours and ``f_i`` the vertices
    diagonally opposite ``v`` in its ``n`` faces. Applied to a subdivision level it puts every
    vertex on the limit surface, so a coarse level draws a polygon inscribed in the smooth
    surface instead of the larger control polygon (used for fitting, :mod:`glpose.body`).

    Returns
    -------
    scipy.sparse.csr_matrix, (n, n) float64
        Rows are non-negative and sum to 1.
    """
    faces = np.asarray(faces, dtype=np.int64)
    edges, _ = edge_table(faces)
    valence = np.bincount(edges.ravel(), minlength=n_vertices).astype(np.float64)
    if (valence == 0).any():
        raise ValueError(f"{int((valence == 0).sum())} vertices are not used by any face")
    rows = [np.arange(n_vertices), edges[:, 0], edges[:, 1]]
    cols = [np.arange(n_vertices), edges[:, 1], edges[:, 0]]
    vals = [valence**2, np.full(len(edges), 4.0), np.full(len(edges), 4.0)]
    for i in range(4):  # each face adds the corner opposite each of its vertices
        rows.append(faces[:, i])
        cols.append(faces[:, (i + 2) % 4])
        vals.append(np.ones(len(faces)))
    L = sp.coo_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
                      shape=(n_vertices, n_vertices)).tocsr()
    return (sp.diags(1.0 / (valence * (valence + 5.0))) @ L).tocsr()


@dataclass(frozen=True)
class SubdivisionLevel:
    """Subdivision operator and topology of one level.

    Attributes
    ----------
    level : int
        Number of Catmull-Clark steps (0 = the base mesh).
    S : scipy.sparse.csr_matrix, (n_level, n_base)
        Level vertices ``= S @ base vertices``.
    faces : (F_level, 4) int64
        Quads of this level.
    """

    level: int
    S: sp.csr_matrix
    faces: np.ndarray

    @property
    def triangles(self):
        """(2 F, 3) int64 triangles, each quad split along its first diagonal."""
        return triangulate(self.faces)


def subdivision_levels(faces, n_vertices, max_level=3):
    """Operators of levels ``0 .. max_level``, each relative to the base mesh.

    Returns
    -------
    list of SubdivisionLevel
    """
    if not 0 <= max_level <= 5:
        raise ValueError(f"max_level must be in 0..5, got {max_level}")
    S = sp.identity(n_vertices, format="csr")
    current = np.asarray(faces, dtype=np.int64)
    levels = [SubdivisionLevel(0, S, current)]
    for level in range(1, max_level + 1):
        step, current = catmull_clark_step(current, S.shape[0])
        S = (step @ S).tocsr()
        levels.append(SubdivisionLevel(level, S, current))
    return levels


def triangulate(quads):
    """Split quads (F, 4) into triangles (2 F, 3), keeping the orientation; triangles
    ``2 f`` and ``2 f + 1`` come from quad ``f``."""
    quads = np.asarray(quads, dtype=np.int64)
    return np.stack([quads[:, [0, 1, 2]], quads[:, [0, 2, 3]]], axis=1).reshape(-1, 3)


def topology_report(faces, n_vertices):
    """Counts and closed-manifold checks of a quad mesh (used by tests and ``glpose model``).

    Returns
    -------
    dict
        ``vertices, edges, faces, euler`` (V - E + F) and the booleans ``closed`` (every edge
        in exactly two faces), ``oriented`` (each directed edge once: neighbours agree on
        orientation), ``manifold_vertices`` (the faces around every vertex form a single
        fan) and ``all_vertices_used``.
    """
    faces = np.asarray(faces, dtype=np.int64)
    directed = np.stack([faces, np.roll(faces, -1, axis=1)], axis=-1).reshape(-1, 2)
    edges, counts = np.unique(np.sort(directed, axis=1), axis=0, return_counts=True)
    oriented = len(np.unique(directed, axis=0)) == len(directed)
    # vertex fans: around vertex v each corner (prev, v, next) links next -> prev
    nxt = np.roll(faces, -1, axis=1).ravel()
    prv = np.roll(faces, 1, axis=1).ravel()
    centre = faces.ravel()
    order = np.argsort(centre, kind="stable")
    manifold = True
    starts = np.searchsorted(centre[order], np.arange(n_vertices + 1))
    for v in range(n_vertices):
        idx = order[starts[v] : starts[v + 1]]
        if len(idx) == 0:
            continue
        link = dict(zip(nxt[idx].tolist(), prv[idx].tolist()))
        if len(link) != len(idx):
            manifold = False
            break
        start = next(iter(link))
        node, steps = link[start], 1
        while node != start and node in link and steps <= len(link):
            node, steps = link[node], steps + 1
        if node != start or steps != len(link):
            manifold = False
            break
    used = np.zeros(n_vertices, bool)
    used[centre] = True
    return {
        "vertices": int(n_vertices),
        "edges": int(len(edges)),
        "faces": int(len(faces)),
        "euler": int(n_vertices - len(edges) + len(faces)),
        "closed": bool((counts == 2).all()),
        "oriented": bool(oriented),
        "manifold_vertices": manifold,
        "all_vertices_used": bool(used.all()),
    }
