"""Batch planning on the local pool: inputs, grid, failures recorded, resume, atomic outputs,
timeouts and crashes, a killed run and Ctrl-C (matgrasp.batch)."""

import dataclasses
import json
import os
import pathlib
import shutil
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

import matgrasp
from matgrasp.batch import expand_inputs, expand_grid, parameters_hash, parse_grid, plan_many
from matgrasp.batch import isolation
from matgrasp.batch.isolation import run_isolated
from matgrasp.batch.parameters import base_parameters
from matgrasp.resources import bundled_objects
from processes import children, group_members

# The array fields of a GraspSet (everything but dof_names and info, which holds timings).
_ARRAYS = [f.name for f in dataclasses.fields(matgrasp.GraspSet) if f.name not in ("dof_names", "info", "status")]

# Small plans keep the file fast; the batch logic does not depend on their size.
FAST = dict(samples=2000, max_seeds=2)
PYTHON_DIR = str(pathlib.Path(matgrasp.__file__).resolve().parents[1])


def write_obj(path, V, F):
    with open(path, "w") as f:
        f.writelines(f"v {float(x)!r} {float(y)!r} {float(z)!r}\n" for x, y, z in V)
        f.writelines(f"f {a + 1} {b + 1} {c + 1}\n" for a, b, c in F)
    return path


def mesh_arrays(name):
    m = matgrasp.load_mesh(bundled_objects()[name])
    return np.asarray(m.vertices), np.asarray(m.faces)


def same_grasps(a, b):
    """Bit-identical planning results (info holds timings, which differ run to run)."""
    def equal(x, y):  # NaN (the volume of a grasp without closure) equals NaN
        return x.dtype == y.dtype and np.array_equal(x, y, equal_nan=x.dtype.kind == "f")
    return all(equal(getattr(a, k), getattr(b, k)) for k in _ARRAYS) and np.array_equal(a.status, b.status)


def leftovers(out_dir):
    """Anything in out_dir that is not a finished output, the manifest or the lock file."""
    expected = {"manifest.json", "manifest.csv", ".matgrasp-batch.lock"}
    return sorted(p.name for p in pathlib.Path(out_dir).iterdir()
                  if p.name not in expected and not (p.suffix == ".npz" and not p.name.startswith(".")))


@pytest.fixture
def objects(tmp_path):
    """Three good objects, a file that is no mesh, an open mesh no repair makes a solid of and a
    mug in millimetres read as metres (a unit mistake)."""
    d = tmp_path / "objects"
    d.mkdir()
    for name in ("box", "bottle", "star"):
        shutil.copy(bundled_objects()[name], d / f"{name}.obj")
    (d / "broken.obj").write_text("this is not a mesh\nv 1 2\nf 1 2 3 4 5\n")
    # open and beyond repair (a box with holes is made solid on load): a flat sheet
    write_obj(d / "open.obj", np.array([[0, 0, 0], [0.1, 0, 0], [0.1, 0.1, 0], [0, 0.1, 0]], float),
              np.array([[0, 1, 2], [0, 2, 3]]))
    V, F = mesh_arrays("mug")
    write_obj(d / "mug_in_mm.obj", V * 1000.0, F)
    return d


# --- inputs and parameters (no cluster) ------------------------------------------------------

def test_inputs_from_folders_and_lists_get_unique_names(tmp_path):
    for sub in ("a/google_16k", "b/google_16k"):
        (tmp_path / sub).mkdir(parents=True)
        shutil.copy(bundled_objects()["box"], tmp_path / sub / "textured.obj")
    shutil.copy(bundled_objects()["star"], tmp_path / "star.obj")
    (tmp_path / "notes.md").write_text("not an object")
    listing = tmp_path / "objects.txt"
    listing.write_text("# the database\n\na/google_16k/textured.obj\nb/google_16k/textured.obj units=mm\n"
                       f"{tmp_path / 'star.obj'}\nstar.obj\n")
    objs = expand_inputs([listing])
    assert [o.name for o in objs] == ["a__google_16k__textured", "b__google_16k__textured", "star"]
    assert [o.units for o in objs] == [None, "mm", None]  # star listed twice: planned once
    assert all(os.path.isabs(o.path) for o in objs)
    # A folder: its meshes only, sorted, not its subfolders unless recursive.
    assert [o.name for o in expand_inputs([tmp_path])] == ["star"]
    assert len(expand_inputs([tmp_path], recursive=True)) == 3
    assert [o.units for o in expand_inputs([tmp_path / "star.obj"], units=0.001)] == [0.001]


def test_bad_inputs_raise_value_errors_naming_inputs(tmp_path):
    with pytest.raises(ValueError, match="inputs: no such file or folder: .*nowhere.obj"):
        expand_inputs([tmp_path / "nowhere.obj"])
    with pytest.raises(ValueError, match="inputs: no mesh files"):
        expand_inputs([tmp_path])
    with pytest.raises(ValueError, match="inputs: give at least one"):
        expand_inputs([])
    listing = tmp_path / "l.txt"
    listing.write_text("missing.stl\n")
    with pytest.raises(ValueError, match=r"l.txt:1: .*missing.stl"):
        expand_inputs([listing])
    with pytest.raises(ValueError, match="out_dir"):
        plan_many([bundled_objects()["box"]], None)
    with pytest.raises(ValueError, match="workers"):
        plan_many([bundled_objects()["box"]], tmp_path / "o", workers=0)
    with pytest.raises(ValueError, match="alternatives"):
        plan_many([bundled_objects()["box"]], tmp_path / "o", workers=2, scheduler="tcp://127.0.0.1:1")
    with pytest.raises(ValueError, match="scheduler must be an address"):
        plan_many([bundled_objects()["box"]], tmp_path / "o", scheduler="localhost")
    with pytest.raises(ValueError, match="hand"):
        plan_many([bundled_objects()["box"]], tmp_path / "o", hand="no_such_hand")
    assert not (tmp_path / "o").exists()  # nothing is created before the arguments are checked


def test_grid_parsing_order_and_parameter_hash():
    grid = parse_grid(["mu=0.3,0.5", "r_N=0.005,0.01"])
    assert grid == {"mu": [0.3, 0.5], "r_n": [0.005, 0.01]}
    settings = expand_grid(base_parameters(), grid)
    assert [(s["r_n"], s["mu"]) for s in settings] == [(0.005, 0.3), (0.005, 0.5), (0.01, 0.3), (0.01, 0.5)]
    hashes = {parameters_hash(s) for s in settings}
    assert len(hashes) == 4
    # Integers and floats of the same value are the same setting; every parameter counts.
    assert parameters_hash(base_parameters(k=0)) == parameters_hash(base_parameters(k=0.0))
    for change in (dict(r_n=0.02), dict(k=0.1), dict(mu=0.4), dict(seed=1), dict(samples=1000),
                   dict(max_seeds=None), dict(hand="parallel_jaw")):
        assert parameters_hash(base_parameters(**change)) != parameters_hash(base_parameters())
    for bad, what in ((["x=1"], "unknown parameter 'x'"), (["mu"], "NAME=V1"), (["mu="], "no values"),
                      (["mu=0.5,0.5"], "repeated"), (["k=2"], "k must lie in"), (["r_n=-1"], "r_n must be positive"),
                      (["mu=1", "mu=2"], "given twice"), (["mu=a"], "must be a number")):
        with pytest.raises(ValueError, match=what):
            parse_grid(bad)


# --- isolation of one object -----------------------------------------------------------------

def _segfault():
    import ctypes
    ctypes.string_at(0)


def _allocate(n):
    return len(bytearray(n))


def _boom():
    raise ValueError("bad object")


def test_isolated_call_turns_crash_hang_error_and_memory_into_outcomes():
    assert run_isolated(sum, ([1, 2, 3],)).value == 6
    err = run_isolated(_boom)
    assert (err.kind, err.error_type, err.message) == ("error", "ValueError", "bad object")
    # One child serves call after call (an error does not end it); a crash ends it.
    first = run_isolated(os.getpid).value
    assert run_isolated(os.getpid).value == first != os.getpid()
    crash = run_isolated(_segfault)
    assert crash.kind == "crashed" and "SIGSEGV" in crash.message
    assert run_isolated(os.getpid).value != first  # the next call got a fresh child
    t = time.perf_counter()
    hang = run_isolated(time.sleep, (30,), timeout=0.3)
    assert hang.kind == "timeout" and time.perf_counter() - t < 5
    t = time.perf_counter()
    with pytest.raises(KeyboardInterrupt):
        run_isolated(time.sleep, (30,), should_stop=lambda: time.perf_counter() - t > 0.3, poll=0.05)
    assert time.perf_counter() - t < 5
    # 8 GiB of address space more than the process has: refused inside the child only.
    big = run_isolated(_allocate, (8 << 30,), memory_limit=2 << 30)
    assert big.kind == "error" and big.error_type == "MemoryError"
    assert len(children(os.getpid())) == 1  # killed and crashed children were reaped
    isolation.shutdown()
    assert children(os.getpid()) == []


# --- batches on the local pool -------------------------------------------------------------

def test_batch_records_failures_and_plans_the_rest(objects, tmp_path):
    out = tmp_path / "out"
    result = plan_many([objects], out, workers=2, **FAST)
    by = {r["object"]: r for r in result.records}
    assert sorted(by) == ["bottle", "box", "broken", "mug_in_mm", "open", "star"]
    for name in ("broken", "open"):
        assert by[name]["status"] == "failed" and by[name]["error"].startswith("MeshError"), by[name]
        assert by[name]["output"] == "" and not list(out.glob(f"{name}.*"))
    assert "not closed" in by["open"]["error"] or "boundary" in by["open"]["error"], by["open"]["error"]
    # The unit mistake: a 120 m mug is refused by the planner's scale check, with the fix.
    unit = by["mug_in_mm"]
    assert unit["status"] == "failed" and "120.5 m across" in unit["error"] and "--units mm" in unit["error"], unit
    for name in ("box", "bottle", "star"):
        r = by[name]
        assert r["status"] == "ok" and r["force_closure"] > 0 and 0 < r["median_epsilon"] <= r["best_epsilon"]
        mesh = matgrasp.load_mesh(bundled_objects()[name])
        assert r["content_hash"] == matgrasp.mesh_hash(mesh)
        saved = matgrasp.GraspSet.load(out / r["output"])
        # The same grasps as planning in this process: isolation and workers change nothing.
        assert same_grasps(saved, matgrasp.plan_grasps(mesh, threads=1, **FAST))
        assert r["best_epsilon"] == float(saved.epsilon[saved.force_closure].max())
        assert saved.info["batch"]["content_hash"] == r["content_hash"]
    assert leftovers(out) == []
    doc = json.loads((out / "manifest.json").read_text())
    assert [(d["object"], d["status"]) for d in doc["records"]] == [(r["object"], r["status"]) for r in result.records]
    csv_lines = (out / "manifest.csv").read_text().splitlines()
    assert len(csv_lines) == 7 and csv_lines[0].startswith("object,source,units,content_hash,params_hash")
    assert result.counts()["failed"] >= 2 and len(result.failures) == result.counts()["failed"]
    table = result.summary()
    assert "6 of 6 tasks" in table and "broken" in table and "MeshError" in table
    assert result.workers == 2 and children(os.getpid()) == []  # the pool ended and reaped its children


def test_rerun_skips_done_objects_replans_changed_ones_and_force_redoes(tmp_path):
    d = tmp_path / "objects"
    d.mkdir()
    for name in ("box", "star"):
        shutil.copy(bundled_objects()[name], d / f"{name}.obj")
    (d / "broken.obj").write_text("garbage")
    out = tmp_path / "out"
    first = {r["object"]: r for r in plan_many([d], out, workers=2, **FAST).records}
    stamps = {p.name: p.stat().st_mtime_ns for p in out.glob("*.npz")}
    assert len(stamps) == 2

    second = {r["object"]: r for r in plan_many([d], out, workers=2, **FAST).records}
    assert {n: r["status"] for n, r in second.items()} == {"box": "skipped", "star": "skipped", "broken": "failed"}
    for n in ("box", "star"):  # reused numbers are the recorded ones
        assert second[n]["best_epsilon"] == first[n]["best_epsilon"] and second[n]["output"] == first[n]["output"]
    assert {p.name: p.stat().st_mtime_ns for p in out.glob("*.npz")} == stamps

    V, F = mesh_arrays("box")  # same name, new content: replanned into the same file name
    write_obj(d / "box.obj", V * 1.1, F)
    third = {r["object"]: r for r in plan_many([d], out, workers=2, **FAST).records}
    assert third["box"]["status"] == "ok" and third["star"]["status"] == "skipped"
    assert third["box"]["content_hash"] != first["box"]["content_hash"]
    assert len(list(out.glob("*.npz"))) == 2

    forced = plan_many([d], out, workers=2, force=True, **FAST).records
    assert [r["status"] for r in forced] == ["ok", "failed", "ok"]  # box, broken, star
    assert leftovers(out) == []


def test_grid_sweep_writes_one_output_per_setting(tmp_path):
    out = tmp_path / "out"
    result = plan_many([bundled_objects()["box"]], out, workers=2, grid={"r_n": [0.01, 0.02], "mu": [0.3, 0.6]},
                       **FAST)
    assert [(r["r_n"], r["mu"]) for r in result.records] == [(0.01, 0.3), (0.01, 0.6), (0.02, 0.3), (0.02, 0.6)]
    assert len({r["params_hash"] for r in result.records}) == 4
    for r in result.records:
        gs = matgrasp.GraspSet.load(out / r["output"])
        assert r["output"] == f"box.{r['params_hash']}.npz"
        assert (gs.info["parameters"]["r_n"], gs.info["parameters"]["mu"]) == (r["r_n"], r["mu"])
    # A rerun with a wider grid plans only the new settings and keeps the old records.
    again = plan_many([bundled_objects()["box"]], out, workers=2, grid={"r_n": [0.01, 0.02], "mu": [0.3, 0.6, 0.9]},
                      **FAST)
    assert sorted(r["status"] for r in again.records) == ["ok", "ok", "skipped", "skipped", "skipped", "skipped"]
    assert len(json.loads((out / "manifest.json").read_text())["records"]) == 6


def test_timeout_is_recorded_and_leaves_no_partial_file(tmp_path):
    out = tmp_path / "out"
    # 200,000 samples of the mug: a medial axis of about 2 s on the fastest machine we know
    # (20 s here), 40x the timeout, so the plan cannot finish first on any machine.
    result = plan_many([bundled_objects()["mug"]], out, workers=2, timeout=0.05, samples=200000)
    (r,) = result.records
    assert r["status"] == "timeout" and "0.05 s" in r["error"] and r["seconds"] < 10
    assert leftovers(out) == [] and not list(out.glob("*.npz"))


def test_a_task_stopped_by_the_batch_returns_a_record_and_leaves_nothing(tmp_path, monkeypatch):
    # The batch's stop event set while a worker plans: the child is killed and the task ends
    # with a record (a KeyboardInterrupt out of a Dask executor thread would be printed as an
    # unhandled error with its traceback). The mug with 200,000 samples cannot finish before
    # the first poll of the event (see the timeout test).
    from matgrasp.batch import task as task_module
    from matgrasp.batch.runner import make_tasks
    out = tmp_path / "out"
    (task,) = make_tasks([bundled_objects()["mug"]], str(out), samples=200000)
    monkeypatch.setattr(task_module, "_stop_signal", lambda event: (lambda: True))
    record = task_module.run_task(task, "matgrasp-batch-stop-test")
    assert record["status"] == "failed" and record["error"] == "stopped: the batch was interrupted"
    assert not os.path.exists(task.partial_dir) and not list(out.glob("*.npz"))


def test_ctrl_c_in_a_script_stops_the_local_pool_within_a_second(tmp_path):
    # The mug's plan takes several times the box's and starts first (largest file first);
    # interrupted once the box is written, the mug's child is killed: no output of it ever
    # appears, and no child is left.
    from matgrasp.batch import BatchInterrupted
    d = tmp_path / "objects"
    d.mkdir()
    for name in ("mug", "box"):
        shutil.copy(bundled_objects()[name], d / f"{name}.obj")
    out = tmp_path / "out"
    sent = []

    def interrupt_after_first_output():
        while not list(out.glob("*.npz")):
            time.sleep(0.02)
        sent.append(time.perf_counter())
        os.kill(os.getpid(), signal.SIGINT)

    import threading
    threading.Thread(target=interrupt_after_first_output, daemon=True).start()
    t = time.perf_counter()
    with pytest.raises(BatchInterrupted) as stopped:
        plan_many([d], out, workers=2, samples=50000, max_seeds=2)
    # LOCAL_POLL is 0.1 s; a second covers killing and reaping the child on a loaded machine.
    assert time.perf_counter() - sent[0] < 1.0
    assert stopped.value.result.interrupted and {r["object"] for r in stopped.value.result.records} <= {"box"}
    assert children(os.getpid()) == [] and not (out / ".partial").exists()
    time.sleep(1.5 * (time.perf_counter() - t))  # left running, the mug would be written by now
    assert [p.name.split(".")[0] for p in out.glob("*.npz")] == ["box"]


# --- the command line: a killed run and Ctrl-C ------------------------------------------------

def _batch_process(args, **kw):
    env = dict(os.environ, PYTHONPATH=PYTHON_DIR)
    return subprocess.Popen([sys.executable, "-m", "matgrasp.batch", *map(str, args)], env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            start_new_session=True, **kw)  # its own process group, like a terminal job


def _wait_for_outputs(out, n, proc, limit=60):
    t = time.monotonic()
    while time.monotonic() - t < limit:
        if len(list(out.glob("*.npz"))) >= n:
            return
        assert proc.poll() is None, proc.communicate()
        time.sleep(0.05)
    raise AssertionError(f"fewer than {n} outputs after {limit} s")


@pytest.fixture
def six_objects(tmp_path):
    d = tmp_path / "objects"
    d.mkdir()
    for name in ("box", "bottle", "star", "moon", "dog", "clown"):
        shutil.copy(bundled_objects()[name], d / f"{name}.obj")
    return d


FAST_ARGS = ["--samples", "2000", "--max-seeds", "2", "--workers", "1"]


def _settle(pgid):
    t = time.monotonic()
    while group_members(pgid) and time.monotonic() - t < 10:
        time.sleep(0.1)
    return group_members(pgid)


def test_ctrl_c_then_a_killed_run_then_a_rerun_that_completes(six_objects, tmp_path):
    """One object folder through the two ways a run ends early, then to the end."""
    out = tmp_path / "out"
    # 1. Ctrl-C in a terminal: SIGINT to every process of the job.
    proc = _batch_process([six_objects, "-o", out, *FAST_ARGS])
    _wait_for_outputs(out, 1, proc)
    t = time.monotonic()
    os.killpg(proc.pid, signal.SIGINT)
    stdout, stderr = proc.communicate(timeout=60)
    assert time.monotonic() - t < 30
    assert proc.returncode == 1, stderr
    assert "interrupted after" in stderr and "Traceback" not in stderr, stderr
    assert _settle(proc.pid) == []  # workers and their plans are gone
    assert leftovers(out) == []
    files = {p.name for p in out.glob("*.npz")}
    recorded = {r["output"] for r in json.loads((out / "manifest.json").read_text())["records"]}
    assert recorded <= files and 1 <= len(files) < 6  # the manifest lists only what exists; it stopped early

    # 2. The job killed outright (SIGKILL to the driver, its workers and their children).
    proc = _batch_process([six_objects, "-o", out, *FAST_ARGS])
    _wait_for_outputs(out, len(files) + 1, proc)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait(10)
    assert _settle(proc.pid) == []
    survived = {p.name: p.stat().st_mtime_ns for p in out.glob("*.npz")}
    assert len(files) < len(survived) < 6, survived
    for name in survived:
        matgrasp.GraspSet.load(out / name)  # every file present is complete

    # 3. A rerun plans only what is missing.
    proc = _batch_process([six_objects, "-o", out, *FAST_ARGS])
    stdout, stderr = proc.communicate(timeout=120)
    assert proc.returncode == 0, stderr
    doc = json.loads((out / "manifest.json").read_text())
    status = {r["object"]: r["status"] for r in doc["records"]}
    assert sorted(status) == ["bottle", "box", "clown", "dog", "moon", "star"]
    assert list(status.values()).count("skipped") == len(survived)
    assert all(s in ("ok", "skipped") for s in status.values())
    assert {p.name: p.stat().st_mtime_ns for p in out.glob("*.npz") if p.name in survived} == survived
    assert len(list(out.glob("*.npz"))) == 6 and leftovers(out) == []
    assert "6 of 6 tasks" in stdout


def test_command_reports_bad_input_with_exit_code_3(tmp_path, capsys):
    import argparse
    from matgrasp.batch.command import add_batch_command, cmd_batch
    common = argparse.ArgumentParser(add_help=False)  # as cli.py builds it: shared options, its formatter
    common.add_argument("--verbose", action="store_true", default=argparse.SUPPRESS)
    parser = argparse.ArgumentParser(prog="matgrasp", parents=[common])
    add_batch_command(parser.add_subparsers(dest="command"), [common], argparse.ArgumentDefaultsHelpFormatter)
    box = str(bundled_objects()["box"])
    for argv, what in ((["--grid", "x=1"], "unknown parameter 'x'"), (["--workers", "0"], "workers must be"),
                       (["--timeout", "-1"], "timeout must be"), (["--memory-limit", "0"], "--memory-limit"),
                       (["--r-n", "0"], "r_n must be positive")):
        args = parser.parse_args(["batch", box, "-o", str(tmp_path / "o"), *argv])
        assert args.run is cmd_batch
        assert cmd_batch(args) == 3
        assert what in capsys.readouterr().err
    args = parser.parse_args(["batch", str(tmp_path / "missing.obj"), "-o", str(tmp_path / "o")])
    assert cmd_batch(args) == 3 and "no such file" in capsys.readouterr().err
    assert not (tmp_path / "o").exists()
