"""Planning for one table (``plan_for_placement``), timed by part: the grasp trials (with the
passes its fallbacks add) and the robustness rating, with the fingers kept 5 mm above the
table (the default since commit 2e4f74c) and, side by side on the same tables, 1 cm like the
palm (the baseline: the whole hand 1 cm up, as before).

    PYTHONPATH=python .venv/bin/python benchmarks/bench_placement_planning.py
    PYTHONPATH=python .venv/bin/python benchmarks/bench_placement_planning.py --quick

Per bundled object (the development set: tuned on), ``--drops`` resting poses drawn with
their probabilities (seed 0). Issue 20's goal is under 3 s per object and placement. The
header names the commit and the load: compare the ratio of one run, not times across runs.

``--shared-medial-axis``: instead, every table of an object planned (with its robustness) on
its own medial axis, as each plan_for_placement call computes it, against one medial axis per
object (``table_medial_axis``, as ``matgrasp execute`` does), alternating object by object;
checks that both give the same grasps and robustness to the bit.
"""

from __future__ import annotations

import argparse
import os
import pathlib
import subprocess
import sys
import time

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).parent))
import unseen_objects  # noqa: E402

import matgrasp  # noqa: E402
from matgrasp.execution.placement import (FINGER_TABLE_CLEARANCE, TABLE_CLEARANCE,  # noqa: E402
                                          by_resting_pose, dropped_placements, plan_for_placement,
                                          table_medial_axis)
from matgrasp.planning.robustness import with_robustness  # noqa: E402


def timed_plan(mesh, placement, finger_clearance: float, **options):
    """(grasp set, planning s, robustness s) of one table."""
    t = time.perf_counter()
    gs = plan_for_placement(mesh, placement, finger_clearance=finger_clearance, robustness=False, **options)
    planned = time.perf_counter() - t
    t = time.perf_counter()
    gs = with_robustness(gs, mesh, "armar3_right")
    return gs, planned, time.perf_counter() - t


def passes(gs) -> str:
    """Which of plan_for_placement's passes the kept grasps come from."""
    p = gs.info["parameters"]
    return "every seed" if p["max_seeds"] is None else "leaning" if p["top_down_tilt"] else "first"


def shared_medial_axis(objs, drops: int, options) -> None:
    """Each object's tables (its ``drops`` drawn resting poses, each once) planned with a medial
    axis per table, then with one per object (its time included); prints seconds and whether
    the grasp sets are identical."""
    print("| object | tables | own medial axis per table: s | one per object: s | ratio | the same grasps |")
    print("|---|---|---|---|---|---|")
    total = np.zeros(2)
    for obj in objs:
        mesh = matgrasp.prepare(matgrasp.load_mesh(obj.path, units=obj.units, target_size=obj.target_size))
        tables = [pl for pl, _ in by_resting_pose(dropped_placements(mesh.mesh, drops, seed=0))]  # as execute plans
        t = time.perf_counter()
        own = [plan_for_placement(mesh, pl, **options) for pl in tables]
        t_own = time.perf_counter() - t
        t = time.perf_counter()
        ma = table_medial_axis(mesh, samples=options.get("samples"))
        shared = [plan_for_placement(mesh, pl, medial_axis=ma, **options) for pl in tables]
        t_shared = time.perf_counter() - t
        same = all(np.array_equal(getattr(a, f), getattr(b, f), equal_nan=True) for a, b in zip(own, shared)
                   for f in ("poses", "joint_values", "epsilon", "force_closure", "robustness"))
        total += (t_own, t_shared)
        print(f"| {obj.name} | {len(tables)} | {t_own:.1f} | {t_shared:.1f} | {t_own / t_shared:.2f}x | "
              f"{'yes' if same else 'NO'} |", flush=True)
    print(f"\nall: {total[0]:.1f} s -> {total[1]:.1f} s ({total[0] / max(total[1], 1e-9):.2f}x)")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--names", nargs="*", default=None, help="bundled objects (default: all eight)")
    ap.add_argument("--drops", type=int, default=1, help="resting poses drawn per object")
    ap.add_argument("--shared-medial-axis", action="store_true",
                    help="a medial axis per table against one per object (see above)")
    ap.add_argument("--quick", action="store_true", help="one object, 16 seeds (seconds): a smoke test")
    args = ap.parse_args(argv)
    objs = [o for o in unseen_objects.objects("dev", ["bundled"]) if args.names is None or o.name in args.names]
    options = {}
    if args.quick:
        objs, args.drops, options = objs[:1], 1, {"max_seeds": 16}
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True,
                            cwd=pathlib.Path(__file__).parent).stdout.strip() or "?"
    print(f"commit {commit}; load average {os.getloadavg()[0]:.2f}; bundled objects (dev, tuned on); "
          f"{args.drops} drop(s) each; ARMAR-IIIb hand", flush=True)
    if args.shared_medial_axis:
        shared_medial_axis(objs, args.drops, options)
        return 0
    settings = (("fingers 1 cm (before)", TABLE_CLEARANCE), ("fingers 5 mm", FINGER_TABLE_CLEARANCE))
    print("| object | drop | " + " | ".join(f"{n}: force closure, pass, plan s + robustness s" for n, _ in settings)
          + " |")
    print("|---|---|" + "---|" * len(settings))
    totals = np.zeros((len(settings), 2))
    for obj in objs:
        mesh = matgrasp.load_mesh(obj.path, units=obj.units, target_size=obj.target_size)
        for d, placement in enumerate(dropped_placements(mesh, args.drops, seed=0)):
            cells = []
            for k, (_, finger) in enumerate(settings):
                gs, planned, robust = timed_plan(mesh, placement, finger, **options)
                totals[k] += (planned, robust)
                cells.append(f"{int(gs.force_closure.sum())}, {passes(gs)}, {planned:.1f} + {robust:.1f}")
            print(f"| {obj.name} | {d} | " + " | ".join(cells) + " |", flush=True)
    n = len(objs) * args.drops
    print()
    for (name, _), (planned, robust) in zip(settings, totals):
        print(f"{name}: planning {planned:.1f} s + robustness {robust:.1f} s for {n} tables, "
              f"{(planned + robust) / max(n, 1):.1f} s per table")
    before, after = totals.sum(axis=1)
    print(f"ratio (before / after): {before / max(after, 1e-9):.2f}x")
    return 0


if __name__ == "__main__":
    sys.exit(main())
