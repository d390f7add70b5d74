"""The report's PNGs are drawn in a forked child while the page is built (optimizer.report)."""

from __future__ import annotations

import os
import sys

import pytest

import optimizer.report as report
from thermal_core.errors import InputError

pytestmark = pytest.mark.skipif(sys.platform != "linux", reason="the fork path is Linux-only")


def _figures_with_pid(run, hv, picks):
    return [(os.getpid(), f"{run}/{hv}/{picks}")]


@pytest.fixture
def single_threaded(monkeypatch):
    """The fork path as a run's CLI process takes it (no other thread): an earlier test of
    this process may have left a thread, which would make the report draw in-process."""
    monkeypatch.setattr(report.threading, "active_count", lambda: 1)


def test_the_pngs_are_drawn_in_another_process_and_handed_back(monkeypatch, single_threaded):
    monkeypatch.setattr(report, "_static_figures", _figures_with_pid)
    join = report._static_figures_started("run", "hv", "picks")
    [(pid, args)] = join()
    assert pid != os.getpid()
    assert args == "run/hv/picks"


def test_an_error_of_the_child_is_raised_in_the_parent(monkeypatch, single_threaded):
    def fail(run, hv, picks):
        raise InputError("figure = 'x': cannot be drawn")

    monkeypatch.setattr(report, "_static_figures", fail)
    join = report._static_figures_started("run", "hv", "picks")
    with pytest.raises(InputError, match="figure = 'x': cannot be drawn"):
        join()


def test_a_child_that_dies_is_an_error_not_an_empty_list(monkeypatch, single_threaded):
    monkeypatch.setattr(report, "_static_figures", lambda run, hv, picks: os._exit(3))
    join = report._static_figures_started("run", "hv", "picks")
    with pytest.raises(RuntimeError, match="exit code 3"):
        join()


def test_with_other_threads_the_pngs_are_drawn_here(monkeypatch):
    monkeypatch.setattr(report, "_static_figures", _figures_with_pid)
    monkeypatch.setattr(report.threading, "active_count", lambda: 2)
    [(pid, _)] = report._static_figures_started("run", "hv", "picks")()
    assert pid == os.getpid()


def test_the_progress_bar_of_a_run_starts_no_thread():
    """tqdm's monitor thread would keep the report from forking (threads other than the
    main one: the PNGs are drawn in-process)."""
    import threading

    from optimizer.runner import _progress_bar

    before = {t.ident for t in threading.enumerate()}
    bar = _progress_bar(True, 1, 3, 10)
    bar.update(5)
    bar.close()
    assert {t.ident for t in threading.enumerate()} <= before
