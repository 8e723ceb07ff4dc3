"""The grasp trial: place the hand at each candidate, back it out of the object, close the
fingers until they touch, and rate the contacts (epsilon of the grasp wrench space).

Procedure and pitfalls: docs/grasp-trial.md. The work is done in C++ (FCL), in parallel over
candidates, with results identical to a serial run; the result is one ``GraspTrials`` of
arrays, a row per candidate.
"""

from __future__ import annotations

import numpy as np

from matgrasp import _core, arguments
from matgrasp.planning.mesh import MeshLike, prepare
from matgrasp.planning.quality import METHODS

_T = _core.GraspTrialOptions()  # defaults, from the C++ options struct

#: Status names in code order, from the bound C++ enum.
STATUS_NAMES = tuple(name for name, _ in sorted(_core.GraspStatus.__members__.items(), key=lambda kv: int(kv[1])))


def trial_options(mu: float = _T.quality.mu, cone_edges: int = _T.quality.cone_edges, *,
                  torsional_friction: float = _T.quality.torsional_friction,
                  retract_step: float = _T.retract_step, max_retract: float = _T.max_retract,
                  gap_tolerance: float = _T.gap_tolerance, contact_distance: float = _T.contact_distance,
                  cluster_radius: float = _T.cluster_radius, patch_grid: int = _T.patch_grid,
                  self_collision: bool = _T.self_collision, lift_off_support: bool = _T.lift_off_support,
                  centre_on_object: bool = _T.centre_on_object,
                  method: str = "expanding", threads: int = _T.threads, support=None,
                  palm_clearance: float = _T.palm_clearance, stage: str = "try_grasps") -> _core.GraspTrialOptions:
    """A checked GraspTrialOptions from keyword arguments (see ``try_grasps``)."""
    if method not in METHODS:
        raise ValueError(f"{stage}: method must be one of {sorted(METHODS)}, got {method!r}")
    normal, offset = support_plane(support, stage)
    o = arguments.fill(_core.GraspTrialOptions(), stage, **{"quality.mu": mu, "quality.cone_edges": cone_edges,
                                                         "quality.torsional_friction": torsional_friction},
                       retract_step=retract_step, max_retract=max_retract, gap_tolerance=gap_tolerance,
                       contact_distance=contact_distance, cluster_radius=cluster_radius, patch_grid=patch_grid,
                       self_collision=self_collision, lift_off_support=lift_off_support,
                       centre_on_object=centre_on_object,
                       palm_clearance=palm_clearance, threads=threads)
    o.quality.method = METHODS[method]
    o.support_normal, o.support_offset = normal, offset
    return arguments.checked(o)


def support_plane(support, stage: str = "try_grasps"):
    """(normal (3,), offset) of a support given as None (no table: a zero normal), a
    (normal, offset) pair or anything with ``.normal`` and ``.offset`` (a RestingPose): the
    table is the plane normal . x = offset in the object frame, normal pointing into the
    object's side."""
    if support is None:
        return np.zeros(3), 0.0
    if hasattr(support, "normal") and hasattr(support, "offset"):
        support = (support.normal, support.offset)
    try:
        normal, offset = support
        normal = np.asarray(normal, dtype=float).reshape(3)
        offset = float(offset)
    except (TypeError, ValueError):
        raise ValueError(f"{stage}: support must be None, (normal (3,), offset) or a RestingPose, "
                         f"got {support!r}") from None
    length = np.linalg.norm(normal)
    if not (np.all(np.isfinite(normal)) and np.isfinite(offset) and length > 1e-9):
        raise ValueError(f"{stage}: support must have a finite non-zero normal and a finite offset, got {support!r}")
    return normal / length, offset / length


def try_grasps(mesh: MeshLike, hand: _core.HandModel, candidates, mu: float = _T.quality.mu,
               cone_edges: int = _T.quality.cone_edges, **options) -> _core.GraspTrials:
    """Try every candidate grasp on the object.

    mesh: a closed mesh (path, arrays, TriangleMesh) or a PreparedObject (``matgrasp.prepare``:
    built once, reused by repeated calls). hand: a HandModel (``load_hand``; its collision
    set-up is built on first use and reused). candidates: a Candidates (``candidate_grasps``)
    or a tuple (targets, approaches, orientations) of (M, 3) arrays: target points, unit
    directions from the hand toward the object, the hand's +y.

    The gcp frame is placed at the target with its z axis along the approach; the hand is backed
    out in ``retract_step`` steps until collision-free, then bisected back to touching within
    ``gap_tolerance``; every DoF then closes until the links it moves touch. Links within
    ``contact_distance`` give one contact each (nearest object point), merged within
    ``cluster_radius``. ``support``: a table the object rests on, (normal, offset) in the object
    frame (the plane normal . x = offset, normal into the object's side) or a RestingPose; no
    hand link may cross it (status "support_collision" when the hand cannot be placed clear of
    it); ``palm_clearance`` (m, default 0): the palm and base, which no DoF moves, are kept that
    much farther above the table than the fingers (a hand lowered by the arm's error stalls on
    its palm, a finger only stops). ``patch_grid`` n > 0: a touching box shape (or mesh hull,
    on its flat face toward the object) also adds the object points nearest an n x n grid over
    that face; 0: point contacts only; -1 (default): 3 for a gripper (a DoF that alone closes two
    opposing jaws: flat pads, whose one point contact each is never force closure), 0 for any
    other hand (round fingertips). ``self_collision``: a
    closing DoF also stops when its links touch other links of the hand. ``torsional_friction``
    (m, default 0: point contacts): soft-finger contacts in the rating (see grasp_quality).
    ``centre_on_object``
    (default on): a DoF that alone closes two opposing jaws (a gripper's one actuator) keeps
    closing after the first jaw touches, the hand moving sideways so that jaw stays put, until
    something else touches (the grasp's pose is then the centred one), as a gripper centres on
    a free object; where the other jaw closes on nothing, nothing is moved. ``lift_off_support``
    (default on, with a support): a grasp that is not force closure because the table stopped a
    closing finger is tried again with the hand lifted until the posture it closes to against
    the object alone clears the table. method: "expanding" (fast, volume NaN) or "hull" (epsilon
    and volume). threads: 0 = all cores.

    Returns GraspTrials: ``poses`` (G, 4, 4) hand base in the object frame, ``joint_values``
    (G, D), ``epsilon``, ``volume``, ``retract`` (G,), ``status`` (G,) names of GraspStatus,
    ``force_closure`` (G,), ``contacts(g)`` -> (points, inward normals), all contacts as
    ``contact_offsets`` (G + 1,) into ``contact_points`` and ``contact_normals`` (C, 3).
    Raises ValueError on bad input.
    """
    if not isinstance(hand, _core.HandModel):
        raise ValueError(f"try_grasps: hand must be a HandModel (load_hand), got {type(hand).__name__}")
    if not isinstance(candidates, _core.Candidates):
        try:
            t, a, o = candidates
        except (TypeError, ValueError):
            raise ValueError("try_grasps: candidates must be a Candidates or a tuple "
                             "(targets, approaches, orientations)") from None
        t = arguments.points(t, "targets")
        a = arguments.points(a, "approaches")
        o = arguments.points(o, "orientations")
        if not len(t) == len(a) == len(o):
            raise ValueError(f"try_grasps: {len(t)} targets, {len(a)} approaches and {len(o)} orientations")
        candidates = _core._candidates_from_arrays(t, a, o)
    opts = trial_options(mu, cone_edges, **options)
    return _core._try_grasps(prepare(mesh), hand, candidates, opts)


__all__ = ["try_grasps", "trial_options", "STATUS_NAMES"]
