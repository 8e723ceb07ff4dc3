"""The grasp test from Python: known geometry on a cube and a cylinder, a start inside the
object, determinism across thread counts, array shapes, bad input."""

import pathlib

import numpy as np
import pytest

import matgrasp
import shapes

ROOT = pathlib.Path(__file__).resolve().parents[3]


def one(target, approach, orientation):
    return (np.array([target], float), np.array([approach], float), np.array([orientation], float))


def shape_centres(hand, pose, dofs):
    return np.array([(pose @ p)[:3, 3] for p in hand.shape_poses(dofs)])


def shape_boxes(hand, pose, dofs):
    """World AABBs (lo, hi) of the hand's box shapes."""
    out = []
    for s, p in zip(hand.collision_shapes, hand.shape_poses(dofs)):
        corners = np.array([[sx, sy, sz] for sx in (-.5, .5) for sy in (-.5, .5) for sz in (-.5, .5)]) * np.asarray(s.size)
        w = (pose @ p @ np.c_[corners, np.ones(8)].T).T[:, :3]
        out.append((w.min(0), w.max(0)))
    return out


def overlaps(box, half):
    lo, hi = box
    return bool(np.all(np.minimum(hi, half) - np.maximum(lo, -half) > 1e-12))


@pytest.fixture(scope="module")
def cube():
    return matgrasp.load_mesh(shapes.box(0.02, 0.02, 0.02))


@pytest.fixture(scope="module")
def cylinder_y():
    V, F = shapes.cylinder(rho=0.025, half=0.125, nu=48, nz=4)
    R = np.array([[1, 0, 0], [0, 0, 1], [0, -1, 0]], float)  # z axis -> y axis, a rotation
    return matgrasp.load_mesh((V @ R.T, F))


@pytest.mark.parametrize("approach, orientation, axis", [
    ([0, 0, -1], [0, 1, 0], 0),  # from above, jaw faces along y: the jaws close along x
    ([1, 0, 0], [0, 0, 1], 1),   # along +x, jaw faces along z: the jaws close along y
])
def test_parallel_jaw_on_cube(cube, approach, orientation, axis):
    # Through the centre; the open hand clears the cube, so there is no retract. The jaws
    # close along hand x = orientation x approach. Point contacts (patch_grid=0; a gripper's
    # default is patches, test_parallel_jaw_patches_on_cube).
    hand = matgrasp.load_hand("parallel_jaw")
    r = matgrasp.try_grasps(cube, hand, one([0, 0, 0], approach, orientation), patch_grid=0)
    assert len(r) == 1 and r.poses.shape == (1, 4, 4) and r.joint_values.shape == (1, 1)
    assert r.retract[0] == pytest.approx(0.0, abs=1e-12)
    assert 0.025 - 2e-4 < r.joint_values[0, 0] <= 0.025  # jaws at 20 mm, gap < 0.2 mm
    for box in shape_boxes(hand, r.poses[0], r.joint_values[0]):
        assert not overlaps(box, 0.02)
    c, n = r.contacts(0)
    assert c.shape == (2, 3)
    order = np.argsort(c[:, axis])
    np.testing.assert_allclose(c[order, axis], [-0.02, 0.02], atol=2e-4)
    e = np.eye(3)[axis]
    np.testing.assert_allclose(n[order], [e, -e], atol=1e-9)
    # Two point contacts (one nearest point per jaw): the torque about the line through them
    # is unresisted, rank < 6, epsilon 0 (force-closure facts).
    assert r.status[0] == "not_force_closure" and r.epsilon[0] == 0 and not r.force_closure[0]


def test_parallel_jaw_patches_on_cube(cube):
    # With contact patches each jaw lies flat on its face at several points: torsion about the
    # jaw axis is resisted and the grasp is force closure.
    hand = matgrasp.load_hand("parallel_jaw")
    r = matgrasp.try_grasps(cube, hand, one([0, 0, 0], [0, 0, -1], [0, 1, 0]), patch_grid=3, method="hull")
    c, n = r.contacts(0)
    np.testing.assert_allclose(np.abs(c[:, 0]), 0.02, atol=1e-12)
    np.testing.assert_allclose(n[:, 0], -np.sign(c[:, 0]), atol=1e-9)
    assert (c[:, 0] > 0).sum() >= 3 and (c[:, 0] < 0).sum() >= 3
    assert r.status[0] == "force_closure" and r.epsilon[0] > 0 and r.volume[0] > 0


def test_armar_on_cylinder(cylinder_y):
    hand = matgrasp.load_hand("armar3_right")
    r = matgrasp.try_grasps(cylinder_y, hand, one([0, 0, 0], [0, 0, -1], [0, 1, 0]), method="hull")
    assert len(r.contacts(0)[0]) >= 3
    assert r.status[0] == "force_closure" and r.force_closure[0] and r.epsilon[0] > 0
    assert r.volume[0] > 0
    c = r.contacts(0)[0]
    assert np.all(np.hypot(c[:, 0], c[:, 2]) <= 0.025 + 1e-9)
    assert not matgrasp.points_inside(cylinder_y, shape_centres(hand, r.poses[0], r.joint_values[0])).any()
    assert r.poses[0][:3, 1] @ [0, 1, 0] == pytest.approx(1.0)


def test_self_collision_stops_fingers_on_air():
    # The object far below: nothing to touch. Without self-collision every DoF reaches its
    # closing limit; with it the fingers stop where they meet.
    cube = matgrasp.load_mesh(shapes.box(0.01, 0.01, 0.01))
    hand = matgrasp.load_hand("armar3_right")
    far = one([0, 0, 0.5], [0, 0, -1], [0, 1, 0])
    off = matgrasp.try_grasps(cube, hand, far, self_collision=False)
    on = matgrasp.try_grasps(cube, hand, far)
    np.testing.assert_allclose(off.joint_values[0], hand.upper_limits)
    assert on.joint_values[0].sum() < off.joint_values[0].sum()
    assert on.status[0] == off.status[0] == "no_contact"


def test_start_inside_retracts_until_free():
    # The whole open hand starts inside a 50 cm cube (FCL sees no surface crossing there).
    big = matgrasp.load_mesh(shapes.box(0.25, 0.25, 0.25))
    hand = matgrasp.load_hand("parallel_jaw")
    r = matgrasp.try_grasps(big, hand, one([0, 0, 0], [0, 0, -1], [0, 1, 0]))
    assert 0.27 - 1e-9 <= r.retract[0] <= 0.27 + 2e-4  # fingertips 2 cm past the gcp
    assert not matgrasp.points_inside(big, shape_centres(hand, r.poses[0], r.joint_values[0])).any()
    for box in shape_boxes(hand, r.poses[0], r.joint_values[0]):
        assert not overlaps(box, 0.25)
    r = matgrasp.try_grasps(big, hand, one([0, 0, 0], [0, 0, -1], [0, 1, 0]), max_retract=0.1)
    assert r.status[0] == "collision_after_retract"


def test_serial_equals_parallel_on_bottle():
    mesh = matgrasp.load_mesh(ROOT / "data" / "objects" / "bottle.obj")
    cands = matgrasp.candidate_grasps(matgrasp.medial_axis(mesh), max_seeds=50)
    hand = matgrasp.load_hand("armar3_right")
    a = matgrasp.try_grasps(mesh, hand, cands, threads=1)
    b = matgrasp.try_grasps(mesh, hand, cands, threads=2)
    assert len(a) == len(cands) > 0
    np.testing.assert_array_equal(a.poses, b.poses)
    np.testing.assert_array_equal(a.joint_values, b.joint_values)
    np.testing.assert_array_equal(a.epsilon, b.epsilon)
    np.testing.assert_array_equal(a.status, b.status)
    for x, y in zip((a.contacts(g)[0] for g in range(len(a))), (b.contacts(g)[0] for g in range(len(b)))):
        np.testing.assert_array_equal(x, y)
    assert set(a.status) <= set(matgrasp.STATUS_NAMES)
    assert a.force_closure.any()
    np.testing.assert_array_equal(a.force_closure, a.epsilon > 0)


@pytest.mark.parametrize("kwargs", [
    dict(mu=-1), dict(mu="a"), dict(cone_edges=2), dict(retract_step=0), dict(gap_tolerance=-1),
    dict(contact_distance=1e-5), dict(method="nope"), dict(threads=-1), dict(cluster_radius=np.nan),
    dict(patch_grid=-2), dict(patch_grid=33), dict(patch_grid=1.5),
    dict(retract_step=1e-12),  # would be ~1e11 steps: refused, not a hang
    dict(cone_edges=10**6),  # would be 1e6 wrenches per contact
])
def test_bad_options_raise(cube, kwargs):
    hand = matgrasp.load_hand("parallel_jaw")
    with pytest.raises(ValueError):
        matgrasp.try_grasps(cube, hand, one([0, 0, 0], [0, 0, -1], [0, 1, 0]), **kwargs)


def test_bad_candidates_raise(cube):
    hand = matgrasp.load_hand("parallel_jaw")
    bad = [
        one([0, 0, 0], [0, 0, -1], [0, 0, 1]),         # orientation parallel to the approach
        one([np.nan, 0, 0], [0, 0, -1], [0, 1, 0]),    # non-finite target
        one([0, 0, 0], [0, 0, 0], [0, 1, 0]),          # zero approach
        (np.zeros((2, 3)), np.zeros((1, 3)), np.zeros((2, 3))),  # row mismatch
        "not candidates",
    ]
    for c in bad:
        with pytest.raises(ValueError):
            matgrasp.try_grasps(cube, hand, c)
    with pytest.raises(ValueError):
        matgrasp.try_grasps(cube, "parallel_jaw", one([0, 0, 0], [0, 0, -1], [0, 1, 0]))
    V, F = shapes.box(0.02, 0.02, 0.02)
    opened = matgrasp.load_mesh((V, F[:-2]), allow_open=True)
    with pytest.raises(ValueError):
        matgrasp.try_grasps(opened, hand, one([0, 0, 0], [0, 0, -1], [0, 1, 0]))
