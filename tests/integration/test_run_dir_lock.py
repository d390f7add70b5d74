"""One writer per run directory, and no scratch left in the temp folder by a killed run.

A run in a subprocess (the mixed toy, slow enough to be caught mid-run) holds the lock; a
second writer stops at once with one line naming the directory and the PID, ``report``
reads meanwhile; after ``kill -9`` the next writer takes the stale lock over with a notice.
The waits below poll for a state of the run (a lock file, an archived evaluation, an empty
temp folder) and fail only past a generous deadline; no duration is asserted.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from optimizer.runlock import LOCK_FILE, RunLock, lock_holder
from optimizer.runner import run_optimization
from optimizer.scratch import PREFIX, sweep_scratch
from optimizer.toy_problems import mixed_toy_spec
from thermal_core.cli import main
from thermal_core.errors import InputError

REPO = Path(__file__).resolve().parents[2]

_RUN = """
import sys
from optimizer.runner import run_optimization
from optimizer.toy_problems import mixed_toy_spec
run_optimization(mixed_toy_spec(delay_s=float(sys.argv[3])), pop_size=6, n_gen=int(sys.argv[2]),
                 seed=4, out_dir=sys.argv[1], progress=False, workers=int(sys.argv[4]))
"""


def _start(run_dir: Path, tmp: Path, n_gen=2, delay_s=0.2, workers=1) -> subprocess.Popen:
    tmp.mkdir(exist_ok=True)
    env = dict(os.environ, TMPDIR=str(tmp), PYTHONPATH=str(REPO))
    return subprocess.Popen([sys.executable, "-c", _RUN, str(run_dir), str(n_gen), str(delay_s),
                             str(workers)], env=env, stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, start_new_session=True)


def _wait(what, proc: subprocess.Popen | None = None, deadline_s: float = 120.0):
    end = time.monotonic() + deadline_s
    while time.monotonic() < end:
        got = what()
        if got:
            return got
        if proc is not None and proc.poll() is not None:
            pytest.fail(f"the run ended early: {proc.stderr.read().decode()[-1500:]}")
        time.sleep(0.02)
    pytest.fail(f"waited {deadline_s} s in vain")


def _n_archived(run_dir: Path) -> int:
    import sqlite3

    try:
        con = sqlite3.connect(f"file:{run_dir / 'archive.sqlite'}?mode=ro", uri=True)
        try:
            return con.execute("SELECT COUNT(*) FROM evaluations").fetchone()[0]
        finally:
            con.close()
    except sqlite3.Error:
        return 0


def _kill(proc: subprocess.Popen, group: bool = False) -> None:
    (os.killpg if group else os.kill)(proc.pid, signal.SIGKILL)
    proc.wait(timeout=60)
    proc.stderr.close()


def _one_line(capsys, argv) -> tuple[int, str]:
    try:
        rc = main(argv)
    except SystemExit as exc:
        rc = exc.code
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "Traceback" not in err[0], err
    return rc, err[0]


def test_second_writer_fails_at_once_report_reads_and_a_killed_lock_is_taken_over(
        tmp_path, capsys):
    run_dir = tmp_path / "run"
    proc = _start(run_dir, tmp_path / "tmp", n_gen=4)
    try:
        holder = _wait(lambda: lock_holder(run_dir), proc)
        assert holder["pid"] == proc.pid
        _wait(lambda: _n_archived(run_dir) >= 2, proc)
        with pytest.raises(InputError, match=rf"{run_dir}: locked by PID {proc.pid} "):
            run_optimization(mixed_toy_spec(), resume=run_dir, progress=False)
        rc, msg = _one_line(capsys, ["optimize", "--resume", str(run_dir), "--no-progress"])
        assert rc == 2 and str(run_dir) in msg and f"PID {proc.pid}" in msg
        rc, msg = _one_line(capsys, ["repair", str(run_dir)])
        assert rc == 2 and f"locked by PID {proc.pid}" in msg
        _wait(lambda: (run_dir / "run.json").is_file(), proc)  # its first tables
        assert main(["report", str(run_dir)]) == 0  # a reader: no run lock needed
        assert (run_dir / "report.html").is_file()
        assert lock_holder(run_dir)["pid"] == proc.pid  # the run still holds it
    finally:
        _kill(proc)
    capsys.readouterr()
    assert json.loads((run_dir / LOCK_FILE).read_text())["pid"] == proc.pid  # left behind
    assert lock_holder(run_dir) is None  # ... but no longer held
    res = run_optimization(mixed_toy_spec(), resume=run_dir, progress=False)
    err = capsys.readouterr().err
    assert f"taking over the stale lock of PID {proc.pid} (that process is gone)" in err
    assert res.info["n_generations"] == 4
    assert not (run_dir / LOCK_FILE).exists()  # released at the end


def test_lock_is_released_on_an_error_and_refuses_a_second_holder(tmp_path):
    run_dir = tmp_path / "r"
    run_dir.mkdir()
    with RunLock(run_dir):
        assert lock_holder(run_dir)["pid"] == os.getpid()
        with pytest.raises(InputError, match=rf"{run_dir}: locked by PID {os.getpid()} "):
            RunLock(run_dir).acquire()  # flock: also a second holder in the same process
    assert not (run_dir / LOCK_FILE).exists() and lock_holder(run_dir) is None
    with pytest.raises(KeyError), RunLock(run_dir):
        raise KeyError("an error while the lock is held")
    assert not (run_dir / LOCK_FILE).exists()
    (run_dir / LOCK_FILE).write_text("not json")  # a lock file naming nobody: taken silently
    with RunLock(run_dir):
        pass
    assert not (run_dir / LOCK_FILE).exists()


def _scratch(tmp: Path) -> list[str]:
    return sorted(p.name for p in tmp.iterdir() if p.name.startswith(("pymp-", PREFIX)))


@pytest.fixture
def short_tmp():
    """A temp folder of a short path (the pool's socket lives in it)."""
    import shutil
    import tempfile

    path = Path(tempfile.mkdtemp(prefix="ghk-", dir="/tmp" if os.path.isdir("/tmp") else None))
    yield path
    shutil.rmtree(path, ignore_errors=True)


def _ok_evaluations(run_dir: Path) -> bool:
    import sqlite3

    with sqlite3.connect(f"file:{run_dir / 'archive.sqlite'}?mode=ro", uri=True) as con:
        return con.execute("SELECT COUNT(*) FROM evaluations WHERE status = 'ok'").fetchone()[0]


def test_killed_pool_run_leaves_no_pymp_scratch(tmp_path, short_tmp):
    tmp, run_dir = short_tmp, tmp_path / "run"
    proc = _start(run_dir, tmp, n_gen=3, delay_s=0.3, workers=2)
    try:
        _wait(lambda: _n_archived(run_dir) >= 2, proc)
        assert _ok_evaluations(run_dir)  # the pool works (its socket fits)
        assert [n for n in _scratch(tmp) if n.startswith(PREFIX)]  # the pool's, while it runs
        assert not [n for n in _scratch(tmp) if n.startswith("pymp-")]
    finally:
        _kill(proc)
    _wait(lambda: not _scratch(tmp) or None)  # the orphaned workers remove it as they end


def test_scratch_of_a_run_killed_with_its_workers_goes_at_the_next_start(tmp_path, short_tmp,
                                                                          monkeypatch):
    import tempfile

    tmp, run_dir = short_tmp, tmp_path / "run"
    proc = _start(run_dir, tmp, n_gen=3, delay_s=0.3, workers=2)
    try:
        _wait(lambda: _n_archived(run_dir) >= 2, proc)
    finally:
        _kill(proc, group=True)  # the run, its forkserver and its workers
    left = _scratch(tmp)
    assert left and all(n.startswith(f"{PREFIX}{proc.pid}-") for n in left)
    monkeypatch.setattr(tempfile, "tempdir", str(tmp))
    res = run_optimization(mixed_toy_spec(), resume=run_dir, progress=False)
    assert res.info["n_generations"] == 3
    assert _scratch(tmp) == []
    mine = tmp / f"{PREFIX}{os.getpid()}-x"  # a live process's scratch is never swept
    mine.mkdir()
    assert sweep_scratch(tmp) == [] and mine.is_dir()


def test_a_temp_folder_too_long_for_a_socket_is_replaced_by_a_short_one(tmp_path, short_tmp,
                                                                        monkeypatch):
    import tempfile

    from optimizer import scratch

    long = tmp_path / ("x" * (scratch.MAX_BASE + 1))
    long.mkdir()
    monkeypatch.setattr(tempfile, "tempdir", str(long))
    base = scratch.scratch_base()
    assert base != str(long) and len(base) <= scratch.MAX_BASE
    monkeypatch.setattr(tempfile, "tempdir", str(short_tmp))
    assert scratch.scratch_base() == str(short_tmp)
