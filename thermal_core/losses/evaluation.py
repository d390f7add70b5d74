"""Per-step component powers of the gearbox loss model (all steps at once).

- churning / windage (P_L,G,0), per gear: the churning model (Changenet et al. 2011) with
  the immersion depth h where the gear dips (h > 0), P = T_ch |omega|; otherwise the
  ISO/TR 14179-1 windage term with the dip factor f_g of a gear out of the bath
  (physics.md 1.2, 3);
- mesh (P_L,G,P), per stage: P = |T_1 omega_1| mu_mz H_V (ISO/TR 14179-2; physics.md 2),
  mu_mz from the mesh friction model at the Schlenk pitch-point state (normal load per face
  width, sum velocity, reduced radius) with the dynamic viscosity of the stage's oil;
- bearing (P_L,B,P + P_L,B,0), per bearing: P = M |omega| with the friction torque
  M = M_load + M_no-load of the bearing model (physics.md 4).

Units: W, N m, rad/s, K, m, Pa s, m2/s. Validity: that of the single correlations (see their
docstrings). Assumption: every bearing turns with its shaft against the housing.

References
----------
ISO/TR 14179-1:2001 and ISO/TR 14179-2:2001, Gears - Thermal capacity, Parts 1 and 2.
Schlenk, L., Diss. TU Muenchen, 1994 (mean tooth friction coefficient).
Changenet, C., Leprince, G., Ville, F., Velex, P., J. Mech. Des. 133 (2011) 121009.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from thermal_core.losses.elements import GearData
from thermal_core.losses.mesh import schlenk_pitch_point_state
from thermal_core.losses.stages import StageData

__all__ = ["bearing_powers", "gear_no_load_powers", "mesh_pitch_states", "mesh_powers"]


def gear_no_load_powers(
    gears: GearData,
    w_in: np.ndarray,
    T_gear: np.ndarray,
    h: np.ndarray,
    lubricant,
    sump_volume_m3: float,
    churning_model: Callable,
    windage_model: Callable,
    windage_dip_factor: float,
) -> np.ndarray:
    """Churning power of every dipping gear, windage of the others [W], (steps, n_gears)."""
    nu_g = lubricant.nu_m2_s(T_gear)
    rho_g = lubricant.rho(T_gear)
    w_g = w_in[:, None] * gears.sf
    dipping = h > 0.0
    T_ch = churning_model(
        w_g, gears.Rp, gears.b, gears.m, h, sump_volume_m3, rho_g, nu_g,
        gears.z, gears.ht, gears.alpha, gears.beta,
    )  # fmt: skip
    P_ch = T_ch * np.abs(w_g)
    P_wind = windage_model(w_g, gears.da, gears.b, gears.beta, gears.mt, nu_g, windage_dip_factor)
    return np.where(dipping, P_ch, P_wind)


def mesh_powers(
    stages: list[StageData],
    T_near: list[np.ndarray],
    w_in: np.ndarray,
    eta_st: list[np.ndarray],
    mu_model: Callable,
    X_L: float,
    pitch: tuple | None = None,
) -> list[np.ndarray]:
    """Mesh power loss of every stage [W], each of shape (steps,).

    ``T_near`` is the torque on the input-side gear of every stage, ``eta_st`` the dynamic
    viscosity of every stage's oil [Pa s]; ``pitch`` the pitch-point states of the stages at
    these torques when already evaluated (:func:`mesh_pitch_states`).
    """
    out = []
    if pitch is None:
        pitch = mesh_pitch_states(stages, T_near, w_in)
    for s, tn, (F, v, rho_red) in zip(stages, T_near, pitch, strict=True):
        T_p = tn if s.near == "pinion" else tn * s.dw_pinion / s.dw_wheel
        w_p = w_in * s.sf_pinion
        mu = mu_model(F, v, rho_red, eta_st[s.index], s.Ra, X_L)
        out.append(np.abs(T_p * w_p) * mu * s.H_V)
    return out


def bearing_powers(
    groups: list[tuple], bearing_model: Callable, Fr, Fa, w_b, nu_b
) -> tuple[np.ndarray, np.ndarray]:
    """(total, load-dependent) power loss of every bearing [W], each (steps, n_bearings).

    ``groups`` as :func:`thermal_core.losses.elements.bearing_groups` gives them; Fr, Fa the
    bearing loads [N], w_b the bearing speeds [rad/s], nu_b the oil viscosity [m2/s].
    """
    P_tot = np.empty_like(Fr)
    P_load = np.empty_like(Fr)
    for btype, idx, d, D, B, series, C0, kw in groups:
        M = bearing_model(
            btype, d, D, B, series, C0, Fr[:, idx], Fa[:, idx], w_b[:, idx], nu_b[:, idx],
            **kw,
        )  # fmt: skip
        aw = np.abs(w_b[:, idx])
        P_load[:, idx] = M.load_Nm * aw
        P_tot[:, idx] = (M.no_load_Nm + M.load_Nm) * aw
    return P_tot, P_load


def mesh_pitch_states(stages: list[StageData], T_near: list[np.ndarray],
                      w_in: np.ndarray) -> list[tuple]:
    """The Schlenk pitch-point state (line load, sum velocity, reduced radius;
    :func:`~thermal_core.losses.mesh.schlenk_pitch_point_state`) of every stage at the
    torques ``T_near`` on the input-side gears, as :func:`mesh_powers` evaluates them."""
    out = []
    for s, tn in zip(stages, T_near, strict=True):
        T_p = tn if s.near == "pinion" else tn * s.dw_pinion / s.dw_wheel
        w_p = w_in * s.sf_pinion
        out.append(schlenk_pitch_point_state(T_p, w_p, s.dw_pinion, s.b, s.alpha_wt,
                                             s.beta_b, s.u))
    return out
