"""The orchestrator: ``simulate(model, load_case) -> SimulationResult`` (paper Fig. 1).

Reads top to bottom like the method paper's flow chart:

1. geometry, oil layout, thermal network and loss model, built once in the
   :class:`~thermal_core.model.GearboxModel`;
2. the load case as per-step arrays (:mod:`thermal_core.load_case`), shaft speeds from the
   kinematics;
3. the oil distribution X of every stage at every step from the SPH tables
   (:mod:`thermal_core.oil_distribution`) and from it the oil in every subspace, its oil
   volume fraction, capacity and the gears' immersion (:mod:`thermal_core.oil_state`);
4. for every step at once (:func:`thermal_core.state.operating_state`): conductances,
   enthalpy flows, component losses at the local node temperatures allocated to nodes,
   with their temperature coefficient (d ln P / dT, by a 1 K difference) put into the
   implicit system;
5. the time-step solution (:mod:`thermal_core.solver`). The temperature-dependent terms
   are evaluated per step at reference temperatures, so nothing inside the compiled time
   loop calls back into Python; where the references come from is the coupling
   (:mod:`thermal_core.coupling`): ``step`` (default) predicts the trajectory in one pass
   over the load case, window by window, and corrects every step once; ``picard`` (the
   reference) repeats whole-cycle passes along the previous pass's trajectory (the first
   at the start temperature) until no node changes by more than ``picard_tol_K`` between
   two passes, at most ``passes`` (8); the largest change between the last two is
   reported as ``picard_change_K``.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, replace

import numpy as np
import pandas as pd

from thermal_core.coupling import (
    WINDOW_STEPS,
    check_coupling,
    predict_trajectory,
    step_problem,
    step_terms,
)
from thermal_core.errors import InputError
from thermal_core.load_case import load_steps
from thermal_core.model import GearboxModel, as_model
from thermal_core.motor.results import subsystem_hotspots
from thermal_core.results import SimulationResult, SimulationSummary
from thermal_core.solver import METHODS, solve_transient
from thermal_core.state import capacities, load_state
from thermal_core.validity import ABSOLUTE_ZERO_C, CEILING_C, check_energy

__all__ = ["SimulationResult", "SimulationSummary", "simulate", "class_hotspots",
           "HOTSPOT_CLASSES"]

_ZERO_C = 273.15


def simulate(model: GearboxModel, load, *, method: str = "trbdf2",
             start_temp_C: float | None = None,
             ambient_C: float | None = None, passes: int = 8, substeps: int = 3,
             picard_tol_K: float = 0.05, output_every: int = 1,
             progress: bool = False, convection: str = "model", coupling: str = "step",
             window_steps: int = WINDOW_STEPS) -> SimulationResult:
    """Simulate a gearbox over a load case (stationary point or driving cycle).

    Parameters
    ----------
    model : thermal_core.model.GearboxModel
        The built gearbox (a :class:`~thermal_core.gearbox.Gearbox` or a configuration name is
        built into a model first).
    load : StationaryLoad or CycleLoad
    method : str
        Solver method name (``trbdf2`` default, ``euler``, ``paper``); the ``step``
        coupling's prediction always takes backward Euler steps
        (:data:`thermal_core.coupling.PREDICTOR_METHOD`), its correction this method.
    start_temp_C, ambient_C : float, optional
        Start temperature of every node and ambient temperature [C]; default the
        configured ambient for both.
    passes : int
        Most Picard passes over the load case for the temperature-dependent terms (>= 1).
    picard_tol_K : float
        Stop the passes when no node temperature changes by more than this between two
        passes [K] (reported as ``picard_change_K``).
    substeps : int
        Solver steps per load step (>= 1). The inputs stay constant over a load step; the
        substeps resolve the fast oil-air and flank nodes (time constants below 1 s), so that
        the result agrees with an adaptive stiff integrator (solve_ivp Radau, rtol 1e-8) to a
        few hundredths of a kelvin at 1 s load steps (default 3).
    output_every : int
        Keep every k-th step in the temperature output (the energy account uses all).
    progress : bool
        Show a progress bar over the passes (with the steps solved and the last change).
    convection : str
        ``"model"`` (default), or ``"band_low"`` / ``"band_high"``: every convective
        coefficient at that end of its Table 1 band (an uncertainty envelope, see
        :func:`thermal_core.state.operating_state`).
    coupling : str
        How the temperature-dependent terms follow the solution
        (:mod:`thermal_core.coupling`): ``"step"`` (default; one pass: predicted window by
        window, corrected once per step) or ``"picard"`` (whole-cycle passes, the reference;
        ``passes`` and ``picard_tol_K`` apply to it only).
    window_steps : int
        Most load steps per window of the ``step`` prediction (they grow from 20 steps).
    """
    _check_options(method, passes, substeps)
    check_coupling(coupling)
    t0 = time.perf_counter()
    model = as_model(model)
    t_build = time.perf_counter() - t0
    cfg = model.config
    amb = cfg.ambient.temperature_K - _ZERO_C if ambient_C is None else float(ambient_C)
    T_start = amb if start_temp_C is None else float(start_temp_C)
    for key, v in (("ambient_C", amb), ("start_temp_C", T_start)):
        if not (np.isfinite(v) and ABSOLUTE_ZERO_C < v <= CEILING_C):
            raise InputError(f"{key} = {v}: must lie above absolute zero ({ABSOLUTE_ZERO_C} C) "
                             f"and at most {CEILING_C:g} C")
    ls = load_steps(load, model.gearbox)
    ld = load_state(model, ls)                               # speeds, oil X, immersion
    cap = capacities(model, ld.oil.mean_oil_volume_m3)       # (n,)
    if coupling == "step":
        last = _one_pass(model, ld, cap, T_start, amb, method, substeps, convection,
                         window_steps)
    else:
        last = _picard(model, ld, cap, T_start, amb, method, substeps, convection, passes,
                       picard_tol_K, progress)
    return _result(model, ld, last, method, coupling, output_every, t0, t_build)


def _result(model, ld, last, method, coupling, output_every, t0, t_build) -> SimulationResult:
    """The checked energy account and the tables and summary of the last pass (``t0``: when
    the simulation started, ``t_build``: how long the model took [s])."""
    ls, sol = ld.steps, last.solution
    check_energy(sol.energy_residual_J, (sol.loss_energy_J, sol.stored_energy_J,
                                         sol.to_ambient_energy_J, sol.to_fixed_energy_J),
                 where=f"{model.name} / {ls.name}")
    losses, components, summary = (
        _node_loss_table(model.network, ls, last), _component_table(ls, last.losses),
        _summary(model.network, ls, last, method, coupling))
    summary = replace(summary, range_notes=tuple(ld.oil.warnings))
    if model.drive_unit is not None:
        losses, components, summary = _with_drive_unit(model, ls, last, losses, components,
                                                       summary)
    return SimulationResult(
        gearbox_name=model.name, load_name=ls.name, method=method,
        temperatures=_temperature_table(model.network, ls, last.T, output_every),
        losses=losses,
        components=components,
        operating_points=_operating_points(model.gearbox, model.network, ls, ld.oil, ld.omega),
        summary=summary, problem=last.problem,
        timings_s={"build_s": t_build, "solve_s": last.solve_s,
                   "total_s": time.perf_counter() - t0})


def _with_drive_unit(model, ls, last, losses, components, summary):
    """The motor and inverter loss components, the heat across the couplings per step and
    in total, and the hotspot of every subsystem (:mod:`thermal_core.motor.results`)."""
    from thermal_core.motor.results import coupling_heat_W, motor_component_table

    # one row per load step (the problem's input steps; its solver substeps share the row)
    G = np.asarray(last.problem.conductance_W_per_K)[: ls.steps]
    heat = coupling_heat_W(model.network, G, last.T)
    losses = losses.assign(**{f"{k}_W": v for k, v in heat.items()})
    components = pd.concat([components, motor_component_table(model, ls, last.T)], axis=1)
    energy = {f"{k}_J": float(np.sum(v * ls.dt_s)) for k, v in heat.items()}
    return losses, components, replace(summary, coupling_energy_J=energy)


def _check_options(method: str, passes: int, substeps: int) -> None:
    if method not in METHODS:
        raise InputError(f"method = {method!r}: must be one of {', '.join(METHODS)}")
    if passes < 1:
        raise InputError(f"passes = {passes}: must be >= 1")
    if substeps < 1:
        raise InputError(f"substeps = {substeps}: must be >= 1")


def _picard(model, ld, cap, T_start, amb, method, substeps, convection, passes, tol,
            progress) -> _PicardPass:
    """Whole-cycle passes until no node changes by more than ``tol`` [K] (at most ``passes``)."""
    bar = _progress_bar(progress, passes, f"{ld.steps.name}: {ld.steps.steps} steps, "
                                          "Picard pass")
    last = _PicardPass.start(ld.steps.steps, model.network.n, T_start)
    for _ in range(passes):
        last = last.next(model, ld, cap, T_start, amb, method, substeps, bar, convection)
        if last.change < tol:
            break
    if bar is not None:
        bar.close()
    return last


def _one_pass(model, ld, cap, T_start, amb, method, substeps, convection,
              window_steps) -> _PicardPass:
    """The ``step`` coupling: the predicted trajectory, then every step corrected once
    (with ``method`` and ``substeps``; the prediction takes one backward Euler step per load
    step, :data:`thermal_core.coupling.PREDICTOR_METHOD`).

    ``correction_K`` of the result is the largest change the correction made to the
    prediction.
    """
    pred, solve_s = predict_trajectory(model, ld, cap, T_start, amb, convection=convection,
                                       window_steps=window_steps)
    last = _PicardPass(T=np.vstack([pred, pred[-1:]]), solve_s=solve_s)
    last = last.next(model, ld, cap, T_start, amb, method, substeps, None, convection)
    change = float(np.abs(last.T[:-1] - pred).max())
    return replace(last, history=(), correction_K=change)


@dataclass(frozen=True, eq=False)
class _PicardPass:
    """One pass over the load case: the temperature-dependent terms evaluated along the
    previous pass's trajectory ``T_ref`` and the solution they gave."""

    T: np.ndarray                     # (steps + 1, n) trajectory of this pass [C]
    T_ref: np.ndarray | None = None   # (steps, n) temperatures the terms were evaluated at
    power_W: np.ndarray | None = None
    coeff: np.ndarray | None = None   # d ln P / dT of every node power [1/K]
    losses: object = None
    solution: object = None
    problem: object = None
    compiled: object = None
    history: tuple = ()
    solve_s: float = 0.0
    correction_K: float | None = None   # step coupling: largest change of the correction

    @classmethod
    def start(cls, steps: int, n: int, T_start: float) -> _PicardPass:
        """The trajectory before the first pass: the start temperature everywhere."""
        return cls(T=np.full((steps + 1, n), T_start))

    @property
    def change(self) -> float:
        """Largest change of any node between the last two passes [K] (inf after one)."""
        return self.history[-1] if self.history else np.inf

    def next(self, model, ld, cap, T_start, amb, method, substeps, bar,
             convection: str = "model") -> _PicardPass:
        """The next pass: terms along this trajectory, solved over the whole load case."""
        T_step = self.T[:-1]
        terms = step_terms(model, ld, T_step, amb, convection)
        st, P, coeff = terms.state, terms.power_W, terms.coeff
        problem = step_problem(model, ld, cap, terms, np.full(model.network.n, T_start), amb,
                               substeps)
        compiled = self.compiled if self.compiled is not None else model.compiled(problem)
        t1 = time.perf_counter()
        sol = solve_transient(problem, method=method, output_every=substeps, compiled=compiled)
        solve_s = self.solve_s + time.perf_counter() - t1
        first = self.solution is None
        change = np.inf if first else float(np.abs(sol.temperatures_C - self.T).max())
        if bar is not None:
            bar.update(1)
            if np.isfinite(change):
                bar.set_postfix(change_K=f"{change:.3g}")
        return _PicardPass(T=sol.temperatures_C, T_ref=T_step, power_W=P, coeff=coeff,
                           losses=st.losses, solution=sol, problem=problem, compiled=compiled,
                           history=(*self.history, change) if not first else (np.inf,),
                           solve_s=solve_s)


def _temperature_table(net, ls, T, output_every: int) -> pd.DataFrame:
    keep = np.arange(0, ls.steps + 1, max(1, int(output_every)))
    if keep[-1] != ls.steps:
        keep = np.append(keep, ls.steps)
    temps = pd.DataFrame(T[keep], columns=list(net.names))
    temps.insert(0, "time_s", ls.time_s[keep])
    return temps


def _node_loss_table(net, ls, last: _PicardPass) -> pd.DataFrame:
    """Node powers at the solved temperatures (the implicit temperature coefficient)."""
    P_act = last.power_W * (1.0 + last.coeff * (last.T[:-1] - last.T_ref))
    losses = pd.DataFrame(P_act, columns=[f"{n}_loss_W" for n in net.names])
    losses.insert(0, "time_s", ls.time_s[:-1])
    losses["total_loss_W"] = P_act.sum(axis=1)
    losses["heat_to_ambient_W"] = np.asarray(last.solution.heat_to_ambient_W)[: ls.steps]
    return losses


def _component_table(ls, res) -> pd.DataFrame:
    comps = pd.DataFrame(res.loss_W, columns=[f"{n}_loss_W" for n in res.names])
    comps.insert(0, "time_s", ls.time_s[:-1])
    return comps


def _progress_bar(show: bool, total: int, desc: str):
    """A tqdm bar over the Picard passes, or None."""
    if not show:
        return None
    from tqdm import tqdm

    return tqdm(total=total, desc=desc, unit="pass", leave=False, disable=None)  # TTY only


def _summary(net, ls, last: _PicardPass, method: str, coupling: str) -> SimulationSummary:
    res, sol, history = last.losses, last.solution, last.history
    T = sol.temperatures_C
    comp = net.component_nodes
    flat = int(np.argmax(T[:, comp]))
    k, j = divmod(flat, comp.size)
    dt = ls.dt_s
    p_in = ls.input_power_W
    p_loss = res.total_loss_W
    p_out = p_in - p_loss  # traction: less power out; recuperation: more power in at the output
    trac = p_in > 0
    rec = p_in < 0
    e_in_trac = float(np.sum(p_in[trac] * dt[trac]))
    e_out_trac = float(np.sum(p_out[trac] * dt[trac]))
    e_in_rec = float(-np.sum(p_out[rec] * dt[rec]))   # power entering at the output
    e_out_rec = float(-np.sum(p_in[rec] * dt[rec]))   # power delivered at the input
    loss_J = float(sol.loss_energy_J)
    eta_c, note_c = _efficiency(e_out_trac, e_in_trac, "traction")
    eta_r, note_r = _efficiency(e_out_rec, e_in_rec, "recuperation")
    limited = 0 if ls.motor_limited is None else int(np.count_nonzero(ls.motor_limited))
    return SimulationSummary(
        method=method,
        steps=ls.steps,
        duration_s=float(ls.time_s[-1] - ls.time_s[0]),
        hotspot_C=float(T[k, comp[j]]),
        hotspot_node=net.names[comp[j]],
        hotspot_time_s=float(sol.time_s[k]),
        final_C={n: float(T[-1, i]) for i, n in enumerate(net.names)},
        input_energy_J=e_in_trac,
        loss_energy_J=loss_J,
        component_loss_energy_J=float(np.sum(p_loss * dt)),
        cycle_efficiency=eta_c,
        recuperation_efficiency=eta_r,
        stored_energy_J=float(sol.stored_energy_J),
        to_ambient_energy_J=float(sol.to_ambient_energy_J),
        to_boundary_energy_J=float(sol.to_fixed_energy_J),
        energy_residual_J=float(sol.energy_residual_J),
        energy_residual_rel=float(sol.energy_residual_J) / loss_J if loss_J else 0.0,
        picard_passes=len(history),
        picard_change_K=float(history[-1]) if len(history) > 1 else None,
        coupling=coupling,
        coupling_correction_K=last.correction_K,
        hotspots=class_hotspots(net, T, sol.time_s),
        subsystem_hotspots=subsystem_hotspots(net, T, sol.time_s),
        cycle_efficiency_note=note_c,
        recuperation_efficiency_note=note_r,
        motor_limited_steps=limited,
        motor_limited_share=limited / ls.steps if ls.steps else 0.0,
    )


def _efficiency(e_out: float, e_in: float, what: str) -> tuple[float, str | None]:
    """Output / input energy, or NaN with the reason when it is undefined."""
    if not e_in > 0:
        return float("nan"), f"no {what} energy in the load case (input energy {e_in:.6g} J)"
    eta = e_out / e_in
    if not 0.0 <= eta <= 1.0:
        return float("nan"), (f"the losses exceed the {what} input energy ({e_in:.6g} J in, "
                              f"{e_out:.6g} J out): the demand lies below the gearbox drag")
    return eta, None


#: Component class -> node kind of the nodes table (the classes of ``summary.hotspots``).
HOTSPOT_CLASSES = {"gear": "gear", "bearing": "bearing", "seal": "seal",
                   "shaft": "shaft_segment", "oil": "oil_space", "housing": "housing_segment"}


def class_hotspots(net, T: np.ndarray, time_s: np.ndarray) -> dict[str, dict]:
    """Hottest node of every component class over the run: ``{class: {node, C, time_s}}``.

    Classes (:data:`HOTSPOT_CLASSES`) absent from the network are left out.
    """
    kinds = net.nodes["kind"].to_numpy()
    out = {}
    for cls, kind in HOTSPOT_CLASSES.items():
        idx = np.flatnonzero(kinds == kind)
        if idx.size == 0:
            continue
        k, j = divmod(int(np.argmax(T[:, idx])), idx.size)
        out[cls] = {"node": net.names[idx[j]], "C": float(T[k, idx[j]]),
                    "time_s": float(time_s[k])}
    return out


def _operating_points(gearbox, net, ls, oil, omega) -> pd.DataFrame:
    d = {"time_s": ls.time_s[:-1], "input_speed_rpm": ls.input_speed_rad_s * 60 / (2 * np.pi),
         "input_torque_Nm": ls.input_torque_Nm, "input_power_W": ls.input_power_W}
    if ls.vehicle_speed_m_s is not None:
        d["vehicle_speed_kmh"] = ls.vehicle_speed_m_s * 3.6
    for i, s in enumerate(net.shafts):
        d[f"{s}_speed_rpm"] = omega[:, i] * 60 / (2 * np.pi)
    for st, x in zip(gearbox.stages, oil.X.T, strict=True):
        d[f"X_{st.name}"] = x
    return pd.DataFrame(d)
