"""Rotational symmetries of an object model, detected from its surface.

A rotation about an axis through the volume centroid is a symmetry when the rotated surface
samples lie as close to the surface as an independent set of samples does (mean distance to
the nearest reference sample within `tolerance` x that baseline). Candidate axes are the
principal axes of the surface; candidate angles 2 pi / n for n = 2..8, and a continuous
symmetry when several unrelated angles all pass. Poses are then scored modulo the group, as
BOP does (Hodan et al., "BOP: Benchmark for 6D Object Pose Estimation", ECCV 2018).
"""

from __future__ import annotations

import dataclasses
from typing import List, Optional, Tuple

import numpy as np

_ORDERS = (2, 3, 4, 5, 6, 8)
_IRRATIONAL = np.radians([23.0, 71.0, 137.0])  # angles no finite group below order 8 contains


def axis_angle(axis, angle: float) -> np.ndarray:
    a = np.asarray(axis, dtype=float)
    a = a / np.linalg.norm(a)
    k = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + np.sin(angle) * k + (1 - np.cos(angle)) * k @ k


def nearest_rotation(m) -> np.ndarray:
    """The rotation matrix nearest (Frobenius) to the 3 x 3 matrix ``m``."""
    u, _, vt = np.linalg.svd(np.asarray(m, dtype=float))
    d = np.sign(np.linalg.det(u @ vt))
    return u @ np.diag([1.0, 1.0, d]) @ vt


@dataclasses.dataclass
class ObjectSymmetry:
    """Rotations (S, 3, 3) about `center` (3,) (object frame) that map the object onto itself
    (the identity first), and `axis` (3,) of a continuous rotational symmetry or None."""

    center: np.ndarray
    rotations: np.ndarray
    axis: np.ndarray | None = None

    def __post_init__(self):
        # each rotation projected onto SO(3): the group's closure composes rotations found to
        # ~1e-7 thousands of times; the star's 48 drifted 2e-4 from orthonormal, and a
        # perceived pose turned by one of them was refused by grasp selection
        self.rotations = np.array([nearest_rotation(r) for r in np.asarray(self.rotations, dtype=float)])

    @property
    def label(self) -> str:
        if self.axis is not None:
            return "continuous" + (f"+{len(self.rotations)}" if len(self.rotations) > 1 else "")
        return "none" if len(self.rotations) == 1 else f"finite({len(self.rotations)})"

    def transforms(self, continuous_step: float = np.radians(5.0)) -> np.ndarray:
        """(S', 4, 4) object-frame transforms of the group, a continuous axis sampled every
        `continuous_step` radians (BOP's discretisation of continuous symmetries)."""
        rots = list(self.rotations)
        if self.axis is not None:
            steps = int(np.ceil(2 * np.pi / continuous_step))
            rots = [axis_angle(self.axis, 2 * np.pi * i / steps) @ r for r in rots for i in range(steps)]
        out = np.repeat(np.eye(4)[None], len(rots), axis=0)
        for i, r in enumerate(rots):
            out[i, :3, :3] = r
            out[i, :3, 3] = self.center - r @ self.center
        return out

    def rotation_error(self, r_est, r_gt) -> float:
        """Smallest angle (radians) between r_est and r_gt (object-to-robot rotations)
        modulo the symmetry; about a continuous axis only the axis direction counts."""
        r_est, r_gt = np.asarray(r_est, dtype=float), np.asarray(r_gt, dtype=float)
        best = np.inf
        for s in self.rotations:
            if self.axis is not None:
                a, b = r_est @ s @ self.axis, r_gt @ self.axis
                err = np.arccos(np.clip(a @ b, -1.0, 1.0))
            else:
                cosang = (np.trace((r_est @ s).T @ r_gt) - 1.0) / 2.0
                err = np.arccos(np.clip(cosang, -1.0, 1.0))
            best = min(best, float(err))
        return best

    def to_arrays(self, prefix: str) -> dict:
        return {f"{prefix}center": self.center, f"{prefix}rotations": self.rotations,
                f"{prefix}axis": self.axis if self.axis is not None else np.zeros(0)}

    @classmethod
    def from_arrays(cls, data, prefix: str):
        axis = np.asarray(data[f"{prefix}axis"])
        return cls(np.asarray(data[f"{prefix}center"]), np.asarray(data[f"{prefix}rotations"]),
                   axis if axis.size == 3 else None)


def surface_samples(vertices, faces, n: int, rng) -> np.ndarray:
    """(n, 3) points uniform over the surface area."""
    v, f = np.asarray(vertices, dtype=float), np.asarray(faces)
    a, b, c = v[f[:, 0]], v[f[:, 1]], v[f[:, 2]]
    area = 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)
    tri = rng.choice(len(f), size=n, p=area / area.sum())
    r1, r2 = rng.random(n), rng.random(n)
    s = np.sqrt(r1)
    return (1 - s)[:, None] * a[tri] + (s * (1 - r2))[:, None] * b[tri] + (s * r2)[:, None] * c[tri]


def nearest_distances(points, reference) -> np.ndarray:
    """(N,) distance from each point to its nearest reference point (OpenCV's brute-force
    matcher: exact, and far faster than a numpy distance matrix)."""
    from matgrasp.perception._opencv import cv2

    q = np.ascontiguousarray(points, dtype=np.float32)
    r = np.ascontiguousarray(reference, dtype=np.float32)
    matches = cv2().BFMatcher(cv2().NORM_L2).match(q, r)
    return np.array([m.distance for m in matches], dtype=float)


def _mean_nn(points, reference) -> float:
    return float(nearest_distances(points, reference).mean())


def _snap(axis, tol=np.radians(2.0)):
    """An axis within `tol` of an object-frame axis is taken to be that axis: models are
    built aligned with their frame, and sampled principal axes wobble by a fraction of a degree."""
    k = int(np.argmax(np.abs(axis)))
    if np.arccos(min(abs(axis[k]), 1.0)) < tol:
        out = np.zeros(3)
        out[k] = np.sign(axis[k])
        return out
    return axis / np.linalg.norm(axis)


def _candidate_axes(centred):
    """[(axis, orders)]: the principal axes with every order; where two principal moments
    (nearly) agree, the axes in their plane are arbitrary, so 2-fold axes are tried every
    5 degrees across that plane (the flips of a star-shaped prism)."""
    w, v = np.linalg.eigh(np.cov(centred.T))
    out: List[Tuple[np.ndarray, Tuple[int, ...], Optional[np.ndarray]]] = [
        (_snap(v[:, i]), _ORDERS, None) for i in range(3)]
    for i in range(3):
        j, k = [x for x in range(3) if x != i]
        if w[j] > 0 and abs(w[k] - w[j]) / w[k] < 0.05:
            n = _snap(v[:, i])
            e1 = v[:, j] - (v[:, j] @ n) * n  # in the plane of the (snapped) normal
            e1 /= np.linalg.norm(e1)
            e2 = np.cross(n, e1)
            for a in np.radians(np.arange(0.0, 180.0, 5.0)):
                out.append((_snap(np.cos(a) * e1 + np.sin(a) * e2), (2,), n))
    return out


def _best_flip(axis, normal, test, ref, c):
    """The 180-degree rotation about the axis within +-3 degrees of `axis` (turning about
    `normal`) that maps the samples closest onto the reference."""
    flips = []
    for da in np.radians(np.arange(-3.0, 3.01, 0.25)):
        a = axis_angle(normal, da) @ axis
        r = axis_angle(a, np.pi)
        flips.append((_mean_nn((test - c) @ r.T + c, ref), r))
    return min(flips, key=lambda scored: scored[0])[1]  # the first of equal scores


def detect_symmetry(model, samples: int = 800, reference: int = 3000, tolerance: float = 1.5,
                    seed: int = 0) -> ObjectSymmetry:
    """The rotational symmetries of a SilhouetteModel (its vertices, faces and centroid)."""
    if tolerance <= 1.0:
        raise ValueError(f"tolerance: expected > 1 (a multiple of the sampling baseline), got {tolerance}")
    rng = np.random.default_rng(seed)
    ref = surface_samples(model.vertices, model.faces, reference, rng)
    test = surface_samples(model.vertices, model.faces, samples, rng)
    c = model.centroid
    baseline = _mean_nn(test, ref)
    limit = tolerance * baseline

    def maps_onto_itself(r):
        return _mean_nn((test - c) @ r.T + c, ref) <= limit

    found, continuous, found_flip = [], None, False
    candidates = _candidate_axes(ref - c)
    normals = {id(a): n for a, _, n in candidates}

    def plane_normal_of(axis):
        return normals[id(axis)]

    for axis, orders, _ in candidates:
        if continuous is None and len(orders) > 1 and all(
                maps_onto_itself(axis_angle(axis, a)) for a in _IRRATIONAL):
            continuous = axis
            continue
        if len(orders) == 1:  # an in-plane flip: stop at the first, refined to its best angle
            if not found_flip and maps_onto_itself(axis_angle(axis, np.pi)):
                found.append(_best_flip(axis, plane_normal_of(axis), test, ref, c))
                found_flip = True
            continue
        for n in orders:
            r = axis_angle(axis, 2 * np.pi / n)
            if maps_onto_itself(r):
                found.append(r)
    if continuous is not None:  # rotations about the continuous axis itself add nothing
        found = [r for r in found if np.linalg.norm(r @ continuous - continuous) > 1e-6]
    group = [np.eye(3)]
    frontier = list(found)
    while frontier and len(group) < 48:  # close the group under composition
        g = frontier.pop()
        if any(np.allclose(g, h, atol=2e-2) for h in group):  # found axes are good to ~0.5 deg
            continue
        group.append(g)
        frontier.extend(x for h in list(group) for x in (g @ h, h @ g))
    return ObjectSymmetry(center=c, rotations=np.array(group), axis=continuous)
