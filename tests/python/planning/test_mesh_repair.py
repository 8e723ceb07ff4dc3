"""Meshes as scanners make them: open, non-manifold, self-intersecting, badly oriented. Each is
made a solid on load (hole filling or alpha wrapping), the report says what was wrong, what was
done and how far the surface moved, and the repaired object plans force-closure grasps with
the ARMAR-IIIb hand. What cannot become a solid is refused with a message naming why."""

import numpy as np
import pytest

import matgrasp
import shapes

# A hand-sized solid: a sphere of 4 cm radius and a 9 x 6 x 5 cm box (the hand spans both).
R = 0.04


def _sphere():
    return shapes.sphere(R, n=48)


def _box():
    return shapes.box(0.045, 0.03, 0.025)


def _plans_force_closure(mesh, at_least=1):
    gs = matgrasp.plan_grasps(mesh, hand="armar3_right", seed=0, samples=8000, max_seeds=24)
    assert int(gs.force_closure.sum()) >= at_least, dict(zip(*np.unique(gs.status, return_counts=True)))
    return gs


def _punch(V, F, centres, radius):
    """F without the faces whose centroid lies within radius of any of the unit directions."""
    c = V[F].mean(axis=1)
    d = c / np.linalg.norm(c, axis=1, keepdims=True)
    keep = np.ones(len(F), bool)
    for u in centres:
        u = np.asarray(u, float) / np.linalg.norm(u)
        keep &= np.linalg.norm(d - u, axis=1) * np.linalg.norm(c, axis=1) > radius
    return F[keep]


def test_punched_holes_are_filled_and_the_patch_stays_near_the_sphere():
    V, F = _sphere()
    holes = [(1, 0, 0), (0, 0, 1), (-1, 1, 0)]
    Fh = _punch(V, F, holes, 0.01)
    raw = matgrasp.validate_mesh((V, Fh))
    assert raw.boundary_edges > 0 and not raw.closed
    m = matgrasp.load_mesh((V, Fh))
    r = m.report
    assert r.closed and r.outward and r.repair_method == "hole_filling" and r.filled_holes == 3
    assert r.repair_reason == f"{raw.boundary_edges} boundary edges"
    # a patch over a hole of 1 cm radius (to the removed faces' centroids; the rim lies up to
    # one facet, 2.6 mm on this sphere, farther) reaches about that far from the scan at its
    # centre, and no farther
    assert 0.01 - 0.0026 <= r.repair_distance <= 0.01 + 0.0026
    # volume: the sphere's less at most the three caps
    cap = np.pi * (R - np.sqrt(R**2 - 0.01**2)) ** 2 * (3 * R - (R - np.sqrt(R**2 - 0.01**2))) / 3
    full = matgrasp.validate_mesh((V, F)).volume
    assert full - 3 * cap - 1e-9 < r.volume <= full + 1e-9
    gs = _plans_force_closure(m)
    # the grasp set says which surface it belongs to
    assert gs.info["object"]["repair"] == {"reason": r.repair_reason, "method": "hole_filling",
                                           "distance": r.repair_distance, "filled_holes": 3,
                                           "wrap_alpha": 0.0, "wrap_offset": 0.0}


def test_flipped_patch_is_turned_back():
    # a 12 cm capsule of 4 cm diameter (a sphere has a single medial point: no candidates)
    V, F = shapes.capsule(rho=0.02, half=0.04, nu=96, nv=80)
    F = F.copy()
    patch = V[F].mean(axis=1)[:, 2] > 0.03
    F[patch] = F[patch][:, ::-1]
    assert not matgrasp.validate_mesh((V, F)).oriented
    m = matgrasp.load_mesh((V, F))
    assert m.report.flipped_faces == int(patch.sum()) and m.report.repair_method == ""
    assert m.report.volume == pytest.approx(matgrasp.validate_mesh(shapes.capsule(0.02, 0.04, 96, 80)).volume,
                                            rel=1e-12)
    _plans_force_closure(m)


def test_duplicated_sheet_is_alpha_wrapped_within_its_offset():
    V, F = _box()
    # a scan merged twice over one face: that face's triangles are there twice, so its
    # edges are used by three or four faces
    top = np.where(V[F].mean(axis=1)[:, 2] > 0.024)[0]
    Fd = np.vstack([F, F[top]])
    raw = matgrasp.validate_mesh((V, Fd))
    assert raw.non_manifold_edges > 0
    m = matgrasp.load_mesh((V, Fd))
    r = m.report
    assert r.closed and r.components == 1 and r.repair_method == "alpha_wrap"
    assert "non-manifold edge" in r.repair_reason
    # the wrap lies outside the input by its offset and follows the box within alpha
    assert r.wrap_offset * 0.9 <= r.repair_distance <= r.wrap_alpha + r.wrap_offset
    box_volume = 0.09 * 0.06 * 0.05
    assert box_volume < r.volume < box_volume + r.area * (r.wrap_offset + r.wrap_alpha)
    _plans_force_closure(m)


def test_overlapping_components_become_one_solid():
    V1, F1 = _box()
    V2, F2 = shapes.box(0.025, 0.045, 0.025)
    V2 = V2 + [0, 0, 0.015]
    V = np.vstack([V1, V2])
    F = np.vstack([F1, F2 + len(V1)])
    raw = matgrasp.validate_mesh((V, F))
    assert raw.closed and raw.components == 2  # closed, yet two solids inside each other
    m = matgrasp.load_mesh((V, F))
    assert m.report.components == 1 and m.report.repair_method == "alpha_wrap"
    assert "crossing" in m.report.repair_reason
    _plans_force_closure(m)


def test_non_manifold_fin_is_wrapped_away():
    V, F = _box()
    # a stray triangle hanging off one edge of the box (scanner noise): that edge has 3 faces
    e = F[0, :2]
    V2 = np.vstack([V, V[e].mean(axis=0) + [0.0, 0.0, 0.004] + 0.002 * np.ones(3)])
    F2 = np.vstack([F, [[e[0], e[1], len(V)]]])
    raw = matgrasp.validate_mesh((V2, F2))
    assert raw.non_manifold_edges == 1
    m = matgrasp.load_mesh((V2, F2))
    assert m.report.closed and m.report.repair_method == "alpha_wrap"
    assert m.report.repair_reason == "2 boundary edges, 1 non-manifold edge"
    _plans_force_closure(m)


def test_alpha_wrap_of_a_clean_solid_loses_no_force_closure_grasp_family():
    V, F = _box()
    clean = matgrasp.load_mesh((V, F))
    wrapped = matgrasp.load_mesh((V, F), repair="alpha_wrap")
    assert clean.report.repair_method == "" and wrapped.report.repair_method == "alpha_wrap"
    assert wrapped.report.repair_distance <= wrapped.report.wrap_alpha + wrapped.report.wrap_offset
    a, b = _plans_force_closure(clean), _plans_force_closure(wrapped)
    # the wrap is the box within 1 mm: the planner finds grasps of both at the same rate
    # (binomial spread of ~100 tried candidates: 3 sigma is about 15 points)
    assert abs(a.force_closure.mean() - b.force_closure.mean()) < 0.15


@pytest.mark.parametrize("V,F,why", [
    (np.array([[0, 0, 0], [0.1, 0, 0], [0, 0.1, 0]], float), np.array([[0, 1, 2]]), "3 boundary edges"),
    (np.array([[0, 0, 0], [0.1, 0, 0], [0.1, 0.1, 0], [0, 0.1, 0]], float), np.array([[0, 1, 2], [0, 2, 3]]),
     "4 boundary edges"),
])
def test_what_cannot_be_a_solid_is_refused_with_its_reason(V, F, why):
    with pytest.raises(matgrasp.MeshError) as e:
        matgrasp.load_mesh((V, F))
    msg = str(e.value)
    assert msg.startswith(f"mesh arrays: cannot be made a solid ({why}): it is a flat sheet or a single surface, "
                          "enclosing nothing"), msg
    assert msg.endswith("the medial axis needs a closed solid"), msg


def test_repair_off_keeps_the_old_refusal_and_allow_open_keeps_the_mesh_as_it_is():
    V, F = _box()
    with pytest.raises(matgrasp.MeshError, match=r"not closed: 3 boundary edge\(s\) and 0 non-manifold edge\(s\); "
                                                 r"a solid is needed for the medial axis \(repair='auto'"):
        matgrasp.load_mesh((V, F[1:]), repair="off")
    kept = matgrasp.load_mesh((V, F[1:]), allow_open=True)
    assert not kept.report.closed and kept.report.boundary_edges == 3 and kept.report.repair_method == ""
    with pytest.raises(matgrasp.MeshError, match=r"repair must be one of \['alpha_wrap', 'auto', 'fill_holes', 'off'\]"):
        matgrasp.load_mesh((V, F), repair="glue")


def test_fill_holes_only_refuses_what_filling_cannot_close():
    V, F = _box()
    Fd = np.vstack([F, F[:2]])
    with pytest.raises(matgrasp.MeshError, match=r"hole filling cannot make a solid of it \(.*non-manifold edge"):
        matgrasp.load_mesh((V, Fd), repair="fill_holes")
