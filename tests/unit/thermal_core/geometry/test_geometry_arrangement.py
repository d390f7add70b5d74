"""Planar arrangement engine: exact areas, contacts and splits of circles and lines."""

from __future__ import annotations

import math

import numpy as np
import pytest

from thermal_core.geometry.arrangement import AMBIENT, Slab, analyse, classify
from thermal_core.geometry.cells import fit_weights, radical_line, segment_weights

# region ids of the synthetic slabs: 1, 2 oil spaces; 3, 4 housing segments; 5 a shaft
OIL, SEG = np.array([1, 2]), np.array([3, 4])


def _lens(r1, r2, d):
    """Area of the intersection of two discs (closed form)."""
    a = r1**2 * math.acos((d * d + r1 * r1 - r2 * r2) / (2 * d * r1))
    b = r2**2 * math.acos((d * d + r2 * r2 - r1 * r1) / (2 * d * r2))
    c = 0.5 * math.sqrt((-d + r1 + r2) * (d + r1 - r2) * (d - r1 + r2) * (d + r1 + r2))
    return a + b - c


def _segment(r, t):
    """Area of the part of a disc beyond a chord at distance t from the centre."""
    return r * r * math.acos(t / r) - t * math.sqrt(r * r - t * t)


def _slab(rc, ro, w_oil, h=0.1, shaft=None):
    iv = (np.array([0]), np.array([0.0]), np.array([shaft]), np.array([5])) if shaft else (
        np.zeros(0, int), np.zeros(0), np.zeros(0), np.zeros(0, int))
    return Slab(0.0, h, np.array([True, True]), np.array(rc), np.array(ro), OIL, SEG,
                np.array(w_oil), np.zeros(2), *iv)


CENTERS = np.array([[0.0, 0.0], [0.09, 0.0]])


def test_two_overlapping_cavities_have_the_union_area_and_the_radical_split():
    r1, r2, t = 0.06, 0.05, 0.006
    h = 0.1
    # weights = squared cavity radii: the oil split is the radical axis of the circles
    res = analyse([_slab([r1, r2], [r1 + t, r2 + t], [r1**2, r2**2], h)], CENTERS)
    d = 0.09
    union = math.pi * (r1**2 + r2**2) - _lens(r1, r2, d)
    assert res.space_volume[1] + res.space_volume[2] == pytest.approx(union * h, rel=1e-9)
    t1 = (d * d + r1 * r1 - r2 * r2) / (2 * d)  # chord of the two circles
    assert res.space_volume[1] == pytest.approx((math.pi * r1**2 - _segment(r1, t1)) * h,
                                                rel=1e-9)
    outer = math.pi * ((r1 + t) ** 2 + (r2 + t) ** 2) - _lens(r1 + t, r2 + t, d)
    assert res.space_volume[3] + res.space_volume[4] == pytest.approx((outer - union) * h,
                                                                      rel=1e-9)
    # the oil-oil interface is the common chord (length 2 sqrt(r1^2 - t1^2)) times h
    lat = res.lateral
    oo = lat[(lat.a.isin([1, 2])) & (lat.b.isin([1, 2]))].area_m2.sum()
    assert oo == pytest.approx(2 * math.sqrt(r1**2 - t1**2) * h, rel=1e-7)


def test_annulus_contacts_and_end_faces():
    r1, r2, rs, h = 0.03, 0.03, 0.01, 0.05
    res = analyse([_slab([r1, r2], [r1 + 0.005, r2 + 0.005], [0.0, 0.0], h, shaft=rs)],
                  np.array([[0.0, 0.0], [0.2, 0.0]]))
    lat, ax = res.lateral, res.axial
    shaft_oil = lat[(lat.a == 5) & (lat.b == 1)].area_m2.sum()
    assert shaft_oil == pytest.approx(2 * math.pi * rs * h, rel=1e-12)
    ends = ax[((ax.a == 5) & (ax.b == AMBIENT)) | ((ax.a == AMBIENT) & (ax.b == 5))]
    assert ends.area_m2.sum() == pytest.approx(2 * math.pi * rs**2, rel=1e-12)
    assert res.elem_space_volume[(5, 1)] == pytest.approx(math.pi * rs**2 * h, rel=1e-12)
    # the housing ring towards ambient: lateral cylinder and two end annuli
    amb = lat[(lat.a == 3) & (lat.b == AMBIENT)].area_m2.sum()
    assert amb == pytest.approx(2 * math.pi * (r1 + 0.005) * h, rel=1e-12)


def test_classify_prefers_elements_then_oil_then_housing():
    slab = _slab([0.06, 0.05], [0.066, 0.056], [0.0, 0.0], shaft=0.01)
    pts = np.array([[0.0, 0.0], [0.03, 0.0], [-0.063, 0.0], [-0.2, 0.0]])
    prim, space, elem = classify(slab, CENTERS, pts)
    assert prim.tolist() == [5, 1, 3, AMBIENT]
    assert space.tolist() == [1, 1, 3, AMBIENT]
    assert elem[:, 0].tolist() == [5, -1, -1, -1]


def test_ratio_rule_and_pitch_point_planes():
    c1, c2 = np.array([0.0, 0.0]), np.array([0.15, 0.0])
    r1, r2 = 0.06, 0.11
    w = segment_weights(np.array([c1, c2]), np.array([r1, r2]), np.array([[0, 1], [0, 1.0]]))
    n, s = radical_line(c1, c2, w[0], w[1])
    # balance-volume rule: the plane divides the centre line in the ratio of the radii
    assert s == pytest.approx(0.15 * r1 / (r1 + r2))
    assert n.tolist() == [1.0, 0.0]
    # pitch radii 0.05 / 0.10: the radical axis of the pitch circles is at the pitch point
    wp = fit_weights(2, [(0, 1, 0.05**2 - 0.10**2)])
    assert radical_line(c1, c2, wp[0], wp[1])[1] == pytest.approx(0.05)


def _analyse_slab_by_slab(slabs, centers):
    """Volumes, lateral and axial contact rows, one slab and one slab plane at a time."""
    from thermal_core.geometry.arrangement import curves, orientation, pieces
    from thermal_core.geometry.tolerance import tol

    origin = centers.mean(axis=0)
    vol, lat, ax = {}, [], []

    def probe(circ, lines):
        pc = pieces(centers, circ, lines, origin)
        return pc, (pc["mid"] - tol.probe * pc["n"], pc["mid"] + tol.probe * pc["n"])

    def codes(pc, rows_m, rows_p):
        uniq, inv = np.unique(np.vstack([rows_m, rows_p]), axis=0, return_inverse=True)
        cm, cp = inv.ravel()[:len(rows_m)], inv.ravel()[len(rows_m):]
        d = cm != cp
        return uniq, np.bincount(cm[d], 0.5 * pc["G0"][d], minlength=len(uniq)) - \
            np.bincount(cp[d], 0.5 * pc["G0"][d], minlength=len(uniq))

    cs = [curves(s, centers) for s in slabs]
    for s, (circ, lines) in zip(slabs, cs, strict=True):
        pc, (pm, pp) = probe(circ, lines)
        m, p = classify(s, centers, pm), classify(s, centers, pp)
        uniq, area = codes(pc, np.column_stack([*m[:2], m[2]]),
                           np.column_stack([*p[:2], p[2]]))
        for row, a in zip(uniq, area, strict=True):
            if abs(a) >= tol.area and row[1] != AMBIENT:
                vol[int(row[1])] = vol.get(int(row[1]), 0.0) + a * s.h
        dp = m[0] != p[0]
        lat += list(zip(m[0][dp], p[0][dp], pc["L"][dp] * s.h, orientation(pc["n"][dp]),
                        strict=True))
    ends = [None, *slabs, None]
    sets = [(set(), set()), *cs, (set(), set())]
    for k in range(len(slabs) + 1):
        (c0, l0), (c1, l1) = sets[k], sets[k + 1]
        pc, (pm, pp) = probe(c0 | c1, l0 | l1)
        sides = [np.column_stack([classify(ends[k], centers, q)[0],
                                  classify(ends[k + 1], centers, q)[0],
                                  classify(ends[k], centers, q)[1],
                                  classify(ends[k + 1], centers, q)[1]]) for q in (pm, pp)]
        uniq, area = codes(pc, *sides)
        ax += [(*u[:2], a) for u, a in zip(uniq, area, strict=True)
               if abs(a) > tol.area and u[0] != u[1]]
    return vol, lat, ax


@pytest.mark.parametrize("name", ["paper_example", "vw_id3"])
def test_analyse_equals_the_slab_by_slab_arrangement(name):
    from thermal_core.gearbox import load_gearbox
    from thermal_core.geometry import build_geometry

    geo = build_geometry(load_gearbox(name))
    res = analyse(geo.slabs, geo.centers)
    vol, lat, ax = _analyse_slab_by_slab(geo.slabs, geo.centers)
    assert list(res.space_volume) == list(vol)
    assert [float(v) for v in res.space_volume.values()] == [float(v) for v in vol.values()]
    mine = res.lateral[["a", "b", "area_m2", "orient_a"]].itertuples(index=False, name=None)
    assert [tuple(map(float, r)) for r in mine] == [tuple(map(float, r)) for r in lat]
    mine = res.axial[["a", "b", "area_m2"]].itertuples(index=False, name=None)
    assert [tuple(map(float, r)) for r in mine] == [tuple(map(float, r)) for r in ax]
