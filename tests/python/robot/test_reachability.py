"""The reachability map: sampled poses are reachable, far poses are not, a map of fewer
samples is a subset of one with more, save/load round-trips."""

import os

import numpy as np
import pytest

pytest.importorskip("pinocchio")

from matgrasp.robot import ReachabilityMap, load_robot
from matgrasp.robot import reachability as reach


@pytest.fixture(scope="module")
def robot():
    return load_robot()


@pytest.fixture(scope="module")
def maps(robot):
    return (ReachabilityMap.build(robot, joint_samples=30_000, seed=4),
            ReachabilityMap.build(robot, joint_samples=70_000, seed=4))


def test_fewer_samples_give_a_subset(maps):
    small, big = maps
    assert np.array_equal(small.origin, big.origin) and np.array_equal(small.shape, big.shape)
    assert np.all(np.isin(small.keys, big.keys))
    counts_in_big = big.counts[np.searchsorted(big.keys, small.keys)]
    assert np.all(small.counts <= counts_in_big)
    assert len(big.keys) > len(small.keys)
    assert small.counts.sum() == 30_000  # the default grid holds every sample


def test_the_sampled_poses_are_reachable_and_far_ones_are_not(robot, maps):
    small, _ = maps
    chain = robot.chain("torso_right_arm")
    # The build's own sample stream (seeded, drawn in blocks).
    rng = np.random.default_rng(4)
    q = rng.uniform(chain.lower_limits, chain.upper_limits, (reach._STREAM_CHUNK, chain.num_dofs))[:30_000]
    assert small.is_reachable(chain.batch_fk(q[::50], "gcp")).all()
    far = np.tile(np.eye(4), (3, 1, 1))
    far[:, :3, 3] = [[0, 3.0, 1.0], [0, 0.2, 0.1], [2.0, 0, 1.5]]
    assert not small.is_reachable(far).any()
    assert np.all(small.score(far) == 0)
    s = small.score(chain.batch_fk(q[:200], "gcp"))
    assert np.all((s > 0) & (s <= 1))


def test_cell_of_a_pose_contains_the_pose(maps):
    m, _ = maps
    rng = np.random.default_rng(0)
    T = np.tile(np.eye(4), (50, 1, 1))
    T[:, :3, 3] = m.origin + rng.uniform(0, 1, (50, 3)) * m.shape[:3] * m.position_resolution
    ids = m.cell_ids(T)
    cell = np.stack(np.unravel_index(ids, tuple(m.shape)), axis=1)
    lo = m.origin + cell[:, :3] * m.position_resolution
    assert np.all((T[:, :3, 3] >= lo - 1e-12) & (T[:, :3, 3] < lo + m.position_resolution + 1e-12))


def test_euler_xyz_inverts_the_extrinsic_product():
    rng = np.random.default_rng(1)
    e = rng.uniform([-np.pi, -np.pi / 2 + 1e-3, -np.pi], [np.pi, np.pi / 2 - 1e-3, np.pi], (100, 3))
    c, s = np.cos(e), np.sin(e)
    R = []
    for (cr, cp, cy), (sr, sp, sy) in zip(c, s):
        Rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
        Ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
        Rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
        R.append(Rz @ Ry @ Rx)
    np.testing.assert_allclose(reach.euler_xyz(np.array(R)), e, atol=1e-9)


def test_slice_fraction_is_a_fraction_and_peaks_near_the_arm(robot, maps):
    _, m = maps
    z = 1.05
    frac, xs, ys = m.slice_fraction(z)
    assert frac.shape == (len(xs), len(ys)) and np.all((frac >= 0) & (frac <= 1))
    assert frac.sum() > 0
    # Every hit cell lies within reach: the shoulder turns with the hip on a 0.235 m circle
    # around the hip axis (0, 0.158); shoulder to GCP is at most 0.31 + 0.24 + 0.10 m plus
    # the 20 and 7.5 mm offsets; a cell centre may be half a diagonal (35 mm) off.
    ii, jj = np.nonzero(frac)
    assert np.all(np.hypot(xs[ii], ys[jj] - 0.158) < 0.235 + 0.6775 + 0.0354)
    with pytest.raises(ValueError, match="z"):
        m.slice_fraction(10.0)


def test_save_load_round_trip_and_bad_input(tmp_path, robot, maps):
    m, _ = maps
    path = m.save(tmp_path / "map.npz")
    assert os.listdir(tmp_path) == ["map.npz"]  # no temporary file left behind
    back = ReachabilityMap.load(path)
    for field in ("keys", "counts", "origin", "shape"):
        assert np.array_equal(getattr(back, field), getattr(m, field))
    assert (back.frame, back.chain, back.joint_samples, back.seed) == (m.frame, m.chain, m.joint_samples, m.seed)
    with pytest.raises(ValueError, match="path"):
        m.save(tmp_path / "map.json")
    np.savez(tmp_path / "other.npz", a=1)
    with pytest.raises(ValueError, match="path"):
        ReachabilityMap.load(tmp_path / "other.npz")
    with pytest.raises(ValueError, match="samples"):
        ReachabilityMap.build(robot, joint_samples=0)
    with pytest.raises(ValueError, match="resolution"):
        ReachabilityMap.build(robot, joint_samples=10, resolution=(0.05, 0))
    with pytest.raises(ValueError, match="poses"):
        m.is_reachable(np.eye(3))


# --- the map folded over the hip yaw ---------------------------------------------------------

from matgrasp.robot import FoldedReachabilityMap


@pytest.fixture(scope="module")
def folded(robot):
    return (FoldedReachabilityMap.build(robot, joint_samples=30_000, seed=4),
            FoldedReachabilityMap.build(robot, joint_samples=70_000, seed=4))


def test_folded_map_holds_its_samples_at_every_yaw(robot, folded):
    small, _ = folded
    chain = robot.chain("torso_right_arm")
    rng = np.random.default_rng(4)
    q = rng.uniform(chain.lower_limits, chain.upper_limits, (reach._STREAM_CHUNK, chain.num_dofs))[:30_000:30]
    assert small.is_reachable(chain.batch_fk(q, "gcp")).all()
    # The hip yaw turns the whole arm about a vertical axis: the same arm joints at any
    # other yaw within the limits are reachable too (the fold is exact, not a guess).
    for yaw in (chain.lower_limits[0], 0.0, chain.upper_limits[0]):
        q2 = q.copy()
        q2[:, 0] = yaw
        assert small.is_reachable(chain.batch_fk(q2, "gcp")).all(), yaw
    far = np.tile(np.eye(4), (2, 1, 1))
    far[:, :3, 3] = [[0, 3.0, 1.0], [0, 0.2, 0.1]]
    assert not small.is_reachable(far).any()


def test_folded_map_of_fewer_samples_is_a_subset(folded):
    small, big = folded
    assert np.all(np.isin(small.keys, big.keys))
    rows = np.searchsorted(big.keys, small.keys)
    assert np.all(small.sectors & ~big.sectors[rows] == 0)
    assert np.all(small.counts <= big.counts[rows])
    # ... and it answers yes on a superset of poses.
    rng = np.random.default_rng(9)
    T = np.tile(np.eye(4), (5000, 1, 1))
    T[:, :3, 3] = rng.uniform([-0.5, -0.5, 0.8], [0.9, 1.0, 1.6], (5000, 3))
    a, b = small.is_reachable(T), big.is_reachable(T)
    assert np.all(b[a]) and b.sum() >= a.sum()


def test_folded_map_save_load_and_bad_chain(tmp_path, robot, folded):
    m, _ = folded
    back = FoldedReachabilityMap.load(m.save(tmp_path / "folded.npz"))
    for field in ("keys", "sectors", "counts", "origin", "shape", "axis_xy", "yaw_limits"):
        assert np.array_equal(getattr(back, field), getattr(m, field))
    with pytest.raises(ValueError, match="path"):
        ReachabilityMap.load(tmp_path / "folded.npz")
    with pytest.raises(ValueError, match="chain"):
        FoldedReachabilityMap.build(robot, chain="head", frame="left_camera_optical", joint_samples=100)
    frac, xs, ys = m.slice_fraction(1.05)
    assert frac.shape == (len(xs), len(ys)) and 0 < frac.max() <= 1


def _rotations(e):
    """(N, 3, 3) Rz(yaw) Ry(pitch) Rx(roll) of (N, 3) extrinsic XYZ angles (euler_xyz's inverse)."""
    (cr, cp, cy), (sr, sp, sy) = np.cos(e).T, np.sin(e).T
    one, zero = np.ones(len(e)), np.zeros(len(e))
    Rx = np.stack([one, zero, zero, zero, cr, -sr, zero, sr, cr], 1).reshape(-1, 3, 3)
    Ry = np.stack([cp, zero, sp, zero, one, zero, -sp, zero, cp], 1).reshape(-1, 3, 3)
    Rz = np.stack([cy, -sy, zero, sy, cy, zero, zero, zero, one], 1).reshape(-1, 3, 3)
    return Rz @ Ry @ Rx


def test_folded_neighbours_accept_every_pose_within_half_a_cell_of_a_sample(robot, folded):
    # A pose whose canonical coordinates (rho, z, roll, pitch, yaw) lie less than half a cell
    # from a sampled pose's, at the same azimuth, has the sample's cell among the 32 cells
    # around its point; its own cell is often another one, which the plain query misses.
    small, _ = folded
    chain = robot.chain("torso_right_arm")
    rng = np.random.default_rng(4)
    q = rng.uniform(chain.lower_limits, chain.upper_limits, (reach._STREAM_CHUNK, chain.num_dofs))[:30_000:10]
    T = chain.batch_fk(q, "gcp")
    d = T[:, :2, 3] - small.axis_xy
    rho, phi = np.hypot(d[:, 0], d[:, 1]), np.arctan2(d[:, 1], d[:, 0])
    c, s = np.cos(phi), np.sin(phi)
    Rz_phi = _rotations(np.stack([0 * phi, 0 * phi, phi], 1))
    e = reach.euler_xyz(np.transpose(Rz_phi, (0, 2, 1)) @ T[:, :3, :3])
    keep = np.abs(e[:, 1]) < np.pi / 2 - 0.2          # away from the Euler angles' gimbal lock
    r, a = small.position_resolution, small.orientation_resolution
    shift = rng.uniform(-0.45, 0.45, (len(T), 5)) * np.r_[r, r, a, a, a]
    rho2, z2, e2 = rho + shift[:, 0], T[:, 2, 3] + shift[:, 1], e + shift[:, 2:]
    keep &= rho2 > 0
    T2 = np.tile(np.eye(4), (len(T), 1, 1))
    T2[:, 0, 3], T2[:, 1, 3] = small.axis_xy[0] + rho2 * c, small.axis_xy[1] + rho2 * s
    T2[:, 2, 3] = z2
    T2[:, :3, :3] = Rz_phi @ _rotations(e2)
    T2 = T2[keep]
    grown, plain = small.is_reachable(T2, neighbours=True), small.is_reachable(T2)
    assert grown.all()
    assert plain.mean() < 0.9                        # the own cell alone misses many of them
    # ... and it accepts everything the plain query does, on any poses.
    far = np.tile(np.eye(4), (4000, 1, 1))
    far[:, :3, 3] = rng.uniform([-0.5, -0.5, 0.8], [0.9, 1.0, 1.6], (4000, 3))
    far[:, :3, :3] = _rotations(rng.uniform(-np.pi, np.pi, (4000, 3)))
    p, g = small.is_reachable(far), small.is_reachable(far, neighbours=True)
    assert np.all(g[p]) and g.sum() > p.sum()


def test_folded_lookup_agrees_with_the_maps_own_cells_and_refuses_a_bad_table(robot, folded):
    # the C++ lookup against the numpy cell ids and azimuth window the map is built with
    # (_rows, _window), on sampled poses (reachable) and random ones near the table
    small, _ = folded
    chain = robot.chain("torso_right_arm")
    rng = np.random.default_rng(9)
    T = chain.batch_fk(rng.uniform(chain.lower_limits, chain.upper_limits, (3000, chain.num_dofs)), "gcp")
    far = np.tile(np.eye(4), (3000, 1, 1))
    far[:, :3, 3] = rng.uniform([-0.5, -0.5, 0.8], [0.9, 1.0, 1.6], (3000, 3))
    far[:, :3, :3] = _rotations(rng.uniform(-np.pi, np.pi, (3000, 3)))
    P = np.concatenate([T, far])
    rows, phi = small._rows(P)
    expected = (rows >= 0) & (small.sectors[np.maximum(rows, 0)] & small._window(phi) != 0)
    got = small.is_reachable(P)
    assert np.array_equal(got, expected) and 0 < got.sum() < len(P)
    # a cell table naming a row past the sector masks is refused, not read out of bounds
    from matgrasp import _core
    table = small._row_table().copy()
    table[table >= 0] = len(small.sectors)
    with pytest.raises(ValueError, match="row past the sector masks"):
        _core._folded_map_reachable(P, small.axis_xy.tolist(), small.yaw_limits.tolist(), small.origin.tolist(),
                                    small.position_resolution, small.orientation_resolution,
                                    small.shape.astype(np.int64).tolist(), table, small.sectors, True)
    with pytest.raises(ValueError, match="cell table has"):
        _core._folded_map_reachable(P, small.axis_xy.tolist(), small.yaw_limits.tolist(), small.origin.tolist(),
                                    small.position_resolution, small.orientation_resolution,
                                    small.shape.astype(np.int64).tolist(), table[:-1], small.sectors, False)
