"""Batch planning on a real Dask cluster: a scheduler and two workers started here on the
loopback interface, the same results as the local pool."""

import dataclasses
import json
import os
import pathlib
import shutil
import signal
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import matgrasp
from matgrasp.batch import plan_many
from matgrasp.resources import bundled_objects

# The array fields of a GraspSet (everything but dof_names and info, which holds timings).
_ARRAYS = [f.name for f in dataclasses.fields(matgrasp.GraspSet) if f.name not in ("dof_names", "info", "status")]

distributed = pytest.importorskip("distributed", reason="the batch extra (dask[distributed]) is not installed")

FAST = dict(samples=2000, max_seeds=2)
PYTHON_DIR = str(pathlib.Path(matgrasp.__file__).resolve().parents[1])
START_LIMIT = 60.0  # seconds for the scheduler and both workers to come up on a loaded machine


def _start(args, log, env):
    return subprocess.Popen([sys.executable, "-m", "dask", *args], env=env, stdout=log, stderr=subprocess.STDOUT,
                            start_new_session=True)


def _stop(procs):
    """SIGTERM every process group, SIGKILL what is left after 10 s: nothing outlives the test."""
    for p in procs:
        if p.poll() is None:
            os.killpg(p.pid, signal.SIGTERM)
    deadline = time.monotonic() + 10
    for p in procs:
        try:
            p.wait(max(0.1, deadline - time.monotonic()))
        except subprocess.TimeoutExpired:
            os.killpg(p.pid, signal.SIGKILL)
            p.wait(5)


@pytest.fixture(scope="module")
def scheduler_address(tmp_path_factory):
    """One scheduler and two workers for the module (starting them costs 2-4 s)."""
    tmp_path = tmp_path_factory.mktemp("dask")
    env = dict(os.environ, PYTHONPATH=PYTHON_DIR + os.pathsep + os.environ.get("PYTHONPATH", ""))
    scheduler_file = tmp_path / "scheduler.json"
    log = open(tmp_path / "dask.log", "w")
    # Loopback only, the HTTP endpoints included (their default is every interface).
    procs = [_start(["scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
                     "--dashboard-address", "127.0.0.1:0",
                     "--scheduler-file", str(scheduler_file)], log, env)]
    try:
        t = time.monotonic()
        while not scheduler_file.exists():
            assert procs[0].poll() is None, (tmp_path / "dask.log").read_text()
            assert time.monotonic() - t < START_LIMIT, "the scheduler did not start"
            time.sleep(0.05)
        time.sleep(0.1)  # the file is written in one go, but give it a moment to be complete
        address = json.loads(scheduler_file.read_text())["address"]
        assert address.startswith("tcp://127.0.0.1:")
        procs.append(_start(["worker", address, "--nworkers", "2", "--nthreads", "1", "--host", "127.0.0.1",
                             "--no-dashboard", "--dashboard-address", "127.0.0.1:0",
                             "--local-directory", str(tmp_path / "workers")], log, env))
        with distributed.Client(address, timeout=START_LIMIT) as c:
            c.wait_for_workers(2, timeout=START_LIMIT)
        yield address
    finally:
        _stop(procs)
        log.close()


def _equal(a, b):
    def eq(x, y):  # NaN (the volume of a grasp without closure) equals NaN
        return x.dtype == y.dtype and np.array_equal(x, y, equal_nan=x.dtype.kind == "f")
    return all(eq(getattr(a, k), getattr(b, k)) for k in _ARRAYS) and np.array_equal(a.status, b.status)


def test_existing_scheduler_gives_the_same_results_as_the_local_pool(scheduler_address, tmp_path):
    d = tmp_path / "objects"
    d.mkdir()
    for name in ("box", "star", "moon"):
        shutil.copy(bundled_objects()[name], d / f"{name}.obj")
    (d / "broken.obj").write_text("not a mesh")
    grid = {"mu": [0.3, 0.6]}
    remote = plan_many([d], tmp_path / "remote", scheduler=scheduler_address, grid=grid, **FAST)
    local = plan_many([d], tmp_path / "local", workers=2, grid=grid, **FAST)
    assert remote.workers == 2
    assert len(remote.records) == len(local.records) == 8
    for r, l in zip(remote.records, local.records):
        same = ("object", "status", "content_hash", "params_hash", "grasps", "force_closure", "best_epsilon",
                "median_epsilon", "output")
        assert {k: r[k] for k in same} == {k: l[k] for k in same}
        if r["status"] == "ok":
            assert _equal(matgrasp.GraspSet.load(tmp_path / "remote" / r["output"]),
                          matgrasp.GraspSet.load(tmp_path / "local" / l["output"]))
    assert [r["status"] for r in remote.records].count("failed") == 2  # broken.obj at both settings
    # A rerun on the cluster, through a Client of the caller's, reuses everything it made.
    with distributed.Client(scheduler_address) as c:
        again = plan_many([d], tmp_path / "remote", client=c, grid=grid, **FAST)
        assert again.workers == 2 and c.status == "running"  # the caller's client is left open
    assert sorted({r["status"] for r in again.records}) == ["failed", "skipped"]


def test_ctrl_c_stops_the_work_on_an_existing_cluster(scheduler_address, tmp_path):
    """The remote workers outlive the driver: the batch's stop event must end their plans."""
    from matgrasp.batch import BatchInterrupted
    d = tmp_path / "objects"
    d.mkdir()
    for name in ("mug", "box"):  # the mug's plan takes several times the box's (files go largest first)
        shutil.copy(bundled_objects()[name], d / f"{name}.obj")
    out = tmp_path / "out"
    params = dict(samples=50000, max_seeds=2)

    def interrupt_after_first_output():
        while not list(out.glob("*.npz")):
            time.sleep(0.02)
        os.kill(os.getpid(), signal.SIGINT)

    threading.Thread(target=interrupt_after_first_output, daemon=True).start()
    t = time.perf_counter()
    with pytest.raises(BatchInterrupted):
        plan_many([d], out, scheduler=scheduler_address, **params)
    assert [p.name.split(".")[0] for p in out.glob("*.npz")] == ["box"]
    # Left running, the mug's plan would end within this time and write its output.
    time.sleep(1.5 * (time.perf_counter() - t))
    assert [p.name.split(".")[0] for p in out.glob("*.npz")] == ["box"]
    assert not (out / ".partial").exists()
