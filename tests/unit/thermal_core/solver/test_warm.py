"""warm_kernels: the compiled time loop is loaded once, for the types every simulation uses."""

from __future__ import annotations

import numpy as np

from thermal_core.solver import make_problem, solve_transient, time_grid
from thermal_core.solver.kernels import _transient_kernel
from thermal_core.solver.warm import warm_kernels


def test_warm_kernels_reports_how_the_kernel_was_loaded():
    r = warm_kernels()
    assert r["cache_hits"] + r["cache_misses"] >= 1
    assert r["seconds"] >= 0.0


def test_a_network_after_warming_needs_no_new_compilation():
    warm_kernels()
    before = len(_transient_kernel.signatures)
    n = 5
    pb = make_problem([f"n{i}" for i in range(n)], np.full(n, 500.0), time_grid(10.0, 1.0),
                      link_a=[0, 1, 2, 3, 4], link_b=[1, 2, 3, 4, -1],
                      conductance_W_per_K=np.ones((10, 5)), power_W=np.full((10, n), 2.0),
                      power_temp_coeff_per_K=1e-3, power_ref_C=20.0,
                      fixed_C=[np.nan, np.nan, np.nan, np.nan, 30.0], ambient_C=20.0)
    solve_transient(pb, method="trbdf2")
    assert len(_transient_kernel.signatures) == before  # the warmed signature served it


_FRESH_PROCESS = """
import importlib, json
from thermal_core.solver.warm import warm_kernels
warm_kernels()
mods = [importlib.import_module(m) for m in (
    "thermal_core.solver.kernels", "thermal_core.losses.kernels",
    "thermal_core.network.compiled", "thermal_core.geometry.compiled")]
kernels = {f"{m.__name__}.{k}": v for m in mods for k, v in vars(m).items()
           if hasattr(v, "signatures") and hasattr(v, "py_func")}
before = {k: set(map(str, v.signatures)) for k, v in kernels.items()}
from thermal_core.cycles import load_cycle
from thermal_core.load_case import CycleLoad, StationaryLoad
from thermal_core.simulation import simulate
from optimizer.gearbox.problem import GearboxProblemOptions, gearbox_problem
for name in ("vw_id3", "vw_id3_drive_unit"):
    simulate(name, CycleLoad(load_cycle("wltc3b").segment(0.0, 120.0)))
    simulate(name, StationaryLoad(3000.0, 100.0, 60.0))
spec = gearbox_problem(GearboxProblemOptions())
spec.evaluate(spec.base_design)
new = {k: sorted(set(map(str, v.signatures)) - before[k]) for k, v in kernels.items()}
print(json.dumps({"kernels": len(kernels), "new": {k: v for k, v in new.items() if v}}))
"""


def test_a_fresh_process_compiles_nothing_after_warming():
    """Every kernel signature that simulations and an optimizer design use is the one
    compiled ahead: read-only inputs (a cycle's samples, broadcast views) are passed as
    writable copies (``thermal_core.compiled_math.kernel_array``). A fresh process, so
    that no earlier test has compiled a signature already."""
    import json
    import subprocess
    import sys

    out = subprocess.run([sys.executable, "-c", _FRESH_PROCESS], capture_output=True,
                         text=True, timeout=600, check=True).stdout
    got = json.loads(out.strip().splitlines()[-1])
    assert got["kernels"] >= 10
    assert got["new"] == {}
