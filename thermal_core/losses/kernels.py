"""Numba-compiled kernels of the gearbox loss model's load passes (loops over steps x elements).

The numpy functions they stand in for stay the reference (and the implementation every other
caller uses): the SKF 2004 rolling and sliding moments of
:func:`thermal_core.losses.bearings.skf2004.bearing_torque_skf2004` and the bearing loads of
:func:`thermal_core.losses.shaft_statics.bearing_loads` (helical mesh forces,
:func:`~thermal_core.losses.bearing_loads.helical_mesh_forces`, and the statics of a shaft on
two supports, :func:`~thermal_core.losses.bearing_loads.shaft_bearing_reactions`). The
kernels restate the same formulas with the same operations in the same order, without the
temporaries of the array expressions; every factor that does not depend on the step comes in
precomputed by numpy (:mod:`thermal_core.losses.batch`), so the results are those of the
numpy functions bit for bit: numba does not contract products and sums into fused
multiply-adds, and ``pow``, ``exp``, ``sin``, ``cbrt`` and ``hypot`` are the C library's in
both (numpy builds whose SIMD versions of them are dispatched, e.g. with AVX-512, can differ
in the last bit; ``tests/unit/thermal_core/losses/test_loss_kernels.py`` allows 1e-13). The
bearing loads of a shaft with more than one force point stay with numpy: their moment sums
are matrix-vector products (BLAS, whose rounding depends on its kernels and the memory
layout), see :class:`thermal_core.losses.batch.ShaftLoads`.

:func:`skf2004_group_moments` gives the G_rr, G_sl of the SKF forms alone (for the lossless
first pass, whose loads depend on the load only; :func:`skf2004_group_powers` takes them
given), :func:`skf2004_speed_factors` the SKF factors that depend on speed and viscosity
(:func:`thermal_core.losses.bearings.skf2004._speed_factors_skf`). The churning moment
coefficient of Changenet et al. (2011) of the per-gear arrays of the loss model
(:func:`churning_coefficient_kernel`) restates
:func:`thermal_core.losses.churning.churning_moment_coefficient_changenet_2011` in the same
way (its per-gear factors computed by numpy as there).

Every function is compiled with ``@njit(cache=True)``; :func:`warm_loss_kernels` compiles
(or loads) them ahead of a simulation (``make install`` via
:mod:`thermal_core.solver.warm`).

References
----------
SKF Group, "General Catalogue 6000 EN" (2005), section "Friction" (SKF 2004 model).
Niemann, G., Winter, H., "Maschinenelemente Bd. II", Springer, 2nd ed. 1989, Ch. 21
(tooth forces of helical gears).
Statics of a beam on two supports, e.g. Gross, Hauger, Schroeder, Wall, "Technische
Mechanik 1: Statik", Springer.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from thermal_core.compiled_math import npmax as _npmax
from thermal_core.compiled_math import npmin as _npmin

__all__ = [
    "SKF_KIND_CYLINDRICAL",
    "SKF_KIND_DEEP_GROOVE",
    "SKF_KIND_FOUR_POINT",
    "SKF_KIND_TAPERED",
    "bearing_loads_kernel",
    "churning_coefficient_kernel",
    "skf2004_group_moments",
    "skf2004_group_powers",
    "skf2004_speed_factors",
    "warm_loss_kernels",
]

#: Kernel codes of the G_rr / G_sl forms of the SKF 2004 model (the constants rows ``cst`` of
#: :func:`skf2004_group_powers` per form are listed there).
SKF_KIND_DEEP_GROOVE = 0
SKF_KIND_FOUR_POINT = 1  # four-point and angular-contact ball bearings
SKF_KIND_CYLINDRICAL = 2
SKF_KIND_TAPERED = 3

#: Axial rules of :func:`bearing_loads_kernel` (keys of
#: :data:`thermal_core.losses.bearing_loads.AXIAL_LOAD_RULES`, and a single bearing).
RULE_CODES = {"A": 0, "B": 1, "cross_located": 2, "single": 3}

_FIVE_THIRDS = 5.0 / 3.0
_FOUR_THIRDS = 4.0 / 3.0


@njit(cache=True, inline="always")
def _skf_sin_unloaded(kind, cst):  # pragma: no cover - compiled
    """Per bearing of the deep-groove form: sin alpha_F at F_a = 1 N, the value its
    G_rr uses wherever F_a is at most ``fa_zero`` (computed as there)."""
    out = np.empty(cst.shape[1])
    if kind == 0:
        for j in range(cst.shape[1]):
            out[j] = math.sin(cst[7, j] * (1.0 / cst[2, j]) ** 0.24)
    return out


@njit(cache=True, inline="always")
def _skf_moments(kind, fr, fa, n_ij, cst, j, fa_zero, sin_1):  # pragma: no cover - compiled
    """(G_rr, G_sl) of one bearing and step of the SKF 2004 model (the forms and ``cst``
    rows of :func:`skf2004_group_powers`) from |F_r|, |F_a| [N] and the speed [1/min];
    ``sin_1`` of :func:`_skf_sin_unloaded`."""
    if kind == 0:
        if fa > fa_zero:
            fa_over_sin = fa / math.sin(cst[7, j] * (fa / cst[2, j]) ** 0.24)
        else:  # alpha_F at F_a = 1 N, the same for every step
            fa_over_sin = fa / sin_1[j]
        G_rr = cst[0, j] * (fr + cst[1, j] * fa_over_sin) ** 0.54
        if fa > fa_zero:
            G_sl = cst[3, j] * (cst[4, j] * np.cbrt(
                fr ** 5.0 + cst[5, j] * fa ** 3.0 * fa_over_sin))
        else:
            G_sl = cst[3, j] * (cst[6, j] * fr ** _FIVE_THIRDS)
    elif kind == 1:
        nn = n_ij * n_ij
        G_rr = cst[0, j] * (fr + cst[1, j] * nn + cst[4, j] * fa) ** 0.54
        G_sl = cst[3, j] * ((fr + cst[2, j] * nn) ** _FOUR_THIRDS
                            + cst[5, j] * fa ** _FOUR_THIRDS)
    elif kind == 2:
        G_rr = cst[0, j] * fr ** 0.31
        G_sl = cst[1, j] * fa + cst[2, j] * fr
    else:
        G_rr = cst[0, j] * (fr + cst[1, j] * fa) ** 0.31
        G_sl = cst[2, j] * (fr + cst[3, j] * fa)
    return G_rr, G_sl


@njit(cache=True)
def skf2004_group_moments(kind, Fr, Fa, cols, n, cst, fa_zero, G_rr,
                          G_sl):  # pragma: no cover - compiled
    """G_rr and G_sl of one bearing type of the SKF 2004 model into ``G_rr``, ``G_sl``
    (steps, group bearings), from the loads ``Fr``, ``Fa`` (steps, n_bearings) of the
    group's columns ``cols``: the forms and constants of :func:`skf2004_group_powers`
    (SKF General Catalogue 6000 (2005), "The SKF model for calculating the frictional
    moment")."""
    sin_1 = _skf_sin_unloaded(kind, cst)
    for i in range(Fr.shape[0]):
        for j in range(cols.shape[0]):
            c = cols[j]
            G_rr[i, j], G_sl[i, j] = _skf_moments(kind, abs(Fr[i, c]), abs(Fa[i, c]),
                                                  n[i, j], cst, j, fa_zero, sin_1)


@njit(cache=True)
def skf2004_group_powers(kind, Fr, Fa, cols, n, a, b, mu_sl, no_load_Nm, aw, cst, fa_zero,
                         P_tot, P_load, given, G_rr, G_sl):  # pragma: no cover - compiled
    """Power losses of one bearing type of the SKF 2004 model [W] into the columns ``cols``.

    M_load = phi_ish phi_rs G_rr (nu n)^0.6 + G_sl mu_sl [N mm], P_load = 1e-3 M_load
    |omega|, P_tot = (M_no-load + 1e-3 M_load) |omega| (SKF General Catalogue 6000 (2005),
    "The SKF model for calculating the frictional moment"; the formulas and sources of
    :func:`thermal_core.losses.bearings.skf2004.bearing_torque_skf2004`). G_rr and G_sl by
    ``kind`` from |F_r|, |F_a| [N] (``Fr``, ``Fa`` of shape (steps, n_bearings), the group's
    columns ``cols``):

    - SKF_KIND_DEEP_GROOVE: alpha_F = 24.6 (F_a/C_0)^0.24 deg, G_rr = R1 d_m^1.96 (F_r +
      R2 F_a / sin alpha_F)^0.54; G_sl = S1 d_m^-0.145 (F_r^5 + S2 d_m^1.5 F_a^3 F_a /
      sin alpha_F)^(1/3) where F_a > ``fa_zero``, else S1 d_m^-0.26 F_r^(5/3). ``cst`` rows:
      R1 d_m^1.96, R2, C_0, S1, d_m^-0.145, S2 d_m^1.5, d_m^-0.26, 24.6 pi / 180.
    - SKF_KIND_FOUR_POINT (QJ 308): G_rr = R1 d_m^1.97 (F_r + R3 d_m^4 n^2 + R2 F_a)^0.54,
      G_sl = S1 d_m^0.26 ((F_r + S3 d_m^4 n^2)^(4/3) + S2 F_a^(4/3)). Rows: R1 d_m^1.97,
      R3 d_m^4, S3 d_m^4, S1 d_m^0.26, R2, S2.
    - SKF_KIND_CYLINDRICAL (NJ 406): G_rr = R1 d_m^2.41 F_r^0.31, G_sl = S1 d_m^0.9 F_a +
      S2 d_m F_r. Rows: R1 d_m^2.41, S1 d_m^0.9, S2 d_m.
    - SKF_KIND_TAPERED: G_rr = R1 d_m^2.38 (F_r + R2 Y F_a)^0.31, G_sl = S1 d_m^0.82 (F_r +
      S2 Y F_a). Rows: R1 d_m^2.38, R2 Y, S1 d_m^0.82, S2 Y.

    The step-dependent factors come in per (step, group bearing): ``n`` [1/min] (four-point
    form), ``a`` = phi_ish phi_rs, ``b`` = (nu n)^0.6, ``mu_sl``, ``no_load_Nm`` (drag and
    seal [N m]) and ``aw`` = |omega| [rad/s].

    ``given``: G_rr and G_sl are read from ``G_rr``, ``G_sl`` (steps, group bearings; of
    :func:`skf2004_group_moments`, e.g. of the lossless first pass, whose loads depend on
    the load only) instead of computed from ``Fr``, ``Fa``.
    """
    steps = P_tot.shape[0]
    g = cols.shape[0]
    sin_1 = _skf_sin_unloaded(kind, cst)
    for i in range(steps):
        for j in range(g):
            c = cols[j]
            if given:
                Grr = G_rr[i, j]
                Gsl = G_sl[i, j]
            else:
                Grr, Gsl = _skf_moments(kind, abs(Fr[i, c]), abs(Fa[i, c]), n[i, j], cst, j,
                                        fa_zero, sin_1)
            load = 1e-3 * (a[i, j] * (Grr * b[i, j]) + Gsl * mu_sl[i, j])
            P_load[i, c] = load * aw[i, j]
            P_tot[i, c] = (no_load_Nm[i, j] + load) * aw[i, j]


@njit(cache=True, error_model="numpy")
def skf2004_speed_factors(nu, cols, n, c_ish, neg_K_rs, dD, sq, d_m, mu_bl, mu_e, a, b,
                          mu_sl):  # pragma: no cover - compiled
    """The SKF 2004 factors that depend on speed and viscosity only, into ``a`` = phi_ish
    phi_rs, ``b`` = (nu n)^0.6 and ``mu_sl`` (steps, group bearings):

    phi_ish = 1 / (1 + 1.84e-9 (n d_m)^1.28 nu^0.64), phi_rs = exp(-K_rs nu n (d + D)
    sqrt(K_z / (2 (D - d)))), mu_sl = phi_bl mu_bl + (1 - phi_bl) mu_EHL, phi_bl =
    exp(-2.6e-8 (n nu)^1.4 d_m) (SKF General Catalogue 6000 (2005), "The SKF model for
    calculating the frictional moment"; inputs in mm, 1/min, mm2/s), with the operations of
    :func:`thermal_core.losses.bearings.skf2004._speed_factors_skf` in its order. ``nu``
    [m2/s] (steps, n_bearings) of the group's columns ``cols``; ``n`` [1/min] and ``c_ish``
    = 1.84e-9 (n d_m)^1.28 per (step, group bearing), which depend on the speed only;
    per bearing ``neg_K_rs`` = -K_rs, ``dD`` = d + D, ``sq`` = sqrt(K_z / (2 (D - d))),
    ``d_m``, ``mu_bl``, ``mu_e`` = mu_EHL.
    """
    for i in range(n.shape[0]):
        for j in range(cols.shape[0]):
            nu_mm = 1e6 * nu[i, cols[j]]
            nun = nu_mm * n[i, j]
            phi_ish = 1.0 / (1.0 + c_ish[i, j] * nu_mm ** 0.64)
            phi_rs = math.exp(neg_K_rs[j] * nun * dD[j] * sq[j])
            phi_bl = math.exp(-2.6e-8 * nun ** 1.4 * d_m[j])
            a[i, j] = phi_ish * phi_rs
            b[i, j] = nun ** 0.6
            mu_sl[i, j] = phi_bl * mu_bl[j] + (1.0 - phi_bl) * mu_e[j]


@njit(cache=True)
def bearing_loads_kernel(T, d_w, tan_a, axial, cos_p, sin_p, shaft_pt, shaft_rule, shaft_b,
                         shaft_yA_gt_yB, px, pz, py, Fx, Fy, Fz, Fr, Fa):  # pragma: no cover
    """Mesh forces of every force point and the bearing loads [N] of the shafts with one.

    Mesh force of point p from the torque ``T[:, p]`` [N m] on its gear (Niemann/Winter
    Ch. 21, the formulas of :func:`~thermal_core.losses.bearing_loads.helical_mesh_forces`):
    F_tau = -2 T / d_w, F_r = |F_tau| tan alpha_wt, F_a = -h tan beta_w F_tau (``axial`` =
    -h tan beta_w), F_x = F_tau sin phi - F_r cos phi, F_z = -F_tau cos phi - F_r sin phi,
    into ``Fx``, ``Fy``, ``Fz`` (steps, n_points).

    Shaft s carries the one point ``shaft_pt[s]`` and the bearings ``shaft_b[s]`` (A, B).
    Two supports (statics of a rigid beam, the formulas of
    :func:`~thermal_core.losses.bearing_loads.shaft_bearing_reactions`, lever arms ``px``,
    ``pz``, ``py`` divided by the span): R_Bz = F_y p_z - F_z p_y, R_Bx = F_y p_x - F_x p_y,
    R_A = -F - R_B, F_r = |R|; the axial force |F_y| on A (rule 0), B (1) or, cross-located
    (2), on A when (F_y > 0) equals (y_A > y_B). A single bearing (3) takes
    F_r = |(F_x, F_z)| and F_a = |F_y|. Results into ``Fr``, ``Fa`` (steps, n_bearings).
    """
    steps = T.shape[0]
    n_pts = T.shape[1]
    for p in range(n_pts):
        for i in range(steps):
            F_tau = -2.0 * T[i, p] / d_w[p]
            F_r = abs(F_tau) * tan_a[p]
            Fy[i, p] = axial[p] * F_tau
            Fx[i, p] = F_tau * sin_p[p] - F_r * cos_p[p]
            Fz[i, p] = -F_tau * cos_p[p] - F_r * sin_p[p]
    for s in range(shaft_rule.shape[0]):
        p = shaft_pt[s]
        rule = shaft_rule[s]
        bA = shaft_b[s, 0]
        bB = shaft_b[s, 1]
        for i in range(steps):
            Sx = Fx[i, p]
            Sy = Fy[i, p]
            Sz = Fz[i, p]
            if rule == 3:
                Fr[i, bA] = math.hypot(Sx, Sz)
                Fa[i, bA] = abs(Sy)
                continue
            RBz = Sy * pz[p] - Sz * py[p]
            RBx = Sy * px[p] - Sx * py[p]
            RAx = -Sx - RBx
            RAz = -Sz - RBz
            Fr[i, bA] = math.hypot(RAx, RAz)
            Fr[i, bB] = math.hypot(RBx, RBz)
            mag = abs(Sy)
            if rule == 0:
                on_A = True
            elif rule == 1:
                on_A = False
            else:
                on_A = (Sy > 0.0) == shaft_yA_gt_yB[s]
            Fa[i, bA] = mag if on_A else 0.0
            Fa[i, bB] = 0.0 if on_A else mag


@njit(cache=True, error_model="numpy")
def churning_coefficient_kernel(omega, h, nu, R_p, b, cb, VD_low, VD_high, bD_low, bD_high,
                                g, w_standstill, re_critical, ups_low, ups_scale,
                                out):  # pragma: no cover - compiled
    """Churning moment coefficient C_m [-] of Changenet et al. (2011) into ``out``.

    Per step and gear (``omega``, ``h`` [m], ``nu`` [m2/s] of shape (steps, n_gears); the
    per-gear ``R_p``, ``b`` [m]): Re = |omega| R_p b / nu, Fr = omega^2 R_p / g, Upsilon =
    omega^2 (R_p b m)^(1/3) (``cb`` = cbrt(R_p b m)), h/D with D = 2 R_p and h clipped to
    [0, 2 R_p];

    - Upsilon < 750: k (h/D)^0.45 (V0/D^3)^0.1 Fr^-0.6 (b/D)^0.21, k = 1.366 Re^-0.21 below
      Re 4000, else 0.239;
    - Upsilon > 1250: k (h/D)^0.1 (V0/D^3)^-0.35 Fr^-0.88 (b/D)^0.85, k = 20.797 Re^-0.21
      below Re 4000, else 3.644;
    - linear in Upsilon between (weight (Upsilon - 750) ``ups_scale``, ``ups_scale`` = 1/500);

    0 where |omega| <= ``w_standstill`` or h <= 0 (Changenet, Leprince, Ville, Velex,
    J. Mech. Des. 133 (2011) 121009; the table and sources of
    :func:`thermal_core.losses.churning.churning_moment_coefficient_changenet_2011`, whose
    operations these are, in its order). ``VD_low``, ``VD_high``, ``bD_low``, ``bD_high``:
    (V0/D^3)^0.1, (V0/D^3)^-0.35, (b/D)^0.21, (b/D)^0.85 per gear.
    """
    for i in range(omega.shape[0]):
        for j in range(omega.shape[1]):
            Rp = R_p[j]
            w_abs = abs(omega[i, j])
            hc = _npmin(_npmax(h[i, j], 0.0), 2.0 * Rp)
            active = (w_abs > w_standstill) and (hc > 0.0)
            w_s = w_abs if active else 1.0
            h_s = hc if active else Rp
            D = 2.0 * Rp
            Re = w_s * Rp * b[j] / nu[i, j]
            w2 = w_s * w_s
            Fr = w2 * Rp / g
            ups = w2 * cb[j]
            hD = h_s / D
            re_term = Re ** -0.21
            if Re < re_critical:
                k_low = 1.366 * re_term
                k_high = 20.797 * re_term
            else:
                k_low = 0.239
                k_high = 3.644
            c_low = k_low * hD ** 0.45 * VD_low[j] * Fr ** -0.6 * bD_low[j]
            c_high = k_high * hD ** 0.1 * VD_high[j] * Fr ** -0.88 * bD_high[j]
            wt = _npmin(_npmax((ups - ups_low) * ups_scale, 0.0), 1.0)
            C_m = c_low + wt * (c_high - c_low)
            out[i, j] = C_m if active else 0.0


def warm_loss_kernels() -> tuple:
    """Compile (or load from the cache) every kernel of this module with the argument types
    of a simulation; returns the kernels (their ``stats`` count the cache hits and misses)."""
    z2 = np.zeros((2, 2))
    cols = np.arange(2, dtype=np.int64)
    for kind in range(4):
        for given in (False, True):
            skf2004_group_powers(kind, z2 + 1.0, z2 + 1.0, cols, z2 + 1.0, z2 + 1.0, z2 + 1.0,
                                 z2 + 0.1, z2, z2 + 1.0, np.ones((8, 2)), 1e-3, z2.copy(),
                                 z2.copy(), given, z2 + 1.0, z2 + 1.0)
        skf2004_group_moments(kind, z2 + 1.0, z2 + 1.0, cols, z2 + 1.0, np.ones((8, 2)), 1e-3,
                              z2.copy(), z2.copy())
    one = np.ones(2)
    for T in (z2 + 1.0, np.asfortranarray(z2 + 1.0)):  # the layouts of numpy's mesh torques
        F = [np.empty_like(T) for _ in range(3)]
        bearing_loads_kernel(T, one, one, one, one, one, np.zeros(1, dtype=np.int64),
                             np.zeros(1, dtype=np.int64), np.array([[0, 1]], dtype=np.int64),
                             np.zeros(1, dtype=np.bool_), one, one, one, *F, z2.copy(),
                             z2.copy())
    c1 = np.ones(2)
    churning_coefficient_kernel(z2 + 1.0, z2 + 1e-3, z2 + 1e-5, c1, c1, c1, c1, c1, c1, c1,
                                9.81, 1e-6, 4000.0, 750.0, 0.002, z2.copy())
    skf2004_speed_factors(z2 + 1e-5, cols, z2 + 1.0, z2 + 1.0, c1, c1, c1, c1, c1, c1,
                          z2.copy(), z2.copy(), z2.copy())
    return (skf2004_group_powers, bearing_loads_kernel, churning_coefficient_kernel,
            skf2004_group_moments, skf2004_speed_factors)
