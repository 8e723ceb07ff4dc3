"""Whole-planning benchmark: plan_grasps (MAT through GraspSet) on every mesh of ../shared/meshes.

    python benchmarks/bench_plan.py [--hand armar3_right] [--size 0.12]

Unitless meshes are scaled to a largest extent of --size metres; the YCB scans are in metres.
Prints a Markdown table: candidates, force-closure grasps, best and median epsilon, per-stage
times and the grasp test's candidates per second.
"""

import argparse
import pathlib

import numpy as np

import matgrasp

ROOT = pathlib.Path(__file__).resolve().parents[1]
YCB = {"banana", "mug", "mustard_bottle", "power_drill"}


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--meshes", default=str(ROOT.parent / "shared" / "meshes"))
    p.add_argument("--hand", default="armar3_right")
    p.add_argument("--size", type=float, default=0.12)
    p.add_argument("--quick", action="store_true", help="tiny inputs (seconds): a smoke test that the benchmark still runs, no figure")
    a = p.parse_args()
    files_limit = 1 if a.quick else None
    files = sorted(q for q in pathlib.Path(a.meshes).glob("*") if q.suffix in (".obj", ".off"))[:files_limit]
    if not files and a.quick:
        files = [ROOT / "data" / "objects" / "bottle.obj"]
    if not files:
        raise SystemExit(f"no meshes in {a.meshes}")
    hand = matgrasp.load_hand(a.hand)
    print("| mesh | triangles | spheres | candidates (axis / rim) | force closure | best eps | median eps "
          "| MAT s | test s | total s | candidates/s |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for f in files:
        mesh = matgrasp.load_mesh(f, target_size=None if f.stem in YCB else a.size)
        gs = matgrasp.plan_grasps(mesh, hand)
        c, s = gs.info["counts"], gs.info["seconds"]
        e = gs.epsilon[gs.force_closure]
        best = f"{e.max():.4f}" if len(e) else "-"
        median = f"{np.median(e):.4f}" if len(e) else "-"
        print(f"| {f.stem} | {len(mesh.faces):,} | {c['spheres']:,} | {c['tried']} ({c['axis_candidates']} / "
              f"{c['rim_candidates']}) | {c['force_closure']} | {best} | {median} | {s['medial_axis']:.2f} | "
              f"{s['trials']:.2f} | {s['total']:.2f} | {c['tried'] / s['trials']:.0f} |", flush=True)


if __name__ == "__main__":
    main()
