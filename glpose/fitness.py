"""Silhouette fitness functions over pixel counts (paper §V-C, eq. 9, and beyond).

All take per-particle, per-camera counts and return a **cost to minimise** (P,):

``paper``
    ``-E`` with ``E = sum_c overlap_c / T_c`` (eq. 9), ``T_c`` the observed silhouette's pixel
    count: 4 would be a perfect cover with four cameras. It only counts model pixels inside
    the silhouette, so it cannot tell a correct pose from a bigger or nearer one.
``xor``
    The normalised symmetric difference ``sum_c (model_c + T_c - 2 overlap_c) / T_c``: 0 for a
    perfect match; it also penalises model pixels outside the silhouette.
``iou``
    ``-sum_c overlap_c / (model_c + T_c - overlap_c)``: minus the summed intersection over
    union; -C for a perfect match.
"""

import numpy as np


def paper(model, overlap, observed):
    """Eq. 9 as a cost: ``-sum_c overlap_c / T_c``."""
    return -(np.asarray(overlap, float) / _observed(observed)).sum(axis=1)


def xor(model, overlap, observed):
    """Normalised XOR: ``sum_c (model_c + T_c - 2 overlap_c) / T_c``."""
    T = _observed(observed)
    return ((np.asarray(model, float) + T - 2.0 * np.asarray(overlap, float)) / T).sum(axis=1)


def iou(model, overlap, observed):
    """Minus the summed IoU: ``-sum_c overlap_c / (model_c + T_c - overlap_c)``."""
    overlap = np.asarray(overlap, float)
    union = np.asarray(model, float) + _observed(observed) - overlap
    return -(overlap / np.maximum(union, 1.0)).sum(axis=1)


def _observed(observed):
    T = np.asarray(observed, float)
    if (T <= 0).any():
        raise ValueError("every camera needs a non-empty observed silhouette (T_c > 0)")
    return T[None, :]


FITNESSES = {"paper": paper, "xor": xor, "iou": iou}


def get_fitness(name):
    """The fitness function called ``name``; unknown names list the valid ones."""
    try:
        return FITNESSES[name]
    except KeyError:
        raise ValueError(f"unknown fitness {name!r}; valid: {', '.join(FITNESSES)}") from None


def per_camera_report(names, model, overlap, observed):
    """Per-camera figures for result files: overlap, model and silhouette pixels, IoU."""
    out = {}
    for name, m, o, t in zip(names, np.asarray(model).ravel(), np.asarray(overlap).ravel(),
                             np.asarray(observed).ravel()):
        union = m + t - o
        out[name] = {"overlap_pixels": int(o), "model_pixels": int(m),
                     "silhouette_pixels": int(t), "iou": float(o / union) if union else 0.0,
                     "precision": float(o / m) if m else 0.0, "recall": float(o / t) if t else 0.0}
    return out
