"""The run tables are written and read as one set (optimizer.tables_lock)."""

from __future__ import annotations

import threading

import pandas as pd
import pytest

from optimizer import tables_lock as tl
from optimizer.archive import Archive
from optimizer.outputs import write_outputs
from optimizer.report.run_data import load_run
from optimizer.runlock import RunLock
from optimizer.runner import run_optimization
from optimizer.toy_problems import mixed_toy_spec
from thermal_core.errors import InputError


@pytest.fixture(scope="module")
def done(tmp_path_factory):
    out = tmp_path_factory.mktemp("tables") / "run"
    run_optimization(mixed_toy_spec(), preset="quick", seed=3, out_dir=out, progress=False)
    return out


def _in_thread(fn):
    box = {}

    def target():
        try:
            box["value"] = fn()
        except BaseException as exc:  # handed to the test
            box["error"] = exc
    th = threading.Thread(target=target, daemon=True)
    th.start()
    return th, box


def test_a_writer_waits_for_a_reader_of_the_set(done):
    before = (done / "evaluations.csv").stat().st_mtime_ns
    def rewrite():
        with Archive.open(done) as arch:
            return write_outputs(arch)
    with tl.tables_lock(done, exclusive=False):
        th, box = _in_thread(rewrite)
        th.join(0.5)
        assert th.is_alive(), box  # blocked by the reader
        assert (done / "evaluations.csv").stat().st_mtime_ns == before
    th.join(30)
    assert not th.is_alive() and "error" not in box
    assert (done / "evaluations.csv").stat().st_mtime_ns != before


def test_a_reader_waits_for_the_writer_and_reads_its_whole_set(done):
    ev = pd.read_csv(done / "evaluations.csv")
    with tl.tables_lock(done, exclusive=True):
        th, box = _in_thread(lambda: load_run(done))
        th.join(0.5)
        assert th.is_alive()  # blocked by the writer
        # the writer swaps in a new set: one design fewer in both tables
        keep = ev.iloc[1:]
        keep.to_csv(done / "evaluations.csv", index=False)
        par = pd.read_csv(done / "pareto.csv")
        par[par["id"].isin(keep["id"])].to_csv(done / "pareto.csv", index=False)
    th.join(30)
    assert "error" not in box, box.get("error")
    run = box["value"]
    assert len(run.evaluations) == len(ev) - 1
    assert set(run.pareto["id"]) <= set(run.evaluations["id"])
    with Archive.open(done) as arch:  # restore the tables for the other tests
        write_outputs(arch)


def test_a_reader_gives_up_with_one_line_after_the_wait(done, monkeypatch):
    monkeypatch.setattr(tl, "LOCK_WAIT_S", 0.2)
    with tl.tables_lock(done, exclusive=True):
        with pytest.raises(InputError, match="tables have been written by another process"):
            load_run(done)


def test_report_in_a_live_runs_first_generation_does_not_write_its_tables(done, tmp_path):
    import shutil

    run = tmp_path / "run"
    shutil.copytree(done, run)
    for name in ("evaluations.csv", "pareto.csv", "generations.csv", "run.json"):
        (run / name).unlink()
    with RunLock(run, "optimize"):  # the run is alive and has not written its tables
        with pytest.raises(InputError, match="has not written its tables yet"):
            load_run(run)
        assert not (run / "evaluations.csv").exists()
    run_read = load_run(run)  # the run is gone: the report writes them from the archive
    assert len(run_read.evaluations) == len(pd.read_csv(done / "evaluations.csv"))
