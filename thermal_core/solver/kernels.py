"""Numba-compiled kernels of the transient solution: LU, assembly, forcing, fluxes, time loop.

The matrix lives in the factor storage of :func:`~thermal_core.solver.ordering.factor_layout`
(``[diag (n)] [L entries] [U entries]`` on the static pattern of the chosen ordering). The LU
factorisation runs without pivoting: the matrix is a row diagonally dominant M-matrix
(Plemmons 1977) unless a positive temperature coefficient of a loss outweighs the
conductances around a node, which is returned as a bad pivot. Every step of every method
solves through :func:`_assemble_factor_solve`, which assembles and factorises first unless
the step reuses a kept factor (below); the second TR-BDF2 stage reuses the step's factor
through :func:`_forcing_solve`. :func:`_transient_kernel` is the
whole time loop of one method (see :mod:`thermal_core.solver` for the schemes).

Factor reuse. The matrix of every method depends only on the step size ``h`` and the input
row of the step (capacities, conductances, capacity flows, ``P c`` and the prescribed mask;
the ``paper`` diagonal also through ``h``). The time loop keeps the factors of the last
:data:`_FACTOR_SLOTS` distinct (row, ``h``) pairs and a step whose row and bitwise-equal
``h`` are those of a kept factor solves with it instead of assembling and factorising
again: the same operations on the same numbers give the same factor, so the result is
bitwise that of refactorising. With ``substeps`` > 1 every substep of an input step is
stepped by the input step's length over ``substeps`` (not by the differences of the grid
points inside, which for a 1 s step on ``t_k + j/3``, :func:`thermal_core.coupling.fine_grid`,
differ in their last bits as ``(a, b, a)``), so an input step factorises once. Two slots,
so that grids whose step sizes alternate keep both factors.

Every function is compiled with ``@njit(cache=True)``; the helpers of the time loop also with
``inline="always"``, so that the loop compiles to one function without per-step calls. The
per-step inputs travel as the tuple ``ins = (fx, src, q, la, lb, g, ff, ft, cd)``
(prescribed mask, source at 0 C and its
temperature slope, link ends and conductances, flow ends and capacity flows), the factor
structure as ``fac = (perm, sptr, sidx, upd, dgo, lp, fp)``, the boundary edges as
``bnd = (bl, bf, bs, fixed_ids)`` (links with an ambient or possibly prescribed end, flows
into and out of the ambient or a possibly prescribed node, the possibly prescribed nodes),
the solve scratch as ``ws = (a, rhs, w, frc)``.

References
----------
Plemmons, R. J. (1977). M-matrix characterizations I: nonsingular M-matrices. Linear Algebra
and its Applications 18(2), 175-188. doi:10.1016/0024-3795(77)90073-8
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from thermal_core.solver.methods import (
    _BAD_PIVOT,
    _OK,
    _TR_A,
    _TR_D,
    _TR_W01,
    PAPER_AMBIENT_EPS_W_PER_K,
    TRBDF2_GAMMA,
)

_FACTOR_SLOTS = 2
"""Factors kept by the time loop for reuse: the last this many distinct (row, h) pairs."""

__all__ = [
    "_FACTOR_SLOTS",
    "_advance",
    "_assemble",
    "_assemble_factor_solve",
    "_energy_terms",
    "_euler_step",
    "_factor_slot",
    "_flux",
    "_forcing",
    "_forcing_solve",
    "_lu_factor",
    "_lu_solve",
    "_paper_step",
    "_transient_kernel",
    "_trbdf2_step",
]


@njit(cache=True)
def _lu_factor(a, n, sptr, upd):  # pragma: no cover - compiled
    """In-place LU without pivoting on the static pattern; returns -1 or the bad row."""
    nnz = sptr[n]
    q = 0
    for k in range(n):
        piv = a[k]
        if not (piv > 0.0):
            return k
        inv = 1.0 / piv
        s0 = sptr[k]
        s1 = sptr[k + 1]
        for p in range(s0, s1):
            a[n + p] *= inv
        for p in range(s0, s1):
            lik = a[n + p]
            if lik != 0.0:
                for r in range(s0, s1):
                    a[upd[q]] -= lik * a[n + nnz + r]
                    q += 1
            else:
                q += s1 - s0
    return -1


@njit(cache=True)
def _lu_solve(a, n, sptr, sidx, perm, b, x, w):  # pragma: no cover - compiled
    """Solve with the factor in ``a``: x[perm] = U^-1 L^-1 b[perm]."""
    nnz = sptr[n]
    for k in range(n):
        w[k] = b[perm[k]]
    for k in range(n):
        yk = w[k]
        if yk != 0.0:
            for p in range(sptr[k], sptr[k + 1]):
                w[sidx[p]] -= a[n + p] * yk
    for k in range(n - 1, -1, -1):
        s = w[k]
        for p in range(sptr[k], sptr[k + 1]):
            s -= a[n + nnz + p] * w[sidx[p]]
        w[k] = s / a[k]
    for k in range(n):
        x[perm[k]] = w[k]


@njit(cache=True)
def _assemble(a, capdiag, fx, q, la, lb, g, ff, ft, cd, dgo, lp, fp, skip_amb):
    """Matrix ``diag(capdiag) + K`` in factor storage; prescribed rows are identity rows."""
    a[:] = 0.0
    n = capdiag.shape[0]
    for i in range(n):
        if fx[i]:
            a[dgo[i]] = 1.0
        else:
            a[dgo[i]] = capdiag[i] - q[i]
    for e in range(la.shape[0]):
        i = la[e]
        j = lb[e]
        gv = g[e]
        fi = i >= 0 and not fx[i]
        fj = j >= 0 and not fx[j]
        if fi and not (skip_amb and j < 0):
            a[dgo[i]] += gv
        if fj and not (skip_amb and i < 0):
            a[dgo[j]] += gv
        if fi and fj:
            a[lp[e, 0]] -= gv
            a[lp[e, 1]] -= gv
    for e in range(ff.shape[0]):
        t = ft[e]
        s = ff[e]
        if t >= 0 and not fx[t]:
            a[dgo[t]] += cd[e]
            if s >= 0 and not fx[s]:
                a[fp[e]] -= cd[e]


@njit(cache=True)
def _forcing(out, T, ta, fx, src, la, lb, g, ff, ft, cd, bl, bs, skip_amb):
    """Right-hand side part independent of the free temperatures: sources and couplings.

    Only the links ``bl`` with an ambient or a possibly prescribed end and the flows ``bs``
    from the ambient or a possibly prescribed node can couple a free node to a known
    temperature; they are visited in link and flow order (the others add nothing).
    """
    n = out.shape[0]
    for i in range(n):
        out[i] = T[i] if fx[i] else src[i]
    for e in bl:
        for end in range(2):  # free end i, other end j: a then b, b then a
            i = la[e] if end == 0 else lb[e]
            j = lb[e] if end == 0 else la[e]
            if i >= 0 and not fx[i]:
                if j < 0:
                    if not skip_amb:
                        out[i] += g[e] * ta
                elif fx[j]:
                    out[i] += g[e] * T[j]
    for e in bs:
        t = ft[e]
        s = ff[e]
        if t >= 0 and not fx[t]:
            if s < 0:
                out[t] += cd[e] * ta
            elif fx[s]:
                out[t] += cd[e] * T[s]


@njit(cache=True)
def _flux(F, T, ta, fx, src, q, la, lb, g, ff, ft, cd, skip_amb, acc):
    """Net heat into every node ``F`` [W]; acc = (losses, to ambient, to prescribed) [W].

    With ``skip_amb`` the ambient links of free nodes are left out (``paper`` method, where
    they are integrated exponentially).
    """
    n = F.shape[0]
    loss = 0.0
    for i in range(n):
        p = src[i] + q[i] * T[i]
        F[i] = p
        loss += p
    to_amb = 0.0
    for e in range(la.shape[0]):
        i = la[e]
        j = lb[e]
        ti = T[i] if i >= 0 else ta
        tj = T[j] if j >= 0 else ta
        flow = g[e] * (ti - tj)  # from i to j
        if i >= 0:
            if j < 0:
                if not (skip_amb and not fx[i]):
                    F[i] -= flow
                    to_amb += flow
            else:
                F[i] -= flow
                F[j] += flow
        else:
            if not (skip_amb and not fx[j]):
                F[j] += flow
                to_amb -= flow
    for e in range(ff.shape[0]):
        s = ff[e]
        t = ft[e]
        ts = T[s] if s >= 0 else ta
        if t >= 0:
            F[t] += cd[e] * (ts - T[t])
        else:
            to_amb += cd[e] * (ts - ta)
    to_fix = 0.0
    for i in range(n):
        if fx[i]:
            to_fix += F[i]
    acc[0] = loss
    acc[1] = to_amb
    acc[2] = to_fix


@njit(cache=True)
def _energy_terms(T, ta, fx, src, q, la, lb, g, ff, ft, cd, bl, bf, fixed_ids, acc):
    """The totals of :func:`_flux` (without ``skip_amb``) from the boundary links only.

    ``bl`` lists the links with an ambient or a possibly prescribed end, ``bf`` the flows
    into the ambient or a possibly prescribed node, ``fixed_ids`` the possibly prescribed
    nodes; interior exchanges cancel in the totals.
    """
    loss = 0.0
    for i in range(T.shape[0]):
        loss += src[i] + q[i] * T[i]
    to_amb = 0.0
    to_fix = 0.0
    for i in fixed_ids:
        if fx[i]:
            to_fix += src[i] + q[i] * T[i]
    for e in bl:
        i = la[e]
        j = lb[e]
        ti = T[i] if i >= 0 else ta
        tj = T[j] if j >= 0 else ta
        flow = g[e] * (ti - tj)
        if j < 0:
            to_amb += flow
        elif fx[j]:
            to_fix += flow
        if i < 0:
            to_amb -= flow
        elif fx[i]:
            to_fix -= flow
    for e in bf:
        s = ff[e]
        t = ft[e]
        ts = T[s] if s >= 0 else ta
        if t < 0:
            to_amb += cd[e] * (ts - ta)
        elif fx[t]:
            to_fix += cd[e] * (ts - T[t])
    acc[0] = loss
    acc[1] = to_amb
    acc[2] = to_fix


@njit(cache=True, inline="always")
def _forcing_solve(rhs, x, T, ta, ins, fac, bnd, skip_amb, ws):  # pragma: no cover
    """Complete ``rhs`` with the forcing at ambient ``ta`` and solve ``a x = rhs``.

    On entry ``rhs`` holds the state terms of the free rows (capacity term, explicit flux);
    :func:`_forcing` adds the sources and couplings, prescribed rows take their temperature.
    ``a = ws[0]`` holds the factor of :func:`_lu_factor`.
    """
    fx, src, _q, la, lb, g, ff, ft, cd = ins
    perm, sptr, sidx = fac[0], fac[1], fac[2]
    a, _rhs, w, frc = ws
    n = rhs.shape[0]
    _forcing(frc, T, ta, fx, src, la, lb, g, ff, ft, cd, bnd[0], bnd[2], skip_amb)
    for i in range(n):
        rhs[i] = frc[i] if fx[i] else rhs[i] + frc[i]
    _lu_solve(a, n, sptr, sidx, perm, rhs, x, w)


@njit(cache=True, inline="always")
def _assemble_factor_solve(capdiag, rhs, x, T, ta, ins, fac, bnd, skip_amb, ws,
                           refactor):  # pragma: no cover
    """Assemble ``diag(capdiag) + K``, factorise it in ``ws[0]`` and solve for ``x``.

    ``rhs`` as for :func:`_forcing_solve`; ``skip_amb`` leaves the ambient links of the free
    nodes out of matrix and forcing (``paper`` method). Without ``refactor`` ``ws[0]``
    already holds the factor of this matrix (:func:`_factor_slot`) and only the solve runs.
    Returns -1, or the elimination row whose pivot is not positive (then nothing is solved).
    """
    fx, _src, q, la, lb, g, ff, ft, cd = ins
    _perm, sptr, _sidx, upd, dgo, lp, fp = fac
    if refactor:
        a = ws[0]
        _assemble(a, capdiag, fx, q, la, lb, g, ff, ft, cd, dgo, lp, fp, skip_amb)
        bad = _lu_factor(a, capdiag.shape[0], sptr, upd)
        if bad >= 0:
            return bad
    _forcing_solve(rhs, x, T, ta, ins, fac, bnd, skip_amb, ws)
    return -1


@njit(cache=True, inline="always")
def _trbdf2_step(h, ta0, ta1, C, T, T1, ins, fac, bnd, ws, F, Tg, capdiag, acc,
                 de, refactor):  # pragma: no cover
    """One TR-BDF2 step from ``T`` (at ``t_k``) to ``T1`` (at ``t_k + h``).

    Trapezoidal stage to ``t_k + gamma h`` (``Tg``), BDF2 stage to ``t_k + h``, one factor
    for both (built unless ``refactor`` is False: ``ws[0]`` holds it). ``acc`` = (acc0,
    acc1, acc2) receive the energy totals at the three points, ``de`` the energy increments
    (losses, to ambient, to prescribed) [J]. Returns -1 or the elimination row of a bad
    pivot.
    """
    fx, src, q, la, lb, g, ff, ft, cd = ins
    bl, bf, _bs, fixed_ids = bnd
    acc0, acc1, acc2 = acc
    n = T.shape[0]
    rhs = ws[1]
    tau = _TR_D * h
    for i in range(n):
        capdiag[i] = 0.0 if fx[i] else C[i] / tau
    tag = ta0 + TRBDF2_GAMMA * (ta1 - ta0)
    _flux(F, T, ta0, fx, src, q, la, lb, g, ff, ft, cd, False, acc0)
    for i in range(n):
        rhs[i] = capdiag[i] * T[i] + F[i]
    bad = _assemble_factor_solve(capdiag, rhs, Tg, T, tag, ins, fac, bnd, False, ws, refactor)
    if bad >= 0:
        return bad
    _energy_terms(Tg, tag, fx, src, q, la, lb, g, ff, ft, cd, bl, bf, fixed_ids, acc1)
    for i in range(n):
        rhs[i] = capdiag[i] * (T[i] + _TR_A * (Tg[i] - T[i]))
    _forcing_solve(rhs, T1, T, ta1, ins, fac, bnd, False, ws)
    _energy_terms(T1, ta1, fx, src, q, la, lb, g, ff, ft, cd, bl, bf, fixed_ids, acc2)
    for j in range(3):
        de[j] = h * (_TR_W01 * (acc0[j] + acc1[j]) + _TR_D * acc2[j])
    return -1


@njit(cache=True, inline="always")
def _euler_step(h, ta1, C, T, T1, ins, fac, bnd, ws, capdiag, acc2, de,
                refactor):  # pragma: no cover
    """One backward Euler step from ``T`` to ``T1``; ``de``, ``refactor`` and the return as
    for TR-BDF2."""
    fx, src, q, la, lb, g, ff, ft, cd = ins
    bl, bf, _bs, fixed_ids = bnd
    n = T.shape[0]
    rhs = ws[1]
    for i in range(n):
        capdiag[i] = 0.0 if fx[i] else C[i] / h
    for i in range(n):
        rhs[i] = capdiag[i] * T[i]
    bad = _assemble_factor_solve(capdiag, rhs, T1, T, ta1, ins, fac, bnd, False, ws, refactor)
    if bad >= 0:
        return bad
    _energy_terms(T1, ta1, fx, src, q, la, lb, g, ff, ft, cd, bl, bf, fixed_ids, acc2)
    for j in range(3):
        de[j] = h * acc2[j]
    return -1


@njit(cache=True, inline="always")
def _paper_diagonal(h, C, fx, la, lb, g, capdiag, heff, decay, ln):  # pragma: no cover
    """Ambient conductance ``ln``, ``h_eff``, ``exp(-lambda)`` and ``C / h_eff`` per node.

    Paper Eqs. (5)-(12) with corrections 4-5 of :mod:`thermal_core.solver`: nodes without an
    ambient link get ``PAPER_AMBIENT_EPS_W_PER_K``; prescribed nodes get ``capdiag = 0``.
    """
    n = C.shape[0]
    for i in range(n):
        ln[i] = 0.0
    for e in range(la.shape[0]):
        if lb[e] < 0:
            ln[la[e]] += g[e]
        elif la[e] < 0:
            ln[lb[e]] += g[e]
    for i in range(n):
        if fx[i]:
            capdiag[i] = 0.0
            continue
        lni = ln[i] if ln[i] != 0.0 else PAPER_AMBIENT_EPS_W_PER_K
        ln[i] = lni
        lam = lni * h / C[i]
        phi = -math.expm1(-lam)
        heff[i] = C[i] * phi / lni
        decay[i] = math.exp(-lam)
        capdiag[i] = C[i] / heff[i]


@njit(cache=True, inline="always")
def _paper_step(h, tam, C, T, T1, ins, fac, bnd, ws, F, capdiag, heff, decay, ln, acc2,
                de, refactor):  # pragma: no cover
    """One step of paper Eqs. (5)-(12) from ``T`` to ``T1``, ambient ``tam`` (step midpoint).

    The ambient links are integrated exponentially; their heat ``Q_amb,e`` is booked in
    ``de[1]``. ``de``, ``refactor`` and the return as for TR-BDF2 (the diagonal of
    :func:`_paper_diagonal` is worked out in every step: the right-hand side needs it).
    """
    fx, src, q, la, lb, g, ff, ft, cd = ins
    n = T.shape[0]
    rhs = ws[1]
    _paper_diagonal(h, C, fx, la, lb, g, capdiag, heff, decay, ln)
    for i in range(n):
        rhs[i] = capdiag[i] * (decay[i] * (T[i] - tam) + tam)
    bad = _assemble_factor_solve(capdiag, rhs, T1, T, tam, ins, fac, bnd, True, ws, refactor)
    if bad >= 0:
        return bad
    _flux(F, T1, tam, fx, src, q, la, lb, g, ff, ft, cd, True, acc2)
    q_exp = 0.0
    for i in range(n):
        if not fx[i]:
            q_exp += (h - heff[i]) * F[i] + heff[i] * ln[i] * (T[i] - tam)
    de[0] = h * acc2[0]
    de[1] = h * acc2[1] + q_exp
    de[2] = h * acc2[2]
    return -1


@njit(cache=True, inline="always")
def _row(x2, r):  # pragma: no cover - compiled
    """Row ``r`` of a per-step input, or its only row when it is constant."""
    return x2[r if x2.shape[0] > 1 else 0]


@njit(cache=True, inline="always")
def _factor_slot(key, h, k, reuse, slot_key, slot_h, slot_used):  # pragma: no cover
    """Factor storage slot of solver step ``k`` with matrix key ``key`` and step size ``h``.

    Returns ``(slot, refactor)``: the slot that holds the factor of (``key``, ``h``) with
    ``refactor`` False, or (without ``reuse``, or when no slot holds it) the least recently
    used slot, marked as holding it, with ``refactor`` True. ``slot_key``, ``slot_h`` and
    ``slot_used`` (the last step that used each slot) are updated in place; ``key`` -1 marks
    an empty slot.
    """
    s = -1
    if reuse:
        for j in range(slot_key.shape[0]):
            if slot_key[j] == key and slot_h[j] == h:
                s = j
    refactor = s < 0
    if refactor:
        s = 0
        for j in range(1, slot_key.shape[0]):
            if slot_used[j] < slot_used[s]:
                s = j
        slot_key[s] = key
        slot_h[s] = h
    slot_used[s] = k
    return s, refactor


@njit(cache=True, inline="always")
def _step_sources(r, P2, c2, r2, X2, T, fx, q, src):  # pragma: no cover - compiled
    """Prescribed mask ``fx`` (and temperatures in ``T``) and sources ``src + q T`` of input
    row ``r``."""
    pk = _row(P2, r)
    ck = _row(c2, r)
    rk = _row(r2, r)
    xk = _row(X2, r)
    for i in range(T.shape[0]):
        fx[i] = not np.isnan(xk[i])
        if fx[i]:
            T[i] = xk[i]
        q[i] = pk[i] * ck[i]
        src[i] = pk[i] - q[i] * rk[i]


@njit(cache=True, inline="always")
def _write_output(j, T, src, q, qa, T_out, P_out, QA_out):  # pragma: no cover - compiled
    """Output row ``j``: temperatures, actual sources and the heat flow ``qa`` to ambient."""
    for i in range(T.shape[0]):
        T_out[j, i] = T[i]
        P_out[j, i] = src[i] + q[i] * T[i]
    QA_out[j] = qa


@njit(cache=True, inline="always")
def _advance(stored, T, T1, C, fx, peak, peak_t, t1):  # pragma: no cover - compiled
    """Move the state to ``T1`` (at ``t1``) and keep the peaks; returns ``stored`` plus the
    heat stored in the free nodes over the step [J] (added node by node)."""
    for i in range(T.shape[0]):
        if not fx[i]:
            stored += C[i] * (T1[i] - T[i])
        T[i] = T1[i]
        if T[i] > peak[i]:
            peak[i] = T[i]
            peak_t[i] = t1
    return stored


@njit(cache=True)
def _transient_kernel(method, t, C, T0, la, lb, G2, ff, ft, CD2, P2, c2, r2, X2, TA, sub,
                      perm, sptr, sidx, upd, dgo, lp, fp, bl, bf, bs, fixed_ids, out_at,
                      T_out, P_out, QA_out, peak, peak_t, energy, info,
                      reuse):  # pragma: no cover
    """The whole time loop of one method; fills the output arrays in place.

    Solver step ``k`` takes row ``k // sub`` of the per-step inputs (``sub`` solver steps
    per input step, each of the input step's length / ``sub``). With ``reuse`` a step
    whose matrix inputs (row and bitwise-equal step size) are those of a kept factor
    skips assembly and factorisation (:func:`_factor_slot`; bitwise the same result).
    ``info`` = (status, step, node of a bad pivot, factorisations done).
    """
    n = C.shape[0]
    fac = (perm, sptr, sidx, upd, dgo, lp, fp)
    bnd = (bl, bf, bs, fixed_ids)
    fa = np.zeros((_FACTOR_SLOTS, n + 2 * sptr[n]))  # factor storage of the kept factors
    slot_key = np.full(_FACTOR_SLOTS, -1, dtype=np.int64)
    slot_used, slot_h = slot_key.copy(), np.zeros(_FACTOR_SLOTS)
    rhs, w, frc = np.empty(n), np.empty(n), np.empty(n)
    # the matrix changes with the row only if one of its inputs varies per step
    varying = max(G2.shape[0], CD2.shape[0], P2.shape[0], c2.shape[0], X2.shape[0]) > 1
    n_fact = 0
    T = T0.copy()
    T1, Tg, F, Fg, src, q = (np.empty(n), np.empty(n), np.empty(n), np.empty(n),
                             np.empty(n), np.empty(n))
    capdiag, heff, decay, ln = np.zeros(n), np.zeros(n), np.zeros(n), np.zeros(n)
    fx = np.zeros(n, dtype=np.bool_)
    acc = (np.zeros(3), np.zeros(3), np.zeros(3))
    acc2 = acc[2]
    de = np.zeros(3)
    energy[:] = 0.0  # accumulated: losses, stored, to ambient, to prescribed [J]
    n_out = 0
    for k in range(t.shape[0] - 1):
        r = k // sub
        # substeps of an input step: its length split evenly, the same h for each (the
        # differences of the grid points differ in their last bits and would refactorise)
        h = t[k + 1] - t[k] if sub == 1 else (t[(r + 1) * sub] - t[r * sub]) / sub
        _step_sources(r, P2, c2, r2, X2, T, fx, q, src)
        g, cd = _row(G2, r), _row(CD2, r)
        ins = (fx, src, q, la, lb, g, ff, ft, cd)
        slot, refactor = _factor_slot(r if varying else 0, h, k, reuse, slot_key, slot_h,
                                      slot_used)
        n_fact += refactor
        ws = (fa[slot], rhs, w, frc)  # a, rhs, w, frc
        ta0, ta1 = TA[k], TA[k + 1]
        if k == 0:  # first output: state at t0 with the inputs of step 0
            _flux(F, T, ta0, fx, src, q, la, lb, g, ff, ft, cd, False, acc[0])
            _write_output(0, T, src, q, acc[0][1], T_out, P_out, QA_out)
            peak[:] = T
            peak_t[:] = t[0]
            n_out = 1
        if method == 0:  # TR-BDF2
            ta_end = ta1
            bad = _trbdf2_step(h, ta0, ta1, C, T, T1, ins, fac, bnd, ws, F, Tg, capdiag, acc, de,
                               refactor)
        elif method == 1:  # backward Euler
            ta_end = ta1
            bad = _euler_step(h, ta1, C, T, T1, ins, fac, bnd, ws, capdiag, acc2, de, refactor)
        else:  # paper Eqs. 5-12
            ta_end = 0.5 * (ta0 + ta1)
            bad = _paper_step(h, ta_end, C, T, T1, ins, fac, bnd, ws, F, capdiag, heff, decay,
                              ln, acc2, de, refactor)
        if bad >= 0:
            info[0], info[1], info[2], info[3] = _BAD_PIVOT, k, perm[bad], n_fact
            return
        energy[0] += de[0]
        energy[2] += de[1]
        energy[3] += de[2]
        energy[1] = _advance(energy[1], T, T1, C, fx, peak, peak_t, t[k + 1])
        if n_out < out_at.shape[0] and out_at[n_out] == k + 1:
            if method == 2:
                _flux(Fg, T, ta_end, fx, src, q, la, lb, g, ff, ft, cd, False, acc2)
            _write_output(n_out, T, src, q, acc2[1], T_out, P_out, QA_out)
            n_out += 1

    info[0] = _OK
    info[3] = n_fact
