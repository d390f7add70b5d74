"""Rolling-bearing friction torque after the SKF 2004 model (SKF General Catalogue).

Series constants of deep-groove ball bearings, the geometry constants K_z and K_L, the
default full-film friction, the G_rr/G_sl functions by bearing type, the seal moment and
:func:`bearing_torque_skf2004`.

Inputs are SI: d, D, B in m, forces in N, angular speed omega in rad/s (the speed n in
1/min of the catalogue formulas is n = 60 |omega| / (2 pi)), kinematic viscosity in m2/s.
Outputs are torques in N m (``BearingTorque``); the catalogue formulas are written in
N mm, mm, 1/min and mm2/s and the conversion is done inside.

References
----------
SKF Group, "General Catalogue 6000 EN" (2005), section "Friction".
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from functools import lru_cache
from typing import Any

import numpy as np

from thermal_core.errors import ConfigError
from thermal_core.losses.bearings.common import (
    _RPM_PER_RAD_S,
    BearingTorque,
    _check_type,
    _require_Y,
)

__all__ = [
    "DGBB_SERIES_CONSTANTS_SKF",
    "bearing_torque_skf2004",
]

# ---------------------------------------------------------------------------------------------
# SKF 2004 model
# ---------------------------------------------------------------------------------------------

#: SKF 2004 constants (R1, R2, S1, S2) of deep-groove ball bearings by series, for M in N mm,
#: d_m in mm, F in N. Source: physics.md 4.1, a Python ``Bearing`` dataclass (code-index id
#: 42041437411) [V:code]; SKF General Catalogue 6000 (2005), "The SKF model for calculating
#: the frictional moment".
DGBB_SERIES_CONSTANTS_SKF: dict[str, tuple[float, float, float, float]] = {}
for _names, _consts in (
    (("2", "3"), (4.4e-7, 1.7, 2.00e-3, 100.0)),
    (("42", "43"), (5.4e-7, 0.96, 3.00e-3, 40.0)),
    (("60", "630"), (4.1e-7, 1.7, 3.73e-3, 14.6)),
    (("62", "622"), (3.9e-7, 1.7, 3.23e-3, 36.5)),
    (("63", "623"), (3.7e-7, 1.7, 2.84e-3, 92.8)),
    (("64",), (3.6e-7, 1.7, 2.43e-3, 198.0)),
    (("160", "161"), (4.3e-7, 1.7, 4.63e-3, 4.25)),
    (("617", "618", "628", "637", "638"), (4.7e-7, 1.7, 6.50e-3, 0.78)),
    (("619", "639"), (4.3e-7, 1.7, 4.75e-3, 3.6)),
):
    for _n in _names:
        DGBB_SERIES_CONSTANTS_SKF[_n] = _consts
del _names, _consts, _n

#: K_z geometry constants of the SKF model (drag and replenishment terms). DGBB and four-point
#: 3.1, CRB 5.1, TRB 6 (physics.md 4.1 [V:code]). Assumption: the angular-contact ball bearing
#: is modelled as the four-point bearing (see bearing_torque_skf2004), hence K_z = 3.1.
_K_Z = {
    "deep_groove_ball": 3.1,
    "angular_contact_ball": 3.1,
    "four_point_contact_ball": 3.1,
    "cylindrical_roller": 5.1,
    "tapered_roller": 6.0,
}
#: K_L roller-bearing constants: CRB 0.65 [V:code], TRB 0.7 [GK] unverified.
_K_L = {"cylindrical_roller": 0.65, "tapered_roller": 0.7}

#: Default mu_EHL (SKF catalogue, physics.md 4.1 [V:cat]): CRB 0.02, TRB 0.002, other types
#: 0.05 with mineral oil (0.04 synthetic oil, 0.1 transmission fluids: pass mu_EHL explicitly).
_MU_EHL_DEFAULT = {
    "deep_groove_ball": 0.05,
    "angular_contact_ball": 0.05,
    "four_point_contact_ball": 0.05,
    "cylindrical_roller": 0.02,
    "tapered_roller": 0.002,
}

# Cylindrical roller bearing constants of NJ 406 (physics.md 4.1 [V:code Gear-Calculation]).
_CRB_R1, _CRB_S1, _CRB_S2 = 1.0e-6, 0.16, 0.0015
# Four-point contact ball bearing QJ 308 (physics.md 4.1 [V:code]).
_QJ_R1, _QJ_R2, _QJ_R3 = 4.78e-7, 2.42, 1.40e-12
_QJ_S1, _QJ_S2, _QJ_S3 = 1.20e-2, 0.9, 1.40e-12
# Tapered roller bearings. Assumption [GK] unverified: mid-range values of the typical ranges
# quoted in physics.md 4.1 (R1 1.5-1.8e-6, R2 10.9, S1 0.017-0.05, S2 2); take the series
# values from the SKF table when available (physics.md open item 3).
_TRB_R1, _TRB_R2, _TRB_S1, _TRB_S2 = 1.7e-6, 10.9, 0.03, 2.0


#: Axial loads at or below this value [N] use the F_a = 0 branch of the DGBB formulas
#: (avoids a zero contact angle alpha_F for vanishing F_a).
_FA_ZERO_N = 1e-3


@lru_cache(maxsize=256)
def _series_constants(series: str | tuple[str, ...]) -> tuple[Any, ...]:
    names = (series,) if isinstance(series, str) else series
    rows = []
    for s in names:
        if s not in DGBB_SERIES_CONSTANTS_SKF:
            raise ConfigError("bearing.series", s, f"known: {', '.join(DGBB_SERIES_CONSTANTS_SKF)}")
        rows.append(DGBB_SERIES_CONSTANTS_SKF[s])
    if isinstance(series, str):
        return rows[0]
    return tuple(np.array(rows, dtype=float).T)


def _g_deep_groove(d_m, Fr, Fa, n, C0, series, Y):
    R1, R2, S1, S2 = _series_constants(series if isinstance(series, str) else tuple(series))
    fa_pos = Fa > _FA_ZERO_N
    Fa_s = np.where(fa_pos, Fa, 1.0)
    # contact angle alpha_F = 24.6 (F_a/C_0)^0.24 deg; F_a/sin(alpha_F) is 0 where F_a = 0
    Fa_over_sin = Fa / np.sin((24.6 * np.pi / 180.0) * (Fa_s / C0) ** 0.24)
    G_rr = R1 * d_m**1.96 * (Fr + R2 * Fa_over_sin) ** 0.54
    G_sl = S1 * np.where(
        fa_pos,
        d_m**-0.145 * np.cbrt(Fr**5 + S2 * d_m**1.5 * Fa**3 * Fa_over_sin),
        d_m**-0.26 * Fr ** (5.0 / 3.0),
    )
    return G_rr, G_sl


def _g_four_point(d_m, Fr, Fa, n, C0, series, Y):
    Fg_rr = _QJ_R3 * d_m**4 * n**2
    Fg_sl = _QJ_S3 * d_m**4 * n**2
    G_rr = _QJ_R1 * d_m**1.97 * (Fr + Fg_rr + _QJ_R2 * Fa) ** 0.54
    G_sl = _QJ_S1 * d_m**0.26 * ((Fr + Fg_sl) ** (4.0 / 3.0) + _QJ_S2 * Fa ** (4.0 / 3.0))
    return G_rr, G_sl


def _g_cylindrical(d_m, Fr, Fa, n, C0, series, Y):
    G_rr = _CRB_R1 * d_m**2.41 * Fr**0.31
    G_sl = _CRB_S1 * d_m**0.9 * Fa + _CRB_S2 * d_m * Fr
    return G_rr, G_sl


def _g_tapered(d_m, Fr, Fa, n, C0, series, Y):
    G_rr = _TRB_R1 * d_m**2.38 * (Fr + _TRB_R2 * Y * Fa) ** 0.31
    G_sl = _TRB_S1 * d_m**0.82 * (Fr + _TRB_S2 * Y * Fa)
    return G_rr, G_sl


_G_FUNCS: dict[str, Callable[..., tuple[Any, Any]]] = {
    "deep_groove_ball": _g_deep_groove,
    "angular_contact_ball": _g_four_point,
    "four_point_contact_ball": _g_four_point,
    "cylindrical_roller": _g_cylindrical,
    "tapered_roller": _g_tapered,
}


def _seal_constants_skf(bearing_type: str, D_mm: Any) -> tuple[Any, Any, Any]:
    """(K_S1, K_S2, beta) of the SKF seal moment M_seal = K_S1 d_s^beta + K_S2 [N mm]."""
    if bearing_type == "deep_groove_ball":
        D_mm = np.asarray(D_mm, dtype=float)
        conds = [D_mm <= 62.0, D_mm <= 80.0, D_mm <= 100.0]
        K_S1 = np.select(conds, [0.023, 0.018, 0.018], 0.018)
        K_S2 = np.select(conds, [2.0, 20.0, 15.0], 0.0)
        return K_S1, K_S2, 2.25
    if bearing_type in ("angular_contact_ball", "four_point_contact_ball"):
        return 0.014, 10.0, 2.0
    if bearing_type == "cylindrical_roller":
        return 0.032, 50.0, 2.0
    raise ConfigError("bearing.d_seal", bearing_type, "no SKF seal constants for this bearing type")



def bearing_torque_skf2004(
    bearing_type: str,
    d: Any,
    D: Any,
    B: Any,
    series: str | Sequence[str],
    C0: Any,
    Fr: Any,
    Fa: Any,
    omega: Any,
    nu: Any,
    *,
    V_M: Any = 0.0,
    K_rs: float = 3e-8,
    mu_bl: float = 0.15,
    mu_EHL: Any = None,
    Y: Any = None,
    d_seal: Any = None,
    n_rows: int = 1,
) -> BearingTorque:
    """Bearing friction torque after the SKF 2004 model (SKF General Catalogue).

    M = phi_ish phi_rs M_rr + M_sl + M_seal + M_drag  [N mm in the catalogue]

    - M_rr = G_rr (nu n)^0.6;  phi_ish = 1 / (1 + 1.84e-9 (n d_m)^1.28 nu^0.64);
      phi_rs = exp(-K_rs nu n (d + D) sqrt(K_z / (2 (D - d))))
    - M_sl = G_sl mu_sl;  mu_sl = phi_bl mu_bl + (1 - phi_bl) mu_EHL;
      phi_bl = exp(-2.6e-8 (n nu)^1.4 d_m)
    - M_drag = V_M K_ball d_m^5 n^2 (ball) or 10 V_M K_roll B d_m^4 n^2 (roller),
      K_ball = i_rw K_z (d + D)/(D - d) 1e-12, K_roll = K_L K_z (d + D)/(D - d) 1e-12
    - M_seal = K_S1 d_s^beta + K_S2 (contact seal integrated in the bearing, SKF 2006)

    with n in 1/min, nu in mm2/s, d, D, B, d_m = (d + D)/2 in mm and F in N.

    G_rr, G_sl by type:

    - deep_groove_ball (K_z 3.1), F_a = 0: G_rr = R1 d_m^1.96 F_r^0.54,
      G_sl = S1 d_m^-0.26 F_r^(5/3); F_a > 0: alpha_F = 24.6 (F_a/C_0)^0.24 deg,
      G_rr = R1 d_m^1.96 (F_r + R2 F_a / sin alpha_F)^0.54,
      G_sl = S1 d_m^-0.145 (F_r^5 + S2 d_m^1.5 F_a^4 / sin alpha_F)^(1/3); R1, R2, S1, S2
      from DGBB_SERIES_CONSTANTS_SKF.
    - four_point_contact_ball (QJ 308 constants): G_rr = R1 d_m^1.97 (F_r + R3 d_m^4 n^2 +
      R2 F_a)^0.54, G_sl = S1 d_m^0.26 ((F_r + S3 d_m^4 n^2)^(4/3) + S2 F_a^(4/3)).
    - angular_contact_ball: Assumption: same form and QJ 308 constants as the four-point
      bearing (SKF's angular-contact form has this structure; its series constants were not
      available).
    - cylindrical_roller (NJ 406 constants, K_z 5.1, K_L 0.65): G_rr = R1 d_m^2.41 F_r^0.31,
      G_sl = S1 d_m^0.9 F_a + S2 d_m F_r. Assumption: used for every CRB series.
    - tapered_roller (K_z 6, K_L 0.7): G_rr = R1 d_m^2.38 (F_r + R2 Y F_a)^0.31,
      G_sl = S1 d_m^0.82 (F_r + S2 Y F_a). [GK] unverified constants (mid-range values).

    Parameters
    ----------
    bearing_type : str
        One of BEARING_TYPES.
    d, D, B : array_like
        Bore, outside diameter and width [m].
    series : str or sequence of str
        Dimension series (deep-groove ball bearings only, e.g. "62"); ignored otherwise.
    C0 : array_like
        Basic static load rating [N] (deep-groove ball bearings only).
    Fr, Fa : array_like
        Radial and axial load [N] (magnitudes are used).
    omega : array_like
        Angular speed [rad/s] (sign ignored).
    nu : array_like
        Kinematic viscosity of the oil at the bearing temperature [m2/s].
    V_M : array_like
        SKF drag-loss factor [-] from the SKF diagram versus oil level H/d_m (about 1.2e-3
        fully submerged, 1.49e-4 in Fernandes' setup, physics.md 4.1). Default 0: no bath
        drag (bearing above the oil level).
    K_rs : float
        Replenishment/starvation constant: 3e-8 (low-level oil bath, jet) or 6e-8 (grease,
        oil-air).
    mu_bl : float
        Boundary friction coefficient (SKF: 0.15; some codes use 0.12).
    mu_EHL : array_like or None
        Full-film friction coefficient; None takes the SKF value per type for mineral oil.
    Y : array_like or None
        Axial load factor of a tapered roller bearing [-] (required for tapered_roller).
    d_seal : array_like or None
        Seal counterface diameter of an integrated contact seal [m]; None: no seal moment.
    n_rows : int
        Number of ball rows i_rw (ball bearings).

    Returns
    -------
    BearingTorque
        no_load_Nm = drag + seal, load_Nm = phi_ish phi_rs M_rr + M_sl [N m].

    Notes
    -----
    Validity: oil-lubricated bearings under at least the SKF minimum load. The seal moment is
    applied only while the bearing turns. Sources: SKF General Catalogue 6000 (2005/2006)
    via the implementations in Gear-Calculation ``GearC/bearings.py``,
    ``Getrieberechnung_Einstufig.m`` and a Python ``Bearing`` dataclass (physics.md 4.1
    [V:code], [V:cat] for mu_EHL); seal constants from Thermca citing SKF 2006 [V:code].

    This function is longer than the others because of its docstring (the model equations
    by bearing type and fifteen parameters); the computation itself is split into
    ``_load_moment_skf``, ``_drag_moment_skf`` and ``_seal_moment_skf``.

    References
    ----------
    SKF Group, "General Catalogue 6000 EN" (2005), section "Friction"; Fernandes, Marques,
    Martins, Seabra, "Gearbox power loss. Part I", Tribol. Int. 88 (2015) 298-308,
    doi:10.1016/j.triboint.2014.11.017.
    """
    _check_type(bearing_type)
    Yv = _require_Y(bearing_type, Y)
    d_mm = 1e3 * np.asarray(d, dtype=float)
    D_mm = 1e3 * np.asarray(D, dtype=float)
    d_m = 0.5 * (d_mm + D_mm)
    n = np.abs(np.asarray(omega, dtype=float)) * _RPM_PER_RAD_S
    nu_mm = 1e6 * np.asarray(nu, dtype=float)
    Fr = np.abs(np.asarray(Fr, dtype=float))
    Fa = np.abs(np.asarray(Fa, dtype=float))
    G_rr, G_sl = _G_FUNCS[bearing_type](d_m, Fr, Fa, n, np.asarray(C0, dtype=float), series, Yv)
    load = _load_moment_skf(
        bearing_type, d_mm, D_mm, d_m, n, nu_mm, G_rr, G_sl, K_rs, mu_bl, mu_EHL
    )
    no_load = _drag_moment_skf(bearing_type, d_mm, D_mm, d_m, n, B, V_M, n_rows)
    if d_seal is not None:
        no_load = no_load + _seal_moment_skf(bearing_type, D_mm, n, d_seal)
    return BearingTorque(no_load_Nm=1e-3 * no_load, load_Nm=1e-3 * load)


def _load_moment_skf(bearing_type, d_mm, D_mm, d_m, n, nu_mm, G_rr, G_sl, K_rs, mu_bl, mu_EHL):
    """phi_ish phi_rs M_rr + M_sl [N mm] of the SKF 2004 model (inputs in mm, 1/min, mm2/s)."""
    a, b, mu_sl = _speed_factors_skf(bearing_type, d_mm, D_mm, d_m, n, nu_mm, K_rs, mu_bl,
                                     mu_EHL)
    return a * (G_rr * b) + G_sl * mu_sl


def _speed_factors_skf(bearing_type, d_mm, D_mm, d_m, n, nu_mm, K_rs, mu_bl, mu_EHL):
    """The factors of the SKF 2004 load moment that depend on speed and viscosity only:
    (phi_ish phi_rs, (nu n)^0.6, mu_sl) with M_rr = G_rr (nu n)^0.6, M_sl = G_sl mu_sl.

    phi_ish = 1 / (1 + 1.84e-9 (n d_m)^1.28 nu^0.64), phi_rs = exp(-K_rs nu n (d + D)
    sqrt(K_z / (2 (D - d)))), mu_sl = phi_bl mu_bl + (1 - phi_bl) mu_EHL, phi_bl =
    exp(-2.6e-8 (n nu)^1.4 d_m) (SKF General Catalogue 6000 (2005); inputs in mm, 1/min,
    mm2/s).
    """
    K_z = _K_Z[bearing_type]
    nun = nu_mm * n
    phi_ish = 1.0 / (1.0 + 1.84e-9 * (n * d_m) ** 1.28 * nu_mm**0.64)
    phi_rs = np.exp(-K_rs * nun * (d_mm + D_mm) * np.sqrt(K_z / (2.0 * (D_mm - d_mm))))
    phi_bl = np.exp(-2.6e-8 * nun**1.4 * d_m)
    mu_e = _MU_EHL_DEFAULT[bearing_type] if mu_EHL is None else np.asarray(mu_EHL)
    return phi_ish * phi_rs, nun**0.6, phi_bl * mu_bl + (1.0 - phi_bl) * mu_e


def _drag_moment_skf(bearing_type, d_mm, D_mm, d_m, n, B, V_M, n_rows):
    """Drag moment M_drag [N mm] of the SKF 2004 model (ball or roller form; B in m)."""
    K_z = _K_Z[bearing_type]
    geo = (d_mm + D_mm) / (D_mm - d_mm)
    if bearing_type in _K_L:
        B_mm = 1e3 * np.asarray(B, dtype=float)
        K_roll = _K_L[bearing_type] * K_z * geo * 1e-12
        return 10.0 * np.asarray(V_M) * K_roll * B_mm * d_m**4 * n**2
    K_ball = n_rows * K_z * geo * 1e-12
    return np.asarray(V_M) * K_ball * d_m**5 * n**2


def _seal_moment_skf(bearing_type, D_mm, n, d_seal):
    """Seal moment K_S1 d_s^beta + K_S2 [N mm] while the bearing turns, 0 at rest (d_seal in m)."""
    K_S1, K_S2, beta = _seal_constants_skf(bearing_type, D_mm)
    d_s_mm = 1e3 * np.asarray(d_seal, dtype=float)
    return np.where(n > 0.0, K_S1 * d_s_mm**beta + K_S2, 0.0)
