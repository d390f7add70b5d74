"""Compiled kernels of the geometry's two loops over points: region classification and the
sump's free widths.

* :func:`classify_kernel`: the regions at points of stacked slabs, what
  :meth:`thermal_core.geometry.slab_stack.SlabStack.classify_numpy` computes with
  ``(G, N)`` array expressions (distances to the group axes, cavity and wall membership with
  the sump boxes, the power-diagram split of the oil spaces and housing segments, the
  element annuli, a later interval of a slab overwriting an earlier one);
* :func:`free_width_kernel`: the free horizontal width of every slab at every height of
  the sump's level table, what :func:`thermal_core.geometry.sump.free_width` computes for
  one slab (union of the chords of the cavity discs and of the sump box, minus the solid
  chords of the element annuli times their solid fractions).

Both restate the numpy functions with the same operations in the same order, so the results
are theirs bit for bit: numba does not contract products and sums into fused multiply-adds;
``max`` and ``min`` are numpy's (:mod:`thermal_core.compiled_math`); the row sum of the
annuli's solid widths is numpy's pairwise summation (:func:`pairwise_sum`, the identity 0
plus the pairwise sum, as ``ndarray.sum`` reduces a row; a slab of more than
:data:`PAIRWISE_BLOCK` annuli is left to numpy like a tie). The union of the chords sorts the
intervals of a height by their start as ``np.argsort`` does; two equal starts (whose order
numpy's unstable sort leaves open) are reported, and the caller takes numpy's result for
those heights. ``tests/unit/thermal_core/geometry/test_geometry_compiled.py`` compares the
kernels with the numpy functions on varied inputs, asserting equality.

Compiled with ``@njit(cache=True)`` and numpy's error model; :func:`warm_geometry_kernels`
loads them ahead of the first design (:mod:`thermal_core.solver.warm`).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from thermal_core.compiled_math import cache_counts, npmax

__all__ = ["PAIRWISE_BLOCK", "classify_kernel", "free_width_kernel", "pairwise_sum",
           "warm_geometry_kernels"]


#: Most values :func:`pairwise_sum` adds (numpy's block of 8 accumulators; above it numpy
#: halves the row, and the kernel leaves such a row to numpy).
PAIRWISE_BLOCK = 128


@njit(cache=True, error_model="numpy")
def pairwise_sum(a, n):  # pragma: no cover - compiled
    """``0.0 + `` numpy's pairwise sum of ``a[:n]``, ``n <= PAIRWISE_BLOCK`` (``ndarray.sum``
    of a contiguous row: a plain loop below 8 values, else 8 accumulators)."""
    if n < 8:
        res = 0.0
        for i in range(n):
            res += a[i]
        return 0.0 + res
    r0, r1, r2, r3, r4, r5, r6, r7 = a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7]
    i = 8
    while i < n - (n % 8):
        r0 += a[i]
        r1 += a[i + 1]
        r2 += a[i + 2]
        r3 += a[i + 3]
        r4 += a[i + 4]
        r5 += a[i + 5]
        r6 += a[i + 6]
        r7 += a[i + 7]
        i += 8
    res = ((r0 + r1) + (r2 + r3)) + ((r4 + r5) + (r6 + r7))
    while i < n:
        res += a[i]
        i += 1
    return 0.0 + res


@njit(cache=True, error_model="numpy")
def _in_box(k, rect, s, x, z):  # pragma: no cover - compiled
    return (k[s] >= 0 and x > rect[s, 0] and x < rect[s, 1] and z > rect[s, 2]
            and z < rect[s, 3])


@njit(cache=True, error_model="numpy")
def classify_kernel(cx, cz, px, pz, si, present, rc, ro, w_oil, w_seg, oil_id, seg_id,
                    iv_group, iv_lo, iv_hi, iv_id, iv_count, cbox_k, cbox, obox_k,
                    obox):  # pragma: no cover - compiled
    """``(prim, space, elem)`` at the points ``(px, pz)`` of slabs ``si`` (the arrays of a
    :class:`~thermal_core.geometry.slab_stack.SlabStack`), as its ``classify_numpy``."""
    g, n = len(cx), len(si)
    prim = np.empty(n, dtype=np.int64)
    space = np.empty(n, dtype=np.int64)
    elem = np.full((n, g), -1, dtype=np.int64)
    d = np.empty(g)
    d2 = np.empty(g)
    in_c = np.empty(g, dtype=np.bool_)
    in_o = np.empty(g, dtype=np.bool_)
    for p in range(n):
        s, x, z = si[p], px[p], pz[p]
        for gi in range(g):
            dx = x - cx[gi]
            dz = z - cz[gi]
            d2[gi] = dx * dx + dz * dz
            d[gi] = math.sqrt(d2[gi])
            in_c[gi] = present[gi, s] and d[gi] < rc[gi, s]
            in_o[gi] = present[gi, s] and d[gi] < ro[gi, s]
        if _in_box(cbox_k, cbox, s, x, z):
            for gi in range(g):
                in_c[gi] = gi == cbox_k[s]
        if _in_box(obox_k, obox, s, x, z):
            for gi in range(g):
                in_o[gi] = gi == obox_k[s]
        go = gs = 0
        low_o = d2[0] - w_oil[0, s] if in_c[0] else np.inf
        low_s = d2[0] - w_seg[0, s] if in_o[0] else np.inf
        any_c, any_o = in_c[0], in_o[0]
        for gi in range(1, g):
            v = d2[gi] - w_oil[gi, s] if in_c[gi] else np.inf
            if v < low_o:
                go, low_o = gi, v
            v = d2[gi] - w_seg[gi, s] if in_o[gi] else np.inf
            if v < low_s:
                gs, low_s = gi, v
            any_c = any_c or in_c[gi]
            any_o = any_o or in_o[gi]
        space[p] = oil_id[go, s] if any_c else (seg_id[gs, s] if any_o else 0)
        for k in range(iv_count[s]):
            gk = iv_group[k, s]
            if d[gk] >= iv_lo[k, s] and d[gk] < iv_hi[k, s]:
                elem[p, gk] = iv_id[k, s]
        prim[p] = space[p]
        for gi in range(g - 1, -1, -1):
            if elem[p, gi] >= 0:
                prim[p] = elem[p, gi]
    return prim, space, elem


@njit(cache=True, error_model="numpy")
def _union(a, b, m, order):  # pragma: no cover - compiled
    """:func:`thermal_core.geometry.sump.union_length` of one row of ``m`` intervals;
    ``(length, tie)``: tie when two valid intervals start at the same point."""
    for j in range(m):
        if not a[j] <= b[j]:
            a[j] = np.inf
        order[j] = j
    tie = False
    for j in range(1, m):  # stable insertion sort by the starts
        o, v = order[j], a[order[j]]
        t = j
        while t > 0 and a[order[t - 1]] > v:
            order[t] = order[t - 1]
            t -= 1
        order[t] = o
        if t > 0 and a[order[t - 1]] == v and np.isfinite(v):
            tie = True
    total, end = 0.0, -np.inf
    for t in range(m):
        j = order[t]
        if np.isfinite(a[j]):
            start = npmax(a[j], end)
            total += npmax(b[j] - start, 0.0)
            end = npmax(end, b[j])
        else:
            total += 0.0
    return total, tie


@njit(cache=True, error_model="numpy")
def free_width_kernel(z, slab_disc, discs, slab_ann, ann, boxes):  # pragma: no cover
    """Free width ``(S, N)`` of every slab at heights ``z`` (N,) and the heights ``(S, N)``
    to be taken from numpy (two equal starts in the chord union, more than
    :data:`PAIRWISE_BLOCK` annuli).

    Slab ``s`` has the cavity discs ``discs[slab_disc[s]:slab_disc[s + 1]]`` ``(x, z, r)``,
    the element annuli ``ann[slab_ann[s]:slab_ann[s + 1]]`` ``(x, z, r_in, r_out, fill)``
    in the slab's order, and the sump's cavity box ``boxes[s]`` ``(x0, x1, z0, z1)`` (NaN:
    none), as :func:`thermal_core.geometry.sump.free_width` takes them."""
    ns, n = len(slab_disc) - 1, len(z)
    width = np.zeros((ns, n))
    tie = np.zeros((ns, n), dtype=np.bool_)
    m_max = 1
    for s in range(ns):
        m_max = max(m_max, slab_disc[s + 1] - slab_disc[s] + 1)
    a = np.empty(m_max)
    b = np.empty(m_max)
    order = np.empty(m_max, dtype=np.int64)
    solid = np.empty(max(len(ann), 1))
    for s in range(ns):
        d0, d1, k0, k1 = slab_disc[s], slab_disc[s + 1], slab_ann[s], slab_ann[s + 1]
        has_box = not np.isnan(boxes[s, 0])
        for i in range(n):
            zi = z[i]
            on = False
            for j in range(d0, d1):
                on = on or abs(zi - discs[j, 1]) < discs[j, 2]
            inb = has_box and zi > boxes[s, 2] and zi < boxes[s, 3]
            if not (on or inb):
                continue  # outside every disc and the box: zero
            m = 0
            for j in range(d0, d1):
                dz = zi - discs[j, 1]
                hw = math.sqrt(npmax(discs[j, 2] * discs[j, 2] - dz * dz, 0.0))
                inside = abs(dz) < discs[j, 2]
                a[m] = discs[j, 0] - hw if inside else np.inf
                b[m] = discs[j, 0] + hw if inside else -np.inf
                m += 1
            if has_box:
                a[m] = boxes[s, 0] if inb else np.inf
                b[m] = boxes[s, 1] if inb else -np.inf
                m += 1
            w, tie[s, i] = _union(a, b, m, order)
            tie[s, i] = tie[s, i] or k1 - k0 > PAIRWISE_BLOCK
            if k1 > k0:
                for k in range(k0, k1):
                    dze = zi - ann[k, 1]
                    q_out = ann[k, 3] * ann[k, 3] - dze * dze
                    if q_out <= 0.0 and 0.0 <= ann[k, 2] <= ann[k, 3] and 0.0 <= ann[k, 4] < np.inf:
                        solid[k - k0] = 0.0  # both chords 0: fill * (0 - 0), as below
                        continue
                    outer = 2.0 * math.sqrt(npmax(q_out, 0.0))
                    inner = 2.0 * math.sqrt(npmax(ann[k, 2] * ann[k, 2] - dze * dze, 0.0))
                    solid[k - k0] = ann[k, 4] * (outer - inner)
                w = w - pairwise_sum(solid, k1 - k0)
            width[s, i] = npmax(w, 0.0)
    return width, tie


def warm_geometry_kernels() -> dict:
    """Compile or load the kernels of this module with the argument types of a model build;
    ``{"cache_hits", "cache_misses"}`` summed over the kernels."""
    i1, f1 = np.zeros(1, dtype=np.int64), np.ones(1)
    b2, f2, i2 = np.ones((1, 2), dtype=np.bool_), np.ones((1, 2)), np.zeros((1, 2), dtype=np.int64)
    box = np.full((2, 4), np.nan)
    classify_kernel(f1, f1, f1, f1, i1, b2, f2, f2, f2, f2, i2, i2, i2, f2, f2, i2,
                    np.zeros(2, dtype=np.int64), np.full(2, -1, dtype=np.int64), box,
                    np.full(2, -1, dtype=np.int64), box)
    free_width_kernel(f1, np.array([0, 1], dtype=np.int64), np.ones((1, 3)),
                      np.array([0, 1], dtype=np.int64), np.ones((1, 5)), box[:1])
    return cache_counts((classify_kernel, free_width_kernel))
