"""Numba-compiled kernel of the lubricant model's Ubbelohde-Walther viscosity.

:func:`walther_nu_m2_s` restates :meth:`thermal_core.lubricant.model.Lubricant.nu_m2_s`,
``nu = (10^(10^(A - B log10 T)) - c) 1e-6`` [m2/s] (ASTM D341 / DIN 51563), element by
element without the temporaries of the array expression: the same operations in the same
order, with the C library's ``log10`` and ``pow`` as numpy calls them for float64 (x86-64
without AVX-512; numpy's SIMD versions on AVX-512 may differ in the last bits), so the
result is the numpy expression's bit for bit
(``tests/unit/thermal_core/test_lubricant.py`` compares them). The numpy expression stays
the reference and the path of scalar temperatures.

Compiled with ``@njit(cache=True)``; :func:`warm_lubricant_kernels` compiles (or loads) it
ahead of a simulation (``make install`` via :mod:`thermal_core.solver.warm`).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

__all__ = ["walther_nu_m2_s", "warm_lubricant_kernels"]


@njit(cache=True, error_model="numpy")
def walther_nu_m2_s(T, A, B, c, out):  # pragma: no cover - compiled
    """Kinematic viscosity [m2/s] of the temperatures ``T`` [K] (1-D) into ``out``:
    Ubbelohde-Walther ``log10 log10(nu + c) = A - B log10 T`` (nu in mm2/s; ASTM D341,
    DIN 51563), ``nu = (10^(10^(A - B log10 T)) - c) 1e-6``."""
    for i in range(T.shape[0]):
        out[i] = (10.0 ** (10.0 ** (A - B * math.log10(T[i]))) - c) * 1e-6


def warm_lubricant_kernels() -> tuple:
    """Compile (or load from the cache) the kernels of this module with the argument types
    of a simulation; returns the kernels (their ``stats`` count the cache hits and misses)."""
    walther_nu_m2_s(np.full(2, 313.15), 9.0, 3.5, 0.7, np.empty(2))
    return (walther_nu_m2_s,)
