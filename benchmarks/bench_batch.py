"""Batch planning throughput: 100 objects on 1 and 2 workers against a plain serial loop.

The objects are scaled copies and stretched variants of the bundled objects and, where the
developer folder ../shared/meshes exists, of its real meshes (skipped cleanly otherwise),
written as OBJ files so the batch reads them like any database. Prints objects per minute,
the 2-worker speed-up and the overhead of plan_many on 1 worker against the loop
``for path in files: plan_grasps(load_mesh(path), threads=1).save(...)``.

    PYTHONPATH=python .venv/bin/python benchmarks/bench_batch.py [--objects 100] [--samples 10000] [--repeat 3]

Each run is a fresh interpreter; its wall-clock time includes everything the user waits for
(start-up, the pool's threads and their child interpreters, hashing, the manifest), and its
CPU time is that of all its processes. The machine's speed drifts by up to a third within
minutes (the same serial loop measured 38 and 49 s CPU ten minutes apart; the same 2-worker
batch 41 and 66 s CPU half an hour apart), so --repeat runs the rounds again and again, every
other one in reverse order, and reports each round's ratios and their median: a ratio within
one round compares runs a minute apart. `--runs serial,2` keeps the two runs of the ratio
next to each other.
"""

from __future__ import annotations

import argparse
import os
import pathlib
import resource
import shutil
import subprocess
import sys
import tempfile
import time

import numpy as np

import matgrasp
from matgrasp.batch import plan_many
from matgrasp.resources import bundled_objects

SHARED_MESHES = pathlib.Path(__file__).resolve().parents[1].parent / "shared" / "meshes"
STRETCH = 1.25  # a variant is the base stretched by this much along one axis


def write_obj(path, V, F):
    with open(path, "w") as f:
        f.writelines(f"v {x:.9g} {y:.9g} {z:.9g}\n" for x, y, z in V)
        f.writelines(f"f {a + 1} {b + 1} {c + 1}\n" for a, b, c in F)


def base_meshes():
    """Name -> (V, F) in metres: the bundled objects, then the shared real meshes scaled to a
    13 cm largest extent (they are unitless or YCB metres)."""
    bases = {}
    for name, path in bundled_objects().items():
        m = matgrasp.load_mesh(path)
        bases[name] = (np.asarray(m.vertices), np.asarray(m.faces))
    if SHARED_MESHES.is_dir():
        for path in sorted(SHARED_MESHES.glob("*.o*")):
            if path.suffix in (".obj", ".off"):
                m = matgrasp.load_mesh(path, target_size=0.13)
                bases[f"shared_{path.stem}"] = (np.asarray(m.vertices), np.asarray(m.faces))
    else:
        print(f"note: {SHARED_MESHES} not found; variants of the bundled objects only")
    return bases


def make_objects(folder: pathlib.Path, count: int):
    """``count`` OBJ files: each base in turn, at largest extents from 9 to 17 cm, every
    other one stretched along x, y or z; returns their paths."""
    bases = list(base_meshes().items())
    per_base = -(-count // len(bases))
    paths = []
    for i in range(count):
        name, (V, F) = bases[i % len(bases)]
        j = i // len(bases)
        size = 0.09 + 0.08 * j / max(per_base - 1, 1)
        W = V - V.mean(axis=0)
        axis = (j % 4) - 1  # -1: no stretch
        if axis >= 0:
            W = W.copy()
            W[:, axis] *= STRETCH
        W *= size / np.ptp(W, axis=0).max()
        W[:, 2] -= W[:, 2].min()  # resting on z = 0 like the bundled objects
        path = folder / f"{name}_v{j:02d}.obj"
        write_obj(path, W, F)
        paths.append(path)
    return paths


def make_tiny(folder: pathlib.Path, count: int):
    """``count`` 12-triangle boxes of 5-7 cm: plans of a few ms, so that what a batch adds to
    each object (scheduling, the child interpreter, hashing, the manifest) stands out."""
    V = np.array([[x, y, z] for x in (0, .05) for y in (0, .04) for z in (0, .06)], float)
    F = np.array([[0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5], [0, 4, 5], [0, 5, 1],
                  [2, 3, 7], [2, 7, 6], [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3]])
    for i in range(count):
        write_obj(folder / f"tiny_{i:03d}.obj", V * (1 + 0.4 * i / max(count - 1, 1)), F)


def overhead_probe(args, work: pathlib.Path, sizes=(1, 50)) -> None:
    """Fixed and per-object cost of plan_many on 1 worker beyond a serial loop, from batches
    of tiny objects of two sizes (a straight-line fit through the two differences)."""
    diffs = {}
    for n in sizes:
        folder = work / f"tiny_{n}" / "objects"
        shutil.rmtree(folder.parent, ignore_errors=True)
        folder.mkdir(parents=True)
        make_tiny(folder, n)
        probe = argparse.Namespace(samples=400, max_seeds=1)
        ws, cs = measured(probe, "serial", folder.parent)
        wb, cb = measured(probe, "1", folder.parent)
        diffs[n] = (wb - ws, cb - cs)
        print(f"  {n:>3} tiny objects: serial {ws:.2f} s wall {cs:.2f} s CPU; plan_many 1 worker "
              f"{wb:.2f} s wall {cb:.2f} s CPU", flush=True)
    a, b = sizes
    for i, what in enumerate(("wall", "CPU")):
        per = (diffs[b][i] - diffs[a][i]) / (b - a)
        fixed = diffs[a][i] - a * per
        print(f"plan_many beyond the serial loop ({what}): {fixed:.2f} s per batch + {1000 * per:.1f} ms per object")


def serial_loop(folder: pathlib.Path, out: pathlib.Path, params) -> None:
    out.mkdir(parents=True, exist_ok=True)
    for p in sorted(folder.glob("*.obj")):
        gs = matgrasp.plan_grasps(matgrasp.load_mesh(p), threads=1, **params)
        gs.save(out / f"{p.stem}.npz")


def batch(folder, out, workers, params) -> None:
    result = plan_many([folder], out, workers=workers, progress=False, **params)
    c = result.counts()
    assert c["ok"] == len(result.records), c  # a benchmark of failures would measure nothing


def measured(args, run, work):
    """Wall and CPU seconds (user + system, of the process and everything it started: the
    pool's child interpreters) of one run in a fresh interpreter, so each pays
    its own start-up, as a user would."""
    cmd = [sys.executable, __file__, "--inner", run, "--work-dir", str(work),
           "--samples", str(args.samples), "--max-seeds", str(args.max_seeds)]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t = time.perf_counter()
    subprocess.run(cmd, check=True)
    wall = time.perf_counter() - t
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--objects", type=int, default=100)
    ap.add_argument("--samples", type=int, default=10000, help="surface samples per object (default: %(default)s)")
    ap.add_argument("--max-seeds", type=int, default=32, help="(default: %(default)s)")
    ap.add_argument("--runs", default="serial,1,2", help="which to run: serial and/or worker counts, or none")
    ap.add_argument("--work-dir", default=None, help="keep objects and outputs here (default: a temporary folder)")
    ap.add_argument("--repeat", type=int, default=1, help="rounds of the runs, for the medians of their ratios")
    ap.add_argument("--overhead-probe", action="store_true",
                    help="also measure the fixed and per-object cost of plan_many with tiny objects")
    ap.add_argument("--inner", default=None, help=argparse.SUPPRESS)  # one run, in the child interpreter
    ap.add_argument("--quick", action="store_true", help="tiny inputs (seconds): a smoke test that the benchmark still runs, no figure")
    args = ap.parse_args(argv)
    if args.quick:
        args.objects, args.samples, args.max_seeds, args.runs = 2, 2000, 4, "serial"
    params = dict(samples=args.samples, max_seeds=args.max_seeds)
    work = pathlib.Path(args.work_dir or tempfile.mkdtemp(prefix="bench-batch-"))
    objects = work / "objects"
    if args.inner:
        out = work / f"out_{args.inner}"
        shutil.rmtree(out, ignore_errors=True)
        if args.inner == "serial":
            serial_loop(objects, out, params)
        else:
            batch(objects, out, int(args.inner), params)
        return 0
    shutil.rmtree(objects, ignore_errors=True)
    objects.mkdir(parents=True)
    paths = make_objects(objects, args.objects)
    print(f"{len(paths)} objects in {objects}; samples {args.samples}, max_seeds {args.max_seeds}; "
          f"{os.cpu_count()} cores, load average before: {' '.join(f'{x:.1f}' for x in os.getloadavg())}")
    print("NOTE: the cores are shared with other jobs while this runs; wall times are noisy, CPU times less so.")
    runs = [r for r in args.runs.split(",") if r and r != "none"]
    speedups, overheads = [], []
    for round_ in range(args.repeat):
        if args.repeat > 1:
            print(f"round {round_ + 1} of {args.repeat}")
        rows, wall, cpu = [], {}, {}
        # Odd rounds run in reverse order (serial, 1, 2 then 2, 1, serial): a drift of the
        # machine's speed over a pair of rounds cancels out of their ratios.
        for run in (runs if round_ % 2 == 0 else runs[::-1]):
            wall[run], cpu[run] = measured(args, run, work)
            name = "plain serial loop" if run == "serial" else f"plan_many, {run} worker{'s' if run != '1' else ''}"
            rows.append((name, wall[run], cpu[run]))
            print(f"  {name}: {wall[run]:.1f} s wall, {cpu[run]:.1f} s CPU", flush=True)
        print()
        print(f"{'run':<26}{'wall s':>8}{'objects/min':>13}{'CPU s':>8}")
        for name, w, c in rows:
            print(f"{name:<26}{w:>8.1f}{60 * len(paths) / w:>13.1f}{c:>8.1f}")
        if "2" in wall and "serial" in wall:
            speedups.append(wall["serial"] / wall["2"])
            print(f"2 workers over the plain serial loop (wall): {speedups[-1]:.2f}x (goal >= 1.8x)")
        if "1" in wall and "2" in wall:
            print(f"2-worker speed-up over 1 worker (wall): {wall['1'] / wall['2']:.2f}x")
        if "1" in wall and "serial" in wall:
            overheads.append(100 * (cpu["1"] - cpu["serial"]) / cpu["serial"])
            print(f"overhead of plan_many on 1 worker against the serial loop: wall "
                  f"{100 * (wall['1'] - wall['serial']) / wall['serial']:+.1f} %, CPU {overheads[-1]:+.1f} % (goal < 5 %)")
        print(flush=True)
    if args.repeat > 1 and speedups:
        print(f"median over {args.repeat} rounds: 2 workers over the serial loop {np.median(speedups):.2f}x "
              f"(each: {', '.join(f'{x:.2f}' for x in speedups)})")
    if args.repeat > 1 and overheads:
        print(f"median over {args.repeat} rounds: 1-worker CPU overhead {np.median(overheads):+.1f} % "
              f"(each: {', '.join(f'{x:+.1f}' for x in overheads)})")
    if args.overhead_probe:
        print()
        overhead_probe(args, work)
    print(f"load average after: {' '.join(f'{x:.1f}' for x in os.getloadavg())}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
