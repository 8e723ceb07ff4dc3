#!/usr/bin/env python3
"""Write data/robots/armar3b_calibration_poses.json: the arm poses at which ARMAR-IIIb shows
its wrist marker to the head cameras for kinematic self-calibration
(matgrasp.execution.calibration).

Usage (from the repository root, with matgrasp and its [sim] extras installed):

    python3 data/generate_calibration_poses.py            # writes the file
    python3 data/generate_calibration_poses.py --out /tmp/poses.json --count 8

How they are chosen: random torso / arm configurations (seeded) with the marker and the
whole open hand >= 25 cm over the table top (over the objects a hand of this size grasps),
in front of the robot, and no collision with the table or the robot itself; in the simulator
(no calibration error), with the head looking at the marker, those where the stereo head
locates the marker within 0.3 mm of the model (the whole ball in view; a partly hidden one is
located to 1-3 mm); of those, greedily, in
the order of the visit from the arm's rest pose, the pose with a collision-free straight
joint-space segment from the last one that adds the most to the log-determinant of the
joint-offset information matrix (the marker's position Jacobians: D-optimal design) less
``--time-weight`` per second of the move there.
"""

from __future__ import annotations

import argparse
import json
import os

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "robots", "armar3b_calibration_poses.json")
#: A pose counts when the marker is located this close (m) to where the exact model puts it
#: (the whole ball in view: a partly hidden one is located to 1-3 mm).
LOCATED_WITHIN = 3e-4
#: Every point of the open hand this high (m) over the table top: over the objects a hand of
#: this size grasps, so that showing the marker cannot knock one over.
CLEARANCE = 0.25


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", default=OUT)
    ap.add_argument("--count", type=int, default=6)
    ap.add_argument("--samples", type=int, default=16000)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--time-weight", type=float, default=2.0,
                    help="log-det information traded for one second of arm motion")
    args = ap.parse_args(argv)

    from matgrasp.execution.calibration import MARKER_STD, PRIOR_STD
    from matgrasp.execution.gaze import gaze_angles
    from matgrasp.execution.marker import locate_marker
    from matgrasp.execution.sweep import hand_points
    from matgrasp.robot import load_robot, standard_scene
    from matgrasp.sim.armar import SimulatedArmar

    robot, scene = load_robot(), standard_scene()
    chain = robot.chain("torso_right_arm")
    checker = scene.collision_checker(chain)
    sim = SimulatedArmar(None, scene=scene, settle=0.0)
    rest = np.array([sim.joint_state().position(n) for n in chain.joint_names])

    Q = chain.random_q(args.samples, np.random.default_rng(args.seed))
    marker = chain.fk(Q, "wrist_marker")[:, :3, 3]
    hand_base = chain.fk(Q, "hand_base")
    points = hand_points()
    lowest = np.min(np.einsum("nij,pj->npi", hand_base[:, :3, :3], points) + hand_base[:, None, :3, 3], axis=1)[:, 2]
    top = scene.table_top_height
    over_table = ((marker[:, 2] > top + CLEARANCE) & (lowest > top + CLEARANCE) & (np.abs(marker[:, 0]) < 0.45)
                  & (marker[:, 1] > 0.35) & (marker[:, 1] < 0.8))
    visible = []
    for i in np.flatnonzero(over_table):
        q = Q[i]
        if checker.in_collision(q):
            continue
        state = sim.joint_state().as_dict()
        state.update(zip(chain.joint_names, q))
        state.update(gaze_angles(robot, state, marker[i]))
        sim.teleport(state)
        located = locate_marker(sim.stereo_images())
        if located is not None and np.linalg.norm(located - marker[i]) < LOCATED_WITHIN:
            visible.append(i)
    sim.close()
    print(f"{len(visible)} of {int(over_table.sum())} poses over the table show the whole marker")

    J = {i: chain.jacobian(Q[i], "wrist_marker")[:3] for i in visible}
    prior = np.eye(chain.num_dofs) / PRIOR_STD ** 2

    def logdet(idx):
        return np.linalg.slogdet(prior + sum(J[i].T @ J[i] for i in idx) / MARKER_STD ** 2)[1]

    def segment_free(a, b, samples=20):
        return not any(checker.in_collision(a + (b - a) * s) for s in np.linspace(0, 1, samples))

    def move_time(a, b):  # as calibrate_arm moves: 0.8 rad/s for the largest joint, >= 0.6 s, 0.3 s settle
        return max(0.6, float(np.max(np.abs(b - a))) / 0.8) + 0.3

    # greedy in the order of the visit: the next pose gains the most information per the
    # time of getting there (log det gain - time_weight * seconds)
    order, here, seconds = [], rest, 0.0
    while len(order) < args.count:
        options = [i for i in visible if i not in order and segment_free(here, Q[i])]
        if not options:
            break
        base = logdet(order)
        nxt = max(options, key=lambda i: logdet(order + [i]) - base - args.time_weight * move_time(here, Q[i]))
        seconds += move_time(here, Q[nxt])
        order.append(nxt)
        here = Q[nxt]
    std = np.sqrt(np.diag(np.linalg.inv(prior + sum(J[i].T @ J[i] for i in order) / MARKER_STD ** 2)))
    doc = {
        "robot": robot.name,
        "chain": "torso_right_arm",
        "joint_names": list(chain.joint_names),
        "poses": [[round(float(v), 6) for v in Q[i]] for i in order],
        "offset_std_expected_rad": [round(float(s), 5) for s in std],
        "generated_by": "data/generate_calibration_poses.py",
        "motion_seconds_expected": round(seconds, 2),
        "parameters": {"count": args.count, "samples": args.samples, "seed": args.seed,
                       "time_weight": args.time_weight,
                       "marker_std_m": MARKER_STD, "prior_std_rad": PRIOR_STD},
    }
    tmp = args.out + ".tmp"
    with open(tmp, "w") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")
    os.replace(tmp, args.out)
    print(f"wrote {args.out}: {len(order)} poses, ~{seconds:.1f} s of motion; expected offset std "
          f"(mrad) {np.round(1000 * std, 1).tolist()}")


if __name__ == "__main__":
    main()
