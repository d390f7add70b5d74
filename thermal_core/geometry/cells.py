"""Radial splits between groups as power diagrams (oil-air subspaces and housing segments).

Where the inner spaces (or walls) of two groups overlap in the x-z plane, a point that
lies in both belongs to the group ``g`` with the smallest power ``|p - c_g|^2 - w_g``
(a power diagram with weights ``w_g``; only groups whose disc contains the point
compete, so a group never takes a piece of another group's space that it does not
reach). The split between two groups is then a plane normal to the line joining their
axes, at distance ``t = (d^2 + w_i - w_j) / (2 d)`` from axis ``i``. The weights are
chosen to place these planes:

* housing segments (method paper section 3.3, Fig. 8, "balance volume"): the plane
  divides the line of centres in the ratio of the groups' maximum housing radii,
  ``t = d R_i / (R_i + R_j)``, i.e. ``w_i - w_j = d^2 (R_i - R_j) / (R_i + R_j)``;
* oil-air subspaces (section 3.3, Fig. 7, "bounded ... by the counter-oil-subspace of a
  spur gear pair"): the plane through the pitch point normal to the line of centres,
  ``t = r_w,i``, i.e. ``w_i - w_j = r_w,i^2 - r_w,j^2`` (the radical axis of the two
  pitch circles, which touch at the pitch point). Between groups joined by several
  stages (coaxial layouts) the stage nearest in y sets the plane.

With a tree of group pairs (every gearbox without closed loops of overlapping groups)
the weights reproduce each pairwise plane exactly; otherwise they are the least-squares
fit of the pairwise offsets.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["fit_weights", "segment_weights", "oil_weights", "oil_weights_at",
           "radical_line"]


def fit_weights(n: int, pairs: list[tuple[int, int, float]]) -> np.ndarray:
    """Weights ``w`` (length n) with ``w_i - w_j = delta`` for every ``(i, j, delta)`` [m2].

    Least squares with minimum norm; exact when the pairs form a forest.
    """
    if not pairs:
        return np.zeros(n)
    a = np.zeros((len(pairs), n))
    rhs = np.zeros(len(pairs))
    for k, (i, j, delta) in enumerate(pairs):
        a[k, i], a[k, j], rhs[k] = 1.0, -1.0, delta
    w, *_ = np.linalg.lstsq(a, rhs, rcond=None)
    return w


def segment_weights(centers: np.ndarray, r_max: np.ndarray, extents: np.ndarray) -> np.ndarray:
    """Power weights of the housing-segment split (balance-volume ratio rule) [m2].

    Parameters
    ----------
    centers : ndarray (G, 2)
        Group axes (x, z) [m].
    r_max : ndarray (G,)
        Maximum outer housing radius of every group [m].
    extents : ndarray (G, 2)
        Axial extent (y0, y1) of every group housing [m].
    """
    pairs = []
    n = len(centers)
    for i in range(n):
        for j in range(i + 1, n):
            d = math.dist(centers[i], centers[j])
            overlap_y = min(extents[i, 1], extents[j, 1]) > max(extents[i, 0], extents[j, 0])
            if d < r_max[i] + r_max[j] and overlap_y:
                pairs.append((i, j, d * d * (r_max[i] - r_max[j]) / (r_max[i] + r_max[j])))
    return fit_weights(n, pairs)


def _oil_pairs(gearbox, y: float) -> tuple[tuple[int, int, float], ...]:
    """``(i, j, w_i - w_j)`` of every pair of groups joined by a stage: the stage nearest
    to ``y`` sets the pitch-point plane."""
    best: dict[tuple[int, int], tuple[float, float]] = {}
    for st in gearbox.stages:
        gi = gearbox.index[st.pinion.name][0] - 1
        gj = gearbox.index[st.wheel.name][0] - 1
        lo = min(st.pinion.y, st.wheel.y)
        hi = max(st.pinion.y_end, st.wheel.y_end)
        dist = max(lo - y, y - hi, 0.0)
        delta = 0.25 * (st.geometry.dw1**2 - st.geometry.dw2**2)
        key = (gi, gj) if gi < gj else (gj, gi)
        if key != (gi, gj):
            delta = -delta
        if key not in best or dist < best[key][0]:
            best[key] = (dist, delta)
    return tuple((i, j, v[1]) for (i, j), v in best.items())


def oil_weights(gearbox, y: float) -> np.ndarray:
    """Power weights of the oil-space split at axial position ``y`` (pitch-point planes) [m2]."""
    return fit_weights(len(gearbox.groups), list(_oil_pairs(gearbox, y)))


def oil_weights_at(gearbox, ys) -> list[np.ndarray]:
    """:func:`oil_weights` at every axial position of ``ys`` [m2]; positions with the same
    pitch-point planes share one fit (each gets its own copy)."""
    fits: dict[tuple, np.ndarray] = {}
    out = []
    for y in ys:
        pairs = _oil_pairs(gearbox, y)
        if pairs not in fits:
            fits[pairs] = fit_weights(len(gearbox.groups), list(pairs))
        out.append(fits[pairs].copy())
    return out


def radical_line(ci, cj, wi: float, wj: float) -> tuple[np.ndarray, float]:
    """Unit normal ``n`` (from i to j) and offset ``s`` of the split line ``n . p = s``."""
    ci, cj = np.asarray(ci, float), np.asarray(cj, float)
    v = cj - ci
    d = float(np.hypot(*v))
    n = v / d
    s = (float(cj @ cj) - float(ci @ ci) + wi - wj) / (2.0 * d)
    return n, s
