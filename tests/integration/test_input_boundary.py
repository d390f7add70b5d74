"""Input boundary, core side: every bad input rejected in one line, every output physically valid.

One test per class of the issue: undecodable or unbounded files, ``--out`` on a file, sizes
past the limits, temperatures below absolute zero, thermal runaway, energy that does not
close, undefined efficiencies (strict JSON), motor clipping, invalid names and values,
broken pipes and progress bars in logs.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from thermal_core.cli import main

GEARBOXES = Path(__file__).resolve().parents[2] / "thermal_core" / "data" / "gearboxes"
PAPER = (GEARBOXES / "paper_example.toml").read_text()


def _err_line(capsys) -> str:
    err = capsys.readouterr().err
    lines = [x for x in err.strip().splitlines() if not x.startswith("gearheat: warning")]
    assert len(lines) == 1 and "Traceback" not in err, err
    return lines[0]


def _rejects(capsys, argv, *expected):
    try:
        rc = main([str(a) for a in argv])
    except SystemExit as exc:
        rc = exc.code
    assert rc == 2
    line = _err_line(capsys)
    for text in expected:
        assert text in line, line
    return line


def _strict(text: str):
    return json.loads(text, parse_constant=lambda c: pytest.fail(f"{c} in JSON"))


def _net(tmp_path, nodes, links=None, time=None, **top) -> Path:
    doc = {"ambient_C": 20.0, "nodes": nodes,
           "links": links or [{"a": nodes[0]["name"], "b": "ambient",
                               "conductance_W_per_K": 1.0}],
           "time": time or {"end_s": 100}, **top}
    f = tmp_path / "net.json"
    f.write_text(json.dumps(doc))
    return f


# ------------------------------------------------------------------ decoding, bounds


@pytest.mark.parametrize("payload, expected", [
    (b"# Gr\xf6\xdfe\n" + PAPER.encode(), "not UTF-8 text (byte 0xf6 at offset 4)"),
    (PAPER.encode("utf-16"), "is UTF-16"),
    (bytes(range(256)) * 3, "not UTF-8"),
    ((PAPER + "\ndeep = " + "[" * 5000 + "]" * 5000 + "\n").encode(), "nested too deeply"),
    (PAPER.replace("oil_volume_dm3 = 0.2", "oil_volume_dm3 = 1" + "0" * 400).encode(),
     "oil_volume_dm3 = <integer of 401 digits>"),
    (PAPER.replace("oil_volume_dm3 = 0.2", "oil_volume_dm3 = 1" + "0" * 5000).encode(),
     "not valid TOML"),
])
def test_undecodable_or_unbounded_config_is_one_line(tmp_path, capsys, payload, expected):
    f = tmp_path / "bad.toml"
    f.write_bytes(payload)
    _rejects(capsys, ["validate", f], expected)


@pytest.mark.parametrize("text, expected", [
    ("[" * 100000 + "]" * 100000, "nested too deeply"),
    ('{"ambient_C": 20, "nodes": [{"name": "a", "capacity_J_per_K": 1' + "0" * 400 + '}], '
     '"time": {"end_s": 10}}', "capacity_J_per_K = <integer of 401 digits>"),
    ('{"ambient_C": ' + "1" * 5000 + "}", "invalid JSON number"),
])
def test_unbounded_network_json_is_one_line(tmp_path, capsys, text, expected):
    f = tmp_path / "net.json"
    f.write_text(text)
    _rejects(capsys, ["solve", f, "--out", tmp_path / "o"], expected)


def test_non_utf8_network_and_cycle_are_one_line(tmp_path, capsys):
    f = tmp_path / "net.json"
    f.write_bytes(json.dumps({"ambient_C": 20}).encode("utf-16"))
    _rejects(capsys, ["solve", f, "--out", tmp_path / "o"], "UTF-16")
    c = tmp_path / "c.csv"
    c.write_bytes(b"time_s,speed_kmh\n0,0\n1,\xe9\n")
    _rejects(capsys, ["simulate", "vw_id3", "--cycle", c, "--out", tmp_path / "o"], "not UTF-8")


@pytest.mark.parametrize("cmd", [["housing", "vw_id3"], ["network", "vw_id3"],
                                 ["simulate", "paper_example", "--speed-rpm", "1000",
                                  "--torque-Nm", "10", "--duration-s", "10"],
                                 ["loss-map", "vw_id3"]])
@pytest.mark.parametrize("under", [False, True])
def test_out_on_a_file_is_one_line(tmp_path, capsys, cmd, under):
    f = tmp_path / "afile"
    f.write_text("x")
    out = f / "sub" if under else f
    _rejects(capsys, [*cmd, "--out", out], "--out = ", "file")


def test_out_on_a_file_for_solve(tmp_path, capsys):
    f = tmp_path / "afile"
    f.write_text("x")
    net = _net(tmp_path, [{"name": "a", "capacity_J_per_K": 10.0}])
    _rejects(capsys, ["solve", net, "--out", f / "x"], "--out = ", "is a file")


# ------------------------------------------------------------------ limits


@pytest.mark.parametrize("flags, expected", [
    (["--speed-rpm", "1000", "--torque-Nm", "10", "--duration-s", "1e12"], "at most 50000"),
    (["--speed-rpm", "1000", "--torque-Nm", "10", "--duration-s", "60", "--dt-s", "1e-6"],
     "at most 50000"),
    (["--cycle", "wltc3b", "--repeat", "100000"], "--repeat"),
    (["--cycle", "wltc3b", "--dt-s", "1e-3"], "at most 50000"),
])
def test_simulate_step_limit(tmp_path, capsys, flags, expected):
    _rejects(capsys, ["simulate", "vw_id3", *flags, "--out", tmp_path / "o"], expected)


@pytest.mark.parametrize("flags, expected", [
    (["--duration-s", "1e12"], "--duration-s = 1e+12: applies to a stationary load"),
    (["--cycle", "wltc3b", "--torque-Nm", "50"], "--torque-Nm = 50: applies to a stationary"),
    (["--speed-rpm", "1000", "--torque-Nm", "10", "--repeat", "3"], "--repeat = 3: repeats a"),
])
def test_flags_of_the_other_load_kind_are_refused(tmp_path, capsys, flags, expected):
    """A flag that does not apply to the chosen load is named, not silently ignored."""
    _rejects(capsys, ["simulate", "vw_id3", *flags, "--out", tmp_path / "o"], expected)
    assert not (tmp_path / "o").exists()


def test_cycle_row_limit(tmp_path, capsys):
    c = tmp_path / "long.csv"
    c.write_text("time_s,speed_kmh\n" + "".join(f"{i},0\n" for i in range(1_000_000)))
    _rejects(capsys, ["simulate", "vw_id3", "--cycle", c, "--out", tmp_path / "o"],
             "more than 100000 data rows")


def test_dense_network_is_refused_quickly(tmp_path, capsys):
    import random
    import time

    rng = random.Random(3)
    n = 3000
    nodes = [{"name": f"n{i}", "capacity_J_per_K": 10.0} for i in range(n)]
    links = [{"a": f"n{a}", "b": f"n{b}", "conductance_W_per_K": 1.0}
             for a, b in ((rng.randrange(n), rng.randrange(n)) for _ in range(8 * n)) if a != b]
    f = _net(tmp_path, nodes, links + [{"a": "n0", "b": "ambient", "conductance_W_per_K": 1}],
             {"end_s": 10})
    t0 = time.perf_counter()
    _rejects(capsys, ["solve", f, "--out", tmp_path / "o"], "too densely coupled")
    assert time.perf_counter() - t0 < 30
    nodes = [{"name": f"n{i}", "capacity_J_per_K": 10.0} for i in range(6000)]
    _rejects(capsys, ["solve", _net(tmp_path, nodes), "--out", tmp_path / "o"],
             "at most 5000 allowed")


# ------------------------------------------------------------------ physical validity


@pytest.mark.parametrize("node, top, expected", [
    ({"initial_C": -300.0}, {}, "nodes[0].initial_C = -300.0: must lie above absolute zero"),
    ({"fixed_C": -280.0}, {}, "nodes[0].fixed_C = -280"),
    ({}, {"ambient_C": -274.0}, "ambient_C = -274"),
    ({"power_W": -1e9}, {}, "below absolute zero"),
    ({"power_W": 100.0, "power_temp_coeff_per_K": 1.0, "power_ref_C": 20.0}, {},
     "thermal runaway at node 'a'"),
])
def test_impossible_temperatures_fail(tmp_path, capsys, node, top, expected):
    nodes = [{"name": "a", "capacity_J_per_K": 1000.0, **node}]
    f = _net(tmp_path, nodes, time={"end_s": 3000}, **top)
    _rejects(capsys, ["solve", f, "--out", tmp_path / "o"], expected)


def test_unbalanced_flow_is_refused(tmp_path, capsys):
    nodes = [{"name": "a", "capacity_J_per_K": 1000.0, "initial_C": 80.0},
             {"name": "b", "capacity_J_per_K": 1000.0}]
    f = _net(tmp_path, nodes, flows=[{"from": "a", "to": "b", "capacity_flow_W_per_K": 2.0}])
    _rejects(capsys, ["solve", f, "--out", tmp_path / "o"], "flows (node 'a')",
             "mass conservation")


def test_energy_check_names_the_residual():
    from thermal_core.validity import PhysicsError, check_energy

    with pytest.raises(PhysicsError, match="energy residual 23490 J of 30000 J"):
        check_energy(23490.0, (30000.0, 5000.0))
    assert check_energy(1e-9, (30000.0,)) < 1e-12


def test_stationary_summary_is_strict_json_with_reasons(tmp_path, capsys):
    out = tmp_path / "o"
    assert main(["simulate", "paper_example", "--speed-rpm", "1000", "--torque-Nm", "0.001",
                 "--duration-s", "20", "--out", str(out)]) == 0
    doc = _strict((out / "summary.json").read_text())
    assert doc["cycle_efficiency"] is None and "drag" in doc["cycle_efficiency_note"]
    assert doc["recuperation_efficiency"] is None
    assert "no recuperation energy" in doc["recuperation_efficiency_note"]
    assert "cycle efficiency undefined" in capsys.readouterr().out


def test_losses_efficiency_bounded(capsys):
    _rejects(capsys, ["losses", "vw_id3", "--speed-rpm", "1e12", "--torque-Nm", "10"],
             "--speed-rpm = 1e+12")
    assert main(["losses", "vw_id3", "--speed-rpm", "3000", "--torque-Nm", "0.01",
                 "--json"]) == 0
    d = _strict(capsys.readouterr().out)
    assert d["efficiency"] is None or 0.0 <= d["efficiency"] <= 1.0


def test_motor_clipping_is_reported(tmp_path, capsys):
    c = tmp_path / "fast.csv"
    c.write_text("time_s,speed_kmh\n" + "".join(f"{i},{min(400, 40 * i)}\n" for i in range(20)))
    out = tmp_path / "o"
    assert main(["simulate", "vw_id3", "--cycle", str(c), "--out", str(out)]) == 0
    err = capsys.readouterr().err
    assert "warning: the motor envelope clipped the torque demand in" in err
    doc = _strict((out / "summary.json").read_text())
    assert doc["motor_limited_steps"] > 0 and 0 < doc["motor_limited_share"] <= 1


# ------------------------------------------------------------------ invalid values, names


def test_duplicate_stage_names(tmp_path, capsys):
    f = tmp_path / "dup.toml"
    i = PAPER.index("[[stages]]")
    f.write_text(PAPER + "\n" + PAPER[i:])
    _rejects(capsys, ["validate", f], "stages[1].name", "already used by stages[0]")


@pytest.mark.parametrize("flag, value", [("--oil-volume-dm3", "1e9"), ("--module-mm", "500"),
                                         ("--ratio", "1e6"), ("--speed-rpm", "1e9")])
def test_oil_distribution_absurd_values(capsys, flag, value):
    argv = ["oil-distribution", "--speed-rpm", "3000"]
    argv = [*argv, flag, value] if flag != "--speed-rpm" else ["oil-distribution", flag, value]
    _rejects(capsys, argv, flag)


@pytest.mark.parametrize("name", ["../gearboxes/vw_id3", "vw_id3/../vw_id3", "./vw_id3"])
def test_shipped_name_stays_in_the_data_folder(capsys, name):
    _rejects(capsys, ["show", name], "not a file and not a shipped name")


@pytest.mark.parametrize("flag", ["--start-temp-C", "--ambient-C"])
@pytest.mark.parametrize("value", ["-300", "nan", "1e400"])
def test_simulate_temperature_flags(tmp_path, capsys, flag, value):
    _rejects(capsys, ["simulate", "paper_example", "--speed-rpm", "100", "--torque-Nm", "1",
                      "--duration-s", "10", flag, value, "--out", tmp_path / "o"], flag)


# ------------------------------------------------------------------ hygiene


def _run(args, **kw):
    return subprocess.run([sys.executable, "-m", "thermal_core.cli", *args],
                          capture_output=True, text=True, timeout=120, **kw)


def test_broken_pipe_is_quiet():
    cmd = f"{sys.executable} -m thermal_core.cli show vw_id3 | head -1"
    r = subprocess.run(cmd, shell=True, capture_output=True, text=True, timeout=120)
    assert r.stdout.startswith("gearbox vw_id3")
    assert "BrokenPipeError" not in r.stderr and "Traceback" not in r.stderr


def test_no_progress_bar_in_logs(tmp_path):
    r = _run(["simulate", "paper_example", "--speed-rpm", "1000", "--torque-Nm", "10",
              "--duration-s", "20", "--out", str(tmp_path / "o")])
    assert r.returncode == 0, r.stderr
    assert "Picard pass" not in r.stderr and "\r" not in r.stderr


def test_singular_steady_system_is_one_line(tmp_path, capsys):
    nodes = [{"name": "a", "capacity_J_per_K": 10.0, "power_W": 100.0,
              "power_temp_coeff_per_K": 0.005, "power_ref_C": 20.0},
             {"name": "b", "capacity_J_per_K": 10.0}]
    links = [{"a": "a", "b": "b", "conductance_W_per_K": 1.0},
             {"a": "b", "b": "ambient", "conductance_W_per_K": 1.0}]
    f = _net(tmp_path, nodes, links, {"steady": True})
    _rejects(capsys, ["solve", f, "--out", tmp_path / "o"], "singular")
