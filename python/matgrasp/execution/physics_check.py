"""Rank the executable grasps by trying them in physics first: the hand alone (the
floating-hand rig) comes in along each selected grasp's approach to the object resting on the
table, closes and lifts, at the planned pose and shifted and tilted by the arm's remaining
error; each trial then hangs a growing weight on the object. Grasps that hold the most go
first.

Why: force closure and the kinematic robustness score (planning/robustness) rate the grasp with
the object held still. On the robot the approach pushes the object, fingers land a few
millimetres off, and the table is in the way: on the held-out split 11 of 20 attempts that
closed the hand did not lift, 9 of them with the servo within 4 mm of its target
(benchmarks/README_unseen.md, commit 06d0ba8). The check runs the same MuJoCo contact model as
the simulated robot but knows neither the object's mass nor its friction: it assumes
``PhysicsCheck.mass`` (heavy) and the planner's friction coefficient (the low end of what the
objects have), so a grasp that passes holds the lighter and the less slippery objects too.
GraspIt! and DexGraspBench likewise judge planned grasps by simulating them, with the hand alone.
"""

from __future__ import annotations

import dataclasses
import time
from typing import Dict, List, Optional

import numpy as np

from matgrasp.planning.hand import SQUEEZE
from matgrasp.robot.camera import rotation_from_vector


@dataclasses.dataclass(frozen=True)
class PhysicsCheck:
    """How the selected grasps are tried (metres, kilograms).

    mass: the heaviest object the check asks a grasp to hold (the robot does not know the
    object's mass): the heaviest household object the benchmarks put on the table (0.5 kg);
    lift_mass: the object's mass while it is lifted, after which a growing weight up to
    ``mass`` pulls it down: each trial scores the share of ``mass`` it held, so grasps that
    hold less than 0.5 kg are still told apart (with a fixed 0.5 kg, every grasp of the bundled
    dog scored 0, and with 0.3 kg the bottle lying down, 0.4 kg in that run, was dropped by a
    grasp that had lifted it in 4 of 5 trials); friction: against the fingers (the planner's
    default mu); position_error (m) and rotation_error (rad): the sideways shift (perpendicular
    to the approach) and the tilt of each of the four perturbed trials, what is left of the
    arm's error after self-calibration and servoing (the servo ends within 4 mm on the held-out
    split; the marker is a ball, so the hand's orientation is not servoed: on the bundled box
    lying flat the calibrated hand was 3.1 deg off the planned orientation); max_checked: grasps tried, in the selection's order; enough: stop
    once this many grasps lifted at every shift."""

    mass: float = 0.5
    lift_mass: float = 0.1
    friction: float = 0.5
    position_error: float = 0.004
    rotation_error: float = 0.05
    max_checked: int = 20
    enough: int = 3
    squeeze: float = SQUEEZE

    def __post_init__(self):
        for name in ("mass", "friction"):
            if not (getattr(self, name) > 0):
                raise ValueError(f"PhysicsCheck.{name}: expected > 0, got {getattr(self, name)!r}")
        if not (0 < self.lift_mass <= self.mass):
            raise ValueError(f"PhysicsCheck.lift_mass: expected in (0, mass], got {self.lift_mass!r}")
        if not (self.position_error >= 0):
            raise ValueError(f"PhysicsCheck.position_error: expected >= 0 m, got {self.position_error!r}")
        if not (self.rotation_error >= 0):
            raise ValueError(f"PhysicsCheck.rotation_error: expected >= 0 rad, got {self.rotation_error!r}")
        if self.max_checked < 1 or self.enough < 1:
            raise ValueError("PhysicsCheck: max_checked >= 1 and enough >= 1")


def _perturbations(approach: np.ndarray, distance: float, angle: float) -> List[np.ndarray]:
    """The planned pose (identity) and four errors as (4, 4) transforms applied on the left in
    the robot frame about the hand base's origin: each a shift of ``distance`` perpendicular to
    ``approach`` (+-u, +-v) and a tilt of ``angle`` about the other perpendicular axis."""
    a = approach / max(np.linalg.norm(approach), 1e-12)
    u = np.cross(a, [0.0, 0.0, 1.0])
    if np.linalg.norm(u) < 1e-6:  # approaching straight down: any horizontal pair
        u = np.array([1.0, 0.0, 0.0])
    u /= np.linalg.norm(u)
    v = np.cross(a, u)
    out = [np.eye(4)]
    if distance > 0 or angle > 0:
        for shift, axis in ((u, v), (-u, -v), (v, -u), (-v, u)):
            E = np.eye(4)
            E[:3, :3] = rotation_from_vector(angle * axis)
            E[:3, 3] = distance * shift
            out.append(E)
    return out


def _perturbed(pose: np.ndarray, E: np.ndarray, centre: np.ndarray) -> np.ndarray:
    """``pose`` rotated by E's rotation about ``centre`` and shifted by E's translation."""
    out = pose.copy()
    out[:3, :3] = E[:3, :3] @ pose[:3, :3]
    out[:3, 3] = centre + E[:3, :3] @ (pose[:3, 3] - centre) + E[:3, 3]
    return out


def rank_by_physics(selection, object_mesh, object_pose, scene, check: PhysicsCheck = PhysicsCheck(),
                    hand: str = "armar3_right", dof_names: Optional[List[str]] = None, preferred=None,
                    base=None, cache: Optional[Dict[tuple, tuple]] = None):
    """``selection`` (SelectedGrasps, robot frame) re-ordered by score, the selection's own
    order within a tie: per trial (the planned pose and four perturbed), the share of
    ``check.mass`` it held (0 where it did not lift ``check.lift_mass``), summed; a grasp
    that does not lift at the planned pose is not tried perturbed (score 0); grasps not tried (past ``enough`` or ``max_checked``)
    keep their order after the tried ones that held ``check.mass`` every time. ``object_mesh``: the
    object's mesh; ``object_pose`` (4, 4): where the object is believed to be; ``scene``: the
    table. ``dof_names``: the order of the selection's hand values (GraspSet.dof_names;
    default the rig's hand's). ``preferred`` (K,) bool: grasps tried first, and that go first
    among grasps of one class of score (execution: those whose wrist marker the head will see):
    held every time, then partly or not tried, then never lifted (a seen grasp that lifts
    nothing does not go before an unseen one that holds: on random_315, dev split, it did and
    dropped the object).
    ``base``: the plate fixed under the object (Placement.base_box(); without it the moon
    wired upright onto cardboard fell over in every trial). The scores go to
    ``info["physics_check"]``."""
    from matgrasp.planning.mesh import as_mesh, validate_mesh
    from matgrasp.sim import PhysicsSettings, sim_object
    from matgrasp.sim.floating_hand import FloatingHandRig
    t0 = time.perf_counter()
    if len(selection) == 0:
        return selection
    mesh = as_mesh(object_mesh)
    volume = validate_mesh(mesh).volume
    obj = sim_object(mesh, "object", density=check.lift_mass / volume, friction=check.friction, base=base)
    rig = FloatingHandRig(obj, hand=hand, settings=PhysicsSettings(), table=scene.table)
    names = list(dof_names) if dof_names is not None else rig.dofs
    if sorted(names) != sorted(rig.dofs):
        raise ValueError(f"rank_by_physics: hand values for DoFs {names}, the rig's hand has {rig.dofs}")
    order = [names.index(d) for d in rig.dofs]
    T_obj = np.asarray(object_pose, dtype=float)
    n = len(selection)
    first = np.ones(n, bool) if preferred is None else np.asarray(preferred, dtype=bool)
    if first.shape != (n,):
        raise ValueError(f"rank_by_physics: preferred must have shape ({n},), got {first.shape}")
    front = np.argsort(~first, kind="stable")       # the preferred ones are tried first
    selection, first = _permuted(selection, front), first[front]
    tried = min(n, check.max_checked)
    score = np.full(n, np.nan)
    reasons: Dict[int, str] = {}
    full = 0
    simulated = 0
    # trials per grasp: the planned pose and the perturbed ones
    best = len(_perturbations(np.array([1.0, 0, 0]), check.position_error, check.rotation_error))
    for i in range(tried):
        if full >= check.enough:
            break
        pre, grasp = np.asarray(selection.pregrasp_poses[i]), np.asarray(selection.poses[i])
        cache_key = (int(selection.index[i]), round(float(np.linalg.norm(grasp[:3, 3] - pre[:3, 3])), 3))
        if cache is not None and cache_key in cache:
            score[i], reasons[i] = cache[cache_key]
            full += score[i] >= best - 1e-9
            continue
        simulated += 1
        open_q = np.asarray(selection.approach_joint_values[i], dtype=float)[order]
        closed_q = np.asarray(selection.joint_values[i], dtype=float)[order]
        held = 0.0
        shifts = _perturbations(grasp[:3, 3] - pre[:3, 3], check.position_error, check.rotation_error)
        for k, E in enumerate(shifts):
            # the arm's error turns the hand about the wrist, where the servo's marker is
            P, G = _perturbed(pre, E, pre[:3, 3]), _perturbed(grasp, E, grasp[:3, 3])
            r = rig.approach_trial(T_obj, P, G, open_q, closed_q, squeeze=check.squeeze,
                                   load=check.mass - check.lift_mass)
            if k == 0:
                reasons[i] = r.reason
            if not r.held:
                if k == 0:
                    break   # not even at the planned pose: no need for the shifts
                continue
            held += (check.lift_mass + r.held_load) / check.mass
        score[i] = held
        full += held >= len(shifts) - 1e-9
        if cache is not None:
            cache[cache_key] = (held, reasons[i])
    # lifted at every shift > untried (after ``enough``) > partly > never
    key = np.where(np.isnan(score), best - 0.5, score)
    perm = np.lexsort((-key, ~first, -np.array([score_class(k, best) for k in key])))
    out = _permuted(selection, perm)
    out.info = dict(out.info, physics_check={
        "scores": [None if np.isnan(score[j]) else round(float(score[j]), 3) for j in perm],
        "preferred": [bool(first[j]) for j in perm],
        "of": best, "reasons": [reasons.get(int(j), "not_tried") for j in perm],
        "seconds": time.perf_counter() - t0, "simulated": simulated, "mass": check.mass, "friction": check.friction,
        "position_error": check.position_error, "rotation_error": check.rotation_error})
    return out


def score_class(score: float, of: int) -> int:
    """2: held the check's mass in all ``of`` trials; 1: partly (or not tried, scored of - 0.5);
    0: never lifted. Grasps are ranked by it before the head's view of them."""
    return 2 if score >= of - 1e-9 else 1 if score > 0 else 0


def _permuted(selection, perm):
    rows = ("index", "poses", "pregrasp_poses", "q", "pregrasp_q", "joint_values", "approach_joint_values", "epsilon",
            "joint_limit_margin", "manipulability")
    return dataclasses.replace(selection, **{f: np.asarray(getattr(selection, f))[perm] for f in rows})


__all__ = ["PhysicsCheck", "rank_by_physics", "score_class"]
