"""A staged screen (a cheap first stage, then the rest) breeds the candidates of the whole
screen: the same accepted and rejected designs, the same filled shortfall and order."""

from __future__ import annotations

import dataclasses
import functools

import numpy as np
import pytest

from optimizer.pymoo_adapter import setup_algorithm
from optimizer.runner import run_optimization
from optimizer.screening import (
    Screener,
    StagedScreen,
    _fill,
    bounded_violation,
    screen_violation,
)
from optimizer.toy_problems import screened_toy_spec


def two_limits(design: dict, area: float = 300.0) -> dict:
    """A toy screen of two constraints: the size limit and a phase window."""
    return {"size_limit": 1.0 - float(design["width_mm"]) * int(design["teeth"]) / area,
            "phase_window": abs(float(design["phase_deg"]) - 180.0) / 120.0 - 1.0}


def phase_only(design: dict) -> dict:
    """The first stage of :func:`two_limits`: its phase window alone."""
    return {"phase_window": two_limits(design)["phase_window"]}


def _spec(staged: bool, area: float = 300.0):
    full = functools.partial(two_limits, area=area)
    screen = StagedScreen(full, phase_only) if staged else full
    return dataclasses.replace(screened_toy_spec(), screen=screen)


def test_bounded_violation_is_the_first_stage_only_where_it_rejects():
    screen = StagedScreen(two_limits, phase_only)
    out = {"teeth": 20, "oil": "A", "width_mm": 5.0, "phase_deg": 10.0}   # both violated
    v, exact = bounded_violation(screen, out)
    assert not exact and v == pytest.approx(phase_only(out)["phase_window"])
    assert 0 < v < screen_violation(screen, out)
    inside = dict(out, phase_deg=170.0)                                   # first stage passes
    assert bounded_violation(screen, inside) == (screen_violation(screen, inside), True)

    def broken(design):
        raise ValueError("no first stage")

    assert bounded_violation(StagedScreen(two_limits, broken), out) == (
        screen_violation(two_limits, out), True)                          # the whole decides
    assert bounded_violation(two_limits, out) == (screen_violation(two_limits, out), True)


def test_fill_with_bounds_takes_what_the_exact_values_take():
    """Random bounds below exact values, with ties at the boundary: the fill is that of
    the exact values, and only candidates that could be taken are screened whole."""
    rng = np.random.default_rng(4)
    for trial in range(200):
        m = int(rng.integers(1, 30))
        exact_v = np.round(rng.uniform(0.1, 3.0, m), 1)           # ties are likely
        is_bound = rng.random(m) < 0.6
        bound = np.where(is_bound, np.round(exact_v * rng.uniform(0.3, 1.0, m), 1), exact_v)
        bound = np.where(is_bound, np.maximum(bound, 0.05), bound)
        rejected = [(float(b), f"c{k}") for k, b in enumerate(bound)]
        asked = []

        def exact(ks, flags_only=False, is_bound=is_bound, exact_v=exact_v, asked=asked):
            ks = list(ks)
            if flags_only:
                return [not is_bound[k] for k in ks]
            asked.extend(ks)
            return [float(exact_v[k]) for k in ks]

        n = int(rng.integers(1, m + 2))
        accepted = ["a"] * int(rng.integers(0, 2))
        ref = _fill(list(accepted), [(float(v), f"c{k}") for k, v in enumerate(exact_v)], n)
        assert _fill(list(accepted), rejected, n, exact) == ref, trial
        assert all(is_bound[k] for k in asked)                   # only bounds screened again


@pytest.mark.parametrize("area", [300.0, 1500.0])  # fills now and then; fills every time
def test_a_staged_screen_breeds_the_designs_of_the_whole_screen(tmp_path, area):
    runs = {}
    for staged in (False, True):
        res = run_optimization(_spec(staged, area), pop_size=8, n_gen=4, seed=3,
                               out_dir=tmp_path / f"r{staged}", progress=False)
        runs[staged] = res.evaluations.sort_values("design_hash")[
            ["design_hash", "generation", "status", "mass_kg", "loss_W"]].reset_index(drop=True)
    assert runs[True].equals(runs[False])      # NaN objectives of failed designs alike


def test_the_screener_keeps_bounds_apart_and_makes_them_exact(monkeypatch):
    from optimizer.pymoo_adapter import designs_of

    spec = _spec(True)
    scr = Screener(designs_of, None)
    scr.attach(spec)
    X = [{"teeth": 20, "oil": 0, "width_mm": 5.0, "phase_deg": 10.0},     # first stage rejects
         {"teeth": 20, "oil": 0, "width_mm": 30.0, "phase_deg": 170.0}]   # passes it
    v = scr.violations(X)
    assert list(scr.is_exact(X)) == [False, True]
    whole = [screen_violation(spec.screen, d) for d in designs_of(spec, X)]
    assert 0 < v[0] < whole[0] and v[1] == whole[1]
    assert list(scr.exact(X)) == whole and scr.is_exact(X).all()


def test_the_gearbox_first_stage_gives_the_screen_s_numbers():
    from optimizer.gearbox.problem import gearbox_problem
    from optimizer.pymoo_adapter import designs_of

    spec = gearbox_problem()
    algorithm = setup_algorithm(spec, 8, 5)
    sampling = algorithm.initialization.sampling.inner
    X = sampling._do(algorithm.problem, 60, random_state=np.random.default_rng(5))
    rejected_first = 0
    for d in designs_of(spec, list(X)):
        try:
            whole = spec.screen(dict(d))
        except Exception:  # noqa: BLE001 - a design the screen cannot build
            continue
        first = spec.screen.first(dict(d))
        assert set(first) < set(whole)
        assert all(first[k] == whole[k] for k in first)         # the same numbers
        rejected_first += any(v > 0 for v in first.values())
    assert rejected_first > 10                                  # the stage saves work
