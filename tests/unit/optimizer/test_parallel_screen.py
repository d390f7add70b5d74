"""The screen of a screened study runs on the backend's workers, in the designs' order."""

from __future__ import annotations

import dataclasses
import os
import time
from pathlib import Path

import numpy as np

from optimizer.backends import _chunks, make_backend
from optimizer.pymoo_adapter import designs_of
from optimizer.screening import Screener, screen_violation
from optimizer.toy_problems import screened_toy_screen, screened_toy_spec


def pid_screen(design: dict) -> dict:
    """A screen whose only violation is the process id that ran it. It first marks its
    process in ``design["meet"]`` and waits (up to 30 s) until two processes have marked
    it, so the first chunk's worker cannot also take the second chunk while the other
    worker is still starting (a worker that took both would wait out the 30 s)."""
    meet = Path(design["meet"])
    (meet / str(os.getpid())).touch()
    end = time.monotonic() + 30.0
    while len(list(meet.iterdir())) < 2 and time.monotonic() < end:
        time.sleep(0.01)
    return {"pid": float(os.getpid())}


def _pool_screen(spec, designs):
    """The violations of ``designs`` screened by a fresh two-worker pool of ``spec``."""
    pool = make_backend(spec, 2, None, "process", None)
    try:
        return pool.screen(designs)
    finally:
        pool.close()


def test_chunks_keep_order_and_cover_everything():
    items = list(range(11))
    for k in (1, 2, 3, 11, 20):
        parts = _chunks(items, k)
        assert [x for p in parts for x in p] == items
        assert all(parts) and len(parts) == min(k, len(items))
        assert max(map(len, parts)) - min(map(len, parts)) <= 1


def test_pool_screens_on_its_workers_in_order(tmp_path):
    spec = dataclasses.replace(screened_toy_spec(), screen=pid_screen)
    designs = [dict(spec.base_design, teeth=17 + i, meet=str(tmp_path)) for i in range(8)]
    pids = _pool_screen(spec, designs)
    assert len(pids) == 8 and os.getpid() not in pids
    assert len(set(pids)) == 2                 # one chunk per worker
    assert pids[:4] == [pids[0]] * 4 and pids[4:] == [pids[4]] * 4   # in the designs' order


def test_pool_screen_gives_the_in_process_values():
    spec = screened_toy_spec()
    rng = np.random.default_rng(5)
    designs = [dict(spec.base_design, width_mm=float(w)) for w in rng.uniform(5, 40, 9)]
    got = _pool_screen(spec, designs)
    assert got == [screen_violation(screened_toy_screen, d) for d in designs]
    assert any(v > 0 for v in got) and any(v == 0 for v in got)


def test_screener_hands_only_new_designs_to_its_mapper_once():
    spec = screened_toy_spec()
    screener = Screener(designs_of, None)
    screener.attach(spec)
    batches = []

    def mapper(designs):
        batches.append(len(designs))
        return [screen_violation(spec.screen, d) for d in designs]

    screener.mapper = mapper
    rows = [(20, 1, 10.0, 5.0), (21, 0, 12.0, 6.0), (20, 1, 10.0, 5.0)]
    X = [dict(zip(("teeth", "oil", "width_mm", "phase_deg"), r, strict=True)) for r in rows]
    first = screener.violations(X)
    again = screener.violations(X)
    assert batches == [2]                       # the repeated row and the second call: cached
    assert np.array_equal(first, again) and first[0] == first[2]
    assert screener.n_screened == 2


def test_a_screen_the_workers_cannot_receive_runs_in_the_run_process():
    base = screened_toy_spec()
    spec = dataclasses.replace(base, screen=lambda d: base.screen(d))  # not picklable
    designs = [dict(spec.base_design, width_mm=w) for w in (10.0, 30.0, 39.0)]
    got = _pool_screen(spec, designs)
    assert got == [screen_violation(screened_toy_screen, d) for d in designs]


def window_screen(design: dict) -> dict:
    """A toy screen of two constraints (for a staged screen on the pool's workers)."""
    return {"size_limit": 1.0 - float(design["width_mm"]) * int(design["teeth"]) / 300.0,
            "phase_window": abs(float(design["phase_deg"]) - 180.0) / 120.0 - 1.0}


def window_first(design: dict) -> dict:
    return {"phase_window": window_screen(design)["phase_window"]}


def test_pool_screens_a_staged_screen_as_this_process_does():
    from optimizer.screening import StagedScreen, bounded_violation

    spec = dataclasses.replace(screened_toy_spec(),
                               screen=StagedScreen(window_screen, window_first))
    rng = np.random.default_rng(8)
    designs = [dict(spec.base_design, width_mm=float(w), phase_deg=float(p))
               for w, p in zip(rng.uniform(5, 40, 12), rng.uniform(0, 360, 12), strict=True)]
    pool = make_backend(spec, 2, None, "process", None)
    try:
        got = pool.screen_bounded(designs)
        whole = pool.screen(designs)
    finally:
        pool.close()
    assert got == [bounded_violation(spec.screen, d) for d in designs]
    assert whole == [screen_violation(spec.screen, d) for d in designs]
    assert {exact for _, exact in got} == {True, False}      # both stages at work
