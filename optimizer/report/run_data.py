"""A run directory read for the report: its files, design names, base row, front and knee.

Reads ``run.json``, ``evaluations.csv``, ``pareto.csv`` and ``generations.csv`` (written
from ``archive.sqlite`` first when a run stopped before writing them). Every column the
problem adds appears in the tables as it is; nothing here names a gearbox column.
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from optimizer.archive import Archive, is_run_dir
from optimizer.pareto import knee_point
from optimizer.report.quantities import quantity
from optimizer.runlock import RunLock, lock_holder
from optimizer.spec import Variable
from optimizer.tables_lock import tables_lock
from thermal_core.errors import InputError

__all__ = ["REQUIRED_FILES", "Run", "load_run", "design_name", "truthy"]

REQUIRED_FILES = ("run.json", "evaluations.csv", "pareto.csv", "generations.csv")


def design_name(design_id) -> str:
    """The name of an evaluated design in the report and the CLI: ``D<id>``."""
    return f"D{int(design_id)}"


def truthy(series: pd.Series) -> np.ndarray:
    """Boolean array of a CSV column written as True/False/1/0."""
    return series.map(lambda v: str(v).strip().lower() in ("true", "1")).to_numpy(bool)


@dataclass
class Run:
    """The files of one run directory, with the names and marks the report uses."""

    run_dir: Path
    info: dict
    variables: list[Variable]
    objectives: list[str]
    constraints: list[str]
    evaluations: pd.DataFrame
    pareto: pd.DataFrame
    generations: pd.DataFrame
    special: dict[str, int] = field(default_factory=dict)

    @property
    def metadata(self) -> dict:
        return self.info.get("problem", {}).get("metadata", {}) or {}

    @property
    def axes(self) -> list[str]:
        """The two columns the problem shows its objectives as (``report_axes``)."""
        axes = self.metadata.get("report_axes") or self.objectives[:2]
        if len(self.objectives) < 2 or not all(a in self.evaluations.columns for a in axes):
            return self.objectives[:2]
        return list(axes)

    @property
    def base(self) -> pd.Series | None:
        """The base design's row of ``evaluations`` (None when the run has none)."""
        rows = self.evaluations[self.evaluations["is_base"]]
        return None if rows.empty else rows.iloc[0]

    @property
    def title(self) -> str:
        md = self.metadata
        what = md.get("problem") or md.get("base") or "optimisation"
        cycle = f" over {md['cycle']}" if md.get("cycle") not in (None, "", "none") else ""
        return f"Design study of {what}{cycle}"

    def front_names(self) -> dict[int, list[str]]:
        """Row of ``pareto`` -> its marks (knee, best ..., base)."""
        marks: dict[int, list[str]] = {k: [] for k in range(len(self.pareto))}
        for lab, k in self.special.items():
            marks[k].append(lab)
        for k in np.flatnonzero(self.pareto["is_base"].to_numpy(bool)):
            marks[int(k)].append("base")
        return marks

    @property
    def knee(self) -> pd.Series | None:
        k = self.special.get("knee", next(iter(self.special.values()), None))
        return None if k is None else self.pareto.iloc[k]


def _read_files(run_dir: Path) -> None:
    missing = [f for f in REQUIRED_FILES if not (run_dir / f).is_file()]
    if missing and is_run_dir(run_dir):
        from optimizer.outputs import write_outputs

        holder = lock_holder(run_dir)
        if holder:  # a live run writes them after its first generation; do not race it
            raise InputError(f"{run_dir}: PID {holder['pid']} ({holder.get('command', 'a run')})"
                             f" is writing it and has not written its tables yet (missing "
                             f"{', '.join(missing)}); report again after its first generation")
        with RunLock(run_dir, "report"), Archive.open(run_dir) as arch:
            write_outputs(arch)
        missing = [f for f in REQUIRED_FILES if not (run_dir / f).is_file()]
    if missing:
        raise InputError(f"{run_dir}: not a run directory (missing {', '.join(missing)})")


def _prepared(df: pd.DataFrame) -> pd.DataFrame:
    df = df.copy()
    df["is_base"] = truthy(df["is_base"]) if "is_base" in df else False
    df["feasible"] = truthy(df["feasible"])
    df.insert(0, "name", [design_name(i) for i in df["id"]])
    return df


def _special(objectives: list[str], front: pd.DataFrame) -> dict[str, int]:
    if not len(front):
        return {}
    F = front[objectives].to_numpy(dtype=float)
    special = {f"lowest {quantity(n).name}": int(np.argmin(F[:, j]))
               for j, n in enumerate(objectives)}
    if len(objectives) > 1:
        special["knee"] = knee_point(F)
    return special


def load_run(run_dir: str | os.PathLike) -> Run:
    """Read a run directory into a :class:`Run`.

    Raises
    ------
    InputError
        If ``run_dir`` is not a run directory (no run.json and no archive).
    """
    run_dir = Path(run_dir)
    if not run_dir.is_dir():
        raise InputError(f"{run_dir}: not a run directory (no such directory)")
    _read_files(run_dir)
    with tables_lock(run_dir, exclusive=False):  # the four files of one rewrite
        return _read_run(run_dir)


def _read_run(run_dir: Path) -> Run:
    try:
        info = json.loads((run_dir / "run.json").read_text(encoding="utf-8"))
        problem = info["problem"]
        variables = [Variable.from_dict(v) for v in problem["variables"]]
    except (OSError, ValueError, KeyError, TypeError, AttributeError) as exc:
        raise InputError(f"{run_dir / 'run.json'}: not a run description "
                         f"({type(exc).__name__}: {_short(exc)})") from None
    objectives = list(problem["objectives"])
    constraints = list(problem.get("constraints", []))
    ev = _table(run_dir / "evaluations.csv", objectives + constraints)
    front = _table(run_dir / "pareto.csv", objectives + constraints)
    front = front.sort_values(objectives[0], kind="stable").reset_index(drop=True)
    return Run(run_dir=run_dir, info=info, variables=variables, objectives=objectives,
               constraints=constraints, evaluations=ev, pareto=front,
               generations=_table(run_dir / "generations.csv", None),
               special=_special(objectives, front))


def _table(path: Path, numeric: list[str] | None) -> pd.DataFrame:
    """A CSV table of the run, its ``numeric`` columns checked; one line when damaged."""
    try:
        df = pd.read_csv(path)
        if numeric is None:
            return df
        for col in ("id", *numeric):
            df[col] = pd.to_numeric(df[col], errors="raise")
        return _prepared(df)
    except (OSError, UnicodeDecodeError, ValueError, KeyError, TypeError,
            pd.errors.ParserError, pd.errors.EmptyDataError) as exc:
        raise InputError(f"{path}: damaged ({type(exc).__name__}: {_short(exc)}); "
                         f"gearheat repair {path.parent} rebuilds it") from None


def _short(exc: BaseException) -> str:
    """An exception's message on one line, at most 80 characters."""
    text = " ".join(str(exc).split())
    return text if len(text) <= 80 else text[:77] + "..."
