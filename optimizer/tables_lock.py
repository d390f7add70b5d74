"""One consistent set of run tables: the lock ``RUN_DIR/tables.lock``.

A run rewrites ``evaluations.csv``, ``pareto.csv``, ``generations.csv`` and ``run.json``
after its generations (:func:`optimizer.outputs.write_outputs`); each file is swapped in
whole (:func:`optimizer.archive.atomic_write`), but a reader that opened the four one after
the other could still get them from two different rewrites (a Pareto front that names a
design the evaluation table does not hold yet), and a ``report`` during the first
generation, which writes the missing tables itself, could interleave its writes with the
run's. The writer of the set holds this lock exclusively and a reader of the set shares it,
so a reader sees the four files of one rewrite.

The lock is an advisory ``flock`` (local file systems; see :mod:`optimizer.runlock`), held
for the milliseconds of a rewrite or a read. The file stays in the run directory (removing
it would let a writer and a reader lock two different files). Where it cannot be created
(a read-only run directory, which no run can be writing) the tables are read without it.
"""

from __future__ import annotations

import contextlib
import os
import time
from collections.abc import Iterator
from pathlib import Path

from thermal_core.errors import InputError

try:
    import fcntl
except ImportError:  # pragma: no cover - not POSIX: no lock
    fcntl = None

__all__ = ["TABLES_LOCK_FILE", "LOCK_WAIT_S", "tables_lock"]

TABLES_LOCK_FILE = "tables.lock"

#: Longest wait for the other side of the lock [s]; a rewrite takes well under a second.
LOCK_WAIT_S = 60.0

_POLL_S = 0.02


@contextlib.contextmanager
def tables_lock(run_dir: str | os.PathLike, exclusive: bool) -> Iterator[None]:
    """Hold the tables lock of ``run_dir``: ``exclusive`` to write the set, else shared to
    read it. Waits up to :data:`LOCK_WAIT_S`, then raises a one-line :class:`InputError`."""
    path = Path(run_dir) / TABLES_LOCK_FILE
    try:
        fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o666)
    except OSError:
        if exclusive:
            raise InputError(f"{path}: cannot be created; the run directory is not "
                             "writable") from None
        yield  # a directory nobody can write: nothing can change under the reader
        return
    try:
        _take(fd, path, exclusive)
        yield
    finally:
        os.close(fd)  # closing drops the flock


def _take(fd: int, path: Path, exclusive: bool) -> None:
    if fcntl is None:  # pragma: no cover
        return
    mode = (fcntl.LOCK_EX if exclusive else fcntl.LOCK_SH) | fcntl.LOCK_NB
    deadline = time.monotonic() + LOCK_WAIT_S
    while True:
        try:
            fcntl.flock(fd, mode)
            return
        except OSError:
            if time.monotonic() > deadline:
                what = "written" if not exclusive else "read"
                raise InputError(f"{path}: the run's tables have been {what} by another "
                                 f"process for {LOCK_WAIT_S:g} s; try again") from None
            time.sleep(_POLL_S)
