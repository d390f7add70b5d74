"""Where designs are evaluated: in-process, a local process pool, or Dask.

Every backend has ``run(jobs)``, yielding ``(index, EvaluationRecord)`` for jobs
``(index, design, hash)`` in the order they finish, and ``close()``. The runner gathers
the records by index, so the archive never depends on the backend.

``workers=1``: in-process. ``workers>1``: a ``ProcessPoolExecutor`` with the
``forkserver`` start method (``spawn`` where forkserver does not exist). ``fork`` is
avoided on purpose: it copies a parent that may hold threads (numba/OpenMP/TBB pools,
tqdm's monitor, Dask's event loop) and an open SQLite connection, which can deadlock or
corrupt the child; forkserver forks each worker from a clean, single-threaded server.
Each worker receives ``spec.evaluate`` once (pool initializer), tasks carry only the
design. Every worker runs one native compute thread (:mod:`optimizer.worker_env`: BLAS and
OpenMP thread counts of 1 unless set) and loads the compiled solver kernels in its initializer
(:func:`thermal_core.solver.warm.warm_kernels`) and the pool starts all its workers when it
is made, so they load while the run sets up and no design waits for numba; the pool lives
until the run ends (one pool for all generations). ``scheduler="tcp://host:port"`` sends
the evaluations to an existing ``dask.distributed`` scheduler; ``engine="dask"`` without a
scheduler starts a ``LocalCluster(n_workers=workers, threads_per_worker=1, processes=True)``.

Failures
    Exceptions of ``evaluate`` are caught in the worker
    (:func:`~optimizer.records.evaluate_design`). A worker process that dies (segfault,
    ``os._exit``) breaks the process pool: the designs of the broken pool are run again
    one at a time in a fresh pool, so only the design that kills its worker is recorded
    as failed. Under Dask a task whose workers keep dying is recorded as failed.
    In-process (``workers=1``) a crash of the interpreter ends the run; ``resume``
    continues it.

Orphans
    A pool worker watches the process that started the run: when it is gone (killed with
    ``kill -9``, so that it could not shut its pool down), the worker ends itself within
    :data:`WATCH_INTERVAL_S`, also in the middle of an evaluation.
"""

from __future__ import annotations

import contextlib
import math
import multiprocessing
import os
import threading
import time
from collections.abc import Iterator
from concurrent.futures import ProcessPoolExecutor, as_completed

from optimizer.records import STATUS_FAILED, EvaluationRecord, evaluate_design, format_error
from optimizer.scratch import PoolScratch, remove_parent_scratch
from optimizer.screening import bounded_violation, screen_violation
from optimizer.spec import ProblemSpec
from optimizer.worker_env import single_thread_workers
from thermal_core.errors import ConfigError, InputError
from thermal_core.solver.warm import warm_kernels

__all__ = ["ENGINES", "DASK_EXTRA", "make_backend", "require_dask", "probe_scheduler"]

#: Backends for ``workers > 1`` without a scheduler.
ENGINES = ("process", "dask")

_WORKER: tuple | None = None

#: The scratch directory of a forkserver started ahead by :func:`pool_started_early`,
#: until the run's process pool takes it.
_EARLY: PoolScratch | None = None

#: Modules the forkserver imports once, so that every worker forked from it starts with
#: them (numpy, scipy, numba and the simulation: about a second less per worker).
FORKSERVER_PRELOAD = ("__main__", "thermal_core.simulation", "thermal_core.solver.warm")

#: How long a connection to a ``--scheduler`` may take before the run gives up [s].
SCHEDULER_TIMEOUT_S = 5.0

#: How long the TCP connection to a ``--scheduler`` may take before the run gives up [s]
#: (checked before a run directory is made, :func:`probe_scheduler`).
CONNECT_TIMEOUT_S = 2.0

#: How often a pool worker checks that the run's process is still alive [s].
WATCH_INTERVAL_S = 0.5


@contextlib.contextmanager
def pool_started_early(workers: int | None, engine: str = "process",
                       scheduler: str | None = None):
    """Start the forkserver of a run's process pool now, around the run's set-up.

    The forkserver imports :data:`FORKSERVER_PRELOAD` (the simulation, numba: about 1.5 s)
    when it starts; started here, before the problem is built, it does so while the run
    builds its problem instead of when the pool is made (``gearheat optimize``: the pool
    was made 1.6 s after its set-up). Only for a local process pool of ``workers`` > 1 where
    the forkserver exists; the workers' one-thread settings are made first, since every
    worker forks from the server with its environment. The first pool made inside takes
    the server's scratch directory (:class:`_Pool`); a server no pool took is stopped on
    exit.
    """
    global _EARLY
    if (scheduler or engine != "process" or workers is None or workers <= 1
            or "forkserver" not in multiprocessing.get_all_start_methods()):
        yield
        return
    from multiprocessing import forkserver

    single_thread_workers()
    multiprocessing.get_context("forkserver").set_forkserver_preload(list(FORKSERVER_PRELOAD))
    scratch = PoolScratch()  # the server's socket lives in it (removed with it)
    _EARLY = scratch
    failed = True  # the run stopped with an error before its pool: kill, do not wait
    try:
        forkserver.ensure_running()
        yield
        failed = False
    finally:
        if _EARLY is scratch:  # no pool took it
            _EARLY = None
            scratch.close(kill=failed)


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # exists, owned by someone else (pid reused): treat as gone
        return False
    return True


def _watch_parent(run_pid: int, ppid: int) -> None:
    """End this worker when the run's process dies (or this worker is re-parented)."""
    while True:
        time.sleep(WATCH_INTERVAL_S)
        if os.getppid() != ppid or not _alive(run_pid):
            # the run (or the forkserver, which ends with it) was killed: its pool's scratch
            # is left to us; the run may still be an unreaped zombie here
            remove_parent_scratch()
            os._exit(0)


def _init_worker(evaluate, objectives, constraints, run_pid: int | None = None,
                 screen=None) -> None:
    global _WORKER
    _WORKER = (evaluate, tuple(objectives), tuple(constraints), screen)
    if run_pid is not None:
        threading.Thread(target=_watch_parent, args=(run_pid, os.getppid()),
                         name="gearheat-orphan-watch", daemon=True).start()
    import thermal_core.simulation  # noqa: F401 - its imports (scipy.interpolate) load now

    warm_kernels()


def _started() -> int:
    """A no-op task: submitting one per worker makes the pool start every worker now."""
    return os.getpid()


def _pool_task(design: dict, h: str) -> EvaluationRecord:
    evaluate, objectives, constraints, _ = _WORKER
    return evaluate_design(evaluate, design, objectives, constraints, h)


def _pool_screen(designs: list[dict]) -> list[float]:
    """Screen violations of a chunk of designs in a pool worker."""
    screen = _WORKER[3]
    return [screen_violation(screen, d) for d in designs]


def _pool_screen_bounded(designs: list[dict]) -> list[tuple[float, bool]]:
    """:func:`~optimizer.screening.bounded_violation` of a chunk of designs in a pool worker."""
    screen = _WORKER[3]
    return [bounded_violation(screen, d) for d in designs]


def _chunks(items: list, k: int) -> list[list]:
    """``items`` in ``k`` consecutive chunks of (nearly) equal length (none empty)."""
    k = max(1, min(k, len(items)))
    size, extra = divmod(len(items), k)
    out, a = [], 0
    for j in range(k):
        b = a + size + (j < extra)
        out.append(items[a:b])
        a = b
    return out


def _picklable(obj) -> bool:
    """Whether ``obj`` can be sent to a pool worker (a screen defined as a lambda or a local
    function cannot; it is then run in the run's process)."""
    import pickle

    try:
        pickle.dumps(obj)
    except Exception:  # PicklingError, AttributeError, TypeError: not sendable
        return False
    return True


def _screen_here(spec: ProblemSpec, designs: list[dict]) -> list[float]:
    return [screen_violation(spec.screen, d) for d in designs]


def _screen_bounded_here(spec: ProblemSpec, designs: list[dict]) -> list[tuple[float, bool]]:
    return [bounded_violation(spec.screen, d) for d in designs]


def _crash_record(
    spec: ProblemSpec, design: dict, h: str, exc: BaseException, worker: str
) -> EvaluationRecord:
    return EvaluationRecord(
        design_hash=h,
        design=dict(design),
        objectives={n: math.nan for n in spec.objectives},
        constraints={n: math.nan for n in spec.constraints},
        extra={},
        status=STATUS_FAILED,
        error=format_error(exc) + " (the worker running it died)",
        eval_time_s=0.0,
        worker=worker,
    )


class _InProcess:
    """Evaluations one after the other in this process (``workers=1``)."""

    def __init__(self, spec: ProblemSpec):
        self.spec = spec

    def run(self, jobs) -> Iterator[tuple[int, EvaluationRecord]]:
        s = self.spec
        for i, design, h in jobs:
            yield i, evaluate_design(s.evaluate, design, s.objectives, s.constraints, h)

    def screen(self, designs: list[dict]) -> list[float]:
        """Screen violations of ``designs``, in their order (here, one after the other)."""
        return _screen_here(self.spec, designs)

    def screen_bounded(self, designs: list[dict]) -> list[tuple[float, bool]]:
        """:func:`~optimizer.screening.bounded_violation` of ``designs``, in their order."""
        return _screen_bounded_here(self.spec, designs)

    def close(self) -> None:
        pass


class _Pool:
    """A local ``ProcessPoolExecutor`` whose workers hold ``spec.evaluate``."""

    def __init__(self, spec: ProblemSpec, workers: int, start_method: str | None):
        self.spec, self.workers = spec, workers
        self.screen_sendable = spec.screen is not None and _picklable(spec.screen)
        methods = multiprocessing.get_all_start_methods()
        if start_method is None:
            start_method = "forkserver" if "forkserver" in methods else "spawn"
        if start_method not in methods:
            raise ConfigError("start_method", start_method, f"one of {', '.join(methods)}")
        self.ctx = multiprocessing.get_context(start_method)
        if start_method == "forkserver":  # workers fork with the simulation imported
            self.ctx.set_forkserver_preload(list(FORKSERVER_PRELOAD))
        global _EARLY
        if start_method == "forkserver" and _EARLY is not None:  # its server runs already
            self.scratch, _EARLY = _EARLY, None
        else:
            self.scratch = PoolScratch()  # multiprocessing's temp dir (no pymp-* left behind)
        single_thread_workers()  # one BLAS/OpenMP thread per worker (optimizer.worker_env)
        try:
            self.pool = self._new_pool()
        except BaseException:
            self.scratch.close()
            raise

    def _new_pool(self) -> ProcessPoolExecutor:
        s = self.spec
        pool = ProcessPoolExecutor(
            max_workers=self.workers,
            mp_context=self.ctx,
            initializer=_init_worker,
            initargs=(s.evaluate, s.objectives, s.constraints, os.getpid(),
                      s.screen if self.screen_sendable else None),
        )
        for _ in range(self.workers):  # start (and warm) every worker now, not on demand
            pool.submit(_started)
        return pool

    def run(self, jobs) -> Iterator[tuple[int, EvaluationRecord]]:
        """Yield records as they finish; designs caught in a dead pool are retried alone.

        When a worker dies (segfault, ``os._exit``), every unfinished task of the pool fails
        with ``BrokenProcessPool`` (and submitting to the dying pool may fail with other
        errors). Those designs are run again one at a time in a fresh pool, so only the
        design that kills its worker is recorded as failed, and the archive does not
        depend on which tasks happened to share the pool.
        """
        futs, victims = {}, []
        for i, d, h in jobs:
            try:
                futs[self.pool.submit(_pool_task, d, h)] = (i, d, h)
            except Exception:  # the pool broke while the batch was being submitted
                victims.append((i, d, h))
        for fut in as_completed(futs):
            try:
                rec = fut.result()
            except Exception:  # BrokenProcessPool: this task shared a pool with a crash
                victims.append(futs[fut])
                continue
            yield futs[fut][0], rec
        if victims:
            self._restart()
        for i, d, h in sorted(victims, key=lambda job: job[0]):
            try:
                rec = self.pool.submit(_pool_task, d, h).result()
            except Exception as exc:  # alone in its pool: this design kills its worker
                rec = _crash_record(self.spec, d, h, exc, "process-pool")
                self._restart()
            yield i, rec

    def screen(self, designs: list[dict]) -> list[float]:
        """Screen violations of ``designs`` in their order, one chunk per worker.

        The sampling and mating of a screened study ask for many candidates per generation
        (most fail a cheap check): screened here, one after the other, they would leave the
        workers idle while the run screens. A pool that breaks while screening is made anew
        and the designs are screened in this process.
        """
        return self._screens(_pool_screen, _screen_here, designs)

    def screen_bounded(self, designs: list[dict]) -> list[tuple[float, bool]]:
        """:func:`~optimizer.screening.bounded_violation` of ``designs`` in their order, one
        chunk per worker (as :meth:`screen`)."""
        return self._screens(_pool_screen_bounded, _screen_bounded_here, designs)

    def _screens(self, task, here, designs: list[dict]) -> list:
        """``task`` over the chunks of ``designs`` on the workers, or ``here`` in this
        process when the screen cannot be sent or the pool breaks."""
        if not self.screen_sendable:  # a screen the workers cannot receive
            return here(self.spec, designs)
        try:
            parts = list(self.pool.map(task, _chunks(designs, self.workers)))
        except Exception:  # BrokenProcessPool: the screens are pure, do them here
            self._restart()
            return here(self.spec, designs)
        return [v for part in parts for v in part]

    def _restart(self) -> None:
        self._kill_workers()
        self.pool.shutdown(wait=True, cancel_futures=True)
        self.pool = self._new_pool()

    def _kill_workers(self) -> None:
        # A broken executor joins its remaining workers; make sure none is left to wait for.
        for proc in list((getattr(self.pool, "_processes", None) or {}).values()):
            if proc.is_alive():
                proc.kill()

    def close(self) -> None:
        try:
            if getattr(self.pool, "_broken", False):
                self._kill_workers()
            self.pool.shutdown(wait=True, cancel_futures=True)
        finally:
            self.scratch.close()


#: The optional dependencies of the Dask backend (``pip install 'gearheat[dask]'``).
DASK_EXTRA = "gearheat[dask]"


def require_dask() -> None:
    """Raise a one-line :class:`InputError` naming the extra when Dask is not installed."""
    try:
        import distributed  # noqa: F401
    except ImportError:
        raise InputError(f"--dask / --scheduler: the Dask backend is not installed "
                         f"(pip install '{DASK_EXTRA}')") from None


def probe_scheduler(address: str) -> None:
    """Fail fast, in one line, when nothing accepts a TCP connection at ``address``.

    ``tcp://HOST:PORT``, ``tls://HOST:PORT`` and ``HOST:PORT`` (Dask's default port 8786
    without one) are probed with a plain connection of at most :data:`CONNECT_TIMEOUT_S`;
    over ``tcp`` a Dask scheduler greets at once, and one that keeps silent is refused too
    (Dask's own client would wait for it forever). Other protocols are left to Dask.
    """
    import socket
    from urllib.parse import urlsplit

    text = str(address).strip()
    try:
        url = urlsplit(text if "://" in text else f"tcp://{text}")
        if url.scheme not in ("tcp", "tls"):
            return
        host, port = url.hostname, url.port or 8786
    except ValueError:  # an unclosed [IPv6 bracket, a port outside 0-65535
        host = None
    if not host:
        raise InputError(f"--scheduler = {address!r}: an address tcp://HOST:PORT "
                         "(port 1-65535)")
    try:
        with socket.create_connection((host, port), timeout=CONNECT_TIMEOUT_S) as conn:
            greeting = conn.recv(1) if url.scheme == "tcp" else b"-"  # Dask speaks first
    except OSError as exc:
        why = ("nothing listens there (connection refused)"
               if isinstance(exc, ConnectionRefusedError)
               else f"no answer within {CONNECT_TIMEOUT_S:g} s" if isinstance(exc, TimeoutError)
               else f"{type(exc).__name__}: {exc.strerror or exc}")
        raise InputError(f"--scheduler = {address!r}: no Dask scheduler reachable at "
                         f"{host}:{port}, {why}; start one there or drop --scheduler") from None
    if not greeting:
        raise InputError(f"--scheduler = {address!r}: what listens at {host}:{port} closed "
                         "the connection without a Dask greeting; is it a Dask scheduler?")


class _Dask:
    """A ``dask.distributed`` client: of a given scheduler or of a local cluster."""

    def __init__(self, spec: ProblemSpec, workers: int, scheduler: str | None):
        import logging

        require_dask()
        from distributed import Client, LocalCluster

        self.spec, self.cluster, self.scratch = spec, None, None
        if scheduler:
            try:
                self.client = Client(scheduler, timeout=SCHEDULER_TIMEOUT_S)
            except (OSError, TimeoutError, ValueError) as exc:
                raise InputError(f"--scheduler = {scheduler!r}: no Dask scheduler answered "
                                 f"within {SCHEDULER_TIMEOUT_S:g} s "
                                 f"({type(exc).__name__})") from None
        else:
            import dask

            self.scratch = PoolScratch()  # the cluster's dask-scratch-space goes with it
            with dask.config.set({"temporary-directory": self.scratch.path}):
                self.cluster = LocalCluster(
                    n_workers=workers,
                    threads_per_worker=1,
                    processes=True,
                    dashboard_address=None,
                    silence_logs=logging.WARNING,
                    local_directory=self.scratch.path,
                )
            self.client = Client(self.cluster)
            self.client.run(warm_kernels)  # every local worker loads the solver kernels now
        self.evaluate = self.client.scatter(spec.evaluate, broadcast=True, hash=False)

    def run(self, jobs) -> Iterator[tuple[int, EvaluationRecord]]:
        from distributed import as_completed as dask_as_completed

        s = self.spec
        futs, jobs_of = [], {}
        for i, d, h in jobs:
            f = self.client.submit(
                evaluate_design, self.evaluate, d, s.objectives, s.constraints, h, pure=False
            )
            futs.append(f)
            jobs_of[f.key] = (i, d, h)
        if not futs:
            return
        for fut in dask_as_completed(futs):
            i, d, h = jobs_of[fut.key]
            try:
                rec = fut.result()
            except Exception as exc:  # a killed worker; evaluate() errors are caught inside
                rec = _crash_record(s, d, h, exc, "dask")
            yield i, rec

    def screen(self, designs: list[dict]) -> list[float]:
        """Screen violations of ``designs`` in their order, in this process: a screen takes
        milliseconds, less than a round trip to a scheduler's workers."""
        return _screen_here(self.spec, designs)

    def screen_bounded(self, designs: list[dict]) -> list[tuple[float, bool]]:
        """:func:`~optimizer.screening.bounded_violation` of ``designs``, in this process."""
        return _screen_bounded_here(self.spec, designs)

    def close(self) -> None:
        self.client.close()
        if self.cluster is not None:
            self.cluster.close()
        if self.scratch is not None:
            self.scratch.close()


def make_backend(spec: ProblemSpec, workers: int, scheduler: str | None, engine: str,
                 start_method: str | None):
    """The backend of a run.

    Dask when a scheduler is given or ``engine="dask"``; otherwise in-process for one
    worker and a process pool for more.
    """
    if scheduler:
        return _Dask(spec, workers, scheduler)
    if engine == "dask":
        return _Dask(spec, workers, None)
    if workers == 1:
        return _InProcess(spec)
    return _Pool(spec, workers, start_method)
