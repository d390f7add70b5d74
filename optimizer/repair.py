"""Rebuild a damaged run directory from what survives (``gearheat repair RUN_DIR``).

A run directory holds every finished evaluation twice: in ``archive.sqlite`` (committed
as each one finishes) and in ``evaluations.csv`` (rewritten after every generation and at
the end). :func:`repair_run` takes the write lock and then

1. opens the archive; a damaged one is moved aside (``archive.sqlite.damaged``), the rows
   it still yields are salvaged (a table that cannot be read whole by ranges of its key,
   so a damaged page costs only its own rows) and a new archive is built from them,
   ``evaluations.csv``, ``generations.csv`` and ``run.json`` (the run's problem, seed and
   sizes);
2. adds to the archive every evaluation of ``evaluations.csv`` it lacks (by design hash,
   under its own id where that is free), so no finished evaluation is lost; a truncated
   last row is dropped (its numbers may be cut short);
3. checks the state files from the newest complete generation down: damaged ones are moved
   aside (``.damaged``) and the generations after the newest intact state are dropped from
   the archive, to be replayed on ``--resume`` from that state (from the seed when none is
   left) with every design served from the archive: the same seed asks the same designs;
4. rewrites ``evaluations.csv``, ``pareto.csv``, ``generations.csv`` and ``run.json``.

It says in one line what it rebuilt (:meth:`RepairResult.line`).
"""

from __future__ import annotations

import csv
import io
import json
import math
import os
import sqlite3
from dataclasses import dataclass, field
from pathlib import Path

from optimizer.archive import ARCHIVE_FILE, Archive, is_run_dir
from optimizer.records import EvaluationRecord
from optimizer.runlock import RunLock
from thermal_core.errors import InputError

__all__ = ["RepairResult", "repair_run"]

#: Keys of ``run.json`` computed from the archive, not part of the run's metadata.
_COMPUTED = ("n_generations", "n_evaluations", "n_failed", "n_feasible", "n_pareto",
             "evaluation_time_s", "evaluations_per_second", "final_hypervolume", "files")
#: Metadata without which an archive holds no run (as the resume checks).
_RUN_KEYS = ("problem", "pop_size", "seed", "n_gen")
_BOOKKEEPING = ("id", "design_hash", "generation", "is_base", "feasible", "status", "error",
                "eval_time_s", "worker", "created_at")


@dataclass
class RepairResult:
    """What :func:`repair_run` found and rebuilt."""

    run_dir: Path
    rebuilt: list[str] = field(default_factory=list)
    n_evaluations: int = 0
    resume_from: int | None = None

    def line(self) -> str:
        """One line: what was rebuilt (or that nothing was damaged) and what is kept."""
        what = "; ".join(self.rebuilt) if self.rebuilt else "nothing was damaged"
        return f"repair {self.run_dir}: {what}; {self.n_evaluations} evaluations kept"


# --------------------------------------------------------------------------- reading
def _read_json(path: Path) -> dict | None:
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    return data if isinstance(data, dict) else None


def _salvage(path: Path) -> dict:
    """What a damaged SQLite archive still yields: meta, evaluation and generation rows.

    A table that cannot be read whole is read by ranges of its integer key, halved around
    every range that fails (:func:`_readable_rows`), so rows on intact pages survive a
    damaged page of the same table.
    """
    found = {"meta": {}, "evaluations": [], "generations": []}
    try:
        conn = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
    except sqlite3.Error:
        return found
    queries = {"meta": ("SELECT key, value_json FROM meta", None),
               "evaluations": (f"SELECT id, {Archive._COLS}, created_at FROM evaluations",
                               "id"),
               "generations": ("SELECT * FROM generations", "gen")}
    try:
        for table, (sql, key) in queries.items():
            rows = _readable_rows(conn, sql, key, table)
            if table == "meta":
                found["meta"] = {k: json.loads(v) for k, v in rows}
            elif table == "evaluations":
                found["evaluations"] = [e for e in map(_salvaged_row, rows) if e is not None]
            else:
                found["generations"] = rows
    except (ValueError, TypeError, AttributeError, InputError):  # meta decodes to nonsense
        pass
    finally:
        conn.close()
    return found


#: Most range queries of one table's salvage: a damaged page costs about two per level of
#: the halving (some 20 for a run of 1000 evaluations); a table damaged throughout stops here.
SALVAGE_QUERIES = 4096


def _readable_rows(conn, sql: str, key: str | None, table: str) -> list:
    """Every row of ``sql`` that SQLite can still read: all at once, else (with an integer
    primary ``key`` whose largest value is readable) by key ranges, a failing range split in
    halves down to single keys, at most :data:`SALVAGE_QUERIES` queries."""
    try:
        return conn.execute(sql).fetchall()
    except sqlite3.Error:
        if key is None:
            return []
    try:
        hi = conn.execute(f"SELECT max({key}) FROM {table}").fetchone()[0]
    except sqlite3.Error:
        return []  # not even the key index is readable: nothing to search by
    if hi is None:
        return []
    rows, todo, budget = [], [(0, int(hi))], SALVAGE_QUERIES
    while todo and budget > 0:
        lo, up = todo.pop()
        budget -= 1
        try:
            rows += conn.execute(f"{sql} WHERE {key} BETWEEN ? AND ?", (lo, up)).fetchall()
        except sqlite3.Error:
            if lo < up:
                mid = (lo + up) // 2
                todo += [(mid + 1, up), (lo, mid)]  # the lower half first
    return rows


def _salvaged_row(row):
    try:
        return row[0], Archive._record(row[1:11]), row[11]
    except (InputError, ValueError, TypeError):
        return None


def _cell(text: str):
    """An extra's value as written by pandas: JSON, a bool, a string, or None when empty."""
    if text == "":
        return None
    if text in ("True", "False"):
        return text == "True"
    try:
        return json.loads(text)
    except ValueError:
        try:
            return float(text)  # inf, -inf
        except ValueError:
            return text


def _variable(v: dict, text: str):
    if v.get("kind") == "integer":
        return int(float(text))
    if v.get("kind") in ("choice", "ordinal"):
        for option in v.get("options") or ():
            if str(option) == text:
                return option
        return _cell(text)
    return float(text)


def _csv_records(path: Path, problem: dict) -> tuple[list, str | None]:
    """``(id, record, created_at)`` of every complete row of ``evaluations.csv``, and a note."""
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        return [], "missing"
    except (OSError, UnicodeDecodeError):
        return [], "unreadable"
    note = None
    if text and not text.endswith("\n"):
        text, note = text[:text.rfind("\n") + 1], "truncated"  # a cut last row is dropped
    rows = list(csv.reader(io.StringIO(text)))
    if not rows:
        return [], note or "empty"
    header, out = rows[0], []
    for row in rows[1:]:
        rec = _row_record(dict(zip(header, row, strict=False)), problem) \
            if len(row) == len(header) else None
        if rec is None:
            note = note or "damaged rows"
            continue
        out.append(rec)
    return out, note


def _row_record(row: dict, problem: dict):
    variables = {v["name"]: v for v in problem.get("variables", [])}
    objectives, constraints = problem.get("objectives", []), problem.get("constraints", [])
    try:
        rid, h = int(row["id"]), row["design_hash"]
        if not h:
            return None
        num = lambda k: float(row[k]) if row.get(k, "") != "" else math.nan  # noqa: E731
        taken = set(variables) | set(objectives) | set(constraints) | set(_BOOKKEEPING)
        extra = {}
        for k, text in row.items():
            if k in taken:
                continue
            name = k[6:] if k.startswith("extra_") and k[6:] in taken else k
            extra[name] = _cell(text)
        if not problem.get("base_hash") and row.get("is_base") == "True":
            extra["is_base"] = True
        rec = EvaluationRecord(
            design_hash=h, design={n: _variable(v, row[n]) for n, v in variables.items()},
            objectives={n: num(n) for n in objectives},
            constraints={n: num(n) for n in constraints}, extra=extra,
            status=row["status"], error=row.get("error") or None,
            eval_time_s=num("eval_time_s"), worker=row.get("worker") or None,
            generation=int(float(row["generation"])) if row.get("generation") else None)
    except (KeyError, ValueError, TypeError):
        return None
    return rid, rec, row.get("created_at") or ""


# --------------------------------------------------------------------------- rebuilding
def _aside(path: Path) -> Path:
    """Move ``path`` to ``<path>.damaged`` (numbered when taken); returns the new path."""
    target, k = path.with_name(path.name + ".damaged"), 1
    while target.exists():
        k += 1
        target = path.with_name(f"{path.name}.damaged{k}")
    os.replace(path, target)
    return target


def _open_archive(run_dir: Path, result: RepairResult):
    """The intact archive (None when damaged or missing) and what a damaged one yields."""
    path = run_dir / ARCHIVE_FILE
    if is_run_dir(run_dir):
        try:
            arch = Archive.open(run_dir)
        except InputError:
            arch = None
        if arch is not None:
            try:
                meta = arch.meta()
                arch.all_records(), arch.generations()
                if all(k in meta for k in _RUN_KEYS):
                    return arch, None
            except (InputError, sqlite3.Error, ValueError, TypeError):
                pass
            arch.close()
        salvaged = _salvage(path)
        kept = _aside(path)
        for suffix in ("-wal", "-shm"):
            side = path.with_name(path.name + suffix)
            if side.exists():
                os.replace(side, kept.with_name(kept.name + suffix))
        result.rebuilt.append(f"{ARCHIVE_FILE} damaged (kept as {kept.name}), rebuilt")
        return None, salvaged
    result.rebuilt.append(f"{ARCHIVE_FILE} missing, rebuilt")
    return None, {"meta": {}, "evaluations": [], "generations": []}


def _holds_run(meta: dict) -> bool:
    return all(k in meta for k in _RUN_KEYS) and isinstance(meta["problem"], dict)


def _new_archive(run_dir: Path, salvaged: dict, run_json: dict | None) -> Archive:
    meta = dict(salvaged["meta"])
    if not _holds_run(meta) and run_json:
        meta = {k: v for k, v in run_json.items() if k not in _COMPUTED}
    if not _holds_run(meta):
        raise InputError(f"{run_dir}: nothing to rebuild the run from (no readable "
                         f"{ARCHIVE_FILE} and no run.json with its problem, seed and sizes)")
    arch = Archive.create(run_dir, meta)
    for row in salvaged["generations"]:
        arch._conn.execute("INSERT OR REPLACE INTO generations VALUES (?,?,?,?,?,?,?,?,?)",
                           tuple(row))
    if not salvaged["generations"]:
        _generations_from_csv(arch)
    return arch


def _generations_from_csv(arch: Archive) -> None:
    try:
        with open(arch.run_dir / "generations.csv", encoding="utf-8", newline="") as fh:
            rows = list(csv.DictReader(fh))
    except (OSError, UnicodeDecodeError, csv.Error):
        return
    for row in rows:
        try:
            gen = int(row["gen"])
            best = {k[5:]: (None if v == "" else float(v)) for k, v in row.items()
                    if k.startswith("best_")}
            hv = float(row["hypervolume"]) if row.get("hypervolume") else None
            arch.save_generation(gen, int(row["n_evals"]), int(row["n_new"]), hv, best, [],
                                 arch.state_path(gen).relative_to(arch.run_dir).as_posix())
        except (KeyError, ValueError, TypeError):
            continue


def _merge(arch: Archive, found: list, source: str, result: RepairResult) -> None:
    """Add the records of ``found`` that the archive lacks (under their own id if free)."""
    have = {r.design_hash for r in arch.all_records()}
    ids = {row[0] for row in arch._conn.execute("SELECT id FROM evaluations")}
    added = 0
    for rid, rec, created in sorted(found, key=lambda t: t[0]):
        if rec.design_hash in have:
            continue
        arch.add(rec)
        if rid not in ids:  # keep the design's name D<id>
            arch._conn.execute("UPDATE evaluations SET id = ?, created_at = ? WHERE "
                               "design_hash = ?", (rid, created or None, rec.design_hash))
        ids.add(rid)
        have.add(rec.design_hash)
        added += 1
    if added:
        result.rebuilt.append(f"{added} evaluations recovered from {source}")


def _check_states(arch: Archive, result: RepairResult) -> None:
    """Drop the generations after the newest intact state (damaged states moved aside)."""
    last = arch.last_complete_generation()
    intact, lost = 0, []
    for gen in range(last, 0, -1):
        path = arch.state_file(gen)
        if not path.is_file():
            lost.append(f"{path.name} missing")
            continue
        try:
            arch.read_state(gen)
        except Exception:  # noqa: BLE001 - a damaged pickle raises almost anything
            lost.append(f"{path.name} damaged, kept as {_aside(path).name}")
            continue
        intact = gen
        break
    if intact == last:
        return
    arch._conn.execute("DELETE FROM generations WHERE gen > ?", (intact,))
    what = lost[0] + (f" and {len(lost) - 1} older" if len(lost) > 1 else "")
    start = f"generation {intact}'s state" if intact else "the seed"
    result.rebuilt.append(f"{what}: --resume replays generations {intact + 1}-{last} "
                          f"from {start}")
    result.resume_from = intact


def _compare_outputs(run_dir: Path, arch: Archive, csv_note: str | None, n_csv: int,
                     result: RepairResult) -> None:
    n = len(arch)
    if csv_note or n_csv != n:
        why = csv_note or f"{n_csv} of {n} rows"
        result.rebuilt.append(f"evaluations.csv rewritten ({why})")
    for name in ("run.json", "pareto.csv", "generations.csv"):
        if not (run_dir / name).is_file():
            result.rebuilt.append(f"{name} rewritten (missing)")


def repair_run(run_dir: str | os.PathLike) -> RepairResult:
    """Rebuild what is damaged in ``run_dir`` from what survives; see the module docstring.

    Raises
    ------
    InputError
        If ``run_dir`` is no run directory, is locked by a live run, or nothing survives
        to rebuild the run from.
    """
    from optimizer.outputs import write_outputs
    from optimizer.scratch import sweep_scratch

    run_dir = Path(run_dir)
    if not run_dir.is_dir():
        raise InputError(f"RUN_DIR = {run_dir}: not a run directory (no such directory)")
    if not (is_run_dir(run_dir) or (run_dir / "run.json").exists()
            or (run_dir / "evaluations.csv").exists()):
        raise InputError(f"RUN_DIR = {run_dir}: not a run directory (no {ARCHIVE_FILE}, "
                         "run.json or evaluations.csv)")
    sweep_scratch()
    result = RepairResult(run_dir)
    with RunLock(run_dir, command="repair"):
        for name in (ARCHIVE_FILE, "run.json", "evaluations.csv", "pareto.csv",
                     "generations.csv"):
            if (run_dir / name).is_dir():
                result.rebuilt.append(f"{name} was a directory (moved to "
                                      f"{_aside(run_dir / name).name})")
        run_json = _read_json(run_dir / "run.json")
        arch, salvaged = _open_archive(run_dir, result)
        if arch is None:
            arch = _new_archive(run_dir, salvaged, run_json)
        with arch:
            problem = arch.meta().get("problem") or {}
            found, csv_note = _csv_records(run_dir / "evaluations.csv", problem)
            if salvaged:
                _merge(arch, salvaged["evaluations"], f"the damaged {ARCHIVE_FILE}", result)
            _merge(arch, found, "evaluations.csv", result)
            _check_states(arch, result)
            _compare_outputs(run_dir, arch, csv_note, len(found), result)
            if run_json is None and (run_dir / "run.json").exists():
                result.rebuilt.append("run.json rewritten (unreadable)")
            write_outputs(arch)
            result.n_evaluations = len(arch)
    return result
