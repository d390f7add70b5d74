"""Benchmark: evaluations per second of the design study, 1 and 2 workers side by side.

Runs the GA of ``gearheat optimize`` (base ``vw_id3`` over the WLTC, screened formulation)
twice with the same seed, in-process (1 worker) and on a process pool of 2 workers, and
prints evaluations per second of each and their ratio. Before that it measures the
first-design latency of a fresh pool worker: from making a 1-worker pool to the first
design's record, and the worker's own evaluation time of its first and second design (a
worker loads the compiled solver at start, :func:`thermal_core.solver.warm.warm_kernels`,
so its first design should cost what its second does). Each run also reports the peak of
the resident memory of all its processes together (the run, the forkserver and the workers:
the sum of their proportional set sizes, shared pages counted once, sampled every 0.2 s from
``/proc``; Linux only, else not shown). The rates are also given from the end of the first
generation on, without the run's start, the pool's start and the first population's
screening, beside the ceiling of this machine: two independent processes evaluating the base
design side by side, over one alone.

Run: ``python studies/bench_optimize.py [--pop N] [--gens N] [--quick] [--out DIR]``.
"""

from __future__ import annotations

import argparse
import json
import os
import tempfile
import threading
import time
from pathlib import Path

import pandas as pd

from optimizer.backends import make_backend
from optimizer.gearbox.problem import GearboxProblemOptions, gearbox_problem
from optimizer.records import design_hash
from optimizer.runner import run_optimization


def fresh_worker(spec) -> dict:
    """Pool start to the first record, and the worker's times of its first two designs [s]."""
    design = dict(spec.base_design)
    t0 = time.perf_counter()
    pool = make_backend(spec, 2, None, "process", None)
    try:
        first = next(iter(pool.run([(0, design, design_hash(design))])))[1]
        t1 = time.perf_counter()
        second = next(iter(pool.run([(1, design, design_hash(design))])))[1]
    finally:
        pool.close()
    return {"pool_to_first_record_s": t1 - t0, "first_eval_s": first.eval_time_s,
            "second_eval_s": second.eval_time_s}


def _timed_evaluations(spec, k: int) -> float:
    """Wall time of ``k`` evaluations of the base design in this process [s] (after one)."""
    spec.evaluate(dict(spec.base_design))
    t0 = time.perf_counter()
    for _ in range(k):
        spec.evaluate(dict(spec.base_design))
    return time.perf_counter() - t0


def machine_ceiling(spec, k: int, repeats: int = 1) -> float:
    """Evaluations per second of two independent processes side by side over one alone:
    what two workers can reach on this machine at best (shared cores, caches and memory
    bandwidth), without the optimiser's own costs. Each process runs ``k`` evaluations of
    the base design with one BLAS thread; one process alone and the pair take turns
    ``repeats`` times and the best time of each process is taken (one slow reading of the
    single process alone would otherwise put the ratio above 2 on a shared machine)."""
    import multiprocessing

    from optimizer.worker_env import single_thread_workers

    single_thread_workers()
    ctx = multiprocessing.get_context(  # the run's forkserver, if any: preloaded
        "forkserver" if "forkserver" in multiprocessing.get_all_start_methods() else "spawn")
    t1, ts = float("inf"), [float("inf")] * 2
    with ctx.Pool(1) as one, ctx.Pool(2) as two:
        for _ in range(repeats):
            t1 = min(t1, one.apply(_timed_evaluations, (spec, k)))
            pair = two.starmap(_timed_evaluations, [(spec, k), (spec, k)])
            ts = [min(a, b) for a, b in zip(ts, pair, strict=True)]
    return sum(k / t for t in ts) / (k / t1)


def _rss_kib(pid: int) -> int:
    """Proportional resident memory of a process [KiB]: its own pages plus its share of the
    pages it shares (a forked worker's copy-on-write pages are counted once over all), from
    ``/proc/PID/smaps_rollup``; 0 when unreadable."""
    try:
        with open(f"/proc/{pid}/smaps_rollup") as fh:
            return next((int(line.split()[1]) for line in fh if line.startswith("Pss:")), 0)
    except (OSError, ValueError):
        return 0


def _descendants(root: int) -> list[int]:
    """``root`` and every process below it (from the parent PIDs in ``/proc``)."""
    parent = {}
    for d in os.listdir("/proc"):
        if d.isdigit():
            try:
                with open(f"/proc/{d}/stat") as fh:
                    parent[int(d)] = int(fh.read().rsplit(")", 1)[1].split()[1])
            except (OSError, ValueError, IndexError):
                continue
    out, todo = [], [root]
    while todo:
        p = todo.pop()
        out.append(p)
        todo.extend(c for c, pp in parent.items() if pp == p)
    return out


class ResidentPeak:
    """Peak of the summed proportional resident memory of this process and its descendants
    [MiB]."""

    def __init__(self, every_s: float = 0.2):
        self.every_s, self.peak_mib = every_s, None
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._sample, daemon=True)

    def _sample(self) -> None:
        while not self._stop.is_set():
            total = sum(_rss_kib(p) for p in _descendants(os.getpid())) / 1024.0
            self.peak_mib = max(self.peak_mib or 0.0, total)
            self._stop.wait(self.every_s)

    def __enter__(self) -> ResidentPeak:
        if os.path.isdir("/proc/self"):
            self._thread.start()
        return self

    def __exit__(self, *exc) -> None:
        self._stop.set()
        if self._thread.is_alive():
            self._thread.join()


def run(spec, workers: int, pop: int, gens: int, root: Path) -> dict:
    t0 = time.perf_counter()
    with ResidentPeak() as mem:
        res = run_optimization(spec, pop_size=pop, n_gen=gens, seed=1, workers=workers,
                               out_dir=root / f"w{workers}", progress=False)
    wall = time.perf_counter() - t0
    n = res.n_evaluations
    return {"workers": workers, "evaluations": n, "wall_s": wall, "per_s": n / wall,
            "steady_per_s": steady_rate(res.generations),
            "peak_resident_MiB": mem.peak_mib}


def steady_rate(generations) -> float:
    """New evaluations per second from the end of the first generation to the end of the
    last (the start of a run, a pool's start and the first population's screening left
    out); NaN with fewer than two generations."""
    g = generations.sort_values("gen")
    if len(g) < 2:
        return float("nan")
    t = pd.to_datetime(g["created_at"])
    dt = (t.iloc[-1] - t.iloc[0]).total_seconds()
    return float(g["n_new"].iloc[1:].sum() / dt) if dt > 0 else float("nan")


def _mem(row: dict) -> str:
    peak = row["peak_resident_MiB"]
    return "" if peak is None else f" (peak resident, all processes, {peak:.0f} MiB)"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--pop", type=int, default=16)
    ap.add_argument("--gens", type=int, default=4)
    ap.add_argument("--quick", action="store_true", help="population 4, 1 generation")
    ap.add_argument("--out", type=Path, default=None, help="write bench_optimize.json here")
    a = ap.parse_args(argv)
    pop, gens = (4, 1) if a.quick else (a.pop, a.gens)
    spec = gearbox_problem(GearboxProblemOptions())
    fw = fresh_worker(spec)
    print(f"fresh pool worker: pool start to first record {fw['pool_to_first_record_s']:.2f} s;"
          f" the worker's first design {fw['first_eval_s']:.2f} s, second "
          f"{fw['second_eval_s']:.2f} s")
    with tempfile.TemporaryDirectory() as tmp:
        rows = [run(spec, w, pop, gens, Path(tmp)) for w in (1, 2)]
    one, two = rows
    print(f"GA pop {pop} x {gens} generations: "
          + " | ".join(f"{r['workers']} worker{'s' if r['workers'] > 1 else ''}: "
                       f"{r['evaluations']} evaluations in {r['wall_s']:.1f} s = "
                       f"{r['per_s']:.2f} /s" + _mem(r) for r in rows)
          + f" | 2 workers / 1 worker = {two['per_s'] / one['per_s']:.2f}x")
    k, repeats = (1, 1) if a.quick else (10, 3)
    print(f"two independent processes, {k} base-design evaluations each, over one alone "
          f"(best of {repeats}): {machine_ceiling(spec, k, repeats):.2f}x (the most two "
          "workers can reach here"
          + ("; --quick: one evaluation each, a smoke test only)" if a.quick else ")"))
    if gens > 1:
        print(f"after the first generation: 1 worker {one['steady_per_s']:.2f} /s, 2 workers "
              f"{two['steady_per_s']:.2f} /s = {two['steady_per_s'] / one['steady_per_s']:.2f}x")
    if a.out:
        a.out.mkdir(parents=True, exist_ok=True)
        (a.out / "bench_optimize.json").write_text(
            json.dumps({"fresh_worker": fw, "runs": rows}, indent=2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
