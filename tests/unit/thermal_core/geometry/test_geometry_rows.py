"""Unique rows through integer keys: the same as ``np.unique(axis=0)``."""

from __future__ import annotations

import numpy as np
import pytest

from thermal_core.geometry.rows import row_keys, unique_rows


def _reference(rows):
    uniq, inv = np.unique(rows, axis=0, return_inverse=True)
    return uniq, inv.ravel()


@pytest.mark.parametrize("seed", range(20))
def test_unique_rows_equal_numpy_on_random_tables(seed):
    rng = np.random.default_rng(seed)
    n, c = int(rng.integers(1, 300)), int(rng.integers(1, 7))
    lo, hi = sorted(rng.integers(-50, 60, size=2))
    rows = rng.integers(lo, hi + 1, size=(n, c))
    uniq, inv = unique_rows(rows)
    ref_u, ref_i = _reference(rows)
    assert np.array_equal(uniq, ref_u)
    assert np.array_equal(inv, ref_i)
    assert np.array_equal(uniq[inv], rows)


def test_keys_order_like_the_rows():
    rows = np.array([[0, 5, -1], [0, 4, 9], [1, -1, -1], [0, 5, -1], [-1, 9, 9]])
    key = row_keys(rows)
    order = np.argsort(key, kind="stable")
    assert [tuple(r) for r in rows[order]] == sorted(tuple(r) for r in rows)


def test_wide_ranges_fall_back_to_numpy():
    big = 2**40
    rows = np.array([[0, big, 3], [big, 0, -big], [0, big, 3], [-big, 1, 2]], dtype=np.int64)
    assert row_keys(rows) is None
    uniq, inv = unique_rows(rows)
    ref_u, ref_i = _reference(rows)
    assert np.array_equal(uniq, ref_u) and np.array_equal(inv, ref_i)


def test_extreme_int64_values_do_not_overflow():
    info = np.iinfo(np.int64)
    rows = np.array([[info.min, 0], [info.max, 1], [info.min, 0]], dtype=np.int64)
    assert row_keys(rows) is None
    uniq, inv = unique_rows(rows)
    ref_u, ref_i = _reference(rows)
    assert np.array_equal(uniq, ref_u) and np.array_equal(inv, ref_i)


def test_empty_table():
    uniq, inv = unique_rows(np.zeros((0, 3), dtype=np.int64))
    assert uniq.shape == (0, 3) and inv.shape == (0,)


def test_records_equal_itertuples():
    """Values, their Python types (NaN, strings, ints) and field names as pandas gives them."""
    import math

    import pandas as pd

    from thermal_core.geometry.rows import records

    df = pd.DataFrame({"a": [1, 2, 3], "name": ["x", "y", "z"], "v": [0.5, math.nan, 1e-300],
                       "class": ["", "up", "down"], "1bad": [True, False, True]})
    got, want = list(records(df)), list(df.itertuples(index=False))
    assert [r._fields for r in got] == [r._fields for r in want]
    for g, w in zip(got, want, strict=True):
        for p, q in zip(g, w, strict=True):
            assert type(p) is type(q)
            assert p == q or (math.isnan(p) and math.isnan(q))
    assert list(records(df.iloc[:0])) == []
