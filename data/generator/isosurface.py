"""Implicit solids to closed triangle meshes, in numpy alone.

Used by :mod:`matgrasp.objects`. A solid is a function ``f(p) -> (N,)`` over points ``(N, 3)``
in metres, negative inside, roughly a signed distance (gradient norm near 1 at the surface).

The pipeline is chosen so that the result is a closed, oriented, manifold surface *by
construction*, not by repair:

1. marching tetrahedra on a cube grid cut into the six Kuhn tetrahedra (a conforming
   triangulation of space, so neighbouring cells agree on every face); one surface vertex per
   crossed grid edge, shared by all tetrahedra around that edge. The zero set of the piecewise
   linear interpolant is a 2-manifold when no grid value is exactly zero (zero counts as
   outside), and each tetrahedron holds one planar-ish piece, so pieces cannot cross;
2. surface vertices are refined along their grid edge by regula falsi, so they lie on the true
   surface and not on the linear interpolant (still inside their edge, so the argument above
   still holds);
3. curvature-adaptive remeshing (after Botsch & Kobbelt 2004, without splits): target edge
   lengths from a chordal tolerance and the curvature of f; short-edge collapses under the
   link condition (which keeps the surface a manifold of unchanged topology), applied in
   batches of edges two or more edges apart so they cannot interfere; Delaunay edge flips;
   tangential relaxation with projection back onto f = 0. No step may tilt a face further
   from the true surface normal (the gradient of f) than the worst face it replaces, nor past
   ~84 degrees, so the mesh stays locally a graph over the surface and nothing folds over.
   Marching tetrahedra yields ~9 triangles per grid cell area, many of them slivers; this
   leaves ~2.3 per squared target edge length, with minimum angles above ~18 degrees.

``self_intersections`` then checks the result (edge-face crossings over a spatial hash).
"""

from __future__ import annotations

import itertools
from typing import Callable, Tuple

import numpy as np

Implicit = Callable[[np.ndarray], np.ndarray]

# ---------------------------------------------------------------------------------------------
# Signed-distance building blocks. All take points (N, 3) and return (N,).


def _len(x):
    return np.sqrt(np.einsum("ij,ij->i", x, x))


def sd_sphere(p, c, r):
    return _len(p - np.asarray(c, float)) - r


def sd_ellipsoid(p, c, radii, R=None):
    """Ellipsoid with semi-axes ``radii`` along the columns of rotation ``R`` (bound, not exact)."""
    q = p - np.asarray(c, float)
    if R is not None:
        q = q @ np.asarray(R, float)
    radii = np.asarray(radii, float)
    k0 = _len(q / radii)
    k1 = _len(q / radii**2)
    return k0 * (k0 - 1.0) / np.maximum(k1, 1e-12)


def sd_round_cone(p, a, b, ra, rb):
    """Solid swept by a disc whose radius goes linearly from ``ra`` at a to ``rb`` at b, with
    spherical caps of those radii (a capsule when ra == rb)."""
    a = np.asarray(a, float)
    ba = np.asarray(b, float) - a
    pa = p - a
    h = np.clip(pa @ ba / (ba @ ba), 0.0, 1.0)
    return _len(pa - h[:, None] * ba) - (ra + (rb - ra) * h)


def sd_capsule(p, a, b, r):
    return sd_round_cone(p, a, b, r, r)


def sd_round_box(p, c, half, r, R=None):
    """Box of half-extents ``half`` (outer size, edges rounded with radius r); exact."""
    q = p - np.asarray(c, float)
    if R is not None:
        q = q @ np.asarray(R, float)
    d = np.abs(q) - (np.asarray(half, float) - r)
    return _len(np.maximum(d, 0.0)) + np.minimum(d.max(axis=1), 0.0) - r


def sd_torus(p, c, major, minor, R=None):
    """Torus around the local z axis (the third column of R); exact."""
    q = p - np.asarray(c, float)
    if R is not None:
        q = q @ np.asarray(R, float)
    ring = np.hypot(q[:, 0], q[:, 1]) - major
    return np.hypot(ring, q[:, 2]) - minor


def sd_polygon2d(q, poly):
    """Exact signed distance from points q (N, 2) to a simple closed polygon (M, 2)."""
    poly = np.asarray(poly, float)
    d2 = np.full(len(q), np.inf)
    inside = np.zeros(len(q), bool)
    x, y = q[:, 0], q[:, 1]
    for i in range(len(poly)):
        a, b = poly[i - 1], poly[i]
        e = b - a
        wx, wy = x - a[0], y - a[1]
        t = np.clip((wx * e[0] + wy * e[1]) / (e @ e), 0.0, 1.0)
        d2 = np.minimum(d2, (wx - t * e[0]) ** 2 + (wy - t * e[1]) ** 2)
        # Crossing number on a ray towards +x.
        up = (a[1] <= y) != (b[1] <= y)
        with np.errstate(divide="ignore", invalid="ignore"):
            xc = a[0] + (y - a[1]) * e[0] / e[1]
        inside ^= up & (x < xc)
    return np.where(inside, -1.0, 1.0) * np.sqrt(d2)


class Raster2D:
    """A 2D signed distance sampled on a fine raster, read back by bilinear interpolation: the
    exact polygon distance costs O(edges) per point, this O(1). Outside the raster, the value at
    the nearest raster point plus the distance to it (the raster's border must lie outside)."""

    def __init__(self, sdf2d, lo, hi, step):
        self.lo = np.asarray(lo, float)
        self.step = float(step)
        self.n = np.ceil((np.asarray(hi, float) - self.lo) / step).astype(int) + 1
        u = self.lo[0] + step * np.arange(self.n[0])
        v = self.lo[1] + step * np.arange(self.n[1])
        U, W = np.meshgrid(u, v, indexing="ij")
        self.values = sdf2d(np.stack([U.ravel(), W.ravel()], 1)).reshape(self.n)
        self.hi = self.lo + step * (self.n - 1)
        border = np.concatenate([self.values[[0, -1]].ravel(), self.values[:, [0, -1]].ravel()])
        if (border <= 0).any():
            raise ValueError("Raster2D: the shape reaches the raster border")

    def __call__(self, q):
        c = np.clip(q, self.lo, self.hi)
        out = np.linalg.norm(q - c, axis=1)
        g = (c - self.lo) / self.step
        i = np.minimum(np.floor(g).astype(int), self.n - 2)
        t = g - i
        v = self.values
        i0, i1 = i[:, 0], i[:, 1]
        a = v[i0, i1] * (1 - t[:, 1]) + v[i0, i1 + 1] * t[:, 1]
        b = v[i0 + 1, i1] * (1 - t[:, 1]) + v[i0 + 1, i1 + 1] * t[:, 1]
        return a * (1 - t[:, 0]) + b * t[:, 0] + out


def smin(a, b, k):
    """Smooth union (polynomial, blend width k metres)."""
    if k <= 0:
        return np.minimum(a, b)
    h = np.clip(0.5 + 0.5 * (b - a) / k, 0.0, 1.0)
    return b + (a - b) * h - k * h * (1.0 - h)


def smax(a, b, k):
    """Smooth intersection."""
    return -smin(-a, -b, k)


def union(ds, k):
    out = ds[0]
    for d in ds[1:]:
        out = smin(out, d, k)
    return out


def rot(axis, angle):
    """Rotation matrix about a unit axis (Rodrigues)."""
    axis = np.asarray(axis, float) / np.linalg.norm(axis)
    K = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K


# ---------------------------------------------------------------------------------------------
# Marching tetrahedra.

# The six Kuhn tetrahedra of the unit cube: paths 0 -> e_i -> e_i + e_j -> (1,1,1). Their
# vertices form a chain, so every tet edge joins a grid vertex u to u + d with d in {0,1}^3.
_TETS = []
for _perm in itertools.permutations(range(3)):
    _v = [np.zeros(3, int)]
    for _ax in _perm:
        _w = _v[-1].copy()
        _w[_ax] = 1
        _v.append(_w)
    _TETS.append(np.array(_v))


def _case_table():
    """table[t][case] = list of triangles, each three local edges (i, j), i < j, oriented so the
    normal points from inside (bit set) to outside vertices."""
    table = []
    for T in _TETS:
        per = []
        for case in range(16):
            ins = [q for q in range(4) if case >> q & 1]
            out = [q for q in range(4) if not case >> q & 1]
            if len(ins) in (0, 4):
                per.append([])
                continue
            if len(ins) == 1 or len(out) == 1:
                s, others = (ins[0], out) if len(ins) == 1 else (out[0], ins)
                tris = [[(s, o) for o in others]]
            else:
                (a, b), (c, d) = ins, out
                tris = [[(a, c), (a, d), (b, d)], [(a, c), (b, d), (b, c)]]
            cin, cout = T[ins].mean(0), T[out].mean(0)
            oriented = []
            for tri in tris:
                # At edge midpoints the piece is planar and separates inside from outside; the
                # orientation cannot change as the points slide inside their edges (the three
                # edges never make the triangle degenerate), so this sign holds for all cuts.
                m = [(T[i] + T[j]) / 2.0 for i, j in tri]
                n = np.cross(m[1] - m[0], m[2] - m[0])
                if n @ (cout - cin) < 0:
                    tri = [tri[0], tri[2], tri[1]]
                oriented.append([tuple(sorted(e)) for e in tri])
            per.append(oriented)
        table.append(per)
    return table


_TABLE = _case_table()


def marching_tetrahedra(f: Implicit, lo, hi, h: float, refine: int = 3) -> Tuple[np.ndarray, np.ndarray]:
    """Polygonise ``f < 0`` inside the box [lo, hi] (which must hold the whole solid) on a grid of
    spacing h. Returns vertices (V, 3) on f = 0 and faces (F, 3), outward oriented."""
    lo = np.asarray(lo, float)
    hi = np.asarray(hi, float)
    # Pad, and offset the grid by an odd fraction so flat faces of boxes never sit on grid planes.
    lo = lo - 2.0 * h - 0.3137 * h
    n = np.ceil((hi + 2.0 * h - lo) / h).astype(int) + 1
    nx, ny, nz = n
    axes = [lo[i] + h * np.arange(n[i]) for i in range(3)]
    X, Y, Z = np.meshgrid(*axes, indexing="ij")
    P = np.stack([X.ravel(), Y.ravel(), Z.ravel()], axis=1)
    F = np.asarray(f(P), float)
    if not np.all(np.isfinite(F)):
        raise ValueError("implicit function returned non-finite values")
    inside = F < 0.0
    inside3 = inside.reshape(nx, ny, nz)
    if inside3[[0, -1]].any() or inside3[:, [0, -1]].any() or inside3[:, :, [0, -1]].any():
        raise ValueError("the solid reaches the grid boundary: bounds too small")

    # Cells with a sign change among their 8 corners.
    c = inside3
    any_in = np.zeros((nx - 1, ny - 1, nz - 1), bool)
    all_in = np.ones((nx - 1, ny - 1, nz - 1), bool)
    for dx, dy, dz in itertools.product((0, 1), repeat=3):
        s = c[dx:nx - 1 + dx, dy:ny - 1 + dy, dz:nz - 1 + dz]
        any_in |= s
        all_in &= s
    ci, cj, ck = np.nonzero(any_in & ~all_in)
    base = (ci * ny + cj) * nz + ck

    def lin(o):
        return (o[0] * ny + o[1]) * nz + o[2]

    keys = []
    for t, T in enumerate(_TETS):
        off = [lin(T[q]) for q in range(4)]
        case = np.zeros(len(base), int)
        for q in range(4):
            case |= inside[base + off[q]].astype(int) << q
        for cs in range(1, 15):
            sel = base[case == cs]
            if len(sel) == 0:
                continue
            for tri in _TABLE[t][cs]:
                k3 = []
                for i, j in tri:
                    d = T[j] - T[i]
                    code = d[0] * 4 + d[1] * 2 + d[2]
                    k3.append((sel + off[i]) * 8 + code)
                keys.append(np.stack(k3, axis=1))
    keys = np.concatenate(keys)
    ukeys, faces = np.unique(keys.ravel(), return_inverse=True)
    faces = faces.reshape(-1, 3).astype(np.int64)

    u = ukeys // 8
    code = ukeys % 8
    w = u + lin(np.stack([code // 4, code // 2 % 2, code % 2]))
    pu, pw = P[u], P[w]
    fu, fw = F[u], F[w]
    # Regula falsi on [0, 1] along each edge; f(u) and f(w) have opposite signs.
    ta, tb = np.zeros(len(u)), np.ones(len(u))
    fa, fb = fu.copy(), fw.copy()
    for it in range(refine + 1):
        t = ta + (tb - ta) * fa / (fa - fb)
        if it == refine:
            break
        ft = np.asarray(f(pu + t[:, None] * (pw - pu)), float)
        same = (ft < 0) == (fa < 0)
        ta, fa = np.where(same, t, ta), np.where(same, ft, fa)
        tb, fb = np.where(same, tb, t), np.where(same, fb, ft)
    # Keep vertices off the grid vertices, so no two surface vertices coincide.
    t = np.clip(t, 0.02, 0.98)
    V = pu + t[:, None] * (pw - pu)
    return V, faces


# ---------------------------------------------------------------------------------------------
# Mesh utilities (numpy).


def edges_of(faces):
    """Directed half-edges (3F, 2) in face order."""
    return np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])


def unique_edges(faces):
    """Undirected edges (E, 2), each once, lower index first, sorted."""
    e = edges_of(faces)
    n = int(faces.max()) + 1 if len(faces) else 1
    k = np.unique(np.minimum(e[:, 0], e[:, 1]) * n + np.maximum(e[:, 0], e[:, 1]))
    return np.stack([k // n, k % n], axis=1)


def face_normals(V, faces):
    return np.cross(V[faces[:, 1]] - V[faces[:, 0]], V[faces[:, 2]] - V[faces[:, 0]])


def gradient(f: Implicit, p, eps=1e-6, f0=None):
    """Forward differences (the functions are smooth where it matters; eps is 1 um)."""
    if f0 is None:
        f0 = f(p)
    g = np.empty_like(p)
    for i in range(3):
        q = p.copy()
        q[:, i] += eps
        g[:, i] = (f(q) - f0) / eps
    return g


def project(f: Implicit, p, max_step, iters=2):
    """Newton steps towards f = 0 along the gradient, each at most max_step long."""
    p = p.copy()
    for _ in range(iters):
        v = f(p)
        g = gradient(f, p, f0=v)
        gg = np.maximum((g * g).sum(1), 1e-12)
        step = -(v / gg)[:, None] * g
        ln = np.sqrt((step * step).sum(1))
        scale = np.minimum(1.0, max_step / np.maximum(ln, 1e-300))
        p += step * scale[:, None]
    return p


def volume(V, faces):
    """Signed volume, m^3, by the engine's own validation (matgrasp.validate_mesh)."""
    import matgrasp
    return float(matgrasp.validate_mesh((V, faces)).volume)


def topology_report(V, faces):
    """Counts that decide whether (V, faces) is a closed oriented manifold surface: the
    engine's own validation (matgrasp.validate_mesh: boundary, non-manifold and misoriented
    edges, components, volume) plus what it does not count (pinch vertices, duplicate faces,
    the Euler characteristic)."""
    import matgrasp
    r = matgrasp.validate_mesh((V, faces))
    nv = len(np.unique(faces))
    edges = len(unique_edges(faces))
    return dict(
        vertices=nv,
        edges=edges,
        faces=len(faces),
        boundary_edges=r.boundary_edges,
        nonmanifold_edges=r.non_manifold_edges,
        misoriented_edges=r.misoriented_edges,
        duplicate_faces=len(faces) - len(np.unique(np.sort(faces, axis=1), axis=0)),
        euler=nv - edges + len(faces),
        components=r.components,
        singular_vertices=singular_vertices(faces),
        volume=r.volume,
    )


def singular_vertices(faces):
    """Vertices whose incident faces form more than one edge-connected fan (pinch points)."""
    # Around vertex v, face (v, a, b) links a -> b. In a closed manifold these links form one
    # cycle per vertex; count cycles by following links.
    nxt = {}
    for f in faces.tolist():
        for k in range(3):
            v, a, b = f[k], f[(k + 1) % 3], f[(k + 2) % 3]
            nxt.setdefault(v, {})[a] = b
    bad = 0
    for v, links in nxt.items():
        start = next(iter(links))
        x, steps = start, 0
        while True:
            x = links.get(x)
            steps += 1
            if x is None or x == start or steps > len(links):
                break
        if x != start or steps != len(links):
            bad += 1
    return bad


def self_intersections(V, faces, eps=1e-9):
    """Number of (edge, face) pairs where a mesh edge crosses a face it does not touch. A closed
    mesh is free of self-intersections exactly when this is zero (two crossing triangles always
    have an edge of one piercing the other)."""
    E = unique_edges(faces)
    A, B = V[E[:, 0]], V[E[:, 1]]
    cell = float(np.median(np.linalg.norm(B - A, axis=1)))
    lo = V.min(0)

    def cells(pmin, pmax):
        """(index, cell key) for every grid cell each box [pmin, pmax] overlaps."""
        i0 = np.floor((pmin - lo) / cell).astype(np.int64)
        i1 = np.floor((pmax - lo) / cell).astype(np.int64)
        span = int((i1 - i0).max()) + 1
        out = []
        for o in itertools.product(range(span), repeat=3):
            c = i0 + np.array(o)
            ok = np.all(c <= i1, axis=1)
            out.append((np.nonzero(ok)[0], (c[ok, 0] * 100003 + c[ok, 1]) * 100003 + c[ok, 2]))
        idx = np.concatenate([x[0] for x in out])
        key = np.concatenate([x[1] for x in out])
        return idx, key

    T0, T1, T2 = V[faces[:, 0]], V[faces[:, 1]], V[faces[:, 2]]
    tmin, tmax = np.minimum(np.minimum(T0, T1), T2), np.maximum(np.maximum(T0, T1), T2)
    ti, tk = cells(tmin, tmax)
    ei, ek = cells(np.minimum(A, B), np.maximum(A, B))
    order = np.argsort(tk, kind="stable")
    ti, tk = ti[order], tk[order]
    start = np.searchsorted(tk, ek, "left")
    stop = np.searchsorted(tk, ek, "right")
    cnt = stop - start
    total = 0
    chunk = 400000
    # Expand (edge, face) candidate pairs in chunks to bound memory.
    cum = np.concatenate([[0], np.cumsum(cnt)])
    j = 0
    while j < len(ei):
        k = np.searchsorted(cum, cum[j] + chunk, "right") - 1
        k = max(k, j + 1)
        sl = slice(j, k)
        reps = cnt[sl]
        pe = np.repeat(ei[sl], reps)
        offs = np.arange(reps.sum()) - np.repeat(cum[j:k] - cum[j], reps)
        pt = ti[np.repeat(start[sl], reps) + offs]
        fv = faces[pt]
        ev = E[pe]
        touch = (fv == ev[:, :1]).any(1) | (fv == ev[:, 1:]).any(1)
        # Bounding boxes must overlap (cheap, drops most pairs sharing a cell).
        overlap = np.all((np.minimum(A[pe], B[pe]) <= tmax[pt]) & (np.maximum(A[pe], B[pe]) >= tmin[pt]), axis=1)
        keep = overlap & ~touch
        pe, pt = pe[keep], pt[keep]
        if len(pe):
            key = np.unique(pe.astype(np.int64) * len(faces) + pt)
            pe, pt = key // len(faces), key % len(faces)
            o, d = A[pe], B[pe] - A[pe]
            v0, v1, v2 = T0[pt], T1[pt], T2[pt]
            e1, e2 = v1 - v0, v2 - v0
            pv = np.cross(d, e2)
            det = np.einsum("ij,ij->i", e1, pv)
            ok = np.abs(det) > 1e-30
            inv = np.where(ok, 1.0 / np.where(ok, det, 1.0), 0.0)
            s = o - v0
            u = np.einsum("ij,ij->i", s, pv) * inv
            qv = np.cross(s, e1)
            v = np.einsum("ij,ij->i", d, qv) * inv
            t = np.einsum("ij,ij->i", e2, qv) * inv
            hit = ok & (u > eps) & (v > eps) & (u + v < 1 - eps) & (t > eps) & (t < 1 - eps)
            total += int(hit.sum())
        j = k
    return total


# ---------------------------------------------------------------------------------------------
# Remeshing, vectorised: each round acts on an independent set of edges at once.
#
# Every accepted change keeps each touched face within `max_tilt` of the surface normal of f
# (the gradient, at the face's vertices), which is what rules out folds and flaps; collapses
# also need the link condition, which keeps the surface a manifold of unchanged topology.


def _unit(x):
    return x / np.maximum(np.linalg.norm(x, axis=-1, keepdims=True), 1e-300)


def _surface_normals(f: Implicit, p):
    return _unit(gradient(f, p))


def _csr(rows, cols, n):
    order = np.argsort(rows, kind="stable")
    ptr = np.concatenate([[0], np.cumsum(np.bincount(rows, minlength=n))])
    return ptr, cols[order]


def _expand(ptr, idx, items):
    """For each i in items: (position in items, each member of row idx[i]) pairs."""
    cnt = ptr[items + 1] - ptr[items]
    owner = np.repeat(np.arange(len(items)), cnt)
    offs = np.arange(cnt.sum()) - np.repeat(np.cumsum(cnt) - cnt, cnt)
    return owner, idx[np.repeat(ptr[items], cnt) + offs]


def _tilt_cos(tri, Nv):
    """Cosine between the normals of triangles tri (k, 3, 3) and the mean surface normal at their
    vertices Nv (k, 3, 3); -1 for degenerate triangles."""
    n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    ref = _unit(Nv.sum(1))
    ln = np.linalg.norm(n, axis=1)
    return np.where(ln > 0, np.einsum("ij,ij->i", n, ref) / np.maximum(ln, 1e-300), -1.0)


# A face never turns further than this from the surface (cos > 0.1): the mesh stays a graph over
# the surface locally, so nothing folds over.
_FLOOR_COS = 0.1


def _collapse_round(f, V, N, S, faces, min_cos, passes=4):
    """One round of simultaneous short-edge collapses. In each pass the shortest candidate edge
    of every neighbourhood is checked against the current mesh; accepted edges are two or more
    edges apart from each other, so their collapses touch disjoint faces and read no vertex
    another one moves, and all go at once at the end. Returns V, N, faces (not renumbered) and
    how many collapsed."""
    nv = len(V)
    # Closed and oriented: every edge runs once each way, so its a < b half-edge names it.
    he = edges_of(faces)
    K = np.sort(he[he[:, 0] < he[:, 1], 0] * nv + he[he[:, 0] < he[:, 1], 1])
    E = np.stack([K // nv, K % nv], axis=1)
    L = np.linalg.norm(V[E[:, 0]] - V[E[:, 1]], axis=1)
    # Edge (a, b) is short below 0.8 of the smaller target size at its ends; the merged vertex
    # takes that size, and no edge it makes may exceed 4/3 of it.
    se = np.minimum(S[E[:, 0]], S[E[:, 1]])
    cand = np.nonzero(L < 0.8 * se)[0]
    if len(cand) == 0:
        return V, N, S, faces, 0
    min_area2 = (1e-3 * 0.64 * S.min() ** 2) ** 2
    nptr, nidx = _csr(np.concatenate([E[:, 0], E[:, 1]]), np.concatenate([E[:, 1], E[:, 0]]), nv)
    fptr, fidx = _csr(faces.ravel(), np.repeat(np.arange(len(faces)), 3), nv)

    def has_edge(u, w):
        k = np.minimum(u, w) * nv + np.maximum(u, w)
        i = np.minimum(np.searchsorted(K, k), len(K) - 1)
        return K[i] == k

    def check(e, where):
        """Can edge e collapse to its midpoint (where=0.5), to a (0) or to b (1)?"""
        a, b = E[e, 0], E[e, 1]
        ns = len(e)
        # Link condition: a and b share exactly the two vertices opposite their edge. (A
        # valence-3 vertex opposite the edge would make a third, so none is left with two.)
        own, x = _expand(nptr, nidx, a)
        ok = np.bincount(own, weights=has_edge(b[own], x), minlength=ns) == 2
        if where == 0.5:
            # One Newton step along the mean normal: close enough for the checks; relaxation
            # projects exactly later.
            Nm = _unit(N[a] + N[b])
            m = 0.5 * (V[a] + V[b])
            lim = 0.2 * se[e]
            m = m - np.clip(f(m), -lim, lim)[:, None] * Nm
        else:
            m = V[b] if where else V[a]
            Nm = N[b] if where else N[a]
        own_b, xb = _expand(nptr, nidx, b)
        own2 = np.concatenate([own, own_b])
        x2 = np.concatenate([x, xb])
        lmax = 4.0 / 3.0 * np.minimum(se[e][own2], S[x2])
        far = ((m[own2] - V[x2]) ** 2).sum(1) > lmax * lmax
        ok &= np.bincount(own2, weights=far, minlength=ns) == 0
        oa, fa = _expand(fptr, fidx, a)
        ob, fb = _expand(fptr, fidx, b)
        of = np.concatenate([oa, ob])
        fv = faces[np.concatenate([fa, fb])]
        hit = (fv == a[of][:, None]) | (fv == b[of][:, None])
        worst_old = np.full(ns, 1.0)
        np.minimum.at(worst_old, of, _tilt_cos(V[fv], N[fv]))
        area_old = np.full(ns, np.inf)
        np.minimum.at(area_old, of, (face_normals(V, fv) ** 2).sum(1))
        keep = hit.sum(1) == 1  # faces with both a and b disappear
        of, fv, hit = of[keep], fv[keep], hit[keep]
        tri = np.where(hit[:, :, None], m[of][:, None, :], V[fv])
        nrm = np.where(hit[:, :, None], Nm[of][:, None, :], N[fv])
        cos_new = _tilt_cos(tri, nrm)
        area2 = (np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]) ** 2).sum(1)
        # No face may tilt further from the surface than the worst one around it did (and
        # never past the floor), nor become a needle.
        need = np.maximum(np.minimum(min_cos, worst_old), _FLOOR_COS)
        good = (cos_new > need[of]) & (area2 > np.minimum(min_area2, area_old)[of])
        ok &= np.bincount(of, weights=~good, minlength=ns) == 0
        return ok, m, Nm

    # Shortest first; equal lengths (common on flat, grid-aligned faces) in a scrambled but
    # fixed order, else index order makes long chains with few local minima.
    tie = np.random.default_rng(len(cand)).random(len(cand))
    key = np.full(len(E), np.inf)
    key[cand[np.lexsort((tie, np.round(L[cand] / se[cand], 3)))]] = np.arange(len(cand))
    avail = cand
    taken = np.zeros(nv, bool)
    acc_e, acc_m, acc_n = [], [], []
    for _ in range(passes):
        if len(avail) == 0:
            break
        m1 = np.full(nv, np.inf)
        np.minimum.at(m1, E[avail, 0], key[avail])
        np.minimum.at(m1, E[avail, 1], key[avail])
        m2 = m1.copy()
        np.minimum.at(m2, E[:, 0], m1[E[:, 1]])
        np.minimum.at(m2, E[:, 1], m1[E[:, 0]])
        win = avail[(key[avail] == m2[E[avail, 0]]) & (key[avail] == m2[E[avail, 1]])]
        ok, m, Nm = check(win, 0.5)
        for where in (1,):
            if ok.all():
                break
            rest = np.nonzero(~ok)[0]
            ok2, m2_, n2_ = check(win[rest], where)
            ok[rest[ok2]] = True
            m[rest[ok2]] = m2_[ok2]
            Nm[rest[ok2]] = n2_[ok2]
        acc_e.append(win[ok])
        acc_m.append(m[ok])
        acc_n.append(Nm[ok])
        t = np.zeros(nv, bool)
        t[E[win[ok]].ravel()] = True
        taken |= t
        taken[E[t[E[:, 1]], 0]] = True
        taken[E[t[E[:, 0]], 1]] = True
        key[win] = np.inf
        avail = avail[np.isfinite(key[avail]) & ~taken[E[avail, 0]] & ~taken[E[avail, 1]]]
    e = np.concatenate(acc_e)
    a, b = E[e, 0], E[e, 1]
    V = V.copy()
    N = N.copy()
    V[a] = np.concatenate(acc_m)
    N[a] = np.concatenate(acc_n)
    S = S.copy()
    S[a] = np.minimum(S[a], S[b])
    remap = np.arange(nv)
    remap[b] = a
    faces = remap[faces]
    faces = faces[(faces[:, 0] != faces[:, 1]) & (faces[:, 1] != faces[:, 2]) & (faces[:, 2] != faces[:, 0])]
    return V, N, S, faces, len(a)


def _flip_round(V, N, faces, min_cos):
    """Delaunay edge flips (one per face per round), never tilting a face further from the
    surface normal and never creating an edge that exists."""
    nv, nf = len(V), len(faces)
    he = edges_of(faces)
    fid = np.arange(3 * nf) % nf
    opp = faces[fid, (np.arange(3 * nf) // nf + 2) % 3]
    key = np.minimum(he[:, 0], he[:, 1]) * nv + np.maximum(he[:, 0], he[:, 1])
    order = np.argsort(key, kind="stable")
    h1, h2 = order[0::2], order[1::2]  # closed manifold: each edge twice
    a, b = he[h1, 0], he[h1, 1]
    f1, f2 = fid[h1], fid[h2]
    c, d = opp[h1], opp[h2]
    # Not locally Delaunay: the angles opposite the edge sum to more than pi.
    def cot(p, q, r):
        u, w = q - p, r - p
        return np.einsum("ij,ij->i", u, w) / np.maximum(np.linalg.norm(np.cross(u, w), axis=1), 1e-300)

    gain = -(cot(V[c], V[a], V[b]) + cot(V[d], V[b], V[a]))
    K = np.sort(key[h1])
    kcd = np.minimum(c, d) * nv + np.maximum(c, d)
    i = np.minimum(np.searchsorted(K, kcd), len(K) - 1)
    ok = (gain > 1e-6) & (c != d) & (K[i] != kcd)
    t1 = np.stack([a, d, c], 1)
    t2 = np.stack([d, b, c], 1)
    c_old = np.minimum(_tilt_cos(V[faces[f1]], N[faces[f1]]), _tilt_cos(V[faces[f2]], N[faces[f2]]))
    c_new = np.minimum(_tilt_cos(V[t1], N[t1]), _tilt_cos(V[t2], N[t2]))
    ok &= c_new > np.maximum(np.minimum(min_cos, c_old), _FLOOR_COS)
    n1 = _unit(face_normals(V, t1))
    n2 = _unit(face_normals(V, t2))
    o1 = _unit(face_normals(V, faces[f1]))
    o2 = _unit(face_normals(V, faces[f2]))
    ok &= (n1 * n2).sum(1) >= np.minimum((o1 * o2).sum(1), 0.95) - 0.02
    cand = np.nonzero(ok)[0]
    if len(cand) == 0:
        return faces, 0
    # One flip per face: an edge goes when it is the best candidate of both its faces.
    pr = np.empty(len(cand))
    pr[np.argsort(gain[cand], kind="stable")] = np.arange(len(cand))
    best = np.full(nf, -1.0)
    np.maximum.at(best, f1[cand], pr)
    np.maximum.at(best, f2[cand], pr)
    win = cand[(best[f1[cand]] == pr) & (best[f2[cand]] == pr)]
    # Two flips must not create the same new edge.
    _, first = np.unique(kcd[win], return_index=True)
    win = win[first]
    faces = faces.copy()
    faces[f1[win]] = t1[win]
    faces[f2[win]] = t2[win]
    return faces, len(win)


def _relax(f: Implicit, V, N, faces, step_max, min_cos, rounds=2):
    """Tangential Laplacian smoothing and projection onto f = 0; vertices of faces that would
    tilt too far from the surface normal keep their place."""
    E = unique_edges(faces)
    nv = len(V)
    deg = np.bincount(E.ravel(), minlength=nv).astype(float)
    for _ in range(rounds):
        cen = np.zeros_like(V)
        np.add.at(cen, E[:, 0], V[E[:, 1]])
        np.add.at(cen, E[:, 1], V[E[:, 0]])
        cen /= np.maximum(deg, 1)[:, None]
        d = cen - V
        d -= (d * N).sum(1)[:, None] * N
        W = project(f, V + 0.5 * d, step_max)
        M = _surface_normals(f, W)
        moved = np.ones(nv, bool)
        c_old = _tilt_cos(V[faces], N[faces])
        need = np.maximum(np.minimum(min_cos, c_old), _FLOOR_COS)
        for _guard in range(30):
            good = _tilt_cos(W[faces], M[faces]) > need
            if good.all():
                break
            back = np.unique(faces[~good])
            back = back[moved[back]]
            if len(back) == 0:
                break
            W[back] = V[back]
            M[back] = N[back]
            moved[back] = False
        V, N = W, M
    return V, N


def sizing(V, N, faces, tol, min_edge, max_edge):
    """Target edge length per vertex from curvature: an edge of length l on a surface of
    curvature k strays l^2 k / 8 from it, so l = sqrt(8 tol / k), clamped. Curvature per vertex
    is the largest |n_a - n_b| / |p_a - p_b| over its edges and its neighbours' (the normals
    are the exact surface normals of f, so this is reliable even on short edges)."""
    E = unique_edges(faces)
    dl = np.linalg.norm(V[E[:, 0]] - V[E[:, 1]], axis=1)
    k = np.linalg.norm(N[E[:, 0]] - N[E[:, 1]], axis=1) / np.maximum(dl, 1e-9)
    kv = np.zeros(len(V))
    np.maximum.at(kv, E[:, 0], k)
    np.maximum.at(kv, E[:, 1], k)
    k2 = kv.copy()
    np.maximum.at(k2, E[:, 0], kv[E[:, 1]])
    np.maximum.at(k2, E[:, 1], kv[E[:, 0]])
    return np.clip(np.sqrt(8.0 * tol / np.maximum(k2, 1e-9)), min_edge, max_edge)


def remesh(f: Implicit, V, faces, tol: float, min_edge: float, max_edge: float,
           max_faces: int = 0, rounds: int = 2, max_tilt_deg: float = 60.0):
    """Curvature-adaptive remeshing: collapses, flips, relaxation, with target edge lengths
    from ``sizing`` (chordal tolerance ``tol``), scaled up if the estimate exceeds max_faces.
    Returns compacted (V, faces)."""
    min_cos = np.cos(np.radians(max_tilt_deg))
    N = _surface_normals(f, V)
    scale = 1.0
    for r in range(rounds):
        S = sizing(V, N, faces, tol, min_edge, max_edge)
        if max_faces:
            # An equilateral mesh with edge s has 4 / (sqrt(3) s^2) ~ 2.3 / s^2 faces per area.
            fa = 0.5 * np.linalg.norm(face_normals(V, faces), axis=1)
            est = (fa * 2.3 / S[faces].mean(1) ** 2).sum()
            scale = max(scale, np.sqrt(est / max_faces))
        S = S * scale
        for _sweep in range(3):
            total = 0
            for _it in range(12):
                V, N, S, faces, done = _collapse_round(f, V, N, S, faces, min_cos)
                total += done
                if done <= max(10, 0.005 * len(faces)):
                    break
            for _it in range(6):
                faces, done = _flip_round(V, N, faces, min_cos)
                if done <= max(5, 0.002 * len(faces)):
                    break
            if total <= max(10, 0.005 * len(faces)):
                break
        step = 0.25 * S.min()
        V, N = _relax(f, V, N, faces, step, min_cos)
        used = np.unique(faces)
        remap = np.full(len(V), -1, np.int64)
        remap[used] = np.arange(len(used))
        V, N, faces = V[used], N[used], remap[faces]
    return V, faces
