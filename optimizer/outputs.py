"""The files of a finished (or resumed) run, written from its archive.

``evaluations.csv``, ``pareto.csv`` (feasible non-dominated designs of the whole
archive), ``generations.csv`` and ``run.json``; see :func:`write_outputs`. Reports read
only these files (:mod:`optimizer.report`); the four are written under the tables lock
(:mod:`optimizer.tables_lock`), so that a report reads the four of one rewrite.
"""

from __future__ import annotations

import json
import platform
import time

import numpy as np
import pandas as pd

from optimizer import pareto as _pareto
from optimizer.archive import Archive, atomic_write
from optimizer.records import STATUS_FAILED, to_jsonable
from optimizer.tables_lock import tables_lock

__all__ = ["write_outputs", "versions", "TableCopy"]


def versions() -> dict:
    """Versions of gearheat, pymoo, numpy, pandas and Python (stored in ``run.json``)."""
    import pymoo

    from thermal_core import __version__ as gearheat_version

    return {
        "gearheat": gearheat_version,
        "pymoo": pymoo.__version__,
        "numpy": np.__version__,
        "pandas": pd.__version__,
        "python": platform.python_version(),
    }


def write_outputs(arch: Archive) -> dict:
    """Write ``evaluations.csv``, ``pareto.csv``, ``generations.csv`` and ``run.json``.

    ``evaluations.csv``: one row per archived design (variables, objectives,
    constraints, extras, ``is_base``, ``feasible``, ``status``, ``error``, ``generation``,
    ``eval_time_s``, ...). ``pareto.csv``: the same columns for the feasible designs that
    no other feasible design of the archive dominates. ``run.json``: metadata, seed,
    preset, population, generations, wall time, counts, evaluations per second.

    Returns
    -------
    dict
        The content of ``run.json``.
    """
    run_dir = arch.run_dir
    meta = arch.meta()
    problem = meta.get("problem", {})
    objectives = list(problem.get("objectives", []))
    df = arch.records()
    base_hash = problem.get("base_hash")
    is_base = df["design_hash"].eq(base_hash) if base_hash else pd.Series(False, df.index)
    if "is_base" in df.columns:  # an extra flag set by the problem
        is_base = is_base | df["is_base"].map(lambda v: str(v).lower() in ("true", "1"))
        df = df.drop(columns="is_base")
    df.insert(df.columns.get_loc("feasible"), "is_base", is_base.astype(bool))

    F = df[objectives].to_numpy(dtype=float) if objectives else np.empty((len(df), 0))
    mask = _pareto.pareto_mask(F, df["feasible"].to_numpy(bool)) if len(df) else np.zeros(0, bool)
    gens = arch.generations()

    n_eval = len(df)
    n_failed = int((df["status"] == STATUS_FAILED).sum())
    wall = float(meta.get("wall_time_s", 0.0))
    eval_time = float(df["eval_time_s"].sum()) if n_eval else 0.0
    info = dict(meta)
    info.update(
        n_generations=int(arch.last_complete_generation()),
        n_evaluations=n_eval,
        n_failed=n_failed,
        n_feasible=int(df["feasible"].sum()),
        n_pareto=int(mask.sum()),
        evaluation_time_s=eval_time,
        evaluations_per_second=(n_eval / wall) if wall > 0 else None,
        final_hypervolume=(
            None
            if gens.empty or pd.isna(gens["hypervolume"].iloc[-1])
            else float(gens["hypervolume"].iloc[-1])
        ),
        files={
            "archive": "archive.sqlite",
            "evaluations": "evaluations.csv",
            "pareto": "pareto.csv",
            "generations": "generations.csv",
            "state": "state/",
        },
    )
    info = to_jsonable(info)
    tables = {"evaluations.csv": df.to_csv(index=False),
              "pareto.csv": df[mask].to_csv(index=False),
              "generations.csv": gens.to_csv(index=False),
              "run.json": json.dumps(info, indent=2, allow_nan=False)}
    with tables_lock(run_dir, exclusive=True):  # readers see the four of one rewrite
        for name, text in tables.items():
            atomic_write(run_dir / name, text)
    return info


class TableCopy:
    """The run's tables (``evaluations.csv`` and the others) as the repair copy of the archive.

    Rewritten after a generation unless the last rewrite cost more than :attr:`SHARE` of the
    time since it: a rewrite reads the whole archive, so after every generation of a fast
    problem (ZDT1: 200 generations of 100) the run would grow quadratically; for a gearbox
    study (seconds per generation) the copy follows every generation. The end of the run
    always writes them.
    """

    SHARE = 0.05

    def __init__(self):
        self.cost, self.at = 0.0, -float("inf")

    def after_generation(self, arch) -> None:
        now = time.perf_counter()
        if self.cost <= self.SHARE * (now - self.at):
            write_outputs(arch)
            self.at = time.perf_counter()
            self.cost = self.at - now
