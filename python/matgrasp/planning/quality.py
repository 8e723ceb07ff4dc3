"""Grasp quality: the epsilon measure and volume of the grasp wrench space (GWS).

Conventions (docs/grasp-quality.md): friction cones linearised by ``cone_edges``
edges with normal component 1 (the "L1" GWS of GraspIt and Dex-Net); wrench
``[f; lambda (p - c) x f]``; epsilon is the distance from the origin to the nearest GWS facet
when the origin is strictly inside, else 0.
"""

from __future__ import annotations

from typing import Optional

import numpy as np

from matgrasp import _core, arguments

#: "hull": qhull, epsilon and volume. "expanding": expanding polytope, the same epsilon
#: (exact, not an approximation) 30-70x faster than scipy's ConvexHull, volume NaN (unless it
#: fell back to qhull on nearly symmetric input; then the hull's volume).
METHODS = {"hull": _core.EpsilonMethod.hull, "expanding": _core.EpsilonMethod.expanding}

_Q = _core.QualityOptions()  # defaults, from the C++ options struct


def _method(method: str):
    if method not in METHODS:
        raise ValueError(f"method must be one of {sorted(METHODS)}, got {method!r}")
    return METHODS[method]


def contact_wrenches(
    points,
    normals,
    mu: float = _Q.mu,
    cone_edges: int = _Q.cone_edges,
    center=None,
    torque_scale: Optional[float] = None,
    torsional_friction: float = _Q.torsional_friction,
) -> np.ndarray:
    """(N * cone_edges, 6) float64 edge wrenches of N contacts; rows i*m .. i*m+m-1 are contact i.
    With ``torsional_friction`` t > 0, two more rows per contact follow them, N*m + 2i and
    N*m + 2i + 1: ``[n; lambda ((p - c) x n +- t n)]`` (N * (cone_edges + 2) rows in all).

    See :func:`grasp_quality` for the arguments.
    """
    return _core._contact_wrenches(*_inputs(points, normals, mu, cone_edges, center, torque_scale,
                                            torsional_friction=torsional_friction))


def _inputs(points, normals, mu, cone_edges, center, torque_scale, method="hull",
            torsional_friction: float = _Q.torsional_friction):
    p = arguments.points(points, "points")
    n = arguments.points(normals, "normals")
    if p.shape != n.shape:
        raise ValueError(f"points and normals must have the same shape (N, 3), got {p.shape} and {n.shape}")
    lengths = np.linalg.norm(n, axis=1)
    if (lengths <= 1e-12).any():
        i = int(np.flatnonzero(lengths <= 1e-12)[0])
        raise ValueError(f"normals must be nonzero inward directions; row {i} is {n[i].tolist()}")
    o = arguments.fill_required(_core.QualityOptions(), "grasp_quality", mu=mu, cone_edges=cone_edges,
                                torsional_friction=torsional_friction)
    o.method = _method(method)
    if center is not None:
        c = np.asarray(center, dtype=np.float64).reshape(-1)
        if c.shape != (3,) or not np.isfinite(c).all():
            raise ValueError(f"grasp_quality: center must be a finite point of shape (3,), got {center!r}")
        o.center = c
    if torque_scale is not None:
        o.torque_scale = arguments._convert("grasp_quality", "torque_scale", torque_scale, 1.0)
    arguments.checked(o)
    return p, n, o


def grasp_quality(
    points,
    normals,
    mu: float = _Q.mu,
    cone_edges: int = _Q.cone_edges,
    center=None,
    torque_scale: Optional[float] = None,
    method: str = "hull",
    torsional_friction: float = _Q.torsional_friction,
) -> _core.QualityResult:
    """Epsilon, volume and force closure of a grasp from its contacts.

    points: (N, 3) contact points on the object surface, metres.
    normals: (N, 3) inward surface normals at the contacts (normalised here; zero rejected).
    mu: Coulomb friction coefficient (>= 0); 0 = frictionless point contacts.
    cone_edges: edges m of the linearised friction cone (>= 3); 8 is the common choice.
    center: (3,) torque reference point, metres. Pass the object's centre of mass: the default,
        the centroid of the contact points, is only right when the contacts surround it, and a
        wrong reference point changes epsilon a lot.
    torque_scale: lambda in ``[f; lambda (p - c) x f]``, 1/metres. Default 1 / (largest
        distance from ``center`` to a contact point). GraspIt uses 1 / (largest distance from
        the centre of mass to an object vertex), which makes epsilon scale-invariant per object.
    method: "hull" (qhull; epsilon and volume) or "expanding" (same epsilon, much faster;
        volume NaN). Use "expanding" when ranking many candidates by epsilon.
    torsional_friction: soft-finger contacts, metres (>= 0): each contact also resists a moment
        about its normal up to this times its normal force (a soft pad; MuJoCo's condim 4
        torsional coefficient). 0 (default): point contacts with friction.

    Returns a QualityResult with ``.epsilon`` (dimensionless, 0 when not force closure, never
    negative), ``.volume`` (6-D GWS volume), ``.force_closure`` and ``.num_wrenches`` (N * m).
    """
    p, n, o = _inputs(points, normals, mu, cone_edges, center, torque_scale, method, torsional_friction)
    return _core._grasp_quality(p, n, o)


def epsilon_from_wrenches(wrenches, method: str = "hull") -> _core.QualityResult:
    """Epsilon, volume and force closure of raw (K, 6) wrenches (the GWS is their hull).

    Fewer than 7 wrenches, rank < 6 or a flat hull give epsilon 0, not force closure.
    """
    w = arguments.points(wrenches, "wrenches", 6)
    return _core._epsilon_from_wrenches(w, _method(method))
