"""plan_grasps: mesh -> medial axis -> candidates -> grasp trials -> GraspSet, in one call.

The chain runs in C++ (``matgrasp::plan_grasps``, one crossing of the Python/C++ boundary);
this module converts the arguments into its options and wraps the arrays it returns.
"""

from __future__ import annotations

import time
from typing import Optional, Tuple

import numpy as np

from matgrasp import _core, arguments
from matgrasp.fingerprint import mesh_hash
from matgrasp.planning.candidates import candidate_options
from matgrasp.planning.graspset import GraspSet
from matgrasp.planning.hand import load_hand
from matgrasp.planning.medial_axis import medial_axis_options
from matgrasp.planning.mesh import MeshLike, prepare
from matgrasp.planning.trial import trial_options

_P = _core.PlannerOptions()  # defaults, from the C++ options structs


def planner_options(r_n: float = _P.candidates.symmetry.r_n, k: float = _P.candidates.symmetry.filter.k,
                    mu: float = _P.trial.quality.mu, seed: int = 0, *, samples: int = _P.medial_axis.samples,
                    min_object_angle: float = _P.candidates.symmetry.filter.min_object_angle,
                    max_diameter: Optional[float] = None, max_seeds: Optional[int] = _P.candidates.max_seeds,
                    spread: Optional[float] = None, cone_edges: int = _P.trial.quality.cone_edges,
                    method: str = "expanding", threads: int = 0, min_extent: float = _P.min_extent,
                    max_extent: float = _P.max_extent, support=None,
                    plane_normal_approaches: bool = _P.candidates.plane_normal_approaches, top_down=None,
                    top_down_rolls: int = _P.candidates.top_down_rolls,
                    top_down_tilt: float = _P.candidates.top_down_tilt,
                    patch_grid: int = _P.trial.patch_grid,
                    contact_distance: float = _P.trial.contact_distance,
                    centre_on_object: bool = _P.trial.centre_on_object,
                    torsional_friction: float = _P.trial.quality.torsional_friction,
                    lift_off_support: bool = _P.trial.lift_off_support,
                    palm_clearance: float = _P.trial.palm_clearance) -> _core.PlannerOptions:
    """A checked PlannerOptions from the keyword arguments of ``plan_grasps``."""
    o = _core.PlannerOptions()
    o.medial_axis = medial_axis_options(samples, seed, stage="plan_grasps")
    o.candidates = candidate_options(r_n, k, min_object_angle, max_diameter, max_seeds=max_seeds,
                                     spread=spread, seed=seed, plane_normal_approaches=plane_normal_approaches,
                                     top_down=top_down, top_down_rolls=top_down_rolls,
                                     top_down_tilt=top_down_tilt, stage="plan_grasps")
    if max_seeds is None:
        o.candidates.max_seeds = 0  # every candidate
    o.trial = trial_options(mu, cone_edges, method=method, support=support, patch_grid=patch_grid,
                            contact_distance=contact_distance, centre_on_object=centre_on_object,
                            torsional_friction=torsional_friction,
                            lift_off_support=lift_off_support, palm_clearance=palm_clearance, stage="plan_grasps")
    arguments.fill(o, "plan_grasps", threads=threads, min_extent=min_extent, max_extent=max_extent)
    return arguments.checked(o)


def run_planner(mesh: MeshLike, hand="armar3_right", r_n: float = _P.candidates.symmetry.r_n,
                k: float = _P.candidates.symmetry.filter.k, mu: float = _P.trial.quality.mu,
                seed: int = 0, *, medial_axis: Optional[_core.MedialAxis] = None, progress: bool = False,
                **options) -> Tuple[_core.Plan, GraspSet]:
    """``plan_grasps`` that also returns the C++ Plan: every stage's result (medial axis,
    symmetry, candidates, trials), for figures and notebooks."""
    if not isinstance(hand, _core.HandModel):
        hand = load_hand(hand)
    o = planner_options(r_n, k, mu, seed, **options)
    t0 = time.perf_counter()
    obj = prepare(mesh)
    if medial_axis is not None and not isinstance(medial_axis, _core.MedialAxis):
        raise TypeError(f"plan_grasps: medial_axis must be a MedialAxis, got {type(medial_axis).__name__}")
    plan = _core._plan_grasps(obj, hand, o, medial_axis)
    seconds = time.perf_counter() - t0
    gs = grasp_set(plan, obj.mesh, hand, o, seconds)
    if progress:
        c = gs.info["counts"]
        s = plan.seconds
        # the axis / rim breakdown counts the tried candidates, so it stands beside them
        print(f"medial axis: {c['spheres']} spheres in {s.medial_axis:.2f} s; candidates: "
              f"{c['candidates_all']:,}, {c['tried']} tried ({c['axis_candidates']} axis, {c['rim_candidates']} rim"
              + (f", {c['point_candidates']} point" if c['point_candidates'] else "") + "; "
              f"max_seeds {options.get('max_seeds', _P.candidates.max_seeds)}) in "
              f"{s.candidates:.2f} s; trials: {c['force_closure']} force closure in {s.trials:.2f} s")
    return plan, gs


def plan_grasps(mesh: MeshLike, hand="armar3_right", r_n: float = _P.candidates.symmetry.r_n,
                k: float = _P.candidates.symmetry.filter.k, mu: float = _P.trial.quality.mu,
                seed: int = 0, **options) -> GraspSet:
    """Plan grasps of a known object (paper Sec. II).

    mesh: a path, (V, F) arrays, a TriangleMesh, a PreparedObject or a trimesh-like object
    (metres). hand: a HandModel, a bundled hand name ("armar3_right", "parallel_jaw") or a
    URDF path. r_n, k (and min_object_angle, max_diameter): the candidate stage (see
    candidate_grasps); mu (and cone_edges, method): the trials' quality measure (see
    try_grasps); samples, seed: the medial axis. max_seeds (default 64, so at most 512
    candidates are tried) and spread thin out the candidate seeds evenly; max_seeds=None tries
    every candidate (tens of thousands on real objects). min_extent / max_extent (metres,
    default 0.01 / 1.0): objects outside are refused as a probable unit mistake. threads:
    0 = all cores. support: the table the object will rest on, (normal, offset) in the object
    frame or a RestingPose (``resting_poses``): grasps whose hand would cross it fail
    ("support_collision") and fingers stop on it; None plans for the object alone, as the
    paper does. plane_normal_approaches: rim spheres also approached along their plane's
    normals (top grasps of flat objects; off by default, the paper's candidates). top_down,
    top_down_rolls: every seed also approached straight down against ``top_down`` (the
    table's up in the object frame; None: off) at that many hand rolls over a half turn (see
    candidate_grasps); top_down_tilt (radians, 0 = off): each also tilted by +- that angle
    about the hand's +y. patch_grid n > 0: a touching box shape or flat mesh face (a flat
    fingertip or jaw pad) contacts the object at n x n points over the touching area, not one
    (see try_grasps); 0: point contacts; -1 (default): 3 for a gripper (one DoF closing two
    opposing jaws), 0 for other hands; ``info["parameters"]["patch_grid"]`` records the n used.
    contact_distance (m, default 1 mm): a hand shape this close to the object after closing
    touches it (see try_grasps). centre_on_object (default on): a gripper whose one DoF closes
    two opposing jaws centres on the object when one jaw touches first (see try_grasps).
    torsional_friction (m, default 0: point contacts, the paper's): soft-finger contacts in the
    force-closure test (see grasp_quality).
    lift_off_support (default on, with a support): a grasp the table stopped is tried again
    with the hand lifted off it (see try_grasps). palm_clearance (m, default 0, with a
    support): the palm is kept that much farther above the table than the fingers.
    progress: print a line of counts and timings. medial_axis: reuse a
    MedialAxis of this mesh (samples and seed then do not apply to it).

    Returns a GraspSet with one tried grasp per candidate: poses (G, 4, 4) in the object
    frame, joint values, contacts, epsilon, volume, force_closure, status, the candidate it
    came from, and ``info`` with the parameters, counts, per-stage timings and provenance.
    """
    return run_planner(mesh, hand, r_n, k, mu, seed, **options)[1]


def grasp_set(plan: _core.Plan, mesh: _core.TriangleMesh, hand: _core.HandModel, o: _core.PlannerOptions,
              seconds: float) -> GraspSet:
    """The GraspSet of a Plan, with parameters, counts, timings and provenance."""
    import matgrasp

    trials, cands = plan.trials, plan.candidates
    sym = plan.symmetry
    classes = np.asarray(cands.classes)
    return GraspSet(
        poses=trials.poses, joint_values=np.asarray(trials.joint_values, dtype=np.float64),
        approach_joint_values=np.asarray(trials.approach_joint_values, dtype=np.float64),
        epsilon=np.asarray(trials.epsilon), volume=np.asarray(trials.volume),
        force_closure=np.asarray(trials.force_closure, dtype=bool), status=np.asarray(trials.status),
        candidate=np.arange(len(cands), dtype=np.int64), targets=np.asarray(cands.targets),
        approaches=np.asarray(cands.approaches), orientations=np.asarray(cands.orientations),
        contact_offsets=np.asarray(trials.contact_offsets, dtype=np.int64),
        contact_points=np.asarray(trials.contact_points), contact_normals=np.asarray(trials.contact_normals),
        dof_names=list(hand.dof_names),
        info={
            "object": {"source": mesh.source, "mesh_hash": mesh_hash(mesh),
                       "extent": float(np.ptp(np.asarray(mesh.vertices), axis=0).max()),
                       "repair": _repair_info(mesh)},
            "hand": _hand_record(hand),
            "software": {"matgrasp": matgrasp.__version__},
            "parameters": {"r_n": sym.r_n, "k": sym.k, "mu": o.trial.quality.mu, "seed": o.medial_axis.sampling.seed,
                           "samples": o.medial_axis.samples,
                           "min_object_angle": o.candidates.symmetry.filter.min_object_angle,
                           "max_diameter": o.candidates.symmetry.filter.max_diameter or None,
                           "max_seeds": o.candidates.max_seeds or None, "spread": o.candidates.spread or None,
                           "cone_edges": o.trial.quality.cone_edges, "method": o.trial.quality.method.name,
                           "support": _support_info(o.trial),
                           "plane_normal_approaches": bool(o.candidates.plane_normal_approaches),
                           "top_down": (None if not np.any(o.candidates.top_down) else
                                        [float(x) for x in o.candidates.top_down]),
                           "top_down_rolls": int(o.candidates.top_down_rolls),
                           "top_down_tilt": float(o.candidates.top_down_tilt),
                           "patch_grid": int(_core._resolved_patch_grid(hand, o.trial)),
                           "contact_distance": float(o.trial.contact_distance),
                           "centre_on_object": bool(o.trial.centre_on_object),
                           "torsional_friction": float(o.trial.quality.torsional_friction),
                           "lift_off_support": bool(o.trial.lift_off_support),
                           "palm_clearance": float(o.trial.palm_clearance)},
            "counts": {"spheres": len(plan.medial_axis), "candidates_all": int(plan.candidates.unthinned),
                       "tried": len(cands),
                       "force_closure": int(np.sum(trials.force_closure)),
                       "axis_candidates": int(np.sum(classes == "axis")),
                       "rim_candidates": int(np.sum(classes == "plane_rim")),
                       "point_candidates": int(np.sum(classes == "point"))},
            "seconds": {"medial_axis": plan.seconds.medial_axis, "candidates": plan.seconds.candidates,
                        "trials": plan.seconds.trials, "total": seconds},
        },
    )


def _repair_info(mesh: _core.TriangleMesh):
    """What loading did to make the mesh a solid (None: nothing was needed, or the mesh was
    built field by field): the grasps belong to the repaired surface."""
    r = mesh.report
    if r is None or not r.repair_method:
        return None
    return {"reason": r.repair_reason, "method": r.repair_method, "distance": float(r.repair_distance),
            "filled_holes": int(r.filled_holes), "wrap_alpha": float(r.wrap_alpha), "wrap_offset": float(r.wrap_offset)}


def _support_info(trial: _core.GraspTrialOptions):
    """The support plane as [nx, ny, nz, offset] (JSON-friendly), None without one."""
    n = np.asarray(trial.support_normal, dtype=float)
    return None if not n.any() else [*map(float, n), float(trial.support_offset)]


def _hand_record(hand) -> dict:
    """What a GraspSet says of its hand: name and URDF, and the hand file a URDF of other
    conventions was loaded with (load_hand(source, config=config))."""
    from matgrasp.planning.hand import hand_description
    out = {"name": hand.name, "source": hand.source}
    d = hand_description(hand)
    if d is not None:
        out["config"] = d.config_source
    return out
