"""Boundary nodes of ``[boundaries]``: config, network topology, conductances (closed form)."""

from __future__ import annotations

import copy
import math
from dataclasses import replace

import numpy as np
import pytest
from scipy.optimize import brentq

from thermal_core.config_loader import load_config, parse_config
from thermal_core.correlations.fin import G_fin_prescribed_tip
from thermal_core.errors import ConfigError
from thermal_core.gearbox import build_gearbox, load_gearbox
from thermal_core.model import GearboxModel
from thermal_core.network.boundaries import end_wall_area
from thermal_core.network.types import ConnectionType as CT
from thermal_core.network.types import type_of
from thermal_core.state import operating_state, single_step


def _raw(name: str) -> dict:
    return copy.deepcopy(load_config(name).raw)


def _model(boundaries: dict, base: str = "vw_id3_contour") -> GearboxModel:
    data = _raw(base)
    data.pop("boundaries", None)
    data["boundaries"] = boundaries
    return GearboxModel(build_gearbox(parse_config(data, name=base)))


@pytest.fixture(scope="module")
def base():
    return GearboxModel("vw_id3_contour")


@pytest.fixture(scope="module")
def bench():
    return GearboxModel("vw_id3_bench")


def _G(model, speed_rpm=3000.0, temp_C=60.0):
    st = operating_state(model, single_step(speed_rpm, 100.0), temp_C)
    return st.conductance_W_per_K[0], st


def _link(net, type_id):
    idx = np.flatnonzero(net.links["type_id"].to_numpy() == int(type_id))
    return idx, net.links.iloc[idx]


def test_fin_prescribed_tip_matches_bergman_case_c():
    """Bergman et al. Table 3.4 case C: q_b = M (cosh mL - theta_L/theta_b)/sinh mL."""
    h, P, k, A, L = 80.0, np.pi * 0.04, 42.0, np.pi * 0.02**2, 0.15
    m = math.sqrt(h * P / (k * A))
    M = math.sqrt(h * P * k * A)
    gbt, gba = G_fin_prescribed_tip(h, P, k, A, L)
    for th_b, th_l in ((30.0, 10.0), (30.0, -5.0), (10.0, 40.0)):
        q_b = M * (th_b * math.cosh(m * L) - th_l) / math.sinh(m * L)
        assert gbt * (th_b - th_l) + gba * th_b == pytest.approx(q_b, rel=1e-12)
    # limits: still air -> plane-wall conduction kA/L and half the surface h P L / 2
    g0, a0 = G_fin_prescribed_tip(1e-14, P, k, A, L)
    assert g0 == pytest.approx(k * A / L, rel=1e-9)
    assert a0 == pytest.approx(1e-14 * P * L / 2, rel=1e-6)
    # long fin: no overflow, base-ambient -> infinite fin sqrt(hPkA)
    g_long, a_long = G_fin_prescribed_tip(h, P, k, A, 100.0)
    assert g_long == 0.0 or g_long < 1e-100
    assert a_long == pytest.approx(M, rel=1e-12)


def test_boundary_types_are_typed_by_roles():
    assert type_of("shaft_segment", "drive_coupling") is CT.SHAFT_COUPLING
    assert type_of("drive_machine", "drive_coupling") is CT.COUPLING_MACHINE
    assert type_of("ambient", "drive_coupling") is CT.COUPLING_AMBIENT
    assert type_of("shaft_segment", "external") is CT.SHAFT_EXTERNAL
    assert type_of("housing_segment", "mounting") is CT.HOUSING_MOUNTING
    assert type_of("mounting", "ambient") is CT.MOUNTING_AMBIENT
    assert type_of("shaft_segment", "ambient") is CT.SHAFT_AMBIENT  # unchanged


def test_without_boundaries_the_network_is_unchanged(base):
    """An explicit ``kind = "none"`` section gives today's tables, no fixed node."""
    m = _model({"input_shaft": {"kind": "none"}, "mounting_flange": {"kind": "none"}})
    assert m.network.nodes.equals(base.network.nodes)
    assert m.network.links.equals(base.network.links)
    assert np.isnan(m.network.fixed_C).all()
    G0, _ = _G(base)
    G1, _ = _G(m)
    np.testing.assert_array_equal(G0, G1)


def test_bench_adds_nodes_and_replaces_the_shaft_fin(base, bench):
    nb, n0 = bench.network, base.network
    assert nb.names[:n0.n] == n0.names
    assert nb.names[n0.n:] == ("drive_coupling", "drive_machine", "mounting_plate")
    fixed = dict(zip(nb.names, nb.fixed_C, strict=True))
    assert fixed["drive_machine"] == pytest.approx(45.0)
    assert np.isnan(fixed["drive_coupling"]) and np.isnan(fixed["mounting_plate"])
    fins = nb.links[nb.links["type_id"] == int(CT.SHAFT_AMBIENT)]
    assert "input.s1" not in set(fins["name_a"])          # the hub encloses the stub
    assert "input.s8" in set(fins["name_a"])
    comp = {nb.names[i] for i in nb.component_nodes}
    assert not comp & {"drive_coupling", "drive_machine", "mounting_plate"}
    # the coupling's heat capacity: a steel cylinder 40 mm x 150 mm
    cap = dict(zip(nb.names, nb.solid_capacity, strict=True))
    assert cap["drive_coupling"] == pytest.approx(7850 * np.pi * 0.02**2 * 0.15 * 460, rel=1e-9)
    assert cap["mounting_plate"] == pytest.approx(15.0 * 460.0)


def test_contact_conductances_closed_form(base, bench):
    """25: h_c x the stub's surface; 29: h_c x fraction x the end wall's face."""
    G, _ = _G(bench)
    idx, rows = _link(bench.network, CT.SHAFT_COUPLING)
    stub = base.geometry.contacts
    stub_area = float(stub.loc[(stub["node_a"] == "input.s1") & (stub["role_b"] == "ambient"),
                               "area_m2"].iloc[0])
    assert G[idx[0]] == pytest.approx(3000.0 * stub_area, rel=1e-12)
    idx, rows = _link(bench.network, CT.HOUSING_MOUNTING)
    assert list(rows["name_a"]) == ["H1,1", "H2,1", "H3,1"]
    segs = {s.name: s for s in bench.geometry.segments}
    for i, name in zip(idx, rows["name_a"], strict=True):
        wall = end_wall_area(bench.geometry, segs[name], "y_min")
        assert G[i] == pytest.approx(2000.0 * 0.5 * wall, rel=1e-12)
    # H1,1's end wall: the housing annulus around the seal S1 (r 22.5 .. 27.5 mm)
    assert end_wall_area(bench.geometry, segs["H1,1"], "y_min") == pytest.approx(
        np.pi * (0.0275**2 - 0.0225**2), rel=1e-12)


def test_end_wall_area_is_the_triangulated_solid_face(bench):
    """The exact planar area agrees with the face of the segment's mesh on both ends of
    every segment to the mesh's polygon error."""
    geo = bench.geometry
    for seg in geo.segments:
        mesh = seg.mesh()
        ny, yc = mesh.face_normals[:, 1], mesh.triangles_center[:, 1]
        low = (ny < -0.99) & (yc < mesh.bounds[0][1] + 1e-6)
        high = (ny > 0.99) & (yc > mesh.bounds[1][1] - 1e-6)
        for side, sel in (("y_min", low), ("y_max", high)):
            assert end_wall_area(geo, seg, side) == pytest.approx(
                float(mesh.area_faces[sel].sum()), rel=1e-4), (seg.name, side)


def test_covered_end_wall_no_longer_convects(base, bench):
    def vertical(net, seg):
        lk = net.links
        sel = ((lk["name_a"] == seg) & (lk["type_id"] == int(CT.HOUSING_AMBIENT)))
        return lk.loc[sel, "area_m2"].max()
    segs = {s.name: s for s in bench.geometry.segments}
    covered = 0.5 * end_wall_area(bench.geometry, segs["H1,1"], "y_min")
    assert vertical(bench.network, "H1,1") == pytest.approx(
        vertical(base.network, "H1,1") - covered, rel=1e-12)


def test_coupling_fin_still_is_conduction_through_a_steel_bar(bench):
    """At standstill the base-tip link is a little below plane-wall conduction kA/L; in any
    state 26 and 27 are the pi network of one fin (Bergman et al. Table 3.4 case C)."""
    G, st = _G(bench, speed_rpm=0.0, temp_C=24.0)
    i26 = _link(bench.network, CT.COUPLING_MACHINE)[0][0]
    i27 = _link(bench.network, CT.COUPLING_AMBIENT)[0][0]
    kA_L = 42.0 * np.pi * 0.02**2 / 0.15
    assert 0.8 * kA_L < G[i26] < kA_L        # h > 0 always draws some heat off the bar
    # recover h from the base-ambient link and check the base-tip link against case C
    lt = bench.network.link_table
    P, A, L = np.pi * 0.04, np.pi * 0.02**2, 0.15
    for speed in (0.0, 3000.0, 12000.0):
        G, _ = _G(bench, speed_rpm=speed)
        g27 = float(G[i27])
        h = brentq(lambda h, g=g27: G_fin_prescribed_tip(h, P, 42.0, A, L)[1] - g, 1e-6, 1e4)
        assert G[i26] == pytest.approx(float(G_fin_prescribed_tip(h, P, 42.0, A, L)[0]),
                                       rel=1e-9)
        assert lt.surface_emissivity[i27] == 0.3
    assert _G(bench, speed_rpm=12000.0)[0][i27] > 3 * _G(bench, speed_rpm=0.0)[0][i27]


def test_plate_to_ambient_is_a_vertical_plate(bench):
    from thermal_core.correlations.free_convection import h_free_housing_face
    from thermal_core.correlations.radiation import h_rad_linearised

    G, _ = _G(bench, temp_C=60.0)
    i30 = _link(bench.network, CT.MOUNTING_AMBIENT)[0][0]
    Ts, Ta = np.array([[333.15]]), np.array([[297.15]])
    h = h_free_housing_face("vertical", np.array([0.4]), Ts, Ta) + h_rad_linearised(0.8, Ts, Ta)
    assert G[i30] == pytest.approx(float(h[0, 0]) * 0.3, rel=1e-12)


@pytest.mark.parametrize("kind", ["fixed_temperature", "node"])
def test_fixed_temperature_and_node_kinds(kind):
    sec = {"kind": kind, "temperature_C": 65.0, "conductance_W_per_K": 2.5}
    if kind == "node":
        sec["node"] = "emotor.rotor"
    m = _model({"input_shaft": sec})
    name = "emotor.rotor" if kind == "node" else "input_shaft_boundary"
    net = m.network
    assert net.names[-1] == name and net.fixed_C[-1] == 65.0
    G, st = _G(m)
    i = _link(net, CT.SHAFT_EXTERNAL)[0]
    assert list(net.links.iloc[i]["name_a"]) == ["input.s1"]
    assert G[i[0]] == 2.5
    assert st.T_C[0, -1] == 65.0                # the state takes the prescribed value


def test_motor_housing_is_prescribed(bench):
    m = _model({"mounting_flange": {"kind": "motor_housing", "temperature_C": 70.0,
                                    "h_contact_W_per_m2K": 2000.0,
                                    "segments": ["H1,1", "H2,1"]}})
    net = m.network
    assert net.names[-1] == "motor_housing" and net.fixed_C[-1] == 70.0
    _, rows = _link(net, CT.HOUSING_MOUNTING)
    assert list(rows["name_a"]) == ["H1,1", "H2,1"]
    assert not (net.links["type_id"] == int(CT.MOUNTING_AMBIENT)).any()


def test_unknown_flange_segment_names_the_key():
    with pytest.raises(ConfigError, match=r"boundaries\.mounting_flange\.segments = 'H9,9'"):
        _model({"mounting_flange": {"kind": "motor_housing", "temperature_C": 70.0,
                                    "h_contact_W_per_m2K": 2000.0, "segments": ["H9,9"]}})


def test_node_name_must_be_new():
    with pytest.raises(ConfigError, match=r"boundaries\.input_shaft\.node = 'H1,1'"):
        _model({"input_shaft": {"kind": "node", "node": "H1,1", "temperature_C": 60.0,
                                "conductance_W_per_K": 1.0}})


def test_end_side_follows_the_input_seal():
    gb = load_gearbox("vw_id3_bench")
    from thermal_core.network.boundaries import input_side

    assert input_side(gb.config) == "y_min"
    moved = replace(gb.config, seals=tuple(replace(s, y=0.150) if s.name == "S1" else s
                                           for s in gb.config.seals))
    assert input_side(moved) == "y_max"
    assert input_side(gb.config, "y_max") == "y_max"
