"""Grasp-test benchmark: candidates per second of matgrasp.try_grasps.

    PYTHONPATH=python python3 benchmarks/bench_grasp_test.py [--mesh M] [--hand H] [--count 200] [--repeat 3]
        [--quick]

Tests --count candidates spread evenly over candidate_grasps(medial_axis(mesh)) (default: the
bundled bottle, the ARMAR hand), with 1 thread and with all threads, method "expanding" and
(1 thread) "hull"; best of --repeat runs. The object is prepared once (matgrasp.prepare: FCL
BVH, CGAL tree), as plan_grasps does; the remaining per-call cost is timed with one candidate
and included in the rates.
"""

import argparse
import os
import pathlib
import time

import numpy as np

import matgrasp

ROOT = pathlib.Path(__file__).resolve().parents[1]


def best(f, repeat):
    t = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        f()
        t.append(time.perf_counter() - t0)
    return min(t)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--mesh", default=str(ROOT / "data" / "objects" / "bottle.obj"))
    p.add_argument("--hand", default="armar3_right")
    p.add_argument("--count", type=int, default=200)
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--quick", action="store_true", help="10 candidates, one run (seconds): a smoke test")
    a = p.parse_args()
    if a.quick:
        a.count, a.repeat = 10, 1
    mesh = matgrasp.prepare(a.mesh)  # the BVH and inside test once, as plan_grasps builds them
    hand = matgrasp.load_hand(a.hand)
    c = matgrasp.candidate_grasps(matgrasp.medial_axis(mesh))
    idx = np.unique(np.linspace(0, len(c) - 1, min(a.count, len(c))).round().astype(int))
    cand = (c.targets[idx], c.approaches[idx], c.orientations[idx])
    n = len(idx)
    print(f"{a.mesh}: {len(mesh.mesh.faces)} faces; hand {a.hand}; {n} of {len(c)} candidates; {os.cpu_count()} CPUs")
    one = tuple(x[:1] for x in cand)
    print(f"setup (1 candidate)        {best(lambda: matgrasp.try_grasps(mesh, hand, one, threads=1), a.repeat) * 1e3:8.1f} ms")
    for label, kw in [("expanding, 1 thread", dict(threads=1)), ("expanding, all threads", dict(threads=0)),
                      ("hull, 1 thread", dict(threads=1, method="hull"))]:
        t = best(lambda: matgrasp.try_grasps(mesh, hand, cand, **kw), a.repeat)
        print(f"{label:26s} {n / t:8.0f} candidates/s")
    r = matgrasp.try_grasps(mesh, hand, cand)
    names, counts = np.unique(r.status, return_counts=True)
    print("status:", ", ".join(f"{k} {v}" for k, v in zip(names, counts)),
          f"; mean contacts {np.mean(np.diff(np.asarray(r.contact_offsets))):.1f}")


if __name__ == "__main__":
    main()
