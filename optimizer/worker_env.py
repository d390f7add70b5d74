"""The environment of pool workers: one native compute thread each.

numpy's OpenBLAS (and any OpenMP or MKL runtime) starts as many threads as the machine has
cores in every process that loads it. A pool of ``w`` workers on ``c`` cores then runs up
to ``w c`` compute threads that spin against each other; the matrix products of the loss
allocation and the network assembly are small (tens of rows and columns per step), so the
extra threads only cost time. Pool workers therefore get one thread each (the parallelism
is the pool's), unless the variable is already set by the user.

The variables are read when a library loads, so they are set in the environment of the
process that starts the pool before its first worker (or the forkserver) exists; they are
inherited from there. Dask's nanny sets the same variables for its workers itself.
"""

from __future__ import annotations

import os
from collections.abc import MutableMapping

__all__ = ["WORKER_THREAD_VARS", "single_thread_workers"]

#: Thread-count variables of the native runtimes numpy and scipy may load (the numba kernels
#: are serial).
WORKER_THREAD_VARS = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")


def single_thread_workers(environ: MutableMapping[str, str] | None = None) -> dict[str, str]:
    """Set every :data:`WORKER_THREAD_VARS` not yet set to ``"1"`` in ``environ`` (default
    ``os.environ``); return the values the workers will see.

    >>> env = {"OMP_NUM_THREADS": "4"}
    >>> single_thread_workers(env)["OMP_NUM_THREADS"], env["OPENBLAS_NUM_THREADS"]
    ('4', '1')
    """
    env = os.environ if environ is None else environ
    for var in WORKER_THREAD_VARS:
        env.setdefault(var, "1")
    return {var: env[var] for var in WORKER_THREAD_VARS}
