"""Steady state of a thermal network and the heat balance of every node.

:func:`steady_system` assembles ``A T_free = b`` for the inputs of one step (method paper
Eq. 3, ambient and prescribed nodes eliminated) with scipy.sparse, :func:`solve_steady`
solves it after :func:`ungrounded_nodes` has checked that every free node has a heat path
to the ambient or to a prescribed node, and :func:`node_heat_flows` gives the balance of
every node at given temperatures (paper Eqs. 3, 7, 8).
"""

from __future__ import annotations

import warnings

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from thermal_core.errors import InputError
from thermal_core.solver.problem import NetworkProblem, _fail

__all__ = [
    "node_heat_flows",
    "solve_steady",
    "steady_system",
    "ungrounded_nodes",
]


def _step_inputs(pb: NetworkProblem, step: int):
    if isinstance(step, bool) or not isinstance(step, (int, np.integer)) \
            or not 0 <= step < pb.steps:
        raise _fail("step", step, f"must be an integer in [0, {pb.steps - 1}]")

    r = pb.input_row(step)

    def row(x):
        return np.asarray(x[r] if np.ndim(x) == 2 else x, dtype=float)

    amb = pb.ambient_at_points()
    return dict(
        g=row(pb.conductance_W_per_K), cd=row(pb.capacity_flow_W_per_K), p=row(pb.power_W),
        c=row(pb.power_temp_coeff_per_K), r=row(pb.power_ref_C), fixed=row(pb.fixed_C),
        ta=0.5 * (amb[step] + amb[step + 1]),
    )


def steady_system(problem: NetworkProblem, step: int = 0):
    """Steady system ``A T_free = b`` of step ``step`` (method paper Eq. 3, ambient eliminated).

    Parameters
    ----------
    problem : NetworkProblem
        Network and inputs.
    step : int
        Step whose inputs are used; the ambient is the step-midpoint value.

    Returns
    -------
    A : scipy.sparse.csr_matrix (n_free, n_free)
        Conductance matrix [W/K] including capacity flows and ``-power_W * c`` on the
        diagonal (symmetric positive definite without flows and coefficients).
    b : ndarray (n_free,)
        Sources and couplings to the ambient and the prescribed nodes [W].
    free : ndarray (n_free,)
        Indices of the free nodes.
    temps : ndarray (n,)
        Temperatures [C] with the prescribed nodes filled in (free nodes NaN).
    """
    s = _step_inputs(problem, step)
    n = problem.n_nodes
    fx = ~np.isnan(s["fixed"])
    free = np.flatnonzero(~fx)
    col = -np.ones(n + 1, dtype=np.int64)  # index n stands for the ambient (-1)
    col[free] = np.arange(free.size)
    temps = np.where(fx, s["fixed"], np.nan)
    text = np.append(np.where(fx, s["fixed"], 0.0), s["ta"])  # known temperatures
    known = np.append(fx, True)
    q = s["p"] * s["c"]
    b = (s["p"] - q * s["r"])[free].astype(float)
    diag = np.arange(free.size)
    rows, cols, vals = [diag], [diag], [-q[free]]
    bb = np.zeros(free.size)

    def couple(recv, other, val):  # receiver gets val*(T_other - T_recv)
        recv = np.where(recv < 0, n, recv)
        other = np.where(other < 0, n, other)
        ok = ~known[recv]
        r_, o_, v_ = recv[ok], other[ok], val[ok]
        rows.append(col[r_])
        cols.append(col[r_])
        vals.append(v_)
        unknown_o = ~known[o_]
        rows.append(col[r_[unknown_o]])
        cols.append(col[o_[unknown_o]])
        vals.append(-v_[unknown_o])
        np.add.at(bb, col[r_[~unknown_o]], v_[~unknown_o] * text[o_[~unknown_o]])

    la, lb = problem.link_a, problem.link_b
    couple(la, lb, s["g"])
    couple(lb, la, s["g"])
    couple(problem.flow_to, problem.flow_from, s["cd"])
    A = sp.csr_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
                      shape=(free.size, free.size))
    return A, b + bb, free, temps


def ungrounded_nodes(problem: NetworkProblem, step: int = 0) -> np.ndarray:
    """Free nodes without a heat path to the ambient or to a prescribed node.

    A node is grounded if a chain of links with positive conductance, or of capacity flows
    followed upstream (the receiver depends on the sender), leads from it to the ambient or
    to a prescribed-temperature node in step ``step``. The steady state of the others is
    undefined.

    Parameters
    ----------
    problem : NetworkProblem
        Network and inputs.
    step : int
        Step whose conductances, flows and prescribed nodes are used.

    Returns
    -------
    ndarray of int
        Indices of the ungrounded free nodes (empty if none).
    """
    s = _step_inputs(problem, step)
    n = problem.n_nodes
    fx = ~np.isnan(s["fixed"])
    # node i depends on j if j appears in i's balance with a positive coefficient
    la, lb, g = problem.link_a, problem.link_b, s["g"]
    ff, ft, cd = problem.flow_from, problem.flow_to, s["cd"]
    src = np.concatenate([la[g > 0], lb[g > 0], ft[cd > 0]])
    dst = np.concatenate([lb[g > 0], la[g > 0], ff[cd > 0]])
    src = np.where(src < 0, n, src)
    dst = np.where(dst < 0, n, dst)
    grounded = np.append(fx, True)
    rev: list[list[int]] = [[] for _ in range(n + 1)]
    for a_, b_ in zip(src.tolist(), dst.tolist(), strict=True):
        rev[b_].append(a_)
    stack = list(np.flatnonzero(grounded))
    while stack:
        v = stack.pop()
        for u in rev[v]:
            if not grounded[u]:
                grounded[u] = True
                stack.append(u)
    return np.flatnonzero(~grounded[:n])


def solve_steady(problem: NetworkProblem, step: int = 0) -> np.ndarray:
    """Steady temperatures ``G T = P`` for the inputs of step ``step`` (method paper Eq. 3).

    Parameters
    ----------
    problem : NetworkProblem
        Network and inputs.
    step : int
        Step whose inputs are used (ambient at the step midpoint).

    Returns
    -------
    ndarray (n,)
        Steady temperatures [C]; prescribed nodes at their value. The temperature
        coefficient of the sources is included (``P = s + q T`` inside the matrix).

    Raises
    ------
    InputError
        A free node without a heat path to the ambient or to a prescribed node, or a
        singular system.
    """
    lost = ungrounded_nodes(problem, step)
    if lost.size:
        names = ", ".join(problem.names[i] for i in lost[:8])
        raise InputError(
            f"nodes without a heat path to ambient or to a fixed-temperature node: {names}"
            f"{' ...' if lost.size > 8 else ''} (steady state undefined)"
        )
    A, b, free, temps = steady_system(problem, step)
    if free.size:
        with np.errstate(all="ignore"), warnings.catch_warnings():
            warnings.simplefilter("ignore", spla.MatrixRankWarning)  # caught below as NaN
            x = spla.spsolve(A.tocsc(), b) if free.size > 1 else b / A.toarray()[0]
        x = np.atleast_1d(np.asarray(x, dtype=float))
        if not np.all(np.isfinite(x)):
            raise InputError("steady system is singular: a temperature coefficient cancels "
                             "the conductances of a node")
        temps[free] = x
    return temps


def node_heat_flows(problem: NetworkProblem, temperatures_C, step: int = 0) -> dict:
    """Heat balance of every node at given temperatures (method paper Eqs. 3, 7, 8).

    Parameters
    ----------
    problem : NetworkProblem
        Network and inputs.
    temperatures_C : array (n,)
        Node temperatures [C] (prescribed nodes are taken at their value).
    step : int
        Step whose inputs are used (ambient at the step midpoint).

    Returns
    -------
    dict
        ``net_W`` (n,): net heat into each node (``C dT/dt`` for a free node) [W];
        ``power_W`` (n,): actual sources [W]; ``loss_W``, ``to_ambient_W``, ``to_fixed_W``:
        totals [W]; ``residual_W = loss - sum(net over free) - to_ambient - to_fixed``.
    """
    s = _step_inputs(problem, step)
    T = np.array(temperatures_C, dtype=float)
    if T.shape != (problem.n_nodes,):
        raise _fail("temperatures_C.shape", T.shape, f"must be ({problem.n_nodes},)")
    fx = ~np.isnan(s["fixed"])
    T[fx] = s["fixed"][fx]
    n = problem.n_nodes
    text = np.append(T, s["ta"])
    power = s["p"] * (1.0 + s["c"] * (T - s["r"]))
    net = power.copy()
    la = np.where(problem.link_a < 0, n, problem.link_a)
    lb = np.where(problem.link_b < 0, n, problem.link_b)
    q_ab = s["g"] * (text[la] - text[lb])
    sink = np.zeros(n + 1)
    np.add.at(sink, la, -q_ab)
    np.add.at(sink, lb, q_ab)
    ff = np.where(problem.flow_from < 0, n, problem.flow_from)
    ft = np.where(problem.flow_to < 0, n, problem.flow_to)
    np.add.at(sink, ft, s["cd"] * (text[ff] - text[ft]))
    net += sink[:n]
    to_amb = float(sink[n])
    to_fix = float(net[fx].sum())
    loss = float(power.sum())
    return dict(net_W=net, power_W=power, loss_W=loss, to_ambient_W=to_amb,
                to_fixed_W=to_fix, residual_W=loss - float(net[~fx].sum()) - to_amb - to_fix)
