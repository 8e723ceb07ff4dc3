#!/usr/bin/env python3
"""IK benchmark on TRAC-IK's protocol (Beeson and Ames, Humanoids 2015; its README): random
reachable poses (FK of uniformly random joint vectors within the limits), tolerance 1e-5 (m and
rad), 5 ms budget per pose, no collision checks. Prints success and mean / p95 time for, in
one run on the same poses:

  dls      plain damped least squares from mid-range, no restarts (the baseline)
  lm-py    matgrasp's solve_ik with its Python loop on Pinocchio (native=False: the loop before
           it went to C++)
  lm       matgrasp's solve_ik: LM with the joint-limit active set, random restarts (C++ loop)
  lm-1     the same step from one start (no restarts)
  batch    solve_ik_batch over all poses at once (time per pose = batch time / poses)

The budget and the times use the wall clock (--clock wall, TRAC-IK's choice) or this
thread's CPU time (--clock cpu: on a shared, loaded machine the wall clock also counts the time
other processes hold the cores).

Usage: PYTHONPATH=python .venv/bin/python benchmarks/bench_ik.py [--poses 10000] [--frame gcp]
       [--clock wall cpu]
"""

import argparse
import time

import numpy as np

from matgrasp.robot import load_robot, solve_ik, solve_ik_batch, solve_ik_dls


def row(name, ok, seconds, iterations):
    ok, s = np.asarray(ok), np.asarray(seconds) * 1e3
    print(f"{name:12s} {100 * ok.mean():8.2f} {s.mean():9.3f} {np.percentile(s, 95):9.3f} {np.median(s):9.3f} "
          f"{np.mean(iterations):8.1f}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--poses", type=int, default=10000)
    ap.add_argument("--chain", default="torso_right_arm")
    ap.add_argument("--frame", default="gcp")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--clock", nargs="+", choices=["wall", "cpu"], default=["wall", "cpu"])
    ap.add_argument("--quick", action="store_true", help="tiny inputs (seconds): a smoke test that the benchmark still runs, no figure")
    args = ap.parse_args()
    if args.quick:
        args.poses = 50
    chain = load_robot().chain(args.chain)
    targets = chain.batch_fk(chain.random_q(args.poses, seed=args.seed), args.frame)
    print(f"chain {args.chain} ({chain.num_dofs} DoF), frame {args.frame}, {args.poses} poses, tol 1e-5, budget 5 ms")
    print(f"{'solver':12s} {'solved %':>8s} {'mean ms':>9s} {'p95 ms':>9s} {'median':>9s} {'iters':>8s}")
    for clock_name in args.clock:
        clock = time.perf_counter if clock_name == "wall" else time.thread_time
        for name, f in (("dls", lambda T: solve_ik_dls(chain, T, args.frame, timeout=0.005, clock=clock)),
                        ("lm-py", lambda T: solve_ik(chain, T, args.frame, timeout=0.005, clock=clock, native=False)),
                        ("lm", lambda T: solve_ik(chain, T, args.frame, timeout=0.005, clock=clock)),
                        ("lm-1", lambda T: solve_ik(chain, T, args.frame, timeout=0.005, max_restarts=0, clock=clock))):
            res, seconds = [], []
            for T in targets:     # timed from outside: the native loop's own figure leaves out Python's part
                t = clock()
                res.append(f(T))
                seconds.append(clock() - t)
            row(f"{name} ({clock_name})", [r.success for r in res], seconds, [r.iterations for r in res])
    t = time.perf_counter()
    b = solve_ik_batch(chain, targets, args.frame)
    dt = time.perf_counter() - t
    print(f"{'batch (wall)':12s} {100 * b.success.mean():8.2f} {1e3 * dt / len(targets):9.4f} {'-':>9s} {'-':>9s} "
          f"{b.iterations.mean():8.1f}   ({dt:.2f} s for all {len(targets)})")


if __name__ == "__main__":
    main()
