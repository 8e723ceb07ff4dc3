"""Grasp quality through Python: the known answers of docs/grasp-quality.md, the
invariances, and scipy.spatial.ConvexHull (qhull "Qt Qx") as an independent oracle."""

import numpy as np
import pytest
from scipy.spatial import ConvexHull, QhullError

import matgrasp
from matgrasp.planning.quality import contact_wrenches

KNOWN = 1e-6  # the facts' answers are given to 9 digits
EXACT = 1e-9  # two exact hull routines on the same input
METHODS = ["hull", "expanding"]

AXES6 = np.vstack([np.eye(6), -np.eye(6)])
CUBE_FACES = np.vstack([np.eye(3), -np.eye(3)])
TETRAHEDRON = np.array([[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]]) / np.sqrt(3)


def scipy_quality(w):
    """(epsilon, volume) by scipy's qhull: min over facets of -offset when all are negative;
    (0, 0) when qhull finds the input flat or too small."""
    try:
        hull = ConvexHull(w)
    except QhullError as e:
        if "QH6154" in str(e) or "QH6214" in str(e):  # flat, or fewer than 7 points
            return 0.0, 0.0
        raise
    offsets = hull.equations[:, -1]
    eps = -offsets.max() if (offsets < 0).all() else 0.0
    return eps, hull.volume


def regular_simplex(radius):
    e = np.eye(7) - 1.0 / 7.0
    basis, _ = np.linalg.qr(e[:, :6])
    v = e @ basis
    return v * radius / np.linalg.norm(v[0])


def random_grasp(rng, contacts, tilt=0.3):
    p = rng.normal(size=(contacts, 3))
    p /= np.linalg.norm(p, axis=1, keepdims=True)
    n = -p + tilt * rng.normal(size=(contacts, 3))
    return p, n / np.linalg.norm(n, axis=1, keepdims=True)


def quality(points, normals, **kw):
    kw.setdefault("center", np.zeros(3))
    kw.setdefault("torque_scale", 1.0)
    return matgrasp.grasp_quality(points, normals, **kw)


# ---- raw wrench hulls -------------------------------------------------------------------


@pytest.mark.parametrize("method", METHODS)
def test_cross_polytope(method):
    r = matgrasp.epsilon_from_wrenches(AXES6, method=method)
    assert r.epsilon == pytest.approx(1 / np.sqrt(6), abs=KNOWN)
    assert r.force_closure and r.num_wrenches == 12
    if method == "hull":
        assert r.volume == pytest.approx(2**6 / 720, rel=1e-12)  # L1 unit ball of R^6
    else:
        assert np.isnan(r.volume)


@pytest.mark.parametrize("method", METHODS)
def test_cube_corners(method):
    corners = np.array(np.meshgrid(*[[-1.0, 1.0]] * 6)).reshape(6, -1).T
    r = matgrasp.epsilon_from_wrenches(corners, method=method)
    assert r.epsilon == pytest.approx(1.0, abs=KNOWN)
    if method == "hull":
        assert r.volume == pytest.approx(64.0, rel=1e-12)


@pytest.mark.parametrize("method", METHODS)
def test_regular_simplex_and_shifts(method):
    R = 2.0
    s = regular_simplex(R)
    assert matgrasp.epsilon_from_wrenches(s, method=method).epsilon == pytest.approx(R / 6, abs=KNOWN)
    # Shifted by v, the facet with outward normal a_f = -vertex_f / R lies at R/6 + a_f . v:
    # epsilon is the smallest of these until the origin leaves the hull, then 0.
    rng = np.random.default_rng(4)
    seen_outside = 0
    for length in np.linspace(0.02, 0.8, 30):
        v = rng.normal(size=6)
        v *= length / np.linalg.norm(v)
        expected = max(R / 6 + (-s / R @ v).min(), 0.0)
        seen_outside += expected == 0
        r = matgrasp.epsilon_from_wrenches(s + v, method=method)
        assert r.epsilon == pytest.approx(expected, abs=KNOWN)
        assert r.force_closure == (expected > 0)
    assert 3 <= seen_outside <= 25


@pytest.mark.parametrize("method", METHODS)
def test_flat_and_too_few(method):
    rng = np.random.default_rng(2)
    w = rng.normal(size=(50, 6))
    w[:, 3] = 0.0
    r = matgrasp.epsilon_from_wrenches(w, method=method)
    assert r.epsilon == 0.0 and not r.force_closure
    assert matgrasp.epsilon_from_wrenches(np.eye(6), method=method).epsilon == 0.0
    # Full linear rank but on an affine hyperplane (x_0 = 1): no interior around the origin.
    w[:, 0] = 1.0
    w[:, 3] = rng.normal(size=50)
    assert matgrasp.epsilon_from_wrenches(w, method=method).epsilon == 0.0


# ---- physical grasps --------------------------------------------------------------------


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("mu", [0.1, 0.5, 1.0, 4.0])
@pytest.mark.parametrize("edges", [4, 8, 16])
def test_antipodal_sphere_contacts_are_rank_five(method, mu, edges):
    p = np.array([[0.0, 0.0, 1.0], [0.0, 0.0, -1.0]])
    r = quality(p, -p, mu=mu, cone_edges=edges, method=method)
    assert r.epsilon == 0.0 and not r.force_closure


@pytest.mark.parametrize("method", METHODS)
def test_frictionless_six_contacts_never_force_closure(method):
    rng = np.random.default_rng(8)
    for k in range(60):
        p, n = random_grasp(rng, 1 + k % 6)
        assert not quality(p, n, mu=0.0, method=method).force_closure
    assert not quality(CUBE_FACES, -CUBE_FACES, mu=0.0, method=method).force_closure


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("mu", [0.5, 1.0])
@pytest.mark.parametrize("h", [1.0, 0.04])
def test_cube_face_centres(method, mu, h):
    # Half-side h, torque scaled by 1/h (the defaults: centroid 0, largest arm h).
    r = matgrasp.grasp_quality(h * CUBE_FACES, -CUBE_FACES, mu=mu, method=method)
    assert r.epsilon == pytest.approx(mu * np.sqrt(2 / 3), abs=KNOWN)
    assert r.force_closure and r.num_wrenches == 48


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("mu, expected", [(0.3, 0.206996300), (0.5, 0.343027459), (1.0, 0.689185670)])
def test_regular_tetrahedron(method, mu, expected):
    r = quality(TETRAHEDRON, -TETRAHEDRON, mu=mu, method=method)
    assert r.epsilon == pytest.approx(expected, abs=KNOWN)


@pytest.mark.parametrize("edges", [5, 8, 12, 24])
def test_tetrahedron_bounds_for_any_edge_count(edges):
    mu = 0.5
    e = quality(TETRAHEDRON, -TETRAHEDRON, mu=mu, cone_edges=edges, method="expanding").epsilon
    assert mu * np.cos(np.pi / edges) / np.sqrt(2) - KNOWN <= e <= mu / np.sqrt(2) + KNOWN


def test_wrong_torque_centre_is_visible():
    right = quality(TETRAHEDRON, -TETRAHEDRON, mu=0.5).epsilon
    wrong = quality(TETRAHEDRON, -TETRAHEDRON, mu=0.5, center=[0.5, -0.4, 0.3]).epsilon
    assert wrong < right - 0.05


# ---- invariances ------------------------------------------------------------------------


def test_translation_permutation_and_scale():
    rng = np.random.default_rng(12)
    closures = 0
    for k in range(40):
        p, n = random_grasp(rng, 4 + k % 5)
        e0 = quality(p, n, mu=0.6).epsilon
        closures += e0 > 0
        shift = rng.uniform(-3, 3, size=3)
        assert quality(p + shift, n, mu=0.6, center=shift).epsilon == pytest.approx(e0, abs=EXACT)
        perm = rng.permutation(len(p))
        assert quality(p[perm], n[perm], mu=0.6).epsilon == pytest.approx(e0, abs=EXACT)
        s = 0.023
        assert quality(s * p, n, mu=0.6, torque_scale=1 / s).epsilon == pytest.approx(e0, abs=EXACT)
        # The defaults derive centre and lambda from the contacts, so they scale along.
        d0 = matgrasp.grasp_quality(p, n, mu=0.6).epsilon
        assert matgrasp.grasp_quality(s * p + shift, n, mu=0.6).epsilon == pytest.approx(d0, abs=EXACT)
    assert closures > 10


def test_monotone_in_mu_edges_and_contacts():
    rng = np.random.default_rng(13)
    for k in range(40):
        p, n = random_grasp(rng, 3 + k % 4)
        by_mu = [quality(p, n, mu=mu, method="expanding").epsilon for mu in (0.1, 0.3, 0.5, 0.8, 1.2, 2.0)]
        assert np.all(np.diff(by_mu) >= -EXACT)
        # t_j = 2 pi j / m at phase 0: the 4 edges are among the 8, the 8 among the 16.
        by_m = [quality(p, n, mu=0.7, cone_edges=m, method="expanding").epsilon for m in (4, 8, 16)]
        assert np.all(np.diff(by_m) >= -EXACT)
        q, m_ = random_grasp(rng, 2)
        more = quality(np.vstack([p, q]), np.vstack([n, m_]), mu=0.5).epsilon
        assert more >= quality(p, n, mu=0.5).epsilon - EXACT


# ---- scipy oracle -----------------------------------------------------------------------


def test_matches_scipy_on_random_grasps():
    rng = np.random.default_rng(2026)
    closures = 0
    for k in range(300):
        contacts = 2 + k % 9
        mu = rng.uniform(0.1, 1.2)
        edges = (4, 6, 8)[k % 3]
        p, n = random_grasp(rng, contacts, tilt=rng.uniform(0.0, 0.6))
        center = rng.normal(scale=0.1, size=3)
        w = contact_wrenches(p, n, mu=mu, cone_edges=edges, center=center, torque_scale=0.8)
        eps, vol = scipy_quality(w)
        hull = matgrasp.epsilon_from_wrenches(w)
        fast = matgrasp.epsilon_from_wrenches(w, method="expanding")
        direct = matgrasp.grasp_quality(p, n, mu=mu, cone_edges=edges, center=center, torque_scale=0.8)
        assert hull.epsilon == pytest.approx(eps, abs=EXACT), k
        assert fast.epsilon == pytest.approx(eps, abs=EXACT), k
        assert direct.epsilon == hull.epsilon
        assert hull.volume == pytest.approx(vol, rel=EXACT, abs=1e-15), k
        assert hull.force_closure == fast.force_closure == (eps > 0), k
        closures += eps > 0
    assert 60 < closures < 290


def symmetric_grasps():
    """Inputs with many exactly coplanar wrenches, where hull routines meet precision trouble."""
    ring = np.array([[np.cos(t), np.sin(t), 0.0] for t in np.linspace(0, 2 * np.pi, 6, endpoint=False)])
    yield "cube m=4", CUBE_FACES, -CUBE_FACES, 0.5, 4
    yield "cube m=16", CUBE_FACES, -CUBE_FACES, 0.7, 16
    yield "cube twice", np.vstack([CUBE_FACES] * 2), -np.vstack([CUBE_FACES] * 2), 0.5, 8
    yield "tetrahedron m=32", TETRAHEDRON, -TETRAHEDRON, 0.5, 32
    yield "ring of 6", ring, -ring, 0.6, 8
    yield "ring + poles", np.vstack([ring, [[0, 0, 1], [0, 0, -1]]]), -np.vstack([ring, [[0, 0, 1], [0, 0, -1]]]), 0.4, 8
    corners = np.array(np.meshgrid(*[[-1.0, 1.0]] * 3)).reshape(3, -1).T
    yield "cube corners", corners, -corners / np.sqrt(3), 0.5, 8
    yield "high friction", TETRAHEDRON, -TETRAHEDRON, 3.0, 8


@pytest.mark.parametrize("name, p, n, mu, edges", list(symmetric_grasps()), ids=lambda x: x if isinstance(x, str) else "")
def test_matches_scipy_on_symmetric_grasps(name, p, n, mu, edges):
    w = contact_wrenches(p, n, mu=mu, cone_edges=edges, center=np.zeros(3))
    eps, vol = scipy_quality(w)
    for method in METHODS:
        assert matgrasp.epsilon_from_wrenches(w, method=method).epsilon == pytest.approx(eps, abs=EXACT)
    assert matgrasp.epsilon_from_wrenches(w).volume == pytest.approx(vol, rel=1e-9)


# ---- input checking ---------------------------------------------------------------------


def test_wrench_layout():
    p = np.array([[0.1, 0.2, 0.3]])
    w = contact_wrenches(p, [[2.0, 0.0, 0.0]], mu=0.5, cone_edges=4, center=[0, 0, 0], torque_scale=1.0)
    assert w.shape == (4, 6)
    # n along e_x: a = e_x x e_z = -e_y, b = e_x x a = -e_z; edge j = n + mu (cos t_j a + sin t_j b).
    np.testing.assert_allclose(w[:, :3], [[1, -0.5, 0], [1, 0, -0.5], [1, 0.5, 0], [1, 0, 0.5]], atol=1e-15)
    np.testing.assert_allclose(w[:, 3:], np.cross(p, w[:, :3]), atol=1e-15)


@pytest.mark.parametrize(
    "kwargs, message",
    [
        (dict(points=np.zeros((2, 3)), normals=np.ones((3, 3))), "same shape"),
        (dict(points=np.zeros((2, 2)), normals=np.ones((2, 2))), "points must have shape"),
        (dict(points=[[0, 0, np.nan], [1, 1, 1]], normals=np.ones((2, 3))), "points must be finite; row 0"),
        (dict(points=np.zeros((2, 3)), normals=[[1, 0, 0], [0, 0, 0]]), "normals must be nonzero"),
        (dict(points=np.zeros((2, 3)), normals=np.ones((2, 3)), mu=-0.5), "mu must be"),
        (dict(points=np.zeros((2, 3)), normals=np.ones((2, 3)), mu=np.nan), "mu must be"),
        (dict(points=np.zeros((2, 3)), normals=np.ones((2, 3)), cone_edges=2), "cone_edges"),
        (dict(points=np.zeros((2, 3)), normals=np.ones((2, 3)), cone_edges=None), "cone_edges"),
        (dict(points=np.zeros((2, 3)), normals=np.ones((2, 3)), mu="lots"), "mu must be"),
        (dict(points=np.zeros((2, 3)), normals=np.ones((2, 3)), center=[0, 1]), "center"),
        (dict(points=np.zeros((2, 3)), normals=np.ones((2, 3)), torque_scale=-1), "torque_scale"),
        (dict(points=np.zeros((2, 3)), normals=np.ones((2, 3)), method="qhull"), "method"),
    ],
)
def test_bad_input_names_the_argument(kwargs, message):
    with pytest.raises(ValueError, match=message):
        matgrasp.grasp_quality(**kwargs)


def test_bad_wrenches():
    with pytest.raises(ValueError, match=r"wrenches must have shape \(N, 6\)"):
        matgrasp.epsilon_from_wrenches(np.zeros((10, 5)))
    w = np.zeros((10, 6))
    w[4, 2] = np.inf
    with pytest.raises(ValueError, match="wrenches must be finite; row 4"):
        matgrasp.epsilon_from_wrenches(w)


def test_core_rejects_bad_input_too():
    # The C++ checks stand on their own (std::invalid_argument -> ValueError).
    o = matgrasp._core.QualityOptions()
    o.mu = -1.0
    with pytest.raises(ValueError, match="mu must be"):
        matgrasp._core._grasp_quality(np.zeros((2, 3)), np.ones((2, 3)), o)
    o = matgrasp._core.QualityOptions()
    with pytest.raises(ValueError, match="normals must be nonzero"):
        matgrasp._core._grasp_quality(np.zeros((2, 3)), np.zeros((2, 3)), o)


def test_no_contacts_is_not_force_closure():
    r = matgrasp.grasp_quality(np.zeros((0, 3)), np.zeros((0, 3)))
    assert r.epsilon == 0.0 and not r.force_closure and r.num_wrenches == 0


def nearly_symmetric_grasps(seed, count):
    """Cube and tetrahedron contacts perturbed by 1e-14 .. 1e-3: near-coplanar wrenches, the
    band where hull routines hit wide merges and thin facets."""
    rng = np.random.default_rng(seed)
    for k in range(count):
        base = [CUBE_FACES, TETRAHEDRON, np.vstack([CUBE_FACES, TETRAHEDRON])][k % 3]
        noise = 10.0 ** rng.uniform(-14, -3)
        p = base + noise * rng.normal(size=base.shape)
        n = -base + noise * rng.normal(size=base.shape)
        mu = rng.choice([0.3, 0.5, 1.0])
        edges = int(rng.choice([4, 8, 16]))
        yield k, contact_wrenches(p, n, mu=mu, cone_edges=edges, center=np.zeros(3), torque_scale=1.0)


def test_nearly_symmetric_grasp_that_broke_qhull():
    # qhull fails on this one with "Q0" (topology error) and "Qt" (wide merge), and the
    # expanding polytope meets a thin facet; "Qt Qs" gets it right.
    w = next(w for k, w in nearly_symmetric_grasps(9, 199) if k == 198)
    for method in METHODS:
        r = matgrasp.epsilon_from_wrenches(w, method=method)
        assert r.epsilon == pytest.approx(np.sqrt(2 / 3), abs=1e-9)  # cube at mu = 1
        assert r.volume == pytest.approx(12.395534023, rel=1e-9)


def test_nearly_symmetric_grasps_agree():
    for k, w in nearly_symmetric_grasps(1, 60):
        hull = matgrasp.epsilon_from_wrenches(w)
        fast = matgrasp.epsilon_from_wrenches(w, method="expanding")
        assert fast.epsilon == pytest.approx(hull.epsilon, abs=EXACT), k
        try:
            eps, vol = scipy_quality(w)
        except QhullError:  # scipy's fixed "Qt Qx" gives up on some of these
            continue
        assert hull.epsilon == pytest.approx(eps, abs=EXACT), k


def test_concurrent_calls_match_serial():
    # The C++ calls release the GIL and keep no global state (re-entrant qhull).
    from concurrent.futures import ThreadPoolExecutor

    rng = np.random.default_rng(31)
    grasps = [random_grasp(rng, 6) for _ in range(40)]
    jobs = [(p, n, method) for (p, n) in grasps for method in METHODS]
    serial = [quality(p, n, mu=0.6, method=m).epsilon for p, n, m in jobs]
    with ThreadPoolExecutor(4) as pool:
        parallel = list(pool.map(lambda j: quality(j[0], j[1], mu=0.6, method=j[2]).epsilon, jobs))
    assert parallel == serial


def test_oversized_cone_is_refused_not_allocated():
    """1e7 edges per contact would be gigabytes of wrenches: a ValueError instead."""
    p = np.array([[1.0, 0, 0], [-1.0, 0, 0], [0, 1.0, 0], [0, -1.0, 0]])
    with pytest.raises(ValueError, match="cone_edges"):
        matgrasp.grasp_quality(p, -p, cone_edges=10**7, center=np.zeros(3))


# ---- soft-finger contacts ---------------------------------------------------------------


def test_soft_finger_wrenches_are_the_point_ones_and_two_torsion_generators_per_contact():
    rng = np.random.default_rng(3)
    p, n = random_grasp(rng, 5)
    c, lam, t = np.array([0.1, -0.2, 0.05]), 0.7, 0.02
    point = contact_wrenches(p, n, mu=0.5, cone_edges=8, center=c, torque_scale=lam)
    soft = contact_wrenches(p, n, mu=0.5, cone_edges=8, center=c, torque_scale=lam, torsional_friction=t)
    assert point.shape == (40, 6) and soft.shape == (50, 6)
    np.testing.assert_array_equal(soft[:40], point)
    for i in range(5):
        for side, sign in enumerate((1.0, -1.0)):
            expected = np.r_[n[i], lam * (np.cross(p[i] - c, n[i]) + sign * t * n[i])]
            np.testing.assert_allclose(soft[40 + 2 * i + side], expected, atol=1e-15)
    with pytest.raises(ValueError, match="torsional_friction"):
        matgrasp.grasp_quality(p, n, torsional_friction=-0.01)


@pytest.mark.parametrize("method", METHODS)
def test_two_antipodal_soft_contacts_are_force_closure(method):
    # Two point contacts on a line leave the turn about that line free (rank 5, above); a soft
    # pad's moment about the normal holds it. Epsilon agrees with scipy's hull of the same
    # wrenches and grows with the torsional coefficient (the generators [n; +-t n] of a smaller
    # t are convex combinations of a larger t's, so the hull only grows).
    p = np.array([[0.0, 0.0, 1.0], [0.0, 0.0, -1.0]])
    eps = []
    for t in (0.05, 0.2, 0.5):
        r = quality(p, -p, mu=0.5, torsional_friction=t, method=method)
        w = contact_wrenches(p, -p, mu=0.5, center=np.zeros(3), torque_scale=1.0, torsional_friction=t)
        assert r.force_closure and r.num_wrenches == 20
        assert r.epsilon == pytest.approx(scipy_quality(w)[0], abs=EXACT)
        eps.append(r.epsilon)
    assert 0 < eps[0] < eps[1] < eps[2]
    assert not quality(p, -p, mu=0.5, torsional_friction=0.0, method=method).force_closure
