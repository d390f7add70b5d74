"""A bounded memo for pure functions of scalars, keyed by the exact values of the arguments.

:func:`scalar_cache` wraps a pure function (no side effects, the result a function of the
argument values only, an immutable result). A call whose positional arguments are all
Python floats, ints or ``np.float64`` is looked up by the type, the value and the sign of
every argument (so ``0.0`` and ``-0.0``, ``2`` and ``2.0`` are different keys and a hit
returns exactly what the first call returned); any other call (an array, a keyword) goes
straight to the function. The cache is a ``functools.lru_cache`` of ``maxsize`` entries.

Used where the optimizer's design screen meets the same values again and again: e.g. the
tooth form factors of the virtual number of teeth of a stage
(:func:`thermal_core.gear_strength.tooth_form_factors_din3990`).
"""

from __future__ import annotations

import functools
import math

import numpy as np

__all__ = ["scalar_cache", "SCALAR_TYPES"]

#: Argument types a call must have throughout to be cached (``bool`` is not one).
SCALAR_TYPES = frozenset({float, int, np.float64})


def scalar_cache(maxsize: int):
    """Decorator: memoise a pure function of scalars (see the module docstring).

    The wrapper has ``cache_info()``, ``cache_clear()`` and ``uncached`` (the function).

    >>> @scalar_cache(maxsize=8)
    ... def f(x, y):
    ...     return x * y
    >>> f(2.0, 3.0), f(2.0, 3.0), f.cache_info().hits
    (6.0, 6.0, 1)
    >>> import math
    >>> math.copysign(1.0, f(-0.0, 1.0)), math.copysign(1.0, f(0.0, 1.0))
    (-1.0, 1.0)
    """
    def decorate(func):
        @functools.lru_cache(maxsize=maxsize)
        def cached(key):
            return func(*(value for _, value, _ in key))

        @functools.wraps(func)
        def wrapper(*args, **kwargs):
            if kwargs or any(type(a) not in SCALAR_TYPES for a in args):
                return func(*args, **kwargs)
            return cached(tuple((type(a), a, math.copysign(1.0, a)) for a in args))

        wrapper.cache_info = cached.cache_info
        wrapper.cache_clear = cached.cache_clear
        wrapper.uncached = func
        return wrapper

    return decorate
