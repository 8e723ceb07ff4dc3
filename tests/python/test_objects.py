"""The generated test objects (matgrasp.objects) and the committed data/objects/*.obj.

Topology is checked here with its own numpy code, not with the generator's checker, so the two
can disagree. Sizes are the designed ones (matgrasp.objects.SIZES) and a few stated in words
(clown 14 cm tall, star tips on a 10 cm circle and 2.5 cm thick, box 10 x 6 x 4 cm).
"""

import os
from pathlib import Path

import numpy as np
import pytest

from generator import objects
from generator import isosurface as _isosurface

DATA = Path(__file__).resolve().parents[2] / "data" / "objects"
NAMES = list(objects.OBJECTS)


@pytest.fixture(scope="module")
def committed():
    out = {}
    for name in NAMES:
        path = DATA / f"{name}.obj"
        assert path.is_file(), f"{path} missing: run data/generate_objects.py"
        out[name] = objects.read_obj(str(path))
    return out


@pytest.fixture(scope="module")
def regenerated(tmp_path_factory):
    out_dir = tmp_path_factory.mktemp("objects")
    paths = objects.generate_all(str(out_dir))
    leftovers = [p for p in os.listdir(out_dir) if not p.endswith(".obj") or p.startswith(".tmp")]
    assert leftovers == [], f"temporary files left behind: {leftovers}"
    return {name: objects.read_obj(p) for name, p in paths.items()}


def edge_uses(F):
    """Undirected edge -> (uses, forward uses) over directed half-edges."""
    he = np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]])
    n = int(F.max()) + 1
    key = np.minimum(he[:, 0], he[:, 1]) * n + np.maximum(he[:, 0], he[:, 1])
    uk, inv, cnt = np.unique(key, return_inverse=True, return_counts=True)
    fwd = np.bincount(inv.ravel(), weights=(he[:, 0] < he[:, 1]), minlength=len(uk))
    return uk, cnt, fwd


def n_components(F):
    """Edge-connected components of the faces (union-find over face adjacency)."""
    parent = np.arange(int(F.max()) + 1)

    def find(x):
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    for a, b in np.concatenate([F[:, [0, 1]], F[:, [1, 2]]]).tolist():
        ra, rb = find(a), find(b)
        if ra != rb:
            parent[ra] = rb
    return len({find(v) for v in np.unique(F).tolist()})


def signed_volume(V, F):
    a, b, c = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    return float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0)


def centroid(V, F):
    """Centre of mass of the enclosed solid (signed tetrahedra from the origin)."""
    a, b, c = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    w = np.einsum("ij,ij->i", a, np.cross(b, c))
    return ((a + b + c) * w[:, None]).sum(0) / (4.0 * w.sum())


@pytest.mark.parametrize("name", NAMES)
def test_closed_oriented_manifold(committed, name):
    V, F = committed[name]
    assert V.dtype == np.float64 and F.dtype == np.int64
    assert np.isfinite(V).all()
    assert F.min() == 0 and F.max() == len(V) - 1 and len(np.unique(F)) == len(V)  # no stray vertices
    _, cnt, fwd = edge_uses(F)
    assert (cnt == 2).all(), f"{(cnt != 2).sum()} edges not used by exactly two faces"
    assert (fwd == 1).all(), f"{(fwd != 1).sum()} edges whose faces run the same way"
    assert len(np.unique(np.sort(F, axis=1), axis=0)) == len(F), "duplicate faces"
    # No two vertices at one place, no sliver a loader would drop as degenerate.
    assert len(np.unique(np.round(V * 1e6).astype(np.int64), axis=0)) == len(V)
    e = np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]])
    assert np.linalg.norm(V[e[:, 0]] - V[e[:, 1]], axis=1).min() > 2e-4  # edges >= 0.2 mm
    area2 = np.linalg.norm(np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]]), axis=1)
    assert area2.min() > 1e-8  # every triangle > 0.005 mm^2


@pytest.mark.parametrize("name", NAMES)
def test_every_vertex_is_a_disc(committed, name):
    # Around each vertex v the faces (v, a, b) link a -> b; on a manifold they form one cycle
    # (two cycles would be two cones touching at a point).
    _, F = committed[name]
    links = {}
    for f in F.tolist():
        for k in range(3):
            links.setdefault(f[k], {})[f[(k + 1) % 3]] = f[(k + 2) % 3]
    pinched = 0
    for ring in links.values():
        start = next(iter(ring))
        x, steps = ring[start], 1
        while x != start and x in ring and steps <= len(ring):
            x, steps = ring[x], steps + 1
        pinched += x != start or steps != len(ring)
    assert pinched == 0


@pytest.mark.parametrize("name", NAMES)
def test_one_surface_with_expected_genus(committed, name):
    V, F = committed[name]
    assert n_components(F) == 1
    uk, _, _ = edge_uses(F)
    euler = len(V) - len(uk) + len(F)
    assert euler == 2 - 2 * objects.GENUS[name]
    assert objects.GENUS[name] == (1 if name == "mug" else 0)


@pytest.mark.parametrize("name", NAMES)
def test_outward_with_plausible_volume(committed, name):
    V, F = committed[name]
    vol = signed_volume(V, F)
    box = np.prod(V.max(0) - V.min(0))
    assert vol > 0, "faces point inwards"
    assert 0.05 * box < vol < box
    # Outward normals: the area-weighted mean normal of the faces seen from above is up.
    n = np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]])
    top = V[F].mean(1)[:, 2] > V[:, 2].max() - 0.002
    assert n[top, 2].sum() > 0


@pytest.mark.parametrize("name", NAMES)
def test_no_self_intersections(committed, name):
    V, F = committed[name]
    assert _isosurface.self_intersections(V, F) == 0


def test_self_intersection_check_sees_a_crossing():
    # Two closed tetrahedra, one poking through a face of the other: one mesh, crossing.
    V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1],
                  [0.2, 0.2, -0.5], [0.5, 0.2, -0.5], [0.2, 0.5, -0.5], [0.25, 0.25, 0.5]], float)
    T = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    F = np.concatenate([T, T + 4])
    assert _isosurface.self_intersections(V, F) > 0
    assert _isosurface.self_intersections(V, T) == 0


@pytest.mark.parametrize("name", NAMES)
def test_size_as_designed(committed, name):
    V, _ = committed[name]
    ext = V.max(0) - V.min(0)
    np.testing.assert_allclose(ext, objects.SIZES[name], atol=0.002)
    assert abs(V[:, 2].min()) < 5e-4, "objects rest on z = 0"
    centre = 0.5 * (V.max(0) + V.min(0))
    if name != "mug":  # the mug's cup, not its handle, is on the z axis
        assert np.abs(centre[:2]).max() < 0.003


def test_sizes_stated_in_words(committed):
    ext = {n: v.max(0) - v.min(0) for n, (v, _) in committed.items()}
    assert abs(ext["clown"][2] - 0.140) < 0.005
    V, F = committed["star"]
    c = centroid(V, F)  # the star's centre (its bounding box is lopsided: one tip up, two down)
    assert abs(np.hypot(V[:, 0] - c[0], V[:, 1] - c[1]).max() - 0.050) < 0.001  # tips on a 10 cm circle
    assert abs(ext["star"][2] - 0.025) < 0.0005
    assert abs(ext["moon"].max() - 0.100) < 0.005
    np.testing.assert_allclose(ext["box"], [0.100, 0.060, 0.040], atol=5e-4)
    assert abs(ext["bottle"][2] - 0.200) < 0.001
    for name in ("dog", "gnome", "clown", "star", "moon", "mug", "bottle"):
        assert 0.08 < ext[name].max() < 0.21, "hand-sized"


def test_box_volume_matches_rounded_box_formula(committed):
    # A box with edges rounded by r is the inner box dilated by a ball of radius r.
    a, b, c, r = 0.100 - 0.006, 0.060 - 0.006, 0.040 - 0.006, 0.003
    exact = a * b * c + 2 * r * (a * b + b * c + a * c) + np.pi * r * r * (a + b + c) + 4 / 3 * np.pi * r**3
    V, F = committed["box"]
    # An inscribed mesh loses a little at the rounded edges: at most ~1e-3 relative here.
    assert exact * 0.997 < signed_volume(V, F) <= exact * 1.0001


def test_mug_handle_is_a_through_hole(committed):
    # A ray along y through the middle of the handle ring meets no surface; one beside the
    # ring's middle, through the handle's tube, does.
    V, F = committed["mug"]

    def crossings(origin, d):
        o = np.asarray(origin, float)
        v0, v1, v2 = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
        e1, e2 = v1 - v0, v2 - v0
        p = np.cross(d, e2)
        det = (e1 * p).sum(1)
        ok = np.abs(det) > 1e-18
        inv = np.where(ok, 1 / np.where(ok, det, 1), 0)
        s = o - v0
        u = (s * p).sum(1) * inv
        q = np.cross(s, e1)
        v = (q * d).sum(1) * inv
        t = (e2 * q).sum(1) * inv
        return int((ok & (u >= 0) & (v >= 0) & (u + v <= 1) & (t > 0)).sum())

    y = np.array([0.0, 1.0, 0.0])
    assert crossings([0.058, -0.1, 0.050], y) == 0   # the hole, between cup and ring
    assert crossings([0.0745, -0.1, 0.050], y) == 2  # through the ring's tube
    assert crossings([0.0, -0.1, 0.050], y) == 4     # through both walls of the cup


def test_committed_files_match_the_generator(committed, regenerated):
    assert set(regenerated) == set(committed)
    for name in NAMES:
        V0, F0 = committed[name]
        V1, F1 = regenerated[name]
        assert V1.shape == V0.shape and F1.shape == F0.shape, f"{name}: counts differ, regenerate data/objects"
        np.testing.assert_array_equal(F1, F0, err_msg=name)
        np.testing.assert_allclose(V1, V0, atol=1e-6, rtol=0, err_msg=name)


def test_generator_returns_documented_arrays():
    V, F = objects.box()
    assert V.dtype == np.float64 and V.ndim == 2 and V.shape[1] == 3
    assert F.dtype == np.int64 and F.ndim == 2 and F.shape[1] == 3
    assert len(F) < 30000
    assert set(objects.OBJECTS) == {"moon", "star", "clown", "gnome", "dog", "mug", "bottle", "box"}


@pytest.mark.parametrize("name", NAMES)
def test_project_loader_accepts_the_files_unchanged(name):
    import matgrasp

    m = matgrasp.load_mesh(str(DATA / f"{name}.obj"))
    r = m.report
    assert r.closed and r.oriented and r.outward and r.manifold
    assert r.components == 1
    assert r.merged_vertices == 0 and r.removed_degenerate_faces == 0 and r.flipped_faces == 0
