"""Reduced fuzz campaign over the four core input kinds (``studies/fuzz_inputs.py``).

Seeded generator (repeatable): every generated input must be rejected cleanly (exit 2, one
line, no traceback) or give a physically valid output, each within the time bound. The
longer campaign is ``python studies/fuzz_inputs.py`` (400 cases by default).
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest

_PATH = Path(__file__).resolve().parents[2] / "studies" / "fuzz_inputs.py"
_spec = importlib.util.spec_from_file_location("fuzz_inputs", _PATH)
fuzz = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(fuzz)


@pytest.mark.parametrize("kind", fuzz.KINDS)
def test_generated_inputs_have_only_the_allowed_outcomes(kind, monkeypatch):
    monkeypatch.setenv("MPLBACKEND", "Agg")
    # run directories cost a toy optimisation each: fewer of them in make test
    n = 4 if kind == "rundir" else 8
    res = fuzz.campaign(n, seed=1500 + fuzz.KINDS.index(kind), bound_s=60.0, kinds=(kind,))
    assert res["total"]["broken"] == 0, res["broken"]
    assert res["total"]["rejected"] > 0


def test_broken_outcomes_are_detected(tmp_path):
    """The harness itself: an impossible output and a crash are counted as broken."""
    out = tmp_path / "out"
    out.mkdir()
    (out / "summary.json").write_text('{"x": NaN}')
    assert fuzz._check_outputs(out, "", []) is not None
    r = fuzz.run_case("flags", None, ["validate"], tmp_path / "w")  # argparse: exit 2
    assert r["outcome"] == "rejected"
