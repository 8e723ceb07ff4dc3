"""Grasp selection: grasps made reachable by construction are selected with IK solutions and
pre-grasp poses that FK confirms; unreachable, non-force-closure and map-rejected grasps are
dropped with their reason; the rest are ranked by epsilon."""

import time

import numpy as np
import pytest

pytest.importorskip("pinocchio")

import matgrasp
from matgrasp.robot import ReachabilityMap, load_robot, select_grasps, solve_ik, standard_scene


@pytest.fixture(scope="module")
def robot():
    return load_robot()


def grasp_set(poses, approaches, epsilon, force_closure):
    g = len(poses)
    return matgrasp.GraspSet(
        poses=np.asarray(poses, float), joint_values=np.zeros((g, 8)), epsilon=np.asarray(epsilon, float),
        volume=np.zeros(g), force_closure=np.asarray(force_closure, bool), status=np.array(["force_closure"] * g),
        candidate=np.arange(g), targets=np.zeros((g, 3)), approaches=np.asarray(approaches, float),
        orientations=np.zeros((g, 3)), contact_offsets=np.zeros(g + 1, int), contact_points=np.zeros((0, 3)),
        contact_normals=np.zeros((0, 3)))


@pytest.fixture(scope="module")
def constructed(robot):
    """Six grasps of an object at a known pose: four from FK of random configurations
    (reachable by construction; kept where the pre-grasp 10 cm back is reachable too, which a
    configuration near the workspace's edge need not be), one 2 m away, one reachable but not
    force closure."""
    arm = robot.chain("torso_right_arm")
    scene = standard_scene()
    T_obj = scene.object_pose(yaw=0.3)
    keep = []
    for q in arm.random_q(40, seed=12):
        T, gcp = arm.fk(q, "hand_base"), arm.fk(q, "gcp")
        pre = T.copy()
        pre[:3, 3] -= 0.1 * gcp[:3, 2]
        if solve_ik(arm, pre, "hand_base", timeout=5.0, max_restarts=200, clock=time.thread_time).success:
            keep.append(q)
        if len(keep) == 5:
            break
    q = np.array(keep)
    hand_world = arm.batch_fk(q, "hand_base")
    gcp_z_world = arm.batch_fk(q, "gcp")[:, :3, 2]
    far = hand_world[0].copy()
    far[:3, 3] += [0, 2.0, 0]
    world = np.concatenate([hand_world[:4], far[None], hand_world[4:5]])
    approach_world = np.concatenate([gcp_z_world[:4], gcp_z_world[:1], gcp_z_world[4:5]])
    inv = np.linalg.inv(T_obj)
    poses = inv @ world
    approaches = approach_world @ inv[:3, :3].T
    gs = grasp_set(poses, approaches, epsilon=[0.05, 0.2, 0.1, 0.2, 0.3, 0.4],
                   force_closure=[True, True, True, True, True, False])
    return gs, T_obj, world, approach_world


def test_reachable_grasps_are_selected_with_confirmed_solutions(robot, constructed):
    gs, T_obj, world, approach_world = constructed
    arm = robot.chain("torso_right_arm")
    sel = select_grasps(gs, T_obj, robot, collision=False, ik_restarts=200, ik_timeout=1.0)
    assert sorted(sel.index.tolist()) == [0, 1, 2, 3]
    assert sel.reasons[4] == "ik_failed" and sel.reasons[5] == "not_force_closure"
    assert sel.dropped() == {"ik_failed": 1, "not_force_closure": 1}
    # Ranked by epsilon; the tie (0.2, 0.2) by the joint-limit margin.
    assert sel.index[-1] == 0 and sel.index[0] in (1, 3) and sel.index[2] == 2
    tie = sel.joint_limit_margin[:2]
    assert tie[0] >= tie[1]
    for k, g in enumerate(sel.index):
        np.testing.assert_allclose(sel.poses[k], world[g], atol=1e-9)  # object_pose @ grasp pose
        T = arm.fk(sel.q[k], "hand_base")
        np.testing.assert_allclose(T[:3, 3], world[g][:3, 3], atol=1e-5)
        pre = world[g].copy()
        pre[:3, 3] -= 0.1 * approach_world[g]
        np.testing.assert_allclose(sel.pregrasp_poses[k], pre, atol=1e-9)
        np.testing.assert_allclose(arm.fk(sel.pregrasp_q[k], "hand_base")[:3, 3], pre[:3, 3], atol=1e-5)
        assert arm.within_limits(sel.q[k]) and arm.within_limits(sel.pregrasp_q[k])
        assert 0 <= sel.joint_limit_margin[k] <= 0.5 and sel.manipulability[k] > 0


def test_the_map_drops_grasps_whose_cell_is_empty(robot, constructed):
    gs, T_obj, world, _ = constructed
    rmap = ReachabilityMap.build(robot, samples=20_000, seed=1)
    sel = select_grasps(gs, T_obj, robot, reachability=rmap, ik=False)
    arm = robot.chain("torso_right_arm")
    hand_to_gcp = np.linalg.inv(arm.fk(np.zeros(8), "hand_base")) @ arm.fk(np.zeros(8), "gcp")
    in_map = rmap.is_reachable(world @ hand_to_gcp)
    for g in range(5):
        assert (sel.reasons[g] == "selected") == bool(in_map[g])
        if not in_map[g]:
            assert sel.reasons[g] == "unreachable_map"
    assert sel.reasons[4] == "unreachable_map"  # 2 m away: outside the grid
    assert np.all(np.isnan(sel.q))  # nothing confirmed without IK


def test_planned_bottle_on_the_standard_table(robot):
    scene = standard_scene()
    mesh = matgrasp.load_mesh(matgrasp.resources.bundled_objects()["bottle"])
    gs = matgrasp.plan_grasps(mesh, seed=0, max_seeds=8)
    T_obj = scene.object_pose()
    sel = select_grasps(gs, T_obj, robot, object_mesh=mesh, ik_restarts=5)
    assert len(sel) > 0
    assert np.all(np.diff(sel.epsilon) <= 0)
    arm = robot.chain("torso_right_arm")
    checker = scene.collision_checker(arm, object_mesh=mesh, object_pose=T_obj)
    for k in range(len(sel)):
        assert not checker.in_collision(sel.q[k]) and not checker.in_collision(sel.pregrasp_q[k])
        # The pre-grasp is 10 cm farther from the object along the approach.
        back = sel.poses[k][:3, 3] - sel.pregrasp_poses[k][:3, 3]
        assert np.linalg.norm(back) == pytest.approx(0.1, abs=1e-9)
    counts = sel.dropped()
    assert sum(counts.values()) + len(sel) == len(gs)
    assert set(counts) <= {"not_force_closure", "ik_failed", "collision", "pregrasp_unreachable"}


def test_bad_input(robot, constructed):
    gs, T_obj, _, _ = constructed
    with pytest.raises(ValueError, match="object_pose"):
        select_grasps(gs, np.eye(3), robot)
    with pytest.raises(ValueError, match="pregrasp_distance"):
        select_grasps(gs, T_obj, robot, pregrasp_distance=-1)
    rmap = ReachabilityMap.build(robot, chain="right_arm", samples=1000, bounds=([-1, -1, 0], [1, 1, 2]))
    with pytest.raises(ValueError, match="reachability"):
        select_grasps(gs, T_obj, robot, reachability=rmap)


def test_folded_map_and_determinism(robot, constructed):
    from matgrasp.robot import FoldedReachabilityMap
    gs, T_obj, world, _ = constructed
    fmap = FoldedReachabilityMap.build(robot, samples=20_000, seed=1, resolution=(0.05, 0.4))
    sel = select_grasps(gs, T_obj, robot, reachability=fmap, ik=False)
    arm = robot.chain("torso_right_arm")
    hand_to_gcp = np.linalg.inv(arm.fk(np.zeros(8), "hand_base")) @ arm.fk(np.zeros(8), "gcp")
    in_map = fmap.is_reachable(world @ hand_to_gcp)
    assert [r == "selected" for r in sel.reasons[:5]] == in_map[:5].tolist()
    # Restart-bounded IK with seeded restarts: the same call gives the same answer.
    a = select_grasps(gs, T_obj, robot, collision=False, ik_restarts=30)
    b = select_grasps(gs, T_obj, robot, collision=False, ik_restarts=30)
    assert np.array_equal(a.index, b.index) and np.array_equal(a.q, b.q) and list(a.reasons) == list(b.reasons)


def test_shorter_pregrasp_where_the_first_is_out_of_reach(robot, constructed):
    # 1.5 m back along the approach no pre-grasp is reachable; with 0.1 m offered next each
    # selected grasp gets it, the first distance tried per grasp that is reachable
    gs, T_obj, world, approach_world = constructed
    arm = robot.chain("torso_right_arm")
    none = select_grasps(gs, T_obj, robot, collision=False, ik_restarts=50, pregrasp_distance=1.5)
    assert len(none) == 0 and none.dropped()["pregrasp_unreachable"] == 4
    sel = select_grasps(gs, T_obj, robot, collision=False, ik_restarts=200, ik_timeout=1.0,
                        pregrasp_distance=(1.5, 0.1))
    assert sorted(sel.index.tolist()) == [0, 1, 2, 3]
    for k, g in enumerate(sel.index):
        back = sel.poses[k][:3, 3] - sel.pregrasp_poses[k][:3, 3]
        np.testing.assert_allclose(back, 0.1 * approach_world[g], atol=1e-9)
        np.testing.assert_allclose(arm.fk(sel.pregrasp_q[k], "hand_base")[:3, 3], sel.pregrasp_poses[k][:3, 3],
                                   atol=1e-5)
    with pytest.raises(ValueError, match="pregrasp_distance"):
        select_grasps(gs, T_obj, robot, pregrasp_distance=(0.1, float("nan")))
    with pytest.raises(ValueError, match="pregrasp_distance"):
        select_grasps(gs, T_obj, robot, pregrasp_distance=())


def test_execution_falls_back_to_a_shorter_pregrasp_only_without_a_grasp(robot, constructed):
    from matgrasp.execution import ExecutionOptions
    from matgrasp.execution.sequence import select_for_execution
    gs, T_obj, _, _ = constructed
    usual = select_for_execution(gs, T_obj, robot, ExecutionOptions())
    assert len(usual) == 4 and usual.info["pregrasp_distance"] == [0.10]
    far = select_for_execution(gs, T_obj, robot, ExecutionOptions(pregrasp_distance=1.5, pregrasp_fallbacks=(0.1,)))
    assert sorted(far.index.tolist()) == [0, 1, 2, 3] and far.info["pregrasp_distance"] == [0.1]
    with pytest.raises(ValueError, match="pregrasp_fallbacks"):
        ExecutionOptions(pregrasp_fallbacks=(0.2,))
