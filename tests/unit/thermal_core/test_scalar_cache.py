"""scalar_cache: a value-keyed memo of pure scalar functions; its use on the tooth form factors."""

from __future__ import annotations

import math

import numpy as np
import pytest

from thermal_core.gear_strength import tooth_form_factors_din3990
from thermal_core.scalar_cache import scalar_cache


def _counting():
    calls = []

    @scalar_cache(maxsize=4)
    def f(x, y=1.0):
        calls.append((x, y))
        return (x * y, type(x).__name__)

    return f, calls


def test_hits_return_the_first_result_and_keys_are_exact():
    f, calls = _counting()
    first = f(2.0, 3.0)
    assert f(2.0, 3.0) is first and len(calls) == 1
    assert f(2, 3.0) == (6.0, "int") and len(calls) == 2  # 2 and 2.0 are other keys
    assert f(np.float64(2.0), 3.0)[1] == "float64" and len(calls) == 3
    assert math.copysign(1.0, f(-0.0, 1.0)[0]) == -1.0
    assert math.copysign(1.0, f(0.0, 1.0)[0]) == 1.0
    assert f.cache_info().hits == 1


def test_arrays_keywords_and_bools_are_not_cached():
    f, calls = _counting()
    f(np.array([1.0, 2.0]), 2.0)
    f(np.array([1.0, 2.0]), 2.0)
    f(1.0, y=2.0)
    f(1.0, y=2.0)
    f(True, 2.0)
    f(True, 2.0)
    assert len(calls) == 6 and f.cache_info().currsize == 0


def test_the_cache_is_bounded():
    f, calls = _counting()
    for i in range(10):
        f(float(i), 1.0)
    assert f.cache_info().currsize == 4
    f(0.0, 1.0)
    assert len(calls) == 11  # evicted, computed again
    f.cache_clear()
    assert f.cache_info().currsize == 0


def _bits(v):
    return np.asarray(v, dtype=float).tobytes()


@pytest.mark.parametrize("seed", [0, 1])
def test_cached_tooth_form_factors_equal_the_uncached_function(seed):
    rng = np.random.default_rng(seed)
    ref = tooth_form_factors_din3990.uncached
    for _ in range(300):
        x = float(rng.choice([0.0, -0.0, rng.uniform(-0.5, 0.8)]))
        alpha_n = float(np.radians(rng.choice([17.5, 20.0, 22.5])))
        args = (float(rng.uniform(10.0, 200.0)), x, alpha_n, 1.0, float(rng.uniform(-0.1, 0.0)),
                1.25, 0.38)
        for _ in range(2):  # a miss, then a hit
            got, want = tooth_form_factors_din3990(*args), ref(*args)
            assert [type(v) for v in got] == [type(v) for v in want]
            assert [_bits(v) for v in got] == [_bits(v) for v in want], args
    z = np.array([20.0, 40.0])
    a, b = tooth_form_factors_din3990(z, 0.0, np.radians(20.0))
    assert a.shape == (2,) and _bits(a) == _bits(ref(z, 0.0, np.radians(20.0))[0])
