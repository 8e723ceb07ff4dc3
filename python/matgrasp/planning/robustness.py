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

import collections
import dataclasses

import numpy as np

from matgrasp.planning.hand import load_hand
from matgrasp.planning.mesh import MeshLike, prepare
from matgrasp.planning.trial import try_grasps

#: How far (m) the target is shifted; the servoed hand's error is of this size.
SHIFT = 0.01


def with_robustness(grasp_set, mesh: MeshLike, hand="armar3_right", shift: float = SHIFT,
                    on_demand: bool = False):
    """A copy of ``grasp_set`` with ``robustness`` filled for its force-closure grasps (0 for
    the others): four trials each, targets moved by +-``shift`` m across the approach.
    ``mesh`` must be the object the set was planned for (checked by content hash).

    on_demand: rate none yet; the force-closure grasps' robustness stays NaN and
    ``info["robustness"]["on_demand"]`` is set, and grasp selection (``select_grasps``,
    ``rank_order``) rates the grasps it ranks, best epsilon first, as far as its ranking needs
    (``rate_on_demand``): the same grasps are chosen as with every grasp rated, at the cost of
    the few it looks at (a table's rating took 1.7-9 s of its 4-13 s, growing with the
    force-closure grasps; execution tries a handful)."""
    if not (np.isfinite(shift) and shift > 0):
        raise ValueError(f"with_robustness: shift must be a length > 0 m, got {shift!r}")
    hand = hand if not isinstance(hand, str) else load_hand(hand)
    obj = prepare(mesh)
    grasp_set.check_matches(obj.mesh, hand)
    fc = np.flatnonzero(grasp_set.force_closure)
    rob = np.zeros(len(grasp_set))
    info = dict(grasp_set.info)
    info["robustness"] = {"shift": float(shift), "trials_per_grasp": 4}
    if on_demand:
        rob[fc] = np.nan
        info["robustness"]["on_demand"] = True
        out = dataclasses.replace(grasp_set, robustness=rob, info=info)
        _remember(out, obj, hand)
        return out
    if len(fc):
        rob[fc] = _shifted_trials(obj, hand, grasp_set, fc, shift)
    return dataclasses.replace(grasp_set, robustness=rob, info=info)


def _shifted_trials(obj, hand, grasp_set, rows: np.ndarray, shift: float) -> np.ndarray:
    """(len(rows),) the share of the four shifted trials of each grasp in ``rows`` that are force
    closure. Each trial is its own (try_grasps): a grasp's figure does not depend on the others
    rated with it."""
    params = grasp_set.info.get("parameters", {})
    support = params.get("support")
    targets = grasp_set.targets[rows]
    a = grasp_set.approaches[rows] / np.linalg.norm(grasp_set.approaches[rows], axis=1, keepdims=True)
    o = grasp_set.orientations[rows]
    y = o - np.sum(o * a, axis=1, keepdims=True) * a
    y /= np.linalg.norm(y, axis=1, keepdims=True)
    x = np.cross(y, a)
    held = np.zeros(len(rows))
    # the plan's own trial: its friction, contacts and table rules (a palm kept higher
    # than the fingers, flat pads' patches), so a shifted grasp is judged as planned
    same = {k: params[k] for k in ("mu", "cone_edges", "patch_grid", "lift_off_support", "palm_clearance")
            if k in params}
    for d in (x, -x, y, -y):
        trials = try_grasps(obj, hand, (targets + shift * d, a, o),
                            support=None if support is None else (support[:3], support[3]), **same)
        held += np.asarray(trials.force_closure, dtype=float)
    return held / 4


def pending(grasp_set, rows=None) -> np.ndarray:
    """The grasps of ``rows`` (default all) whose robustness is still to be rated on demand."""
    rows = np.arange(len(grasp_set)) if rows is None else np.asarray(rows, dtype=int)
    if not (grasp_set.info.get("robustness") or {}).get("on_demand"):
        return rows[:0]
    fc = np.asarray(grasp_set.force_closure, dtype=bool)[rows]
    return rows[fc & np.isnan(np.asarray(grasp_set.robustness, dtype=float)[rows])]


def rate_on_demand(grasp_set, rows, mesh=None) -> None:
    """Rate, in place, the grasps of ``rows`` still pending (``pending``) in a set planned with
    ``on_demand``. ``mesh``: the object the set was planned for (checked by content hash),
    needed unless the set was rated on demand in this process before; the hand is the one the
    set names (``info["hand"]["source"]``)."""
    todo = pending(grasp_set, rows)
    if not len(todo):
        return
    obj, hand = _rating_inputs(grasp_set, mesh)
    grasp_set.robustness[todo] = _shifted_trials(obj, hand, grasp_set, todo, grasp_set.info["robustness"]["shift"])


#: (mesh hash, hand source) -> (prepared object, hand): rating on demand happens over many
#: selection calls (every placement, platform turn and stand of a trial); a prepared object
#: holds its trees, so only the last few are kept.
_INPUTS: "collections.OrderedDict[tuple, tuple]" = collections.OrderedDict()
_KEEP = 4


def _key(grasp_set) -> tuple:
    return ((grasp_set.info.get("object") or {}).get("mesh_hash"), (grasp_set.info.get("hand") or {}).get("source"))


def _remember(grasp_set, obj, hand) -> None:
    _INPUTS[_key(grasp_set)] = (obj, hand)
    _INPUTS.move_to_end(_key(grasp_set))
    while len(_INPUTS) > _KEEP:
        _INPUTS.popitem(last=False)


def _rating_inputs(grasp_set, mesh):
    key = _key(grasp_set)
    if key in _INPUTS and mesh is None:
        return _INPUTS[key]
    if mesh is None:
        raise ValueError("this grasp set's robustness is rated on demand (with_robustness(on_demand=True)): "
                         "give the object's mesh (object_mesh=) to rate the grasps being ranked")
    if key in _INPUTS:
        grasp_set.check_matches(mesh)   # the cached object is the one this set was planned for
        return _INPUTS[key]
    if key[1] is None:
        raise ValueError("this grasp set records no hand source: cannot rate its robustness on demand")
    hand = load_hand(key[1])
    obj = prepare(mesh)
    grasp_set.check_matches(obj.mesh, hand)
    _remember(grasp_set, obj, hand)
    return obj, hand


__all__ = ["SHIFT", "pending", "rate_on_demand", "with_robustness"]
