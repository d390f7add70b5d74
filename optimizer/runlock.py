"""One writer per run directory: the lock ``RUN_DIR/run.lock``.

A run (``optimize --out``, ``optimize --resume``) and ``repair`` hold the lock while they
write; a second writer on the same directory stops at once with a one-line
:class:`~thermal_core.errors.InputError` naming the directory and the PID that holds it.
Readers (``report``, ``export-design``) take no run lock: SQLite's WAL mode lets them read
while the run commits, and the tables are read as one set under the shared tables lock
(:mod:`optimizer.tables_lock`).

The lock is an advisory ``flock`` on ``run.lock``, whose content names the holder (PID,
host, start time). The kernel drops the lock when its process dies, also by ``kill -9``,
so a lock file left behind is *stale*: the next writer takes it over and says so in a
one-line warning naming the dead PID. The file is removed when the lock is released (an
acquirer checks that the file it locked is still the one at the path, so removing it
never lets two writers in).
"""

from __future__ import annotations

import json
import os
import socket
import sys
from datetime import UTC, datetime
from pathlib import Path

from thermal_core.errors import InputError

try:
    import fcntl
except ImportError:  # pragma: no cover - not POSIX: the PID in the file is the lock
    fcntl = None

__all__ = ["LOCK_FILE", "RunLock", "lock_holder"]

LOCK_FILE = "run.lock"


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # another user's process
        return True
    return True


def _holder(text: str) -> dict:
    """The holder named in a lock file's text (``{}`` when it names none)."""
    try:
        data = json.loads(text)
        return data if isinstance(data, dict) and isinstance(data.get("pid"), int) else {}
    except ValueError:
        return {}


def lock_holder(run_dir: str | os.PathLike) -> dict | None:
    """The holder (``pid``, ``host``, ``since``) of a live lock on ``run_dir``, else None."""
    path = Path(run_dir) / LOCK_FILE
    try:
        fd = os.open(path, os.O_RDONLY)
    except OSError:
        return None
    try:
        held = _locked_elsewhere(fd)
        text = os.read(fd, 4096).decode("utf-8", "replace")
    finally:
        os.close(fd)
    holder = _holder(text)
    return holder if held and holder else None


def _locked_elsewhere(fd: int) -> bool:
    """True when another process holds the flock of ``fd`` (probed, never kept)."""
    if fcntl is None:  # pragma: no cover
        return True
    try:
        fcntl.flock(fd, fcntl.LOCK_SH | fcntl.LOCK_NB)
    except OSError:
        return True
    fcntl.flock(fd, fcntl.LOCK_UN)
    return False


class RunLock:
    """The write lock of one run directory (a context manager).

    Raises
    ------
    InputError
        From :meth:`acquire`: ``RUN_DIR: locked by PID N (...)`` when a live writer holds it.
    """

    def __init__(self, run_dir: str | os.PathLike, command: str = "optimize"):
        self.run_dir = Path(run_dir)
        self.path = self.run_dir / LOCK_FILE
        self.command = command
        self._fd: int | None = None

    def acquire(self) -> RunLock:
        for _ in range(10):  # retried only when the file was replaced under us
            fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o666)
            try:
                if self._take(fd):
                    self._fd = fd
                    return self
            except BaseException:
                os.close(fd)
                raise
            os.close(fd)
        raise InputError(f"{self.run_dir}: cannot take the lock {self.path} (it keeps changing)")

    def _take(self, fd: int) -> bool:
        if fcntl is not None:
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except OSError:
                self._refuse(_holder(os.read(fd, 4096).decode("utf-8", "replace")))
            try:
                if os.fstat(fd).st_ino != os.stat(self.path).st_ino:
                    return False  # released and removed meanwhile: lock the new file
            except FileNotFoundError:
                return False
        old = _holder(os.read(fd, 4096).decode("utf-8", "replace"))
        if old and old["pid"] != os.getpid():
            if fcntl is None and _alive(old["pid"]):  # pragma: no cover
                self._refuse(old)
            gone = "that process is gone" if not _alive(old["pid"]) else "it no longer holds it"
            print(f"gearheat: warning: {self.path}: taking over the stale lock of PID "
                  f"{old['pid']} ({gone})", file=sys.stderr)
        me = {"pid": os.getpid(), "host": socket.gethostname(), "command": self.command,
              "since": datetime.now(UTC).isoformat(timespec="seconds")}
        os.ftruncate(fd, 0)
        os.pwrite(fd, json.dumps(me).encode(), 0)
        return True

    def _refuse(self, holder: dict) -> None:
        who = f"PID {holder['pid']}" if holder else "another process"
        what = f" ({holder.get('command', 'a run')} on {holder.get('host', '?')} since " \
               f"{holder.get('since', '?')})" if holder else ""
        raise InputError(f"{self.run_dir}: locked by {who}{what}, which is writing it; "
                         "wait for it to end or stop it (report reads it meanwhile)")

    def release(self) -> None:
        if self._fd is None:
            return
        try:
            self.path.unlink(missing_ok=True)
        finally:
            os.close(self._fd)  # closing drops the flock
            self._fd = None

    def __enter__(self) -> RunLock:
        return self.acquire()

    def __exit__(self, *exc) -> None:
        self.release()
