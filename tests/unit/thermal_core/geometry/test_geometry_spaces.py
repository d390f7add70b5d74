"""Oil-air subspaces (paper Fig. 7), housing segments (Fig. 8) and the oil sump."""

from __future__ import annotations

import math

import numpy as np
import pytest

from thermal_core.config_loader import shipped_configs
from thermal_core.gearbox import load_gearbox
from thermal_core.geometry import build_geometry
from thermal_core.geometry.arrangement import Slab
from thermal_core.geometry.sump import OilSump, free_width, free_widths, union_length


@pytest.fixture(scope="module", params=shipped_configs())
def geo(request):
    return build_geometry(load_gearbox(request.param))


@pytest.fixture(scope="module")
def vw():
    return build_geometry(load_gearbox("vw_id3_contour"))


@pytest.fixture(scope="module")
def paper():
    return build_geometry(load_gearbox("paper_example"))


def _element_volume_inside(geo) -> float:
    return sum(b.volume for b in geo.elements
               if b.kind != "shaft_segment" or b.info["inside_housing"])


def test_segment_volumes_sum_to_the_housing_volume(geo):
    assert sum(s.volume for s in geo.segments) == pytest.approx(geo.housing.mesh.volume,
                                                               rel=5e-3)
    # the wall's mass (without the lumped bosses, flange and ribs)
    wall = sum(s.mass * s.volume / (s.volume + s.feature_volume) for s in geo.segments)
    assert wall == pytest.approx(geo.housing.volume * 2650.0, rel=0.05)  # cast Al-Si: 2.6-2.75 t/m3


def test_free_volumes_sum_to_cavity_minus_elements(geo):
    free = sum(o.free_volume for o in geo.oil_spaces)
    assert free == pytest.approx(geo.cavity.mesh.volume - _element_volume_inside(geo), rel=1e-2)
    assert all(o.free_volume > 0 for o in geo.oil_spaces)
    assert sum(o.volume for o in geo.oil_spaces) <= geo.cavity.volume * (1 + 1e-9)


def test_paper_example_has_two_groups_and_paper_names(paper):
    assert len(paper.profiles) == 2
    names = {s.name for s in paper.segments}
    assert names == {f"H{g},{k}" for g in (1, 2) for k in range(1, 7)}
    assert {s.group for s in paper.segments} == {1, 2}
    assert paper.segment("1,4").components == ("G1",)
    assert paper.segment("2,3").components == ("G2",)
    assert paper.oil_space_grid.shape == (2, 6, 1)
    o = paper.oil_space_grid[0, 3, 0]
    assert o.name == "O1,4" and o.index == (1, 4, 1) and "G1" in o.bounding_elements


def test_vw_id3_sensor_segments_hold_a_bearing_of_centre_and_output_shaft(vw):
    assert len(vw.profiles) == 3
    s24, s33 = vw.segment("2,4"), vw.segment("3,3")
    assert "B4" in s24.holds and vw.gearbox.element("B4").shaft == "centre"
    assert "B5" in s33.holds and vw.gearbox.element("B5").shaft == "output"
    # the bearing sits in the segment over its whole width
    b4 = vw.gearbox.element("B4")
    assert s24.y0 <= b4.y and b4.y_end <= s24.y1
    assert s24.held["B4.outer_ring"] >= 2 * math.pi * b4.D / 2 * b4.B * (1 - 1e-6)


def test_segment_meshes_are_watertight_and_add_up(paper):
    vols = []
    for s in paper.segments:
        m = s.mesh()
        assert m.is_watertight, s.name
        assert m.volume == pytest.approx(s.volume, rel=5e-3), s.name
        vols.append(m.volume)
    assert sum(vols) == pytest.approx(paper.housing.mesh.volume, rel=5e-3)


def test_segment_areas_are_consistent(geo):
    for s in geo.segments:
        assert s.outer_area == pytest.approx(sum(s.outer_areas.values()))
        for k, a in s.outer_areas.items():
            if a > 0:
                assert s.characteristic_lengths[k] > 0
        for other, a in s.neighbour_areas.items():
            assert geo.segment(other).neighbour_areas[s.name] == pytest.approx(a)


def test_oil_space_interfaces_are_symmetric(geo):
    names = {o.name for o in geo.oil_spaces}
    for o in geo.oil_spaces:
        assert o.z_min <= o.centroid[2] <= o.z_max
        for other, a in o.interfaces.items():
            assert other in names
            assert geo.oil_space(other).interfaces[o.name] == pytest.approx(a)


def test_oil_level_and_immersion(vw):
    v_free = vw.cavity.free_volume
    z0 = min(c[1] - p.r_max for c, p in zip(vw.centers, vw.profiles.values(), strict=True))
    assert vw.oil_level_z(0.0) == pytest.approx(z0)
    levels = [vw.oil_level_z(f * v_free) for f in (0.1, 0.3, 0.6, 1.0)]
    assert np.all(np.diff(levels) > 0)
    v = vw.gearbox.config.oil_volume
    z = vw.oil_level_z(v)
    assert vw.sump.free_volume_below(z) == pytest.approx(v, rel=1e-6)
    g4 = vw.elements["G4"]
    assert vw.immersion_depth("G4", v) == pytest.approx(z - (g4.axis[1] - g4.info["r_a"]))
    assert vw.immersion_depth("G1", v) == 0.0  # the input pinion runs high and dry at rest
    vols = vw.oil_volumes(v)
    assert sum(vols.values()) == pytest.approx(v, rel=1e-9)
    for o in vw.oil_spaces:
        assert (vols[o.name] > 0) == (o.z_min < z)
        assert 0.0 <= o.oil_fraction(v) <= 1.0


def test_union_length_of_intervals():
    a = np.array([[0.0, 1.0, 5.0], [0.0, 2.0, 1.0]])
    b = np.array([[2.0, 3.0, 6.0], [1.0, 1.0, 3.0]])  # second row: [2, 1] is empty
    assert union_length(a, b).tolist() == [4.0, 3.0]


def test_sump_of_a_horizontal_cylinder_matches_the_circular_segment():
    """One disc of radius R, length h: V(z) = h (R^2 acos(1 - d/R) - (R - d) sqrt(2 R d - d^2))."""
    R, h = 0.1, 0.2
    z = np.array([-0.05, 0.0, 0.07])
    assert free_width(z, np.array([[0.0, 0.0, R]]), np.zeros((0, 5))) == pytest.approx(
        2 * np.sqrt(R**2 - z**2))
    slab = Slab(0.0, h, np.array([True]), np.array([R]), np.array([R + 0.01]),
                np.array([1]), np.array([2]), np.zeros(1), np.zeros(1),
                np.zeros(0, int), np.zeros(0), np.zeros(0), np.zeros(0, int))
    sump = OilSump([slab], np.zeros((1, 2)), {}, math.pi * R**2 * h, {1})
    for d in (0.01, 0.05, 0.1, 0.17):
        v = h * (R**2 * math.acos(1 - d / R) - (R - d) * math.sqrt(2 * R * d - d * d))
        assert sump.oil_level_z(v) == pytest.approx(d - R, abs=2e-4)


def _width_alone(z, s, centers, fills):
    """:func:`free_width` of one slab ``s`` on its own (the reference of :func:`free_widths`)."""
    pres = np.flatnonzero(s.present)
    keep = s.present[s.iv_group]
    ann = np.column_stack([centers[s.iv_group[keep]], s.iv_lo[keep], s.iv_hi[keep],
                           [fills[int(e)] for e in s.iv_id[keep]]]).reshape(-1, 5)
    return free_width(z, np.column_stack([centers[pres], s.rc[pres]]), ann, s.cbox)


def test_free_widths_of_many_slabs_equal_each_slab_alone():
    """Shared layouts, heights outside every disc, a box and a slab without a group."""
    rng = np.random.default_rng(3)
    centers = np.array([[0.0, 0.0], [0.09, 0.02], [0.05, 0.11]])
    fills = {30 + k: float(f) for k, f in enumerate(rng.uniform(0.2, 1.0, 6))}
    slabs = []
    for j in range(8):
        present = np.array([True, j % 2 == 0, j % 3 != 1]) if j != 5 else np.zeros(3, bool)
        rc = np.array([0.06, 0.05, 0.04]) + 0.002 * (j % 3)
        k = j % 4
        box = (0, -0.06, 0.06, -0.09, 0.0) if j in (2, 6) else None
        slabs.append(Slab(0.0, 0.1 + j, present, rc, rc + 0.005, np.arange(10, 13),
                          np.arange(20, 23), np.zeros(3), np.zeros(3),
                          np.arange(k) % 3, np.full(k, 0.01), np.full(k, 0.02 + 0.001 * j),
                          np.arange(30, 30 + k), box, box))
    slabs.append(slabs[0])  # the same layout twice
    z = np.linspace(-0.12, 0.2, 301)  # also heights above and below all discs
    widths = free_widths(z, slabs, centers, fills)
    assert sorted(widths) == [i for i in range(len(slabs)) if i != 5]
    for i, w in widths.items():
        assert np.array_equal(w, _width_alone(z, slabs[i], centers, fills)), i
    low = z < -0.07  # below every disc: only the box has free width
    assert np.all(widths[0][low] == 0.0) and widths[2][low].max() > 0.1


def test_free_widths_with_shared_discs_and_annuli_equal_each_slab_alone():
    """Random slabs sharing disc sets and annuli (up to 12 annuli, a sum long enough to be
    pairwise): the widths from the shared unions and annulus columns are bitwise those of
    :func:`free_width` of every slab alone."""
    rng = np.random.default_rng(11)
    centers = np.array([[0.0, 0.0], [0.08, 0.03], [0.03, 0.1]])
    fills = {40 + k: float(f) for k, f in enumerate(rng.uniform(0.1, 1.0, 12))}
    lo, hi = rng.uniform(0.005, 0.02, 12), rng.uniform(0.021, 0.04, 12)
    slabs = []
    for j in range(30):
        present = rng.random(3) < 0.8
        present[j % 3] = True
        rc = np.array([0.06, 0.05, 0.045]) + 0.003 * rng.integers(0, 2, 3)
        k = int(rng.integers(0, 13))
        ids = rng.choice(12, size=k, replace=False)
        box = (0, -0.05, 0.07, -0.1, -0.01) if rng.random() < 0.3 else None
        slabs.append(Slab(0.0, 0.01, present, rc, rc + 0.005, np.arange(10, 13),
                          np.arange(20, 23), np.zeros(3), np.zeros(3), ids % 3, lo[ids],
                          hi[ids], 40 + ids, box, box))
    z = np.linspace(-0.11, 0.16, 257)
    widths = free_widths(z, slabs, centers, fills)
    for i, w in widths.items():
        assert np.array_equal(w, _width_alone(z, slabs[i], centers, fills)), i


def test_free_volume_below_equals_the_full_table(geo):
    from thermal_core.geometry.sump import free_volume_below

    fills = {i: p.fill for i, p in geo.registry.parts.items()}
    table = OilSump(geo.slabs, geo.centers, fills, None, set())
    zs = np.concatenate([[table.z_bottom - 0.01, table.z_bottom, table.z_top, table.z_top + 1],
                         table.z_table[[1, 17, 600]], np.linspace(table.z_bottom, table.z_top, 7)
                         + 1e-5])
    for z in zs:
        assert free_volume_below(geo.slabs, geo.centers, fills, z) == \
            table.free_volume_below(z), z


def _oil_below_slab_by_slab(sump, level):
    """Free volume below a level per oil space, one slab's arrangement at a time."""
    from thermal_core.geometry.arrangement import classify, curves, pieces
    from thermal_core.geometry.tolerance import tol

    out = {}
    origin = sump.centers.mean(axis=0)
    for s in sump.slabs:
        if not s.present.any():
            continue
        circ, lines = curves(s, sump.centers)
        pc = pieces(sump.centers, circ, set(lines) | {(0.0, 1.0, level)}, origin)
        rows = []
        for p in (pc["mid"] - tol.probe * pc["n"], pc["mid"] + tol.probe * pc["n"]):
            _, space, elem = classify(s, sump.centers, p)
            rows.append(np.column_stack([space, elem, p[:, 1] < level]))
        uniq, inv = np.unique(np.vstack(rows), axis=0, return_inverse=True)
        n = len(pc["L"])
        cm, cp = inv.ravel()[:n], inv.ravel()[n:]
        diff = cm != cp
        area = np.bincount(cm[diff], 0.5 * pc["G0"][diff], minlength=len(uniq))
        area -= np.bincount(cp[diff], 0.5 * pc["G0"][diff], minlength=len(uniq))
        for row, a in zip(uniq, area, strict=True):
            sp = int(row[0])
            if not row[-1] or sp not in sump.oil_ids or abs(a) < tol.area:
                continue
            solid = sum(sump.fills[int(e)] for e in row[1:-1] if e >= 0)
            out[sp] = out.get(sp, 0.0) + (1.0 - solid) * a * s.h
    return out


def test_oil_below_a_level_equals_the_slab_by_slab_arrangement(geo):
    for f in (0.1, 0.5, 0.9):
        level = geo.sump.z_bottom + f * (geo.sump.z_top - geo.sump.z_bottom)
        mine = geo.sump._oil_below(level)
        ref = _oil_below_slab_by_slab(geo.sump, level)
        assert list(mine) == list(ref)
        assert [float(v) for v in mine.values()] == [float(v) for v in ref.values()]
