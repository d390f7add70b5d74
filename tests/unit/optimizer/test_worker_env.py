"""One native compute thread per pool worker (optimizer.worker_env)."""

from __future__ import annotations

import os

import pytest

from optimizer.backends import make_backend
from optimizer.toy_problems import zdt1_spec
from optimizer.worker_env import WORKER_THREAD_VARS, single_thread_workers


def test_unset_variables_become_one_and_set_ones_are_kept():
    env = {"MKL_NUM_THREADS": "3"}
    seen = single_thread_workers(env)
    assert env["OPENBLAS_NUM_THREADS"] == "1" and env["OMP_NUM_THREADS"] == "1"
    assert env["MKL_NUM_THREADS"] == "3" and seen == {k: env[k] for k in WORKER_THREAD_VARS}


@pytest.mark.parametrize("start_method", ["spawn"])
def test_pool_workers_run_one_blas_thread(monkeypatch, start_method):
    for var in WORKER_THREAD_VARS:
        monkeypatch.delenv(var, raising=False)  # restored (removed) after the test
    monkeypatch.setenv("OMP_NUM_THREADS", "2")  # a user's own setting wins
    backend = make_backend(zdt1_spec(3), 2, None, "process", start_method)
    try:
        got = [backend.pool.submit(os.getenv, v).result(timeout=60) for v in WORKER_THREAD_VARS]
    finally:
        backend.close()
    assert dict(zip(WORKER_THREAD_VARS, got, strict=True)) == {
        "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "2", "MKL_NUM_THREADS": "1"}
