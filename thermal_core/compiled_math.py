"""Element functions shared by the numba kernels: numpy's ``maximum`` and ``minimum`` of
two floats, so that a compiled loop clips exactly as the numpy reference it replaces
(NaN propagates; :mod:`thermal_core.network.compiled`, :mod:`thermal_core.losses.kernels`);
and :func:`kernel_array`, the one argument type of their float arrays; :func:`cache_counts`,
what the warming of a module's kernels reports.
"""

from __future__ import annotations

import numpy as np
from numba import njit

__all__ = ["npmax", "npmin", "kernel_array", "cache_counts"]


def kernel_array(a) -> np.ndarray:
    """``a`` as a C-contiguous, writable float64 array (copied only where it is not one).

    numba compiles a kernel once per argument type, and a read-only array (a view made by
    ``np.broadcast_to``, a :class:`~thermal_core.cycles.DriveCycle`'s samples) is another
    type than a writable one: the kernels compiled ahead (:mod:`thermal_core.solver.warm`)
    would be compiled again in the first run. The values are the same.
    """
    return np.require(a, dtype=np.float64, requirements=("C_CONTIGUOUS", "WRITEABLE"))


def cache_counts(kernels) -> dict:
    """``{"cache_hits", "cache_misses"}`` of numba dispatchers, summed over their signatures
    and the ``kernels``: a miss is a signature compiled (and cached) in this process, a hit
    one loaded from the on-disk cache."""
    stats = [k.stats for k in kernels]
    return {"cache_hits": int(sum(sum(s.cache_hits.values()) for s in stats)),
            "cache_misses": int(sum(sum(s.cache_misses.values()) for s in stats))}


@njit(cache=True, inline="always", error_model="numpy")
def npmax(a, b):  # pragma: no cover - compiled
    """``np.maximum`` of two floats (NaN propagates)."""
    if a != a:
        return a
    if b != b:
        return b
    return a if a >= b else b


@njit(cache=True, inline="always", error_model="numpy")
def npmin(a, b):  # pragma: no cover - compiled
    """``np.minimum`` of two floats (NaN propagates)."""
    if a != a:
        return a
    if b != b:
        return b
    return a if a <= b else b
