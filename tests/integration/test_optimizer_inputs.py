"""The input boundary of ``gearheat optimize`` / ``report``: one-line errors, exit code 2.

Every rejected input is caught before any work starts (no run directory is made), and the
message names the flag or the file and what is allowed.
"""

from __future__ import annotations

import pytest

from thermal_core.cli import main


def _fails(capsys, argv: list[str]) -> str:
    """Run ``gearheat argv``; expect exit code 2 and return the one-line stderr."""
    try:
        rc = main(argv)
    except SystemExit as exc:  # argparse errors
        rc = exc.code
    err = capsys.readouterr().err
    assert rc == 2, err
    assert "Traceback" not in err
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    return lines[0]


# ------------------------------------------------------------------ flags
@pytest.mark.parametrize("seed", ["-1", "1.5", "x", str(2 ** 32)])
def test_seed_outside_0_to_2_pow_32_is_rejected(capsys, tmp_path, seed):
    msg = _fails(capsys, ["optimize", "--preset", "smoke", "--seed", seed,
                          "--out", str(tmp_path / "run")])
    assert "--seed" in msg
    if seed not in ("1.5", "x"):
        assert "4294967295" in msg
    assert not (tmp_path / "run").exists()


@pytest.mark.parametrize("limit", ["nan", "inf", "-inf", "-300", "1e9"])
def test_hotspot_limit_must_be_finite_and_above_absolute_zero(capsys, tmp_path, limit):
    msg = _fails(capsys, ["optimize", "--preset", "smoke", "--hotspot-limit-C", limit,
                          "--out", str(tmp_path / "run")])
    assert "--hotspot-limit-C" in msg
    assert not (tmp_path / "run").exists()


def test_unknown_cycle_is_rejected_before_a_run_directory_is_made(capsys, tmp_path):
    msg = _fails(capsys, ["optimize", "--preset", "smoke", "--no-progress", "--cycle", "bogus",
                          "--out", str(tmp_path / "run")])
    assert "'bogus'" in msg and "wltc3b" in msg
    assert not (tmp_path / "run").exists()


def test_bad_cycle_csv_is_rejected_before_a_run_directory_is_made(capsys, tmp_path):
    csv = tmp_path / "c.csv"
    csv.write_text("time_s,speed_kmh\n0,0\n1,-5\n")
    msg = _fails(capsys, ["optimize", "--preset", "smoke", "--no-progress", "--cycle", str(csv),
                          "--out", str(tmp_path / "run")])
    assert "c.csv" in msg
    assert not (tmp_path / "run").exists()


@pytest.mark.parametrize("sub", ["", "inner"])
def test_out_that_is_or_lies_under_a_file_is_rejected(capsys, tmp_path, sub):
    f = tmp_path / "afile"
    f.write_text("x")
    out = f / sub if sub else f
    msg = _fails(capsys, ["optimize", "--preset", "smoke", "--no-progress", "--out", str(out)])
    assert msg.startswith("gearheat: error: --out = ") and "file" in msg
    assert f.read_text() == "x"


# ------------------------------------------------------------------ run files
def _toy_run(tmp_path, name="run", **kw):
    from optimizer.runner import run_optimization
    from optimizer.toy_problems import zdt1_spec

    return run_optimization(zdt1_spec(n_var=4), preset="smoke", out_dir=tmp_path / name,
                            **{"progress": False, **kw})


@pytest.mark.parametrize("umask", [0o022, 0o027])
def test_run_files_get_the_mode_of_the_umask_not_0600(tmp_path, umask):
    import os
    import stat

    old = os.umask(umask)
    try:
        res = _toy_run(tmp_path)
    finally:
        os.umask(old)
    files = [res.run_dir / n for n in ("run.json", "evaluations.csv", "pareto.csv",
                                       "generations.csv")]
    files += sorted((res.run_dir / "state").glob("gen_*.pkl"))
    assert len(files) > 4
    for f in files:
        assert stat.S_IMODE(f.stat().st_mode) == 0o666 & ~umask, f


def test_progress_bars_only_on_a_terminal(tmp_path, capsys):
    _toy_run(tmp_path, progress=True)  # stderr is captured here: not a terminal
    err = capsys.readouterr().err
    assert "gen 1/" not in err and "eval" not in err, err


# ------------------------------------------------------------------ scheduler
def test_unreachable_scheduler_fails_at_once_and_leaves_no_run_directory(tmp_path):
    import subprocess
    import sys

    pytest.importorskip("distributed")
    p = subprocess.run([sys.executable, "-m", "thermal_core.cli", "optimize", "--preset", "smoke",
                        "--no-progress", "--scheduler", "tcp://127.0.0.1:9",
                        "--out", str(tmp_path / "run")],
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 2, p.stderr
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in p.stderr, p.stderr
    assert "--scheduler = 'tcp://127.0.0.1:9'" in lines[0]
    assert "nothing listens there" in lines[0]
    assert not (tmp_path / "run").exists()


@pytest.mark.parametrize("address", ["tcp://:8786", "tcp://host:99999", "tcp://[::1"])
def test_malformed_scheduler_address_is_named(address):
    from optimizer.backends import probe_scheduler
    from thermal_core.errors import InputError

    with pytest.raises(InputError, match=r"--scheduler = .*tcp://HOST:PORT"):
        probe_scheduler(address)


def test_silent_scheduler_address_names_the_connect_timeout(monkeypatch):
    import socket

    from optimizer import backends
    from thermal_core.errors import InputError

    def hang(addr, timeout):
        assert timeout == backends.CONNECT_TIMEOUT_S
        raise TimeoutError("timed out")

    monkeypatch.setattr(socket, "create_connection", hang)
    with pytest.raises(InputError, match=f"no answer within {backends.CONNECT_TIMEOUT_S:g} s"):
        backends.probe_scheduler("10.255.255.1:8786")


def test_a_listener_that_never_greets_is_no_scheduler():
    """Something listens but is no Dask scheduler (Dask's client would wait forever)."""
    import socket

    from optimizer.backends import CONNECT_TIMEOUT_S, probe_scheduler
    from thermal_core.errors import InputError

    with socket.socket() as srv:
        srv.bind(("127.0.0.1", 0))
        srv.listen(4)
        with pytest.raises(InputError, match=f"no answer within {CONNECT_TIMEOUT_S:g} s"):
            probe_scheduler(f"tcp://127.0.0.1:{srv.getsockname()[1]}")


def test_a_backend_that_fails_to_start_leaves_no_new_directory(tmp_path, monkeypatch):
    from optimizer import runner
    from optimizer.toy_problems import zdt1_spec
    from thermal_core.errors import InputError

    def no_backend(*a, **k):
        raise InputError("--scheduler = 'x': no Dask scheduler answered")

    monkeypatch.setattr(runner, "make_backend", no_backend)
    with pytest.raises(InputError, match="no Dask scheduler answered"):
        runner.run_optimization(zdt1_spec(n_var=4), preset="smoke", out_dir=tmp_path / "run",
                                progress=False)
    assert not (tmp_path / "run").exists()
    (tmp_path / "old").mkdir()  # a directory that was there before is left in place
    with pytest.raises(InputError):
        runner.run_optimization(zdt1_spec(n_var=4), preset="smoke", out_dir=tmp_path / "old",
                                progress=False)
    assert (tmp_path / "old").is_dir()


# ------------------------------------------------------------------ damaged run directories
def _damage(path, n=4096):
    import os

    path.write_bytes(os.urandom(n))


def test_report_of_a_damaged_archive_names_the_file(capsys, tmp_path):
    res = _toy_run(tmp_path)
    for f in ("evaluations.csv", "pareto.csv", "generations.csv"):  # the archive is needed
        (res.run_dir / f).unlink()
    _damage(res.run_dir / "archive.sqlite")
    msg = _fails(capsys, ["report", str(res.run_dir)])
    assert "archive.sqlite: damaged" in msg


def test_resume_of_a_damaged_or_missing_archive_names_the_file(tmp_path):
    from optimizer.runner import run_optimization
    from optimizer.toy_problems import zdt1_spec
    from thermal_core.errors import InputError

    res = _toy_run(tmp_path)
    _damage(res.run_dir / "archive.sqlite")
    with pytest.raises(InputError, match=r"archive\.sqlite: damaged") as err:
        run_optimization(zdt1_spec(n_var=4), resume=res.run_dir, progress=False)
    assert "\n" not in str(err.value)
    (res.run_dir / "archive.sqlite").unlink()
    with pytest.raises(InputError, match=r"no .*archive\.sqlite"):
        run_optimization(zdt1_spec(n_var=4), resume=res.run_dir, progress=False)


def test_resume_of_an_emptied_archive_says_so_in_one_short_line(tmp_path):
    import sqlite3

    from optimizer.runner import run_optimization
    from optimizer.toy_problems import zdt1_spec
    from thermal_core.errors import InputError

    res = _toy_run(tmp_path)
    con = sqlite3.connect(res.run_dir / "archive.sqlite")
    for table in ("evaluations", "generations", "meta"):
        con.execute(f"DELETE FROM {table}")
    con.commit()
    con.close()
    with pytest.raises(InputError, match="empty archive") as err:
        run_optimization(zdt1_spec(n_var=4), resume=res.run_dir, progress=False)
    shown = str(err.value).replace(str(res.run_dir), "RUN")  # the message less the path
    assert len(shown) < 200 and "\n" not in shown


def test_resume_with_another_problem_gives_a_short_message(tmp_path):
    from optimizer.runner import run_optimization
    from optimizer.toy_problems import zdt1_spec
    from thermal_core.errors import ConfigError

    res = _toy_run(tmp_path)
    with pytest.raises(ConfigError, match="resume.problem.variables") as err:
        run_optimization(zdt1_spec(n_var=30), resume=res.run_dir, progress=False)
    assert len(str(err.value)) < 300


def test_damaged_newest_state_falls_back_to_the_one_before(tmp_path, capsys):
    from optimizer.runner import run_optimization
    from optimizer.toy_problems import zdt1_spec

    res = _toy_run(tmp_path, "a")
    full = _toy_run(tmp_path, "b", n_gen=3)
    newest = res.run_dir / "state" / "gen_0002.pkl"
    _damage(newest, 300)
    again = run_optimization(zdt1_spec(n_var=4), resume=res.run_dir, n_gen=3, progress=False)
    err = capsys.readouterr().err
    assert f"{newest}: damaged" in err and "generation 1" in err
    cols = ["design_hash", "generation"]
    assert (again.evaluations[cols].sort_values("design_hash").reset_index(drop=True)
            .equals(full.evaluations[cols].sort_values("design_hash").reset_index(drop=True)))


def test_no_intact_state_is_a_one_line_error(tmp_path):
    from optimizer.runner import run_optimization
    from optimizer.toy_problems import zdt1_spec
    from thermal_core.errors import InputError

    res = _toy_run(tmp_path)
    for f in (res.run_dir / "state").glob("gen_*.pkl"):
        _damage(f, 300)
    with pytest.raises(InputError, match=r"gen_0002\.pkl: damaged .*no older intact state"):
        run_optimization(zdt1_spec(n_var=4), resume=res.run_dir, n_gen=3, progress=False)


def test_a_damaged_state_whose_error_spans_lines_is_named_in_one_line(tmp_path):
    """pickle's message for a persistent id holds a newline; the error stays one line."""
    from optimizer.runner import run_optimization
    from optimizer.toy_problems import zdt1_spec
    from thermal_core.errors import InputError

    res = _toy_run(tmp_path)
    for f in (res.run_dir / "state").glob("gen_*.pkl"):
        f.write_bytes(b"\x80\x04NQ.")  # BINPERSID without a persistent_load
    with pytest.raises(InputError) as err:
        run_optimization(zdt1_spec(n_var=4), resume=res.run_dir, n_gen=3, progress=False)
    msg = str(err.value)
    assert "\n" not in msg and "UnpicklingError: A load persistent id instruction" in msg


@pytest.mark.parametrize("content", [b"\xff\xfe[limits]", b"# Gr\xf6\xdfe\n[limits]\n",
                                     b"x = " + b"[" * 5000 + b"]" * 5000, b"[limits\n"])
def test_study_file_passes_the_input_boundary(capsys, tmp_path, content):
    study = tmp_path / "study.toml"
    study.write_bytes(content)
    msg = _fails(capsys, ["optimize", "--preset", "smoke", "--no-progress", "--study", str(study),
                          "--out", str(tmp_path / "run")])
    assert "study" in msg
    assert not (tmp_path / "run").exists()


@pytest.mark.parametrize("flag,value", [("--pop", "0"), ("--pop", "10001"), ("--gens", "100001"),
                                        ("--workers", "0"), ("--workers", "5000")])
def test_population_generations_and_workers_are_bounded(capsys, tmp_path, flag, value):
    msg = _fails(capsys, ["optimize", flag, value, "--out", str(tmp_path / "run")])
    assert flag in msg and "must lie in [1, " in msg
    assert not (tmp_path / "run").exists()
