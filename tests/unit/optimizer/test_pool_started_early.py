"""pool_started_early: the forkserver starts before the problem is built (optimizer.backends)."""

from __future__ import annotations

import multiprocessing
import os
import shutil
import tempfile
from multiprocessing import forkserver
from pathlib import Path

import pytest

from optimizer import backends
from optimizer.records import design_hash
from optimizer.toy_problems import mixed_toy_spec

pytestmark = pytest.mark.skipif("forkserver" not in multiprocessing.get_all_start_methods(),
                                reason="no forkserver on this platform")


@pytest.fixture
def short_tmp(monkeypatch):
    """A temp folder of a short path (the server's socket lives in it), and no forkserver
    of an earlier test of this process running."""
    server = getattr(forkserver, "_forkserver", None)
    if getattr(server, "_forkserver_pid", None) is not None:
        server._stop()
    path = Path(tempfile.mkdtemp(prefix="ghe-", dir="/tmp" if os.path.isdir("/tmp") else None))
    monkeypatch.setattr(tempfile, "tempdir", str(path))
    yield path
    shutil.rmtree(path, ignore_errors=True)


def _server():
    server = forkserver._forkserver
    return server._forkserver_pid, server._forkserver_address


def _gone(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return True
    return False


def test_the_pool_takes_the_early_server_and_its_scratch(short_tmp):
    spec = mixed_toy_spec()
    design = dict(spec.base_design)
    with backends.pool_started_early(2):
        early = backends._EARLY
        path, (pid, address) = early.path, _server()
        assert address.startswith(path + os.sep)
        pool = backends._Pool(spec, 2, None)
        assert pool.scratch is early and backends._EARLY is None
        [(k, rec)] = list(pool.run([(0, design, design_hash(design))]))
        assert k == 0 and rec.status == "ok"
        assert _server()[0] == pid  # the workers forked from the early server
        pool.close()
    assert not os.path.exists(path) and _gone(pid)


def test_an_early_server_no_pool_took_is_stopped_and_removed(short_tmp):
    with backends.pool_started_early(2):
        path, (pid, _) = backends._EARLY.path, _server()
    assert backends._EARLY is None and not os.path.exists(path) and _gone(pid)


def test_an_error_before_the_pool_stops_the_early_server(short_tmp):
    with pytest.raises(ValueError, match="bad base"), backends.pool_started_early(2):
        path, (pid, _) = backends._EARLY.path, _server()
        raise ValueError("bad base")
    assert backends._EARLY is None and not os.path.exists(path) and _gone(pid)


@pytest.mark.parametrize("args", [(1,), (None,), (2, "dask"), (2, "process", "tcp://h:1")])
def test_no_early_server_without_a_local_process_pool(short_tmp, args):
    with backends.pool_started_early(*args):
        assert backends._EARLY is None
        assert getattr(forkserver._forkserver, "_forkserver_pid", None) is None
