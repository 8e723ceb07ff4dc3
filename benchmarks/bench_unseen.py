"""The whole chain on objects it was never tuned on, put down as they fall: load (repairing the
mesh), draw stable resting poses with their probabilities, plan for each table, place at a
random spot and yaw, execute on the simulated ARMAR-IIIb, judge by the simulator's ground truth.

Splits and sources: benchmarks/unseen_objects.py (dev: random 000-499, odd shared meshes;
test: random 500-999, even shared meshes; the bundled objects, tuned on, reported apart with
``--split dev --sources bundled``). Per object, friction against the fingers is drawn in
[0.5, 1.0] and mass in [0.05, 0.5] kg (seeded).

    PYTHONPATH=python .venv/bin/python benchmarks/bench_unseen.py --split test [--per-source 20]
        [--drops 2] [--top 1000] [--condition servo_error] [--quick]

Prints one row per object, then per source and in all: success with its 95 % Wilson interval,
failures by stage and reason, objects with force-closure grasps, time per attempt; the header
names the commit, the machine's load and the split.
"""

from __future__ import annotations

import argparse
import collections
import pathlib
import subprocess
import sys
import time

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).parent))
import unseen_objects  # noqa: E402

import matgrasp  # noqa: E402
from matgrasp.execution.placement import by_resting_pose, dropped_placements, plan_for_placement  # noqa: E402
from matgrasp.execution.sequence import ExecutionOptions  # noqa: E402
from matgrasp.execution.trials import CONDITIONS, run_trials, trial_line, unstarted  # noqa: E402
from matgrasp.execution.command import ARMAR_HAND  # noqa: E402
from matgrasp.execution.floating import attempt_line, run_floating_trials  # noqa: E402


def run_object(obj, drops: int, seed: int, condition: str, robot, log, top=None, database=None,
               options: ExecutionOptions = ExecutionOptions(), neighbours: bool = False, hand: str = ARMAR_HAND,
               patch_grid=None):
    """Trials of one object (list of Trial, or of FloatingAttempt with another ``hand``),
    force-closure counts per drawn pose, the repair."""
    t0 = time.perf_counter()
    try:
        mesh = matgrasp.load_mesh(obj.path, units=obj.units, target_size=obj.target_size)
    except matgrasp.MeshError as e:  # counted as failed attempts: a user's object that never got a grasp
        return unstarted(condition, drops, reason="mesh_refused"), [], f"refused: {e}", time.perf_counter() - t0
    rng = np.random.default_rng([seed, 7])
    friction, mass = float(rng.uniform(0.5, 1.0)), float(rng.uniform(0.05, 0.5))
    trials, fc = [], []
    for g, (placement, count) in enumerate(by_resting_pose(dropped_placements(mesh, drops, seed=seed))):
        extra = {} if patch_grid is None else {"patch_grid": patch_grid}
        gs = plan_for_placement(mesh, placement, hand=hand, seed=0, top=top, neighbours=neighbours, **extra)
        fc.append(int(gs.force_closure.sum()))
        if "neighbours" in gs.info:
            nb = gs.info["neighbours"]
            log(f"    {obj.name} drawn pose {g}: {fc[-1] - nb['force_closure']} force-closure grasps planned, "
                f"+{nb['force_closure']} of their neighbours ({nb['tried']} tried)")
        if not gs.force_closure.any():
            trials += unstarted(condition, count, first=len(trials))
            continue
        if hand != ARMAR_HAND:
            trials += run_floating_trials(mesh, gs, hand, placement, trials=count, seed=seed * 100 + g,
                                          first=len(trials), name=obj.name, mass=mass, friction=friction,
                                          progress=(lambda a: log(f"    {obj.name} {attempt_line(a).strip()}")))
            continue
        trials += run_trials(mesh, gs, name=obj.name, trials=count, seed=seed * 100 + g, conditions=(condition,),
                             robot=robot, placement=placement, first=len(trials), mass=mass, friction=friction,
                             database=database, execution=options,
                             progress=(lambda t: log(f"    {obj.name} {trial_line(t)}")))
    repair = mesh.report.repair_method or "-"
    return trials, fc, repair, time.perf_counter() - t0


def summary(label, rows):
    trials = [t for r in rows for t in r["trials"]]
    n, k = len(trials), sum(t.success for t in trials)
    lo, hi = unseen_objects.wilson(k, n)
    with_fc = sum(1 for r in rows if any(r["fc"]))
    refused = sum(1 for r in rows if str(r["repair"]).startswith("refused"))
    # a floating hand's attempts have no arm stages: "floating/<reason>"
    fails = collections.Counter((t.record.stage if hasattr(t, "record") else "floating", t.reason)
                                for t in trials if not t.success)
    secs = sum(r["seconds"] for r in rows) / max(1, n)
    fail_txt = ", ".join(f"{s}/{why} {c}" for (s, why), c in fails.most_common())
    return (f"| {label} | {len(rows)} | {refused} | {with_fc}/{len(rows)} | {k}/{n} "
            f"({100 * k / max(1, n):.0f} %, 95 % CI {100 * lo:.0f}-{100 * hi:.0f} %) | {secs:.0f} | {fail_txt or '-'} |")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--split", default="test", choices=unseen_objects.SPLITS)
    ap.add_argument("--sources", nargs="*", default=["random", "shared"], choices=["random", "shared", "bundled"])
    ap.add_argument("--per-source", type=int, default=20, help="objects drawn from each source (seeded)")
    ap.add_argument("--drops", type=int, default=2, help="placements per object, each a resting pose drawn")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--top", type=int, default=1000,
                    help="execute from the N force-closure grasps of largest epsilon per table (selection runs IK on "
                         "each until enough are reachable: thousands of unreachable grasps cost minutes; with 150, "
                         "the bundled bottle lying down had none reachable where 5 of its 308 were)")
    ap.add_argument("--condition", default="servo_error", choices=list(CONDITIONS),
                    help="servo_error_perception: the pose from the head cameras, with a view database of every "
                         "object of the run (trained first, minutes)")
    ap.add_argument("--fixed-platform", action="store_true",
                    help="the robot's platform stays where it stands (the baseline of execution/platform's stand)")
    ap.add_argument("--names", nargs="*", default=None,
                    help="run only these objects of the draw (each keeps its seed: a row reproduced alone)")
    ap.add_argument("--neighbours", action="store_true",
                    help="add the force-closure neighbours where a table leaves fewer than 100 force-closure grasps "
                         "(planning/neighbours; off by default, as in plan_for_placement)")
    ap.add_argument("--hand", default=ARMAR_HAND,
                    help="another bundled hand or URDF: executed floating (matgrasp.execution.floating; no arm, "
                         "so --condition does not apply)")
    ap.add_argument("--patch-grid", type=int, default=None,
                    help="plan with N x N patch contacts (default: the hand's own, 3 for a gripper, else 0)")
    ap.add_argument("--quick", action="store_true", help="one bundled object, one drop, open loop (seconds): a smoke test")
    args = ap.parse_args(argv)
    if args.quick:
        args.split, args.sources, args.per_source, args.drops, args.condition = "dev", ["bundled"], 1, 1, "open_loop"
    objs = unseen_objects.objects(args.split, args.sources, per_source=args.per_source, seed=args.seed)
    missing = [s for s in args.sources if s not in {o.source for o in objs}]
    unknown = sorted(set(args.names or ()) - {o.name for o in objs})
    if unknown:
        ap.error(f"--names: not in this draw: {', '.join(unknown)} (the draw: {', '.join(o.name for o in objs)})")
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True,
                            cwd=pathlib.Path(__file__).parent).stdout.strip() or "?"
    print(f"commit {commit}; load average {open('/proc/loadavg').read().split()[0]}; split {args.split} "
          f"({'tuned on' if args.split == 'dev' else 'never tuned on'}); sources {', '.join(args.sources)}"
          + (f" (absent here: {', '.join(missing)})" if missing else "")
          + f"; {len(objs)} objects x {args.drops} drops; condition {args.condition}; top {args.top}; seed {args.seed}"
          + ("; fixed platform" if args.fixed_platform else "") + ("; neighbours" if args.neighbours else "")
          + (f"; hand {args.hand} floating" if args.hand != ARMAR_HAND else "")
          + (f"; patch_grid {args.patch_grid}" if args.patch_grid is not None else ""),
          flush=True)
    from matgrasp.robot import load_robot
    robot = load_robot()
    database = None
    if CONDITIONS[args.condition].get("perception"):
        from matgrasp.perception import ObjectDatabase
        meshes = {}
        for o in objs:
            try:
                meshes[o.name] = matgrasp.load_mesh(o.path, units=o.units, target_size=o.target_size)
            except matgrasp.MeshError:
                pass  # refused: counted as such below
        t0 = time.perf_counter()
        database = ObjectDatabase.train(meshes)
        print(f"perception: view database of {len(meshes)} objects trained in {time.perf_counter() - t0:.0f} s", flush=True)
    print("| object | source | repair | force closure per drawn pose | success | s |")
    print("|---|---|---|---|---|---|")
    rows = []
    for i, obj in enumerate(objs):
        if args.names is not None and obj.name not in args.names:
            continue
        trials, fc, repair, secs = run_object(obj, args.drops, args.seed * 1000 + i, args.condition, robot,
                                              log=lambda s: print(s, flush=True), top=args.top, database=database,
                                              options=ExecutionOptions(move_platform=not args.fixed_platform),
                                              neighbours=args.neighbours, hand=args.hand,
                                              patch_grid=args.patch_grid)
        rows.append(dict(obj=obj, trials=trials, fc=fc, repair=repair, seconds=secs))
        ok = sum(t.success for t in trials)
        print(f"| {obj.name} | {obj.source} | {repair[:70]} | {fc} | {ok}/{len(trials)} | {secs:.0f} |", flush=True)
    print()
    print("| set | objects | refused | with force-closure grasps | lifted | s / attempt | failures (stage/reason) |")
    print("|---|---|---|---|---|---|---|")
    for source in dict.fromkeys(r["obj"].source for r in rows):   # sources --names left out get no row
        print(summary(f"{args.split}: {source}", [r for r in rows if r["obj"].source == source]))
    print(summary(f"{args.split}: all", rows))


if __name__ == "__main__":
    main()
