"""Floating-hand benchmark: do the planner's force-closure grasps hold in physics?

For every bundled object: plan (seed 0), then on the floating-hand rig (matgrasp.sim) close
each chosen grasp with a squeeze, lift 0.10 m against gravity, hold, and shake (m g along 6
directions). Grasps tested per object: the 10 force-closure grasps of largest epsilon, the 10
around the median epsilon, up to --per-object force-closure grasps in all (seeded sample), and
up to --non-fc grasps that are not force closure. Prints one table row per object.

    PYTHONPATH=python .venv/bin/python benchmarks/bench_floating_hand.py [--objects mug box]
        [--friction 1.0] [--squeeze 0.15] [--per-object 40] [--non-fc 20] [--close planned|full]
        [--meshes ../shared/meshes/banana.obj ...] [--decomposition auto|vhacd|coacd]

--close full drives every finger DoF toward its upper limit with the force limit instead of
to the planned values, so each joint stops only where it meets the object (distal joints go on
after the proximal ones stop, GraspIt's auto-grasp): what a closing model with squeeze would
find. --meshes takes other meshes; one whose largest extent exceeds 0.3 m is taken as unitless
and scaled to 0.12 m.

Timings come from a shared 2-core machine: read them as rough.
"""

from __future__ import annotations

import argparse
import collections
import pathlib
import time

import numpy as np

import matgrasp
from matgrasp.resources import bundled_objects
from matgrasp.sim import FloatingHandRig, PhysicsSettings, sim_object


def chosen_grasps(gs, per_object: int, non_fc: int, rng):
    fc = np.flatnonzero(gs.force_closure)
    by_eps = fc[np.argsort(-gs.epsilon[fc], kind="stable")]
    top = by_eps[:10]
    mid = len(by_eps) // 2
    median = by_eps[max(0, mid - 5):mid + 5]
    rest = np.setdiff1d(by_eps, np.concatenate([top, median]))
    extra = rng.permutation(rest)[:max(0, per_object - len(top) - len(median))]
    others = np.flatnonzero(~gs.force_closure)
    others = rng.permutation(others)[:non_fc]
    return top, np.setdiff1d(median, top), extra, others


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--objects", nargs="*", default=None)
    ap.add_argument("--friction", type=float, default=1.0)
    ap.add_argument("--squeeze", type=float, default=0.15)
    ap.add_argument("--per-object", type=int, default=40)
    ap.add_argument("--non-fc", type=int, default=20)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--close", choices=("planned", "full"), default="planned")
    ap.add_argument("--meshes", nargs="*", default=None)
    ap.add_argument("--decomposition", default="auto")
    ap.add_argument("--quick", action="store_true", help="tiny inputs (seconds): a smoke test that the benchmark still runs, no figure")
    args = ap.parse_args(argv)
    if args.quick:
        args.objects, args.per_object, args.non_fc = ["bottle"], 2, 1
    objects = dict(bundled_objects())
    if args.meshes:
        objects = {pathlib.Path(m).stem: pathlib.Path(m) for m in args.meshes}
    names = args.objects or list(objects)
    settings = PhysicsSettings(friction=args.friction)
    print(f"close {args.close}, friction {args.friction}, squeeze {args.squeeze} rad, hand kp {settings.hand_kp} N m/rad, "
          f"max torque {settings.hand_max_torque} N m")
    print("| object | mass kg | parts | FC held | top-10 held | median-10 held | FC shake ok | non-FC held | "
          "wall s/trial | sim s/trial | failures (FC) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    totals = collections.Counter()
    for name in names:
        rng = np.random.default_rng(args.seed)
        mesh = matgrasp.load_mesh(objects[name])
        extent = float(np.max(mesh.vertices.max(0) - mesh.vertices.min(0)))
        if extent > 0.3:
            mesh = matgrasp.load_mesh((np.asarray(mesh.vertices) * (0.12 / extent), np.asarray(mesh.faces)))
        gs = matgrasp.plan_grasps(mesh, hand="armar3_right", seed=args.seed)
        obj = sim_object(mesh, name, friction=args.friction, decomposition=args.decomposition)
        rig = FloatingHandRig(obj, settings=settings)
        top, median, extra, others = chosen_grasps(gs, args.per_object, args.non_fc, rng)
        results = {}
        sim_seconds = 0.0
        t0 = time.perf_counter()
        for g in np.concatenate([top, median, extra, others]).astype(int):
            q = gs.joint_values[g]
            if args.close == "full":
                q = np.where([d != "palm_flexion" for d in rig.dofs], rig.model.actuator_ctrlrange[:, 1], q)
            results[g] = rig.trial(gs.poses[g], q, squeeze=args.squeeze)
            sim_seconds += float(rig.data.time)  # each trial starts from time 0 (mj_resetData)
        wall = (time.perf_counter() - t0) / max(1, len(results))
        sim_t = sim_seconds / max(1, len(results))  # measured: simulated seconds per trial
        fc = np.concatenate([top, median, extra]).astype(int)
        held = lambda ids: sum(results[g].held for g in ids)
        shake = sum(bool(results[g].shake_held) for g in fc)
        fails = collections.Counter(results[g].reason for g in fc if not results[g].held)
        print(f"| {name} | {obj.mass:.3f} | {len(obj.decomposition)} | {held(fc)}/{len(fc)} | {held(top)}/{len(top)} | "
              f"{held(median)}/{len(median)} | {shake}/{len(fc)} | {held(others)}/{len(others)} | {wall:.2f} | "
              f"{sim_t:.1f} | {dict(fails)} |", flush=True)
        totals.update(fc_held=held(fc), fc=len(fc), top=held(top), ntop=len(top), med=held(median),
                      nmed=len(median), shake=shake, other=held(others), nother=len(others))
    t = totals
    print(f"| all | | | {t['fc_held']}/{t['fc']} ({100 * t['fc_held'] / max(1, t['fc']):.0f} %) | "
          f"{t['top']}/{t['ntop']} | {t['med']}/{t['nmed']} | {t['shake']}/{t['fc']} | "
          f"{t['other']}/{t['nother']} ({100 * t['other'] / max(1, t['nother']):.0f} %) | | | |")


if __name__ == "__main__":
    main()
