"""The medial axis transform on analytic solids with known medial axes, and on real meshes.

Tolerances: angles are resolved to about atan(h / r) with h the sample spacing, so angle
checks use spheres with r >= 0.1 (h = 0.011 at 100k samples on these unit-sized solids);
fractions rather than all-of are asserted where tessellation noise spawns a few medial
branches (docs/medial-axis.md).
"""

import numpy as np
import pytest

import matgrasp
import shapes

DEG = np.pi / 180

SOLIDS = {
    "sphere": (shapes.sphere, shapes.sphere_depth),
    "box": (shapes.box, shapes.box_depth),
    "cylinder": (shapes.cylinder, shapes.cylinder_depth),
    "capsule": (shapes.capsule, shapes.capsule_depth),
    "torus": (shapes.torus, shapes.torus_depth),
}


@pytest.fixture(scope="module")
def meshes():
    return {k: matgrasp.load_mesh(build()) for k, (build, _) in SOLIDS.items()}


@pytest.fixture(scope="module")
def dense(meshes):
    """MATs at 100k samples, computed once for the module."""
    return {k: matgrasp.medial_axis(m, samples=100_000, seed=1) for k, m in meshes.items()}


def union_gap(ma, points):
    """Distance from each point to the union of the balls, exactly (chunked brute force)."""
    out = np.empty(len(points))
    for i in range(0, len(points), 256):
        d = np.linalg.norm(points[i:i + 256, None, :] - ma.centers[None], axis=2) - ma.radii[None]
        out[i:i + 256] = np.maximum(d.min(axis=1), 0)
    return out


@pytest.mark.parametrize("name", list(SOLIDS))
def test_centres_inside_and_no_ball_pokes_out(dense, name):
    ma = dense[name]
    depth = SOLIDS[name][1](ma.centers)
    assert np.all(depth > 0), "every centre lies inside the solid"
    protrusion = (ma.radii - depth) / ma.diagonal
    assert protrusion.max() <= 1e-3


@pytest.mark.parametrize("name", list(SOLIDS))
def test_union_of_balls_reconstructs_the_surface(meshes, name):
    ma = matgrasp.medial_axis(meshes[name])  # default density
    fresh = matgrasp.sample_surface(meshes[name], 4000, seed=99).points
    assert union_gap(ma, fresh).max() < 0.01 * ma.diagonal


def test_sphere_skeleton_is_its_centre(dense):
    ma = dense["sphere"]
    skeleton = ma.object_angles >= 120 * DEG
    assert skeleton.sum() > 1000
    dist = np.linalg.norm(ma.centers[skeleton], axis=1)
    assert np.quantile(dist, 0.99) < 0.02  # of R = 1
    np.testing.assert_allclose(ma.radii[skeleton], 1.0, atol=0.02)
    assert ma.radii.max() == pytest.approx(1.0, abs=2e-3)
    near = np.linalg.norm(ma.centers, axis=1) < 1e-3 * ma.diagonal
    assert near.sum() > 100 and np.all(ma.object_angles[near] >= 178 * DEG)


def test_box_central_sheet_180_and_edge_sheets_90(dense):
    ma = dense["box"]
    h = np.array([1.0, 0.75, 0.5])
    c, r, a = ma.centers, ma.radii, ma.object_angles
    face_gaps = np.sort(np.concatenate([h - c, h + c], axis=1), axis=1)  # 6 face distances
    # Central sheet z = 0 away from its rim: the two z faces tie, every other is farther.
    central = (np.abs(c[:, 2]) < 5e-4 * ma.diagonal) & (np.abs(c[:, 0]) < 0.4) & (np.abs(c[:, 1]) < 0.15)
    assert central.sum() > 500
    np.testing.assert_allclose(r[central], 0.5, atol=2e-3)
    assert np.mean(np.abs(a[central] - np.pi) <= 2 * DEG) >= 0.95
    # Edge sheets: two perpendicular faces tie, the third is well behind; r >= 0.1 so the
    # sample spacing (0.011) resolves the angle.
    two_tie = face_gaps[:, 1] - face_gaps[:, 0] < 5e-4 * ma.diagonal
    third_far = face_gaps[:, 2] - face_gaps[:, 1] > 0.05
    edge = two_tie & third_far & (r >= 0.1) & ~central
    assert edge.sum() > 500
    assert np.mean(np.abs(a[edge] - np.pi / 2) <= 2 * DEG) >= 0.95


@pytest.mark.parametrize("name,rho", [("capsule", 0.3), ("cylinder", 0.3)])
def test_tubes_have_an_axis_of_spheres_of_the_tube_radius(dense, name, rho):
    ma = dense[name]
    c = ma.centers
    off_axis = np.hypot(c[:, 0], c[:, 1])
    span = 1.0 if name == "capsule" else 1.0 - rho  # the straight medial segment
    axis = (off_axis < 5e-4 * ma.diagonal) & (np.abs(c[:, 2]) < span - 0.05)
    assert axis.sum() > 500
    np.testing.assert_allclose(ma.radii[axis], rho, atol=2e-3)
    assert np.mean(np.abs(ma.object_angles[axis] - np.pi) <= 2 * DEG) >= 0.95
    # The skeleton (alpha >= 120 deg) runs the whole axis.
    skel = c[ma.object_angles >= 120 * DEG]
    assert np.quantile(np.hypot(skel[:, 0], skel[:, 1]), 0.95) < 0.01
    assert skel[:, 2].min() < -span + 0.1 and skel[:, 2].max() > span - 0.1


def test_torus_core_circle(dense):
    ma = dense["torus"]
    c = ma.centers
    core = np.hypot(np.hypot(c[:, 0], c[:, 1]) - 1.0, c[:, 2])
    near = core < 5e-4 * ma.diagonal
    assert near.sum() > 1000
    np.testing.assert_allclose(ma.radii[near], 0.3, atol=2e-3)
    assert np.mean(np.abs(ma.object_angles[near] - np.pi) <= 2 * DEG) >= 0.95
    skel = ma.object_angles >= 120 * DEG
    assert np.quantile(core[skel], 0.95) < 0.01
    # ... all the way round.
    phi = np.arctan2(c[skel, 1], c[skel, 0])
    assert np.histogram(phi, bins=36, range=(-np.pi, np.pi))[0].min() > 0


def test_same_seed_same_bits_other_seed_differs(meshes):
    a = matgrasp.medial_axis(meshes["capsule"], samples=5000, seed=4)
    b = matgrasp.medial_axis(meshes["capsule"], samples=5000, seed=4)
    c = matgrasp.medial_axis(meshes["capsule"], samples=5000, seed=5)
    assert np.array_equal(a.centers, b.centers) and np.array_equal(a.radii, b.radii)
    assert np.array_equal(a.touching_indices, b.touching_indices)
    assert not np.array_equal(a.centers, c.centers)


def test_thread_count_does_not_change_the_result(meshes):
    a = matgrasp.medial_axis(meshes["torus"], samples=20000, threads=1)
    b = matgrasp.medial_axis(meshes["torus"], samples=20000, threads=2)
    assert np.array_equal(a.centers, b.centers) and np.array_equal(a.object_angles, b.object_angles)


def test_touching_points_lie_on_their_ball(dense):
    ma = dense["box"]
    for i in range(0, len(ma), 997):
        t = ma.touching_points(i)
        assert len(t) >= 1
        d = np.linalg.norm(t - ma.centers[i], axis=1)
        assert np.all(d >= ma.radii[i] * (1 - 1e-9)) and np.all(d <= ma.radii[i] * 1.02 + 1e-12)


def test_object_angle_is_the_largest_angle_between_foot_directions(dense):
    """Foot directions: the normals of the touching samples the ball is tangent to (within
    15 deg) when there are two or more; else the centre-to-sample directions, for balls of at
    least 4 sample spacings; else no angle."""
    ma = dense["torus"]
    spacing = np.sqrt(matgrasp.validate_mesh(matgrasp.load_mesh(shapes.torus())).area / 100_000)
    for i in range(0, len(ma), 1201):
        idx = ma.touching_indices[ma.touching_offsets[i]:ma.touching_offsets[i + 1]]
        u = ma.samples.points[idx] - ma.centers[i]
        u /= np.linalg.norm(u, axis=1)[:, None]
        n = ma.samples.normals[idx]
        tangent = np.einsum("ij,ij->i", n, u) >= np.cos(15 * DEG)
        if tangent.sum() >= 2:
            foot = n[tangent]
        elif ma.radii[i] >= 4 * spacing:
            foot = u
        else:
            assert ma.object_angles[i] == 0
            continue
        # Compare cosines: acos is ill-conditioned near 180 deg (a 1e-16 change in the dot
        # product moves the angle by 1e-8).
        assert np.cos(ma.object_angles[i]) == pytest.approx(np.clip((foot @ foot.T).min(), -1, 1), abs=1e-12)


def test_bad_arguments_raise():
    m = matgrasp.load_mesh(shapes.box())
    with pytest.raises(ValueError, match="samples"):
        matgrasp.medial_axis(m, samples=3)
    # Refused up front instead of exhausting memory (2e9 samples would need ~1 TB).
    with pytest.raises(ValueError, match="samples"):
        matgrasp.medial_axis(m, samples=2_000_000_000)
    with pytest.raises(ValueError, match="count"):
        matgrasp.sample_surface(m, 10**9)
    with pytest.raises(ValueError, match="method"):
        matgrasp.medial_axis(m, method="shrinking_ball")
    open_box = matgrasp.load_mesh((shapes.box()[0], shapes.box()[1][1:]), allow_open=True)
    with pytest.raises(matgrasp.MeshError, match="manifold|closed"):
        matgrasp.medial_axis(open_box, samples=1000)


def test_shared_meshes_properties(shared_meshes):
    """Real scans and models: centres inside, balls inside to 1e-3 of the diagonal with the
    exact check on every pole (30k samples, to keep the suite quick); at 100k samples the
    default screened check keeps >= 99.9 % of the balls within it."""
    for p in shared_meshes:
        m = matgrasp.load_mesh(p, target_size=0.12)
        exact = matgrasp.medial_axis(m, samples=30_000, check_all=True)
        assert np.all(matgrasp.points_inside(m, exact.centers)), p.name
        dist, _, _ = matgrasp.closest_points(m, exact.centers)
        assert np.max(exact.radii - dist) <= 1e-3 * exact.diagonal * (1 + 1e-9), p.name
        screened = matgrasp.medial_axis(m, samples=100_000)
        assert np.all(matgrasp.points_inside(m, screened.centers)), p.name
        dist, _, _ = matgrasp.closest_points(m, screened.centers)
        assert np.mean(screened.radii - dist <= 1e-3 * screened.diagonal) >= 0.999, p.name
        fresh = matgrasp.sample_surface(m, 2000, seed=99).points
        default = matgrasp.medial_axis(m)
        assert union_gap(default, fresh).max() < 0.01 * default.diagonal, p.name
