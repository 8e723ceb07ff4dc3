"""Where the platform stands: ARMAR-IIIb's holonomic platform turns beside the table so that
the grasps of the object lying there come within the right arm's reach.

Why: a top-down grasp of an object lying on the table is reachable over a narrow window of the
hand's turn about the vertical: four grasps of the YCB banana at the object spot, the object
turned in 10 deg steps, IK with and without the table: reachable at 30 of 360 deg. An object
put down as it falls lies at any yaw, so from a fixed stand most placements had no reachable
grasp: on the held-out split (commit a6e1544) 4 of the 6 attempts that selected no grasp had
every force-closure grasp ``ik_failed``.

How: the robot knows the object's pose (ground truth, or its perception's estimate) and its
grasps. It turns its platform about the hip axis and slides along the table's edge, keeping its
distance to the edge (what the torso needs: its corners sweep 0.23 m about the hip axis), so
that the object comes back in front of the right arm, turned by the platform's turn.
``choose_stand`` counts, per candidate turn, the best grasps reachable by IK with the table and
the object in the way. ``select_at_stand`` moves only where the stand the robot is at has no
selected grasp that passes the physics check: it selects (IK, paths, physics check) at the
other stands in the order of that count and takes the first whose best grasp passes, else the
best. Why not the count alone (commit f1fccb5): on the held-out split the stand with the most
reachable grasps had worse ones, and two attempts that lifted from the fixed stand did not
after a turn (benchmarks/README_unseen.md). A grasp's physics score does not depend on where
the robot stands, so the stands share one cache of them. Vahrenkamp, Asfour and Dillmann
("Robot placement based on reachability inversion", ICRA 2013) place ARMAR-III's platform from
its inverted reachability; here the candidates are few and IK and physics count.
"""

from __future__ import annotations

import dataclasses
import math
import time
from typing import Callable, Dict, List, Optional, Sequence

import numpy as np

from matgrasp.execution.physics_check import score_class
from matgrasp.execution.sweep import HandSweep
from matgrasp.robot.ik import IKOptions, check_pose, solve_ik
from matgrasp.robot.model import ARM_CHAIN
from matgrasp.robot.scene import HIP
from matgrasp.robot.selection import hand_joints, map_reachable, rank_order

#: Candidate turns of the table in the robot's view (rad), the robot's preference first: the
#: platform turns the other way.
TURNS = tuple(math.radians(a) for a in (0, -15, 15, -30, 30, -45, 45, -60, 60))
#: Grasps tried per stand, the best first (select_grasps' order).
CHECKED = 30
#: The robot stays where it stands while this many of the checked grasps are reachable there
#: (a move costs time, and a real platform's odometry error).
ENOUGH = 10
#: The IK per grasp and stand: 5 random restarts, a count, so that the choice does not depend
#: on the machine's load (a top-down grasp out of the window fails every restart).
STAND_IK = IKOptions(max_restarts=5, timeout=0.05)
#: Other stands where select_at_stand selects (IK, paths and the physics check: tens of
#: seconds each), the most reachable first, when the robot's own stand has no grasp that passes.
STANDS_SELECTED = 3


@dataclasses.dataclass(frozen=True)
class PlatformStand:
    """turn (rad): how the table turned in the robot's view (the platform turned by -turn);
    world_change (4, 4): old robot frame -> new robot frame (Scene.moved takes it);
    reachable {turn in degrees: grasps reachable of ``checked``}; seconds: wall time."""

    turn: float
    world_change: np.ndarray
    reachable: Dict[float, int]
    checked: int
    seconds: float


def stand_change(turn: float, object_xy, target_x: float) -> np.ndarray:
    """(4, 4) world change for the platform turned by -``turn`` about the hip axis and slid
    along the (turned) table edge until the object at ``object_xy`` is ``target_x`` to the
    robot's right: both keep the table edge's distance to the hip axis."""
    c, s = math.cos(turn), math.sin(turn)
    R = np.array([[c, -s], [s, c]])
    hip = HIP[:2]
    turned = R @ (np.asarray(object_xy, dtype=float) - hip) + hip
    slide = (target_x - turned[0]) / c        # along the edge: the turned x axis (c, s)
    W = np.eye(4)
    W[:2, :2] = R
    W[:2, 3] = hip - R @ hip + slide * np.array([c, s])
    return W


def rest_touches_object(kc, checker, object_mesh, object_pose, rest_q) -> bool:
    """Does the robot at ``rest_q`` (chain angles, hand open) touch the object at
    ``object_pose``: the arm by ``checker`` (the scene's, with the object), the hand within
    HandSweep's 5 mm margin?

    Why: the platform moves with the arm at rest. Slid along the table edge to a turned stand,
    the object can come to lie where the hanging hand is: the upright bottle of the paper's
    set-up at the -30 deg stand came 67 mm nearer the robot, into the open ring and little
    fingers (7-15 mm deep), and the simulator threw it off the table (the demo's one failure
    at commit b3f7dff)."""
    return bool(checker.in_collision(rest_q) or HandSweep(kc, None, object_mesh, object_pose).collides(rest_q))


def choose_stand(grasp_set, object_pose, robot, scene, *, object_mesh=None, chain: str = ARM_CHAIN,
                 turns: Sequence[float] = TURNS, checked: int = CHECKED, enough: int = ENOUGH,
                 ik: IKOptions = STAND_IK, target_x: Optional[float] = None, reachability=None,
                 rest_q=None) -> PlatformStand:
    """The platform stand (one of ``turns``) from which the most of the ``checked`` best
    force-closure grasps of ``grasp_set`` are reachable for the object at ``object_pose`` (4,
    4, robot frame) on ``scene``'s table; the current stand (turn 0) while ``enough`` of them
    are reachable there or no other stand reaches more (the turns are tried in order and the
    first of the most taken). ``target_x``: where the object comes to lie to the robot's right (default the
    scene's object spot). ``ik``: the IK per grasp and stand. ``reachability``: a
    FoldedReachabilityMap of the chain (frame gcp, asked with its neighbours): the grasps it never
    reached at a stand count as unreachable there without their IK. With ``object_mesh``, a
    stand where the robot at ``rest_q`` (chain angles the platform moves with; default zeros,
    the arm hanging) would touch the object reaches none (rest_touches_object)."""
    T_obj = check_pose(object_pose, "object_pose")
    if checked < 1 or not len(turns):
        raise ValueError("choose_stand: expected checked >= 1 and at least one turn")
    t0 = time.perf_counter()
    kc = robot.chain(chain)
    target_x = scene.object_xy[0] if target_x is None else float(target_x)
    rest = np.zeros(kc.num_dofs) if rest_q is None else kc.check_q(np.asarray(rest_q, dtype=float), "rest_q")
    fc = np.flatnonzero(np.asarray(grasp_set.force_closure, dtype=bool))
    best = fc[rank_order(grasp_set, fc)][:checked]
    reachable: Dict[float, int] = {}
    choice, chosen_W, most = 0.0, np.eye(4), -1
    for turn in turns:
        W = stand_change(turn, T_obj[:2, 3], target_x) if turn else np.eye(4)   # 0: stay
        moved = scene.moved(W)
        T = W @ T_obj
        checker = moved.collision_checker(kc, object_mesh=object_mesh, object_pose=T) if object_mesh is not None \
            else moved.collision_checker(kc)
        count = 0
        if turn and object_mesh is not None and rest_touches_object(kc, checker, object_mesh, T, rest):
            maybe = best[:0]
        elif reachability is None:
            maybe = best
        else:
            maybe = best[map_reachable(reachability, kc, T @ np.asarray(grasp_set.poses)[best])]
        for g in maybe:
            checker.set_hand(hand_joints(grasp_set.dof_names, grasp_set.approach_joint_values[g], robot))
            r = solve_ik(kc, T @ grasp_set.poses[g], frame="hand_base", collision=checker, options=ik,
                         seed=int(g))
            count += bool(r.success)
        reachable[round(math.degrees(turn), 3)] = count
        if count > most:
            choice, chosen_W, most = turn, W, count
        if count == len(best) or (not turn and count >= min(enough, len(best))):
            break
    return PlatformStand(float(choice), chosen_W, reachable, len(best), time.perf_counter() - t0)


@dataclasses.dataclass
class StandSelection:
    """What select_at_stand chose: ``turn`` and ``world_change`` as PlatformStand's,
    ``selection`` made there (robot frame of that stand), and per stand tried {turn in degrees:
    (grasps selected, the best one's physics score or None)}; ``reachable``: choose_stand's
    counts, empty when the robot stayed without counting; ``seconds``: wall time."""

    turn: float
    world_change: np.ndarray
    selection: object
    tried: Dict[float, tuple]
    reachable: Dict[float, int]
    seconds: float


def passes(selection) -> bool:
    """The selection's first grasp is one the head sees and that held the physics check's mass
    in every trial; without a physics check, that any grasp was selected."""
    if len(selection) == 0:
        return False
    check = selection.info.get("physics_check")
    if check is None:
        return True
    return bool(check["preferred"][0]) and check["scores"][0] is not None and check["scores"][0] >= check["of"] - 1e-9


def _merit(selection) -> tuple:
    """Orders selections by their first grasp, as rank_by_physics orders grasps: any grasp, its
    class of score (held every time, partly, never), the head sees it, its score."""
    if len(selection) == 0:
        return (False, 0, False, -1.0)
    check = selection.info.get("physics_check")
    if check is None:
        return (True, 0, True, 0.0)
    score = check["scores"][0]
    score = check["of"] - 0.5 if score is None else float(score)
    return (True, score_class(score, check["of"]), bool(check["preferred"][0]), score)


def select_at_stand(grasp_set, object_pose, robot, scene, select: Callable, *, object_mesh=None,
                    stands: int = STANDS_SELECTED, turns: Sequence[float] = TURNS, checked: int = CHECKED,
                    ik: IKOptions = STAND_IK, target_x: Optional[float] = None,
                    reachability=None) -> StandSelection:
    """Select where the robot stands; when that selection does not ``pass`` (no grasp, or the
    first fails the physics check), count the reachable grasps at the other ``turns``
    (choose_stand), select at up to ``stands`` of them with any reachable, the most first, and
    take the first stand whose selection passes, else the best (a grasp, its class of score,
    seen, its score; the robot's own stand on a tie). ``select(scene, object_pose)`` selects
    for the object at ``object_pose`` (robot frame of ``scene``); the caller gives it one
    physics cache (the scores hold at every stand). ``reachability``: choose_stand's map."""
    T_obj = check_pose(object_pose, "object_pose")
    t0 = time.perf_counter()
    here = select(scene, T_obj)
    tried = {0.0: _summary(here)}
    best = StandSelection(0.0, np.eye(4), here, tried, {}, 0.0)
    if not passes(here):
        counts = choose_stand(grasp_set, T_obj, robot, scene, object_mesh=object_mesh, turns=turns,
                              checked=checked, enough=checked + 1, ik=ik, target_x=target_x,
                              reachability=reachability)
        best.reachable = counts.reachable
        target = scene.object_xy[0] if target_x is None else float(target_x)
        reach = {t: counts.reachable.get(round(math.degrees(t), 3), 0) for t in turns if t}
        # the most reachable first; sorted is stable, so TURNS' order on ties
        others: List[float] = sorted((t for t in reach if reach[t] > 0), key=lambda t: -reach[t])
        for turn in others[:stands]:
            W = stand_change(turn, T_obj[:2, 3], target)
            there = select(scene.moved(W), W @ T_obj)
            tried[round(math.degrees(turn), 3)] = _summary(there)
            if _merit(there) > _merit(best.selection):
                best.turn, best.world_change, best.selection = float(turn), W, there
            if passes(there):
                break
    best.seconds = time.perf_counter() - t0
    return best


def _summary(selection) -> tuple:
    check = selection.info.get("physics_check") if len(selection) else None
    return (len(selection), None if check is None else check["scores"][0])


__all__ = ["PlatformStand", "StandSelection", "choose_stand", "passes", "rest_touches_object", "select_at_stand", "stand_change", "TURNS",
           "CHECKED", "ENOUGH", "STAND_IK", "STANDS_SELECTED"]
