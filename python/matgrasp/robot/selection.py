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
from typing import Dict, Optional, Tuple, Union

import numpy as np

from matgrasp.overrides import with_overrides
from matgrasp.robot.ik import IKOptions, check_pose, solve_ik
from matgrasp.robot.model import ARM_CHAIN


@dataclasses.dataclass
class SelectedGrasps:
    """The executable grasps, best first, and why the others were dropped.

    index (K,): rows of the GraspSet; poses / pregrasp_poses (K, 4, 4): hand base in the robot
    frame; q / pregrasp_q (K, dofs): the chain's joint vectors (chain.joint_names);
    joint_values (K, D): the grasp's closed hand DoFs (GraspSet.joint_values);
    approach_joint_values (K, D): the hand's DoFs to approach with
    (GraspSet.approach_joint_values); epsilon (K,);
    joint_limit_margin (K,): the smallest distance of q to a limit as a fraction of that
    joint's range (0..0.5); manipulability (K,) at the GCP. reasons (G,): per GraspSet row,
    "selected" or why it was dropped; dropped(): {reason: count}. chain, joint_names, info."""

    index: np.ndarray
    poses: np.ndarray
    pregrasp_poses: np.ndarray
    q: np.ndarray
    pregrasp_q: np.ndarray
    joint_values: np.ndarray
    approach_joint_values: np.ndarray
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


#: The IK of grasp selection: 20 random restarts (the budget that keeps the result
#: deterministic, ~20 ms) and a cap of 0.1 s of this thread's CPU time besides, so a busy
#: machine does not turn reachable grasps into "ik_failed".
SELECTION_IK = IKOptions(max_restarts=20, timeout=0.1)


@dataclasses.dataclass(frozen=True)
class SelectionOptions:
    """What select_grasps checks and how.

    chain: the robot's chain that executes. pregrasp_distance (m): how far the pre-grasp backs
    off along the approach; a sequence: the first of them whose pre-grasp pose is reachable,
    per grasp (the upright star: at some yaws none of 511 force-closure grasps has its
    pre-grasp reachable 10 cm back, a few 5-7 cm back). force_closure_only: drop the other
    grasps first. collision: IK solutions must be free of the table, the object and the robot
    itself. ik: the IK of grasp and pre-grasp poses (IKOptions); None: stop after the map (q
    left NaN; nothing confirmed). seed: the IK's restarts start from seed + the grasp's row.
    max_selected: stop once this many grasps passed, trying them in rank order (robustness
    when the set has it, then epsilon; the best ones are the same as without the cap, up to
    ties; the untried ones get the reason "not_needed"): a GraspSet of hundreds of
    force-closure grasps then costs the IK of a few dozen. map_neighbours: a
    FoldedReachabilityMap is asked with ``neighbours=True`` (a pose counts where a cell around
    its point was reached; matgrasp.robot.execution_map says why); False: the pose's own cell
    only. Other maps are asked about the pose's own cell."""

    chain: str = ARM_CHAIN
    pregrasp_distance: Union[float, Tuple[float, ...]] = 0.1
    force_closure_only: bool = True
    collision: bool = True
    ik: Optional[IKOptions] = SELECTION_IK
    seed: int = 0
    max_selected: Optional[int] = None
    map_neighbours: bool = True

    def __post_init__(self):
        d = np.atleast_1d(np.asarray(self.pregrasp_distance, dtype=float))
        if d.ndim != 1 or len(d) == 0 or not np.all(np.isfinite(d) & (d >= 0)):
            raise ValueError(f"SelectionOptions.pregrasp_distance: expected a non-negative length or a sequence "
                             f"of them, got {self.pregrasp_distance!r}")
        m = self.max_selected
        if m is not None and (int(m) != m or m < 1):
            raise ValueError(f"SelectionOptions.max_selected: expected a positive integer or None, got {m!r}")
        if self.ik is not None and not isinstance(self.ik, IKOptions):
            raise TypeError(f"SelectionOptions.ik: expected an IKOptions or None, got {type(self.ik).__name__}")

    @property
    def distances(self) -> np.ndarray:
        return np.atleast_1d(np.asarray(self.pregrasp_distance, dtype=float))


def select_grasps(grasp_set, object_pose, robot, reachability=None, *, scene=None, object_mesh=None,
                  approach_check=None, options: Optional[SelectionOptions] = None, **overrides) -> SelectedGrasps:
    """Select and rank the grasps of ``grasp_set`` (object frame) for the object at
    ``object_pose`` (4, 4, robot frame), as ``options`` (SelectionOptions; keyword arguments
    override its fields: ``select_grasps(gs, T, robot, max_selected=5)``) says.

    reachability: a ReachabilityMap or FoldedReachabilityMap of the chain (frame gcp or
    hand_base), or None to skip the map. scene: a Scene (default
    matgrasp.robot.scene.standard_scene()) for the table; object_mesh: the object's mesh for
    the arm-object collision check (None: the arm is checked against the table and itself
    only). approach_check(q, q_pre, grasp_pose, pregrasp_pose): the joints to use at the
    pre-grasp for the straight approach from there (execution passes one that follows the line
    by local IK), or None where there are none, or a reason (str) the grasp cannot be executed
    from there: that pre-grasp distance is then passed over, and a grasp with none left is
    dropped as "approach_unreachable" (or the reason the check gave). Raises ValueError for a
    pose that is not one rigid (4, 4) transform, a set whose poses do not match its grasps, or
    a map of another chain or frame.
    """
    from matgrasp.robot.scene import standard_scene
    o = with_overrides(SelectionOptions, options, overrides)
    T_obj = check_pose(object_pose, "object_pose")
    if T_obj.shape != (4, 4):
        raise ValueError(f"object_pose: expected one (4, 4) pose, got shape {T_obj.shape}")
    if len(grasp_set.poses) != len(grasp_set):
        raise ValueError(f"grasp_set: {len(grasp_set.poses)} poses for {len(grasp_set)} grasps")
    kc = robot.chain(o.chain)
    scene = standard_scene() if scene is None else scene
    start = time.perf_counter()
    hand, pre, approach = grasp_poses_in(grasp_set, T_obj, o.distances[0])
    reasons = np.full(len(grasp_set), "selected", dtype=object)
    open_ = np.ones(len(grasp_set), bool)
    if o.force_closure_only:
        _drop(~np.asarray(grasp_set.force_closure, dtype=bool), "not_force_closure", reasons, open_)
    if reachability is not None and open_.any():
        _filter_by_map(reachability, kc, hand, reasons, open_, o.map_neighbours)
    confirmed = _Confirmed.empty(len(grasp_set), kc.num_dofs)
    if o.ik is not None and open_.any():
        checker = scene.collision_checker(kc, object_mesh=object_mesh, object_pose=T_obj) if o.collision else None
        confirmed = _confirm_by_ik(grasp_set, robot, kc, checker, hand, pre, approach, approach_check, o,
                                   reasons, open_)
    rows = _ranked(grasp_set, np.flatnonzero(open_), confirmed)
    return SelectedGrasps(
        index=rows, poses=hand[rows], pregrasp_poses=pre[rows], q=confirmed.q[rows],
        pregrasp_q=confirmed.q_pre[rows], joint_values=np.asarray(grasp_set.joint_values, dtype=float)[rows],
        approach_joint_values=np.asarray(grasp_set.approach_joint_values, dtype=float)[rows],
        epsilon=np.asarray(grasp_set.epsilon, dtype=float)[rows],
        joint_limit_margin=confirmed.margin[rows], manipulability=confirmed.manipulability[rows],
        reasons=reasons.astype(str), chain=o.chain, joint_names=list(kc.joint_names),
        info={"seconds": time.perf_counter() - start, "ik_seconds": confirmed.seconds,
              "pregrasp_distance": o.distances.tolist(), "confirmed_by_ik": o.ik is not None,
              "map": None if reachability is None else repr(reachability)})


def _drop(rows_mask: np.ndarray, reason: str, reasons: np.ndarray, open_: np.ndarray) -> None:
    """Drop the open grasps where ``rows_mask`` holds, with ``reason``."""
    hit = rows_mask & open_
    reasons[hit] = reason
    open_[hit] = False


def map_reachable(reachability, kc, hand_poses: np.ndarray, neighbours: bool = True) -> np.ndarray:
    """(N,) bool: ``reachability`` (a map of ``kc``'s chain for frame gcp or hand_base) reached
    the (N, 4, 4) hand-base poses; with ``neighbours`` a FoldedReachabilityMap is asked about
    the cells around each pose's point, any other map about the pose's own cell."""
    from matgrasp.robot.reachability_folded import FoldedReachabilityMap
    if reachability.chain != kc.name or reachability.frame not in ("gcp", "hand_base"):
        raise ValueError(f"reachability: a map of chain {kc.name!r} for frame gcp or hand_base is needed, "
                         f"got chain {reachability.chain!r}, frame {reachability.frame!r}")
    query = np.asarray(hand_poses, dtype=float)
    if reachability.frame == "gcp":
        # the GCP's fixed offset in the hand base frame (both on the wrist's body)
        q_ref = (kc.lower_limits + kc.upper_limits) / 2
        query = query @ (np.linalg.inv(kc.fk(q_ref, "hand_base")) @ kc.fk(q_ref, "gcp"))
    if neighbours and isinstance(reachability, FoldedReachabilityMap):
        return np.asarray(reachability.is_reachable(query, neighbours=True), dtype=bool)
    return np.asarray(reachability.is_reachable(query), dtype=bool)


def _filter_by_map(reachability, kc, hand: np.ndarray, reasons, open_, neighbours: bool) -> None:
    """Drop the open grasps the map never reached ("unreachable_map"; map_reachable)."""
    rows = np.flatnonzero(open_)
    ok = map_reachable(reachability, kc, hand[rows], neighbours)
    mask = np.zeros(len(open_), bool)
    mask[rows[~ok]] = True
    _drop(mask, "unreachable_map", reasons, open_)


@dataclasses.dataclass
class _Confirmed:
    """Per GraspSet row (NaN where not confirmed): the chain's joints at the grasp (q) and
    pre-grasp (q_pre), joint-limit margin, manipulability; seconds of IK."""

    q: np.ndarray
    q_pre: np.ndarray
    margin: np.ndarray
    manipulability: np.ndarray
    seconds: float = 0.0

    @classmethod
    def empty(cls, n: int, dofs: int) -> "_Confirmed":
        return cls(np.full((n, dofs), np.nan), np.full((n, dofs), np.nan), np.full(n, np.nan), np.full(n, np.nan))


def _confirm_by_ik(grasp_set, robot, kc, checker, hand, pre, approach, approach_check, o: SelectionOptions,
                   reasons, open_) -> _Confirmed:
    """IK of each open grasp (rank order when ``o.max_selected`` caps them), then of its
    pre-grasp from there; drops the grasps that fail with their reason and fills ``pre`` with
    the pre-grasp distance used."""
    t0 = time.perf_counter()
    out = _Confirmed.empty(len(open_), kc.num_dofs)
    todo = np.flatnonzero(open_)
    if o.max_selected is not None:
        todo = todo[rank_order(grasp_set, todo)]
    found = 0
    span = kc.upper_limits - kc.lower_limits
    for n_done, g in enumerate(todo):
        if o.max_selected is not None and found >= o.max_selected:
            reasons[todo[n_done:]] = "not_needed"
            open_[todo[n_done:]] = False
            break
        if checker is not None:
            checker.set_hand(hand_joints(grasp_set.dof_names, grasp_set.approach_joint_values[g], robot))
        r = solve_ik(kc, hand[g], frame="hand_base", collision=checker, options=o.ik, seed=o.seed + int(g))
        if not r.success:
            reasons[g] = "collision" if r.reason == "collision" else "ik_failed"
            open_[g] = False
            continue
        q_line, refused = _pregrasp_joints(kc, checker, hand[g], pre[g], approach[g], r.q, approach_check, o,
                                           o.seed + int(g))
        if q_line is None:
            reasons[g] = refused or "pregrasp_unreachable"
            open_[g] = False
            continue
        out.q[g], out.q_pre[g] = r.q, q_line
        found += 1
        out.margin[g] = float(np.min(np.minimum(r.q - kc.lower_limits, kc.upper_limits - r.q) / span))
        out.manipulability[g] = kc.manipulability(r.q, "gcp")
    out.seconds = time.perf_counter() - t0
    return out


def _pregrasp_joints(kc, checker, hand_pose, pre_pose, approach, q_grasp, approach_check, o: SelectionOptions,
                     seed: int):
    """(joints at the pre-grasp, None) for the first pre-grasp distance whose pose IK reaches
    from ``q_grasp`` and whose approach ``approach_check`` accepts (``pre_pose`` is set to it),
    else (None, the reason the last check gave or None)."""
    refused = None
    for d in o.distances:
        pre_pose[:3, 3] = hand_pose[:3, 3] - d * approach
        rp = solve_ik(kc, pre_pose, frame="hand_base", q0=q_grasp, collision=checker, options=o.ik, seed=seed)
        if not rp.success:
            continue
        q_line = rp.q if approach_check is None else approach_check(q_grasp, rp.q, hand_pose, pre_pose)
        if isinstance(q_line, str):
            refused = q_line
            continue
        if q_line is not None and (checker is None or q_line is rp.q or not checker.in_collision(q_line)):
            return q_line, None
        refused = "approach_unreachable"
    return None, refused


def _ranked(grasp_set, rows: np.ndarray, confirmed: _Confirmed) -> np.ndarray:
    """``rows`` best first: robustness to pose error (when the set has it), epsilon, then
    joint-limit margin, then manipulability (np.lexsort: the last key is the primary one; NaN
    margins (no IK) sort as equal)."""
    eps = np.asarray(grasp_set.epsilon, dtype=float)
    order = np.lexsort((-np.nan_to_num(confirmed.manipulability[rows]), -np.nan_to_num(confirmed.margin[rows]),
                        -eps[rows], -_robustness(grasp_set)[rows]))
    return rows[order]
