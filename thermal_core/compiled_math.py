"""Element functions shared by the numba kernels: numpy's ``maximum`` and ``minimum`` of
two floats, so that a compiled loop clips exactly as the numpy reference it replaces
(NaN propagates; :mod:`thermal_core.network.compiled`, :mod:`thermal_core.losses.kernels`).
"""

from __future__ import annotations

from numba import njit

__all__ = ["npmax", "npmin"]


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
