"""Transient solution of a thermal network: compiled structure, time loop driver, result.

:class:`CompiledNetwork` (built by :func:`prepare`, kept by the caller) holds the ordering and the
symbolic LU of one topology (:mod:`thermal_core.solver.ordering`); :func:`solve_transient`
runs the compiled time loop of :mod:`thermal_core.solver.kernels` for any problem with that
topology and returns a :class:`TransientResult` with the energy account. The methods are
described in :mod:`thermal_core.solver`.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from thermal_core.compiled_math import kernel_array
from thermal_core.errors import InputError
from thermal_core.inputs import MAX_SOLVE_WORK
from thermal_core.solver.kernels import _transient_kernel
from thermal_core.solver.methods import _BAD_PIVOT, METHODS
from thermal_core.solver.ordering import ORDERINGS as _ORDERINGS
from thermal_core.solver.ordering import choose_ordering, factor_layout, node_pairs
from thermal_core.solver.problem import (  # noqa: F401 - make_problem, time_grid: doctest
    NetworkProblem,
    _fail,
    make_problem,
    time_grid,
)
from thermal_core.validity import PhysicsError, check_temperatures

__all__ = [
    "CompiledNetwork",
    "TransientResult",
    "prepare",
    "solve_transient",
]


@dataclass(frozen=True, eq=False)
class TransientResult:
    """Temperatures and energy account of a transient solution (SI, temperatures in C).

    Attributes
    ----------
    time_s : ndarray (outputs,)
        Output times [s]: every ``output_every``-th grid point and always the last one.
    temperatures_C : ndarray (outputs, n)
        Node temperatures [C]; a prescribed node shows the value of the step just ended.
    names : tuple of str
        Node names.
    method : str
        Name of the scheme (key of :data:`METHODS`).
    loss_energy_J : float
        Integral of all sources (prescribed nodes included) [J], with the scheme's weights.
    stored_energy_J : float
        ``sum C_i (T_end - T_0)`` over free nodes [J] (summed per step over the nodes free in
        that step).
    to_ambient_energy_J : float
        Heat to the ambient through links and capacity flows into the ambient [J].
    to_fixed_energy_J : float
        Heat absorbed by the prescribed-temperature nodes [J].
    energy_residual_J : float
        ``loss - stored - to_ambient - to_fixed`` [J]; round-off for mass-balanced flows.
    heat_to_ambient_W : ndarray (outputs,)
        Heat flow to the ambient at each output time [W] (inputs of the step just ended,
        of step 0 at the first output).
    power_W : ndarray (outputs, n)
        Actual source of each node at each output time [W] (after the temperature
        coefficient).
    peak_C, peak_time_s : ndarray (n,)
        Highest temperature of each node over every grid point [C] and when [s].
    steps : int
        Number of time steps taken.
    factorisations : int
        LU factorisations done; a step with the input row and the bitwise-equal step size
        of a kept factor reuses it (:mod:`thermal_core.solver.kernels`), so this is at most
        ``steps``.
    """

    time_s: np.ndarray
    temperatures_C: np.ndarray
    names: tuple[str, ...]
    method: str
    loss_energy_J: float
    stored_energy_J: float
    to_ambient_energy_J: float
    to_fixed_energy_J: float
    energy_residual_J: float
    heat_to_ambient_W: np.ndarray
    power_W: np.ndarray
    peak_C: np.ndarray = field(repr=False)
    peak_time_s: np.ndarray = field(repr=False)
    steps: int = 0
    factorisations: int = 0

    @property
    def relative_residual(self) -> float:
        """Energy residual relative to the largest term of the account [-]."""
        scale = max(abs(self.loss_energy_J), abs(self.stored_energy_J),
                    abs(self.to_ambient_energy_J), abs(self.to_fixed_energy_J))
        return abs(self.energy_residual_J) / scale if scale > 0 else 0.0

    @property
    def final_C(self) -> dict[str, float]:
        """Temperature of each node at the last grid point [C]."""
        return dict(zip(self.names, self.temperatures_C[-1].tolist(), strict=True))

    def to_dataframe(self):
        """Temperatures as a pandas DataFrame: ``time_s`` and one column per node [C]."""
        import pandas as pd

        df = pd.DataFrame(self.temperatures_C, columns=list(self.names))
        df.insert(0, "time_s", self.time_s)
        return df


class CompiledNetwork:
    """Sparsity structure, ordering and symbolic LU of one network topology.

    Built once per topology by :func:`prepare`; :meth:`solve_transient` then runs any number
    of problems with the same nodes, links and flows (new capacities, conductances, powers,
    time grids) without repeating the set-up.

    Parameters
    ----------
    problem : NetworkProblem
        Any problem with the topology (only ``n``, the link ends and the flow ends are used).
    ordering : str
        ``"auto"`` (fewest operations among the candidates), ``"rcm"`` (reverse
        Cuthill-McKee), ``"mindegree"`` or ``"natural"``.

    Attributes
    ----------
    ordering : str
        The ordering chosen.
    perm : ndarray (n,)
        Elimination order: ``perm[k]`` is the node eliminated k-th.
    nnz_factor : int
        Stored entries of L + U (diagonal included).
    factor_ops : int
        Multiply-adds of one factorisation.
    bandwidth : int
        Half bandwidth of the matrix in the chosen order (for information).
    costs : dict
        Operation count of every candidate ordering.
    """

    ORDERINGS = _ORDERINGS

    def __init__(self, problem: NetworkProblem, ordering: str = "auto"):
        if ordering != "auto" and ordering not in self.ORDERINGS:
            raise _fail("ordering", ordering, f"must be auto or one of {self.ORDERINGS}")
        n = problem.n_nodes
        self.key = problem.topology_key()
        la, lb, ff, ft = problem.link_a, problem.link_b, problem.flow_from, problem.flow_to
        names = self.ORDERINGS if ordering == "auto" else (ordering,)
        self.costs, self.ordering, order, struct = choose_ordering(
            n, node_pairs(la, lb, ff, ft), names)
        self.perm = order
        lay = factor_layout(struct, order, la, lb, ff, ft)
        self._upd = lay.upd
        self._sptr = lay.sptr
        self._sidx = lay.sidx
        self._perm = order
        self._dgo = lay.dgo  # diagonal position of original node i
        self._lp = lay.lp
        self._fp = lay.fp
        self.nnz_factor = n + 2 * lay.nnz_s
        self.factor_ops = int(self._upd.size)
        self.bandwidth = max((s[-1] - k for k, s in enumerate(struct) if s), default=0)
        self.n_nodes = n

    def matches(self, problem: NetworkProblem) -> bool:
        """Whether ``problem`` has the topology this structure was built for."""
        return problem.topology_key() == self.key

    def solve_transient(self, problem: NetworkProblem, method: str = "trbdf2",
                        output_every: int = 1) -> TransientResult:
        """Transient solution of ``problem`` on this structure; see :func:`solve_transient`."""
        if not self.matches(problem):
            raise _fail("problem", "topology", "differs from the compiled network; call prepare()")
        if method not in METHODS:
            raise _fail("method", method, f"unknown (known: {', '.join(sorted(METHODS))})")
        if isinstance(output_every, bool) or not isinstance(output_every, (int, np.integer)) \
                or output_every < 1:
            raise _fail("output_every", output_every, "must be an integer >= 1")
        work = float(self.factor_ops) * problem.steps
        if work > MAX_SOLVE_WORK:
            raise _fail("problem", f"{problem.steps} steps x {self.factor_ops} operations",
                        f"a transient solution of more than {MAX_SOLVE_WORK:.0e} operations "
                        "(steps x one factorisation) is not started; fewer steps or nodes")
        return _run(self, problem, method, int(output_every))


def prepare(problem: NetworkProblem, ordering: str = "auto") -> CompiledNetwork:
    """Structure of ``problem``'s topology (ordering, sparsity, symbolic LU), built anew.

    Keep it for repeated solves of one topology (pass it as ``compiled=`` to
    :func:`solve_transient`); a :class:`~thermal_core.model.GearboxModel` keeps the one of
    its network (:meth:`~thermal_core.model.GearboxModel.compiled`).

    Parameters
    ----------
    problem : NetworkProblem
        Problem whose nodes, links and flows define the topology.
    ordering : str
        See :class:`CompiledNetwork`.

    Returns
    -------
    CompiledNetwork
        Reusable for every problem with the same topology.
    """
    return CompiledNetwork(problem, ordering)


def _rows(x: np.ndarray) -> np.ndarray:
    x = np.asarray(x, dtype=np.float64)
    return kernel_array(x.reshape(1, -1) if x.ndim == 1 else x)


def _output_steps(steps: int, every: int) -> np.ndarray:
    out = np.arange(0, steps + 1, every, dtype=np.int64)
    if out[-1] != steps:
        out = np.append(out, steps)
    return out


def _feedback_nodes(pb: NetworkProblem) -> dict[int, str]:
    """Nodes whose power rises with their temperature by more than their links carry away.

    ``P (1 + c (T - T_ref))`` adds ``P c`` [W/K] of positive feedback; where it exceeds the
    sum of the node's conductances in some input step (a row of the per-step inputs), the
    node can run away (the description names the largest excess).
    """
    pc = np.atleast_2d(pb.power_W * pb.power_temp_coeff_per_K)
    if not np.any(pc > 0):
        return {}
    g = np.atleast_2d(pb.conductance_W_per_K)
    n = pb.n_nodes
    gsum = np.zeros((g.shape[0], n + 1))
    np.add.at(gsum.T, pb.link_a, g.T)
    np.add.at(gsum.T, pb.link_b, g.T)
    gsum = np.broadcast_to(gsum[:, :n], (max(g.shape[0], pc.shape[0]), n))
    pc = np.broadcast_to(pc, gsum.shape)
    out = {}
    for i in np.flatnonzero(np.any(pc > gsum, axis=0)):
        k = int(np.argmax(pc[:, i] - gsum[:, i]))
        out[int(i)] = (f"its power rises by P c = {pc[k, i]:.4g} W/K per kelvin "
                       f"(power_temp_coeff_per_K), more than its conductances carry away "
                       f"({gsum[k, i]:.4g} W/K)")
    return out


def _check_range(pb: NetworkProblem, T_out, peak, out_at) -> None:
    """Temperatures in the physical range; a failure names a runaway node.

    The feedback of every node (:func:`_feedback_nodes`, a pass over all steps and links)
    is only worked out when a temperature is out of range, to word the error.
    """
    where, times = "transient solution", pb.time_s[out_at]
    try:
        check_temperatures(T_out, pb.names, times, where=where)
        check_temperatures(peak[None, :], pb.names, None, where=f"{where} (peak)")
    except PhysicsError:
        fb = _feedback_nodes(pb)
        check_temperatures(T_out, pb.names, times, where=where, runaway=fb)
        check_temperatures(peak[None, :], pb.names, None, where=f"{where} (peak)", runaway=fb)
        raise


def _run(net: CompiledNetwork, pb: NetworkProblem, method: str, every: int,
         reuse: bool = True) -> TransientResult:
    """The compiled time loop on ``pb``; ``reuse=False`` factorises in every step (the
    reference the factor reuse is checked against)."""
    n = pb.n_nodes
    steps = pb.steps
    out_at = _output_steps(steps, every)
    n_out = out_at.size
    T_out = np.empty((n_out, n))
    P_out = np.empty((n_out, n))
    QA_out = np.empty(n_out)
    peak = np.empty(n)
    peak_t = np.empty(n)
    energy = np.zeros(4)
    info = np.zeros(4, dtype=np.int64)
    T0 = kernel_array(pb.initial_C)
    ever_fixed = np.any(~np.isnan(np.atleast_2d(pb.fixed_C)), axis=0)
    fixed_ids = np.flatnonzero(ever_fixed).astype(np.int64)
    ext = np.append(ever_fixed, True)  # index -1 (ambient) -> True
    bl = np.flatnonzero(ext[pb.link_a] | ext[pb.link_b]).astype(np.int64)
    bf = np.flatnonzero(ext[pb.flow_to]).astype(np.int64)
    bs = np.flatnonzero(ext[pb.flow_from]).astype(np.int64)
    _transient_kernel(
        METHODS[method].code, kernel_array(pb.time_s), kernel_array(pb.capacity_J_per_K), T0,
        pb.link_a, pb.link_b, _rows(pb.conductance_W_per_K), pb.flow_from, pb.flow_to,
        _rows(pb.capacity_flow_W_per_K), _rows(pb.power_W), _rows(pb.power_temp_coeff_per_K),
        _rows(pb.power_ref_C), _rows(pb.fixed_C), kernel_array(pb.ambient_at_points()),
        int(pb.substeps), net._perm, net._sptr, net._sidx, net._upd, net._dgo, net._lp, net._fp,
        bl, bf, bs, fixed_ids,
        out_at,
        T_out, P_out, QA_out, peak, peak_t, energy, info, bool(reuse),
    )
    if info[0] == _BAD_PIVOT:
        k, node = int(info[1]), int(info[2])
        raise InputError(
            f"step {k} (t = {pb.time_s[k]} s), node {pb.names[node]!r}: the network matrix "
            "lost diagonal dominance; a positive power_temp_coeff_per_K outweighs the "
            "conductances and capacity of this node (thermal runaway)"
        )
    _check_range(pb, T_out, peak, out_at)
    loss, store, amb, fix = (float(x) for x in energy)
    return TransientResult(
        time_s=pb.time_s[out_at].copy(),
        temperatures_C=T_out,
        names=pb.names,
        method=method,
        loss_energy_J=loss,
        stored_energy_J=store,
        to_ambient_energy_J=amb,
        to_fixed_energy_J=fix,
        energy_residual_J=loss - store - amb - fix,
        heat_to_ambient_W=QA_out,
        power_W=P_out,
        peak_C=peak,
        peak_time_s=peak_t,
        steps=steps,
        factorisations=int(info[3]),
    )



def solve_transient(problem: NetworkProblem, method: str = "trbdf2", output_every: int = 1,
                    *, compiled: CompiledNetwork | None = None) -> TransientResult:
    """Transient temperatures of a thermal network (method paper Eqs. 3-4 in time).

    Parameters
    ----------
    problem : NetworkProblem
        Network and inputs on the time grid.
    method : str
        Key of :data:`METHODS`: ``"trbdf2"`` (default, second order, L-stable),
        ``"euler"`` or ``"paper"`` (method paper Eqs. 5-12).
    output_every : int
        Keep every ``output_every``-th grid point (and the last one) [-]. The energy account
        and the peaks use every step regardless.
    compiled : CompiledNetwork, optional
        Structure from :func:`prepare`; default: built for this call.

    Returns
    -------
    TransientResult
        Temperatures [C] at the outputs and the energy account [J].

    Notes
    -----
    The first call compiles the time loop with numba (cached on disk afterwards). A bad
    method raises ``InputError``; so does a step where the matrix loses diagonal dominance
    (thermal runaway through a positive temperature coefficient).

    Examples
    --------
    Verification case V1 (single RC node, step load):

    >>> pb = make_problem(["body"], 2e4, time_grid(1000.0, 1.0), link_a=[0], link_b=[-1],
    ...                   conductance_W_per_K=20.0, power_W=400.0, ambient_C=20.0)
    >>> round(float(solve_transient(pb).temperatures_C[-1, 0]), 4)
    32.6424
    """
    net = compiled if compiled is not None else prepare(problem)
    return net.solve_transient(problem, method, output_every)

