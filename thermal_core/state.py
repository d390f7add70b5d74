"""The per-state physics of a built model: ``operating_state(model, load, T)``.

Everything that depends on the operating state (shaft speeds, oil distribution, node
temperatures) and not on the topology is evaluated here, for all steps at once: the
shaft speeds and the oil in the subspaces (:func:`load_state`, independent of the
temperatures), and at given node temperatures the conductance of every link, the
capacity rates of the enthalpy flows and the component losses allocated to the nodes
(:func:`operating_state`). The transient loop of :func:`thermal_core.simulation.simulate`,
the network export of ``gearheat network`` and ISO/TR 14179-2 share these functions.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from thermal_core.errors import ConfigError, InputError
from thermal_core.load_case import LoadSteps
from thermal_core.network.conductances import ConductanceState, evaluate_conductances
from thermal_core.network.enthalpy import capacity_flows
from thermal_core.oil_state import OilState, oil_state
from thermal_core.properties.air import air_properties

__all__ = ["LoadState", "OperatingState", "load_state", "operating_state", "node_powers",
           "node_powers_stacked",
           "conductance_state", "air_speed", "vehicle_speed",
           "capacities", "oil_properties", "single_step", "CAPACITY_TEMPERATURE_K"]

_ZERO_C = 273.15
#: Temperature of the oil and air properties in the oil-air spaces' heat capacities [K].
#: Assumption: 40 C; the capacity of the oil changes by about 4 % per 20 K.
CAPACITY_TEMPERATURE_K = 313.15


@dataclass(frozen=True, eq=False)
class LoadState:
    """The temperature-independent state of every step: speeds and oil distribution, and
    the loss model's first (lossless) load pass (:mod:`thermal_core.losses.lossless`;
    None: the loss model evaluates it)."""

    steps: LoadSteps
    omega: np.ndarray                 # (steps, n_shafts) [rad/s]
    oil: OilState
    lossless: object = None           # LosslessPass of the steps or None


@dataclass(frozen=True, eq=False)
class OperatingState:
    """Per-step quantities at node temperatures ``T_C`` (arrays with a leading step axis)."""

    load: LoadState
    T_C: np.ndarray                   # (steps, n) node temperatures [C]
    conductance_W_per_K: np.ndarray   # (steps, links)
    capacity_flow_W_per_K: np.ndarray  # (steps, flows)
    losses: object                    # LossResult of the component losses
    power_W: np.ndarray               # (steps, n) losses allocated to the nodes


def single_step(speed_rpm: float, torque_Nm: float, name: str = "state") -> LoadSteps:
    """A load of one 1 s step at an input speed [rpm] and torque [N m]."""
    if not (math.isfinite(speed_rpm) and speed_rpm >= 0):
        raise InputError(f"speed_rpm = {speed_rpm}: must be >= 0")
    return LoadSteps(name, np.array([0.0, 1.0]), np.array([speed_rpm * 2 * math.pi / 60]),
                     np.array([float(torque_Nm)]))


def load_state(model, steps: LoadSteps) -> LoadState:
    """Shaft speeds (the gearbox's kinematics) and the oil in the subspaces for every step."""
    gb, net = model.gearbox, model.network
    speeds = gb.shaft_speeds(steps.input_speed_rad_s)
    omega = np.column_stack([speeds[s] for s in net.shafts])
    return LoadState(steps, omega, oil_state(gb, model.oil_layout, omega, net.shaft_column),
                     _lossless_pass(model, steps))


def _lossless_pass(model, steps: LoadSteps):
    """The loss model's first load pass of the steps, None where it has none or raises
    (then the evaluation raises it as before)."""
    lossless_pass = getattr(model.loss_model, "lossless_pass", None)
    if lossless_pass is None:
        return None
    try:
        return lossless_pass(steps.input_speed_rad_s, steps.input_torque_Nm)
    except (InputError, ConfigError):
        return None


def oil_properties(lubricant, T_oil_K: np.ndarray) -> dict:
    """Oil rho, nu, k, cp at the oil-space temperatures (arrays like ``T_oil_K``)."""
    return {"rho_oil": lubricant.rho(T_oil_K), "nu_oil": lubricant.nu_m2_s(T_oil_K),
            "k_oil": lubricant.k(T_oil_K), "cp_oil": lubricant.cp(T_oil_K)}


def capacities(model, oil_volume_m3: np.ndarray,
               T_K: float = CAPACITY_TEMPERATURE_K) -> np.ndarray:
    """Heat capacities [J/K]: solids fixed; oil spaces from their oil and air content.

    Oil and air properties at ``T_K`` (default :data:`CAPACITY_TEMPERATURE_K`, an
    Assumption).
    """
    net, lub = model.network, model.config.lubricant
    cap = net.solid_capacity.copy()
    air = air_properties(T_K)
    v_air = np.maximum(model.oil_layout.free_volume - oil_volume_m3, 0.0)
    cap[net.oil_nodes] = (oil_volume_m3 * float(lub.rho(T_K)) * float(lub.cp(T_K))
                          + v_air * float(air.rho) * float(air.cp))
    return cap


def node_powers(model, load: LoadState, T_C: np.ndarray):
    """Component losses at node temperatures ``T_C`` (steps, n) and their node powers [W]
    (with the drive unit's motor and inverter losses, :mod:`thermal_core.motor.model`)."""
    ls, net = load.steps, model.network
    return _node_powers(model, ls.input_speed_rad_s, ls.input_torque_Nm, load.oil.immersion_m,
                        *(T_C[:, c] for c in (net.gear_oil_node, net.bearing_node,
                                              net.seal_node)), T_C, load.lossless)


def node_powers_stacked(model, load: LoadState, T_fields) -> list:
    """:func:`node_powers` at several node temperature fields, each (steps, n) [C], in one
    evaluation: ``[(losses, P_nodes), ...]`` in the order of ``T_fields``.

    The fields are stacked as rows of one batch (the load repeated for each) and the
    results split back. Every step of the loss model, the allocation and the drive unit is
    evaluated on its own row (no quantity mixes steps), so each part equals the
    :func:`node_powers` of its field; one call instead of several saves the per-call cost
    of the many small array operations (:func:`thermal_core.coupling.step_terms` evaluates
    the temperatures and the temperatures + 1 K). A single step is evaluated field by field
    (numpy's matrix-vector products of one row take another code path than those of
    several rows).
    """
    steps = load.steps.steps
    if len(T_fields) < 2 or steps < 2:
        return [node_powers(model, load, T) for T in T_fields]
    ls, net, k = load.steps, model.network, len(T_fields)
    T_fields = [np.broadcast_to(T, (steps, net.n)) for T in T_fields]
    # only the node columns the losses read are stacked (the whole field for a drive unit)
    T_el = [np.concatenate([T[:, c] for T in T_fields])
            for c in (net.gear_oil_node, net.bearing_node, net.seal_node)]
    T_all = np.concatenate(T_fields) if model.drive_unit is not None else None
    lossless = None if load.lossless is None else load.lossless.tile(k)
    res, P = _node_powers(model, np.tile(ls.input_speed_rad_s, k),
                          np.tile(ls.input_torque_Nm, k),
                          np.tile(load.oil.immersion_m, (k, 1)), *T_el, T_all, lossless)
    return [(res.take_rows(slice(i * steps, (i + 1) * steps)), P[i * steps:(i + 1) * steps])
            for i in range(k)]


def _node_powers(model, omega_in, torque_in, immersion_m, T_gear_C, T_bearing_C, T_seal_C,
                 T_C, lossless=None):
    """Component losses and node powers [W] of the rows of the input speed and torque, the
    immersion depths (rows, n_gears), the temperatures of the gears' oil spaces, the
    bearing and the seal nodes [C] and the node temperatures ``T_C`` (rows, n; read by the
    drive unit only); ``lossless`` the loss model's first load pass of the rows or None."""
    net, lm = model.network, model.loss_model
    kw = {} if lossless is None else {"lossless": lossless}
    res = lm.evaluate(omega_in, torque_in, T_gear_C + _ZERO_C, immersion_m=immersion_m,
                      T_bearing_K=T_bearing_C + _ZERO_C, T_seal_K=T_seal_C + _ZERO_C, **kw)
    names, P = model.allocator.allocate(res)
    P_nodes = np.zeros((len(omega_in), net.n))
    _add_columns(P_nodes, net.index_of(names), P)
    if model.drive_unit is not None:
        _, names, P = model.drive_unit.node_powers(omega_in, torque_in, T_C, net.index_of)
        _add_columns(P_nodes, net.index_of(names), P)
    return res, P_nodes


def _add_columns(out: np.ndarray, cols: np.ndarray, values: np.ndarray) -> None:
    """``out[:, cols] += values`` with repeated columns summed in the order they occur, as
    ``np.add.at`` sums them (an order of magnitude slower): where a column repeats, one
    fancy-indexed ``+=`` per occurrence (the first occurrence of every column, then the
    second, ...), so every element gets the same additions in the same order."""
    for sel in _occurrence_rounds(cols):
        if sel is None:
            out[:, cols] += values
        else:
            out[:, cols[sel]] += values[:, sel]


def _occurrence_rounds(cols: np.ndarray) -> list:
    """Positions of the first occurrences of the columns in ``cols``, of the second, ...
    (``[None]``: every column occurs once)."""
    cols = np.asarray(cols)
    order = np.argsort(cols, kind="stable")
    s = cols[order]
    if s.size < 2 or bool(np.all(s[1:] != s[:-1])):
        return [None]
    start = np.flatnonzero(np.r_[True, s[1:] != s[:-1]])
    rank = np.empty(cols.size, dtype=np.int64)
    rank[order] = np.arange(cols.size) - np.repeat(start, np.diff(np.r_[start, cols.size]))
    return [np.flatnonzero(rank == r) for r in range(int(rank.max()) + 1)]


def operating_state(model, load, T_C, *, ambient_C: float | None = None,
                    convection: str = "model", powers=None) -> OperatingState:
    """Conductances, flows and node powers of every step at node temperatures ``T_C``.

    Parameters
    ----------
    model : thermal_core.model.GearboxModel
    load : LoadState or LoadSteps
        The steps (a :class:`LoadSteps` is turned into a :class:`LoadState` first).
    T_C : array_like, shape (), (n,) or (steps, n)
        Node temperatures [C]; prescribed boundary nodes are taken at their values.
    ambient_C : float, optional
        Ambient temperature [C]; default the configured ambient.
    convection : str
        ``"model"`` (the correlations, default) or ``"band_low"`` / ``"band_high"``: every
        convective coefficient at that end of its Table 1 band
        (:func:`thermal_core.network.bands.conductances_at_band_end`), for an uncertainty
        envelope.
    powers : tuple, optional
        ``(losses, P_nodes)`` of :func:`node_powers` at ``T_C`` (with the prescribed nodes at
        their values) when already evaluated; default: evaluated here.
    """
    if isinstance(load, LoadSteps):
        load = load_state(model, load)
    net = model.network
    T_C = net.with_fixed(np.broadcast_to(np.asarray(T_C, dtype=float), (load.steps.steps, net.n)))
    cs = _conductance_state(model, load, T_C, ambient_C)
    G = evaluate_conductances(model.network.link_table, cs)
    if convection != "model":
        from thermal_core.network.bands import CONVECTION_MODES, conductances_at_band_end

        if convection not in CONVECTION_MODES:
            raise InputError(f"convection = {convection!r}: allowed: "
                             f"{', '.join(CONVECTION_MODES)}")
        G = conductances_at_band_end(model, G, convection.removeprefix("band_"),
                                     cs.air_speed)
    props = {k: getattr(cs, k) for k in ("rho_oil", "nu_oil", "k_oil", "cp_oil")}
    Cdot = capacity_flows(model.network, load.oil.alpha, props, cs.T_oil_K, load.omega,
                          mist=cs.mist)
    res, P = node_powers(model, load, T_C) if powers is None else powers
    return OperatingState(load, T_C, G, Cdot, res, P)


def conductance_state(model, load: LoadState, T_C: np.ndarray, *,
                      ambient_C: float | None = None) -> ConductanceState:
    """The state the conductance kernels read: speeds, oil fractions, temperatures, oil
    properties at the oil-space temperatures; ``T_C`` (steps, n) [C]."""
    net = model.network
    T_C = net.with_fixed(np.broadcast_to(np.asarray(T_C, dtype=float), (load.steps.steps, net.n)))
    return _conductance_state(model, load, T_C, ambient_C)


def _conductance_state(model, load: LoadState, T_C: np.ndarray,
                       ambient_C: float | None) -> ConductanceState:
    """:func:`conductance_state` of temperatures ``T_C`` (steps, n) [C] whose prescribed
    nodes are already at their values."""
    net, cfg = model.network, model.config
    steps = load.steps.steps
    T_amb_K = (cfg.ambient.temperature_K if ambient_C is None else ambient_C + _ZERO_C)
    T_oil_K = T_C[:, net.oil_nodes] + _ZERO_C
    props = oil_properties(cfg.lubricant, T_oil_K)
    return ConductanceState(omega_shaft=load.omega, alpha_oil=load.oil.alpha, T_oil_K=T_oil_K,
                            T_node_K=T_C + _ZERO_C, T_amb_K=np.full(steps, T_amb_K),
                            air_speed=air_speed(model, load.steps), **props)


def air_speed(model, steps: LoadSteps) -> np.ndarray:
    """Air speed over the housing at every step [m/s] (``[ambient] mode``, see
    :class:`thermal_core.config.AmbientConfig`)."""
    amb = model.config.ambient
    if amb.mode == "bench":
        return np.full(steps.steps, amb.air_speed)
    return amb.air_speed_factor * vehicle_speed(model, steps)


def vehicle_speed(model, steps: LoadSteps) -> np.ndarray:
    """Vehicle speed of every step [m/s]: the cycle's, or from the output shaft speed and
    the dynamic tyre radius for a stationary load."""
    if steps.vehicle_speed_m_s is not None:
        return np.abs(np.asarray(steps.vehicle_speed_m_s, dtype=float))
    veh = model.config.vehicle
    if veh is None:
        raise InputError("ambient.mode = 'vehicle': needs a [vehicle] table (tyre radius) "
                         "to turn the load's speed into a vehicle speed")
    out = model.config.output_shaft
    w_out = np.abs(model.gearbox.shaft_speeds(steps.input_speed_rad_s)[out])
    return w_out * veh.dynamic_tyre_radius_m
