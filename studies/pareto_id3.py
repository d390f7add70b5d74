"""Study: hotspot temperature vs WLTC efficiency of VW ID.3 design variants (GA, Pareto report).

Runs the genetic algorithm (pymoo) over stage ratio, stage angles, module and oil volume of
the VW ID.3 gearbox in the screened formulation (cheap checks of configuration, collision,
ISO 6336 strength, envelope and ratio before any simulation; screened breeding with the
base design in the first population; relative, periodic stage-2 angle; ordinal ISO 54
module; constraint-dominance tournament; hotspot of the gear and oil classes ranked, seal
and bearing temperatures held below their material limits; oil volume from the physical
minimum immersion), every simulated candidate over the WLTC, and writes the run directory
with its Pareto report. With ``--compare DIR`` it also runs the legacy formulation with the
same seed and prints both hypervolumes at equal numbers of simulations, in the same fixed
box (``hv_reference`` of run.json).

Default: the ``default`` preset into ``results/pareto_id3``. ``--quick``: the ``smoke``
preset at population 4, one generation.

Run: ``python studies/pareto_id3.py [--preset NAME] [--workers N] [--seed S] [--out DIR]
[--compare] [--quick]``.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
import pandas as pd

from optimizer.pareto import hypervolume, pareto_mask
from thermal_core.cli import main as gearheat


def hv_at(run_dir: Path, n_sim: int, box: dict) -> float:
    """Hypervolume of the feasible front of the first ``n_sim`` simulated designs, in ``box``."""
    ev = pd.read_csv(run_dir / "evaluations.csv").sort_values("id")
    sim = ev[ev["status"] == "ok"].head(n_sim)
    objs = box["objectives"]
    F = sim[objs].to_numpy(float)
    feas = sim["feasible"].to_numpy(bool)
    front = F[pareto_mask(F, feas)]
    return hypervolume(front, ideal=box["ideal"], nadir=box["nadir"]) if len(front) else 0.0


def summary(run_dir: Path) -> dict:
    """Simulated, feasible, Pareto counts and the worker time rejected after simulation."""
    ev = pd.read_csv(run_dir / "evaluations.csv")
    sim = ev[ev["status"] == "ok"]
    t = float(ev["eval_time_s"].sum())
    return {"evaluations": len(ev), "simulated": len(sim), "feasible": int(sim["feasible"].sum()),
            "feasible_share_of_simulated": float(sim["feasible"].mean()) if len(sim) else 0.0,
            "pareto": len(pd.read_csv(run_dir / "pareto.csv")),
            "rejected_after_simulation_time_share":
                float(sim.loc[~sim["feasible"], "eval_time_s"].sum()) / t if t else 0.0}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--preset", default="default")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--out", type=Path, default=Path("results/pareto_id3"))
    ap.add_argument("--compare", action="store_true",
                    help="also run the legacy formulation and compare hypervolumes")
    ap.add_argument("--quick", action="store_true")
    a = ap.parse_args(argv)
    preset, workers = ("smoke", "1") if a.quick else (a.preset, str(a.workers))
    size = ["--pop", "4", "--gens", "1"] if a.quick else []  # the smoke preset, smaller
    runs = {"screened": a.out}
    if a.compare or a.quick:
        runs["legacy"] = a.out.with_name(a.out.name + "_legacy")
    for formulation, out in runs.items():
        rc = gearheat(["optimize", "--base", "vw_id3", "--preset", preset, "--workers", workers,
                       *size, "--seed", str(a.seed), "--formulation", formulation,
                       "--out", str(out), "--no-progress"])
        if rc:
            return rc
    box = json.loads((a.out / "run.json").read_text())["hv_reference"]
    stats = {f: summary(p) for f, p in runs.items()}
    if len(runs) > 1:
        n = min(s["simulated"] for s in stats.values())
        for f, p in runs.items():
            stats[f]["hypervolume_at_equal_simulations"] = hv_at(p, n, box)
            stats[f]["equal_simulations"] = n
    print(json.dumps(stats, indent=2))
    assert np.isfinite([s.get("hypervolume_at_equal_simulations", 0.0)
                        for s in stats.values()]).all()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
