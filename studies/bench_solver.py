"""Benchmark of the thermal-network solver on the shipped VW ID.3 network over the WLTC.

Runs side by side on the same network and inputs (the network problem of ``vw_id3`` over
the WLTC 3b from 26.4 C at 24 C ambient, 1800 load steps of 3 solver steps each, as the
default ``simulate`` solves it; ``--network synthetic`` a gearbox-like stand-in network):

* ``prepare`` (ordering, symbolic LU) and the first-call numba compilation, separately;
* the compiled ``trbdf2`` solve of one pass (best of a few repeats), and ``euler`` /
  ``paper`` for information;
* the compiled solver time of a whole simulation with the default one-pass coupling
  (``step``: prediction and corrected pass) and with the Picard reference (all passes);
* a naive dense reference: numpy builds the TR-BDF2 matrix every step and calls
  ``np.linalg.solve`` for both stages (same scheme, so it must agree to round-off);
* ``scipy.sparse.linalg.splu`` once per step (same scheme);
* ``scipy.integrate.solve_ivp(Radau)`` integrating every load step separately with its
  constant inputs, at equal accuracy: the loosest tolerance whose temperatures lie within
  0.05 K of a converged reference (the compiled TR-BDF2 on a 10 times finer grid);

and prints them in one table as ratios to the compiled one-pass solve.

Usage::

    python studies/bench_solver.py [--network id3|synthetic] [--nodes N] [--steps S]
                                   [--repeats R] [--quick] [--out DIR]

``--quick`` (300 load steps, Radau over the first 60) finishes in well under 20 s.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from scipy.integrate import solve_ivp

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from thermal_core.solver import (  # noqa: E402
    TRBDF2_GAMMA,
    CompiledNetwork,
    NetworkProblem,
    make_problem,
    prepare,
    solve_transient,
    time_grid,
)

__all__ = ["gearbox_like_network", "naive_dense_trbdf2", "splu_trbdf2", "radau_reference",
           "cold_compile_time", "main"]


def gearbox_like_network(n_nodes: int = 150, steps: int = 1800, seed: int = 1) -> NetworkProblem:
    """Synthetic network with the structure of a gearbox model (not a physical gearbox).

    A housing shell (grid of segments, each linked to the ambient), oil spaces linked to
    their housing region (hubs), shafts as chains of segments, gears (flank, tooth, body) and
    bearings (inner ring, rollers, outer ring) hanging on shaft segments and exchanging with
    an oil space, a mass-balanced oil circulation between the oil spaces (capacity flows),
    conductances and losses that change every step.

    Parameters
    ----------
    n_nodes : int
        Approximate number of nodes [-].
    steps : int
        Number of 1 s steps [-].
    seed : int
        Random seed [-].

    Returns
    -------
    NetworkProblem
    """
    rng = np.random.default_rng(seed)
    net = _Nodes()
    housing = _housing_shell(net, rng, n_nodes)
    oil = _oil_spaces(net, rng, housing, n_nodes)
    powered = _shafts_gears_bearings(net, rng, housing, oil, n_nodes)
    n = len(net.names)
    cap_arr = np.asarray(net.cap)
    la = np.array([x[0] for x in net.links])
    lb = np.array([x[1] for x in net.links])
    g0 = np.array([x[2] for x in net.links])

    t = time_grid(float(steps), 1.0)
    tm = 0.5 * (t[:-1] + t[1:])
    speed = 0.5 + 0.5 * np.abs(np.sin(2 * np.pi * tm / 600.0)) \
        + 0.1 * rng.standard_normal(steps).cumsum() / np.sqrt(steps)
    speed = np.clip(speed, 0.05, None)
    # convective links (to oil spaces and ambient) follow the speed, conduction is constant
    is_conv = np.isin(la, oil) | np.isin(lb, oil) | (lb < 0)
    phase = rng.uniform(0, 2 * np.pi, la.size)
    factor = 1.0 + 0.3 * np.sin(2 * np.pi * tm[:, None] / 300.0 + phase[None, :])
    cond = np.where(is_conv[None, :], g0[None, :] * factor * speed[:, None] ** 0.5,
                    g0[None, :])
    power = np.zeros((steps, n))
    share = rng.uniform(0.5, 1.5, len(powered))
    power[:, powered] = 300.0 * speed[:, None] ** 1.5 * share[None, :] / len(powered) * 10
    coeff = np.zeros(n)
    coeff[powered] = -0.002  # losses fall with temperature (oil viscosity)
    flow_from = oil  # oil circulation through the oil spaces, mass balanced
    flow_to = oil[1:] + [oil[0]]
    capflow = 20.0 * speed[:, None] * np.ones((1, len(flow_from)))
    return make_problem(
        net.names, cap_arr, t, link_a=la, link_b=lb, conductance_W_per_K=cond,
        flow_from=flow_from, flow_to=flow_to, capacity_flow_W_per_K=capflow,
        power_W=power, power_temp_coeff_per_K=coeff, power_ref_C=60.0, ambient_C=25.0,
        initial_C=np.full(n, 25.0),
    )


class _Nodes:
    """Node names, capacities [J/K] and links (a, b, conductance [W/K]; b = -1: ambient)."""

    def __init__(self) -> None:
        self.names: list[str] = []
        self.cap: list[float] = []
        self.links: list[tuple[int, int, float]] = []

    def node(self, name: str, c: float) -> int:
        self.names.append(name)
        self.cap.append(c)
        return len(self.names) - 1


def _housing_shell(net: _Nodes, rng, n_nodes: int) -> np.ndarray:
    """Grid of housing segments, linked to their neighbours and the ambient."""
    n_housing = max(6, int(0.35 * n_nodes))
    cols = max(3, int(round(np.sqrt(n_housing * 1.5))))
    rows = max(2, n_housing // cols)
    housing = np.array([[net.node(f"housing_{r}_{c}", 800.0 * rng.uniform(0.7, 1.3))
                         for c in range(cols)] for r in range(rows)])
    links = net.links
    for r in range(rows):
        for c in range(cols):
            h = int(housing[r, c])
            links.append((h, -1, rng.uniform(1.0, 4.0)))
            if c + 1 < cols:
                links.append((h, int(housing[r, c + 1]), rng.uniform(5.0, 15.0)))
            if r + 1 < rows:
                links.append((h, int(housing[r + 1, c]), rng.uniform(5.0, 15.0)))
    return housing


def _oil_spaces(net: _Nodes, rng, housing: np.ndarray, n_nodes: int) -> list[int]:
    """Oil spaces, each linked to its housing region (a hub) and to the next oil space."""
    n_oil = max(2, n_nodes // 25)
    oil = [net.node(f"oil_space_{i}", 1500.0) for i in range(n_oil)]
    regions = np.array_split(housing.T.ravel(), n_oil)
    for o, reg in zip(oil, regions, strict=True):
        for h in reg:
            net.links.append((o, int(h), rng.uniform(2.0, 8.0)))
    for a_, b_ in zip(oil[:-1], oil[1:], strict=True):
        net.links.append((a_, b_, 3.0))
    return oil


def _shafts_gears_bearings(net: _Nodes, rng, housing: np.ndarray, oil: list[int],
                           n_nodes: int) -> list[int]:
    """Shafts as chains of segments carrying gears and bearings; returns the powered nodes
    (gear flanks, bearing rollers)."""
    n_oil = len(oil)
    comp_budget = n_nodes - len(net.names)
    n_shafts = 3
    seg_per_shaft = max(3, (comp_budget // n_shafts) // 3)  # a segment carries ~2 nodes more
    powered: list[int] = []
    for s in range(n_shafts):
        segs = [net.node(f"shaft{s}_seg{i}", 300.0) for i in range(seg_per_shaft)]
        for a_, b_ in zip(segs[:-1], segs[1:], strict=True):
            net.links.append((a_, b_, 20.0))
        for i, seg in enumerate(segs):
            o = oil[(s * seg_per_shaft + i) * n_oil // (n_shafts * seg_per_shaft)]
            net.links.append((seg, o, rng.uniform(0.5, 2.0)))
        i = 0
        while i < len(segs) and len(net.names) < n_nodes:
            o = oil[(s * seg_per_shaft + i) * n_oil // (n_shafts * seg_per_shaft)]
            if i % 3 == 1:
                powered.append(_gear(net, f"gear{s}_{i}", segs[i], o))
            elif i % 3 == 2:
                powered.append(_bearing(net, rng, f"bearing{s}_{i}", segs[i], o, housing))
            i += 1
    return powered


def _gear(net: _Nodes, name: str, seg: int, o: int) -> int:
    """A gear on shaft segment ``seg``: flank - tooth - body, all touching oil space o;
    returns the flank."""
    f = net.node(f"{name}_flank", 50.0)
    t = net.node(f"{name}_tooth", 400.0)
    b = net.node(f"{name}_body", 1200.0)
    net.links += [(f, t, 40.0), (t, b, 60.0), (b, seg, 80.0), (f, o, 3.0),
                  (t, o, 2.0), (b, o, 4.0)]
    return f


def _bearing(net: _Nodes, rng, name: str, seg: int, o: int, housing: np.ndarray) -> int:
    """A bearing between shaft segment ``seg`` and a random housing segment: inner ring -
    rollers - outer ring, all touching oil space o; returns the rollers."""
    ir = net.node(f"{name}_inner", 150.0)
    ro = net.node(f"{name}_rollers", 60.0)
    orr = net.node(f"{name}_outer", 200.0)
    hseg = int(housing.ravel()[rng.integers(housing.size)])
    net.links += [(seg, ir, 50.0), (ir, ro, 15.0), (ro, orr, 15.0),
                  (orr, hseg, 30.0), (ro, o, 1.5), (ir, o, 1.0), (orr, o, 1.0)]
    return ro


def _step_row(pb: NetworkProblem, x: np.ndarray, k: int) -> np.ndarray:
    """The inputs of ``x`` in solver step ``k``: its row ``k // pb.substeps`` if it is
    given per input step, else ``x`` itself."""
    return x[pb.input_row(k)] if x.ndim == 2 else x


def _dense_parts(pb: NetworkProblem, k: int):
    """Dense ``K`` and forcing pieces of solver step k (no prescribed nodes in the benchmark)."""
    n = pb.n_nodes
    g = _step_row(pb, pb.conductance_W_per_K, k)
    cd = _step_row(pb, pb.capacity_flow_W_per_K, k)
    p = _step_row(pb, pb.power_W, k)
    c = _step_row(pb, pb.power_temp_coeff_per_K, k)
    r = _step_row(pb, pb.power_ref_C, k)
    K = np.zeros((n + 1, n + 1))
    la = np.where(pb.link_a < 0, n, pb.link_a)
    lb = np.where(pb.link_b < 0, n, pb.link_b)
    np.add.at(K, (la, la), g)
    np.add.at(K, (lb, lb), g)
    np.add.at(K, (la, lb), -g)
    np.add.at(K, (lb, la), -g)
    ff = np.where(pb.flow_from < 0, n, pb.flow_from)
    ft = np.where(pb.flow_to < 0, n, pb.flow_to)
    np.add.at(K, (ft, ft), cd)
    np.add.at(K, (ft, ff), -cd)
    q = p * c
    Kf = K[:n, :n] - np.diag(q)
    amb_col = -K[:n, n]  # forcing per kelvin of ambient
    src = p - q * r
    return Kf, amb_col, src


def id3_wltc_problem(steps: int = 1800) -> NetworkProblem:
    """The network problem of the VW ID.3 over the first ``steps`` s of the WLTC 3b (the
    last pass of :func:`thermal_core.simulation.simulate`: conductances, flows, losses and
    their temperature coefficients per step)."""
    return id3_wltc_couplings(steps, repeats=1)[0]


def id3_wltc_couplings(steps: int = 1800, repeats: int = 3) -> tuple[NetworkProblem, dict]:
    """The problem of :func:`id3_wltc_problem` and, per coupling (``step``, ``picard``), the
    best-of-``repeats`` simulation time and its compiled solver time [s] (model built once)."""
    from thermal_core.cycles import load_cycle
    from thermal_core.load_case import CycleLoad
    from thermal_core.model import GearboxModel
    from thermal_core.simulation import simulate

    cycle = load_cycle("wltc3b")
    if steps < 1800:
        cycle = cycle.segment(0.0, float(steps))
    model = GearboxModel("vw_id3")
    simulate(model, CycleLoad(cycle), start_temp_C=26.4, ambient_C=24.0)  # warm-up
    times, res = {}, None
    for coupling in ("step", "picard"):
        best = (np.inf, np.inf)
        for _ in range(repeats):
            r = simulate(model, CycleLoad(cycle), start_temp_C=26.4, ambient_C=24.0,
                         coupling=coupling)
            best = min(best, (r.timings_s["total_s"], r.timings_s["solve_s"]))
            res = r if coupling == "step" else res
        times[coupling] = {"simulate_s": best[0], "solver_s": best[1]}
    return res.problem, times


def _free_parts(pb: NetworkProblem, k: int, T: np.ndarray):
    """Step k reduced to its free nodes: ``K``, ambient column and sources of the free nodes
    (the prescribed ones, held at their value, as forcing), the free mask and ``T`` with the
    prescribed values set."""
    fx = _step_row(pb, pb.fixed_C, k)
    free = np.isnan(fx)
    T = np.where(free, T, fx)
    Kf, amb, src = _dense_parts(pb, k)
    src = src[free] - Kf[np.ix_(free, ~free)] @ T[~free]
    return Kf[np.ix_(free, free)], amb[free], src, free, T


def _trbdf2_reference(pb: NetworkProblem, solver) -> np.ndarray:
    """TR-BDF2 step by step with ``solver(M, C / (d h)) -> solve(rhs)`` for both stages."""
    gam = TRBDF2_GAMMA
    d = gam / 2
    a = 1.0 / (gam * (2 - gam))
    T = pb.initial_C.copy()
    ta = pb.ambient_at_points()
    C = pb.capacity_J_per_K
    out = []
    for k in range(pb.steps):
        h = pb.time_s[k + 1] - pb.time_s[k]
        Kf, amb, src, free, T = _free_parts(pb, k, T)
        if k == 0:
            out.append(T.copy())
        cd = C[free] / (d * h)
        solve = solver(Kf, cd)
        tg = ta[k] + gam * (ta[k + 1] - ta[k])
        Tf = T[free]
        Fn = -(Kf @ Tf) + src + amb * ta[k]
        Tg = solve(cd * Tf + Fn + src + amb * tg)
        T = T.copy()
        T[free] = solve(cd * (Tf + a * (Tg - Tf)) + src + amb * ta[k + 1])
        out.append(T.copy())
    return np.asarray(out)


def naive_dense_trbdf2(pb: NetworkProblem) -> np.ndarray:
    """TR-BDF2 with a dense matrix built by numpy and ``np.linalg.solve`` twice per step."""
    def dense(Kf, cd):
        M = np.diag(cd) + Kf
        return lambda rhs: np.linalg.solve(M, rhs)

    return _trbdf2_reference(pb, dense)


def splu_trbdf2(pb: NetworkProblem) -> np.ndarray:
    """TR-BDF2 with a scipy sparse matrix and ``splu`` once per step (both stages)."""
    def sparse(Kf, cd):
        return spla.splu((sp.diags(cd) + sp.csc_matrix(Kf)).tocsc()).solve

    return _trbdf2_reference(pb, sparse)


def radau_reference(pb: NetworkProblem, rtol: float = 1e-8, atol: float = 1e-10,
                    every: int = 1, steps: int | None = None) -> np.ndarray:
    """``solve_ivp(Radau)`` over each load step separately with that step's constant inputs.

    A load step spans ``every`` grid steps of ``pb`` (the solver's substeps, whose inputs are
    equal); the ambient is linear within it, as in the solver; prescribed nodes
    (``fixed_C``) hold their value and enter the free nodes' equations as forcing. Only the
    first ``steps`` grid steps are integrated (default all). Returns the temperatures at
    the load steps.
    """
    T = pb.initial_C.copy()
    ta = pb.ambient_at_points()
    C = pb.capacity_J_per_K
    out = []
    last = pb.steps if steps is None else min(steps, pb.steps)
    for k in range(0, last - every + 1, every):
        t0, t1 = pb.time_s[k], pb.time_s[k + every]
        Kf, amb, src, free, T = _free_parts(pb, k, T)
        if k == 0:
            out.append(T.copy())
        Cf = C[free]
        J = -Kf / Cf[:, None]
        slope = (ta[k + every] - ta[k]) / (t1 - t0)

        def rhs(t, y, Kf=Kf, amb=amb, src=src, slope=slope, t0=t0, k=k, Cf=Cf):
            return (-Kf @ y + src + amb * (ta[k] + slope * (t - t0))) / Cf

        sol = solve_ivp(rhs, (t0, t1), T[free], method="Radau", rtol=rtol, atol=atol,
                        jac=lambda t, y, J=J: J, t_eval=[t1])
        T = T.copy()
        T[free] = sol.y[:, -1]
        out.append(T.copy())
    return np.asarray(out)


def refine(pb: NetworkProblem, r: int) -> NetworkProblem:
    """``pb`` with every grid step split into ``r`` (the same input rows, ``r`` times the
    substeps per row; constant ambient)."""
    from thermal_core.coupling import fine_grid

    return make_problem(pb.names, pb.capacity_J_per_K, fine_grid(pb.time_s, r),
                        initial_C=pb.initial_C, link_a=pb.link_a, link_b=pb.link_b,
                        conductance_W_per_K=pb.conductance_W_per_K,
                        flow_from=pb.flow_from, flow_to=pb.flow_to,
                        capacity_flow_W_per_K=pb.capacity_flow_W_per_K,
                        power_W=pb.power_W, power_temp_coeff_per_K=pb.power_temp_coeff_per_K,
                        power_ref_C=pb.power_ref_C, fixed_C=pb.fixed_C,
                        ambient_C=float(pb.ambient_at_points()[0]),
                        substeps=pb.substeps * r)


#: Tolerances tried for Radau, loosest first; the first within the accuracy is timed.
RADAU_RTOLS = (1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7)


def radau_at_accuracy(pb: NetworkProblem, T_ref: np.ndarray, every: int, steps: int,
                      accuracy_K: float = 0.05) -> dict:
    """The loosest Radau tolerance whose load-step temperatures lie within ``accuracy_K`` of
    ``T_ref`` (load steps, a converged reference) over the first ``steps`` grid steps, and
    its time [s]."""
    for rtol in RADAU_RTOLS:
        t0 = time.perf_counter()
        T = radau_reference(pb, rtol=rtol, atol=rtol * 1e-2, every=every, steps=steps)
        t = time.perf_counter() - t0
        err = float(np.abs(T - T_ref[: T.shape[0]]).max())
        if err <= accuracy_K:
            return {"rtol": rtol, "seconds": t, "max_dT_K": err}
    return {"rtol": RADAU_RTOLS[-1], "seconds": t, "max_dT_K": err}


_COLD = """
import time
t0 = time.perf_counter()
from thermal_core.solver import make_problem, solve_transient, time_grid
t1 = time.perf_counter()
solve_transient(make_problem(["a"], 1.0, time_grid(2.0)))
print(t1 - t0, time.perf_counter() - t1)
"""


def cold_compile_time() -> tuple[float, float]:
    """Import time and first-call time with an empty numba cache (fresh process) [s]."""
    import os
    import subprocess
    import tempfile

    with tempfile.TemporaryDirectory() as cache:
        env = dict(os.environ, NUMBA_CACHE_DIR=cache,
                   PYTHONPATH=str(Path(__file__).resolve().parents[1]))
        out = subprocess.run([sys.executable, "-c", _COLD], env=env, capture_output=True,
                             text=True, check=True, timeout=600).stdout.split()
    return float(out[0]), float(out[1])


def _best(fn, repeats: int) -> tuple[float, object]:
    best = np.inf
    res = None
    for _ in range(repeats):
        t0 = time.perf_counter()
        res = fn()
        best = min(best, time.perf_counter() - t0)
    return best, res


def main(argv: list[str] | None = None) -> int:
    """Run the benchmark, print times, ratios and temperature differences side by side.

    With ``--out DIR`` the figures are also written to ``DIR/bench_solver.json``.
    """
    args = _arguments(argv)
    nodes, steps = args.nodes, args.steps
    ivp_steps = steps
    if args.quick:
        nodes, steps, ivp_steps = min(nodes, 80), min(steps, 300), min(steps, 60)
    fig: dict = {}
    t0 = time.perf_counter()
    every = 1
    if args.network == "id3":
        pb, fig["couplings"] = id3_wltc_couplings(steps, 1 if args.quick else 3)
        every = pb.steps // steps  # solver substeps per 1 s load step (3)
    else:
        pb = gearbox_like_network(nodes, steps)
    t_build = time.perf_counter() - t0
    t_tr, res = _compiled_timings(pb, args, steps, t_build, fig)
    _reference_timings(pb, res, t_tr, fig)
    _radau_check(pb, res, t_tr, every, ivp_steps, fig)
    _side_by_side(fig, args.network, steps)
    if args.out:
        out = Path(args.out)
        out.mkdir(parents=True, exist_ok=True)
        (out / "bench_solver.json").write_text(json.dumps(fig, indent=2) + "\n")
        print(f"wrote {out / 'bench_solver.json'}")
    return 0


def _side_by_side(fig: dict, network: str, steps: int) -> None:
    """One table: every way of solving the same cycle, as time and ratio to the compiled
    solve of one pass."""
    base = fig["trbdf2_s"]
    rows = [("compiled trbdf2, one pass (default)", base)]
    for name, key in (("coupling step: simulate, solver part", "step"),
                      ("coupling picard (reference): simulate, solver part", "picard")):
        c = fig.get("couplings", {}).get(key)
        if c:
            rows.append((name, c["solver_s"]))
    rows += [("scipy splu per step", fig["splu_s"]), ("naive dense np.linalg.solve",
                                                      fig["dense_s"]),
             (f"solve_ivp Radau rtol {fig['radau_rtol']:g} (within {fig['radau_accuracy_K']}"
              f" K)", fig["radau_s_scaled"])]
    print(f"\nside by side, {network} network, {steps} load steps "
          f"(ratio = time / compiled one-pass solve):")
    for name, t in rows:
        print(f"  {name:<58s} {t * 1e3:10.1f} ms  {t / base:8.1f}x")
    c = fig.get("couplings")
    if c:
        print(f"  whole simulate: step {c['step']['simulate_s'] * 1e3:.0f} ms, picard "
              f"{c['picard']['simulate_s'] * 1e3:.0f} ms "
              f"({c['picard']['simulate_s'] / c['step']['simulate_s']:.2f}x)")


def _arguments(argv: list[str] | None) -> argparse.Namespace:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--nodes", type=int, default=150, help="approximate node count")
    ap.add_argument("--steps", type=int, default=1800, help="number of 1 s steps")
    ap.add_argument("--repeats", type=int, default=5, help="repeats of the compiled solve")
    ap.add_argument("--quick", action="store_true", help="small case for the test suite")
    ap.add_argument("--cold", action="store_true",
                    help="also measure the numba compile time with an empty cache "
                         "(default on without --quick)")
    ap.add_argument("--out", metavar="DIR", default=None, help="write bench_solver.json here")
    ap.add_argument("--network", choices=("id3", "synthetic"), default="id3",
                    help="id3: the VW ID.3 network over the WLTC from 26.4 C at 24 C "
                         "(default); synthetic: a gearbox-like stand-in of --nodes nodes")
    return ap.parse_args(argv)


def _compiled_timings(pb: NetworkProblem, args, steps: int, t_build: float, fig: dict):
    """Prepare, first call, best-of times of the compiled schemes and of forced orderings;
    returns (trbdf2 time [s], trbdf2 result)."""
    t0 = time.perf_counter()
    net = prepare(pb)
    fig["prepare_s"] = time.perf_counter() - t0
    fig.update(nodes=pb.n_nodes, links=int(pb.link_a.size), flows=int(pb.flow_from.size),
               steps=steps, ordering=net.ordering, ordering_costs=net.costs)
    print(f"network: {pb.n_nodes} nodes, {pb.link_a.size} links, {pb.flow_from.size} flows, "
          f"{steps} steps (built in {t_build * 1e3:.1f} ms)")
    print(f"prepare: {fig['prepare_s'] * 1e3:.1f} ms, ordering {net.ordering} (ops per "
          "factorisation " + ", ".join(f"{k} {v}" for k, v in net.costs.items())
          + f"), factor entries {net.nnz_factor}")

    t0 = time.perf_counter()
    solve_transient(pb, compiled=net)
    fig["first_call_s"] = time.perf_counter() - t0
    t_tr, res = _best(lambda: solve_transient(pb, compiled=net), args.repeats)
    t_eu, _ = _best(lambda: solve_transient(pb, "euler", compiled=net), args.repeats)
    t_pa, _ = _best(lambda: solve_transient(pb, "paper", compiled=net), args.repeats)
    fig.update(trbdf2_s=t_tr, euler_s=t_eu, paper_s=t_pa,
               trbdf2_relative_residual=res.relative_residual)
    print(f"first call in this process (numba cache load or compile + solve): "
          f"{fig['first_call_s']:.3f} s")
    if args.cold or not args.quick:
        fig["cold_import_s"], fig["cold_compile_s"] = cold_compile_time()
        print(f"cold start, empty numba cache: import {fig['cold_import_s']:.2f} s, compile + "
              f"first solve {fig['cold_compile_s']:.2f} s (paid once; cache=True keeps it)")
    scale = 1800.0 / steps
    print(f"trbdf2 compiled: {t_tr * 1e3:.2f} ms  ({t_tr * scale * 1e3:.2f} ms per 1800 steps)"
          f", relative energy residual {res.relative_residual:.1e}")
    print(f"euler  compiled: {t_eu * 1e3:.2f} ms, paper compiled: {t_pa * 1e3:.2f} ms")
    for order in ("rcm", "mindegree"):
        other = CompiledNetwork(pb, order)
        t_o, _ = _best(lambda other=other: solve_transient(pb, compiled=other), args.repeats)
        fig[f"trbdf2_{order}_s"] = t_o
        print(f"  trbdf2 with {order} ordering forced: {t_o * 1e3:.2f} ms "
              f"(half bandwidth {other.bandwidth}, {other.factor_ops} updates per factorisation)")
    return t_tr, res


def _reference_timings(pb: NetworkProblem, res, t_tr: float, fig: dict) -> None:
    """Naive dense and splu-per-step TR-BDF2: times, speed-ups, differences to compiled."""
    t_dense, T_dense = _best(lambda: naive_dense_trbdf2(pb), 1)
    t_splu, T_splu = _best(lambda: splu_trbdf2(pb), 1)
    T = res.temperatures_C
    fig.update(dense_s=t_dense, splu_s=t_splu, dense_speedup=t_dense / t_tr,
               splu_speedup=t_splu / t_tr,
               dense_max_dT_K=float(np.max(np.abs(T_dense - T))),
               splu_max_dT_K=float(np.max(np.abs(T_splu - T))))
    print(f"naive dense numpy TR-BDF2: {t_dense:.3f} s  speed-up {t_dense / t_tr:.0f}x, "
          f"max |dT| vs compiled {fig['dense_max_dT_K']:.2e} K")
    print(f"splu per step TR-BDF2:     {t_splu:.3f} s  speed-up {t_splu / t_tr:.0f}x, "
          f"max |dT| vs compiled {fig['splu_max_dT_K']:.2e} K")


def _radau_check(pb: NetworkProblem, res, t_tr: float, every: int, ivp_steps: int,
                 fig: dict, accuracy_K: float = 0.05) -> None:
    """Radau at equal accuracy: the reference is the compiled TR-BDF2 on a 10 times finer
    grid (second order: about 100 times smaller error); the compiled default's error and
    the loosest Radau tolerance within ``accuracy_K`` of the reference over the first
    ``ivp_steps`` load steps, its time scaled to the whole cycle."""
    fine = solve_transient(refine(pb, 10), output_every=10 * every).temperatures_C
    own = float(np.abs(res.temperatures_C[::every] - fine).max())
    n = ivp_steps * every
    rad = radau_at_accuracy(pb, fine, every, n, accuracy_K)
    scale = pb.steps / n
    fig.update(default_vs_fine_max_dT_K=own, radau_rtol=rad["rtol"], radau_accuracy_K=accuracy_K,
               radau_max_dT_K=rad["max_dT_K"], radau_s=rad["seconds"], radau_load_steps=ivp_steps,
               radau_s_scaled=rad["seconds"] * scale,
               radau_speedup=rad["seconds"] * scale / t_tr)
    note = "" if scale == 1 else f" (first {ivp_steps} load steps, time scaled x{scale:.0f})"
    print(f"accuracy reference: compiled trbdf2 on a 10x finer grid; the default is within "
          f"{own:.3f} K of it at the load steps")
    print(f"solve_ivp Radau rtol={rad['rtol']:g}: within {rad['max_dT_K']:.3f} K, "
          f"{rad['seconds']:.3f} s{note}, {rad['seconds'] * scale / t_tr:.0f}x the compiled "
          "solve")


if __name__ == "__main__":
    sys.exit(main())
