"""Candidate-generation benchmark: filtering + neighbourhoods + PCA + candidates.

    python benchmarks/bench_candidates.py [--spheres 100000] [--repeat 5]

Times local_symmetry and candidate_grasps (the C++ stage) on a MAT of about --spheres
spheres of a real mesh (default: the YCB mustard bottle from ../shared, else the bundled
bottle) at r_N = 0.01 m and at 0.03 m, median of --repeat runs.
"""

import argparse
import pathlib
import statistics
import time

import numpy as np

import matgrasp

ROOT = pathlib.Path(__file__).resolve().parents[1]


def main():
    shared = ROOT.parent / "shared" / "meshes" / "mustard_bottle.obj"
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--mesh", default=str(shared if shared.exists() else ROOT / "data" / "objects" / "bottle.obj"))
    p.add_argument("--spheres", type=int, default=100_000)
    p.add_argument("--repeat", type=int, default=5)
    p.add_argument("--quick", action="store_true", help="tiny inputs (seconds): a smoke test that the benchmark still runs, no figure")
    a = p.parse_args()
    if a.quick:
        a.spheres, a.repeat = 2000, 1
    mesh = matgrasp.load_mesh(a.mesh)
    ma = matgrasp.medial_axis(mesh, samples=a.spheres)
    print(f"# candidates on {pathlib.Path(a.mesh).name}: {len(ma):,} spheres, median of {a.repeat}\n")
    print("| r_N m | k | passed filter | axis | rim | inside | candidates | symmetry s | candidates s | total s |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for r_n, k in [(0.01, 0.0), (0.03, 0.0), (0.01, 0.5)]:
        ts, tc = [], []
        for _ in range(a.repeat):
            t = time.perf_counter()
            sym = matgrasp.local_symmetry(ma, r_n=r_n, k=k)
            ts.append(time.perf_counter() - t)
            t = time.perf_counter()
            c = matgrasp.candidate_grasps(ma, r_n=r_n, k=k, symmetry=sym)
            tc.append(time.perf_counter() - t)
        cls = sym.classes
        s, cc = statistics.median(ts), statistics.median(tc)
        print(f"| {r_n} | {k} | {int(sym.passed.sum()):,} | {int(np.sum(cls == 'axis')):,} | "
              f"{int(np.sum(cls == 'plane_rim')):,} | {int(np.sum(cls == 'plane_inside')):,} | {len(c):,} | "
              f"{s:.4f} | {cc:.4f} | {s + cc:.4f} |")


if __name__ == "__main__":
    main()
