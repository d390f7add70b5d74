"""Fuzz campaign over the input kinds: configuration TOML, network JSON, cycle CSV, command-line
flags (the core), damaged run directories and optimizer flags (``studies/fuzz_kinds/``).

Every case is a generated, mostly bad input run through ``gearheat`` in this process. Only
three outcomes are allowed:

* ``rejected``: exit code 2 and one line ``gearheat: error: ...`` on stderr, no traceback;
* ``valid``: exit code 0 and every output physically valid (strict JSON, temperatures finite,
  above absolute zero and at most 5000 C);
* both within the time bound of a case (``--bound-s``).

Anything else (an exception, another exit code, a multi-line error, an impossible output, a
case past the bound) is counted as ``broken`` and listed. The generator is seeded
(``--seed``), so a campaign is repeatable.

Run: ``python studies/fuzz_inputs.py [--cases N] [--seed S] [--bound-s T] [--out DIR]
[--quick]``; writes ``DIR/fuzz_inputs.json`` (counts per kind and outcome, broken cases).
"""

from __future__ import annotations

import argparse
import contextlib
import io
import json
import math
import random
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
GEARBOXES = ROOT / "thermal_core" / "data" / "gearboxes"


def _load_kinds():
    import importlib.util

    path = Path(__file__).resolve().parent / "fuzz_kinds" / "run_dirs.py"
    spec = importlib.util.spec_from_file_location("fuzz_run_dirs", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


runs = _load_kinds()
CORE_KINDS = ("config", "network", "cycle", "flags")
KINDS = CORE_KINDS + runs.KINDS

_EXTREMES = ["0", "-1", "-1e300", "1e300", "1e-300", "nan", "inf", "-inf", "1" + "0" * 400,
             "-" + "9" * 30, '"text"', "true", "[]", "{}", "1e308", "-273.2", "-5000"]
_JSON_EXTREMES = [0, -1, -1e300, 1e300, 1e-300, "NaN", "Infinity", 10 ** 400, "x", True,
                  None, [], {}, -274.0, -1e9, 1e9, 5001.0]


# --------------------------------------------------------------------------- generators


def _config_case(rng: random.Random) -> tuple[bytes, list[str]]:
    """A configuration file (bytes) and the command to run on it (``CFG`` = the file)."""
    text = (GEARBOXES / rng.choice(["paper_example.toml", "vw_id3.toml"])).read_text()
    lines = text.splitlines()
    pick = rng.randrange(9)
    if pick == 0:
        return b"# Gr\xf6\xdfe\n" + text.encode(), ["validate", "CFG"]
    if pick == 1:
        return text.encode("utf-16"), ["validate", "CFG"]
    if pick == 2:
        return rng.randbytes(rng.randrange(1, 400)), ["validate", "CFG"]
    if pick == 3:
        depth = rng.choice([40, 1000, 5000])
        return (text + f"\ndeep = {'[' * depth}{']' * depth}\n").encode(), ["validate", "CFG"]
    if pick == 4:  # duplicate a stage
        i = text.index("[[stages]]")
        return (text + "\n" + text[i:]).encode(), ["validate", "CFG"]
    numeric = [k for k, ln in enumerate(lines) if "=" in ln and ln.split("=", 1)[1].strip()
               [:1] in "-0123456789"]
    if pick <= 6 and numeric:
        for _ in range(rng.randrange(1, 4)):
            k = rng.choice(numeric)
            key = lines[k].split("=", 1)[0]
            lines[k] = f"{key}= {rng.choice(_EXTREMES)}"
    elif pick == 7 and lines:
        del lines[rng.randrange(len(lines))]
    else:
        k = rng.randrange(len(lines))
        lines.insert(k, rng.choice(["x = 1", "[[gears]]", "name = 5", "[[stages]]",
                                    'pinion = "nope"', "a.b.c = [1, [2, [3]]]"]))
    cmd = rng.choice([["validate", "CFG"], ["show", "CFG", "--json"]])
    return ("\n".join(lines) + "\n").encode(), cmd


def _network_doc(rng: random.Random) -> dict:
    n = rng.randrange(1, 6)
    nodes = [{"name": f"n{i}", "capacity_J_per_K": rng.choice([10.0, 1e3, 1e5]),
              "power_W": rng.choice([0.0, 50.0, 500.0])} for i in range(n)]
    links = [{"a": f"n{i}", "b": f"n{i + 1}", "conductance_W_per_K": 2.0} for i in range(n - 1)]
    links.append({"a": f"n{n - 1}", "b": "ambient", "conductance_W_per_K": 5.0})
    time_ = {"steady": True} if rng.random() < 0.3 else {"end_s": rng.choice([10, 100, 600]),
                                                        "step_s": 1.0}
    return {"ambient_C": 20.0, "nodes": nodes, "links": links, "time": time_}


def _mutate_doc(doc: dict, rng: random.Random) -> None:
    """Set one random entry of ``doc`` to an extreme value."""
    node = rng.choice(doc["nodes"])
    pick = rng.randrange(7)
    if pick == 0:
        node[rng.choice(["capacity_J_per_K", "initial_C", "power_W", "fixed_C"])] = \
            rng.choice(_JSON_EXTREMES)
    elif pick == 1:
        node.update(power_temp_coeff_per_K=rng.choice([0.01, 0.5, 1.0, 5.0]), power_ref_C=20.0)
    elif pick == 2:
        doc["ambient_C"] = rng.choice(_JSON_EXTREMES)
    elif pick == 3:
        doc["links"][0]["conductance_W_per_K"] = rng.choice(_JSON_EXTREMES)
    elif pick == 4:
        doc["flows"] = [{"from": "n0", "to": rng.choice([x["name"] for x in doc["nodes"]]
                                                          + ["ambient"]),
                         "capacity_flow_W_per_K": rng.choice([1.0, 100.0])}]
    elif pick == 5:
        node["power_W"] = rng.choice([-1e9, -1e6, 1e9, 1e12])
    else:
        doc["time"] = rng.choice([{"end_s": 1e12}, {"end_s": 10, "step_s": 1e-9},
                                  {"end_s": -5}, {"steady": "yes"}, {"end_s": 10 ** 300}])


def _network_case(rng: random.Random) -> tuple[bytes, list[str]]:
    cmd = ["solve", "CFG", "--out", "OUT"]
    pick = rng.randrange(10)
    if pick == 0:
        depth = rng.choice([40, 3000, 100000])
        return ("[" * depth + "]" * depth).encode(), cmd
    if pick == 1:
        return rng.randbytes(rng.randrange(1, 300)), cmd
    if pick == 2:
        return json.dumps(_network_doc(rng)).encode("utf-16"), cmd
    doc = _network_doc(rng)
    for _ in range(rng.randrange(1, 3)):
        _mutate_doc(doc, rng)
    if pick == 3:  # many random links
        n = rng.choice([300, 3000, 6000])
        doc["nodes"] = [{"name": f"r{i}", "capacity_J_per_K": 10.0} for i in range(n)]
        doc["links"] = [{"a": f"r{rng.randrange(n)}", "b": f"r{rng.randrange(n)}",
                         "conductance_W_per_K": 1.0} for _ in range(5 * n)]
        doc["links"] = [x for x in doc["links"] if x["a"] != x["b"]] + [
            {"a": "r0", "b": "ambient", "conductance_W_per_K": 1.0}]
        doc["time"] = {"end_s": 10}
    try:
        return json.dumps(doc).encode(), cmd
    except ValueError:  # an integer json cannot write: write it by hand
        return json.dumps(doc, default=str).encode(), cmd


def _cycle_case(rng: random.Random) -> tuple[bytes, list[str]]:
    rows = ["time_s,speed_kmh"]
    n = rng.choice([2, 5, 30])
    speeds = [rng.choice([0.0, 20.0, 50.0, 120.0]) for _ in range(n)]
    times = list(range(n))
    pick = rng.randrange(9)
    if pick == 0:
        speeds[rng.randrange(n)] = rng.choice([400.0, 2000.0, -5.0])
    elif pick == 1:
        times[-1] = 0
    elif pick == 2:
        n, times, speeds = 150_000, range(150_000), [0.0] * 150_000
    body = "\n".join(rows + [f"{t},{v}" for t, v in zip(times, speeds, strict=False)]) + "\n"
    if pick == 3:
        body = body.replace(",", ";")
    elif pick == 4:
        body += "7,abc\n"
    elif pick == 5:
        return body.encode("latin-1") + b"\xe9\n", _cycle_cmd(rng)
    elif pick == 6:
        body = "time_s,speed_kmh\n0,1e400\n1,0\n"
    return body.encode(), _cycle_cmd(rng)


def _cycle_cmd(rng: random.Random) -> list[str]:
    cmd = ["simulate", "vw_id3", "--cycle", "CFG", "--out", "OUT"]
    if rng.random() < 0.3:
        cmd += ["--repeat", rng.choice(["2", "100000", "0", "-3"])]
    if rng.random() < 0.3:
        cmd += ["--dt-s", rng.choice(["1e-6", "0.5", "5", "0", "nan"])]
    return cmd


_FLAG_VALUES = ["0", "-1", "1e12", "-1e12", "nan", "inf", "-300", "1e-9", "abc", "100",
                "3000", "1e400"]


def _flags_case(rng: random.Random) -> tuple[bytes | None, list[str]]:
    v = lambda: rng.choice(_FLAG_VALUES)  # noqa: E731
    pick = rng.randrange(6)
    if pick == 0:
        return None, ["losses", "paper_example", "--speed-rpm", v(), "--torque-Nm", v()]
    if pick == 1:
        return None, ["oil-distribution", "--speed-rpm", v(), "--module-mm", v(),
                      "--oil-volume-dm3", v()]
    if pick == 2:
        return None, ["simulate", "paper_example", "--speed-rpm", v(), "--torque-Nm", v(),
                      "--duration-s", rng.choice(["60", "1e12", "-5", "nan"]), "--out", "OUT"]
    if pick == 3:
        return None, ["simulate", "paper_example", "--speed-rpm", "1000", "--torque-Nm", "10",
                      "--duration-s", "30", rng.choice(["--start-temp-C", "--ambient-C"]), v(),
                      "--out", "OUT"]
    if pick == 4:
        return b"", [rng.choice(["network", "housing", "loss-map", "simulate", "solve"]),
                     "vw_id3", "--out", rng.choice(["FILE", "FILE/sub"])]
    return None, ["show", rng.choice(["../gearboxes/vw_id3", "vw_id3/../vw_id3", "/etc/passwd",
                                      "nope"])]


_GENERATORS = {"config": _config_case, "network": _network_case, "cycle": _cycle_case,
               "flags": _flags_case, "rundir": runs.rundir_case, "optflags": runs.optflags_case}


# --------------------------------------------------------------------------- outcomes


def _strict(text: str):
    def bad(name):
        raise ValueError(f"{name} in JSON")
    return json.loads(text, parse_constant=bad)


def _check_outputs(out: Path, stdout: str, argv: list[str]) -> str | None:
    """None when every output is physically valid, else what is wrong."""
    import numpy as np
    import pandas as pd

    try:
        if "--json" in argv:
            _strict(stdout)
        for f in sorted(out.glob("*.json")) if out.is_dir() else []:
            _strict(f.read_text())
        tf = out / "temperatures.csv"
        if tf.exists():
            T = pd.read_csv(tf).drop(columns="time_s").to_numpy(dtype=float)
            if not (np.isfinite(T).all() and (T > -273.15).all() and (T <= 5000).all()):
                return "temperatures.csv holds an impossible temperature"
    except ValueError as exc:
        return f"invalid output: {exc}"
    return None


def _invoke(args: list[str]) -> tuple[int | None, str, str, str]:
    """``gearheat args`` in this process: exit code (None: an escape), stdout, stderr, detail."""
    from thermal_core.cli import main

    so, se, detail = io.StringIO(), io.StringIO(), ""
    try:
        with contextlib.redirect_stdout(so), contextlib.redirect_stderr(se):
            rc = main(args)
    except SystemExit as exc:  # argparse
        rc = exc.code if isinstance(exc.code, int) else 1
    except BaseException as exc:  # noqa: BLE001 - any escape is the finding
        rc, detail = None, f"{type(exc).__name__}: {str(exc)[:200]}"
    return rc, so.getvalue(), se.getvalue(), detail


def _core_args(kind: str, payload: bytes | None, argv: list[str], work: Path) -> list[str]:
    work.mkdir(parents=True, exist_ok=True)
    cfg, out, file_ = work / f"input.{ {'config': 'toml', 'network': 'json'}.get(kind, 'csv')}", \
        work / "out", work / "afile"
    if payload is not None:
        cfg.write_bytes(payload)
    file_.write_text("x")
    subst = {"CFG": str(cfg), "OUT": str(out), "FILE": str(file_), "FILE/sub": str(file_ / "s")}
    return [subst.get(a, a) for a in argv]


def _valid_run_outputs(args: list[str], work: Path, stdout: str) -> str | None:
    """After exit 0 of a run-directory command: strict run.json; after ``repair`` a report."""
    try:
        run_json = work / "run" / "run.json"
        if run_json.is_file():
            _strict(run_json.read_text())
    except (ValueError, UnicodeDecodeError) as exc:
        return f"run.json after exit 0: {exc}"
    if args[0] == "repair":
        rc, _, err, detail = _invoke(["report", args[1]])
        if rc != 0:
            return f"repair said {stdout.strip()[:200]!r}, then report: {rc} {err[-200:]}{detail}"
    return None


def run_case(kind: str, payload, argv: list[str], work: Path, root: Path | None = None) -> dict:
    """Run one case; returns ``{"kind", "argv", "outcome", "detail", "time_s"}``."""
    on_runs = kind in runs.KINDS
    if on_runs:
        args = runs.prepare(kind, payload, argv, work, root or work.parent)
    else:
        args = _core_args(kind, payload, argv, work)
    t0 = time.perf_counter()
    rc, stdout, stderr, detail = _invoke(args)
    wall = time.perf_counter() - t0
    err = [ln for ln in stderr.splitlines()  # warnings and notes may come with any outcome
           if not ln.startswith(("gearheat: warning", "gearheat: note"))]
    if rc is None:
        outcome = "broken"
    elif rc == 2:
        ok = len(err) == 1 and err[0].startswith("gearheat: error: ") and "Traceback" not in stderr
        outcome, detail = ("rejected", err[0]) if ok else ("broken", "\n".join(err)[:300])
    elif rc == 0:
        bad = _valid_run_outputs(args, work, stdout) if on_runs else \
            _check_outputs(work / "out", stdout, args)
        outcome, detail = ("valid", "") if bad is None else ("broken", bad)
    else:
        outcome, detail = "broken", f"exit code {rc}: {stderr[-300:]}"
    shown = argv + ([f"[{'; '.join(payload['damage'])}]"] if on_runs and payload.get("damage")
                    else [])
    return {"kind": kind, "argv": shown, "outcome": outcome, "detail": detail, "time_s": wall}


def campaign(cases: int, seed: int, bound_s: float, kinds=KINDS) -> dict:
    """``cases`` generated inputs per kind; counts per kind and outcome, the broken ones."""
    import shutil

    rng = random.Random(seed)
    counts = {k: {"rejected": 0, "valid": 0, "broken": 0} for k in kinds}
    broken, slowest = [], 0.0
    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="gearheat-fuzz-") as tmp:
        for i in range(cases):
            for kind in kinds:
                payload, argv = _GENERATORS[kind](rng)
                work = Path(tmp) / f"{kind}{i}"
                r = run_case(kind, payload, argv, work, Path(tmp))
                shutil.rmtree(work, ignore_errors=True)
                if r["time_s"] > bound_s:
                    r["outcome"], r["detail"] = "broken", f"took {r['time_s']:.1f} s > {bound_s}"
                counts[kind][r["outcome"]] += 1
                slowest = max(slowest, r["time_s"])
                if r["outcome"] == "broken":
                    broken.append(r)
    total = {o: sum(c[o] for c in counts.values()) for o in ("rejected", "valid", "broken")}
    return {"seed": seed, "cases": cases * len(kinds), "counts": counts, "total": total,
            "broken": broken, "slowest_case_s": slowest,
            "wall_s": time.perf_counter() - t0}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cases", type=int, default=100, help="cases per input kind")
    ap.add_argument("--seed", type=int, default=15)
    ap.add_argument("--bound-s", type=float, default=60.0, help="time bound of one case [s]")
    ap.add_argument("--out", type=Path, default=Path("results/fuzz_inputs"))
    ap.add_argument("--quick", action="store_true",
                    help="2 cases per kind (the script's run; tests/integration/"
                         "test_fuzz_inputs.py runs the campaign itself in make test)")
    a = ap.parse_args(argv)
    res = campaign(2 if a.quick else a.cases, a.seed, a.bound_s)
    a.out.mkdir(parents=True, exist_ok=True)
    (a.out / "fuzz_inputs.json").write_text(json.dumps(res, indent=2, default=str))
    for kind, c in res["counts"].items():
        print(f"{kind:<8s} rejected {c['rejected']:4d}  valid {c['valid']:4d}  "
              f"broken {c['broken']:4d}")
    t = res["total"]
    print(f"total {res['cases']} cases: rejected {t['rejected']}, valid {t['valid']}, broken "
          f"{t['broken']}; {res['wall_s']:.1f} s (slowest case {res['slowest_case_s']:.1f} s)")
    for r in res["broken"][:20]:
        print(f"  BROKEN {r['kind']}: {' '.join(map(str, r['argv']))}: {r['detail']}")
    return 0 if t["broken"] == 0 and math.isfinite(res["wall_s"]) else 1


if __name__ == "__main__":
    sys.exit(main())
