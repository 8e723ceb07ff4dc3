"""Execution with any hand, floating: the object put down on the simulated table as it falls,
grasps planned for that table with the hand, the executable ones tried in physics first
(physics_check, as on the arm), and the best one executed by the hand alone: in along its
approach from the pre-grasp, close, lift 10 cm.

Why floating: the simulated ARMAR-IIIb carries its own hand only (its arm, wrist marker and
calibration are ARMAR's). A hand from another URDF has no arm here, so its grasps are executed
the way GraspIt! and DexGraspBench execute them, with the hand base moved kinematically. What
this leaves out, and the arm-mounted execution (trials.run_trials) has: inverse kinematics and
reachability (every grasp above the table is reachable), the arm's calibration error and the
servo (the hand is exactly where it is sent), and the robot's body in the way. The object is
the executed one (its own mass and friction: sim_object's defaults), not the physics check's
heavier, more slippery stand-in.
"""

from __future__ import annotations

import dataclasses
import time
from typing import Callable, List, Optional

import numpy as np


@dataclasses.dataclass
class FloatingAttempt:
    """One placement executed by the floating hand. ``grasp``: the GraspSet row executed (-1:
    none); ``reason``: "lifted", "no_force_closure_grasp", "no_candidate" (every force-closure
    grasp's pre-grasp is below the table top), or the rig's failure ("no_contact", "dropped",
    "slipped", "knocked_away"); ``physics_score``: the check's score of the executed grasp
    and of how many trials (None without the check)."""

    trial: int
    placement: str
    success: bool
    reason: str
    grasp: int
    physics_score: Optional[str]
    rise: float
    seconds: float


#: the pictures of an attempt: stage -> panel label, in order
FLOATING_STAGES = {"approached": "at the grasp", "closed": "closed", "lifted": "after the lift"}


def floating_selection(grasp_set, object_pose, table_top: float, pregrasp_distance: float = 0.1):
    """The grasp set's force-closure grasps as SelectedGrasps in the table's frame (no arm, so
    no IK: q and pregrasp_q are empty), best first (robustness, then epsilon), leaving out
    those whose pre-grasp (``pregrasp_distance`` m back along the approach) puts the hand
    base below ``table_top`` (m)."""
    from matgrasp.robot.selection import SelectedGrasps, grasp_poses_in, rank_order
    fc = np.flatnonzero(np.asarray(grasp_set.force_closure, dtype=bool))
    hand, pre, _ = grasp_poses_in(grasp_set, object_pose, pregrasp_distance, rows=fc)
    clear = pre[:, 2, 3] > table_top
    reasons = np.full(len(grasp_set), "not_force_closure", dtype=object)
    reasons[fc[~clear]] = "pregrasp_below_table"
    keep = np.flatnonzero(clear)
    keep = keep[rank_order(grasp_set, fc[keep])]
    rows = fc[keep]
    reasons[rows] = "selected"
    empty = np.zeros((len(rows), 0))
    return SelectedGrasps(
        index=rows, poses=hand[keep], pregrasp_poses=pre[keep], q=empty, pregrasp_q=empty.copy(),
        joint_values=np.asarray(grasp_set.joint_values, dtype=float)[rows],
        approach_joint_values=np.asarray(grasp_set.approach_joint_values, dtype=float)[rows],
        epsilon=np.asarray(grasp_set.epsilon, dtype=float)[rows],
        joint_limit_margin=np.full(len(rows), np.nan), manipulability=np.full(len(rows), np.nan),
        reasons=reasons.astype(str), chain="floating", joint_names=[],
        info={"pregrasp_distance": [pregrasp_distance], "confirmed_by_ik": False})


def run_floating_trials(mesh, grasp_set, hand, placement, *, trials: int = 5, seed: int = 0, first: int = 0,
                        scene=None, check=None, physics_check: bool = True, name: str = "object",
                        mass: Optional[float] = None, friction: Optional[float] = None, pictures=None,
                        progress: Optional[Callable[[FloatingAttempt], None]] = None) -> List[FloatingAttempt]:
    """``trials`` seeded placements (trials.placements: the scene's spot +- 5 cm, any yaw) of
    ``mesh`` resting as ``placement`` says, each executed by ``hand`` (a name or URDF path
    load_hand takes, the one ``grasp_set`` was planned with for that table) floating: the
    object settles, the force-closure grasps clear of the table are ranked in physics
    (``check``: a PhysicsCheck, default PhysicsCheck(); ``physics_check=False``: in the
    selection's order), and the first is executed (FloatingHandRig.approach_trial) with the
    check's squeeze. ``mass`` (kg) and ``friction``: the executed object's (default
    sim_object's density and friction). ``pictures``: a folder for one PNG per executed attempt
    (``floating_{name}_{trial}.png``: the hand at the grasp, closed, after the lift)."""
    from matgrasp.execution.physics_check import PhysicsCheck, rank_by_physics
    from matgrasp.execution.trials import OBJECT_RGBA, object_physics, placements
    from matgrasp.robot.scene import standard_scene
    from matgrasp.sim import sim_object
    from matgrasp.sim.floating_hand import FloatingHandRig
    scene = standard_scene() if scene is None else scene
    check = PhysicsCheck() if check is None else check
    obj = sim_object(mesh, name, rgba=OBJECT_RGBA, base=placement.base_box(),
                     **object_physics(mesh, mass, friction))
    rig = FloatingHandRig(obj, hand=hand, table=scene.table)
    order = [list(grasp_set.dof_names).index(d) for d in rig.dofs]
    any_force_closure = bool(np.asarray(grasp_set.force_closure).any())
    out = []
    for t, pose in enumerate(placements(scene, trials, seed, placement=placement), start=first):
        t0 = time.perf_counter()
        rest = rig.settle(pose)
        selection = floating_selection(grasp_set, rest, scene.table_top_height)
        if not any_force_closure or len(selection) == 0:
            reason = "no_candidate" if any_force_closure else "no_force_closure_grasp"
            attempt = FloatingAttempt(t, placement.note, False, reason, -1, None, float("nan"),
                                      time.perf_counter() - t0)
        else:
            score = None
            if physics_check:
                selection = rank_by_physics(selection, mesh, rest, scene, check, hand=hand,
                                            dof_names=list(grasp_set.dof_names), base=placement.base_box())
                s = selection.info["physics_check"]["scores"][0]
                score = f"{s:.2f}/{selection.info['physics_check']['of']}" if s is not None else "not tried"
            frames: dict = {}
            # one viewpoint for the three frames, above where the object rests: the lift shows
            view = rest[:3, 3] + [0.0, 0.0, 0.05]
            on_stage = None if pictures is None else (
                lambda stage: frames.__setitem__(stage, rig.picture(lookat=view, distance=0.6)))
            r = rig.approach_trial(rest, selection.pregrasp_poses[0], selection.poses[0],
                                   np.asarray(selection.approach_joint_values[0])[order],
                                   np.asarray(selection.joint_values[0])[order], squeeze=check.squeeze, on_stage=on_stage)
            attempt = FloatingAttempt(t, placement.note, bool(r.held), "lifted" if r.held else r.reason,
                                      int(selection.index[0]), score, r.rise, time.perf_counter() - t0)
            if pictures is not None:
                from pathlib import Path
                from matgrasp.execution.trials import _save_frames
                hand_name = getattr(hand, "name", hand)
                _save_frames(Path(pictures) / f"floating_{name}_{t}.png", frames,
                             f"{name}, attempt {t}, {hand_name} floating: {attempt.reason}; placed {placement.note}",
                             labels=FLOATING_STAGES)
        out.append(attempt)
        if progress is not None:
            progress(attempt)
    rig.close()
    return out


def attempt_line(a: FloatingAttempt) -> str:
    """One line per attempt, as the arm's trial_line."""
    what = "success" if a.success else f"failed ({a.reason})"
    extra = f", grasp {a.grasp}" if a.grasp >= 0 else ""
    if a.physics_score is not None:
        extra += f", physics check {a.physics_score}"
    if np.isfinite(a.rise):
        extra += f", rose {100 * a.rise:.1f} cm"
    return f"  attempt {a.trial}: {what}{extra}; placed {a.placement}; {a.seconds:.1f} s"


__all__ = ["FloatingAttempt", "floating_selection", "run_floating_trials", "attempt_line"]
