"""The numpy kernels of the conductance of every Table 2 connection type: the reference.

Each kernel ``kernel(links, state, idx)`` returns ``(steps, len(idx))`` for the links
``idx`` of one type of a :class:`~thermal_core.network.conductances.LinkTable` in a
:class:`~thermal_core.network.conductances.ConductanceState`: :data:`G_KERNELS` the
conductances [W/K], :data:`H_KERNELS` the convective coefficients [W/(m2 K)] of the
convective types. The models per type and their sources are listed in
:mod:`thermal_core.network.conductances`, which evaluates them (partly through the compiled
kernels of :mod:`thermal_core.network.compiled`, the same numbers); the correlations named
here carry their sources in their own docstrings.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from thermal_core.correlations.bearing_conductance import G_bearing_rings_schaefer_1993
from thermal_core.correlations.fin import G_fin_adiabatic_tip, G_fin_prescribed_tip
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
from thermal_core.network.types import ConnectionType
from thermal_core.properties.air import air_properties
from thermal_core.properties.mixture import MistProperties

__all__ = ["G_KERNELS", "H_KERNELS", "convective_coefficients", "H_FIT_W_PER_M2K",
           "SPLASH_VELOCITY_FACTOR", "H_MIN_OIL_W_PER_M2K", "ORIENTATIONS"]

#: Contact conductance of fitted joints [W/(m2 K)] per type ID. Assumption within the
#: [GK] band 1e3-1e4 W/(m2 K) for fitted steel-aluminium joints (physics.md 7.3).
H_FIT_W_PER_M2K = {ConnectionType.INNER_RING_SHAFT: 5000.0,
                   ConnectionType.OUTER_RING_HOUSING: 3000.0,
                   ConnectionType.BODY_SHAFT: 5000.0, ConnectionType.SEAL_HOUSING: 1000.0,
                   ConnectionType.SEAL_SHAFT: 5000.0}
#: Types whose first node is a contact zone without conduction of its own: the seal node
#: stands for the lip, where the friction heat arises; only the shaft side conducts.
_CONTACT_ZONE_TYPES = (ConnectionType.SEAL_SHAFT,)
#: Splash velocity at the housing wall as a fraction of the stirring gear's tip speed.
#: Assumption [GK]: no published value for dip-lubricated automotive housings.
SPLASH_VELOCITY_FACTOR = 0.1
#: Lower bound of convective coefficients in the oil-air space [W/(m2 K)]: free
#: convection in gases, paper Table 1 (2-25). Assumption: 10.
H_MIN_OIL_W_PER_M2K = 10.0
#: Orientation codes of housing faces to ambient.
ORIENTATIONS = ("vertical", "up", "down")



def _cond(L, ka, kb, A):
    return A / (0.5 * L / ka + 0.5 * L / kb)


def _surface_speed(lt, st, idx):
    w = np.abs(st.omega_shaft[:, lt.shaft[idx]]) * lt.speed_factor[idx]
    return w, w * lt.radius[idx]


def _mist(lt, st, idx) -> MistProperties:
    """Mist properties of the oil space of every link ``idx``, (steps, len(idx))."""
    o = lt.oil[idx]
    return MistProperties(*(f[:, o] for f in st.mist))


def _h_shaft_oil(lt, st, idx):
    mp, (w, _) = _mist(lt, st, idx), _surface_speed(lt, st, idx)
    return h_rotating_shaft_kreith(w, 2 * lt.radius[idx], mp.k, mp.nu, mp.Pr)


def _h_disc_oil(lt, st, idx):
    mp, (w, _) = _mist(lt, st, idx), _surface_speed(lt, st, idx)
    return h_rotating_disc_cobb_saunders(w, lt.radius[idx], mp.k, mp.nu)


def _h_flank_oil(lt, st, idx):
    mp, (_, u) = _mist(lt, st, idx), _surface_speed(lt, st, idx)
    return h_tooth_flank_mist(u, lt.char_length[idx], mp.k, mp.nu, mp.Pr)


def _h_bearing_oil(lt, st, idx):
    mp, (_, u) = _mist(lt, st, idx), _surface_speed(lt, st, idx)
    return h_bearing_oil(np.maximum(u, 1e-6), lt.char_length[idx], mp.k, mp.nu, mp.Pr,
                         lt.bearing_oil_constant)


def _h_oil_housing(lt, st, idx):
    mp, (_, u) = _mist(lt, st, idx), _surface_speed(lt, st, idx)
    uw = np.maximum(SPLASH_VELOCITY_FACTOR * u, 1e-6)
    L = lt.char_length[idx]
    Re = uw * L / mp.nu
    return nu_external_flat_plate(Re, mp.Pr) * mp.k / L


def _h_housing_ambient(lt, st, idx) -> np.ndarray:
    h_conv, Ts, Ta = _h_conv_air_faces(lt, st, idx)
    return h_conv + h_rad_linearised(lt.emissivity, Ts, Ta)


def _h_conv_air_faces(lt, st, idx):
    """Convection of faces in air by orientation (free, mixed with forced); Ts, Ta [K]."""
    Ts = st.T_node_K[:, lt.surface_node[idx]]
    Ta = st.T_amb_K[:, None] * np.ones_like(Ts)
    L = lt.char_length[idx]
    h_free = np.empty_like(Ts)
    for code, name in enumerate(ORIENTATIONS):  # three orientations, not a loop over links
        sel = lt.orientation[idx] == code
        if sel.any():
            h_free[:, sel] = h_free_housing_face(name, L[sel], Ts[:, sel], Ta[:, sel])
    u = np.asarray(st.air_speed, dtype=float)
    if np.any(u > 0):
        h_forced = h_forced_flat_plate_air(u[:, None] if u.ndim else u, L, Ts, Ta)
        h_conv = h_mixed_convection(h_free, h_forced, flow="transverse")
    else:
        h_conv = h_free
    return h_conv, Ts, Ta


def _oil_side(kernel):
    """An oil-side coefficient kernel with the lower bound of the oil-air space."""
    def h(lt, st, idx):
        return np.maximum(kernel(lt, st, idx), H_MIN_OIL_W_PER_M2K)
    h.__doc__ = kernel.__doc__
    return h


CT = ConnectionType
#: Convective coefficient h [W/(m2 K)] per convective type: ``kernel(links, state, idx)``
#: returns (steps, len(idx)); the conductance is ``h A``.
H_KERNELS: dict[ConnectionType, Callable] = {
    CT.SHAFT_OIL: _oil_side(_h_shaft_oil),
    CT.OIL_HOUSING: _oil_side(_h_oil_housing),
    CT.SEAL_OIL: _oil_side(_h_bearing_oil),
    CT.ROLLER_OIL: _oil_side(_h_bearing_oil),
    CT.INNER_RING_OIL: _oil_side(_h_disc_oil),
    CT.OUTER_RING_OIL: _oil_side(_h_bearing_oil),
    CT.FLANK_OIL: _oil_side(_h_flank_oil),
    CT.TOOTH_OIL: _oil_side(_h_disc_oil),
    CT.BODY_OIL: _oil_side(_h_disc_oil),
    CT.HOUSING_AMBIENT: _h_housing_ambient,
}


def convective_coefficients(lt, st) -> dict[int, np.ndarray]:
    """Heat-transfer coefficients h [W/(m2 K)] per convective type, (steps, links of type)."""
    out = {}
    for t, kernel in H_KERNELS.items():
        idx = np.flatnonzero(lt.type_id == t)
        if idx.size:
            out[t] = kernel(lt, st, idx)
    return out


def _static(kernel):
    """Mark a kernel whose conductance depends on neither speed nor temperature (it is
    evaluated once per link table by :func:`evaluate_conductances`)."""
    kernel.state_independent = True
    return kernel


@_static
def _G_conduction(lt, st, idx):
    return np.broadcast_to(_cond(lt.length[idx], lt.k_a[idx], lt.k_b[idx], lt.area[idx]),
                           (st.omega_shaft.shape[0], idx.size))


def _G_fitted(t: ConnectionType):
    """Fitted joint of type t: contact conductance in series with the half bodies."""
    h_fit = H_FIT_W_PER_M2K[t]

    def G(lt, st, idx):
        A = lt.area[idx]
        if t in _CONTACT_ZONE_TYPES:
            k_solid = np.where(np.isfinite(lt.k_b[idx]) & (lt.k_b[idx] > lt.k_a[idx]),
                               lt.k_b[idx], lt.k_a[idx])
            R_body = 0.5 * lt.length[idx] / (k_solid * A)
        else:
            R_body = 1.0 / _cond(lt.length[idx], lt.k_a[idx], lt.k_b[idx], A)
        return np.broadcast_to(1.0 / (1.0 / (h_fit * A) + R_body),
                               (st.omega_shaft.shape[0], idx.size))
    return _static(G)


def _G_convective(t: ConnectionType):
    def G(lt, st, idx):
        return H_KERNELS[t](lt, st, idx) * lt.area[idx]
    return G


def _G_oil_oil(lt, st, idx):
    """Conduction through the mist between neighbouring oil-air spaces."""
    mp = _mist(lt, st, idx)
    return mp.k * lt.area[idx] / lt.length[idx]


def _G_shaft_end(lt, st, idx):
    """Protruding shaft end: fin with rotating-cylinder and free convection in air."""
    h = _h_rotating_cylinder_air(lt, st, idx, lt.emissivity)
    A_cross = np.pi * lt.radius[idx] ** 2
    return G_fin_adiabatic_tip(h, lt.perimeter[idx], lt.k_a[idx], A_cross, lt.fin_length[idx])


def _h_rotating_cylinder_air(lt, st, idx, emissivity):
    """h of a rotating cylinder in air: Kreith/Becker mixed with free convection, plus
    linearised radiation, at the temperature of the link's surface node."""
    w, _ = _surface_speed(lt, st, idx)
    Ts = st.T_node_K[:, lt.surface_node[idx]]
    Ta = st.T_amb_K[:, None] * np.ones_like(Ts)
    air = air_properties(0.5 * (Ts + Ta))
    D = 2 * lt.radius[idx]
    h_rot = h_rotating_shaft_kreith(w, D, air.k, air.nu, air.Pr)
    h_free = h_free_housing_face("cylinder", D, np.maximum(Ts, Ta + 0.1), Ta)
    return h_mixed_convection(h_free, h_rot, flow="transverse") + h_rad_linearised(
        emissivity, Ts, Ta)


def _G_coupling(pick: int):
    """Drive coupling as a fin to the drive machine: base-tip (pick 0, type 26) or
    base-ambient (pick 1, type 27) conductance of the pi network."""
    def G(lt, st, idx):
        h = _h_rotating_cylinder_air(lt, st, idx, lt.surface_emissivity[idx])
        A_cross = np.pi * lt.radius[idx] ** 2
        return G_fin_prescribed_tip(h, lt.perimeter[idx], lt.k_a[idx], A_cross,
                                    lt.fin_length[idx])[pick]
    return G


@_static
def _G_contact(lt, st, idx):
    """Bolted or fitted boundary joint: ``h_contact A``."""
    return np.broadcast_to(lt.h_contact[idx] * lt.area[idx], (st.omega_shaft.shape[0], idx.size))


@_static
def _G_given(lt, st, idx):
    """The configured conductance of a link to an external node."""
    return np.broadcast_to(lt.given_conductance[idx], (st.omega_shaft.shape[0], idx.size))


def _G_plate_ambient(lt, st, idx):
    """Mounting plate to ambient: free (and forced) convection plus radiation."""
    h_conv, Ts, Ta = _h_conv_air_faces(lt, st, idx)
    return (h_conv + h_rad_linearised(lt.surface_emissivity[idx], Ts, Ta)) * lt.area[idx]


def _G_air_gap(lt, st, idx):
    """Motor surface to the air-gap node: ``2 h A`` with Becker & Kaye's h."""
    from thermal_core.motor.correlations import h_air_gap_becker_kaye

    air = air_properties(st.T_node_K[:, lt.surface_node[idx]])
    w = np.abs(st.omega_shaft[:, lt.shaft[idx]])
    return 2.0 * h_air_gap_becker_kaye(w, lt.radius[idx], lt.char_length[idx], air.k,
                                       air.nu) * lt.area[idx]


def _G_end_space(lt, st, idx):
    """Motor surface to the end-space air: ``h A``, h at the rotor's peripheral speed."""
    from thermal_core.motor.correlations import h_end_space_boglietti

    w = np.abs(st.omega_shaft[:, lt.shaft[idx]])
    return h_end_space_boglietti(w * lt.radius[idx]) * lt.area[idx]


def _G_rings(pick: int):
    """Rollers to the inner (pick 0) or outer (pick 1) ring (Schäfer)."""
    def G(lt, st, idx):
        w = np.abs(st.omega_shaft[:, lt.shaft[idx]])
        pair = G_bearing_rings_schaefer_1993(lt.n_rolling[idx], lt.d_rolling[idx],
                                             lt.d_inner_race[idx], w)
        return pair[pick]
    return G


@_static
def _G_none(lt, st, idx):
    """Flank-flank: no heat path in this model (the mesh loss goes to both flanks)."""
    return np.zeros((st.omega_shaft.shape[0], idx.size))


#: Conductance [W/K] per Table 2 type: ``kernel(links, state, idx)`` -> (steps, len(idx)).
#: Every type has exactly one kernel (checked at import).
G_KERNELS: dict[ConnectionType, Callable] = {
    CT.SHAFT_SHAFT: _G_conduction,
    CT.SHAFT_AMBIENT: _G_shaft_end,
    CT.OIL_OIL: _G_oil_oil,
    CT.HOUSING_HOUSING: _G_conduction,
    CT.SEAL_SHAFT: _G_fitted(CT.SEAL_SHAFT),
    CT.SEAL_HOUSING: _G_fitted(CT.SEAL_HOUSING),
    CT.ROLLER_INNER_RING: _G_rings(0),
    CT.ROLLER_OUTER_RING: _G_rings(1),
    CT.INNER_RING_SHAFT: _G_fitted(CT.INNER_RING_SHAFT),
    CT.OUTER_RING_HOUSING: _G_fitted(CT.OUTER_RING_HOUSING),
    CT.FLANK_TOOTH: _G_conduction,
    CT.TOOTH_BODY: _G_conduction,
    CT.BODY_SHAFT: _G_fitted(CT.BODY_SHAFT),
    CT.FLANK_FLANK: _G_none,
    CT.SHAFT_COUPLING: _G_contact,
    CT.COUPLING_MACHINE: _G_coupling(0),
    CT.COUPLING_AMBIENT: _G_coupling(1),
    CT.SHAFT_EXTERNAL: _G_given,
    CT.HOUSING_MOUNTING: _G_contact,
    CT.MOUNTING_AMBIENT: _G_plate_ambient,
    **{t: _G_given for t in (CT.MOTOR_MOTOR, CT.MOTOR_ROTOR_SHAFT, CT.MOTOR_HOUSING,
                             CT.ROTOR_SHAFT_HOUSING, CT.HOUSING_COOLANT, CT.MOTOR_COOLANT,
                             CT.OIL_COOLANT)},
    CT.MOTOR_AIR_GAP: _G_air_gap,
    CT.MOTOR_END_SPACE: _G_end_space,
    CT.HOUSING_END_SPACE: _G_end_space,
    **{t: _G_convective(t) for t in H_KERNELS},
}
assert set(G_KERNELS) == set(ConnectionType), "every connection type needs a kernel"
