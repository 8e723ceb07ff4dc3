#!/usr/bin/env python3
"""Reachability-map benchmark: build time and size per sample count, batched query time, and
agreement with IK (with restarts) on poses over the table, plus the horizontal-slice figure.

Agreement protocol: 10,000 poses, positions uniform over the standard scene's table top area
(x, y) and 0-0.3 m above it, orientations uniform on SO(3) (normalised Gaussian quaternions);
truth = solve_ik_batch with random restarts (600 iterations per pose); where a map says
reachable and the batch failed, solve_ik gets a second chance (200 ms of CPU time, random
restarts) before the pose counts as a false positive. False positive: the map says reachable
and IK fails; false negative: IK solves it and the map says no (IK-solvable is a lower bound on
reachable, so the false-negative rate is a lower bound too). Both are given
as a fraction of the map's positives / of the IK-solvable poses, and of all poses.

Usage:
  PYTHONPATH=python .venv/bin/python benchmarks/bench_reachability.py --samples 1e6 1e7
  PYTHONPATH=python .venv/bin/python benchmarks/bench_reachability.py --samples 1e8 --no-agreement
  PYTHONPATH=python .venv/bin/python benchmarks/bench_reachability.py --samples 1e6 1e7 --folded
Options: --resolution POS ORI, --figure PATH (slice of the largest map), --maps DIR (save),
--load-figure MAP.npz (only draw the figure of a saved map).
"""

import argparse
import os
import tempfile
import time

import numpy as np

from matgrasp.robot import (FoldedReachabilityMap, ReachabilityMap, load_robot, solve_ik, solve_ik_batch,
                            standard_scene)


def table_poses(n, seed=0):
    scene = standard_scene()
    rng = np.random.default_rng(seed)
    (w, d, _), (cx, cy) = scene.table_size, scene.table_centre_xy
    lo = [cx - w / 2, cy - d / 2, scene.table_top_height]
    hi = [cx + w / 2, cy + d / 2, scene.table_top_height + 0.3]
    q = rng.normal(size=(n, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    w_, x, y, z = q.T
    R = np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - z * w_), 2 * (x * z + y * w_)], -1),
        np.stack([2 * (x * y + z * w_), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w_)], -1),
        np.stack([2 * (x * z - y * w_), 2 * (y * z + x * w_), 1 - 2 * (x * x + y * y)], -1)], 1)
    T = np.tile(np.eye(4), (n, 1, 1))
    T[:, :3, :3] = R
    T[:, :3, 3] = rng.uniform(lo, hi, (n, 3))
    return T


def slice_figure(m, path, z):
    from matplotlib.figure import Figure
    from matplotlib.patches import Circle, Rectangle
    scene = standard_scene()
    frac, xs, ys = m.slice_fraction(z)
    fig = Figure(figsize=(6.4, 5.6))
    ax = fig.add_subplot()
    r = m.position_resolution
    im = ax.imshow(100 * frac.T, origin="lower", cmap="viridis",
                   extent=(xs[0] - r / 2, xs[-1] + r / 2, ys[0] - r / 2, ys[-1] + r / 2))
    fig.colorbar(im, ax=ax, label="reachable orientation cells (%)")
    (w, d, _), (cx, cy) = scene.table_size, scene.table_centre_xy
    ax.add_patch(Rectangle((cx - w / 2, cy - d / 2), w, d, fill=False, ec="tab:orange", lw=1.5, ls="--"))
    ax.add_patch(Circle((0, 0.158), 0.02, color="r"))
    ax.plot(*scene.object_xy, "w*", ms=12)
    ax.set_xlim(min(xs[0], cx - w / 2) - 0.05, max(xs[-1], cx + w / 2) + 0.05)
    ax.set_ylim(ys[0] - r / 2, max(ys[-1], cy + d / 2) + 0.05)
    ax.set_xlabel("x (m, robot's right)")
    ax.set_ylabel("y (m, forward)")
    ax.set_title(f"{m.chain}/{m.frame} at z = {z:.2f} m ({m.joint_samples:.0e} joint samples)\n"
                 f"table: orange dashes, hip: red dot, object: star")
    fig.savefig(path, dpi=110, bbox_inches="tight")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--samples", type=float, nargs="+", default=[1e6, 1e7])
    ap.add_argument("--resolution", type=float, nargs=2, default=[0.05, 0.2])
    ap.add_argument("--no-agreement", action="store_true")
    ap.add_argument("--poses", type=int, default=10000)
    ap.add_argument("--figure", default=None)
    ap.add_argument("--maps", default=None, help="folder to save the maps in")
    ap.add_argument("--load-figure", default=None)
    ap.add_argument("--folded", action="store_true", help="FoldedReachabilityMap (folded over the hip yaw)")
    ap.add_argument("--quick", action="store_true", help="tiny inputs (seconds): a smoke test that the benchmark still runs, no figure")
    args = ap.parse_args()
    if args.quick:
        args.samples, args.poses = [2e4], 50
    if args.load_figure:
        slice_figure(ReachabilityMap.load(args.load_figure), args.figure, standard_scene().table_top_height + 0.10)
        return
    robot = load_robot()
    chain = robot.chain("torso_right_arm")
    queries = chain.batch_fk(chain.random_q(10000, seed=123), "gcp")
    truth = None
    if not args.no_agreement:
        T_eval = table_poses(args.poses)
        t = time.perf_counter()
        ik = solve_ik_batch(chain, T_eval, "gcp", max_iterations=600)
        truth = ik.success
        print(f"IK truth: {truth.sum()} of {len(truth)} table poses solvable by the batch solver "
              f"({time.perf_counter() - t:.1f} s)", flush=True)
    print(f"{'FoldedReachabilityMap' if args.folded else 'ReachabilityMap'}, "
          f"resolution {args.resolution[0]} m x {args.resolution[1]} rad")
    print(f"{'samples':>9s} {'build s':>8s} {'cells hit':>10s} {'MB mem':>7s} {'MB npz':>7s} {'1st q s':>8s} "
          f"{'query us':>9s}"
          + ("" if truth is None else f" {'map+':>6s} {'FP/map+':>8s} {'FN/IK+':>7s} {'FP/all':>7s} {'FN/all':>7s}"))
    m = None
    for s in args.samples:
        kind = FoldedReachabilityMap if args.folded else ReachabilityMap
        m = kind.build(robot, joint_samples=int(s), resolution=tuple(args.resolution))
        folder = args.maps or tempfile.mkdtemp()
        path = m.save(os.path.join(folder, f"reach_{int(s)}.npz"))
        mb_npz = os.path.getsize(path) / 1e6
        mb_mem = sum(a.nbytes for a in (m.keys, m.counts, getattr(m, "sectors", m.counts[:0]))) / 1e6
        t = time.perf_counter()
        m.is_reachable(queries[:1])  # the first query makes the lookup table
        first = time.perf_counter() - t
        times = []
        for _ in range(5):
            t = time.perf_counter()
            m.is_reachable(queries)
            times.append(time.perf_counter() - t)
        line = (f"{int(s):9d} {m.build_seconds:8.1f} {len(m.keys):10d} {mb_mem:7.1f} {mb_npz:7.1f} {first:8.2f} "
                f"{1e6 * np.median(times) / len(queries):9.3f}")
        if truth is not None:
            pos = m.is_reachable(T_eval)
            for i in np.flatnonzero(pos & ~truth):
                if solve_ik(chain, T_eval[i], "gcp", timeout=0.2, clock=time.thread_time, seed=int(i)).success:
                    truth[i] = True
            fp, fn = pos & ~truth, ~pos & truth
            line += (f" {pos.sum():6d} {fp.sum() / max(pos.sum(), 1):8.3f} {fn.sum() / max(truth.sum(), 1):7.3f} "
                     f"{fp.mean():7.4f} {fn.mean():7.4f}")
        print(line, flush=True)
    if args.figure and m is not None:
        slice_figure(m, args.figure, standard_scene().table_top_height + 0.10)
        print("figure:", args.figure)


if __name__ == "__main__":
    main()
