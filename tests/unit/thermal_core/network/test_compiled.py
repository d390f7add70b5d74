"""Compiled conductance kernels against the numpy correlations they replace.

Random inputs over every branch (laminar and turbulent, faces up, down and vertical, hot and
cold surfaces, zero air speed, zero shaft speed), and evaluate_conductances against the
numpy kernels of G_KERNELS on whole networks. On x86-64 without AVX-512 numpy's pow and
exp are libm's and the kernels agree bit for bit; the assertions allow 1e-12 relative for
numpy builds with SIMD versions of them.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from thermal_core.correlations.bearing_conductance import (
    OMEGA_MIN_SCHAEFER,
    G_bearing_rings_schaefer_1993,
)
from thermal_core.correlations.fin import G_fin_adiabatic_tip
from thermal_core.correlations.forced_convection import (
    h_forced_flat_plate_air,
    h_mixed_convection,
    nu_external_flat_plate,
)
from thermal_core.correlations.free_convection import h_free_housing_face
from thermal_core.correlations.radiation import h_rad_linearised
from thermal_core.correlations.rotating import (
    h_bearing_oil,
    h_rotating_disc_cobb_saunders,
    h_rotating_shaft_kreith,
    h_tooth_flank_mist,
)
from thermal_core.errors import InputError
from thermal_core.gearbox import load_gearbox
from thermal_core.load_case import CycleLoad, StationaryLoad, load_steps
from thermal_core.model import GearboxModel
from thermal_core.network import compiled as K
from thermal_core.network.conductances import (
    G_KERNELS,
    H_MIN_OIL_W_PER_M2K,
    SPLASH_VELOCITY_FACTOR,
    evaluate_conductances,
)
from thermal_core.network.enthalpy import (
    axial_exchange_volume_rate,
    capacity_flows,
    tooth_space_volume_rate,
)
from thermal_core.network.types import ConnectionType
from thermal_core.properties.air import air_properties
from thermal_core.properties.mixture import mist_properties
from thermal_core.state import conductance_state, load_state, operating_state

RTOL = 1e-12
STEPS, LINKS = 64, 40


def _close(a, b):
    np.testing.assert_allclose(a, b, rtol=RTOL, atol=0.0)


def _rng():
    return np.random.default_rng(20261218)


def _omega(rng, n_shafts=3):
    w = rng.uniform(-2000.0, 2000.0, (STEPS, n_shafts))
    w[rng.random((STEPS, n_shafts)) < 0.2] = 0.0  # standstill steps
    return w


def _mist(rng, n_oil=5):
    # from dry air (nu 1.6e-5) to oil (nu 1e-5 .. 1e-4, Pr up to 1e3)
    k = rng.uniform(0.025, 0.15, (STEPS, n_oil))
    nu = 10.0 ** rng.uniform(-6.0, -3.5, (STEPS, n_oil))
    Pr = 10.0 ** rng.uniform(-0.2, 3.0, (STEPS, n_oil))
    return k, nu, Pr


def _oil_links(rng, code, n_shafts=3, n_oil=5, radius=(0.005, 0.2)):
    return dict(code=code, shaft=rng.integers(0, n_shafts, LINKS),
                speed_factor=rng.choice([1.0, 0.5, 0.43, 1.0], LINKS),
                radius=rng.uniform(*radius, LINKS), char_length=rng.uniform(0.002, 0.5, LINKS),
                oil=rng.integers(0, n_oil, LINKS), area=rng.uniform(1e-4, 0.05, LINKS),
                length=rng.uniform(0.01, 0.2, LINKS))


def _run_oil(p, omega, mist, constant=0.332):
    G = np.full((STEPS, LINKS + 3), -1.0)
    col = np.arange(LINKS) + 2  # not the first columns: the kernel writes only its own
    K.oil_side_conductances(G, col, np.full(LINKS, p["code"]), p["shaft"], p["speed_factor"],
                            p["radius"], p["char_length"], p["oil"], p["area"], p["length"],
                            constant, H_MIN_OIL_W_PER_M2K, SPLASH_VELOCITY_FACTOR, omega,
                            *mist)
    assert (G[:, :2] == -1.0).all() and (G[:, -1] == -1.0).all()
    return G[:, col]


def _numpy_oil(p, omega, mist, h_of, bounded=True):
    k, nu, Pr = (f[:, p["oil"]] for f in mist)
    w = np.abs(omega[:, p["shaft"]]) * p["speed_factor"]
    h = h_of(w, w * p["radius"], k, nu, Pr)
    return (np.maximum(h, H_MIN_OIL_W_PER_M2K) if bounded else h) * p["area"]


@pytest.mark.parametrize("code, h_of", [
    (K.OIL_SHAFT, lambda w, u, k, nu, Pr, p: h_rotating_shaft_kreith(w, 2 * p["radius"], k,
                                                                      nu, Pr)),
    (K.OIL_DISC, lambda w, u, k, nu, Pr, p: h_rotating_disc_cobb_saunders(w, p["radius"], k,
                                                                          nu)),
    (K.OIL_FLANK, lambda w, u, k, nu, Pr, p: h_tooth_flank_mist(u, p["char_length"], k, nu,
                                                                Pr)),
    (K.OIL_BEARING, lambda w, u, k, nu, Pr, p: h_bearing_oil(np.maximum(u, 1e-6),
                                                             p["char_length"], k, nu, Pr,
                                                             0.332)),
    (K.OIL_HOUSING, lambda w, u, k, nu, Pr, p: nu_external_flat_plate(
        np.maximum(SPLASH_VELOCITY_FACTOR * u, 1e-6) * p["char_length"] / nu, Pr)
        * k / p["char_length"]),
])
def test_oil_side_kernel_matches_the_numpy_correlations(code, h_of):
    rng = _rng()
    omega, mist = _omega(rng), _mist(rng)
    p = _oil_links(rng, code)
    got = _run_oil(p, omega, mist)
    _close(got, _numpy_oil(p, omega, mist, lambda w, u, k, nu, Pr: h_of(w, u, k, nu, Pr, p)))
    assert (got[omega[:, p["shaft"]] == 0.0] == H_MIN_OIL_W_PER_M2K * np.broadcast_to(
        p["area"], got.shape)[omega[:, p["shaft"]] == 0.0]).all()  # still: the lower bound


def test_oil_side_inputs_cover_laminar_and_turbulent_branches():
    """The random inputs above: disc Re on both sides of 2.4e5, housing plate Re on both
    sides of 5e5 (so both branches of both are compared)."""
    rng = _rng()
    omega, mist = _omega(rng), _mist(rng)
    nu = mist[1]
    for code, Re_of, Re_t in ((K.OIL_DISC, lambda w, p: w * p["radius"] ** 2, 2.4e5),
                              (K.OIL_HOUSING, lambda w, p: SPLASH_VELOCITY_FACTOR * w
                               * p["radius"] * p["char_length"], 5e5)):
        p = _oil_links(rng, code)
        Re = Re_of(np.abs(omega[:, p["shaft"]]) * p["speed_factor"], p) / nu[:, p["oil"]]
        assert (Re < Re_t).any() and (Re > Re_t).any()


def test_bearing_constant_and_oil_oil_conduction():
    rng = _rng()
    omega, mist = _omega(rng), _mist(rng)
    p = _oil_links(rng, K.OIL_BEARING)
    _close(_run_oil(p, omega, mist, constant=0.0332),
           _numpy_oil(p, omega, mist, lambda w, u, k, nu, Pr: h_bearing_oil(
               np.maximum(u, 1e-6), p["char_length"], k, nu, Pr, 0.0332)))
    p = _oil_links(rng, K.OIL_OIL)
    _close(_run_oil(p, omega, mist), mist[0][:, p["oil"]] * p["area"] / p["length"])


def _temperatures(rng, n_nodes=12):
    T_amb = rng.uniform(253.15, 313.15, STEPS)
    T = T_amb[:, None] + rng.uniform(-40.0, 120.0, (STEPS, n_nodes))
    T[:, 0] = T_amb  # a face at the ambient temperature
    return T, T_amb


@pytest.mark.parametrize("face, name", [(0, "vertical"), (1, "up"), (2, "down"),
                                        (3, "cylinder")])
def test_free_face_matches_h_free_housing_face(face, name):
    rng = _rng()
    T, T_amb = _temperatures(rng)
    L = 10.0 ** rng.uniform(-2.5, 0.5, T.shape[1])  # VDI laminar and turbulent Ra f2
    want = h_free_housing_face(name, L, T, T_amb[:, None])
    air = air_properties(0.5 * (T + T_amb[:, None]))
    Ra = 9.80665 * np.abs(T - T_amb[:, None]) * L**3 / (T_amb[:, None] * air.nu**2) * air.Pr
    assert (Ra > 1e6).any() and (Ra < 1e3).any() and (T > T_amb[:, None]).any() and (
        T < T_amb[:, None]).any()  # VDI laminar and turbulent, hot and cold faces
    got = np.array([[K.free_face_h(face, L[j], T[s, j], T_amb[s]) for j in range(T.shape[1])]
                    for s in range(STEPS)])
    _close(got[:, 1:], want[:, 1:])
    assert np.isnan(want[:, 0]).all() == np.isnan(got[:, 0]).all()  # Ts = Ta: Gr = 0


@pytest.mark.parametrize("air", ["still", "some steps", "all steps"])
def test_air_face_kernel_matches_free_forced_and_radiation(air):
    rng = _rng()
    T, T_amb = _temperatures(rng)
    T[:, 0] += 5.0
    n = 3 * T.shape[1]
    node = np.repeat(np.arange(T.shape[1]), 3)  # three faces per node, as the housing's
    face = np.tile([0, 1, 2], T.shape[1])
    L = 10.0 ** rng.uniform(-2.5, 0.5, n)
    eps, area = rng.uniform(0.1, 0.95, n), rng.uniform(0.001, 0.3, n)
    u = {"still": np.zeros(STEPS), "some steps": rng.uniform(0.0, 40.0, STEPS) * (
        rng.random(STEPS) < 0.5), "all steps": rng.uniform(0.5, 60.0, STEPS)}[air]
    forced = bool(np.any(u > 0))
    G = np.empty((STEPS, n))
    K.air_face_conductances(G, np.arange(n), face, L, node, eps, area, T, T_amb, u, forced)
    Ts, Ta = T[:, node], T_amb[:, None] * np.ones((1, n))
    h = np.empty((STEPS, n))
    for code, name in enumerate(("vertical", "up", "down")):
        sel = face == code
        h[:, sel] = h_free_housing_face(name, L[sel], Ts[:, sel], Ta[:, sel])
    if forced:
        h = h_mixed_convection(h, h_forced_flat_plate_air(u[:, None], L, Ts, Ta), "transverse")
        Re = u[:, None] * L / air_properties(0.5 * (Ts + Ta)).nu
        if air == "all steps":
            assert (Re > 5e5).any() and (Re < 5e5).any()  # both plate branches
    _close(G, (h + h_rad_linearised(eps, Ts, Ta)) * area)


def test_rotating_cylinder_kernel_matches_kreith_churchill_chu_and_radiation():
    rng = _rng()
    T, T_amb = _temperatures(rng)
    omega = _omega(rng)
    n = T.shape[1]
    shaft, sf = rng.integers(0, 3, n), rng.choice([1.0, 0.37], n)
    D, eps, node = rng.uniform(0.01, 0.2, n), rng.uniform(0.1, 0.95, n), np.arange(n)
    h = np.empty((STEPS, n))
    K.rotating_cylinder_air_h(h, shaft, sf, D, node, eps, omega, T, T_amb)
    w = np.abs(omega[:, shaft]) * sf
    Ts, Ta = T, T_amb[:, None] * np.ones((1, n))
    air = air_properties(0.5 * (Ts + Ta))
    want = h_mixed_convection(
        h_free_housing_face("cylinder", D, np.maximum(Ts, Ta + 0.1), Ta),
        h_rotating_shaft_kreith(w, D, air.k, air.nu, air.Pr), "transverse"
    ) + h_rad_linearised(eps, Ts, Ta)
    assert (w == 0).any() and (Ts < Ta + 0.1).any() and (Ts > Ta + 0.1).any()
    _close(h, want)
    P, k, L = np.pi * D, 45.0, 0.05
    _close(G_fin_adiabatic_tip(h, P, k, np.pi * (D / 2) ** 2, L),
           G_fin_adiabatic_tip(want, P, k, np.pi * (D / 2) ** 2, L))


def test_ring_kernel_matches_schaefer():
    """Standstill (the 1 rad/s floor) and a negative radicand (clipped to 0) included."""
    rng = _rng()
    omega = _omega(rng)
    n = LINKS
    shaft, Z = rng.integers(0, 3, n), rng.integers(6, 20, n).astype(float)
    D_w, d_i = rng.uniform(0.004, 0.03, n), rng.uniform(0.002, 0.12, n)
    G = np.empty((STEPS, n))
    K.ring_conductances(G, np.arange(n), shaft, Z, D_w, d_i, np.log(D_w), OMEGA_MIN_SCHAEFER,
                        omega)
    w = np.abs(omega[:, shaft])
    want = G_bearing_rings_schaefer_1993(Z, D_w, d_i, w)
    _close(G, want[0])
    _close(G, want[1])
    assert (want[0] == 0).any() and (w == 0).any()


def _reference(lt, st):
    """Every type through its numpy kernel of ``G_KERNELS``."""
    G = np.zeros((st.omega_shaft.shape[0], lt.m))
    for t in np.unique(lt.type_id):
        idx = np.flatnonzero(lt.type_id == t)
        G[:, idx] = G_KERNELS[ConnectionType(int(t))](lt, st, idx)
    return G


@pytest.mark.parametrize("name", ["vw_id3", "vw_id3_drive_unit", "paper_example"])
def test_evaluate_conductances_equals_the_numpy_kernels(name):
    """The WLTC (a heat-up for the paper's example) at random temperatures from below
    ambient to hot (the drive unit with the vehicle's air flow over the housing, so forced
    convection)."""
    model = GearboxModel(load_gearbox(name))
    load = (StationaryLoad(speed_rpm=6000.0, torque_Nm=150.0, duration_s=300.0)
            if name == "paper_example" else CycleLoad("wltc3b"))
    ld = load_state(model, load_steps(load, model.gearbox))
    T = np.random.default_rng(3).uniform(10.0, 120.0, (ld.steps.steps, model.network.n))
    cs = conductance_state(model, ld, T, ambient_C=24.0)
    lt = model.network.link_table
    _close(evaluate_conductances(lt, cs), _reference(lt, cs))
    one = conductance_state(model, ld, T[:1].repeat(ld.steps.steps, 0), ambient_C=24.0)
    _close(evaluate_conductances(lt, one)[:1], _reference(lt, one)[:1])


def test_band_modes_still_replace_the_convective_links():
    model = GearboxModel(load_gearbox("vw_id3"))
    ld = load_state(model, load_steps(CycleLoad("wltc3b"), model.gearbox))
    from thermal_core.coupling import slice_load
    win = slice_load(ld, 100, 140)
    G = {c: operating_state(model, win, 60.0, convection=c).conductance_W_per_K
         for c in ("model", "band_low", "band_high")}
    lt = model.network.link_table
    conv = np.isin(lt.type_id, [6, 7])
    assert (G["band_low"][:, conv] <= G["band_high"][:, conv]).all()
    assert not np.array_equal(G["model"], G["band_low"])
    static = lt.type_id == int(ConnectionType.SHAFT_SHAFT)
    assert np.array_equal(G["model"][:, static], G["band_high"][:, static])


def test_warmed_kernels_serve_a_network_without_new_compilation():
    K.warm_conductance_kernels()
    kernels = (K.oil_side_conductances, K.air_face_conductances, K.rotating_cylinder_air_h,
               K.ring_conductances, K.mist_fields, K.capacity_flow_rates)
    before = [len(k.signatures) for k in kernels]
    model = GearboxModel(load_gearbox("vw_id3_drive_unit"))
    ld = load_state(model, load_steps(CycleLoad("wltc3b"), model.gearbox))
    operating_state(model, ld, 40.0)
    assert [len(k.signatures) for k in kernels] == before


def test_mist_fields_match_mist_properties():
    """From dry air to pure oil (alpha 0 and 1 included)."""
    rng = _rng()
    shape = (STEPS, 7)
    alpha = rng.random(shape) ** 4
    alpha[0], alpha[1] = 0.0, 1.0
    T = rng.uniform(240.0, 420.0, shape)
    oil = (rng.uniform(800, 900, shape), 10.0 ** rng.uniform(-6, -3.5, shape),
           rng.uniform(0.1, 0.16, shape), rng.uniform(1800, 2300, shape))
    want = mist_properties(alpha, T, *oil)
    for got, w in zip(K.mist_fields(alpha, T, *oil), want, strict=True):
        _close(got, w)


def test_state_mist_checks_the_oil_fraction():
    model = GearboxModel(load_gearbox("vw_id3"))
    ld = load_state(model, load_steps(CycleLoad("wltc3b"), model.gearbox))
    cs = conductance_state(model, ld, 50.0)
    bad = replace(cs, alpha_oil=cs.alpha_oil + 1.5)
    with pytest.raises(InputError, match="alpha_oil"):
        bad.mist  # noqa: B018


def _capacity_flows_numpy(net, mist, omega):
    """The capacity rates from the public volume-rate functions (the numpy reference)."""
    out = np.zeros((omega.shape[0], net.flow_from.size))
    oil = net.flow_kind < 2
    out[:, ~oil] = net.flow_param[~oil, 0]
    o_a, o_b = (np.searchsorted(net.oil_nodes, e) for e in (net.flow_from[oil],
                                                            net.flow_to[oil]))
    rho_cp = 0.0 + 0.5 * mist.rho[:, o_a] * mist.cp[:, o_a] + 0.5 * mist.rho[:, o_b] * mist.cp[
        :, o_b]
    p, kind = net.flow_param[oil], net.flow_kind[oil]
    w = omega[:, p[:, 0].astype(int)]
    Q = np.where(kind == 0, tooth_space_volume_rate(w, p[:, 1], p[:, 2], p[:, 3]),
                 axial_exchange_volume_rate(w * p[:, 3], p[:, 1]))
    out[:, oil] = rho_cp * Q
    return out


@pytest.mark.parametrize("name", ["vw_id3", "vw_id3_drive_unit"])
def test_capacity_flows_match_the_volume_rate_functions(name):
    """Mesh pumping, axial exchange and (drive unit) the coolant loop, standstill steps
    included."""
    model = GearboxModel(load_gearbox(name))
    ld = load_state(model, load_steps(CycleLoad("wltc3b"), model.gearbox))
    T = np.random.default_rng(5).uniform(10.0, 120.0, (ld.steps.steps, model.network.n))
    cs = conductance_state(model, ld, T)
    props = {k: getattr(cs, k) for k in ("rho_oil", "nu_oil", "k_oil", "cp_oil")}
    assert (ld.omega == 0).any()
    want = _capacity_flows_numpy(model.network, cs.mist, ld.omega)
    _close(capacity_flows(model.network, ld.oil.alpha, props, cs.T_oil_K, ld.omega,
                          mist=cs.mist), want)
    _close(capacity_flows(model.network, ld.oil.alpha, props, cs.T_oil_K, ld.omega), want)


def test_the_halves_of_a_drive_coupling_share_one_column_of_h():
    """Cylinder links with the same shaft, speed factor, diameter, node and emissivity (the
    base-tip and base-ambient halves of the coupling) are evaluated once; the conductances
    still equal the numpy kernels (test_evaluate_conductances_equals_the_numpy_kernels)."""
    lt = GearboxModel(load_gearbox("vw_id3")).network.link_table
    args, fins = lt.plan.cylinders
    rows = np.column_stack(args)
    assert len(np.unique(rows, axis=0)) == len(rows)  # every column of h distinct
    links = np.concatenate([f[1] for f in fins])
    types = {int(ConnectionType.COUPLING_MACHINE), int(ConnectionType.COUPLING_AMBIENT)}
    coupling = [i for i in links if int(lt.type_id[i]) in types]
    assert len(coupling) == 2
    cols = {int(c) for f in fins for c, i in zip(f[0], f[1], strict=True) if i in coupling}
    assert len(cols) == 1
    assert len(rows) == len(links) - 1
