"""Grasp selection (paper, Sec. II-E): of the object-frame grasps of a GraspSet, the ones the
robot's arm can execute where the object stands, with their joint angles and pre-grasp poses.

Steps, each dropping grasps with a reason: not force closure (unless asked to keep them) ->
the reachability map says the grasp pose's cell was never reached ("unreachable_map") -> IK
of the grasp pose with collision checks against the table, the object and the robot itself
("ik_failed", "collision"; the hand in the posture it approaches with) -> IK of the pre-grasp pose, started at the grasp solution so the
approach is a short motion ("pregrasp_unreachable") -> with ``approach_check``, the straight
approach followable from there ("approach_unreachable"). The rest are ranked by robustness to pose
error (when the GraspSet carries it, matgrasp.planning.robustness), then epsilon, ties by the
distance to the joint limits, then by manipulability.

Frames: a GraspSet pose is the hand base in the object frame; object_pose is the object in the
robot frame, so the hand base in the robot frame is object_pose @ grasp_pose. The pre-grasp
pose is that pose moved back by ``pregrasp_distance`` along the approach direction
(GraspSet.approaches, the GCP's z axis).
"""

from __future__ import annotations

import dataclasses
import time
from typing import Dict, Sequence, Union

import numpy as np

from matgrasp.robot.ik import check_pose, solve_ik
from matgrasp.robot.model import ARM_CHAIN


@dataclasses.dataclass
class SelectedGrasps:
    """The executable grasps, best first, and why the others were dropped.

    index (K,): rows of the GraspSet; poses / pregrasp_poses (K, 4, 4): hand base in the robot
    frame; q / pregrasp_q (K, dofs): the chain's joint vectors (chain.joint_names);
    hand_q (K, D): the grasp's closed hand DoFs (GraspSet.joint_values); approach_hand_q (K, D):
    the hand's DoFs to approach with (GraspSet.approach_joint_values); epsilon (K,);
    joint_limit_margin (K,): the smallest distance of q to a limit as a fraction of that
    joint's range (0..0.5); manipulability (K,) at the GCP. reasons (G,): per GraspSet row,
    "selected" or why it was dropped; dropped(): {reason: count}. chain, joint_names, info."""

    index: np.ndarray
    poses: np.ndarray
    pregrasp_poses: np.ndarray
    q: np.ndarray
    pregrasp_q: np.ndarray
    hand_q: np.ndarray
    approach_hand_q: np.ndarray
    epsilon: np.ndarray
    joint_limit_margin: np.ndarray
    manipulability: np.ndarray
    reasons: np.ndarray
    chain: str
    joint_names: list
    info: Dict = dataclasses.field(default_factory=dict)

    def __len__(self) -> int:
        return len(self.index)

    def dropped(self) -> Dict[str, int]:
        names, counts = np.unique(self.reasons[self.reasons != "selected"], return_counts=True)
        return {str(n): int(c) for n, c in zip(names, counts)}

    def __repr__(self) -> str:
        return f"<SelectedGrasps {len(self)} of {len(self.reasons)} selected; dropped {self.dropped()}>"


def _robustness(grasp_set) -> np.ndarray:
    """(G,) the set's robustness, 0 where not computed (a set without it ranks by epsilon)."""
    r = getattr(grasp_set, "robustness", None)
    return np.zeros(len(grasp_set.epsilon)) if r is None else np.nan_to_num(np.asarray(r, dtype=float), nan=0.0)


def grasp_poses_in(grasp_set, object_pose, pregrasp_distance: float, rows=None):
    """(hand base poses (K, 4, 4), pre-grasp poses (K, 4, 4), unit approaches (K, 3)) of the
    grasp set's ``rows`` (default all) for the object at ``object_pose`` (4, 4): the pre-grasp
    is the grasp moved back ``pregrasp_distance`` m along its approach."""
    T_obj = np.asarray(object_pose, dtype=float)
    rows = slice(None) if rows is None else rows
    hand = T_obj @ np.asarray(grasp_set.poses, dtype=float)[rows]
    approach = np.asarray(grasp_set.approaches, dtype=float)[rows] @ T_obj[:3, :3].T
    approach /= np.maximum(np.linalg.norm(approach, axis=1, keepdims=True), 1e-12)
    pre = hand.copy()
    pre[:, :3, 3] -= pregrasp_distance * approach
    return hand, pre, approach


def rank_order(grasp_set, rows) -> np.ndarray:
    """Positions in ``rows`` (grasp indices) best first, as select_grasps tries them:
    robustness to pose error (when the set has it), then epsilon."""
    rows = np.asarray(rows, dtype=int)
    return np.lexsort((-np.asarray(grasp_set.epsilon, dtype=float)[rows], -_robustness(grasp_set)[rows]))


def hand_joints(dof_names, values, robot) -> Dict[str, float]:
    """{robot joint: value} of hand DoF ``values`` named ``dof_names`` (DoFs the robot lacks
    are left out): what CollisionChecker.set_hand takes."""
    return {n: float(v) for n, v in zip(dof_names, values) if n in robot.joint_names}


def select_grasps(grasp_set, object_pose, robot, reachability=None, ik: bool = True, *,
                  chain: str = ARM_CHAIN, scene=None, object_mesh=None, collision: bool = True,
                  pregrasp_distance: Union[float, Sequence[float]] = 0.1, force_closure_only: bool = True,
                  ik_restarts: int = 20, ik_timeout: float = 0.1, ik_clock=time.thread_time,
                  seed: int = 0, max_selected=None, approach_check=None) -> SelectedGrasps:
    """Select and rank the grasps of ``grasp_set`` (object frame) for the object at
    ``object_pose`` (4, 4, robot frame).

    reachability: a ReachabilityMap or FoldedReachabilityMap of this chain (frame gcp or
    hand_base), or None to skip the map. ik=False: stop after the map (q left NaN; nothing
    confirmed). scene: a Scene (default matgrasp.robot.scene.standard_scene()) for the
    table; object_mesh: the object's mesh for the arm-object collision check (None: the arm
    is checked against the table and itself only). pregrasp_distance (m): how far the
    pre-grasp backs off along the approach; a sequence: the first of them whose pre-grasp pose
    is reachable, per grasp (the upright star: at some yaws none of 511 force-closure grasps
    has its pre-grasp reachable 10 cm back, a few 5-7 cm back).
    ik_restarts: random restarts per IK (the budget that keeps the result deterministic);
    ik_timeout (s): a cap per IK besides, measured by ik_clock (default this thread's CPU
    time, so a busy machine does not turn reachable grasps into "ik_failed"); 20 restarts
    take ~20 ms. max_selected: stop once this many grasps passed, trying them in rank order
    (robustness when the set has it, then epsilon; the best ones are the same as without the
    cap, up to ties; the untried ones get the reason "not_needed"): a GraspSet of hundreds of force-closure grasps then costs the
    IK of a few dozen. approach_check(q, q_pre, grasp_pose, pregrasp_pose): the joints to use
    at the pre-grasp for the straight approach from there (execution passes one that follows
    the line by local IK), or None where there are none, or a reason (str) the grasp cannot be
    executed from there: that pre-grasp distance is then passed over, and a grasp with none
    left is dropped as "approach_unreachable" (or the reason the check gave).
    """
    from matgrasp.robot.scene import standard_scene
    T_obj = check_pose(object_pose, "object_pose")
    if T_obj.shape != (4, 4):
        raise ValueError(f"object_pose: expected one (4, 4) pose, got shape {T_obj.shape}")
    distances = np.atleast_1d(np.asarray(pregrasp_distance, dtype=float))
    if distances.ndim != 1 or len(distances) == 0 or not np.all(np.isfinite(distances) & (distances >= 0)):
        raise ValueError(f"pregrasp_distance: expected a non-negative length or a sequence of them, "
                         f"got {pregrasp_distance!r}")
    if max_selected is not None and (int(max_selected) != max_selected or max_selected < 1):
        raise ValueError(f"max_selected: expected a positive integer or None, got {max_selected!r}")
    if int(ik_restarts) != ik_restarts or ik_restarts < 0:
        raise ValueError(f"ik_restarts: expected a non-negative integer, got {ik_restarts!r}")
    if len(grasp_set.poses) != len(grasp_set):
        raise ValueError(f"grasp_set: {len(grasp_set.poses)} poses for {len(grasp_set)} grasps")
    kc = robot.chain(chain)
    scene = standard_scene() if scene is None else scene
    start = time.perf_counter()
    n = len(grasp_set)
    reasons = np.full(n, "selected", dtype=object)

    # Fixed offset of the GCP in the hand base frame (both on the wrist's body).
    q_ref = (kc.lower_limits + kc.upper_limits) / 2
    hand_to_gcp = np.linalg.inv(kc.fk(q_ref, "hand_base")) @ kc.fk(q_ref, "gcp")
    hand, pre, approach = grasp_poses_in(grasp_set, T_obj, distances[0])

    open_ = np.ones(n, bool)
    if force_closure_only:
        fc = np.asarray(grasp_set.force_closure, dtype=bool)
        reasons[~fc] = "not_force_closure"
        open_ &= fc
    if reachability is not None and open_.any():
        if reachability.chain != chain or reachability.frame not in ("gcp", "hand_base"):
            raise ValueError(f"reachability: a map of chain {chain!r} for frame gcp or hand_base is needed, "
                             f"got chain {reachability.chain!r}, frame {reachability.frame!r}")
        query = hand @ hand_to_gcp if reachability.frame == "gcp" else hand
        ok = reachability.is_reachable(query[open_])
        rows = np.flatnonzero(open_)
        reasons[rows[~ok]] = "unreachable_map"
        open_[rows[~ok]] = False

    dofs = kc.num_dofs
    q = np.full((n, dofs), np.nan)
    q_pre = np.full((n, dofs), np.nan)
    margin = np.full(n, np.nan)
    manip = np.full(n, np.nan)
    ik_seconds = 0.0
    if ik and open_.any():
        checker = scene.collision_checker(kc, object_mesh=object_mesh, object_pose=T_obj) if collision else None
        t_ik = time.perf_counter()
        todo = np.flatnonzero(open_)
        if max_selected is not None:
            todo = todo[rank_order(grasp_set, todo)]
        found = 0
        for n_done, g in enumerate(todo):
            if max_selected is not None and found >= max_selected:
                rest = todo[n_done:]
                reasons[rest] = "not_needed"
                open_[rest] = False
                break
            if checker is not None:
                checker.set_hand(hand_joints(grasp_set.dof_names, grasp_set.approach_joint_values[g], robot))
            r = solve_ik(kc, hand[g], frame="hand_base", collision=checker, timeout=ik_timeout,
                         max_restarts=ik_restarts, seed=seed + int(g), clock=ik_clock)
            if not r.success:
                reasons[g] = "collision" if r.reason == "collision" else "ik_failed"
                open_[g] = False
                continue
            q_line, refused = None, None
            for d in distances:          # the first pre-grasp distance whose pose is reachable
                pre[g, :3, 3] = hand[g, :3, 3] - d * approach[g]
                rp = solve_ik(kc, pre[g], frame="hand_base", q0=r.q, collision=checker, timeout=ik_timeout,
                              max_restarts=ik_restarts, seed=seed + int(g), clock=ik_clock)
                if not rp.success:
                    continue
                q_line = rp.q if approach_check is None else approach_check(r.q, rp.q, hand[g], pre[g])
                if isinstance(q_line, str):
                    refused, q_line = q_line, None
                    continue
                if q_line is not None and (checker is None or q_line is rp.q or not checker.in_collision(q_line)):
                    break
                q_line, refused = None, "approach_unreachable"
            if q_line is None:
                reasons[g] = refused or "pregrasp_unreachable"
                open_[g] = False
                continue
            q[g], q_pre[g] = r.q, q_line
            found += 1
            span = kc.upper_limits - kc.lower_limits
            margin[g] = float(np.min(np.minimum(r.q - kc.lower_limits, kc.upper_limits - r.q) / span))
            manip[g] = kc.manipulability(r.q, "gcp")
        ik_seconds = time.perf_counter() - t_ik

    rows = np.flatnonzero(open_)
    eps = np.asarray(grasp_set.epsilon, dtype=float)
    # Best first: robustness to pose error (when the set has it), epsilon, then joint-limit
    # margin, then manipulability (np.lexsort: last key is the primary one; NaN margins
    # (ik=False) sort as equal).
    order = np.lexsort((-np.nan_to_num(manip[rows]), -np.nan_to_num(margin[rows]), -eps[rows],
                        -_robustness(grasp_set)[rows]))
    rows = rows[order]
    return SelectedGrasps(
        index=rows, poses=hand[rows], pregrasp_poses=pre[rows], q=q[rows], pregrasp_q=q_pre[rows],
        hand_q=np.asarray(grasp_set.joint_values, dtype=float)[rows],
        approach_hand_q=np.asarray(grasp_set.approach_joint_values, dtype=float)[rows], epsilon=eps[rows],
        joint_limit_margin=margin[rows], manipulability=manip[rows], reasons=reasons.astype(str),
        chain=chain, joint_names=list(kc.joint_names),
        info={"seconds": time.perf_counter() - start, "ik_seconds": ik_seconds,
              "pregrasp_distance": distances.tolist(), "confirmed_by_ik": bool(ik),
              "map": None if reachability is None else repr(reachability)})
