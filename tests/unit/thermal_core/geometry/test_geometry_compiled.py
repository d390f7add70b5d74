"""Compiled geometry kernels: bitwise the numpy functions they replace."""

from __future__ import annotations

import numpy as np
import pytest

# the reference of free_widths: free_width of one slab on its own
from test_geometry_spaces import _width_alone  # pytest puts this folder on sys.path

from thermal_core.geometry.arrangement import Slab
from thermal_core.geometry.compiled import PAIRWISE_BLOCK, pairwise_sum, warm_geometry_kernels
from thermal_core.geometry.slab_stack import SlabStack
from thermal_core.geometry.sump import free_widths

CENTERS = np.array([[0.0, 0.0], [0.09, 0.01], [0.05, 0.1]])


def test_pairwise_sum_is_numpys_row_sum():
    rng = np.random.default_rng(0)
    for n in range(PAIRWISE_BLOCK + 1):
        x = rng.standard_normal((5, n)) * 10.0 ** rng.integers(-6, 6, (5, n))
        ref = x.sum(axis=1)
        for r in range(5):
            assert pairwise_sum(np.ascontiguousarray(x[r]), n) == ref[r], (n, r)


def _slab(rng, k: int, g: int = 3) -> Slab:
    present = rng.random(g) < 0.8
    rc = rng.uniform(0.03, 0.07, g)
    ro = rc + 0.005
    iv_lo = rng.uniform(0.0, 0.03, k)
    iv_lo[: k // 3] = 0.0
    box = (int(rng.integers(0, g)), -0.05, 0.05, -0.09, 0.0) if rng.random() < 0.5 else None
    obox = None if box is None else (box[0], -0.055, 0.055, -0.095, 0.0)
    return Slab(0.0, 0.1, present, rc, ro, np.arange(10, 10 + g), np.arange(20, 20 + g),
                rng.uniform(-1e-3, 1e-3, g), rng.uniform(-1e-3, 1e-3, g),
                rng.integers(0, g, k), iv_lo, iv_lo + rng.uniform(0.002, 0.03, k),
                np.arange(30, 30 + k), box, obox)


@pytest.mark.parametrize("seed", range(6))
def test_classify_kernel_equals_the_numpy_classification(seed):
    rng = np.random.default_rng(seed)
    slabs = [_slab(rng, int(k)) for k in rng.integers(0, 9, 7)]
    stack = SlabStack(slabs, CENTERS)
    pts = rng.uniform(-0.12, 0.18, (3000, 2))
    pts[:50] = CENTERS[rng.integers(0, 3, 50)]  # on the axes: distance 0
    si = rng.integers(0, len(slabs) + 1, len(pts))  # len(slabs): no slab
    got = stack.classify(si, pts)
    ref = stack.classify_numpy(si, pts)
    for a, b in zip(got, ref, strict=True):
        assert a.dtype == b.dtype and a.shape == b.shape
        assert np.array_equal(a, b)


def test_free_width_kernel_with_equal_chord_starts_and_many_annuli():
    """Two discs on one vertical whose chords start at the same x at the height between
    them, a box edge on a chord start, and a slab of more annuli than one pairwise block:
    those heights are numpy's, and all are bitwise :func:`free_width`'s."""
    centers = np.array([[0.0, -0.02], [0.0, 0.02], [0.2, 0.0]])
    rc = np.array([0.05, 0.05, 0.03])
    hw = np.sqrt(rc[0] ** 2 - 0.02**2)
    k = PAIRWISE_BLOCK + 5
    rng = np.random.default_rng(4)
    fills = {100 + i: float(f) for i, f in enumerate(rng.uniform(0.1, 1.0, k))}

    def slab(present, box, n_iv):
        ids = np.arange(n_iv) % k
        return Slab(0.0, 0.01, np.array(present), rc, rc + 0.005, np.arange(3), np.arange(3),
                    np.zeros(3), np.zeros(3), ids % 2, rng.uniform(0.0, 0.01, n_iv),
                    rng.uniform(0.011, 0.02, n_iv), 100 + ids, box, box)

    slabs = [slab([True, True, False], None, 4),
             slab([True, False, True], (0, -hw, 0.1, -0.03, 0.03), 3),
             slab([True, True, True], (1, -0.01, 0.25, -0.05, 0.01), k)]
    z = np.concatenate([[0.0, 0.0], np.linspace(-0.08, 0.07, 151)])
    widths = free_widths(z, slabs, centers, fills)
    for i, w in widths.items():
        assert np.array_equal(w, _width_alone(z, slabs[i], centers, fills)), i
    assert widths[0][0] > 0.0


def test_warm_geometry_kernels_reports_the_cache():
    r = warm_geometry_kernels()
    assert r["cache_hits"] + r["cache_misses"] >= 2
