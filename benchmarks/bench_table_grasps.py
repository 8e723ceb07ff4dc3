"""Force-closure grasps of objects lying on the table as they fell, per hand: fingers that stop
on the table where the hand was placed (lift_off_support off, the baseline) against the hand
lifted off the table until its closed posture clears it (on, the default), side by side in one
run on the same placements.

    PYTHONPATH=python .venv/bin/python benchmarks/bench_table_grasps.py --split dev --hands armar3_right robotiq_2f85
    PYTHONPATH=python .venv/bin/python benchmarks/bench_table_grasps.py --quick

Per object, ``--drops`` resting poses are drawn with their probabilities (as bench_unseen
draws them, with its seed per object; until commit 31661bc every object was drawn with
``--seed`` itself, so those runs planned other tables than bench_unseen's) and planned with
``plan_for_placement`` (fingers 5 mm and the palm 1 cm above the table since commit 2e4f74c,
the whole hand 1 cm before; top-down and plane-normal approaches; where 256 seeds give fewer than 100 force-closure grasps, the same
seeds with leaning top-down approaches, then every seed; no robustness rating). The tried
counts differ where one way reaches 100 force-closure grasps in a pass and the other falls
back to the next. Reports, per hand, the force-closure grasps per table both ways, the
tables with none, and the planning time. The header names the commit, the load and whether
the split was tuned on.
"""

from __future__ import annotations

import argparse
import pathlib
import subprocess
import sys
import time

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).parent))
import unseen_objects  # noqa: E402

import matgrasp  # noqa: E402
from matgrasp.execution.placement import dropped_placements, plan_for_placement  # noqa: E402


def plan_counts(mesh, placement, hand, patch_grid: int, lift: bool, max_seeds=None):
    """(force-closure grasps, grasps tried, seconds) of one table."""
    t0 = time.perf_counter()
    seeds = {} if max_seeds is None else {"max_seeds": max_seeds}
    gs = plan_for_placement(mesh, placement, hand=hand, robustness=False, patch_grid=patch_grid,
                            lift_off_support=lift, **seeds)
    return int(gs.force_closure.sum()), len(gs), time.perf_counter() - t0


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--split", default="dev", choices=unseen_objects.SPLITS)
    ap.add_argument("--sources", nargs="*", default=["random", "shared", "bundled"],
                    choices=["random", "shared", "bundled"])
    ap.add_argument("--per-source", type=int, default=6, help="objects drawn from each source (seeded)")
    ap.add_argument("--drops", type=int, default=1, help="resting poses drawn per object")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--hands", nargs="*", default=["armar3_right", "robotiq_2f85", "barrett_bh8_282"])
    ap.add_argument("--patch-grid", type=int, default=None,
                    help="N x N patch contacts for every hand (default: each hand's own, 3 for a gripper, 0 "
                         "for the others, as planning does)")
    ap.add_argument("--max-seeds", type=int, default=None,
                    help="seeds per table (default: plan_for_placement's, every seed where few grasps hold)")
    ap.add_argument("--names", nargs="*", default=None,
                    help="only these objects of the draw (each keeps its drawn poses: a row reproduced alone)")
    ap.add_argument("--quick", action="store_true", help="one bundled object, one hand (seconds): a smoke test")
    args = ap.parse_args(argv)
    if args.quick:
        args.split, args.sources, args.per_source, args.drops, args.hands = "dev", ["bundled"], 1, 1, ["parallel_jaw"]
        args.max_seeds = 4
    objs = unseen_objects.objects(args.split, args.sources, per_source=args.per_source, seed=args.seed)
    unknown = sorted(set(args.names or ()) - {o.name for o in objs})
    if unknown:
        ap.error(f"--names: not in this draw: {', '.join(unknown)} (the draw: {', '.join(o.name for o in objs)})")
    # Each object's poses are drawn with bench_unseen's seed for it (the run's seed x 1000 + its
    # place in the draw): with the same --split, --sources, --per-source and --seed, the tables
    # here are the ones bench_unseen executes on.
    seeds = {o.name: args.seed * 1000 + i for i, o in enumerate(objs)}
    objs = [o for o in objs if args.names is None or o.name in args.names]
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True,
                            cwd=pathlib.Path(__file__).parent).stdout.strip() or "?"
    print(f"commit {commit}; load average {open('/proc/loadavg').read().split()[0]}; split {args.split} "
          f"({'tuned on' if args.split == 'dev' else 'never tuned on'}); {len(objs)} objects, {args.drops} drop(s) "
          f"each (seed {args.seed})", flush=True)
    tables = []
    for obj in objs:
        mesh = matgrasp.load_mesh(obj.path, units=obj.units, target_size=obj.target_size)
        for k, placement in enumerate(dropped_placements(mesh, args.drops, seed=seeds[obj.name])):
            tables.append((f"{obj.name}#{k}", mesh, placement))
    summary = []
    for hand_name in args.hands:
        hand = matgrasp.load_hand(hand_name)
        # the hand's own patch_grid unless given: 3 for a gripper, 0 for a hand with round fingertips
        grid = -1 if args.patch_grid is None else args.patch_grid
        grid = int(matgrasp._core._resolved_patch_grid(hand, matgrasp.planning.trial.trial_options(patch_grid=grid)))
        print(f"\n{hand_name} (patch_grid {grid})\n| table | FC stopped on the table (tried) | FC lifted off it (tried) |")
        print("|---|---|---|")
        before, after, secs = [], [], [0.0, 0.0]
        for label, mesh, placement in tables:
            b, nb, sb = plan_counts(mesh, placement, hand, grid, lift=False, max_seeds=args.max_seeds)
            a, na, sa = plan_counts(mesh, placement, hand, grid, lift=True, max_seeds=args.max_seeds)
            before.append(b)
            after.append(a)
            secs[0] += sb
            secs[1] += sa
            print(f"| {label} | {b} ({nb}) | {a} ({na}) |", flush=True)
        before, after = np.array(before), np.array(after)
        summary.append(f"| {hand_name} | {len(tables)} | {int((before == 0).sum())} | {int((after == 0).sum())} | "
                       f"{np.median(before):.0f} | {np.median(after):.0f} | {int((after < before).sum())} | "
                       f"{secs[1] / max(secs[0], 1e-9):.2f} |")
    print("\n| hand | tables | none FC, stopped | none FC, lifted | median FC, stopped | median FC, lifted "
          "| tables that lost FC grasps | planning time, lifted / stopped |")
    print("|---|---|---|---|---|---|---|---|")
    print("\n".join(summary))


if __name__ == "__main__":
    main()
