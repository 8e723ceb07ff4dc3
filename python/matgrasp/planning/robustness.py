"""Robustness of planned grasps to where the hand really ends up.

A grasp planned to the millimetre is executed by an arm with a calibration error: after
visual servoing the hand is still 2-10 mm off (benchmarks/README_execution.md). Each
force-closure grasp is tried again with its target shifted by ``shift`` along the two axes
across the approach (the retract finds the touch along it), with the plan's table plane,
friction and trial rules; its robustness is the share of those trials that are still force closure (after
the pose-error robust metrics of Weisz and Allen, ICRA 2012, by sampling). On the simulated
ARMAR-IIIb, grasps robust to 1 cm held 9 of 10 executions with the calibration error against
46 of 58 for the others (bundled objects, servo_error). Ranking by robustness before epsilon
is what ``select_grasps`` does when a GraspSet carries it.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from matgrasp.planning.hand import load_hand
from matgrasp.planning.mesh import MeshLike, prepare
from matgrasp.planning.trial import try_grasps

#: How far (m) the target is shifted; the servoed hand's error is of this size.
SHIFT = 0.01


def with_robustness(grasp_set, mesh: MeshLike, hand="armar3_right", shift: float = SHIFT):
    """A copy of ``grasp_set`` with ``robustness`` filled for its force-closure grasps (0 for
    the others): four trials each, targets moved by +-``shift`` m across the approach.
    ``mesh`` must be the object the set was planned for (checked by content hash)."""
    if not (np.isfinite(shift) and shift > 0):
        raise ValueError(f"with_robustness: shift must be a length > 0 m, got {shift!r}")
    hand = hand if not isinstance(hand, str) else load_hand(hand)
    obj = prepare(mesh)
    grasp_set.check_matches(obj.mesh, hand)
    params = grasp_set.info.get("parameters", {})
    support = params.get("support")
    rob = np.zeros(len(grasp_set))
    fc = np.flatnonzero(grasp_set.force_closure)
    if len(fc):
        targets = grasp_set.targets[fc]
        a = grasp_set.approaches[fc] / np.linalg.norm(grasp_set.approaches[fc], axis=1, keepdims=True)
        o = grasp_set.orientations[fc]
        y = o - np.sum(o * a, axis=1, keepdims=True) * a
        y /= np.linalg.norm(y, axis=1, keepdims=True)
        x = np.cross(y, a)
        held = np.zeros(len(fc))
        # the plan's own trial: its friction, contacts and table rules (a palm kept higher
        # than the fingers, flat pads' patches), so a shifted grasp is judged as planned
        same = {k: params[k] for k in ("mu", "cone_edges", "patch_grid", "lift_off_support", "palm_clearance")
                if k in params}
        for d in (x, -x, y, -y):
            trials = try_grasps(obj, hand, (targets + shift * d, a, o),
                                support=None if support is None else (support[:3], support[3]), **same)
            held += np.asarray(trials.force_closure, dtype=float)
        rob[fc] = held / 4
    info = dict(grasp_set.info)
    info["robustness"] = {"shift": float(shift), "trials_per_grasp": 4}
    return dataclasses.replace(grasp_set, robustness=rob, info=info)


__all__ = ["SHIFT", "with_robustness"]
