"""The scratch directory of a run's process pool, instead of multiprocessing's ``pymp-*``.

A process pool with the ``forkserver`` start method puts the server's socket into
multiprocessing's temporary directory (``pymp-XXXX`` in the temp folder), which is removed
only when the interpreter exits normally: a run killed with ``kill -9`` left it behind.
:class:`PoolScratch` points multiprocessing at ``<temp>/gearheat-mp-<pid>-XXXX`` while a
pool lives and removes it (and stops the forkserver whose socket is in it) when the pool
closes. After a ``kill -9`` of the run, its pool workers remove it as they end
(:func:`remove_parent_scratch`); what a harder kill leaves (workers killed too) is removed
by the next run (:func:`sweep_scratch`), which knows from the PID in the name that its
owner is gone. A temp folder whose path is too long for the server's socket (AF_UNIX
allows 107 bytes) is replaced by ``/tmp`` (:func:`scratch_base`): with multiprocessing's
own ``pymp-*`` there, every worker of such a run died with ``AF_UNIX path too long``.
"""

from __future__ import annotations

import contextlib
import os
import re
import shutil
import signal
import tempfile
from multiprocessing import process
from pathlib import Path

__all__ = ["PREFIX", "PoolScratch", "sweep_scratch", "remove_parent_scratch", "scratch_base"]

PREFIX = "gearheat-mp-"
_NAME = re.compile(rf"{re.escape(PREFIX)}(\d+)-\w+")

#: Longest base directory whose scratch still takes the forkserver's socket
#: ``<base>/gearheat-mp-<pid>-XXXXXXXX/listener-XXXXXXXX`` (AF_UNIX: 107 bytes on Linux).
MAX_BASE = 107 - len(PREFIX) - 7 - 1 - 8 - len("/listener-XXXXXXXX") - 1
#: Where the scratch goes when the temp folder's path is too long for a socket.
_SHORT_BASES = ("/tmp", "/var/tmp", "/usr/tmp")


def scratch_base() -> str:
    """The temp folder, or a short standard one when its path is too long for a socket."""
    base = tempfile.gettempdir()
    if len(os.fsencode(base)) <= MAX_BASE:
        return base
    for short in _SHORT_BASES:
        if os.path.isdir(short) and os.access(short, os.W_OK | os.X_OK):
            return short
    return base


def _pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def sweep_scratch(tmp: str | os.PathLike | None = None) -> list[Path]:
    """Remove the scratch directories of gearheat processes that are gone; returns them."""
    removed = []
    for root in {Path(tmp)} if tmp else {Path(tempfile.gettempdir()), Path(scratch_base())}:
        removed += _sweep(root)
    return removed


def _sweep(root: Path) -> list[Path]:
    removed = []
    try:
        entries = list(root.iterdir())
    except OSError:
        return removed
    for p in entries:
        m = _NAME.fullmatch(p.name)
        if m and p.is_dir() and int(m.group(1)) != os.getpid() and not _pid_alive(int(m.group(1))):
            shutil.rmtree(p, ignore_errors=True)
            removed.append(p)
    return removed


def remove_parent_scratch() -> None:
    """In a pool worker whose run died: remove the run's scratch directory (if it is one)."""
    tmp = process.current_process()._config.get("tempdir")
    if tmp and _NAME.fullmatch(os.path.basename(tmp)):
        shutil.rmtree(tmp, ignore_errors=True)


class PoolScratch:
    """multiprocessing's temporary directory, for the life of one process pool."""

    def __init__(self):
        sweep_scratch()
        self.path = tempfile.mkdtemp(prefix=f"{PREFIX}{os.getpid()}-", dir=scratch_base())
        config = process.current_process()._config
        self._before = config.get("tempdir")
        config["tempdir"] = self.path

    def close(self, kill: bool = False) -> None:
        """Stop the forkserver that listens in it, restore multiprocessing's, remove it.

        ``kill``: end the server at once (SIGKILL) instead of waiting for it to notice, which
        it does only after its preload imports (a run that stops before its pool)."""
        if self.path is None:
            return
        from multiprocessing import forkserver

        server = getattr(forkserver, "_forkserver", None)
        address = getattr(server, "_forkserver_address", None)
        if isinstance(address, str) and address.startswith(self.path + os.sep):
            if kill:
                with contextlib.suppress(OSError, TypeError):
                    os.kill(server._forkserver_pid, signal.SIGKILL)
            server._stop()
        config = process.current_process()._config
        if config.get("tempdir") == self.path:
            if self._before is None:
                config.pop("tempdir", None)
            else:
                config["tempdir"] = self._before
        shutil.rmtree(self.path, ignore_errors=True)
        self.path = None
