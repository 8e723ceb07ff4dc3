"""Grasp execution on the simulated ARMAR-IIIb: success over seeded placements of every bundled
object, in three conditions with the ground-truth object pose:
(a) open loop without calibration error, (b) open loop with it, (c) the arm's self-calibration
on the wrist marker and visual servoing, with it (servo_error; servo_error_uncalibrated: the
servo alone, as the paper); and (d) = (c) with the object's pose estimated from the head
cameras (matgrasp.perception).

Per object: placed as matgrasp.execution.placement.placement_for says (the paper's set-up:
moon and star upright on cardboard, the clown on a pedestal; data/objects/placements.json),
planned for that table (plan_for_placement, seed 0), then --trials placements on the table
(+-5 cm, random yaw; it comes to rest), grasp selection once per placement, one attempt per condition, judged
by the simulator's ground truth (rose >= 0.08 m, < 2 cm slip in the hand, >= 2 hand parts in
contact), then the shake test (m g along 6 directions) on the held ones.

    PYTHONPATH=python .venv/bin/python benchmarks/bench_execution.py [--objects bottle mug]
        [--trials 10] [--seed 0] [--figures benchmarks/figures]

Prints one row per object and condition and a total. Wall times come from a shared 2-core
machine: read them as rough.
"""

from __future__ import annotations

import argparse
import collections
import time

import numpy as np

import matgrasp
from matgrasp.execution.placement import Placement, placement_for, plan_for_placement
from matgrasp.execution.trials import CONDITIONS, run_trials, trial_line
from matgrasp.planning.resting import pose_with_up
from matgrasp.resources import bundled_objects


def _as_modelled(mesh) -> Placement:
    return Placement(pose_with_up(mesh, (0, 0, 1)), note="as modelled")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--objects", nargs="*", default=None)
    ap.add_argument("--trials", type=int, default=10)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--figures", default=None, help="folder for execution_<object>_<condition>.png frames")
    ap.add_argument("--verbose", action="store_true", help="one line per attempt")
    ap.add_argument("--paper-planner", action="store_true",
                    help="plan without the table and put every object down as modelled (z up), as before the "
                         "placements: the baseline")
    ap.add_argument("--conditions", nargs="*", default=list(CONDITIONS), choices=list(CONDITIONS))
    ap.add_argument("--quick", action="store_true", help="tiny inputs (seconds): a smoke test that the benchmark still runs, no figure")
    args = ap.parse_args(argv)
    if args.quick:
        args.objects, args.trials, args.conditions = ["bottle"], 1, ["open_loop"]
    objects = bundled_objects()
    names = args.objects or list(objects)
    from matgrasp.robot import load_robot
    robot = load_robot()
    rows = []
    t_all = time.perf_counter()
    conditions = tuple(args.conditions)
    database = None
    if any(c.endswith("perception") for c in conditions):
        from matgrasp.execution.command import _perception_database
        database = _perception_database([objects[n] for n in names], None, print)
    for name in names:
        mesh = matgrasp.load_mesh(objects[name])
        if args.paper_planner:  # the baseline protocol: no table in planning, objects as modelled
            placement = _as_modelled(mesh)
            gs = matgrasp.plan_grasps(mesh, hand="armar3_right", seed=args.seed)
        else:
            placement = placement_for(mesh, name)
            gs = plan_for_placement(mesh, placement, seed=args.seed)
        trials = run_trials(mesh, gs, name=name, trials=args.trials, seed=args.seed, conditions=conditions,
                            placement=placement,
                            robot=robot, database=database, pictures=args.figures, picture_conditions=("servo_error",),
                            progress=(lambda t: print("  " + trial_line(t), flush=True)) if args.verbose else None)
        rows.append((name, trials))
        for c in conditions:
            ts = [t for t in trials if t.condition == c]
            ok = sum(t.success for t in ts)
            shake = sum(bool(t.shake_held) for t in ts)
            reasons = collections.Counter(t.reason for t in ts if not t.success)
            done = [t for t in ts if t.record.completed]
            sim_s = np.mean([t.record.total_sim_seconds for t in done]) if done else float("nan")
            wall_s = np.mean([t.wall_seconds for t in ts])
            sel_s = np.mean([t.select_seconds for t in ts])
            servo = [t.record.servo_errors for t in ts if t.record.servo_errors]
            servo_txt = (f"{1000 * np.median([s[0] for s in servo]):.1f} -> {1000 * np.median([s[-1] for s in servo]):.1f}"
                         if servo else "-")
            med = lambda xs: np.nanmedian(xs) if any(np.isfinite(xs)) else np.nan
            hand_err = med([t.hand_error for t in ts])
            cal_err = med([t.calibrated_hand_error for t in ts])
            cal_s = [t.record.sim_seconds.get("calibrate", 0.0) for t in done]
            cal_txt = f"{1000 * cal_err:.1f} ({np.mean(cal_s):.1f} s)" if np.isfinite(cal_err) else "-"
            grasp_err = med([t.grasp_error for t in ts])
            print(f"| {name} | {c} | {ok}/{len(ts)} | {shake}/{len(ts)} | {1000 * hand_err:.1f} | {cal_txt} | "
                  f"{1000 * grasp_err:.1f} | {servo_txt} | "
                  f"{len(servo)}/{len(ts)} | {sim_s:.1f} | {wall_s:.1f} | {sel_s:.1f} | {dict(reasons)} |", flush=True)
    print()
    print("| condition | success | success where a grasp was selected | shake ok | per object |")
    print("|---|---|---|---|---|")
    for c in conditions:
        ts = [t for _, tt in rows for t in tt if t.condition == c]
        ok = sum(t.success for t in ts)
        picked = [t for t in ts if t.record.grasp >= 0 or t.record.tried]  # a grasp was selected
        shake = sum(bool(t.shake_held) for t in ts)
        per = ", ".join(f"{name} {sum(t.success for t in tt if t.condition == c)}" for name, tt in rows)
        print(f"| {c} | {ok}/{len(ts)} ({100 * ok / max(1, len(ts)):.0f} %) | {ok}/{len(picked)} "
              f"({100 * ok / max(1, len(picked)):.0f} %) | {shake}/{len(ts)} | {per} |")
    perceived = [t for _, tt in rows for t in tt if np.isfinite(t.pose_error)]
    if perceived:
        e = np.array([t.pose_error for t in perceived]) * 1000
        r = np.degrees([t.rotation_error for t in perceived])
        missed = sum(t.reason == "not_recognized" for _, tt in rows for t in tt)
        print(f"perceived poses: {len(perceived)} ({missed} not recognised); translation median {np.median(e):.2f} "
              f"/ p95 {np.percentile(e, 95):.2f} mm, rotation median {np.nanmedian(r):.2f} / p95 "
              f"{np.nanpercentile(r, 95):.2f} deg")
    print(f"total wall {time.perf_counter() - t_all:.0f} s")


if __name__ == "__main__":
    print("| object | condition | success | shake ok | calibration error mm (median) | after self-calibration mm "
          "(median; robot time) | hand off the grasp mm (median) | servo error mm first -> last (median) | marker seen | "
          "sim s / attempt | wall s / attempt | select s | failures |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    main()
