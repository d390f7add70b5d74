"""Contact table (paper Fig. 9, Table 2 connection types) with analytic contact areas."""

from __future__ import annotations

import math

import numpy as np
import pytest

from thermal_core.config_loader import shipped_configs
from thermal_core.gearbox import load_gearbox
from thermal_core.geometry import build_geometry
from thermal_core.geometry.contacts import ALLOWED_PAIRS, rolling_elements
from thermal_core.geometry.elements import BEARING_RING_FRACTION, flank_area


@pytest.fixture(scope="module")
def vw():
    return build_geometry(load_gearbox("vw_id3"))


@pytest.fixture(scope="module", params=shipped_configs())
def geo(request):
    return build_geometry(load_gearbox(request.param))


def _area(geo, a, b):
    c = geo.contacts
    sel = ((c.node_a == a) & (c.node_b == b)) | ((c.node_a == b) & (c.node_b == a))
    return float(c.loc[sel, "area_m2"].sum())


def test_every_required_connection_type_is_found(vw):
    found = set(zip(vw.contacts.role_a, vw.contacts.role_b, strict=True))
    assert found == set(ALLOWED_PAIRS)


def test_table_rows_are_unique_and_typed(geo):
    c = geo.contacts
    assert not c.duplicated(["node_a", "node_b", "orientation"]).any()
    assert (c.area_m2 > 0).all()
    assert set(zip(c.role_a, c.role_b, strict=True)) <= set(ALLOWED_PAIRS)
    amb = (c.kind_b == "ambient").to_numpy()
    assert np.isnan(c.distance_m[amb]).all() and (c.distance_m[~amb] >= 0).all()
    assert set(c.orientation[c.kind_a == "housing_segment"][amb[c.kind_a == "housing_segment"]]
               ) <= {"vertical", "up", "down"}


def test_fitted_joints_have_the_cylinder_areas(vw):
    cfg = vw.gearbox.config
    b1 = cfg.element("B1")
    assert _area(vw, "B1.inner_ring", "input.s4") == pytest.approx(math.pi * b1.d * b1.B)
    s1 = cfg.element("S1")
    assert _area(vw, "S1", "input.s2") == pytest.approx(math.pi * s1.diameter * s1.width)
    g3 = cfg.element("G3")
    assert _area(vw, "G3.body", "centre.s4") == pytest.approx(math.pi * 0.040 * g3.face_width)
    # B4 sits at the end of group 2's housing: its whole outer cylinder is in segment 2,4
    b4 = cfg.element("B4")
    assert _area(vw, "B4.outer_ring", "H2,4") == pytest.approx(math.pi * b4.D * b4.B)
    # the raceways: rollers annulus between the rings
    h = (b4.D - b4.d) / 2
    r_ir = b4.d / 2 + BEARING_RING_FRACTION * h
    assert _area(vw, "B4.rollers", "B4.inner_ring") == pytest.approx(2 * math.pi * r_ir * b4.B)


def test_shaft_contacts(vw):
    # step between centre.s3 (d 35) and centre.s4 (d 40): the smaller cross-section
    assert _area(vw, "centre.s3", "centre.s4") == pytest.approx(math.pi * 0.0175**2)
    # protruding end centre.s1 (y 10..14 mm, d 35): cylinder + end face to ambient
    row = vw.contacts[vw.contacts.node_a == "centre.s1"]
    row = row[row.kind_b == "ambient"].iloc[0]
    assert row.area_m2 == pytest.approx(2 * math.pi * 0.0175 * 0.004 + math.pi * 0.0175**2)
    assert row.fin_length_m == pytest.approx(0.004)
    assert row.perimeter_m == pytest.approx(math.pi * 0.035)


def test_gear_flank_contacts(vw):
    for st in vw.gearbox.stages:
        for gear in (st.pinion, st.wheel):
            info = vw.elements[gear.name].info
            a_fl = flank_area(gear.teeth, info["h"], gear.face_width, info["alpha_n"],
                              info["beta"])
            assert _area(vw, f"{gear.name}.flank", f"{gear.name}.tooth") == pytest.approx(a_fl)
            to_oil = vw.contacts[(vw.contacts.node_a == f"{gear.name}.flank")
                                 & (vw.contacts.kind_b == "oil_space")].area_m2.sum()
            assert to_oil == pytest.approx(a_fl)
        g = st.geometry
        assert _area(vw, f"{st.pinion.name}.flank", f"{st.wheel.name}.flank") == pytest.approx(
            g.b * g.g_alpha / math.cos(g.beta_b))


def test_housing_surface_is_fully_accounted_for(geo):
    """Mesh area of the merged housing = its contacts with everything but itself."""
    c, d = geo.contacts, geo.dropped_contacts
    seg = {s.name for s in geo.segments}
    own = c.kind_a.eq("housing_segment") & c.kind_b.eq("housing_segment")
    touching = c[~own & (c.node_a.isin(seg) | c.node_b.isin(seg))].area_m2.sum()
    touching += d[d.node_a.isin(seg) | d.node_b.isin(seg)].area_m2.sum()
    # the lumped areas of bosses, flange and ribs are no faces of the solid
    lumped = sum(sum(f["areas"].values()) for f in geo.features.values())
    assert touching - lumped == pytest.approx(geo.housing.mesh.area, rel=5e-3)
    assert geo.housing.outer_area + geo.housing.inner_area <= touching * (1 + 1e-9)


def test_ambient_area_by_orientation_adds_up(geo):
    c = geo.contacts
    amb = c[(c.kind_a == "housing_segment") & (c.kind_b == "ambient")]
    assert amb.area_m2.sum() == pytest.approx(geo.housing.outer_area)
    assert amb.area_m2.sum() == pytest.approx(sum(s.outer_area for s in geo.segments))
    assert (amb.characteristic_length_m > 0).all()


def test_rolling_element_estimate_of_a_6206():
    # 6206: 9 balls of 9.525 mm (catalogue); the rule of thumb gives 9 balls of 9.6 mm
    r = rolling_elements("deep_groove_ball", 0.030, 0.062, 0.016)
    assert r["n"] == 9
    assert r["d_w"] == pytest.approx(9.6e-3)
    assert r["surface"] == pytest.approx(9 * math.pi * 9.6e-3**2)


def _raw_pairs_by_groupby(arrangement, registry):
    """The raw pairs as one pandas groupby of the concatenated contact pieces."""
    import pandas as pd

    from thermal_core.geometry.contacts import ORIENTATIONS
    from thermal_core.geometry.tolerance import tol

    lat = arrangement.lateral.assign(mode="lateral")
    ax = arrangement.axial.assign(mode="axial", orient_a=0)
    ax = ax.assign(y0=ax["y"], y1=ax["y"])
    raw = pd.concat([lat, ax.drop(columns="y")], ignore_index=True)
    raw = raw[raw["area_m2"] > tol.area].copy()
    kinds = np.array([n.kind for n in registry.nodes])
    ka, kb = kinds[raw["a"].to_numpy()], kinds[raw["b"].to_numpy()]
    o = raw["orient_a"].to_numpy().astype(int)
    ha = (ka == "housing_segment") & (kb == "ambient")
    ah = (ka == "ambient") & (kb == "housing_segment")
    code = np.where(ha, o, np.where(ah, np.array([0, 2, 1])[o], -1))
    code = np.where((raw["mode"].to_numpy() == "axial") & (ha | ah), 0, code)
    raw["orientation"] = np.array(["", *ORIENTATIONS])[code + 1]
    swap = raw["a"].to_numpy() > raw["b"].to_numpy()
    for x, y in (("a", "b"), ("sa", "sb")):
        xa, ya = raw[x].to_numpy().copy(), raw[y].to_numpy().copy()
        raw[x], raw[y] = np.where(swap, ya, xa), np.where(swap, xa, ya)
    g = raw.groupby(["a", "b", "sa", "sb", "orientation", "mode"], sort=False)
    return g.agg(area_m2=("area_m2", "sum"), zmin=("zmin", "min"), zmax=("zmax", "max"),
                 xmin=("xmin", "min"), xmax=("xmax", "max"), y0=("y0", "min"),
                 y1=("y1", "max")).reset_index()


def test_raw_pairs_equal_one_groupby_of_the_pieces(geo):
    from thermal_core.geometry.contacts import _raw_pairs

    mine = _raw_pairs(geo.arrangement, geo.registry)
    ref = _raw_pairs_by_groupby(geo.arrangement, geo.registry)
    assert list(mine) == list(ref.columns)
    for c in ref.columns:
        assert mine[c].tolist() == ref[c].tolist(), c  # bitwise, in the same order


def test_contacts_by_node_is_every_row_from_both_sides(geo):
    """All columns by default (as the row-by-row construction), a subset with ``columns``."""
    from thermal_core.geometry.contacts import contacts_by_node

    table = geo.contacts
    want: dict[str, list[dict]] = {}
    for r in table.to_dict("records"):
        for me, you in (("a", "b"), ("b", "a")):
            want.setdefault(r[f"node_{me}"], []).append(dict(
                r, other=r[f"node_{you}"], other_kind=r[f"kind_{you}"],
                other_role=r[f"role_{you}"], other_body=r[f"body_{you}"]))
    got = contacts_by_node(table)
    assert list(got) == list(want)
    for node, rows in want.items():
        assert len(got[node]) == len(rows)
        for g, w in zip(got[node], rows, strict=True):
            assert list(g) == list(w)
            assert all(g[k] == w[k] or (g[k] != g[k] and w[k] != w[k]) for k in w)
    sub = contacts_by_node(table, ("area_m2",))
    keys = ("area_m2", "other", "other_kind", "other_role", "other_body")
    assert {n: [{k: d[k] for k in keys} for d in v] for n, v in got.items()} == sub


def test_row_columns_equal_a_dataframe_of_the_rows():
    """Key order of first appearance, NaN for missing values, the values pandas reads."""
    import pandas as pd

    from thermal_core.geometry.contacts import _columns

    rows = [{"a": 3, "b": 7, "orientation": "", "area_m2": 0.5},
            {"a": 1, "b": 2, "orientation": "up", "area_m2": 1e-9, "zmin": -0.1,
             "zmax": 0.2},
            {"a": 4, "b": 5, "orientation": "vertical", "area_m2": 2.0, "zmin": 0.0,
             "zmax": 0.3}]
    mine, ref = _columns(rows), pd.DataFrame(rows)
    assert list(mine) == list(ref.columns)
    for c in ref.columns:
        got, want = mine[c].tolist(), ref[c].tolist()
        assert [type(x) for x in got] == [type(x) for x in want], c
        assert all(x == y or (x != x and y != y) for x, y in zip(got, want, strict=True)), c
