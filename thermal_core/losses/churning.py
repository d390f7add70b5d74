"""No-load gear losses: churning after Changenet (2007, 2011) and ISO/TR 14179-1 windage.

SI inputs (m, rad/s, m2/s, kg/m3, rad); every function broadcasts over numpy arrays. The
immersion depth h is an input: computing it from a chamber oil volume needs the geometry.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

__all__ = [
    "CHURNING_MODELS",
    "G_STANDARD",
    "OMEGA_STANDSTILL",
    "RE_CRITICAL",
    "UPSILON_HIGH",
    "UPSILON_LOW",
    "WINDAGE_MODELS",
    "churning_moment_coefficient_changenet_2011",
    "churning_power_changenet_2011",
    "churning_torque_changenet_2011",
    "immersed_surface_changenet",
    "windage_power_iso14179_1",
]

G_STANDARD = 9.80665
#: Bounds of the transition band of the centrifugal parameter Upsilon [m/s2] (Changenet 2011).
UPSILON_LOW = 750.0
UPSILON_HIGH = 1250.0
#: Assumption: |omega| at or below this value [rad/s] is standstill (C_m and T set to 0); it
#: keeps Fr^-0.88 finite (T ~ omega^0.24...0.59 -> 0 anyway).
OMEGA_STANDSTILL = 1e-6
#: Critical Reynolds number separating the laminar and turbulent rows of the C_m table.
RE_CRITICAL = 4000.0


def _clipped_depth(h: Any, R_p: Any) -> np.ndarray:
    """Immersion depth clipped to [0, 2 R_p] (rule documented in immersed_surface_changenet)."""
    return np.minimum(np.maximum(h, 0.0), 2.0 * np.asarray(R_p, dtype=float))


def immersed_surface_changenet(
    R_p: Any, b: Any, h: Any, z: Any, h_t: Any, alpha: Any, beta: Any
) -> Any:
    """Immersed surface S_m of a dipping gear (Changenet & Velex 2007).

    S_m = R_p^2 (2 theta - sin 2 theta) + 2 R_p theta b + 2 z theta h_t b / (pi cos alpha cos beta)

    with theta = arccos(1 - h/R_p) the immersion half-angle: the two faces (two circular
    segments), the periphery (arc 2 R_p theta times b) and the flanks of the z theta / pi
    immersed teeth.

    Parameters
    ----------
    R_p : array_like
        Pitch radius [m].
    b : array_like
        Face width [m].
    h : array_like
        Immersion depth below the lowest point of the pitch circle [m]. h <= 0 gives 0;
        h > 2 R_p is clipped to 2 R_p (fully immersed: theta = pi).
    z : array_like
        Number of teeth [-].
    h_t : array_like
        Tooth height [m].
    alpha : array_like
        Pressure angle [rad] (Assumption: the normal pressure angle).
    beta : array_like
        Helix angle [rad].

    Returns
    -------
    S_m : ndarray
        Wetted surface [m2].

    Notes
    -----
    Deviation from the implementation read (``Blank_Changenet.m``, physics.md 3.1 [V:code]):
    that code writes the periphery term as R_p b theta; the arc length of the immersed
    periphery is 2 R_p theta, so 2 R_p theta b is used here (physics.md open item 2).

    References
    ----------
    Changenet, C., Velex, P., "A model for the prediction of churning losses in geared
    transmissions - preliminary results", J. Mech. Des. 129 (2007) 128-133,
    doi:10.1115/1.2403727.
    """
    R_p = np.asarray(R_p, dtype=float)
    hc = _clipped_depth(h, R_p)
    theta = np.arccos(1.0 - hc / R_p)
    return (
        R_p**2 * (2.0 * theta - np.sin(2.0 * theta))
        + 2.0 * R_p * theta * b
        + 2.0
        * np.asarray(z, dtype=float)
        * theta
        * h_t
        * b
        / (np.pi * np.cos(alpha) * np.cos(beta))
    )


def churning_moment_coefficient_changenet_2011(
    omega: Any, R_p: Any, b: Any, m: Any, h: Any, V0: Any, nu: Any, g: float = G_STANDARD
) -> Any:
    """Dimensionless churning moment C_m with four flow regimes (Changenet et al. 2011).

    Re = |omega| R_p b / nu,  Fr = omega^2 R_p / g,  Upsilon = omega^2 (R_p b m)^(1/3),  D = 2 R_p:

    ==========================  ====================================================================
    Re < 4000, Upsilon < 750    1.366 (h/D)^0.45 (V0/D^3)^0.1 Re^-0.21 Fr^-0.6 (b/D)^0.21
    Re >= 4000, Upsilon < 750   0.239 (h/D)^0.45 (V0/D^3)^0.1 Fr^-0.6 (b/D)^0.21
    Re < 4000, Upsilon > 1250   20.797 (h/D)^0.1 (V0/D^3)^-0.35 Re^-0.21 Fr^-0.88 (b/D)^0.85
    Re >= 4000, Upsilon > 1250  3.644 (h/D)^0.1 (V0/D^3)^-0.35 Fr^-0.88 (b/D)^0.85
    750 <= Upsilon <= 1250      linear in Upsilon between the two rows of the same Re branch
    ==========================  ====================================================================

    Parameters
    ----------
    omega : array_like
        Angular speed of the gear [rad/s] (sign ignored).
    R_p : array_like
        Pitch radius [m].
    b : array_like
        Face width [m].
    m : array_like
        Module [m].
    h : array_like
        Immersion depth [m], clipped to [0, 2 R_p].
    V0 : array_like
        Oil volume of the sump the gear dips into [m3].
    nu : array_like
        Kinematic oil viscosity [m2/s].
    g : float
        Gravitational acceleration [m/s2].

    Returns
    -------
    C_m : ndarray
        Churning moment coefficient [-]; 0 where |omega| <= OMEGA_STANDSTILL or h <= 0.

    Notes
    -----
    - Regime table and interpolation as implemented in ``Blank_Changenet.m`` (code-index id
      33251499347, physics.md 3.1 [V:code]). In the band both rows are evaluated at the actual
      state and blended with w = (Upsilon - 750)/500, so C_m is continuous at 750 and 1250.
    - The 4000 rows meet continuously: 1.366 * 4000^-0.21 = 0.2396 ~ 0.239 and
      20.797 * 4000^-0.21 = 3.645 ~ 3.644.
    - The b/D factor of the laminar row and the Re/Upsilon definitions still need a check
      against the 2011 paper (physics.md open item 2).

    References
    ----------
    Changenet, C., Velex, P., J. Mech. Des. 129 (2007) 128-133, doi:10.1115/1.2403727;
    Changenet, C., Leprince, G., Ville, F., Velex, P., "A note on flow regimes and churning
    loss modeling", J. Mech. Des. 133 (2011) 121009, doi:10.1115/1.4005330.
    """
    fast = _compiled_coefficient(omega, R_p, b, m, h, V0, nu, g)
    if fast is not None:
        return fast
    return _churning_coefficient_numpy(omega, R_p, b, m, h, V0, nu, g)


def _compiled_coefficient(omega, R_p, b, m, h, V0, nu, g):
    """:func:`churning_moment_coefficient_changenet_2011` by the compiled kernel
    :func:`~thermal_core.losses.kernels.churning_coefficient_kernel` (the same operations,
    the same numbers) for the loss model's arrays: ``omega``, ``h``, ``nu`` of shape
    (steps, n_gears), ``R_p``, ``b``, ``m`` of shape (n_gears,), ``V0`` and ``g`` scalars;
    None for other shapes (then the numpy function)."""
    arrays = [np.asarray(x) for x in (omega, h, nu, R_p, b, m, V0)]
    if not (arrays[0].ndim == 2 and all(x.shape == arrays[0].shape for x in arrays[1:3])
            and all(x.shape == arrays[0].shape[1:] for x in arrays[3:6])
            and arrays[6].ndim == 0 and np.ndim(g) == 0
            and all(x.dtype.kind == "f" for x in arrays[:6])):
        return None
    from thermal_core.compiled_math import kernel_array
    from thermal_core.losses.kernels import churning_coefficient_kernel

    w, hh, nn, R_p, b, m = (kernel_array(x) for x in arrays[:6])
    D = 2.0 * R_p  # the per-gear factors as the numpy function forms them
    VD = np.asarray(V0, dtype=float) / D**3
    bD = b / D
    out = np.empty(w.shape)
    churning_coefficient_kernel(w, hh, nn, R_p, b, np.cbrt(R_p * b * m), VD**0.1, VD**-0.35,
                                bD**0.21, bD**0.85, float(g), float(OMEGA_STANDSTILL),
                                float(RE_CRITICAL), float(UPSILON_LOW),
                                1.0 / (UPSILON_HIGH - UPSILON_LOW), out)
    return out


def _churning_coefficient_numpy(omega, R_p, b, m, h, V0, nu, g):
    """The numpy form of :func:`churning_moment_coefficient_changenet_2011` (the reference
    of the compiled kernel; any shapes that broadcast)."""
    R_p = np.asarray(R_p, dtype=float)
    w_abs = np.abs(np.asarray(omega, dtype=float))
    hc = _clipped_depth(h, R_p)
    active = (w_abs > OMEGA_STANDSTILL) & (hc > 0.0)
    # Safe values where inactive; the result is zeroed there at the end.
    w_s = np.where(active, w_abs, 1.0)
    h_s = np.where(active, hc, R_p)
    D = 2.0 * R_p
    Re = w_s * R_p * b / np.asarray(nu, dtype=float)
    Fr = w_s**2 * R_p / g
    ups = w_s**2 * np.cbrt(R_p * b * m)
    hD = h_s / D
    VD = np.asarray(V0, dtype=float) / D**3
    bD = b / D
    laminar = Re < RE_CRITICAL
    re_term = Re**-0.21
    k_low = np.where(laminar, 1.366 * re_term, 0.239)
    k_high = np.where(laminar, 20.797 * re_term, 3.644)
    c_low = k_low * hD**0.45 * VD**0.1 * Fr**-0.6 * bD**0.21
    c_high = k_high * hD**0.1 * VD**-0.35 * Fr**-0.88 * bD**0.85
    w = np.minimum(np.maximum((ups - UPSILON_LOW) * (1.0 / (UPSILON_HIGH - UPSILON_LOW)), 0.0), 1.0)
    C_m = c_low + w * (c_high - c_low)
    return np.where(active, C_m, 0.0)


def churning_torque_changenet_2011(
    omega: Any,
    R_p: Any,
    b: Any,
    m: Any,
    h: Any,
    V0: Any,
    rho: Any,
    nu: Any,
    z: Any,
    h_t: Any,
    alpha: Any,
    beta: Any,
    g: float = G_STANDARD,
) -> Any:
    """Churning torque of a dipping gear, Changenet & Velex (2007) / Changenet et al. (2011).

    T_ch = 1/2 rho omega^2 R_p^3 S_m C_m

    Parameters
    ----------
    omega : array_like
        Angular speed [rad/s] (sign ignored).
    R_p : array_like
        Pitch radius [m].
    b : array_like
        Face width [m].
    m : array_like
        Module [m] (normal module; Assumption where the paper's module definition differs).
    h : array_like
        Immersion depth [m]; h <= 0 gives 0, h > 2 R_p is clipped to 2 R_p.
    V0 : array_like
        Oil volume of the sump [m3].
    rho : array_like
        Oil density [kg/m3].
    nu : array_like
        Kinematic oil viscosity [m2/s].
    z : array_like
        Number of teeth [-].
    h_t : array_like
        Tooth height [m].
    alpha : array_like
        Pressure angle [rad].
    beta : array_like
        Helix angle [rad].
    g : float
        Gravitational acceleration [m/s2].

    Returns
    -------
    T_ch : ndarray
        Magnitude of the resisting torque [N m], >= 0.

    Notes
    -----
    C_m: churning_moment_coefficient_changenet_2011; S_m: immersed_surface_changenet.
    Laminar rows: T ~ rho nu^0.21 and ~ (h/D)^0.45; centrifugal rows: no viscosity dependence,
    T ~ (h/D)^0.1 and falls as the sump volume grows. Apply per immersed gear.

    References
    ----------
    See churning_moment_coefficient_changenet_2011.
    """
    C_m = churning_moment_coefficient_changenet_2011(omega, R_p, b, m, h, V0, nu, g)
    S_m = immersed_surface_changenet(R_p, b, h, z, h_t, alpha, beta)
    R_p = np.asarray(R_p, dtype=float)
    return 0.5 * np.asarray(rho) * np.square(omega) * R_p**3 * S_m * C_m


def churning_power_changenet_2011(
    omega: Any,
    R_p: Any,
    b: Any,
    m: Any,
    h: Any,
    V0: Any,
    rho: Any,
    nu: Any,
    z: Any,
    h_t: Any,
    alpha: Any,
    beta: Any,
    g: float = G_STANDARD,
) -> Any:
    """Churning power loss P_ch = T_ch |omega| [W] (Changenet 2007/2011).

    Parameters and references: see churning_torque_changenet_2011.

    Returns
    -------
    P_ch : ndarray
        Power loss [W], >= 0.
    """
    T = churning_torque_changenet_2011(omega, R_p, b, m, h, V0, rho, nu, z, h_t, alpha, beta, g)
    return T * np.abs(omega)


def windage_power_iso14179_1(
    omega: Any,
    D: Any,
    b: Any,
    beta: Any,
    m_t: Any,
    nu: Any,
    f_g: Any,
    A_g: Any = 0.2,
    R_f: Any = None,
    beta_min: float = np.deg2rad(5.0),
) -> Any:
    """Gear windage and churning power P_WG1 + P_WG2 after ISO/TR 14179-1.

    P_WG1 = 1.474 f_g nu n^3 D^5.7 / (A_g 1e26)                       [kW]  (faces)
    P_WG2 = 7.37 f_g nu n^3 D^4.7 b (R_f / sqrt(tan beta)) / (A_g 1e26)  [kW]  (teeth)

    in the TR's units (nu in cSt = mm2/s, n in 1/min, D and b in mm); this function takes SI
    and converts inside, and returns W.

    Parameters
    ----------
    omega : array_like
        Angular speed [rad/s] (sign ignored); n = 60 |omega| / (2 pi).
    D : array_like
        Outside (tip) diameter [m].
    b : array_like
        Face width [m].
    beta : array_like
        Helix angle [rad]; |beta| is held >= beta_min.
    m_t : array_like
        Transverse module [m].
    nu : array_like
        Kinematic oil viscosity at the sump temperature [m2/s].
    f_g : array_like
        Dip factor of the TR, 0...1 (0: gear not dipping, 1: fully submerged) [-].
    A_g : array_like
        Arrangement constant [-]. Assumption [GK] unverified: 0.2.
    R_f : array_like or None
        Roughness factor [-]; None gives R_f = 7.93 - 4.648/m_t[mm] (Assumption [GK] unverified).
    beta_min : float
        Assumption: lower bound of |beta| [rad] (5 deg) so that spur gears (beta = 0) give a
        finite P_WG2; the TR's own rule for spur gears was not available.

    Returns
    -------
    P_WG : ndarray
        Power loss [W], >= 0.

    Notes
    -----
    Coefficients as implemented in eMach ``devTransmissionModel_Lund_eq.m`` citing the TR
    (physics.md 1.2 [V:code]); A_g and R_f are [GK] unverified, and so is the reading of
    f_g as 0 (not dipping) ... 1 (fully submerged). For a gear running out of the bath the
    caller chooses f_g (Assumption, e.g. a small oil-mist share); with f_g = 0 the term is
    zero. Under dip lubrication at EV speeds windage is normally negligible next to churning
    (physics.md 3.2 [GK] unverified).

    References
    ----------
    ISO/TR 14179-1:2001, "Gears - Thermal capacity - Part 1: Rating gear drives with thermal
    equilibrium at 95 C sump temperature" (AGMA 6123 lineage).
    """
    n = np.abs(np.asarray(omega, dtype=float)) * (60.0 / (2.0 * np.pi))
    D_mm = 1e3 * np.asarray(D, dtype=float)
    b_mm = 1e3 * np.asarray(b, dtype=float)
    nu_cSt = 1e6 * np.asarray(nu, dtype=float)
    m_t_mm = 1e3 * np.asarray(m_t, dtype=float)
    if R_f is None:
        R_f = 7.93 - 4.648 / m_t_mm
    tan_b = np.tan(np.maximum(np.abs(beta), beta_min))
    common = np.asarray(f_g) * nu_cSt * n**3 / (np.asarray(A_g) * 1e26)
    P1_kW = 1.474 * common * D_mm**5.7
    P2_kW = 7.37 * common * D_mm**4.7 * b_mm * np.asarray(R_f) / np.sqrt(tan_b)
    return 1e3 * (P1_kW + P2_kW)


#: Churning torque models, signature
#: (omega, R_p, b, m, h, V0, rho, nu, z, h_t, alpha, beta) -> T [N m].
CHURNING_MODELS: dict[str, Callable[..., Any]] = {
    "changenet2011": churning_torque_changenet_2011,
}

#: Windage power models, signature (omega, D, b, beta, m_t, nu, f_g, ...) -> P [W].
WINDAGE_MODELS: dict[str, Callable[..., Any]] = {
    "iso14179_1": windage_power_iso14179_1,
}
