"""The load passes of one loss evaluation with what does not change between them computed once.

:meth:`thermal_core.losses.gearbox_losses.LossModel.evaluate` runs ``load_passes`` passes of
mesh and bearing losses over the same steps; only the mesh torques change from pass to pass.
:class:`BearingPasses` evaluates, once per evaluation, everything of the bearing friction
that depends on the speeds and the oil viscosities alone (the SKF 2004 factors phi_ish
phi_rs, (nu n)^0.6 and mu_sl with the compiled kernel
:func:`thermal_core.losses.kernels.skf2004_speed_factors`, from the terms that depend on the
speeds only: :func:`skf2004_speed_terms`, n, the speed part of phi_ish, the drag and seal
moments, |omega|) and, per pass, the load-dependent rest with the compiled kernel
:func:`thermal_core.losses.kernels.skf2004_group_powers`. The speed terms and the load
moments G_rr, G_sl of the lossless first pass (:func:`skf2004_pass_moments`) depend on the
load only and can come in evaluated once per load (:mod:`thermal_core.losses.lossless`).
:class:`ShaftLoads` gives the bearing loads of a pass with
:func:`thermal_core.losses.kernels.bearing_loads_kernel`. The constants of both (per bearing
and per force point) are built once per model.

The numbers are those of the numpy reference
(:func:`thermal_core.losses.evaluation.bearing_powers` with
:func:`~thermal_core.losses.bearings.skf2004.bearing_torque_skf2004`, and
:func:`thermal_core.losses.shaft_statics.bearing_loads`) bit for bit. Other bearing models
(Palmgren), bearing options the kernel does not take as one value per bearing and unknown
bearing types use the reference (which also raises its errors).

References
----------
SKF Group, "General Catalogue 6000 EN" (2005), section "Friction" (SKF 2004 model).
Niemann, G., Winter, H., "Maschinenelemente Bd. II", Springer, 2nd ed. 1989.
"""

from __future__ import annotations

import numpy as np

from thermal_core.errors import ConfigError
from thermal_core.losses.bearing_loads import (
    AXIAL_LOAD_RULES,
    _bearing_span,
    _hand_sign,
    _lever_arms,
)
from thermal_core.losses.bearings import skf2004 as skf
from thermal_core.losses.bearings.common import _RPM_PER_RAD_S, BEARING_TYPES, _require_Y
from thermal_core.losses.evaluation import bearing_powers
from thermal_core.losses.kernels import (
    RULE_CODES,
    SKF_KIND_CYLINDRICAL,
    SKF_KIND_DEEP_GROOVE,
    SKF_KIND_FOUR_POINT,
    SKF_KIND_TAPERED,
    bearing_loads_kernel,
    skf2004_group_moments,
    skf2004_group_powers,
    skf2004_speed_factors,
)

__all__ = ["BearingPasses", "ShaftLoads", "skf2004_group_constants", "skf2004_pass_moments",
           "skf2004_speed_terms"]

#: Keyword options of bearing_torque_skf2004 and their defaults.
_SKF_OPTIONS = {"V_M": 0.0, "K_rs": 3e-8, "mu_bl": 0.15, "mu_EHL": None, "Y": None,
                "d_seal": None, "n_rows": 1}

_SKF_KINDS = {
    "deep_groove_ball": SKF_KIND_DEEP_GROOVE,
    "angular_contact_ball": SKF_KIND_FOUR_POINT,
    "four_point_contact_ball": SKF_KIND_FOUR_POINT,
    "cylindrical_roller": SKF_KIND_CYLINDRICAL,
    "tapered_roller": SKF_KIND_TAPERED,
}


def _skf_rows(btype, d_m, series, C0, Y) -> list:
    """The per-bearing constants ``cst`` of skf2004_group_powers for one type (the factors
    of G_rr and G_sl as bearing_torque_skf2004 forms them)."""
    if btype == "deep_groove_ball":
        R1, R2, S1, S2 = skf._series_constants(tuple(series))
        return [R1 * d_m**1.96, R2, C0, S1, d_m**-0.145, S2 * d_m**1.5, d_m**-0.26,
                24.6 * np.pi / 180.0]
    if btype in ("angular_contact_ball", "four_point_contact_ball"):
        return [skf._QJ_R1 * d_m**1.97, skf._QJ_R3 * d_m**4, skf._QJ_S3 * d_m**4,
                skf._QJ_S1 * d_m**0.26, skf._QJ_R2, skf._QJ_S2]
    if btype == "cylindrical_roller":
        return [skf._CRB_R1 * d_m**2.41, skf._CRB_S1 * d_m**0.9, skf._CRB_S2 * d_m]
    return [skf._TRB_R1 * d_m**2.38, skf._TRB_R2 * Y, skf._TRB_S1 * d_m**0.82,
            skf._TRB_S2 * Y]


def skf2004_group_constants(btype, d, D, B, series, C0, kw) -> dict | None:
    """Per-model constants of one bearing group for the SKF 2004 kernel, or None when the
    group needs the reference (unknown type or option, or an option that is not one value
    per bearing)."""
    if btype not in BEARING_TYPES or not set(kw) <= set(_SKF_OPTIONS):
        return None
    opts = {**_SKF_OPTIONS, **kw}
    g = len(d)
    try:
        Yv = _require_Y(btype, opts["Y"])
        d_mm = 1e3 * np.asarray(d, dtype=float)
        D_mm = 1e3 * np.asarray(D, dtype=float)
        d_m = 0.5 * (d_mm + D_mm)
        C0 = np.asarray(C0, dtype=float)
        rows = _skf_rows(btype, d_m, series, C0, Yv)
        cst = np.ascontiguousarray(
            np.stack([np.broadcast_to(np.asarray(r, dtype=float), (g,)) for r in rows]))
        for k in ("K_rs", "mu_bl", "mu_EHL", "V_M", "d_seal", "n_rows"):
            if opts[k] is not None:
                np.broadcast_to(np.asarray(opts[k]), (g,))  # one value per bearing at most
    except (ConfigError, ValueError):
        return None
    per_bearing = (  # the per-bearing factors of skf2004_speed_factors, as numpy forms them
        -opts["K_rs"], d_mm + D_mm, np.sqrt(skf._K_Z[btype] / (2.0 * (D_mm - d_mm))), d_m,
        opts["mu_bl"],
        skf._MU_EHL_DEFAULT[btype] if opts["mu_EHL"] is None else np.asarray(opts["mu_EHL"]))
    speed = tuple(_full(x, (g,)) for x in per_bearing)
    return dict(kind=_SKF_KINDS[btype], type=btype, d_mm=d_mm, D_mm=D_mm, d_m=d_m, B=B,
                cst=cst, opts=opts, speed=speed)


def _full(x, shape) -> np.ndarray:
    """``x`` as a writable C-contiguous float array of ``shape`` (broadcast and copied if
    needed; a read-only array would be another argument type of the kernel)."""
    x = np.asarray(x, dtype=float)
    if x.shape != shape or not x.flags.writeable:
        x = np.array(np.broadcast_to(x, shape))
    return np.ascontiguousarray(x)


class BearingPasses:
    """Bearing powers of the load passes of one evaluation (speeds and viscosities fixed).

    Parameters
    ----------
    groups : list of tuple
        The bearing groups (:func:`thermal_core.losses.elements.bearing_groups`).
    bearing_model : callable
        The bearing friction model of the loss model.
    compiled : list of (dict or None) or None
        :func:`skf2004_group_constants` of every group; None: every group by the reference.
    w_b, nu_b : ndarray, shape (steps, n_bearings)
        Bearing speeds [rad/s] and oil viscosities [m2/s].
    speed : tuple or None
        :func:`skf2004_speed_terms` of ``w_b`` when already evaluated (they depend on the
        speeds only); None: evaluated here.
    """

    def __init__(self, groups, bearing_model, compiled, w_b, nu_b, speed=None):
        self.groups, self.bearing_model = groups, bearing_model
        self.w_b, self.nu_b = w_b, nu_b
        self._fast = []
        self._ref = []
        if speed is None and compiled is not None:
            speed = skf2004_speed_terms(groups, compiled, w_b)
        nu_c = np.ascontiguousarray(nu_b, dtype=float) if compiled is not None else None
        for k, grp in enumerate(groups):
            c = None if compiled is None else compiled[k]
            if c is None:
                self._ref.append(grp)
            else:
                n, c_ish, no_load_Nm, aw = speed[k]
                a, b, mu_sl = np.empty(n.shape), np.empty(n.shape), np.empty(n.shape)
                skf2004_speed_factors(nu_c, grp[1], n, c_ish, *c["speed"], a, b, mu_sl)
                self._fast.append((k, grp[1], c["kind"], c["cst"], n, a, b, mu_sl, no_load_Nm,
                                   aw))

    def powers(self, Fr: np.ndarray, Fa: np.ndarray,
               moments: tuple | None = None) -> tuple[np.ndarray, np.ndarray]:
        """(total, load-dependent) power loss of every bearing [W], each (steps, n_bearings),
        at the bearing loads Fr, Fa [N] of one pass; ``moments`` the (G_rr, G_sl) of every
        group at these loads when already evaluated (:func:`skf2004_pass_moments`)."""
        if self._ref:
            P_tot, P_load = bearing_powers(self._ref, self.bearing_model, Fr, Fa, self.w_b,
                                           self.nu_b)
        else:
            P_tot, P_load = np.empty_like(Fr), np.empty_like(Fr)
        if self._fast:
            Fr_c, Fa_c = np.ascontiguousarray(Fr), np.ascontiguousarray(Fa)
            for k, idx, kind, cst, n, a, b, mu_sl, no_load_Nm, aw in self._fast:
                G = None if moments is None else moments[k]
                given = G is not None
                G_rr, G_sl = G if given else (_NO_MOMENTS, _NO_MOMENTS)
                skf2004_group_powers(kind, Fr_c, Fa_c, idx, n, a, b, mu_sl, no_load_Nm, aw,
                                     cst, skf._FA_ZERO_N, P_tot, P_load, given, G_rr, G_sl)
        return P_tot, P_load


def skf2004_speed_terms(groups, compiled, w_b: np.ndarray) -> tuple:
    """The terms of the SKF 2004 bearing friction of every group that depend on the bearing
    speeds ``w_b`` [rad/s] (steps, n_bearings) only, as bearing_torque_skf2004 forms them:
    (n [1/min], 1.84e-9 (n d_m)^1.28 of phi_ish, the drag and seal moments [N m], |omega|
    [rad/s]), each (steps, group bearings); None for a group the reference evaluates."""
    out = []
    for k, grp in enumerate(groups):
        c = None if compiled is None else compiled[k]
        if c is None:
            out.append(None)
            continue
        idx, o = grp[1], c["opts"]
        omega = w_b[:, idx]
        n = np.abs(np.asarray(omega, dtype=float)) * _RPM_PER_RAD_S
        bt, d_mm, D_mm, d_m = c["type"], c["d_mm"], c["D_mm"], c["d_m"]
        no_load = skf._drag_moment_skf(bt, d_mm, D_mm, d_m, n, c["B"], o["V_M"], o["n_rows"])
        if o["d_seal"] is not None:
            no_load = no_load + skf._seal_moment_skf(bt, D_mm, n, o["d_seal"])
        c_ish = 1.84e-9 * (n * d_m) ** 1.28
        out.append(tuple(_full(x, n.shape) for x in (n, c_ish, 1e-3 * no_load, np.abs(omega))))
    return tuple(out)


#: Placeholder of the kernel's G_rr, G_sl when they are computed in the kernel.
_NO_MOMENTS = np.zeros((0, 0))


def skf2004_pass_moments(groups, compiled, Fr: np.ndarray, Fa: np.ndarray,
                         w_b: np.ndarray) -> tuple:
    """The SKF 2004 load moments (G_rr, G_sl) of every bearing group at the loads Fr, Fa
    [N] (steps, n_bearings) and speeds ``w_b`` [rad/s], each (steps, group bearings), with
    :func:`~thermal_core.losses.kernels.skf2004_group_moments`; None for a group the
    reference evaluates (``compiled`` as for :class:`BearingPasses`)."""
    out = []
    Fr_c, Fa_c = np.ascontiguousarray(Fr), np.ascontiguousarray(Fa)
    for k, grp in enumerate(groups):
        c = None if compiled is None else compiled[k]
        if c is None:
            out.append(None)
            continue
        idx = grp[1]
        n = _full(np.abs(np.asarray(w_b[:, idx], dtype=float)) * _RPM_PER_RAD_S,
                  (Fr.shape[0], idx.size))
        G_rr, G_sl = np.empty(n.shape), np.empty(n.shape)
        skf2004_group_moments(c["kind"], Fr_c, Fa_c, idx, n, c["cst"], skf._FA_ZERO_N, G_rr,
                              G_sl)
        out.append((G_rr, G_sl))
    return tuple(out)


class ShaftLoads:
    """Bearing loads of a pass from the mesh torques, with the per-point constants of the
    shaft statics (:func:`thermal_core.losses.shaft_statics.build_shaft_statics`) built once.

    ``ShaftLoads(shafts, points, n_bearings)(T_near, steps)`` gives (Fr, Fa) [N], each
    (steps, n_bearings), as :func:`~thermal_core.losses.shaft_statics.bearing_loads` does:
    the mesh forces of every point and the reactions of the shafts with one force point by
    :func:`~thermal_core.losses.kernels.bearing_loads_kernel`, the reactions of a shaft with
    more points with the numpy operations of
    :func:`~thermal_core.losses.bearing_loads.shaft_bearing_reactions` on the kernel's forces
    (its moment sums are BLAS matrix-vector products, whose rounding depends on the memory
    layout: the force arrays have the layout of the reference's) and its lever arms built
    once.
    """

    def __init__(self, shafts: list[dict], points: dict | None, n_bearings: int):
        self.n_b = n_bearings
        self.empty = not shafts
        if self.empty:
            return
        pt = points
        self.stage, self.factor = pt["stage"], pt["factor"]
        self.d_w = 2.0 * pt["rF"]
        self.tan_a = np.asarray(np.tan(pt["alpha"]), dtype=float)
        self.axial = np.asarray(-_hand_sign(pt["hand"]) * np.tan(pt["beta_w"]), dtype=float)
        self.cos_p, self.sin_p = np.cos(pt["phiF"]), np.sin(pt["phiF"])
        n_pts = len(self.stage)
        px, pz, py = np.zeros(n_pts), np.zeros(n_pts), np.zeros(n_pts)
        one_pt, rule, ids, a_gt_b = [], [], [], []
        self.multi = []  # shafts with more than one force point: (cols, ids, arguments)
        for sh in shafts:
            cols, b = sh["cols"], sh["bearings"]
            if cols.stop - cols.start > 1:
                self.multi.append((cols, (b[0], b[-1]), sh["rule"], self._arms(sh, pt)))
                continue
            one_pt.append(cols.start)
            rule.append(RULE_CODES[sh["rule"]])
            ids.append([b[0], b[-1]])
            if sh["rule"] == "single":
                a_gt_b.append(False)
                continue
            y_A, y_B = sh["y"][0], sh["y"][1]
            a_gt_b.append(float(y_A) > float(y_B))
            L = _bearing_span(y_A, y_B, sh["rule"])
            y_F = np.atleast_1d(np.asarray(pt["yF"][cols], dtype=float))
            px[cols], pz[cols], py[cols] = _lever_arms(y_A, L, y_F, pt["rF"][cols],
                                                       pt["phiF"][cols], y_F.shape[-1])
        self.px, self.pz, self.py = px, pz, py
        self.one_pt = np.array(one_pt, dtype=np.int64)
        self.rule = np.array(rule, dtype=np.int64)
        self.ids = np.array(ids, dtype=np.int64).reshape(-1, 2)
        self.a_gt_b = np.array(a_gt_b, dtype=np.bool_)

    @staticmethod
    def _arms(sh: dict, pt: dict):
        """(y_A, y_B, p_x, p_z, p_y, ones) of a two-bearing shaft with several force points,
        as :func:`~thermal_core.losses.bearing_loads.shaft_bearing_reactions` forms them."""
        if sh["rule"] == "single":
            return None
        y_A, y_B = sh["y"][0], sh["y"][1]
        cols = sh["cols"]
        L = _bearing_span(y_A, y_B, sh["rule"])
        y_F = np.atleast_1d(np.asarray(pt["yF"][cols], dtype=float))
        n = y_F.shape[-1]
        px, pz, py = _lever_arms(y_A, L, y_F, pt["rF"][cols], pt["phiF"][cols], n)
        return float(y_A), float(y_B), px, pz, py, np.ones(n)

    def __call__(self, T_near, steps: int) -> tuple[np.ndarray, np.ndarray]:
        Fr = np.zeros((steps, self.n_b))
        Fa = np.zeros((steps, self.n_b))
        if self.empty:
            return Fr, Fa
        T = np.stack(T_near, axis=1)[:, self.stage] * self.factor  # as bearing_loads forms it
        Fx, Fy, Fz = np.empty_like(T), np.empty_like(T), np.empty_like(T)
        bearing_loads_kernel(T, self.d_w, self.tan_a, self.axial, self.cos_p, self.sin_p,
                             self.one_pt, self.rule, self.ids, self.a_gt_b, self.px, self.pz,
                             self.py, Fx, Fy, Fz, Fr, Fa)
        for cols, (a, b), rule, arms in self.multi:
            # the operations of bearing_loads and shaft_bearing_reactions
            fx, fy, fz = Fx[:, cols], Fy[:, cols], Fz[:, cols]
            if arms is None:  # one bearing
                Fr[:, a] = np.hypot(fx.sum(axis=1), fz.sum(axis=1))
                Fa[:, a] = np.abs(fy.sum(axis=1))
                continue
            y_A, y_B, px, pz, py, ones = arms
            RBz = fy @ pz - fz @ py
            RBx = fy @ px - fx @ py
            RAx = -(fx @ ones) - RBx
            RAz = -(fz @ ones) - RBz
            Fr[:, a], Fr[:, b] = np.hypot(RAx, RAz), np.hypot(RBx, RBz)
            Fa[:, a], Fa[:, b] = AXIAL_LOAD_RULES[rule](fy @ ones, y_A, y_B)
        return Fr, Fa
