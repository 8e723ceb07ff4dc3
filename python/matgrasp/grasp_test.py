"""The grasp test: place the hand at each candidate, back it out of the object, close the
fingers until they touch, and rate the contacts (epsilon of the grasp wrench space).

Procedure and pitfalls: reference/force-closure-facts.md. The work is done in C++ (FCL), in
parallel over candidates, with results identical to a serial run.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import List, Optional

import numpy as np

from matgrasp import _core
from matgrasp.mesh import MeshLike, as_mesh
from matgrasp.quality import METHODS

STATUS_NAMES = ("force_closure", "not_force_closure", "no_contact", "collision_after_retract")


@dataclass
class GraspTestResults:
    """Per-candidate arrays (G candidates, D hand DoFs), metres and radians.

    poses: (G, 4, 4) hand base in the object frame, after the retract.
    joint_values: (G, D) closed DoF values.
    epsilon: (G,) epsilon of the GWS, 0 unless force closure.
    volume: (G,) GWS volume (NaN unless method="hull").
    force_closure: (G,) bool.
    status: (G,) str, one of STATUS_NAMES.
    retract: (G,) how far the hand was backed out along -approach.
    contacts, normals: length-G lists of (C, 3) object-side contact points and inward normals.
    """

    poses: np.ndarray
    joint_values: np.ndarray
    epsilon: np.ndarray
    volume: np.ndarray
    force_closure: np.ndarray
    status: np.ndarray
    retract: np.ndarray
    contacts: List[np.ndarray]
    normals: List[np.ndarray]

    def __len__(self) -> int:
        return len(self.epsilon)


def _directions(name, value, rows=None) -> np.ndarray:
    try:
        a = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError) as e:
        raise ValueError(f"{name} must be a float array of shape (M, 3)") from e
    if a.ndim == 1 and a.size == 3:
        a = a.reshape(1, 3)
    if a.ndim != 2 or a.shape[1] != 3:
        raise ValueError(f"{name} must have shape (M, 3), got {a.shape}")
    if rows is not None and a.shape[0] != rows:
        raise ValueError(f"{name} has {a.shape[0]} rows, targets have {rows}")
    if not np.isfinite(a).all():
        raise ValueError(f"{name} must be finite")
    return np.ascontiguousarray(a)


def _number(name, value, low, strict):
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a finite number, got {value!r}") from None
    if not np.isfinite(v) or v < low or (strict and v == low):
        raise ValueError(f"{name} must be {'>' if strict else '>='} {low}, got {value!r}")
    return v


def test_grasps(
    mesh: MeshLike,
    hand: _core.HandModel,
    candidates,
    mu: float = 0.5,
    cone_edges: int = 8,
    *,
    retract_step: float = 0.003,
    max_retract: float = 0.3,
    gap_tolerance: float = 1e-4,
    contact_distance: float = 1e-3,
    cluster_radius: float = 0.003,
    patch_grid: int = 0,
    self_collision: bool = True,
    method: str = "expanding",
    threads: int = 0,
) -> GraspTestResults:
    """Test every candidate grasp on the object.

    mesh: a TriangleMesh or a mesh file path; must be closed (the inside test guards against
    hand links hidden inside the object). hand: a HandModel (``load_hand``). candidates: a
    Candidates (``candidate_grasps``) or a tuple (targets, approaches, orientations) of (M, 3)
    arrays: target points, unit directions from the hand toward the object, the hand's +y.
    The gcp frame is placed at the target with its z axis along the approach; the hand is
    backed out in ``retract_step`` steps until collision-free, then bisected back to touching
    within ``gap_tolerance``; every DoF then closes until the links it moves touch. Links
    within ``contact_distance`` give one contact each (nearest object point), merged within
    ``cluster_radius``. ``patch_grid`` n > 0: a touching box shape also adds the object points
    nearest an n x n grid over its face toward the object (within ``contact_distance``), so a
    flat jaw on a flat face is a contact patch rather than one point. ``self_collision``: a
    closing DoF also stops when its links touch other links of the hand (adjacent links and
    pairs touching when open excepted). method: "expanding" (fast, volume NaN) or "hull" (epsilon and volume).
    Raises ValueError on bad input.
    """
    if not isinstance(hand, _core.HandModel):
        raise ValueError(f"hand must be a HandModel (load_hand), got {type(hand).__name__}")
    if isinstance(candidates, _core.Candidates):
        t, a, o = candidates.targets, candidates.approaches, candidates.orientations
    else:
        try:
            t, a, o = candidates
        except (TypeError, ValueError):
            raise ValueError("candidates must be a Candidates or a tuple (targets, approaches, orientations)") from None
    t = _directions("targets", t)
    a = _directions("approaches", a, len(t))
    o = _directions("orientations", o, len(t))
    opts = _core.GraspTestOptions()
    opts.mu = _number("mu", mu, 0.0, False)
    if not isinstance(cone_edges, (int, np.integer)) or isinstance(cone_edges, bool) or cone_edges < 3:
        raise ValueError(f"cone_edges must be an integer >= 3, got {cone_edges!r}")
    opts.cone_edges = int(cone_edges)
    opts.retract_step = _number("retract_step", retract_step, 0.0, True)
    opts.max_retract = _number("max_retract", max_retract, 0.0, False)
    opts.gap_tolerance = _number("gap_tolerance", gap_tolerance, 0.0, True)
    opts.contact_distance = _number("contact_distance", contact_distance, 0.0, True)
    opts.cluster_radius = _number("cluster_radius", cluster_radius, 0.0, False)
    if not isinstance(patch_grid, (int, np.integer)) or isinstance(patch_grid, bool) or not 0 <= patch_grid <= 32:
        raise ValueError(f"patch_grid must be an integer in 0..32, got {patch_grid!r}")
    opts.patch_grid = int(patch_grid)
    opts.self_collision = bool(self_collision)
    if method not in METHODS:
        raise ValueError(f"method must be one of {sorted(METHODS)}, got {method!r}")
    opts.method = METHODS[method]
    if not isinstance(threads, (int, np.integer)) or threads < 0:
        raise ValueError(f"threads must be an integer >= 0, got {threads!r}")
    opts.threads = int(threads)

    results = _core._test_grasps(as_mesh(mesh), hand, t, a, o, opts)
    g, d = len(results), hand.num_dofs
    return GraspTestResults(
        poses=np.array([r.pose for r in results]).reshape(g, 4, 4),
        joint_values=np.array([r.dofs for r in results], dtype=np.float64).reshape(g, d),
        epsilon=np.array([r.epsilon for r in results], dtype=np.float64),
        volume=np.array([r.volume for r in results], dtype=np.float64),
        force_closure=np.array([r.status == _core.GraspStatus.force_closure for r in results], dtype=bool),
        status=np.array([r.status_name for r in results], dtype=object).astype(str) if g else np.zeros(0, dtype=str),
        retract=np.array([r.retract for r in results], dtype=np.float64),
        contacts=[np.asarray(r.contacts).reshape(-1, 3) for r in results],
        normals=[np.asarray(r.normals).reshape(-1, 3) for r in results],
    )


# Not a pytest test despite the name.
test_grasps.__test__ = False

__all__ = ["test_grasps", "GraspTestResults", "STATUS_NAMES"]
