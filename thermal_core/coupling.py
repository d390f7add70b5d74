"""How the temperature-dependent terms meet the time steps: ``step`` (one pass) or ``picard``.

The losses (mesh, churning, bearings, seals at the local oil and element temperatures), the
viscosity-driven convection and the oil properties of the enthalpy flows depend on the node
temperatures; the compiled time loop (:mod:`thermal_core.solver.kernels`) takes them as
per-step inputs, with each node power linearised about its reference temperature by the
implicit coefficient ``P (1 + c (T - T_ref))`` (method paper Eq. 4, losses as sources).
Where the reference temperatures come from is the coupling:

``picard`` (the reference)
    Passes over the whole load case, every step's terms evaluated along the previous pass's
    trajectory (the first pass at the start temperature), until no node moves by more than
    ``picard_tol_K`` between two passes (:func:`thermal_core.simulation.simulate`; about 4
    passes over the WLTC).

``step`` (the default: one pass)
    One pass over the load case in windows (:func:`predict_trajectory`; 20 steps first, each
    next window twice the last, up to :data:`WINDOW_STEPS`). In each window the terms are
    evaluated from the state the window starts from, every node's shifted along the window
    by its drift (the change of its window-mean temperature between the last two windows),
    and the window is solved with one backward Euler step per load step
    (:data:`PREDICTOR_METHOD`): the predicted trajectory. Then every step's terms are
    re-evaluated once at that step's predicted state and the load case is solved with the
    full substeps and the chosen method: one Picard correction per step, done for all steps
    at once. Over the WLTC of ``vw_id3`` the prediction lies
    within tenths of a kelvin of the converged trajectory and the corrected one within
    0.01 K of ``picard``; 2 h stationary heat-ups of the shipped gearboxes within 0.03 K
    (``studies/coupling_agreement.py``; ``tests/integration/test_coupling.py`` holds it to
    0.1 K).

A prediction corrected by a fixed number of fixed-point (functional) iterations instead of
iterating to convergence is the classical predictor-corrector (PECE) use of an implicit
formula (Ascher, Petzold, Computer Methods for Ordinary Differential Equations and
Differential-Algebraic Equations, SIAM 1998, ch. 5); with terms that vary slowly with the
temperatures one correction leaves an error of the order of the prediction's error times
the contraction of the iteration (Hairer, Wanner, Solving Ordinary Differential Equations
II, 2nd ed., Springer 1996, ch. IV.8 on the convergence of simplified iterations). The
predictor may be of lower order than the corrector (Ascher and Petzold, ch. 5): the
prediction only places the reference temperatures of the correction.

Measured against ``picard`` converged to 1e-5 K (largest difference at any node and step;
20 min at 3000 rpm / 100 N m from ambient for ``vw_id3``, ``vw_id3_contour``,
``paper_example`` and ``coaxial_example``; 2 h at 2000 rpm / 20 N m and 4000 rpm / 80 N m
and the WLTC 3b from 26.4 C for the ``vw_id3`` variants): a backward Euler prediction
instead of TR-BDF2 moves none of these by more than 0.002 K (e.g. ``paper_example`` at
3000 rpm / 100 N m 0.028 -> 0.029 K) and saves one solve per load step, about 5 ms of a
WLTC simulation. Two cheaper corrections were rejected on the same cases: keeping the
prediction's temperature coefficients in the correction (a simplified Newton iteration;
one loss evaluation per step less, about 13 ms) more than doubles the stationary
deviations (``paper_example`` 0.070 K); a prediction without the coefficients (powers
explicit in the prediction) gives 0.03-0.06 K over the WLTC against 0.008 K. Beyond the
shipped operating range the one correction is not enough: ``coaxial_example`` heated
for 2 h at 4000 rpm / 80 N m to 310 C (far outside the lubricant model's range) deviates
0.16 K from ``picard`` (with either predictor).
"""

from __future__ import annotations

import dataclasses
import time

import numpy as np

from thermal_core.errors import InputError
from thermal_core.solver import make_problem, solve_transient
from thermal_core.state import LoadState, node_powers, node_powers_stacked, operating_state

__all__ = ["COUPLINGS", "WINDOW_STEPS", "PREDICTOR_METHOD", "StepTerms", "step_terms",
           "step_problem", "predict_trajectory", "slice_load", "check_coupling"]

#: The couplings of :func:`thermal_core.simulation.simulate` (``--coupling``), default first.
COUPLINGS = ("step", "picard")

#: Most load steps per window of the ``step`` coupling's prediction [-]. Assumption: 300
#: (5 min of a 1 s cycle); 150 or 600 give the same agreement with ``picard`` on the shipped
#: gearboxes (the largest deviation falls in the first, short windows of a heat-up).
WINDOW_STEPS = 300

#: Length of the first window [-]; each next window is twice the last, up to the window
#: length, so that the shift rate of the prediction is known early.
FIRST_WINDOW_STEPS = 20

#: Solver method of the ``step`` coupling's prediction: backward Euler, one solve per load
#: step (TR-BDF2 takes two), L-stable like the corrector; the corrected result moves by at
#: most 0.005 K against a TR-BDF2 prediction (module notes).
PREDICTOR_METHOD = "euler"


def check_coupling(coupling: str) -> None:
    """Raise a one-line :class:`InputError` for an unknown coupling."""
    if coupling not in COUPLINGS:
        raise InputError(f"coupling = {coupling!r}: must be one of {', '.join(COUPLINGS)}")


@dataclasses.dataclass(frozen=True, eq=False)
class StepTerms:
    """The temperature-dependent terms of every step at reference temperatures ``T_ref``."""

    T_ref: np.ndarray         # (steps, n) [C]
    state: object             # OperatingState: conductances, capacity flows, losses
    power_W: np.ndarray       # (steps, n)
    coeff: np.ndarray         # (steps, n) d ln P / dT by a 1 K difference [1/K]


def step_terms(model, ld: LoadState, T_ref: np.ndarray, amb: float,
               convection: str = "model") -> StepTerms:
    """Conductances, flows, node powers and their temperature coefficients at ``T_ref``.

    The node powers at ``T_ref`` (prescribed nodes at their values, as
    :func:`~thermal_core.state.operating_state` takes them) and at ``T_ref + 1 K`` come from
    one stacked evaluation (:func:`~thermal_core.state.node_powers_stacked`); when that
    raises an :class:`InputError` (e.g. a temperature outside the lubricant model's range),
    the two evaluations one by one raise it as they did before.
    """
    net = model.network
    shape = (ld.steps.steps, net.n)
    T0 = net.with_fixed(np.broadcast_to(np.asarray(T_ref, dtype=float), shape))
    try:
        (res, P), (_, P1) = node_powers_stacked(model, ld,
                                                [T0, np.broadcast_to(T_ref + 1.0, shape)])
    except InputError:  # raised as the evaluations one by one raise it (which field, values)
        st = operating_state(model, ld, T_ref, ambient_C=amb, convection=convection)
        P = st.power_W
        _, P1 = node_powers(model, ld, T_ref + 1.0)
    else:
        st = operating_state(model, ld, T_ref, ambient_C=amb, convection=convection,
                             powers=(res, P))
    with np.errstate(divide="ignore", invalid="ignore"):
        coeff = np.where(P > 1e-12, (P1 - P) / P, 0.0)
    return StepTerms(T_ref, st, P, coeff)


def step_problem(model, ld: LoadState, cap: np.ndarray, terms: StepTerms, initial_C,
                 amb: float, substeps: int):
    """The network problem of the steps of ``ld`` with ``terms``, each step split into
    ``substeps`` solver steps (inputs constant over a load step: one row per load step,
    ``NetworkProblem.substeps`` solver steps per row)."""
    net = model.network
    st = terms.state
    return make_problem(net.names, cap, fine_grid(ld.steps.time_s, substeps),
                        initial_C=initial_C, link_a=net.link_a, link_b=net.link_b,
                        conductance_W_per_K=st.conductance_W_per_K,
                        flow_from=net.flow_from, flow_to=net.flow_to,
                        capacity_flow_W_per_K=st.capacity_flow_W_per_K,
                        power_W=terms.power_W, power_temp_coeff_per_K=terms.coeff,
                        power_ref_C=terms.T_ref, fixed_C=net.fixed_C, ambient_C=amb,
                        substeps=substeps)


def predict_trajectory(model, ld: LoadState, cap: np.ndarray, T_start: float, amb: float,
                       method: str = PREDICTOR_METHOD, convection: str = "model",
                       window_steps: int = WINDOW_STEPS,
                       extrapolate: bool = True) -> tuple[np.ndarray, float]:
    """The predicted temperatures at the start of every step, (steps, n) [C], and the time
    spent in the compiled solver [s].

    Window by window, one solver step of ``method`` per load step, the window's end state
    the next window's start. The terms of a window are evaluated at the temperatures it
    starts from, each node's shifted along the window by its drift rate (``extrapolate``):
    the change of its mean temperature between the last two windows over the time between
    their middles (the first from the start temperature). The means follow the heat-up and not the
    load-driven swings of the fast nodes; each node's rate is its own, so that subsystems
    without heat exchange do not influence each other's prediction. The first window is
    :data:`FIRST_WINDOW_STEPS` long and each next one twice the last, up to
    ``window_steps``.
    """
    if window_steps < 1:
        raise InputError(f"window_steps = {window_steps}: must be >= 1")
    steps, n = ld.steps.steps, model.network.n
    t = ld.steps.time_s
    pred = np.empty((steps, n))
    T = np.full(n, float(T_start))
    w, rate = min(FIRST_WINDOW_STEPS, window_steps), np.zeros(n)
    mean_prev, t_prev = T.copy(), t[0]
    compiled, solve_s, a = None, 0.0, 0
    while a < steps:
        b = min(a + w, steps)
        win = slice_load(ld, a, b)
        terms = step_terms(model, win, T + np.multiply.outer(t[a:b] - t[a], rate), amb,
                           convection)
        pb = step_problem(model, win, cap, terms, T, amb, 1)
        compiled = compiled if compiled is not None else model.compiled(pb)
        t0 = time.perf_counter()
        sol = solve_transient(pb, method=method, compiled=compiled)
        solve_s += time.perf_counter() - t0
        pred[a:b] = sol.temperatures_C[:-1]
        if extrapolate:
            mean, t_mid = pred[a:b].mean(axis=0), 0.5 * (t[a] + t[b])
            rate = (mean - mean_prev) / (t_mid - t_prev)
            mean_prev, t_prev = mean, t_mid
        T, a, w = sol.temperatures_C[-1], b, min(2 * w, window_steps)
    return pred, solve_s


def slice_load(ld: LoadState, a: int, b: int) -> LoadState:
    """Steps ``a`` to ``b - 1`` of a load state (time grid ``a`` to ``b``): every per-step
    array of the load steps, the oil state and the loss model's first load pass cut to
    those steps (a window of one step of a longer load leaves the first pass to the loss
    model: numpy's matrix-vector products of one row take another code path than those of
    several rows)."""
    n = ld.steps.steps
    steps = dataclasses.replace(_cut(ld.steps, a, b, n), time_s=ld.steps.time_s[a:b + 1])
    lossless = ld.lossless
    if lossless is not None:
        lossless = _cut(lossless, a, b, n) if (b - a >= 2 or n < 2) else None
    return LoadState(steps, ld.omega[a:b], _cut(ld.oil, a, b, n), lossless)


def _cut(obj, a: int, b: int, n: int):
    """``obj`` with every array of ``n`` rows cut to rows ``a:b``: the fields of a
    dataclass and the items of a tuple, nested; an ``int`` field named ``steps`` (a row
    count) becomes ``b - a`` when it is ``n``."""
    if isinstance(obj, np.ndarray):
        return obj[a:b] if obj.ndim >= 1 and obj.shape[0] == n else obj
    if isinstance(obj, tuple):
        return tuple(_cut(v, a, b, n) for v in obj)
    if not dataclasses.is_dataclass(obj) or isinstance(obj, type):
        return obj
    cut = {}
    for f in dataclasses.fields(obj):
        v = getattr(obj, f.name)
        if f.name == "steps" and isinstance(v, int) and v == n:
            cut[f.name] = b - a
        elif isinstance(v, (np.ndarray, tuple)) or (dataclasses.is_dataclass(v)
                                                    and not isinstance(v, type)):
            w = _cut(v, a, b, n)
            if w is not v:
                cut[f.name] = w
    return dataclasses.replace(obj, **cut) if cut else obj


def fine_grid(t: np.ndarray, s: int) -> np.ndarray:
    """The time grid with every step split into ``s`` equal substeps."""
    if s == 1:
        return t
    fine = (t[:-1, None] + np.diff(t)[:, None] * (np.arange(s)[None, :] / s)).ravel()
    return np.append(fine, t[-1])
