"""Resting poses of an object on a table: the faces of its convex hull it can lie on, how
likely each is when the object is put down at random, and how far it tilts before it topples.

An object resting on a flat table touches it with a face of its convex hull. That face holds
it when the centre of mass projects (along gravity) inside the face; the distance of that
projection to the face's nearest edge, over the height of the centre of mass, is the tangent
of the tilt at which the object topples over that edge (the tipping angle). Probabilities are
the quasi-static ones of Goldberg et al., "Part pose statistics: estimators and experiments"
(IEEE T-RA 15(5), 1999): an object dropped with a uniformly random orientation first lands
on the hull face its centre of mass "sees" straight down (each face gets the solid angle it
subtends from the centre of mass), and a face that cannot hold it rolls it over the edge its
centre of mass lies beyond, onto the neighbouring face, until a stable one is reached.
The solid angles are estimated from a fixed set of directions, so results are deterministic.

Uniform density is assumed (centre of mass = volume centroid), as everywhere in matgrasp.
"""

from __future__ import annotations

import dataclasses
from typing import Dict, List, Set

import numpy as np

from matgrasp.planning.mesh import MeshLike, prepare


@dataclasses.dataclass(frozen=True)
class RestingPose:
    """One stable resting pose.

    normal (3,): the table's normal in the object frame, pointing from the table into the
    object (the object frame's "up" in this pose); offset: the table is the plane
    normal . x = offset (the object lies on normal . x >= offset). ``rotation`` (3, 3): a
    rotation taking the object frame to a frame with this normal as +z (compose with a yaw about
    z to place the object); probability: quasi-static probability of landing in this pose;
    tipping_angle (rad): the tilt that topples it; com_height (m): its centre of mass above the
    table; support_points (K, 3): the hull face's corners; centre_of_mass (3,) (object frame)."""

    normal: np.ndarray
    offset: float
    probability: float
    tipping_angle: float
    com_height: float
    support_points: np.ndarray
    centre_of_mass: np.ndarray

    @property
    def rotation(self) -> np.ndarray:
        return rotation_to_z(self.normal)

    def placed(self, xy=(0.0, 0.0), yaw: float = 0.0, table_height: float = 0.0) -> np.ndarray:
        """(4, 4) object pose in the world: resting in this pose on a table at
        ``table_height``, turned by ``yaw`` about the vertical, its centre of mass above ``xy``."""
        c, s = np.cos(yaw), np.sin(yaw)
        R = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]) @ self.rotation
        T = np.eye(4)
        T[:3, :3] = R
        com_xy = (R @ self.centre_of_mass)[:2]
        T[:3, 3] = (xy[0] - com_xy[0], xy[1] - com_xy[1], table_height - self.offset)
        return T

    def __repr__(self) -> str:
        n = ", ".join(f"{v:+.2f}" for v in self.normal)
        return (f"<RestingPose up ({n}) p={self.probability:.2f} tipping {np.degrees(self.tipping_angle):.1f} deg, "
                f"centre of mass {100 * self.com_height:.1f} cm up>")


def rotation_to_z(n: np.ndarray) -> np.ndarray:
    """A rotation R with R @ n = +z for a unit vector n (the smallest one; a half turn about x
    when n is -z, or so close to it that 1 + n.z rounds to nothing)."""
    z = np.array([0.0, 0.0, 1.0])
    v = np.cross(n, z)
    c = float(n @ z)
    if np.linalg.norm(v) < 1e-12 or c < -1 + 1e-12:
        return np.eye(3) if c > 0 else np.diag([1.0, -1.0, -1.0])
    vx = np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])
    return np.eye(3) + vx + vx @ vx / (1 + c)


def _fibonacci_sphere(n: int) -> np.ndarray:
    i = np.arange(n) + 0.5
    z = 1 - 2 * i / n
    phi = np.pi * (1 + 5 ** 0.5) * i
    r = np.sqrt(1 - z * z)
    return np.column_stack([r * np.cos(phi), r * np.sin(phi), z])


def _merge_coplanar(eq: np.ndarray, neighbors: np.ndarray, tol: float, size: float):
    """Labels of the hull's triangles grouped into planar faces (adjacent triangles whose
    planes agree within ``tol`` radians and ``tol`` x ``size`` metres)."""
    n = len(eq)
    label = -np.ones(n, dtype=np.int64)
    k = 0
    for start in range(n):
        if label[start] >= 0:
            continue
        label[start] = k
        stack = [start]
        while stack:
            t = stack.pop()
            for u in neighbors[t]:
                if label[u] < 0 and eq[u, :3] @ eq[start, :3] > np.cos(tol) and abs(eq[u, 3] - eq[start, 3]) < tol * size:
                    label[u] = k
                    stack.append(u)
        k += 1
    return label, k


def resting_poses(mesh: MeshLike, *, min_probability: float = 0.0, directions: int = 20000,
                  coplanar_tolerance: float = 0.02) -> List[RestingPose]:
    """The stable resting poses of a closed mesh on a flat table, most probable first.

    min_probability: drop poses less likely than this. directions: how many drop directions
    estimate the probabilities (a Fibonacci sphere: deterministic; 20,000 give about +-0.01).
    coplanar_tolerance: hull triangles whose planes agree this well (radians, and that many
    object sizes) form one face (a box's side is one face, not many triangles)."""
    from scipy.spatial import ConvexHull

    obj = prepare(mesh)
    v = np.asarray(obj.mesh.vertices, dtype=float)
    com = np.asarray(obj.centroid, dtype=float)
    size = float(np.ptp(v, axis=0).max())
    hull = ConvexHull(v)
    eq = hull.equations  # outward n . x + c <= 0 inside
    label, faces = _merge_coplanar(eq, hull.neighbors, coplanar_tolerance, size)

    # Per face: outward normal, the centre of mass's height above it, the projected centre's
    # signed distance to the face's edges (positive inside) and which edge is most violated.
    normals = np.zeros((faces, 3))
    heights = np.zeros(faces)
    margins = np.zeros(faces)
    corners: List[np.ndarray] = [np.empty((0, 3))] * faces
    over_edge: List[tuple] = [(0, 0)] * faces
    # A rounded object's hull is mostly faces of one triangle (the bundled bottle: 2,526 of
    # 2,638): those are done all at once (_triangle_faces), the others one by one.
    order = np.argsort(label, kind="stable")
    starts = np.searchsorted(label[order], np.arange(faces + 1))
    single = np.flatnonzero(np.diff(starts) == 1)
    done = _triangle_faces(v, com, eq[order[starts[single]]], hull.simplices[order[starts[single]]])
    ok = single[done.ok]
    normals[ok], heights[ok], margins[ok] = done.normal[done.ok], done.height[done.ok], done.margin[done.ok]
    for f, c, (i, j) in zip(ok.tolist(), done.corners[done.ok], done.edge[done.ok].tolist()):
        corners[f], over_edge[f] = c, (i, j)
    rest = np.setdiff1d(np.arange(faces), ok)
    for f in rest.tolist():
        tris = order[starts[f]:starts[f + 1]]
        nrm = eq[tris, :3].mean(axis=0)
        nrm /= np.linalg.norm(nrm)
        idx = np.unique(hull.simplices[tris])
        pts = v[idx]
        normals[f] = nrm
        heights[f] = float(np.max(pts @ nrm) - com @ nrm)
        ring, d = _footprint(pts, com, nrm)
        margins[f] = d.min() if len(ring) >= 3 else -np.inf
        corners[f] = pts[ring]
        e = int(np.argmin(d)) if len(ring) >= 2 else 0
        over_edge[f] = (idx[ring[e]], idx[ring[(e + 1) % len(ring)]])

    # Which face each drop direction lands on: the face plane the ray from the centre of
    # mass along it meets first, at t = dist / cos, the smallest over planes it points at
    # (cos > 0). With the centre inside (every dist > 0) that is the largest cos / dist, and
    # planes it points away from give <= 0: one matrix product and an argmax per block instead
    # of a divide and a mask. With the one-triangle faces at once and the walks that stop at a
    # resolved face, resting_poses took 17.6 s instead of 54.4 s CPU over the 8 bundled objects
    # and 9 shared scans (3.1x, the old code beside it in one run), with identical poses.
    dirs = _fibonacci_sphere(directions)
    dist = -(eq[:, :3] @ com + eq[:, 3])  # > 0: the centre is inside the hull
    scaled = (eq[:, :3] / np.maximum(dist, 1e-300)[:, None]).T
    landed = np.empty(directions, dtype=np.int64)
    for s in range(0, directions, 2048):
        landed[s:s + 2048] = label[np.argmax(dirs[s:s + 2048] @ scaled, axis=1)]
    share = np.bincount(landed, minlength=faces) / directions

    # Faces that cannot hold the object roll it over their most violated edge.
    vertex_faces: Dict[int, Set[int]] = {}
    for ti, tri in enumerate(hull.simplices):
        for i in tri:
            vertex_faces.setdefault(int(i), set()).add(int(label[ti]))
    # Each roll goes to one face, so every face on a walk ends where the walk ends: walks stop
    # at a face already resolved (on the banana 55,000 steps without that, 4,300 with it).
    stable = margins > 0
    target = np.where(stable, np.arange(faces), -2)  # -2: not resolved yet, -1: rolls off
    for f in np.flatnonzero(~stable).tolist():
        if target[f] != -2:
            continue
        path, seen, g, end = [f], {f}, f, -1
        while True:
            i, j = over_edge[g]
            nxt = (vertex_faces[int(i)] & vertex_faces[int(j)]) - {g}
            if not nxt:
                break
            g = max(nxt, key=lambda h: normals[h] @ normals[g])
            if target[g] != -2:
                end = int(target[g])
                break
            if g in seen:
                break
            seen.add(g)
            path.append(g)
        target[path] = end
    prob = np.zeros(faces)
    np.add.at(prob, target[target >= 0], share[target >= 0])
    lost = share[target < 0].sum()
    if prob.sum() > 0:
        prob *= (1.0 + lost / prob.sum()) if lost > 0 else 1.0

    out = []
    for f in np.flatnonzero(stable).tolist():
        if prob[f] < min_probability:
            continue
        up = -normals[f]
        out.append(_pose(up, float(np.min(v @ up)), prob[f], float(np.arctan2(margins[f], heights[f])),
                         heights[f], corners[f], com))
    out.sort(key=lambda r: -r.probability)
    return out


def _pose(up, offset, p, tip, h, pts, com):
    return RestingPose(normal=up, offset=offset, probability=float(p),
                       tipping_angle=tip, com_height=float(h), support_points=pts, centre_of_mass=com)


@dataclasses.dataclass
class _TriangleFaces:
    ok: np.ndarray       # (F,) False where the triangle is degenerate seen along its normal
    normal: np.ndarray   # (F, 3) outward
    height: np.ndarray   # (F,) the centre of mass above the face
    margin: np.ndarray   # (F,) the projected centre's distance to the nearest edge (> 0 inside)
    corners: np.ndarray  # (F, 3, 3) counter-clockwise, as _footprint orders them
    edge: np.ndarray     # (F, 2) vertex indices of the edge nearest the projected centre


def _triangle_faces(v: np.ndarray, com: np.ndarray, eq: np.ndarray, tris: np.ndarray) -> _TriangleFaces:
    """What the face loop computes for hull faces of one triangle each, vectorised: the same
    basis, ring order and edge distances as _footprint on the triangle's sorted vertices."""
    nrm = eq[:, :3] / np.linalg.norm(eq[:, :3], axis=1, keepdims=True)
    idx = np.sort(tris, axis=1)
    pts = v[idx]                                                   # (F, 3, 3)
    height = np.max(np.einsum("fij,fj->fi", pts, nrm), axis=1) - nrm @ com
    ref = np.where((np.abs(nrm[:, 0]) < 0.9)[:, None], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0])
    a = np.cross(nrm, ref)
    a /= np.linalg.norm(a, axis=1, keepdims=True)
    b = np.cross(nrm, a)
    p2 = np.stack([np.einsum("fij,fj->fi", pts, a), np.einsum("fij,fj->fi", pts, b)], axis=2)  # (F, 3, 2)
    c2 = np.column_stack([a @ com, b @ com])
    srt = np.lexsort((p2[:, :, 1], p2[:, :, 0]), axis=1)           # _convex_ring's order
    o = np.take_along_axis(p2, srt[:, :, None], axis=1)
    turn = ((o[:, 1, 0] - o[:, 0, 0]) * (o[:, 2, 1] - o[:, 0, 1])
            - (o[:, 1, 1] - o[:, 0, 1]) * (o[:, 2, 0] - o[:, 0, 0]))
    ring = np.where((turn > 0)[:, None], srt, srt[:, [0, 2, 1]])  # counter-clockwise from the first
    poly = np.take_along_axis(p2, ring[:, :, None], axis=1)
    edges = np.roll(poly, -1, axis=1) - poly
    outward = np.stack([edges[:, :, 1], -edges[:, :, 0]], axis=2)
    outward /= np.maximum(np.linalg.norm(outward, axis=2, keepdims=True), 1e-300)
    d = np.einsum("fij,fij->fi", outward, poly - c2[:, None, :])
    e = np.argmin(d, axis=1)
    rows = np.arange(len(idx))
    ring_idx = np.take_along_axis(idx, ring, axis=1)
    edge = np.column_stack([ring_idx[rows, e], ring_idx[rows, (e + 1) % 3]])
    corners = np.take_along_axis(pts, ring[:, :, None], axis=1)
    return _TriangleFaces(ok=turn != 0, normal=nrm, height=height, margin=d.min(axis=1), corners=corners, edge=edge)


def _footprint(pts: np.ndarray, com: np.ndarray, normal: np.ndarray):
    """The convex outline of ``pts`` seen along ``normal`` (indices into pts, counter-
    clockwise) and the distance of the projected centre of mass to each of its edge lines
    (positive inside)."""
    a = _cross(normal, (1.0, 0.0, 0.0) if abs(normal[0]) < 0.9 else (0.0, 1.0, 0.0))
    a /= np.linalg.norm(a)
    b = _cross(normal, a)
    p2 = np.column_stack([pts @ a, pts @ b])
    c2 = np.array([com @ a, com @ b])
    ring = _convex_ring(p2)
    poly = p2[ring]
    edges = np.roll(poly, -1, axis=0) - poly
    outward = np.column_stack([edges[:, 1], -edges[:, 0]])
    outward /= np.maximum(np.linalg.norm(outward, axis=1, keepdims=True), 1e-300)
    return ring, np.einsum("ij,ij->i", outward, poly - c2)


def _cross(u, w) -> np.ndarray:
    """u x w of two 3-vectors, the product np.cross computes, without its per-call overhead
    (a third of the face loop's time)."""
    return np.array([u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]])


def _convex_ring(p2: np.ndarray) -> np.ndarray:
    """Indices of the 2-D convex hull of p2, counter-clockwise (monotone chain)."""
    order = np.lexsort((p2[:, 1], p2[:, 0]))
    if len(order) < 3:
        return order

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower: List[int] = []
    upper: List[int] = []
    for i in order:
        while len(lower) >= 2 and cross(p2[lower[-2]], p2[lower[-1]], p2[i]) <= 0:
            lower.pop()
        lower.append(i)
    for i in order[::-1]:
        while len(upper) >= 2 and cross(p2[upper[-2]], p2[upper[-1]], p2[i]) <= 0:
            upper.pop()
        upper.append(i)
    return np.array(lower[:-1] + upper[:-1])



def pose_with_up(mesh: MeshLike, up=(0.0, 0.0, 1.0), contact_band: float = 1e-3) -> RestingPose:
    """The object put down with ``up`` (object frame) pointing up, stable or not (an object
    held up by a fixture, as the paper's moon and star were wired upright onto cardboard).
    tipping_angle < 0 says it would topple on its own: its centre of mass projects outside the
    points within ``contact_band`` (m) of the table. probability is NaN (not a drop outcome)."""
    obj = prepare(mesh)
    v = np.asarray(obj.mesh.vertices, dtype=float)
    com = np.asarray(obj.centroid, dtype=float)
    n = np.asarray(up, dtype=float).reshape(3)
    if not (np.all(np.isfinite(n)) and np.linalg.norm(n) > 1e-9):
        raise ValueError(f"pose_with_up: up must be a finite non-zero direction, got {up!r}")
    n = n / np.linalg.norm(n)
    h = v @ n
    offset = float(h.min())
    touching = v[h <= offset + contact_band]
    ring, d = _footprint(touching, com, n)
    height = float(com @ n - offset)
    if len(ring) >= 3:
        margin = float(d.min())
    else:  # a point or an edge: the centre of mass is beside it
        margin = -float(np.min(np.linalg.norm(np.cross(touching - com, n), axis=1)))
    return RestingPose(normal=n, offset=offset, probability=float("nan"),
                       tipping_angle=float(np.arctan2(margin, height)), com_height=height,
                       support_points=touching[ring], centre_of_mass=com)


__all__ = ["RestingPose", "resting_poses", "pose_with_up", "rotation_to_z"]
