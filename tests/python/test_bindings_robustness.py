"""Binding checks that batch runs rely on: long calls release the GIL, memory stays bounded
over many plans, Ctrl-C returns control, and results do not depend on the thread count."""

import dataclasses
import gc
import json
import os
import shutil
import signal
import threading
import time

import numpy as np
import pytest

import matgrasp
from matgrasp.resources import bundled_objects
from processes import children

# The array fields of a GraspSet (everything but dof_names and info, which holds timings).
_ARRAYS = [f.name for f in dataclasses.fields(matgrasp.GraspSet) if f.name not in ("dof_names", "info", "status")]

# A 5 x 4 x 6 cm box of 12 triangles: the cheapest object that still gets grasps tested.
BOX_V = np.array([[x, y, z] for x in (0, .05) for y in (0, .04) for z in (0, .06)], float)
BOX_F = np.array([[0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5], [0, 4, 5], [0, 5, 1],
                  [2, 3, 7], [2, 7, 6], [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3]])


def same_grasps(a, b):
    def eq(x, y):  # NaN (the volume of a grasp without closure) equals NaN
        return x.dtype == y.dtype and np.array_equal(x, y, equal_nan=x.dtype.kind == "f")
    return all(eq(getattr(a, k), getattr(b, k)) for k in _ARRAYS) and np.array_equal(a.status, b.status)


def rss_bytes():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def test_long_calls_release_the_gil_so_two_calls_in_threads_overlap():
    mesh = matgrasp.load_mesh(bundled_objects()["mug"])
    args = dict(samples=12000, seed=0, threads=1)
    spans, results = {}, {}

    def work(i):
        start = time.perf_counter()
        results[i] = matgrasp.medial_axis(mesh, **args)  # one C++ call
        spans[i] = (start, time.perf_counter())

    workers = [threading.Thread(target=work, args=(i,)) for i in (0, 1)]
    for w in workers:
        w.start()
    ticks = []
    while any(w.is_alive() for w in workers):
        ticks.append(time.perf_counter())
        time.sleep(0.001)
    for w in workers:
        w.join()
    ticks = np.array(ticks)
    # A call that held the GIL would let this thread run only at its ends (within the 5 ms
    # switch interval of its start and return), so a tick in the middle half of each call
    # shows it released the GIL, however fast or loaded the machine: no bound on how long.
    for start, end in spans.values():
        quarter = (end - start) / 4
        assert quarter > 0.005, "the call is too quick to tell a held GIL from a released one"
        assert np.any((ticks > start + quarter) & (ticks < end - quarter)), "Python did not run during the call"
    assert max(s for s, _ in spans.values()) < min(e for _, e in spans.values())  # both ran at once
    a, b = results[0], results[1]  # and neither disturbed the other
    assert len(a.radii) > 0 and np.array_equal(a.centers, b.centers) and np.array_equal(a.radii, b.radii)


def test_memory_stays_bounded_over_1000_plans():
    mesh = matgrasp.load_mesh((BOX_V, BOX_F))
    plan = dict(samples=400, max_seeds=1, threads=1)  # the hand is loaded by name each time
    gs = matgrasp.plan_grasps(mesh, **plan)
    assert len(gs) > 0 and gs.force_closure.any()  # the grasp test runs, not only the medial axis
    ma = matgrasp.medial_axis(mesh, samples=plan["samples"])
    ma_bytes = sum(getattr(ma, k).nbytes for k in ("centers", "radii", "object_angles", "touching_indices",
                                                      "touching_offsets"))
    bound = 8 << 20
    # The bound is tight enough to see the smallest thing a plan makes leak every time: its
    # medial axis' arrays (~20 KB here; the Delaunay triangulation behind them is larger).
    assert 1000 * ma_bytes > 2 * bound

    def plans(n):
        for _ in range(n):
            matgrasp.plan_grasps(mesh, **plan)

    plans(50)  # allocator pools and caches settle first
    gc.collect()
    before = rss_bytes()
    workers = [threading.Thread(target=plans, args=(500,)) for _ in range(2)]  # 1000 in all, 2 at a time
    for w in workers:
        w.start()
    for w in workers:
        w.join()
    gc.collect()
    growth = rss_bytes() - before
    assert growth < bound, f"RSS grew {growth / 2**20:.1f} MiB over 1000 plans"


def test_keyboard_interrupt_during_a_long_medial_axis_returns_control():
    mesh = matgrasp.load_mesh(bundled_objects()["mug"])
    t = time.perf_counter()
    reference = matgrasp.medial_axis(mesh, samples=12000, seed=0)
    duration = time.perf_counter() - t
    at = {}

    def interrupt():
        at["sent"] = time.perf_counter()
        os.kill(os.getpid(), signal.SIGINT)

    timer = threading.Timer(duration / 4, interrupt)  # a quarter into the call, on any machine
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        try:
            matgrasp.medial_axis(mesh, samples=12000, seed=0)
        finally:
            at["returned"] = time.perf_counter()
        time.sleep(5)  # an interrupt swallowed by the call would let this run out
    raised = time.perf_counter()
    timer.join()
    # The C++ call runs to its end (it does not poll for signals); Python raises right after.
    assert at["sent"] < at["returned"], "the signal came after the call: nothing was tested"
    assert raised - at["returned"] < 1.0
    again = matgrasp.medial_axis(mesh, samples=12000, seed=0)
    assert np.array_equal(again.centers, reference.centers) and np.array_equal(again.radii, reference.radii)


def test_keyboard_interrupt_during_a_batch_returns_cleanly(tmp_path):
    from matgrasp.batch import BatchInterrupted, plan_many
    d = tmp_path / "objects"
    d.mkdir()
    for name in ("box", "star", "moon", "bottle"):
        shutil.copy(bundled_objects()[name], d / f"{name}.obj")
    out = tmp_path / "out"
    sent = {}

    def interrupt_after_first_output():
        while not list(out.glob("*.npz")):
            time.sleep(0.02)
        sent["at"] = time.perf_counter()
        os.kill(os.getpid(), signal.SIGINT)

    watcher = threading.Thread(target=interrupt_after_first_output, daemon=True)
    watcher.start()
    with pytest.raises(BatchInterrupted) as info:
        plan_many([d], out, workers=2, samples=2000, max_seeds=2)
    returned = time.perf_counter() - sent["at"]
    assert returned < 30, f"control came back {returned:.1f} s after Ctrl-C"
    result = info.value.result
    assert result.interrupted and len(result.records) < 4
    names = {p.name for p in out.iterdir()}
    assert not {n for n in names if n.startswith(".") and n != ".matgrasp-batch.lock"}  # no .partial, no temp
    recorded = {r["output"] for r in json.loads((out / "manifest.json").read_text())["records"]}
    assert recorded <= names
    t = time.monotonic()
    while children(os.getpid()) and time.monotonic() - t < 10:
        time.sleep(0.1)
    assert children(os.getpid()) == []  # workers and their plans are gone
    # And this process goes on as before (the rerun after Ctrl-C is in test_batch.py).
    gs = matgrasp.plan_grasps(matgrasp.load_mesh(bundled_objects()["box"]), samples=2000, max_seeds=2)
    saved = matgrasp.GraspSet.load(out / f"box.{result.records[0]['params_hash']}.npz") if (
        result.records and result.records[0]["object"] == "box") else None
    assert gs.force_closure.any() and (saved is None or same_grasps(gs, saved))


def test_results_do_not_depend_on_the_thread_count():
    for name in ("bottle", "clown"):
        mesh = matgrasp.load_mesh(bundled_objects()[name])
        one = matgrasp.plan_grasps(mesh, samples=6000, max_seeds=6, threads=1)
        two = matgrasp.plan_grasps(mesh, samples=6000, max_seeds=6, threads=2)
        assert len(one) > 0 and one.force_closure.any()
        assert same_grasps(one, two), name
        a = matgrasp.medial_axis(mesh, samples=6000, seed=0, threads=1)
        b = matgrasp.medial_axis(mesh, samples=6000, seed=0, threads=2)
        for k in ("centers", "radii", "object_angles", "touching_indices", "touching_offsets"):
            x, y = getattr(a, k), getattr(b, k)
            assert np.array_equal(x, y, equal_nan=x.dtype.kind == "f"), (name, k)
