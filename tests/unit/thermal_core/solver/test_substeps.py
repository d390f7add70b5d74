"""Per-step inputs given per input step (``substeps``) and the reuse of the LU factor.

A problem whose rows span ``substeps`` solver steps must solve bitwise like the same problem
with every row repeated for its substeps, and a step that reuses a kept factor bitwise like
one that factorises again (``reuse=False``, the internal reference of the time loop).
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from thermal_core.coupling import fine_grid
from thermal_core.errors import InputError
from thermal_core.solver import (
    METHODS,
    make_problem,
    node_heat_flows,
    prepare,
    solve_transient,
    steady_system,
    time_grid,
)
from thermal_core.solver.kernels import _FACTOR_SLOTS
from thermal_core.solver.transient import _feedback_nodes, _run

_PER_STEP = ("conductance_W_per_K", "capacity_flow_W_per_K", "power_W",
             "power_temp_coeff_per_K", "power_ref_C", "fixed_C")
_RESULT_ARRAYS = ("time_s", "temperatures_C", "heat_to_ambient_W", "power_W", "peak_C",
                  "peak_time_s")
_RESULT_FLOATS = ("loss_energy_J", "stored_energy_J", "to_ambient_energy_J",
                  "to_fixed_energy_J", "energy_residual_J")


def _network(rows=60, seed=5):
    """Everything per input step: conductances, flows (mass balanced), powers with
    temperature coefficients and references, a prescribed node with a varying value and a
    node that is prescribed in some steps only; ambient varying in time."""
    rng = np.random.default_rng(seed)
    names = ["gear", "shaft", "oil", "housing", "cooler"]
    n = len(names)
    la = ["gear", "gear", "shaft", "oil", "housing", "cooler", "shaft"]
    lb = ["shaft", "oil", "housing", "housing", "ambient", "housing", "ambient"]
    power = np.zeros((rows, n))
    power[:, 0] = rng.uniform(50, 300, rows)
    power[:, 1] = rng.uniform(5, 40, rows)
    coeff = np.zeros((rows, n))
    coeff[:, 0] = rng.uniform(-0.004, 0.004, rows)
    fixed = np.full((rows, n), np.nan)
    fixed[:, 4] = 30.0 + 5.0 * np.sin(np.arange(rows) / 7.0)
    fixed[rows // 3: rows // 2, 2] = 55.0  # the oil held for a while: the mask changes
    ff, ft = ["gear", "oil", "shaft"], ["oil", "shaft", "gear"]
    capf = np.repeat(rng.uniform(0.5, 3.0, (rows, 1)), len(ff), axis=1)
    return make_problem(
        names, [800, 1500, 2000, 5000, 1.0], time_grid(float(rows)),
        initial_C=rng.uniform(20, 60, n), link_a=la, link_b=lb,
        conductance_W_per_K=rng.uniform(0.5, 5.0, (rows, len(la))), flow_from=ff,
        flow_to=ft, capacity_flow_W_per_K=capf, power_W=power, power_temp_coeff_per_K=coeff,
        power_ref_C=rng.uniform(40, 90, (rows, n)), fixed_C=fixed,
        ambient_C=20.0 + 3.0 * np.sin(np.arange(rows + 1) / 9.0))


def _split(pb, sub, repeat):
    """``pb`` with every step split into ``sub`` solver steps (:func:`fine_grid`): the rows
    per input step with ``substeps=sub``, or (``repeat``) every row repeated ``sub`` times."""
    fine = fine_grid(pb.time_s, sub)
    amb = np.interp(fine, pb.time_s, pb.ambient_at_points())
    if not repeat:
        return dataclasses.replace(pb, time_s=fine, ambient_C=amb, substeps=sub)
    rep = {k: np.repeat(getattr(pb, k), sub, axis=0) if getattr(pb, k).ndim == 2
           else getattr(pb, k) for k in _PER_STEP}
    return dataclasses.replace(pb, time_s=fine, ambient_C=amb, **rep)


def _assert_bitwise(a, b):
    for f in _RESULT_ARRAYS:
        np.testing.assert_array_equal(getattr(a, f), getattr(b, f), err_msg=f, strict=True)
    for f in _RESULT_FLOATS:
        assert getattr(a, f) == getattr(b, f), f


def _assert_round_off(a, b, rtol=1e-13):
    """Equal to round-off: every array within ``rtol`` of its largest magnitude."""
    for f in _RESULT_ARRAYS:
        x, y = getattr(a, f), getattr(b, f)
        assert x.shape == y.shape, f
        assert np.max(np.abs(x - y)) <= rtol * max(np.max(np.abs(x)), 1.0), f
    for f in _RESULT_FLOATS:
        scale = max(abs(a.loss_energy_J), 1.0)
        assert abs(getattr(a, f) - getattr(b, f)) <= rtol * scale, f


def _h(pb, k):
    """The step size of solver step ``k`` as the time loop takes it: the grid difference,
    or with substeps the input step's length over ``substeps``."""
    s = pb.substeps
    if s == 1:
        return pb.time_s[k + 1] - pb.time_s[k]
    r = k // s
    return (pb.time_s[(r + 1) * s] - pb.time_s[r * s]) / s


def _expected_factorisations(pb, slots=_FACTOR_SLOTS):
    """The factorisations of the time loop's rule, worked out in Python: the factors of the
    last ``slots`` distinct (matrix row, h) pairs are kept, the least recently used one is
    replaced; the row is 0 throughout when no matrix input varies per step."""
    varying = any(np.ndim(getattr(pb, k)) == 2 and getattr(pb, k).shape[0] > 1
                  for k in _PER_STEP if k != "power_ref_C")
    keys, used, count = [], [], 0
    for k in range(pb.steps):
        key = (pb.input_row(k) if varying else 0, _h(pb, k))
        if key in keys:
            used[keys.index(key)] = k
            continue
        count += 1
        if len(keys) < slots:
            keys.append(key)
            used.append(k)
        else:
            i = int(np.argmin(used))
            keys[i], used[i] = key, k
    return count


@pytest.mark.parametrize("method", sorted(METHODS))
@pytest.mark.parametrize("sub", [2, 3, 4])
def test_rows_per_input_step_solve_like_repeated_rows(method, sub):
    """Bitwise where the substeps of a 1 s step lie exactly on the grid (1/2, 1/4 s); with
    3 substeps the repeated form steps by the grid differences (which differ in their last
    bits), the substep form by 1/3 s each: equal to round-off."""
    pb = _network()
    rows = _split(pb, sub, repeat=False)
    rep = _split(pb, sub, repeat=True)
    assert (rows.substeps, rows.input_steps, rows.steps) == (sub, 60, 60 * sub)
    assert (rep.substeps, rep.input_steps) == (1, 60 * sub)
    net = prepare(rows)
    a = net.solve_transient(rows, method, output_every=sub)
    b = net.solve_transient(rep, method, output_every=sub)
    if sub == 3:
        _assert_round_off(a, b)
    else:
        _assert_bitwise(a, b)
    # the repeated form has a new row in every step: one factorisation per step
    assert b.factorisations == rep.steps
    assert a.factorisations == _expected_factorisations(rows) < rows.steps


def test_three_substeps_of_a_second_share_one_factor():
    """On ``t_k + j/3`` the grid differences of a 1 s step differ in their last bits
    ((a, b, a) from t_k >= 2 s): stepped by them, two in three substeps would factorise.
    The time loop steps every substep by the input step's length / 3 instead: one
    factorisation per input step."""
    rows = _split(_network(), 3, repeat=False)
    h = np.diff(rows.time_s).reshape(-1, 3)
    assert np.all(h[2:, 0] == h[2:, 2]) and not np.any(h[2:, 0] == h[2:, 1])
    assert len({_h(rows, k) for k in range(3, 6)}) == 1
    res = solve_transient(rows)
    assert res.factorisations == rows.input_steps
    assert _expected_factorisations(rows, slots=1) == rows.input_steps


@pytest.mark.parametrize("method", sorted(METHODS))
@pytest.mark.parametrize("case", ["substeps3", "substeps4", "constant", "ref_only",
                                  "fixed_only", "nudged_grid"])
def test_factor_reuse_is_bitwise_the_refactorised_solution(method, case):
    pb = _network(rows=40)
    if case.startswith("substeps"):
        pb = _split(pb, int(case[-1]), repeat=False)
    else:
        # matrix inputs constant: one factor for the whole run (for every distinct h)
        row = {k: getattr(pb, k)[0] for k in _PER_STEP}
        if case == "ref_only":  # the reference temperature is no matrix input
            row["power_ref_C"] = pb.power_ref_C
        if case == "fixed_only":  # the prescribed mask is one: a factor per row
            row["fixed_C"] = pb.fixed_C
        t = pb.time_s.copy()
        if case == "nudged_grid":  # a point off by one ulp: three distinct step sizes
            t[17] = np.nextafter(t[17], np.inf)
        pb = dataclasses.replace(pb, time_s=t, **row)
    net = prepare(pb)
    a = _run(net, pb, method, 1, reuse=True)
    b = _run(net, pb, method, 1, reuse=False)
    _assert_bitwise(a, b)
    assert b.factorisations == pb.steps
    assert a.factorisations == _expected_factorisations(pb)
    if case in ("constant", "ref_only"):
        assert a.factorisations == 1
    if case == "nudged_grid":
        assert a.factorisations == 4  # h0; h1, h2 around the point; h0 again (evicted)


def test_bad_pivot_in_a_later_input_step_names_the_solver_step():
    """The factor of a runaway row is built when the row starts (never reused): the error
    names the first solver step of that row."""
    coeff = np.array([[0.0], [0.0], [0.5], [0.5]])
    pb = make_problem(["w"], 10.0, time_grid(12.0), link_a=[0], link_b=[-1],
                      conductance_W_per_K=1.0, power_W=100.0, power_temp_coeff_per_K=coeff,
                      power_ref_C=20.0, substeps=3)
    for method in METHODS:
        with pytest.raises(InputError, match=r"step 6 \(t = 6\.0 s\), node 'w'.*runaway"):
            solve_transient(pb, method)


def test_runaway_feedback_is_found_in_the_rows():
    """The runaway wording of an out-of-range temperature looks at every input row."""
    pb = _network(rows=10)
    coeff = pb.power_temp_coeff_per_K.copy()
    coeff[6, 0] = 0.5  # P c of the gear in input step 6 far above its conductances
    pb = dataclasses.replace(pb, power_temp_coeff_per_K=coeff)
    rows, rep = _split(pb, 3, repeat=False), _split(pb, 3, repeat=True)
    found = _feedback_nodes(rows)
    assert list(found) == [0] and found == _feedback_nodes(rep)
    assert f"P c = {pb.power_W[6, 0] * 0.5:.4g} W/K" in found[0]


def test_steady_inputs_of_a_solver_step_come_from_its_row():
    pb = _network(rows=10)
    rows, rep = _split(pb, 3, repeat=False), _split(pb, 3, repeat=True)
    T = np.linspace(30.0, 70.0, pb.n_nodes)
    for k in (0, 1, 2, 3, 17, 29):
        A1, b1, free1, t1 = steady_system(rows, k)
        A2, b2, free2, t2 = steady_system(rep, k)
        np.testing.assert_array_equal(A1.toarray(), A2.toarray())
        np.testing.assert_array_equal(b1, b2)
        np.testing.assert_array_equal(free1, free2)
        np.testing.assert_array_equal(t1, t2)
        f1, f2 = node_heat_flows(rows, T, k), node_heat_flows(rep, T, k)
        assert f1.keys() == f2.keys()
        for key in f1:
            np.testing.assert_array_equal(f1[key], f2[key], err_msg=key)
    with pytest.raises(InputError, match=r"step = 30: must be an integer in \[0, 29\]"):
        steady_system(rows, 30)


def _base(**kw):
    args = dict(names=["a", "b"], capacity_J_per_K=[1.0, 1.0], time_s=time_grid(12.0),
                link_a=["a"], link_b=["b"], conductance_W_per_K=1.0, substeps=3)
    args.update(kw)
    return args


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"conductance_W_per_K": np.ones((12, 1))},
         r"^conductance_W_per_K.shape = \(12, 1\): must be \(1,\) or \(4, 1\) \(links; "
         r"4 input steps = 12 time steps / substeps 3\)$"),
        ({"power_W": np.ones((3, 2))},
         r"^power_W.shape = \(3, 2\): must be \(2,\) or \(4, 2\) \(nodes; 4 input steps"),
        ({"fixed_C": np.full((12, 2), np.nan)}, r"^fixed_C.shape = \(12, 2\): must be"),
        ({"flow_from": ["a"], "flow_to": ["b"], "capacity_flow_W_per_K": np.ones((6, 1))},
         r"^capacity_flow_W_per_K.shape = \(6, 1\): must be \(1,\) or \(4, 1\) \(flows; "),
        ({"substeps": 5}, r"^substeps = 5: must divide the number of time steps \(12\)$"),
        ({"substeps": 0}, r"^substeps = 0: must be an integer >= 1$"),
        ({"substeps": 1.5}, r"^substeps = 1.5: must be an integer >= 1$"),
        ({"substeps": True}, r"^substeps = True: must be an integer >= 1$"),
        ({"substeps": "3"}, r"^substeps = '3': must be an integer >= 1$"),
    ],
)
def test_row_count_and_substeps_errors_are_one_line(kwargs, match):
    with pytest.raises(InputError, match=match) as err:
        make_problem(**_base(**kwargs))
    assert "\n" not in str(err.value)


def test_one_row_per_solver_step_and_constant_rows_still_accepted():
    one = make_problem(**_base(substeps=1, conductance_W_per_K=np.ones((12, 1))))
    assert (one.substeps, one.input_steps) == (1, 12)
    assert solve_transient(one).factorisations == 12  # a row per step: rows not compared
    rows = make_problem(**_base(conductance_W_per_K=np.ones((4, 1)), power_W=[1.0, 2.0]))
    assert (rows.substeps, rows.input_steps, rows.input_row(11)) == (3, 4, 3)
    assert solve_transient(rows).factorisations == 4  # h = 1 exactly: one per row
    const = make_problem(**_base(power_W=[1.0, 2.0]))
    assert solve_transient(const).factorisations == 1
    _assert_bitwise(solve_transient(rows), solve_transient(const))


@pytest.mark.parametrize(
    ("key", "value", "match"),
    [
        ("conductance_W_per_K", np.nan, r"conductance_W_per_K\[step 2, link 0\] = nan: "
                                        r"must be finite$"),
        ("conductance_W_per_K", -np.inf, r"conductance_W_per_K\[step 2, link 0\] = -inf: "
                                         r"must be finite$"),
        ("conductance_W_per_K", -0.5, r"conductance_W_per_K\[step 2, link 0\] = -0.5: "
                                      r"must be >= 0$"),
        ("power_W", np.inf, r"power_W\[step 2, node 1\] = inf: must be finite$"),
        ("fixed_C", -300.0, r"fixed_C\[step 2, node 1\] = -300.0: must lie above absolute"),
        ("fixed_C", np.inf, r"fixed_C\[step 2, node 1\] = inf: must be finite or NaN$"),
        ("power_ref_C", np.nan, r"power_ref_C\[step 2, node 1\] = nan: must be finite$"),
    ],
)
def test_bad_entries_of_large_inputs_are_named(key, value, match):
    """The quick check of the minimum and maximum lets no bad entry through and the message
    names the first one, as the entry-wise check does."""
    good = {"conductance_W_per_K": np.ones((4, 1)), "power_W": np.ones((4, 2)),
            "fixed_C": np.full((4, 2), np.nan), "power_ref_C": np.zeros((4, 2))}
    arr = good[key].copy()
    arr[2, -1] = value
    arr[3, -1] = value  # the first bad entry is named
    good[key] = arr
    with pytest.raises(InputError, match=match):
        make_problem(**_base(**good))


def test_large_inputs_at_their_bounds_are_accepted():
    """Zero conductances and flows, all-NaN or partly NaN prescribed temperatures, negative
    powers (a heat sink) pass the quick check."""
    rows = 500
    fixed = np.full((rows, 2), np.nan)
    fixed[::7, 1] = -273.0
    pb = make_problem(**_base(time_s=time_grid(3.0 * rows), conductance_W_per_K=np.zeros(
        (rows, 1)), power_W=np.full((rows, 2), -1.0), fixed_C=fixed, flow_from=["a"],
        flow_to=["b"], capacity_flow_W_per_K=np.zeros((rows, 1))))
    assert pb.input_steps == rows
    assert make_problem(**_base(fixed_C=np.full((4, 2), np.nan))).input_steps == 4
