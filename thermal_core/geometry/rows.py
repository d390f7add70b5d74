"""Unique rows of small integer tables through one integer key per row.

``np.unique(rows, axis=0)`` sorts a structured view of the rows, which is slow for the
short tables of the arrangement (region ids per boundary piece). The rows are integers
in small ranges, so each row maps to one int64 mixed-radix key that sorts like the row
(lexicographically, first column most significant); sorting the keys gives the same
unique rows in the same order and the same inverse.

:func:`records` iterates the rows of a DataFrame as ``itertuples(index=False)`` does, from
one list per column (pandas iterates string columns element by element).
"""

from __future__ import annotations

from collections import namedtuple

import numpy as np

__all__ = ["row_keys", "unique_rows", "records"]

#: Largest product of the column ranges for which the key fits into an int64.
_KEY_LIMIT = 2**62


def row_keys(rows: np.ndarray) -> np.ndarray | None:
    """One int64 key per row that orders like the rows lexicographically (None if the
    column ranges are too wide for an int64 key).

    Parameters
    ----------
    rows : int ndarray (N, C)
    """
    rows = np.asarray(rows)
    n, c = rows.shape
    if n == 0 or c == 0:
        return np.zeros(n, dtype=np.int64)
    lo = rows.min(axis=0).astype(object)
    span = rows.max(axis=0).astype(object) - lo + 1
    total = 1
    for s in span:
        total *= int(s)
    if total > _KEY_LIMIT:
        return None
    key = np.zeros(n, dtype=np.int64)
    for j in range(c):
        key = key * np.int64(span[j]) + (rows[:, j].astype(np.int64) - np.int64(lo[j]))
    return key


def unique_rows(rows: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``np.unique(rows, axis=0, return_inverse=True)`` of an integer table, with the
    inverse as a flat array: ``(unique rows in lexicographic order, inverse)``.

    Falls back to ``np.unique`` when the column ranges do not fit an int64 key.
    """
    rows = np.asarray(rows)
    key = row_keys(rows)
    if key is None:
        uniq, inv = np.unique(rows, axis=0, return_inverse=True)
        return uniq, inv.ravel()
    ukey, first, inv = np.unique(key, return_index=True, return_inverse=True)
    return rows[first], inv.ravel()


def records(table):
    """The rows of a DataFrame as named tuples with the values (Python scalars) and fields
    of ``table.itertuples(index=False)``, read from one ``tolist()`` per column; ``table``
    may also be a dict of equally long arrays (the columns)."""
    cols = list(table.columns) if hasattr(table, "columns") else list(table)
    row = namedtuple("Pandas", cols, rename=True)
    return map(row._make, zip(*(table[c].tolist() for c in cols), strict=True))
