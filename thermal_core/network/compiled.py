"""Compiled kernels of the state-dependent conductances, mist properties and capacity flows.

The same formulas as the numpy correlations that the kernels of
:data:`~thermal_core.network.conductances.G_KERNELS` call, fused into one loop over steps
and links per family of types, so that the fractional powers and the air properties are
evaluated once per element and no (steps x links) temporaries arise:

* :func:`oil_side_conductances`: the links in the oil-air space (types 3, 5, 6, 9, 13, 15,
  17, 18, 20, 22) with the mist properties of their space (Kreith/Becker rotating shaft,
  Cobb & Saunders rotating disc, Jakob plate normal to the flow, the laminar bearing-oil
  form, the Incropera mixed flat plate at the splash velocity; conduction through the mist
  between oil-air spaces);
* :func:`air_face_conductances`: housing faces and the mounting plate to ambient (7, 30):
  free convection by orientation (Churchill-Chu, VDI), mixed with forced flat-plate
  convection at the ambient air speed, plus linearised radiation;
* :func:`rotating_cylinder_air_h`: the coefficient of a rotating cylinder in air (shaft
  ends, drive coupling; 2, 26, 27): Kreith/Becker mixed with Churchill-Chu free convection,
  plus radiation (the fin formulas stay in numpy);
* :func:`ring_conductances`: rollers to rings (11, 12), Schäfer's bearing conductance;
* :func:`mist_fields`: the oil-air mist properties of every oil-air space (linear mixing);
* :func:`capacity_flow_rates`: the capacity rates of the enthalpy flows of the oil-air
  mixture (:mod:`thermal_core.network.enthalpy`).

Every operation is written in the order of the numpy function it replaces, with the same
libm calls (``pow``, ``exp``; ``sqrt`` where numpy computes ``x ** 0.5`` as a square root
and ``x * x`` where it squares), so that the results agree bit for bit with the numpy path
where numpy's ``pow``, ``exp`` and ``log`` of float64 are libm's (x86-64 without AVX-512;
numpy's SIMD versions on AVX-512 may differ in the last bits).
``tests/unit/thermal_core/network/test_compiled.py`` compares them on random inputs over
every branch (to 1e-12 relative). The scalar helpers name the source of their formula;
the public numpy functions (:mod:`thermal_core.correlations`,
:mod:`thermal_core.properties.air`) remain the reference and are what the network export
and ISO/TR 14179-2 call.

Compiled with ``@njit(cache=True)`` and numpy's error model (a division by zero gives inf or
NaN as in numpy, no exception); :func:`warm_conductance_kernels` runs each kernel once
(``make install`` through :mod:`thermal_core.solver.warm`), so that no compilation happens
in a simulation.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from thermal_core.compiled_math import cache_counts
from thermal_core.compiled_math import npmax as _npmax
from thermal_core.correlations.forced_convection import RE_TRANSITION_FLAT_PLATE
from thermal_core.correlations.free_convection import STANDARD_GRAVITY
from thermal_core.correlations.radiation import SIGMA
from thermal_core.correlations.rotating import RE_TRANSITION_ROTATING_DISC
from thermal_core.properties.air import (
    _CP_COEFFS,
    _K_BETA,
    _K_EXP,
    _K_S,
    _MU_BETA_S,
    _MU_S,
    P_ATM,
    R_AIR,
)

__all__ = [
    "OIL_SHAFT",
    "OIL_DISC",
    "OIL_FLANK",
    "OIL_BEARING",
    "OIL_HOUSING",
    "OIL_OIL",
    "FACE_VERTICAL",
    "FACE_UP",
    "FACE_DOWN",
    "FACE_CYLINDER",
    "oil_side_conductances",
    "air_face_conductances",
    "rotating_cylinder_air_h",
    "free_face_h",
    "ring_conductances",
    "mist_fields",
    "capacity_flow_rates",
    "warm_conductance_kernels",
]

#: Model codes of :func:`oil_side_conductances`.
OIL_SHAFT, OIL_DISC, OIL_FLANK, OIL_BEARING, OIL_HOUSING, OIL_OIL = range(6)
#: Face codes of :func:`free_face_h` (0-2 as ``LinkTable.orientation``).
FACE_VERTICAL, FACE_UP, FACE_DOWN, FACE_CYLINDER = range(4)

_A4, _A3, _A2, _A1, _A0 = _CP_COEFFS
_NEG_K_EXP = float(-_K_EXP)
#: The constant A of the Incropera mixed plate, as :func:`nu_flat_plate_mixed_incropera`.
_RE_C = RE_TRANSITION_FLAT_PLATE
_A_INCROPERA = 0.037 * _RE_C**0.8 - 0.664 * _RE_C**0.5
_G = STANDARD_GRAVITY


@njit(cache=True, inline="always", error_model="numpy")
def _air(T):  # pragma: no cover - compiled
    """Air nu [m2/s], k [W/(m K)], Pr [-] at T [K], as
    :func:`thermal_core.properties.air.air_properties`: ideal-gas density, the Sutherland
    laws of the U.S. Standard Atmosphere 1976 (NOAA-S/T 76-1562, eqs. 51 and 53) for mu and
    k, the quartic fit of cp."""
    rho = P_ATM / (R_AIR * T)
    sT = math.sqrt(T)
    mu = _MU_BETA_S * T * sT / (T + _MU_S)
    k = _K_BETA * T * sT / (T + _K_S * math.exp(_NEG_K_EXP / T))
    cp = (((_A4 * T + _A3) * T + _A2) * T + _A1) * T + _A0
    return mu / rho, k, cp * mu / k


@njit(cache=True, inline="always", error_model="numpy")
def _nu_incropera(Re, Pr_third):  # pragma: no cover - compiled
    """Flat plate, laminar leading part and turbulent rest, Bergman et al. (Incropera),
    Fundamentals of Heat and Mass Transfer, 7th ed., eqs. 7.30 and 7.38
    (:func:`~thermal_core.correlations.forced_convection.nu_flat_plate_mixed_incropera`)."""
    if Re <= _RE_C:
        return 0.664 * math.sqrt(Re) * Pr_third
    return (0.037 * Re ** 0.8 - _A_INCROPERA) * Pr_third


@njit(cache=True, inline="always", error_model="numpy")
def _free_face_h(face, L, Ts, Ta):  # pragma: no cover - compiled
    """Free-convection coefficient of a face in still air [W/(m2 K)], as
    :func:`thermal_core.correlations.free_convection.h_free_housing_face`: air at the film
    temperature, ``Gr = g |Ts - Ta| L^3 / (Ta nu^2)``; Churchill & Chu (1975) vertical plate
    (Int. J. Heat Mass Transfer 18, 1323-1329; Bergman et al. eq. 9.26) and horizontal
    cylinder (Int. J. Heat Mass Transfer 18, 1049-1053; eq. 9.34), VDI Heat Atlas (2010) F2
    horizontal plate, buoyancy-assisted (hot face up, cold face down) or stable."""
    nu, k, Pr = _air(0.5 * (Ts + Ta))
    return _free_face_h_air(face, L, Ts, Ta, nu, k, Pr)


@njit(cache=True, inline="always", error_model="numpy")
def _free_face_h_air(face, L, Ts, Ta, nu, k, Pr):  # pragma: no cover - compiled
    """:func:`_free_face_h` with the air properties at the film temperature given."""
    beta = 1.0 / Ta
    Gr = _G * beta * abs(Ta - Ts) * L * L * L / (nu * nu)
    Ra = Pr * Gr
    if face == 0:
        term = 0.825 + (0.387 * Ra ** (1 / 6.0)
                        * (1.0 + (Pr / 0.492) ** (-0.5625)) ** (-8.0 / 27.0))
        Nu = term * term
    elif face == 3:
        c = 0.6 + 0.387 * Ra ** (1 / 6.0) / (1.0 + (0.559 / Pr) ** (9 / 16.0)) ** (8 / 27.0)
        Nu = c * c
    else:
        assisted = (Ts > Ta) if face == 1 else not (Ts > Ta)
        if assisted:
            Raf2 = Ra * (1.0 + (0.322 / Pr) ** 0.55) ** (20.0 / 11.0)
            if Raf2 < 7e4:
                Nu = 0.766 * Raf2 ** 0.2
            else:
                Nu = 0.15 * Raf2 ** (1.0 / 3.0)
        else:
            f1 = (1.0 + (0.492 / Pr) ** (9.0 / 16.0)) ** (-16.0 / 9.0)
            Nu = 0.6 * (Ra * f1) ** 0.2
    return Nu * k / L


@njit(cache=True, error_model="numpy")
def free_face_h(face, L, Ts, Ta):  # pragma: no cover - compiled
    """:func:`_free_face_h` on its own (for the tests): free convection of a face in still
    air [W/(m2 K)], Churchill & Chu (1975), VDI Heat Atlas (2010) F2 (see there)."""
    return _free_face_h(face, L, Ts, Ta)


@njit(cache=True, inline="always", error_model="numpy")
def _mixed(h_free, h_forced):  # pragma: no cover - compiled
    """Churchill's power sum for transverse flow, ``(h_forced^4 + h_free^4)^(1/4)``
    (AIChE J. 23 (1977) 10-16; Bergman et al. eq. 9.64;
    :func:`~thermal_core.correlations.forced_convection.h_mixed_convection`)."""
    return abs(h_forced ** 4.0 + 1.0 * h_free ** 4.0) ** 0.25


@njit(cache=True, inline="always", error_model="numpy")
def _h_rad(eps, Ts, Ta):  # pragma: no cover - compiled
    """Linearised radiation ``eps sigma (Ts^2 + Ta^2)(Ts + Ta)`` (Bergman et al. eq. 1.9;
    :func:`~thermal_core.correlations.radiation.h_rad_linearised`)."""
    return eps * SIGMA * (Ts * Ts + Ta * Ta) * (Ts + Ta)


@njit(cache=True, error_model="numpy")
def oil_side_conductances(G, col, code, shaft, speed_factor, radius, char_length, oil,
                          area, length, bearing_constant, h_min, splash, omega, mist_k,
                          mist_nu, mist_Pr):  # pragma: no cover - compiled
    """Conductances ``G[:, col]`` [W/K] of the links in the oil-air space, in place.

    Per link ``code`` (:data:`OIL_SHAFT` ...): ``h A`` with h at least ``h_min`` and the
    mist properties (``mist_*``, (steps, n_oil)) of the link's space ``oil``, at the surface
    speed ``|omega[:, shaft]| speed_factor`` (times ``radius`` for a peripheral speed):

    * shaft: Kreith/Becker ``Nu_D = 0.133 Re^(2/3) Pr^(1/3)``, ``Re = omega D^2/nu``, D = 2
      ``radius`` (K. M. Becker, Int. J. Heat Mass Transfer 6 (1963) 1053-1062; F. Kreith,
      Adv. Heat Transfer 5 (1968) 129-251);
    * disc: Cobb & Saunders ``Nu_R = 0.36 Re^(1/2)`` below Re 2.4e5, else ``0.015 Re^0.8``,
      ``Re = omega R^2/nu`` (Proc. R. Soc. Lond. A 236 (1956) 343-351);
    * flank: plate normal to the flow ``Nu_D = 0.228 Re^0.731 Pr^(1/3)`` at the pitch-line
      velocity, D = ``char_length`` (Jakob 1949; Incropera et al., 6th ed., Table 7.3);
    * bearing: ``h = C k Pr^(1/3) (u / (nu x))^(1/2)``, C = ``bearing_constant``, u at least
      1e-6 m/s (Pohlhausen 1921; Incropera et al., 7th ed., eq. 7.23);
    * housing: Incropera mixed flat plate at the splash velocity ``splash u`` (at least 1e-6
      m/s), L = ``char_length`` (Bergman et al., 7th ed., eqs. 7.30, 7.38);
    * oil-oil: conduction through the mist ``k A / length`` (no lower bound).

    The same operations as :func:`thermal_core.correlations.rotating.h_rotating_shaft_kreith`,
    :func:`~thermal_core.correlations.rotating.h_rotating_disc_cobb_saunders`,
    :func:`~thermal_core.correlations.rotating.h_tooth_flank_mist`,
    :func:`~thermal_core.correlations.rotating.h_bearing_oil` and
    :func:`~thermal_core.correlations.forced_convection.nu_flat_plate_mixed_incropera` as
    the kernels of :mod:`thermal_core.network.conductances` call them.
    """
    steps = G.shape[0]
    n_links = col.size
    n_oil = mist_Pr.shape[1]
    pr3 = np.empty(n_oil)
    for s in range(steps):
        for o in range(n_oil):
            pr3[o] = mist_Pr[s, o] ** (1.0 / 3.0)
        for j in range(n_links):
            o = oil[j]
            k = mist_k[s, o]
            nu = mist_nu[s, o]
            c = code[j]
            if c == 5:
                G[s, col[j]] = k * area[j] / length[j]
                continue
            w = abs(omega[s, shaft[j]]) * speed_factor[j]
            if c == 0:
                D = 2.0 * radius[j]
                Re = abs(w) * D * D / nu
                h = 0.133 * Re ** (2.0 / 3.0) * pr3[o] * k / D
            elif c == 1:
                R = radius[j]
                Re = abs(w) * R * R / nu
                if Re < RE_TRANSITION_ROTATING_DISC:
                    Nu = 0.36 * math.sqrt(Re)
                else:
                    Nu = 0.015 * Re ** 0.8
                h = Nu * k / R
            elif c == 2:
                D = char_length[j]
                Re = abs(w * radius[j]) * D / nu
                h = 0.228 * Re ** 0.731 * pr3[o] * k / D
            elif c == 3:
                u = abs(_npmax(w * radius[j], 1e-6))
                h = bearing_constant * k * pr3[o] * math.sqrt(u / (nu * char_length[j]))
            else:
                L = char_length[j]
                uw = _npmax(splash * (w * radius[j]), 1e-6)
                Re = uw * L / nu
                h = _nu_incropera(Re, pr3[o]) * k / L
            G[s, col[j]] = _npmax(h, h_min) * area[j]


@njit(cache=True, error_model="numpy")
def air_face_conductances(G, col, face, L, node, eps, area, T_node, T_amb, air_speed,
                          forced):  # pragma: no cover - compiled
    """Conductances ``G[:, col]`` [W/K] of faces in air to ambient (types 7, 30), in place.

    ``(h_conv + h_rad) A``: free convection of the face's orientation ``face`` (0 vertical,
    1 up, 2 down; :func:`free_face_h`) at its node's temperature ``T_node[:, node]`` and the
    ambient ``T_amb`` (steps,), mixed (transverse flow, n = 4) with forced flat-plate
    convection at ``air_speed`` (steps,) when ``forced`` (Incropera, Bergman et al. eqs.
    7.30, 7.38, air at the film temperature), plus linearised radiation with the emissivity
    ``eps`` (:func:`thermal_core.correlations.radiation.h_rad_linearised`). As
    ``_h_conv_air_faces`` of :mod:`thermal_core.network.conductances`: without ``forced``
    (no step of the state with air flow) the free coefficient alone. The air properties
    are evaluated once per node and step for consecutive faces of one node.
    """
    steps = G.shape[0]
    for s in range(steps):
        Ta = T_amb[s]
        u = abs(air_speed[s])
        last = -1
        nu = k = Pr = Pr_third = 0.0
        for j in range(col.size):
            n = node[j]
            Ts = T_node[s, n]
            if n != last:  # the air at the film temperature of the node (faces by node)
                nu, k, Pr = _air(0.5 * (Ts + Ta))
                if forced:
                    Pr_third = Pr ** (1.0 / 3.0)
                last = n
            Lj = L[j]
            h = _free_face_h_air(face[j], Lj, Ts, Ta, nu, k, Pr)
            if forced:
                Re = u * Lj / nu
                h_forced = _nu_incropera(Re, Pr_third) * k / Lj
                h = _mixed(h, h_forced)
            G[s, col[j]] = (h + _h_rad(eps[j], Ts, Ta)) * area[j]


@njit(cache=True, error_model="numpy")
def rotating_cylinder_air_h(h, shaft, speed_factor, D, node, eps, omega, T_node,
                            T_amb):  # pragma: no cover - compiled
    """Coefficient ``h`` (steps, links) [W/(m2 K)] of rotating cylinders in air, in place.

    Kreith/Becker ``Nu_D = 0.133 Re^(2/3) Pr^(1/3)`` (air at the film temperature) at
    ``|omega[:, shaft]| speed_factor``, mixed (transverse, n = 4) with Churchill-Chu free
    convection of a horizontal cylinder of diameter ``D`` at a surface at least 0.1 K above
    the air, plus linearised radiation with ``eps``: as ``_h_rotating_cylinder_air`` of
    :mod:`thermal_core.network.conductances` (sources in :func:`oil_side_conductances`,
    :func:`free_face_h`).
    """
    for s in range(h.shape[0]):
        Ta = T_amb[s]
        for j in range(shaft.size):
            Ts = T_node[s, node[j]]
            w = abs(omega[s, shaft[j]]) * speed_factor[j]
            nu, k, Pr = _air(0.5 * (Ts + Ta))
            Dj = D[j]
            Re = abs(w) * Dj * Dj / nu
            h_rot = 0.133 * Re ** (2.0 / 3.0) * Pr ** (1.0 / 3.0) * k / Dj
            Ts_free = _npmax(Ts, Ta + 0.1)
            if Ts_free == Ts:  # the same film temperature: the same air
                h_free = _free_face_h_air(3, Dj, Ts, Ta, nu, k, Pr)
            else:
                h_free = _free_face_h(3, Dj, Ts_free, Ta)
            h[s, j] = _mixed(h_free, h_rot) + _h_rad(eps[j], Ts, Ta)


@njit(cache=True, error_model="numpy")
def ring_conductances(G, col, shaft, Z, D_w, d_i, log_D_w, omega_min,
                      omega):  # pragma: no cover - compiled
    """Conductances ``G[:, col]`` [W/K] of the rollers to a ring (types 11, 12), in place:
    Schäfer (FAG 1993) ``G = Z 590 D_w^2 sqrt(ln(omega (d_i + D_w)/2000) + 7 - ln D_w)`` at
    ``omega`` at least ``omega_min``, each ring half ``2 G``
    (:func:`thermal_core.correlations.bearing_conductance.G_bearing_rings_schaefer_1993`);
    ``log_D_w`` = ln D_w."""
    for s in range(G.shape[0]):
        for j in range(col.size):
            w = _npmax(abs(omega[s, shaft[j]]), omega_min)
            D = D_w[j]
            radicand = math.log(w * (d_i[j] + D) / 2000.0) + 7.0 - log_D_w[j]
            G[s, col[j]] = 2.0 * (Z[j] * 590.0 * D * D * math.sqrt(_npmax(radicand, 0.0)))


@njit(cache=True, error_model="numpy")
def mist_fields(alpha, T, rho_oil, nu_oil, k_oil, cp_oil):  # pragma: no cover - compiled
    """Oil-air mist rho, nu, k, cp, mu, Pr (arrays like ``alpha``, 2-D) from air at ``T``
    [K] and the oil properties, mixed linearly by the oil volume fraction ``alpha``: as
    :func:`thermal_core.properties.mixture.mist_properties` (mixing rule of Fernandes,
    Gear-Calculation ``GearC_epsilon/heat.py``; air as
    :func:`thermal_core.properties.air.air_properties`), without its check of ``alpha``."""
    shape = alpha.shape
    rho, nu, k = np.empty(shape), np.empty(shape), np.empty(shape)
    cp, mu, Pr = np.empty(shape), np.empty(shape), np.empty(shape)
    for s in range(shape[0]):
        for o in range(shape[1]):
            Tx = T[s, o]
            a = alpha[s, o]
            b = 1.0 - a
            rho_air = P_ATM / (R_AIR * Tx)
            sT = math.sqrt(Tx)
            mu_air = _MU_BETA_S * Tx * sT / (Tx + _MU_S)
            k_air = _K_BETA * Tx * sT / (Tx + _K_S * math.exp(_NEG_K_EXP / Tx))
            cp_air = (((_A4 * Tx + _A3) * Tx + _A2) * Tx + _A1) * Tx + _A0
            r = b * rho_air + a * rho_oil[s, o]
            n = b * (mu_air / rho_air) + a * nu_oil[s, o]
            kk = b * k_air + a * k_oil[s, o]
            c = b * cp_air + a * cp_oil[s, o]
            m = r * n
            rho[s, o], nu[s, o], k[s, o], cp[s, o], mu[s, o] = r, n, kk, c, m
            Pr[s, o] = m * c / kk
    return rho, nu, k, cp, mu, Pr


@njit(cache=True, error_model="numpy")
def capacity_flow_rates(out, col, mesh, shaft, prefactor, radius, area, o_from, o_to,
                        axial_factor, omega, rho, cp):  # pragma: no cover - compiled
    """Capacity rates ``out[:, col]`` [W/K] of the oil-air flows, in place: as
    :func:`thermal_core.network.enthalpy.capacity_flows`, ``Cdot = rho cp Q`` with the
    mean ``rho cp`` of the two ends' mixtures (``rho``, ``cp`` (steps, n_oil) at the oil-air
    spaces ``o_from``, ``o_to``) and the volume rate of mesh pumping (``mesh``: ``Q =
    prefactor |omega| / (2 pi)``, :func:`~thermal_core.network.enthalpy.tooth_space_volume_rate`)
    or of the axial exchange (``Q = axial_factor |omega radius| area``,
    :func:`~thermal_core.network.enthalpy.axial_exchange_volume_rate`)."""
    two_pi = 2.0 * np.pi
    for s in range(out.shape[0]):
        for j in range(col.size):
            a, b = o_from[j], o_to[j]
            rho_cp = (0.0 + 0.5 * rho[s, a] * cp[s, a]) + 0.5 * rho[s, b] * cp[s, b]
            w = omega[s, shaft[j]]
            if mesh[j]:
                Q = prefactor[j] * abs(w) / two_pi
            else:
                Q = axial_factor * abs(w * radius[j]) * area[j]
            out[s, col[j]] = rho_cp * Q


def warm_conductance_kernels() -> dict:
    """Compile or load the kernels of this module with the argument types of a simulation;
    ``{"cache_hits", "cache_misses"}`` summed over the kernels."""
    i1, f1 = np.zeros(1, dtype=np.int64), np.ones(1)
    f2 = np.ones((1, 1))
    G = np.zeros((1, 1))
    oil_side_conductances(G, i1, i1, i1, f1, f1, f1, i1, f1, f1, 0.332, 10.0, 0.1, f2, f2, f2,
                          f2)
    air_face_conductances(G, i1, i1, f1, i1, f1, f1, f2 * 300.0, f1 * 290.0, f1, True)
    rotating_cylinder_air_h(G, i1, f1, f1, i1, f1, f2, f2 * 300.0, f1 * 290.0)
    ring_conductances(G, i1, i1, f1, f1, f1, f1, 1.0, f2)
    mist_fields(f2 * 0.5, f2 * 300.0, f2, f2, f2, f2)
    capacity_flow_rates(G, i1, np.ones(1, dtype=np.bool_), i1, f1, f1, f1, i1, i1, 0.01, f2,
                        f2, f2)
    return cache_counts((oil_side_conductances, air_face_conductances, rotating_cylinder_air_h,
                         ring_conductances, mist_fields, capacity_flow_rates))
