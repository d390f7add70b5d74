"""The stored-output cases: CLI calls whose outputs are kept under ``tests/data/golden``.

Every stored file, every stored JSON key and every stored CSV column must be reproduced;
outputs added later (a new file, a new JSON key) are allowed, a changed or missing one
is not. One deliberate exception: the JSON outputs became strict JSON after the stored files
were written, so a stored ``NaN`` (an undefined value, e.g. ``recuperation_efficiency`` of a
stationary run) equals a fresh ``null``.

The outputs are written by ``python tests/data/golden/cases.py --write [CASE ...]`` and
compared by ``tests/integration/test_golden_outputs.py`` to 1e-9 relative: a refactoring
must not move any number. Re-write them only for a deliberate, documented change of the
physics or of a default method (and say so in the commit). History: written before the
core redesign; the ``vw_id3_contour_*`` cases are those of the former shipped ``vw_id3``
(the bare contour), re-written only for the new gearbox name when ``vw_id3`` got its cast
housing and test bench, whose cases ``vw_id3_*`` were added then. The ``simulate`` cases
were re-written when the one-pass coupling (``--coupling step``) became the default;
the ``*_picard`` cases keep the Picard reference on the numbers it had before. The
``simulate`` cases of the ``step`` coupling with TR-BDF2 were re-written again when its
prediction became backward Euler (:data:`thermal_core.coupling.PREDICTOR_METHOD`); they
moved by at most 0.005 K and 1e-5 of the loss energy.
"""

from __future__ import annotations

import contextlib
import gzip
import io
import json
import math
import shutil
import sys
from pathlib import Path

__all__ = ["CASES", "HERE", "run_case", "compare_dirs"]

HERE = Path(__file__).resolve().parent

_STATIONARY = ["--speed-rpm", "3000", "--torque-Nm", "100", "--duration-s", "1200"]

def _gearbox_cases(name: str, *, full: bool) -> dict[str, list[str]]:
    """The cases of one VW ID.3 variant; ``full`` adds the Euler run and the extra states."""
    cases = {
        f"{name}_wltc": ["simulate", name, "--cycle", "wltc3b", "--start-temp-C", "26.4",
                         "--ambient-C", "24"],
        f"{name}_stationary": ["simulate", name, *_STATIONARY],
        f"{name}_network_12000": ["network", name, "--speed-rpm", "12000", "--torque-Nm",
                                  "20", "--temp-C", "70"],
        f"{name}_losses": ["losses", name, "--speed-rpm", "4000", "--torque-Nm", "150",
                           "--json"],
        f"{name}_iso14179": ["iso14179", name, "--speed-rpm", "2000", "--torque-Nm", "20",
                             "--json"],
        f"{name}_housing": ["housing", name],
    }
    if full:
        cases.update({
            f"{name}_wltc_euler": ["simulate", name, "--cycle", "wltc3b", "--method", "euler",
                                   "--dt-s", "2"],
            f"{name}_network": ["network", name],
            f"{name}_losses_recup": ["losses", name, "--speed-rpm", "8000", "--torque-Nm",
                                     "-60", "--oil-temp-C", "80", "--json"],
        })
    return cases


#: name -> argv of ``gearheat`` (``--out DIR`` is appended for commands that write a directory).
#: ``vw_id3_contour_*``: the paper's bare housing contour without the test bench (the shipped
#: ``vw_id3`` before it got its cast housing and bench; outputs unchanged since then).
CASES: dict[str, list[str]] = {
    **_gearbox_cases("vw_id3", full=False),
    **_gearbox_cases("vw_id3_contour", full=True),
    # the Picard reference stays pinned: the numbers of vw_id3_wltc, vw_id3_contour_wltc and
    # vw_id3_contour_stationary before the one-pass coupling became the default
    "vw_id3_wltc_picard": ["simulate", "vw_id3", "--cycle", "wltc3b", "--start-temp-C",
                           "26.4", "--ambient-C", "24", "--coupling", "picard"],
    "vw_id3_contour_wltc_picard": ["simulate", "vw_id3_contour", "--cycle", "wltc3b",
                                   "--start-temp-C", "26.4", "--ambient-C", "24",
                                   "--coupling", "picard"],
    "vw_id3_contour_stationary_picard": ["simulate", "vw_id3_contour", *_STATIONARY,
                                         "--coupling", "picard"],
    "paper_example_stationary": ["simulate", "paper_example", *_STATIONARY],
    "coaxial_example_stationary": ["simulate", "coaxial_example", *_STATIONARY],
    "paper_example_network": ["network", "paper_example"],
    "coaxial_example_network": ["network", "coaxial_example"],
    "paper_example_losses": ["losses", "paper_example", "--speed-rpm", "3000", "--torque-Nm",
                             "100", "--json"],
    "coaxial_example_losses": ["losses", "coaxial_example", "--speed-rpm", "3000",
                               "--torque-Nm", "100", "--json"],
    "paper_example_iso14179": ["iso14179", "paper_example", "--speed-rpm", "3000",
                               "--torque-Nm", "100", "--json"],
    "coaxial_example_iso14179": ["iso14179", "coaxial_example", "--speed-rpm", "3000",
                                 "--torque-Nm", "100", "--json"],
}

_WRITES_DIR = {"simulate", "network", "housing"}
_KEEP = (".csv", ".json")
_SKIP_KEYS = {"timings_s"}
#: Where the checkout lies is not an output: the absolute path of the configuration file.
_SKIP_PATHS = {"summary.json.provenance.config.path"}


def run_case(name: str, out: Path) -> None:
    """Run case ``name`` of :data:`CASES`, leaving its comparable outputs in ``out``."""
    from thermal_core.cli import main

    argv = list(CASES[name])
    out.mkdir(parents=True, exist_ok=True)
    work = out / "_run"
    if argv[0] in _WRITES_DIR:
        argv += ["--out", str(work)]
    buf = io.StringIO()
    with contextlib.redirect_stdout(buf), contextlib.redirect_stderr(io.StringIO()):
        rc = main(argv)
    if rc != 0:
        raise RuntimeError(f"gearheat {' '.join(argv)} exited {rc}")
    if "--json" in argv:
        (out / "stdout.json").write_text(buf.getvalue())
    if work.exists():
        for f in sorted(work.iterdir()):
            if f.suffix in _KEEP:
                shutil.copy(f, out / f.name)
        shutil.rmtree(work)


#: Absolute tolerances of the energy residuals, by key suffix: the residual of the energy
#: account is round-off (1e-8 J, 1e-14 relative, against kJ to MJ of loss energy) and differs
#: in its noise between numpy builds; that it stays small is checked by the simulation itself.
RESIDUAL_FLOORS = {"residual_J": 1e-6, "residual_rel": 1e-12}


def _compare_json(a, b, path: str, rtol: float, errors: list[str]) -> None:
    if isinstance(a, float) and math.isnan(a) and b is None:
        return  # stored NaN, fresh strict-JSON null
    if isinstance(a, dict) and isinstance(b, dict):
        for k in sorted(set(a) - _SKIP_KEYS):
            if f"{path}.{k}" in _SKIP_PATHS:
                continue
            if k not in b:
                errors.append(f"{path}.{k}: missing in the fresh output")
                continue
            _compare_json(a[k], b[k], f"{path}.{k}", rtol, errors)
    elif isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            errors.append(f"{path}: length {len(a)} != {len(b)}")
            return
        for i, (x, y) in enumerate(zip(a, b, strict=True)):
            _compare_json(x, y, f"{path}[{i}]", rtol, errors)
    elif isinstance(a, (int, float)) and isinstance(b, (int, float)) and not (
            isinstance(a, bool) or isinstance(b, bool)):
        if math.isnan(a) and math.isnan(b):
            return
        floor = next((f for k, f in RESIDUAL_FLOORS.items() if path.endswith(k)), 1e-300)
        if not math.isclose(a, b, rel_tol=rtol, abs_tol=floor):
            errors.append(f"{path}: {a!r} != {b!r}")
    elif a != b:
        errors.append(f"{path}: {a!r} != {b!r}")


#: Absolute floor of the CSV comparison, relative to the largest magnitude in a column [-]:
#: a value that is zero to round-off (1e-19 m on a 0.1 m scale) differs between numpy
#: builds in its noise, which a relative tolerance alone would flag.
ROUND_OFF = 1e-12


def _compare_csv(fa: Path, fb: Path, rtol: float, errors: list[str]) -> None:
    import numpy as np
    import pandas as pd

    a, b = pd.read_csv(fa), pd.read_csv(fb)
    if list(a.columns) != list(b.columns):
        errors.append(f"{fb.name}: columns differ: {list(a.columns)} != {list(b.columns)}")
        return
    if len(a) != len(b):
        errors.append(f"{fb.name}: {len(a)} rows != {len(b)}")
        return
    for c in a.columns:
        x, y = a[c].to_numpy(), b[c].to_numpy()
        if np.issubdtype(x.dtype, np.number) and np.issubdtype(y.dtype, np.number):
            x, y = x.astype(float), y.astype(float)
            # zero to round-off (a centroid on an axis) is compared at the column's scale
            scale = np.nanmax(np.abs(x), initial=0.0)
            same = np.isclose(x, y, rtol=rtol, atol=ROUND_OFF * scale, equal_nan=True)
            if not same.all():
                i = int(np.flatnonzero(~same)[0])
                errors.append(f"{fb.name}[{c}] row {i}: {x[i]!r} != {y[i]!r} "
                              f"({int((~same).sum())} values differ)")
        elif a[c].isna().tolist() != b[c].isna().tolist() or not (
                a[c].fillna("").astype(str) == b[c].fillna("").astype(str)).all():
            errors.append(f"{fb.name}[{c}]: text differs")


def compare_dirs(stored: Path, fresh: Path, rtol: float = 1e-9) -> list[str]:
    """Differences between a stored case directory (gzipped files) and a fresh run."""
    errors: list[str] = []
    stored_names = sorted(p.name[:-3] for p in stored.glob("*.gz"))
    fresh_names = sorted(p.name for p in fresh.iterdir() if p.suffix in _KEEP)
    missing = sorted(set(stored_names) - set(fresh_names))
    if missing:
        errors.append(f"files missing: {missing} (fresh has {fresh_names})")
    for name in stored_names:
        fb = fresh / name
        if not fb.exists():
            continue
        fa = fresh / f"_stored_{name}"
        fa.write_bytes(gzip.decompress((stored / f"{name}.gz").read_bytes()))
        if name.endswith(".json"):
            _compare_json(json.loads(fa.read_text()), json.loads(fb.read_text()), name, rtol,
                          errors)
        else:
            _compare_csv(fa, fb, rtol, errors)
        fa.unlink()
    return errors


def _write(names) -> None:
    import tempfile

    for name in names:
        with tempfile.TemporaryDirectory() as tmp:
            out = Path(tmp) / name
            run_case(name, out)
            dest = HERE / name
            if dest.exists():
                shutil.rmtree(dest)
            dest.mkdir()
            for f in sorted(out.iterdir()):
                (dest / f"{f.name}.gz").write_bytes(gzip.compress(f.read_bytes(), mtime=0))
        print(f"wrote {name}")


if __name__ == "__main__":
    if sys.argv[1:2] != ["--write"] or not set(sys.argv[2:]) <= set(CASES):
        sys.exit("usage: python tests/data/golden/cases.py --write [CASE ...] "
                 "(all cases without names)")
    _write(sys.argv[2:] or list(CASES))
