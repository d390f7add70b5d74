"""The first population of a screened study: rounds drawn ahead and screened in batches
give the population, and the generator state, of screening round by round."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from optimizer.pymoo_adapter import setup_algorithm
from optimizer.screening import MAX_ROUNDS, ScreenedSampling, screen_violation
from optimizer.toy_problems import screened_toy_spec


def _limit_screen(limit):
    def screen(design):
        """Feasible (g <= 0) when width_mm * teeth >= limit (at most 1600 in the space)."""
        return {"size_limit": 1.0 - float(design["width_mm"]) * int(design["teeth"]) / limit}
    return screen


def _first_population(spec, seed, pop_size, ahead, monkeypatch):
    """Designs of the first population, the generator's next draw and the mapper's batch
    sizes (the screen runs in this process through a recording mapper)."""
    monkeypatch.setattr(ScreenedSampling, "draw_ahead", ahead)
    algorithm = setup_algorithm(spec, pop_size, seed)
    batches = []

    def mapper(designs):
        batches.append(len(designs))
        return [screen_violation(spec.screen, d) for d in designs]

    algorithm.screener.mapper = mapper
    X = algorithm.ask().get("X")
    rows = [tuple(sorted(x.items())) for x in X]
    return rows, algorithm.random_state.random(3), batches


@pytest.mark.parametrize("limit", [100.0, 600.0, 1200.0, 1500.0])  # most pass ... few pass
@pytest.mark.parametrize("seed", [1, 7])
def test_rounds_drawn_ahead_give_the_round_by_round_population(limit, seed, monkeypatch):
    spec = dataclasses.replace(screened_toy_spec(), screen=_limit_screen(limit),
                               base_design=None)
    ref, ref_next, ref_batches = _first_population(spec, seed, 12, False, monkeypatch)
    got, got_next, batches = _first_population(spec, seed, 12, True, monkeypatch)
    assert got == ref
    assert np.array_equal(got_next, ref_next)      # the generator as after the same rounds
    assert len(batches) <= len(ref_batches)
    if len(ref_batches) >= 8:  # many rounds: screened in a few batches
        assert len(batches) <= len(ref_batches) // 2


def test_a_space_where_nothing_passes_takes_every_round_in_a_few_batches(monkeypatch):
    spec = dataclasses.replace(screened_toy_spec(), screen=_limit_screen(2000.0),
                               base_design=None)
    ref, ref_next, ref_batches = _first_population(spec, 3, 10, False, monkeypatch)
    got, got_next, batches = _first_population(spec, 3, 10, True, monkeypatch)
    assert got == ref and np.array_equal(got_next, ref_next)
    assert len(ref_batches) == MAX_ROUNDS           # round by round: one batch a round
    assert len(batches) <= 7                       # 1, 2, 4, 8, 16, 9 rounds
    assert sum(batches) == sum(ref_batches)        # nothing screened in vain
