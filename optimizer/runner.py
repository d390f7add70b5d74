"""Run a multi-objective optimisation of a :class:`~optimizer.spec.ProblemSpec`.

:func:`run_optimization` drives pymoo through its ask-and-tell interface
(:mod:`optimizer.pymoo_adapter`): the algorithm asks for a population, the runner
evaluates it (archive cache first, then one of :mod:`optimizer.backends`), hands
objective and constraint values back in submission order and tells the algorithm.
Everything a later report needs lands in the run directory (:mod:`optimizer.outputs`).

Determinism
    The algorithm runs in the main process only; workers never touch its random state.
    Results are gathered by index (submission order), so the same seed gives the same
    archive and Pareto front for any number of workers or engine, and for a resumed run.

Cache
    A design whose :func:`~optimizer.records.design_hash` is already archived is not
    evaluated again; within a generation, duplicates are evaluated once.

Resume
    After every generation the algorithm object is pickled atomically to
    ``state/gen_NNNN.pkl`` and then the generation row is committed.
    ``resume=RUN_DIR`` reopens the archive, unpickles the state of the last complete
    generation and continues to ``n_gen``; designs already archived (also those of an
    interrupted generation) are served from the archive. Seed, population size and the
    problem's variables/objectives/constraints must match the stored ones.

Bookkeeping
    ``wall_time_s`` in the run's metadata is booked after every generation (and every few
    seconds while one runs), as the stored time plus this session's: a run killed and
    resumed reports the sum of its sessions (up to the last booking before the kill).
    The hypervolume of a problem whose metadata has an ``hv_box`` is taken in the box
    fixed by the base design's objectives (:func:`optimizer.pareto.box_from_base`), stored
    as ``hv_reference`` (ideal, nadir and the raw reference point) in ``run.json``: the
    same for every run of the problem, whatever the run finds.

Outputs (written at the end, also after a resume)
    ``evaluations.csv``, ``pareto.csv``, ``generations.csv`` and ``run.json``; see
    :func:`optimizer.outputs.write_outputs`.
"""

from __future__ import annotations

import json
import os
import time
from dataclasses import dataclass, field
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from optimizer import pareto as _pareto
from optimizer.archive import Archive, is_run_dir
from optimizer.backends import ENGINES, make_backend, probe_scheduler, require_dask
from optimizer.outputs import TableCopy, versions, write_outputs
from optimizer.pymoo_adapter import (
    attach_screen,
    design_keys,
    designs_of,
    hashes_of,
    make_algorithm,
    setup_algorithm,
    tell,
)
from optimizer.records import EvaluationRecord, design_hash
from optimizer.runlock import RunLock
from optimizer.scratch import sweep_scratch
from optimizer.spec import ProblemSpec
from thermal_core.errors import ConfigError, InputError

__all__ = ["PRESETS", "RUN_FORMAT", "RunResult", "run_optimization"]

#: Population size and number of generations of each preset.
PRESETS: dict[str, dict[str, int]] = {
    "smoke": {"pop_size": 6, "n_gen": 2},
    "quick": {"pop_size": 16, "n_gen": 6},
    "default": {"pop_size": 40, "n_gen": 25},
    "full": {"pop_size": 100, "n_gen": 60},
}

RUN_FORMAT = "gearheat-run/1"


@dataclass
class RunResult:
    """What :func:`run_optimization` returns (all of it is also in ``run_dir``)."""

    run_dir: Path
    pareto: pd.DataFrame
    evaluations: pd.DataFrame
    generations: pd.DataFrame
    info: dict
    final_front_F: np.ndarray = field(repr=False)
    algorithm: Any = field(default=None, repr=False)

    @property
    def n_evaluations(self) -> int:
        return int(self.info["n_evaluations"])

    @property
    def n_failed(self) -> int:
        return int(self.info["n_failed"])


class _Clock:
    """Wall time of a run over all its sessions, booked into the archive's metadata."""

    #: Seconds between bookings while a generation runs.
    BOOK_EVERY_S = 5.0

    def __init__(self, arch: Archive, t_start: float):
        self.arch, self.t_start = arch, t_start
        self.stored = float(arch.meta().get("wall_time_s", 0.0))
        self.last = t_start

    def total(self) -> float:
        return self.stored + time.perf_counter() - self.t_start

    def book(self, force: bool = True) -> float:
        now = time.perf_counter()
        if force or now - self.last >= self.BOOK_EVERY_S:
            self.arch.set_meta("wall_time_s", self.total())
            self.last = now
        return self.total()


@dataclass(frozen=True)
class _Settings:
    """The resolved options of one run (after the preset, the stored run and the checks)."""

    pop_size: int
    n_gen: int
    seed: int
    workers: int
    scheduler: str | None
    engine: str
    start_method: str | None
    keep_states: int | None
    progress: bool
    clock: _Clock
    tables: TableCopy = field(default_factory=TableCopy)

    def backend(self, spec: ProblemSpec):
        return make_backend(spec, self.workers, self.scheduler, self.engine, self.start_method)


# --------------------------------------------------------------------------- the run
def run_optimization(
    spec: ProblemSpec,
    preset: str = "quick",
    pop_size: int | None = None,
    n_gen: int | None = None,
    seed: int | None = None,
    workers: int = 1,
    scheduler: str | None = None,
    out_dir: str | os.PathLike | None = None,
    resume: str | os.PathLike | None = None,
    progress: bool = True,
    *,
    engine: str = "process",
    hv_ref_point=None,
    keep_states: int | None = 2,
    start_method: str | None = None,
) -> RunResult:
    """Optimise ``spec`` with pymoo (ask-and-tell) and write a self-describing run directory.

    Parameters
    ----------
    spec : ProblemSpec
        The problem.
    preset : {"smoke", "quick", "default", "full"}
        Population size and generations (:data:`PRESETS`); ignored on resume.
    pop_size, n_gen : int, optional
        Override the preset. On resume ``n_gen`` may extend the run; ``pop_size`` must
        equal the stored one.
    seed : int, optional
        Seed of the algorithm's random generator (1 for a new run; the stored seed on
        resume, where a different value is an error).
    workers : int
        1 = in-process; > 1 = local process pool (or Dask workers with ``engine="dask"``).
    scheduler : str, optional
        Address of a dask.distributed scheduler (``"tcp://127.0.0.1:8786"``).
    out_dir : path, optional
        New run directory (default ``results/run_<timestamp>_<preset>``).
    resume : path, optional
        Run directory to continue.
    progress : bool
        Show a tqdm bar per generation (evaluations, feasible share, best objectives).
    engine : {"process", "dask"}
        Backend for ``workers > 1`` without a scheduler.
    hv_ref_point : sequence of float, optional
        Hypervolume reference point in raw objective units; default: normalised
        objectives (ideal/nadir of the first generation) and reference 1.1.
    keep_states : int or None
        Number of newest state files kept (None keeps all).
    start_method : str, optional
        Multiprocessing start method of the pool (default forkserver, else spawn).

    Returns
    -------
    RunResult
    """
    t_start = time.perf_counter()
    if not isinstance(spec, ProblemSpec):
        raise ConfigError("spec", type(spec).__name__, "must be a ProblemSpec")
    workers = _positive_int("workers", workers)
    _check_engine(engine, scheduler)
    if keep_states is not None:
        keep_states = _positive_int("keep_states", keep_states)

    sweep_scratch()  # pool scratch of killed runs
    arch, lock, created, (pop_size, n_gen, seed) = (
        _reopen_run(spec, Path(resume), pop_size, n_gen, seed) if resume is not None
        else _create_run(spec, preset, pop_size, n_gen, seed, out_dir, hv_ref_point))
    arch.set_meta("workers", workers)
    arch.set_meta("engine", "dask" if scheduler else (engine if workers > 1 else "inline"))
    settings = _Settings(pop_size, n_gen, seed, workers, scheduler, engine, start_method,
                         keep_states, progress, _Clock(arch, t_start))
    try:
        algorithm = _run_loop(spec, arch, settings)
        return _finish(spec, arch, algorithm, settings.clock)
    except InputError:  # e.g. no backend: a directory this call made holds nothing to keep
        _drop_if_empty(arch, created)
        raise
    finally:
        arch.close()
        lock.release()


def _drop_if_empty(arch: Archive, created: bool) -> None:
    if created and len(arch) == 0:
        arch.close()
        _remove_new_dir(arch.run_dir)


def _remove_new_dir(run_dir: Path) -> None:
    import shutil

    shutil.rmtree(run_dir, ignore_errors=True)


def _check_engine(engine: str, scheduler: str | None) -> None:
    """A known engine, and Dask installed when it is used (before a run directory is made)."""
    if engine not in ENGINES:
        raise ConfigError("engine", engine, f"one of {', '.join(ENGINES)}")
    if scheduler or engine == "dask":
        require_dask()
    if scheduler:
        probe_scheduler(scheduler)


def _reopen_run(spec: ProblemSpec, run_dir: Path, pop_size, n_gen, seed):
    """The archive and lock of a run to resume, and its population size, generations, seed."""
    if not is_run_dir(run_dir):
        raise InputError(f"resume = {run_dir}: not a run directory "
                         f"(no {run_dir / 'archive.sqlite'})")
    lock = RunLock(run_dir).acquire()
    try:
        arch, sizes = _reopen_archive(spec, run_dir, pop_size, n_gen, seed)
    except BaseException:
        lock.release()
        raise
    return arch, lock, False, sizes


def _reopen_archive(spec: ProblemSpec, run_dir: Path, pop_size, n_gen, seed):
    arch = Archive.open(run_dir)
    try:
        return arch, _resumed_sizes(spec, arch, pop_size, n_gen, seed)
    except BaseException:
        arch.close()
        raise


def _resumed_sizes(spec: ProblemSpec, arch: Archive, pop_size, n_gen, seed):
    meta = arch.meta()
    if not all(k in meta for k in ("problem", "pop_size", "seed", "n_gen")):
        raise InputError(f"resume: {arch.run_dir / 'archive.sqlite'} holds no run "
                         "(empty archive); start a new run with --out")
    _check_same_problem(spec, meta.get("problem", {}))
    if pop_size is not None and int(pop_size) != meta["pop_size"]:
        raise ConfigError("pop_size", pop_size, f"the run uses {meta['pop_size']}")
    if seed is not None and int(seed) != meta["seed"]:
        raise ConfigError("seed", seed, f"the run uses seed {meta['seed']}")
    pop_size, seed = int(meta["pop_size"]), int(meta["seed"])
    n_gen = _positive_int("n_gen", n_gen) if n_gen is not None else int(meta["n_gen"])
    arch.set_meta("n_gen", n_gen)
    arch.set_meta("n_resumes", int(meta.get("n_resumes", 0)) + 1)
    arch.set_meta("end_time", None)  # running again: the end comes with this session's end
    return pop_size, n_gen, seed


def _create_run(spec: ProblemSpec, preset, pop_size, n_gen, seed, out_dir, hv_ref_point):
    """A new run directory with its archive and metadata, and the run's sizes and seed."""
    if preset not in PRESETS:
        raise ConfigError("preset", preset, f"one of {', '.join(PRESETS)}")
    pop_size = _positive_int(
        "pop_size", pop_size if pop_size is not None else PRESETS[preset]["pop_size"]
    )
    n_gen = _positive_int("n_gen", n_gen if n_gen is not None else PRESETS[preset]["n_gen"])
    seed = 1 if seed is None else _seed(seed)
    run_dir = Path(out_dir) if out_dir is not None else _default_run_dir(preset)
    algo = make_algorithm(spec, pop_size)
    meta = {
        "format": RUN_FORMAT,
        "problem": spec.describe(),
        "seed": seed,
        "preset": preset,
        "pop_size": pop_size,
        "n_gen": n_gen,
        "algorithm": type(algo).__name__,
        "survival": type(algo.survival).__name__,
        "versions": versions(),
        "start_time": _now(),
        "wall_time_s": 0.0,
        "n_resumes": 0,
        "hv_ref_point": None if hv_ref_point is None else [float(v) for v in hv_ref_point],
    }
    created = not run_dir.exists()
    run_dir.mkdir(parents=True, exist_ok=True)
    lock = RunLock(run_dir).acquire()
    try:
        arch = Archive.create(run_dir, meta)
    except BaseException:
        lock.release()
        if created:
            _remove_new_dir(run_dir)
        raise
    return arch, lock, created, (pop_size, n_gen, seed)


def _finish(spec: ProblemSpec, arch: Archive, algorithm, clock: _Clock) -> RunResult:
    """Book the wall time, write the outputs and gather the :class:`RunResult`."""
    run_dir = arch.run_dir
    clock.book()
    arch.set_meta("end_time", _now())
    info = write_outputs(arch)
    opt = algorithm.opt if algorithm is not None else None
    front = (
        np.asarray(opt.get("F"), dtype=float)
        if opt is not None and len(opt)
        else np.empty((0, len(spec.objectives)))
    )
    return RunResult(
        run_dir=run_dir,
        pareto=pd.read_csv(run_dir / "pareto.csv"),
        evaluations=pd.read_csv(run_dir / "evaluations.csv"),
        generations=pd.read_csv(run_dir / "generations.csv"),
        info=info,
        final_front_F=front,
        algorithm=algorithm,
    )


# --------------------------------------------------------------------------- the loop
def _run_loop(spec: ProblemSpec, arch: Archive, s: _Settings):
    """Evaluate the base design, then run the generations after the last complete one."""
    last = arch.last_complete_generation()
    cache: dict[str, EvaluationRecord] = {r.design_hash: r for r in arch.all_records()}
    if last >= 1:
        algorithm, last = _newest_intact_state(arch, last)
        attach_screen(algorithm, spec)
    else:
        algorithm = setup_algorithm(spec, s.pop_size, s.seed)
    front = _FrontTracker(spec, arch)
    front.add(
        [r for r in cache.values() if r.generation is not None and r.generation <= last]
    )
    key_hash: dict = {}  # exact design key -> hash, to name the survivors cheaply
    backend = None
    try:
        base = spec.base_design
        if base is not None and design_hash(base) not in cache:
            backend = _backend(spec, s, algorithm)
            _evaluate_batch([base], 0, cache, arch, backend, None, s.clock)
            if last == 0:
                front.add([cache[design_hash(base)]])
        if base is not None:
            front.fix_box(spec, cache.get(design_hash(base)))
        for gen in range(last + 1, s.n_gen + 1):
            if backend is None:
                backend = _backend(spec, s, algorithm)
            _run_generation(spec, algorithm, gen, s, cache, arch, backend, front, key_hash)
    finally:
        if backend is not None:
            backend.close()
    return algorithm


def _backend(spec: ProblemSpec, s: _Settings, algorithm):
    """The run's backend; the algorithm's screener (if any) screens on its workers."""
    backend, screener = s.backend(spec), getattr(algorithm, "screener", None)
    if screener is not None and spec.screen is not None:
        screener.mapper, screener.bounded_mapper = backend.screen, backend.screen_bounded
    return backend


def _newest_intact_state(arch: Archive, last: int):
    """The algorithm of the newest readable state file and its generation.

    A damaged (or missing) newest state falls back to the one before (the generations after
    it are asked again and served from the archive), with a one-line warning on stderr.
    """
    import sys

    newest, why = arch.state_file(last), None
    for gen in range(last, 0, -1):
        path = arch.state_file(gen)
        if not path.is_file():
            why = why or "missing"
            continue
        try:
            algorithm = arch.read_state(gen)
        except Exception as exc:  # a damaged pickle raises almost anything
            text = " ".join(str(exc).split())  # one line: pickle's messages hold newlines
            why = why or f"damaged ({type(exc).__name__}: {text[:80]})"
            continue
        if gen != last:
            print(f"gearheat: warning: {newest}: {why}; resuming from the state of "
                  f"generation {gen}", file=sys.stderr)
        return algorithm, gen
    raise InputError(f"{newest}: {why}, and no older intact state to resume from "
                     f"(gearheat repair {arch.run_dir} replays the run from its seed)")


def _run_generation(spec, algorithm, gen, s: _Settings, cache, arch, backend, front, key_hash):
    """Ask, evaluate, tell, then store the generation's state and row."""
    pop = algorithm.ask()
    designs = designs_of(spec, pop.get("X"))
    bar = _progress_bar(s.progress, gen, s.n_gen, len(designs))
    try:
        records, n_new = _evaluate_batch(designs, gen, cache, arch, backend, bar, s.clock)
        keys = design_keys(spec, pop.get("X"))
        key_hash.update(zip(keys, (r.design_hash for r in records), strict=True))
        tell(spec, algorithm, pop, records)

        front.add({r.design_hash: r for r in records if r.generation == gen}.values())
        hv, best = front.hypervolume(), front.best()
        survivors = hashes_of(spec, algorithm.pop.get("X"), key_hash)
        state_file = arch.write_state(gen, algorithm)
        arch.save_generation(gen, len(records), n_new, hv, best, survivors, state_file)
        arch.prune_states(s.keep_states)
        s.clock.book()
        s.tables.after_generation(arch)  # evaluations.csv: a copy of the archive for repair
        feas = sum(r.feasible for r in records) / max(len(records), 1)
        _postfix(bar, feas, best)
    finally:
        if bar is not None:
            bar.close()


def _evaluate_batch(designs, gen, cache, arch, backend, bar, clock=None):
    """Records of ``designs`` in their order: archive first, each new hash evaluated once."""
    hashes = [design_hash(d) for d in designs]
    first: dict[str, int] = {}
    for i, h in enumerate(hashes):
        if h not in cache and h not in first:
            first[h] = i
    n_cached = len(designs) - len(first)
    if bar is not None and n_cached:
        bar.update(n_cached)
    counts = {h: hashes.count(h) for h in first}
    for _, rec in backend.run([(i, designs[i], h) for h, i in first.items()]):
        rec.generation = gen
        arch.add(rec)
        cache[rec.design_hash] = rec
        if clock is not None:
            clock.book(force=False)
        if bar is not None:
            bar.update(counts[rec.design_hash])
    return [cache[h] for h in hashes], len(first)


class _FrontTracker:
    """Feasible non-dominated objective vectors of the archive, grown generation by gen.

    Holds the hypervolume reference of the run too: the raw reference point or the
    normalisation bounds fixed at the first front (stored in the run's metadata).
    """

    def __init__(self, spec: ProblemSpec, arch: Archive):
        meta = arch.meta()
        self.objectives = spec.objectives
        self.arch = arch
        self.ref_raw = meta.get("hv_ref_point")
        self.hv_bounds = meta.get("hv_reference") or meta.get("hv_bounds")
        self.F = np.empty((0, len(spec.objectives)))

    def fix_box(self, spec: ProblemSpec, base: EvaluationRecord | None) -> None:
        """Fix the hypervolume box from the base design (problems with an ``hv_box``)."""
        rule = spec.metadata.get("hv_box")
        if self.ref_raw is not None or self.hv_bounds is not None or not rule:
            return
        if base is None or not base.ok:
            return
        ideal, nadir = _pareto.box_from_base(rule, spec.objectives, base.objectives)
        ref = ideal + _pareto.NORMALISED_REFERENCE * (nadir - ideal)
        self.hv_bounds = {"ideal": ideal.tolist(), "nadir": nadir.tolist(),
                          "ref_point": ref.tolist(),
                          "normalised_ref": _pareto.NORMALISED_REFERENCE,
                          "objectives": list(spec.objectives), "rule": rule,
                          "base_objectives": [base.objectives[n] for n in spec.objectives]}
        self.arch.set_meta("hv_reference", self.hv_bounds)

    def add(self, records) -> None:
        """Add the feasible records' objective vectors and keep the non-dominated ones."""
        rows = [[r.objectives[n] for n in self.objectives] for r in records if r.feasible]
        F = np.array(rows, dtype=float).reshape(-1, len(self.objectives))
        if len(F):
            allF = np.vstack([self.F, F])
            self.F = allF[_pareto.non_dominated_mask(allF)]

    def best(self) -> dict:
        """Best value of each objective on the front (None while it is empty)."""
        return {
            n: (float(self.F[:, j].min()) if len(self.F) else None)
            for j, n in enumerate(self.objectives)
        }

    def hypervolume(self) -> float | None:
        """Hypervolume of the front; fixes the normalisation bounds at the first front."""
        if self.ref_raw is None and self.hv_bounds is None and len(self.F):
            ideal, nadir = _pareto.reference_bounds(self.F)
            self.hv_bounds = {"ideal": ideal.tolist(), "nadir": nadir.tolist()}
            self.arch.set_meta("hv_bounds", self.hv_bounds)
        if len(self.F) == 0:
            return 0.0
        if self.ref_raw is not None:
            return _pareto.hypervolume(self.F, ref_point=self.ref_raw)
        if self.hv_bounds is None:
            return None
        return _pareto.hypervolume(
            self.F, ideal=self.hv_bounds["ideal"], nadir=self.hv_bounds["nadir"]
        )


# --------------------------------------------------------------------------- helpers
def _progress_bar(progress: bool, gen: int, n_gen: int, total: int):
    if not progress:
        return None
    from tqdm.auto import tqdm

    tqdm.monitor_interval = 0  # no monitor thread: the report may fork (optimizer.report)
    # shown only when stderr is a terminal (disable=None), always in a notebook
    return tqdm(total=total, desc=f"gen {gen}/{n_gen}", unit="eval", leave=True, dynamic_ncols=True,
                disable=None if "notebook" not in tqdm.__module__ else False)


def _postfix(bar, feasible_share: float, best: dict) -> None:
    if bar is None:
        return
    shown = {"feasible": f"{100 * feasible_share:.0f}%"}
    shown.update({f"best {k}": ("-" if v is None else f"{v:.4g}") for k, v in best.items()})
    bar.set_postfix(shown, refresh=True)


def _now() -> str:
    return datetime.now(UTC).isoformat(timespec="seconds")


def _default_run_dir(preset: str) -> Path:
    stamp = datetime.now().strftime("%Y%m%d_%H%M%S")
    base = Path("results") / f"run_{stamp}_{preset}"
    path, k = base, 1
    while path.exists():
        k += 1
        path = base.with_name(f"{base.name}_{k}")
    return path


def _positive_int(key: str, value) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 1:
        raise ConfigError(key, value, "must be an integer >= 1")
    return int(value)


def _seed(value) -> int:
    if (isinstance(value, bool) or not isinstance(value, (int, np.integer))
            or not 0 <= value <= 2 ** 32 - 1):
        raise ConfigError("seed", value, f"must be an integer in 0 .. {2 ** 32 - 1}")
    return int(value)


def _check_same_problem(spec: ProblemSpec, stored: dict) -> None:
    now = spec.describe()
    for key in ("variables", "objectives", "constraints"):
        if json.loads(json.dumps(now[key])) != stored.get(key):
            raise ConfigError(
                f"resume.problem.{key}",
                _names(now[key]),
                f"must equal the stored problem of the run directory ({_names(stored.get(key))})",
            )


def _names(entries) -> str:
    """A short listing of variables / objectives / constraints (names, at most ~80 chars)."""
    names = [e.get("name", "?") if isinstance(e, dict) else str(e) for e in entries or []]
    text = ", ".join(names)
    return f"{len(names)}: {text if len(text) <= 80 else text[:77] + '...'}"
