"""Salvage of a damaged archive: the rows on intact pages of a damaged table survive."""

from __future__ import annotations

import sqlite3

import pytest

from optimizer import repair
from optimizer.archive import ARCHIVE_FILE, Archive
from optimizer.records import EvaluationRecord

N = 300


def _archive(run_dir):
    arch = Archive.create(run_dir, meta={"problem": {"objectives": ["f"]}})
    for i in range(N):  # rows of about 1 kB: a few per 4 kB page
        arch.add(EvaluationRecord(design_hash=f"h{i:05d}", design={"x": i},
                                  objectives={"f": float(i)}, constraints={}, extra={},
                                  status="ok", error="e" * 900, eval_time_s=0.1,
                                  worker="test", generation=i // 50))
    arch.close()
    con = sqlite3.connect(run_dir / ARCHIVE_FILE)
    con.execute("PRAGMA wal_checkpoint(TRUNCATE)")  # every row in the main file
    leaves = [r[0] for r in con.execute(
        "SELECT pageno FROM dbstat WHERE name = 'evaluations' AND pagetype = 'leaf' "
        "ORDER BY pageno")]
    page = con.execute("PRAGMA page_size").fetchone()[0]
    con.close()
    return run_dir / ARCHIVE_FILE, leaves, page


def test_rows_around_a_damaged_page_are_salvaged(tmp_path):
    path, leaves, page = _archive(tmp_path)
    if not leaves:
        pytest.skip("this SQLite has no dbstat table")
    victim = leaves[len(leaves) // 2]
    with open(path, "r+b") as fh:  # a leaf page of the evaluations table overwritten
        fh.seek((victim - 1) * page)
        fh.write(b"\xff" * page)
    con = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
    with pytest.raises(sqlite3.DatabaseError):  # the table cannot be read whole
        con.execute("SELECT * FROM evaluations").fetchall()
    con.close()
    found = repair._salvage(path)
    ids = [row[0] for row in found["evaluations"]]
    per_page = N / len(leaves)
    assert N - 2 * per_page <= len(ids) < N     # one page's rows lost, the rest kept
    assert ids == sorted(ids) and ids[0] == 1 and ids[-1] == N
    assert found["meta"]["problem"] == {"objectives": ["f"]}


def test_a_table_damaged_throughout_ends_within_the_query_budget(tmp_path, monkeypatch):
    path, leaves, page = _archive(tmp_path)
    if not leaves:
        pytest.skip("this SQLite has no dbstat table")
    with open(path, "r+b") as fh:  # every leaf page but the last (its largest id) overwritten
        for victim in leaves[:-1]:
            fh.seek((victim - 1) * page)
            fh.write(b"\xff" * page)
    queries = []
    real = repair._readable_rows

    def counted(conn, sql, key, table):
        conn.set_trace_callback(queries.append)
        try:
            return real(conn, sql, key, table)
        finally:
            conn.set_trace_callback(None)
    monkeypatch.setattr(repair, "_readable_rows", counted)
    monkeypatch.setattr(repair, "SALVAGE_QUERIES", 100)
    found = repair._salvage(path)
    assert len(found["evaluations"]) < N / len(leaves) + 1  # at most the last page's rows
    assert found["meta"]["problem"] == {"objectives": ["f"]}
    ranged = [q for q in queries if "BETWEEN" in q and "evaluations" in q]
    assert len(ranged) == 100  # stopped at the budget, not at 2 N queries
