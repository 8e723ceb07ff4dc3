"""Whole-planning benchmark: plan_grasps (MAT through GraspSet) per hand, on every mesh of
../shared/meshes (not tuned on) or on the bundled objects (--bundled: the hands were tuned on them).

    python benchmarks/bench_plan.py [--hand armar3_right barrett_bh8_282 ...] [--size 0.12] [--bundled]

Unitless meshes are scaled to a largest extent of --size metres; the YCB scans are in metres.
Each hand plans with its own patch_grid (3 for the grippers' flat pads, 0 for round fingertips,
the planner's default); --patch-grid overrides it for every hand. Prints per hand a Markdown table: candidates,
force-closure grasps, best and median epsilon, per-stage times (wall) and the grasp test's
candidates per second; then one summary row per hand: planning s per object (wall, median and
largest, and the process's CPU s), force-closure grasps per second of planning.
"""

import argparse
import pathlib
import time

import numpy as np

import matgrasp
from matgrasp.resources import bundled_objects

ROOT = pathlib.Path(__file__).resolve().parents[1]
YCB = {"banana", "mug", "mustard_bottle", "power_drill"}

def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--meshes", default=str(ROOT.parent / "shared" / "meshes"))
    p.add_argument("--bundled", action="store_true", help="the bundled objects instead of --meshes")
    p.add_argument("--hand", nargs="+", default=["armar3_right"])
    p.add_argument("--patch-grid", type=int, default=-1, help="for every hand (default -1: each hand's own, 3 for a "
                   "gripper's flat pads, else 0)")
    p.add_argument("--size", type=float, default=0.12)
    p.add_argument("--quick", action="store_true", help="tiny inputs (seconds): a smoke test that the benchmark still runs, no figure")
    a = p.parse_args()
    files_limit = 1 if a.quick else None
    if a.bundled:
        files = [pathlib.Path(f) for f in bundled_objects().values()][:files_limit]
    else:
        files = sorted(q for q in pathlib.Path(a.meshes).glob("*") if q.suffix in (".obj", ".off"))[:files_limit]
    if not files and a.quick:
        files = [ROOT / "data" / "objects" / "bottle.obj"]
    if not files:
        raise SystemExit(f"no meshes in {a.meshes}")
    meshes = {f.stem: matgrasp.load_mesh(f, target_size=None if f.stem in YCB or a.bundled else a.size) for f in files}
    summary = []
    for name in a.hand:
        hand = matgrasp.load_hand(name)
        patch = int(matgrasp._core._resolved_patch_grid(hand, matgrasp.planning.trial.trial_options(patch_grid=a.patch_grid)))
        print(f"\n## {name} (patch_grid {patch})\n")
        print("| mesh | triangles | spheres | candidates (axis / rim) | force closure | best eps | median eps "
              "| MAT s | test s | total s | candidates/s |")
        print("|---|---|---|---|---|---|---|---|---|---|---|")
        walls, cpus, fcs = [], [], 0
        for stem, mesh in meshes.items():
            t, c0 = time.perf_counter(), time.process_time()
            gs = matgrasp.plan_grasps(mesh, hand, patch_grid=patch)
            walls.append(time.perf_counter() - t)
            cpus.append(time.process_time() - c0)
            c, s = gs.info["counts"], gs.info["seconds"]
            fcs += c["force_closure"]
            e = gs.epsilon[gs.force_closure]
            best = f"{e.max():.4f}" if len(e) else "-"
            median = f"{np.median(e):.4f}" if len(e) else "-"
            print(f"| {stem} | {len(mesh.faces):,} | {c['spheres']:,} | {c['tried']} ({c['axis_candidates']} / "
                  f"{c['rim_candidates']}) | {c['force_closure']} | {best} | {median} | {s['medial_axis']:.2f} | "
                  f"{s['trials']:.2f} | {s['total']:.2f} | {c['tried'] / s['trials']:.0f} |", flush=True)
        summary.append((name, patch, len(walls), np.median(walls), max(walls), np.median(cpus), fcs / sum(walls)))
    print("\n| hand | patch_grid | objects | planning s per object: median / largest (wall) | CPU s median | "
          "force-closure grasps per s |")
    print("|---|---|---|---|---|---|")
    for name, patch, n, med, worst, cpu, rate in summary:
        print(f"| {name} | {patch} | {n} | {med:.2f} / {worst:.2f} | {cpu:.2f} | {rate:.0f} |")


if __name__ == "__main__":
    main()
