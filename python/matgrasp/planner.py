"""plan_grasps: mesh -> medial axis -> candidates -> grasp tests -> GraspSet, in one call.

Every stage is its own C++ function (medial_axis, local_symmetry, candidate_grasps,
test_grasps); this module chains them and records what was done. The same chain is
``matgrasp::plan_grasps`` in C++ (cpp/include/matgrasp/planner.hpp).
"""

from __future__ import annotations

import time
from typing import Optional

import numpy as np

from matgrasp import _core
from matgrasp.candidates import candidate_grasps, local_symmetry
from matgrasp.graspset import GraspSet
from matgrasp.grasp_test import test_grasps
from matgrasp.hand import load_hand
from matgrasp.medial import medial_axis
from matgrasp.mesh import MeshLike, as_mesh


def plan_grasps(
    mesh: MeshLike,
    hand="armar3_right",
    r_n: float = 0.01,
    k: float = 0.0,
    mu: float = 0.5,
    seed: int = 0,
    *,
    samples: int = 20000,
    min_object_angle: float = np.deg2rad(120.0),
    max_diameter: Optional[float] = None,
    max_seeds: Optional[int] = 64,
    spread: Optional[float] = None,
    cone_edges: int = 8,
    method: str = "expanding",
    threads: int = 0,
    progress: bool = False,
    precomputed_medial_axis: Optional[_core.MedialAxis] = None,
) -> GraspSet:
    """Plan grasps of a known object (paper Sec. II).

    mesh: a path, (V, F) arrays, a TriangleMesh or a trimesh-like object (metres).
    hand: a HandModel, a bundled hand name ("armar3_right", "parallel_jaw") or a URDF path.
    r_n, k, min_object_angle, max_diameter: the candidate stage (see candidate_grasps); mu,
    cone_edges, method: the grasp test's quality measure (see test_grasps). samples, seed: the
    medial axis. max_seeds (default 64, so at most 512 candidates) and spread thin out the
    candidate seeds evenly; pass max_seeds=None to test every candidate (tens of thousands on
    real objects). progress: print one line per stage. precomputed_medial_axis: reuse a
    MedialAxis of this mesh (then samples and seed do not apply to it).

    Returns a GraspSet with one tested grasp per candidate: poses (G, 4, 4) in the object
    frame, joint values, contacts, epsilon, volume, force_closure, status, the candidate it
    came from, and ``info`` with the parameters, counts and per-stage timings.
    """
    if not isinstance(hand, _core.HandModel):
        hand = load_hand(hand)
    mesh = as_mesh(mesh)
    say = print if progress else (lambda *a, **k: None)
    t0 = time.perf_counter()
    ma = (precomputed_medial_axis if precomputed_medial_axis is not None
          else medial_axis(mesh, samples=samples, seed=seed, threads=threads))
    t1 = time.perf_counter()
    say(f"medial axis: {len(ma)} spheres in {t1 - t0:.2f} s")
    sym = local_symmetry(ma, r_n=r_n, k=k, min_object_angle=min_object_angle, max_diameter=max_diameter,
                         threads=threads)
    cands = candidate_grasps(ma, r_n=r_n, k=k, min_object_angle=min_object_angle, max_diameter=max_diameter,
                             max_seeds=max_seeds, spread=spread, seed=seed, symmetry=sym, threads=threads)
    t2 = time.perf_counter()
    say(f"candidates: {len(cands)} in {t2 - t1:.2f} s")
    tested = test_grasps(mesh, hand, cands, mu=mu, cone_edges=cone_edges, method=method, threads=threads)
    t3 = time.perf_counter()
    fc = int(np.sum(tested.force_closure))
    say(f"grasp tests: {fc} of {len(tested)} force closure in {t3 - t2:.2f} s")

    counts = [len(c) for c in tested.contacts]
    offsets = np.concatenate([[0], np.cumsum(counts)]).astype(np.int64)
    stack = lambda arrays: np.vstack(arrays) if arrays and offsets[-1] else np.zeros((0, 3))
    return GraspSet(
        poses=tested.poses, joint_values=tested.joint_values, epsilon=tested.epsilon,
        volume=tested.volume, force_closure=tested.force_closure, status=tested.status,
        candidate=np.arange(len(cands), dtype=np.int64), targets=np.asarray(cands.targets),
        approaches=np.asarray(cands.approaches), orientations=np.asarray(cands.orientations),
        contact_offsets=offsets, contact_points=stack(tested.contacts), contact_normals=stack(tested.normals),
        dof_names=list(hand.dof_names),
        info={
            "mesh": str(getattr(mesh, "source", "mesh")), "hand": hand.name,
            "parameters": {"r_n": r_n, "k": k, "mu": mu, "seed": seed, "samples": samples,
                           "min_object_angle": float(min_object_angle),
                           "max_diameter": max_diameter, "max_seeds": max_seeds, "spread": spread,
                           "cone_edges": cone_edges, "method": method},
            "counts": {"spheres": len(ma), "candidates": len(cands), "force_closure": fc,
                       "axis_candidates": int(np.sum(cands.classes == "axis")),
                       "rim_candidates": int(np.sum(cands.classes == "plane_rim"))},
            "seconds": {"medial_axis": t1 - t0, "candidates": t2 - t1, "test": t3 - t2, "total": t3 - t0},
        },
    )
