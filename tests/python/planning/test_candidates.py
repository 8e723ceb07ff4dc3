"""Candidate grasps from the medial axis: geometry asserted on solids with known skeletons.

Sizes are hand-sized (metres). Angle tolerances: the PCA directions of a neighbourhood of
sphere centres scatter by about (centre noise) / r_N; centre noise is ~1e-4 m at the sample
densities used here, so 5 deg (axis) and 10 deg (rim, one-sided neighbourhoods) hold with
margin.
"""

import numpy as np
import pytest

import matgrasp
import shapes
from generator import isosurface as iso

DEG = np.pi / 180


def angle_between(u, v):
    c = np.abs(np.einsum("ij,ij->i", u, v)) / (np.linalg.norm(u, axis=1) * np.linalg.norm(v, axis=1))
    return np.arccos(np.clip(c, 0, 1))


@pytest.fixture(scope="module")
def cylinder_ma():
    V, F = shapes.cylinder(rho=0.02, half=0.08, nu=160, nz=64)
    return matgrasp.medial_axis(matgrasp.load_mesh((V, F)), samples=40000, seed=2)


@pytest.fixture(scope="module")
def plate_ma():
    V, F = shapes.box(0.05, 0.04, 0.005)
    return matgrasp.medial_axis(matgrasp.load_mesh((V, F)), samples=60000, seed=3)


def test_long_cylinder_gives_axis_candidates_around_its_axis(cylinder_ma):
    sym = matgrasp.local_symmetry(cylinder_ma)
    considered = sym.classes[sym.passed]
    assert np.mean(considered == "axis") >= 0.9
    c = matgrasp.candidate_grasps(cylinder_ma, symmetry=sym)
    axis = c.classes == "axis"
    assert axis.sum() > 100 and np.mean(axis) >= 0.9
    z = np.tile([0.0, 0.0, 1.0], (int(axis.sum()), 1))
    # Approaches perpendicular to the axis, orientations parallel to it.
    assert np.all(np.pi / 2 - angle_between(c.approaches[axis], z) < 5 * DEG)
    assert np.all(angle_between(c.orientations[axis], z) < 5 * DEG)
    # Four directions at right angles around each seed, each also flipped.
    first = np.flatnonzero(axis)[:8]
    A = c.approaches[first]
    assert np.allclose(np.abs(A[::2] @ A[::2].T), np.eye(4) + np.eye(4, k=2) + np.eye(4, k=-2), atol=1e-9)
    np.testing.assert_allclose(c.orientations[first[0::2]], -c.orientations[first[1::2]])


def test_plate_inside_gives_nothing_and_rims_point_inward(plate_ma):
    sym = matgrasp.local_symmetry(plate_ma)
    C = plate_ma.centers
    # Deep inside the central sheet (|x| <= 0.045, |y| <= 0.035): more than r_N from its rim.
    deep = sym.passed & (np.abs(C[:, 0]) < 0.045 - 0.012) & (np.abs(C[:, 1]) < 0.035 - 0.012)
    assert deep.sum() > 200
    assert np.mean(sym.classes[deep] == "plane_inside") >= 0.99
    c = matgrasp.candidate_grasps(plate_ma, symmetry=sym)
    assert len(c) > 50
    assert not np.any(np.isin(c.sphere_index, np.flatnonzero(deep)))
    rim = c.classes == "plane_rim"
    assert np.mean(rim) >= 0.95
    T, A = c.targets[rim], c.approaches[rim]
    # In the mid-plane: no z component.
    assert np.all(np.abs(A[:, 2]) < np.sin(10 * DEG))
    # Inward, perpendicular to the nearest edge of the sheet (x = +-0.045 or y = +-0.035),
    # for targets away from the sheet's corners.
    gap_x, gap_y = 0.045 - np.abs(T[:, 0]), 0.035 - np.abs(T[:, 1])
    near_x = gap_x < gap_y - 0.01
    near_y = gap_y < gap_x - 0.01
    assert near_x.sum() > 20 and near_y.sum() > 20
    inward_x = np.stack([-np.sign(T[near_x, 0]), 0 * T[near_x, 0], 0 * T[near_x, 0]], axis=1)
    inward_y = np.stack([0 * T[near_y, 1], -np.sign(T[near_y, 1]), 0 * T[near_y, 1]], axis=1)
    for A_, n_ in ((A[near_x], inward_x), (A[near_y], inward_y)):
        cosang = np.einsum("ij,ij->i", A_, n_)
        assert np.all(cosang > np.cos(10 * DEG))


def test_larger_neighbourhood_widens_the_rim_band(plate_ma):
    """Fig. 7's effect: with r_N larger, more of the sheet is within r_N of its rim, so the
    rim class grows at the expense of plane_inside, monotonically."""
    fractions = []
    for r_n in (0.006, 0.01, 0.015, 0.02):
        sym = matgrasp.local_symmetry(plate_ma, r_n=r_n)
        considered = sym.classes[sym.passed]
        fractions.append(np.mean(considered == "plane_rim"))
    assert all(a < b for a, b in zip(fractions, fractions[1:])), fractions
    # The band is narrow: a neighbourhood cut by the rim at its centre (a half disc) has
    # rho = 0.07 / 0.25 = 0.28, so only spheres within ~0.15 r_N of the rim classify as rim;
    # its area share grows about linearly with r_N.
    assert fractions[0] < 0.2 and fractions[-1] > 1.5 * fractions[0]


def figurine():
    """A thick torso (capsule r = 2.5 cm, axis z) with two thin arms (capsules r = 0.6 cm
    along x) and a head: the paper's clown, simplified."""
    def f(p):
        body = iso.sd_capsule(p, np.array([0, 0, -0.02]), np.array([0, 0, 0.02]), 0.025)
        head = iso.sd_sphere(p, np.array([0, 0, 0.06]), 0.015)
        left = iso.sd_capsule(p, np.array([0.02, 0, 0.0]), np.array([0.075, 0, 0.0]), 0.006)
        right = iso.sd_capsule(p, np.array([-0.02, 0, 0.0]), np.array([-0.075, 0, 0.0]), 0.006)
        return iso.union([body, head, left, right], 0.004)
    return iso.marching_tetrahedra(f, np.array([-0.085, -0.03, -0.05]), np.array([0.085, 0.03, 0.08]), 0.0015)


@pytest.fixture(scope="module")
def figurine_ma():
    return matgrasp.medial_axis(matgrasp.load_mesh(figurine()), samples=40000, seed=4)


def test_radius_filter_removes_thin_limbs(figurine_ma):
    """Paper Fig. 7: with k = 0.7 only the thick body is grasped; with k = 0 the limbs too."""
    on_limb = lambda t: np.abs(t[:, 0]) > 0.035  # beyond the torso, along the arms
    c0 = matgrasp.candidate_grasps(figurine_ma, k=0.0)
    c7 = matgrasp.candidate_grasps(figurine_ma, k=0.7)
    assert on_limb(c0.targets).sum() > 20
    assert len(c7) > 0 and on_limb(c7.targets).sum() == 0
    # Limb candidates are axis grasps around the arm (x axis).
    limb = on_limb(c0.targets) & (c0.classes == "axis")
    x = np.tile([1.0, 0, 0], (int(limb.sum()), 1))
    assert limb.sum() > 20 and np.mean(angle_between(c0.orientations[limb], x) < 10 * DEG) > 0.9


def test_max_diameter_drops_wide_spheres(figurine_ma):
    c = matgrasp.candidate_grasps(figurine_ma, max_diameter=0.02)
    assert len(c) > 0
    assert np.all(2 * figurine_ma.radii[c.sphere_index] <= 0.02)


def test_candidates_move_with_the_object(cylinder_ma):
    """Rotating and translating the object moves the candidates with it. Samples are drawn per
    face area and barycentric coordinates from the seed alone, so the moved object's samples
    are the moved samples. The Delaunay arithmetic differs in the last bits, which moves
    ill-conditioned (sliver) circumcentres and flips threshold decisions (object angle vs
    120 deg, tangency) for a few percent of the spheres, so sets are matched by nearest
    neighbour to 1 micrometre and counts agree to 3 %."""
    from scipy.spatial import cKDTree
    V, F = shapes.cylinder(rho=0.02, half=0.08, nu=160, nz=64)
    R = iso.rot([1, 2, 3], 0.7)
    t = np.array([0.3, -0.1, 0.25])
    moved = matgrasp.medial_axis(matgrasp.load_mesh((V @ R.T + t, F)), samples=40000, seed=2)
    a = matgrasp.candidate_grasps(cylinder_ma)
    b = matgrasp.candidate_grasps(moved)
    assert abs(len(a) - len(b)) <= 0.03 * len(a)
    d, j = cKDTree(a.targets @ R.T + t).query(b.targets)
    matched = d < 1e-6
    assert matched.mean() >= 0.97
    # Orientations follow up to sign (the PCA's sign is free); approaches stay perpendicular
    # to the moved axis.
    # (a neighbourhood may gain or lose a sphere sitting at exactly r_N: e1 tilts a little)
    assert np.all(angle_between(b.orientations[matched], a.orientations[j[matched]] @ R.T) < 1 * DEG)
    axis = R @ [0, 0, 1.0]
    assert np.all(np.abs(b.approaches[b.classes == "axis"] @ axis) < np.sin(5 * DEG))


def test_spread_and_max_seeds_thin_out_evenly(figurine_ma):
    full = matgrasp.candidate_grasps(figurine_ma)
    spread = matgrasp.candidate_grasps(figurine_ma, spread=0.01)
    capped = matgrasp.candidate_grasps(figurine_ma, max_seeds=25, seed=1)
    again = matgrasp.candidate_grasps(figurine_ma, max_seeds=25, seed=1)
    assert len(spread) < len(full)
    seeds = np.unique(spread.sphere_index)
    cells = np.floor((figurine_ma.centers[seeds] - figurine_ma.centers.min(0)) / 0.01)
    assert len(np.unique(cells, axis=0)) == len(seeds)  # one seed per cube
    assert 0 < len(np.unique(capped.sphere_index)) <= 25
    assert np.array_equal(capped.targets, again.targets)


def test_per_sphere_analysis_is_consistent(figurine_ma):
    sym = matgrasp.local_symmetry(figurine_ma)
    ok = np.isfinite(sym.rho)
    assert np.all((sym.rho[ok] >= 0) & (sym.rho[ok] <= 1))
    assert np.all(sym.classes[~sym.passed] == "filtered")
    assert np.all(sym.classes[ok & (sym.rho <= 0.01)] == "axis")
    assert np.all(sym.classes[ok & (sym.rho > 0.4)] == "plane_inside")
    E = np.stack([sym.e1[ok], sym.e2[ok], sym.e3[ok]], axis=1)
    np.testing.assert_allclose(E @ E.transpose(0, 2, 1), np.broadcast_to(np.eye(3), E.shape), atol=1e-9)


def test_bad_parameters_raise(figurine_ma):
    with pytest.raises(ValueError, match="r_n"):
        matgrasp.local_symmetry(figurine_ma, r_n=0)
    with pytest.raises(ValueError, match="k"):
        matgrasp.candidate_grasps(figurine_ma, k=1.5)
    with pytest.raises(ValueError, match="axis_directions"):
        matgrasp.candidate_grasps(figurine_ma, axis_directions=0)
    with pytest.raises(ValueError, match="axis_directions"):
        matgrasp.candidate_grasps(figurine_ma, axis_directions=10**9)  # memory, not a hang
    with pytest.raises(TypeError):
        matgrasp.candidate_grasps("not a medial axis")


def bumpy_ball(radius=0.033, bump=0.04):
    """A 66 mm ball, smooth or with bumps of +-bump of its radius (an apple, an orange)."""
    V, F = shapes.sphere(radius, 64)
    d = V / np.linalg.norm(V, axis=1, keepdims=True)
    return V * (1 + bump * np.sin(5 * d[:, 0]) * np.cos(4 * d[:, 1]) + 0.75 * bump * d[:, 2])[:, None], F


@pytest.mark.parametrize("bump", [0.0, 0.04])
def test_a_ball_is_a_point_approached_from_every_side(bump):
    # A ball's medial axis is a cluster a fraction of a millimetre wide: every neighbourhood
    # spreads far less than point_spread r_N (0.009 and 0.031 r_N measured), so the paper's
    # classes, which gave it no candidate at all, give way to "point". One seed per r_N cube
    # is approached from the 12 icosahedron directions toward it, at two rolls, each flipped.
    V, F = bumpy_ball(bump=bump)
    mesh = matgrasp.load_mesh((V, F))
    ma = matgrasp.medial_axis(mesh, seed=0)
    sym = matgrasp.local_symmetry(ma)
    assert np.all(sym.classes[sym.passed] == "point")
    assert not np.any(np.isin(matgrasp.local_symmetry(ma, point_spread=0.0).classes, ["point", "axis", "plane_rim"]))
    c = matgrasp.candidate_grasps(ma, symmetry=sym)
    assert len(c) == 48 and np.all(c.classes == "point")
    a = c.approaches / np.linalg.norm(c.approaches, axis=1, keepdims=True)
    directions = np.unique(np.round(a, 9), axis=0)
    assert len(directions) == 12
    # the icosahedron's vertices: each direction's nearest others are 63.4 deg away
    cos = directions @ directions.T
    np.testing.assert_allclose(np.sort(cos, axis=1)[:, -2], 1 / np.sqrt(5), atol=1e-9)
    np.testing.assert_allclose(np.einsum("ij,ij->i", a, c.orientations), 0, atol=1e-9)   # rolls across the approach
    # toward the ball's centre: the targets lie at it (to the cluster's width)
    assert np.max(np.linalg.norm(c.targets - np.asarray(ma.centers)[sym.passed].mean(0), axis=1)) < 1e-3
    gs = matgrasp.plan_grasps(mesh, samples=5000, threads=1)
    assert gs.force_closure.sum() >= 24


def test_no_bundled_object_has_a_point_at_the_default_r_n():
    # point_spread 0.05 r_N lies below every bundled object's neighbourhoods (0.07 r_N or more):
    # their candidates are the paper's as before
    from matgrasp.resources import bundled_objects
    for name, path in bundled_objects().items():
        sym = matgrasp.local_symmetry(matgrasp.medial_axis(matgrasp.load_mesh(path), seed=0))
        assert not np.any(sym.classes == "point"), name
