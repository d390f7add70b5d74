"""Stacked slabs: one classification of points of many slabs, by the slab rules."""

from __future__ import annotations

import math

import numpy as np
import pytest

from thermal_core.geometry.arrangement import AMBIENT, Slab
from thermal_core.geometry.slab_stack import SlabStack

CENTERS = np.array([[0.0, 0.0], [0.09, 0.01], [0.05, 0.1]])


def _random_slab(rng, k: int) -> Slab:
    g = len(CENTERS)
    present = rng.random(g) < 0.8
    rc = rng.uniform(0.03, 0.07, g)
    ro = rc + 0.005
    iv_group = rng.integers(0, g, k)
    iv_lo = rng.uniform(0.0, 0.03, k)
    iv_hi = iv_lo + rng.uniform(0.002, 0.03, k)
    box = (int(rng.integers(0, g)), -0.05, 0.05, -0.09, 0.0) if rng.random() < 0.5 else None
    return Slab(0.0, 0.1, present, rc, ro, np.arange(10, 10 + g), np.arange(20, 20 + g),
                rng.uniform(-1e-3, 1e-3, g), rng.uniform(-1e-3, 1e-3, g), iv_group, iv_lo,
                iv_hi, np.arange(30, 30 + k), box, box)


def _reference(slab: Slab | None, p) -> tuple[int, int, list[int]]:
    """The classification rules point by point."""
    g = len(CENTERS)
    if slab is None:
        return AMBIENT, AMBIENT, [-1] * g
    d = [math.hypot(p[0] - c[0], p[1] - c[1]) for c in CENTERS]

    def inside(r, box):
        m = [bool(slab.present[i]) and d[i] < r[i] for i in range(g)]
        if box is not None and box[1] < p[0] < box[2] and box[3] < p[1] < box[4]:
            m = [i == box[0] for i in range(g)]
        return m

    def best(m, w, ids):
        cand = [(d[i] ** 2 - w[i], i) for i in range(g) if m[i]]
        return int(ids[min(cand)[1]]) if cand else None

    space = best(inside(slab.rc, slab.cbox), slab.w_oil, slab.oil_id)
    if space is None:
        space = best(inside(slab.ro, slab.obox), slab.w_seg, slab.seg_id)
    space = AMBIENT if space is None else space
    elem = [-1] * g
    for k in range(len(slab.iv_id)):  # a later interval overwrites an earlier one
        gi = int(slab.iv_group[k])
        if slab.iv_lo[k] <= d[gi] < slab.iv_hi[k]:
            elem[gi] = int(slab.iv_id[k])
    prim = next((e for e in elem if e >= 0), space)
    return prim, space, elem


@pytest.mark.parametrize("seed", range(5))
def test_classify_points_of_many_slabs_by_the_slab_rules(seed):
    rng = np.random.default_rng(seed)
    slabs = [_random_slab(rng, int(k)) for k in rng.integers(0, 7, 6)]
    stack = SlabStack(slabs, CENTERS)
    pts = rng.uniform(-0.12, 0.18, (400, 2))
    si = rng.integers(0, len(slabs) + 1, 400)  # len(slabs): no slab
    prim, space, elem = stack.classify(si, pts)
    for n in range(len(pts)):
        slab = slabs[si[n]] if si[n] < len(slabs) else None
        rp, rs, re = _reference(slab, pts[n])
        assert (prim[n], space[n], elem[n].tolist()) == (rp, rs, re), n


def test_overlapping_intervals_the_later_wins():
    slab = Slab(0.0, 0.1, np.array([True, False, False]), np.full(3, 0.05), np.full(3, 0.06),
                np.array([1, 2, 3]), np.array([4, 5, 6]), np.zeros(3), np.zeros(3),
                np.array([0, 0]), np.array([0.0, 0.01]), np.array([0.02, 0.03]),
                np.array([7, 8]))
    pts = np.array([[0.005, 0.0], [0.015, 0.0], [0.025, 0.0], [0.04, 0.0]])
    prim, space, elem = SlabStack([slab], CENTERS).classify(np.zeros(4, dtype=int), pts)
    assert prim.tolist() == [7, 8, 8, 1]
    assert space.tolist() == [1, 1, 1, 1]
