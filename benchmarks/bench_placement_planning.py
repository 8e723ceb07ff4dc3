"""Planning for one table (``plan_for_placement``), timed by part: the grasp trials (with the
passes its fallbacks add) and the robustness rating, with the fingers kept 5 mm above the
table (the default since commit 2e4f74c) and, side by side on the same tables, 1 cm like the
palm (the baseline: the whole hand 1 cm up, as before).

    PYTHONPATH=python .venv/bin/python benchmarks/bench_placement_planning.py
    PYTHONPATH=python .venv/bin/python benchmarks/bench_placement_planning.py --quick

Per bundled object (the development set: tuned on), ``--drops`` resting poses drawn with
their probabilities (seed 0). Issue 20's goal is under 3 s per object and placement. The
header names the commit and the load: compare the ratio of one run, not times across runs.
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
                                          dropped_placements, plan_for_placement)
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


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--names", nargs="*", default=None, help="bundled objects (default: all eight)")
    ap.add_argument("--drops", type=int, default=1, help="resting poses drawn per object")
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
