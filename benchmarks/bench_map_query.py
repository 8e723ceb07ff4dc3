"""The folded reachability map's query: the C++ lookup (``FoldedReachabilityMap.is_reachable``)
against the numpy version it replaced (kept here as the baseline), side by side in one run:
one pose from Python and batched, with and without the neighbours, and whether both answer
the same on every pose.

    PYTHONPATH=python .venv/bin/python benchmarks/bench_map_query.py            # execution's map (40 M samples)
    PYTHONPATH=python .venv/bin/python benchmarks/bench_map_query.py --quick    # a 30,000-sample map

Poses: half forward kinematics of random joint angles (reachable), half random poses in the
box in front of the robot where execution asks. Issue 20's goals: one query <= 5 us from
Python, <= 1 us per pose batched.
"""

from __future__ import annotations

import argparse
import os
import sys
import timeit

import numpy as np


def numpy_neighbourhood(m, T):
    """(N, 64) cell ids around each pose's point and (N,) azimuths: the numpy version of the
    lookup's neighbourhood (the C++ one's docstring has the rule)."""
    x, phi = m._coordinates(T)
    base = np.floor(x).astype(np.int64)
    shape = m.shape.astype(np.int64)
    span = np.r_[np.inf, np.inf, 2 * np.pi, np.pi, 2 * np.pi] / np.r_[1.0, 1.0, [m.orientation_resolution] * 3]
    upper = np.minimum(base + 1, span)
    step = np.where(upper - x < x - base, 1, -1)
    partial = (base == shape - 1) & (span < shape) & np.isin(np.arange(5), (2, 4))
    other = np.where(partial, -step, step)
    bits = (np.arange(32)[:, None] >> np.arange(5)) & 1
    cells = base[:, None, :] + np.concatenate([bits[None] * step[:, None], bits[None] * other[:, None]], axis=1)
    cells[..., 2] %= shape[2]
    cells[..., 4] %= shape[4]
    cells[..., 3] = np.clip(cells[..., 3], 0, shape[3] - 1)
    return m._ids(cells.reshape(-1, 5)).reshape(len(x), 64), phi


def numpy_is_reachable(m, poses, neighbours):
    from matgrasp.robot.ik import check_pose
    if not neighbours:
        rows, phi = m._rows(poses)
        return (rows >= 0) & (m.sectors[np.maximum(rows, 0)] & m._window(phi) != 0)
    T = check_pose(poses, "poses").reshape(-1, 4, 4)
    ids, phi = numpy_neighbourhood(m, T)
    rows = np.where(ids >= 0, m._row_table()[np.maximum(ids, 0)], -1)
    masks = np.where(rows >= 0, m.sectors[np.maximum(rows, 0)], np.uint64(0))
    return np.bitwise_or.reduce(masks, axis=1) & m._window(phi, widen=1) != 0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--poses", type=int, default=40_000, help="poses asked (half FK samples, half random)")
    ap.add_argument("--quick", action="store_true", help="a small map and 2,000 poses: a smoke test")
    args = ap.parse_args(argv)
    from matgrasp.robot import FoldedReachabilityMap, load_robot
    robot = load_robot()
    if args.quick:
        m, args.poses = FoldedReachabilityMap.build(robot, joint_samples=30_000, seed=4), 2000
        what = "a 30,000-sample map"
    else:
        from matgrasp.robot.execution_map import execution_map
        m = execution_map(robot)
        what = f"execution's map ({m.joint_samples:,} samples)"
    kc = robot.chain(m.chain)
    rng = np.random.default_rng(0)
    half = args.poses // 2
    fk = kc.batch_fk(rng.uniform(kc.lower_limits, kc.upper_limits, (half, kc.num_dofs)), m.frame)
    R = np.linalg.qr(rng.normal(size=(args.poses - half, 3, 3)))[0]
    R *= np.sign(np.linalg.det(R))[:, None, None]
    box = np.tile(np.eye(4), (len(R), 1, 1))
    box[:, :3, :3] = R
    box[:, :3, 3] = rng.uniform([-0.2, 0.3, 0.9], [0.6, 1.0, 1.4], (len(R), 3))
    P = np.concatenate([fk, box])
    print(f"{what}; load average {os.getloadavg()[0]:.2f}; {len(P)} poses ({half} FK samples)", flush=True)
    print("| query | same answers | true | one pose: numpy / C++ us | batched: numpy / C++ us per pose |")
    print("|---|---|---|---|---|")
    for nb in (True, False):
        a, b = numpy_is_reachable(m, P, nb), m.is_reachable(P, neighbours=nb)
        one = [min(timeit.repeat(lambda f=f: f(P[:1]), number=n, repeat=3)) / n * 1e6
               for f, n in ((lambda p: numpy_is_reachable(m, p, nb), 200), (lambda p: m.is_reachable(p, neighbours=nb), 2000))]
        batch = [min(timeit.repeat(lambda f=f: f(P), number=1, repeat=3)) / len(P) * 1e6
                 for f in (lambda p: numpy_is_reachable(m, p, nb), lambda p: m.is_reachable(p, neighbours=nb))]
        print(f"| {'64 cells around the point' if nb else 'own cell'} | {int((a == b).sum())}/{len(P)} | "
              f"{int(b.sum())} | {one[0]:.1f} / {one[1]:.1f} ({one[0] / one[1]:.0f}x) | "
              f"{batch[0]:.2f} / {batch[1]:.2f} ({batch[0] / batch[1]:.1f}x) |", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
