"""Grasp selection: grasps made reachable by construction are selected with IK solutions and
pre-grasp poses that FK confirms; unreachable, non-force-closure and map-rejected grasps are
dropped with their reason; the rest are ranked by epsilon. The map step is checked against a
stand-in map whose verdict the test sets, and real maps by what holds whatever they sample: a
grasp outside the map's grid is dropped, and what is kept is confirmed by FK."""

import time

import numpy as np
import pytest

pytest.importorskip("pinocchio")

import matgrasp
from matgrasp.robot.selection import SELECTION_IK
from matgrasp.robot import IKOptions, ReachabilityMap, load_robot, select_grasps, solve_ik, standard_scene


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
def construction(robot):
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
    gcp_world = arm.batch_fk(q, "gcp")
    gcp_world = np.concatenate([gcp_world[:4], gcp_world[:1], gcp_world[4:5]])
    gcp_world[4, :3, 3] += [0, 2.0, 0]
    return gs, T_obj, world, approach_world, gcp_world


@pytest.fixture(scope="module")
def constructed(construction):
    return construction[:4]


@pytest.fixture(scope="module")
def gcp_world(construction):
    """(6, 4, 4) the GCP of each constructed grasp in the robot frame, from FK of the
    configuration it was made from (the far grasp: grasp 0's moved 2 m along y), not from the
    selection's hand-to-GCP offset."""
    return construction[4]


def test_reachable_grasps_are_selected_with_confirmed_solutions(robot, constructed):
    gs, T_obj, world, approach_world = constructed
    arm = robot.chain("torso_right_arm")
    sel = select_grasps(gs, T_obj, robot, collision=False, ik=IKOptions(max_restarts=200, timeout=1.0))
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


class ScriptedMap:
    """A stand-in reachability map whose verdict the test chooses: it answers "reachable" for
    the poses it was told to (each query must match one of ``known`` (name -> (4, 4)) to
    1e-9, else the selection asked about a pose it should not have) and records the names
    it was asked about."""

    def __init__(self, chain, frame, known, reachable):
        self.chain, self.frame, self.known, self.reachable = chain, frame, known, set(reachable)
        self.asked = []

    def is_reachable(self, poses):
        out = []
        for T in np.asarray(poses).reshape(-1, 4, 4):
            names = [n for n, K in self.known.items() if np.allclose(T, K, rtol=0, atol=1e-9)]
            assert len(names) == 1, f"queried a pose that is none of the grasps:\n{T}"
            self.asked.append(names[0])
            out.append(names[0] in self.reachable)
        return np.array(out)


def test_the_map_is_asked_about_the_gcp_pose_and_its_verdict_kept(robot, constructed, gcp_world):
    gs, T_obj, world, _ = constructed
    fake = ScriptedMap("torso_right_arm", "gcp", dict(enumerate(gcp_world)), reachable={1, 3})
    sel = select_grasps(gs, T_obj, robot, reachability=fake, ik=None)
    # Only force-closure grasps are asked about (5 is not), each once, at its GCP.
    assert sorted(fake.asked) == [0, 1, 2, 3, 4]
    assert list(sel.reasons) == ["unreachable_map", "selected", "unreachable_map", "selected", "unreachable_map",
                                 "not_force_closure"]
    assert sorted(sel.index.tolist()) == [1, 3]
    assert np.all(np.isnan(sel.q))  # nothing confirmed without IK
    # A map of the hand base frame is asked about the hand base pose.
    fake = ScriptedMap("torso_right_arm", "hand_base", dict(enumerate(world)), reachable={0, 2, 4})
    sel = select_grasps(gs, T_obj, robot, reachability=fake, ik=None)
    assert sorted(fake.asked) == [0, 1, 2, 3, 4]
    assert sorted(sel.index.tolist()) == [0, 2, 4]


def assert_confirmed_by_fk(arm, sel, world, approach_world, distance=0.1):
    """Every kept grasp and its pre-grasp: FK of the joint vector the selection returns puts
    the hand base at the target to within the selection IK's own tolerances, within the joint
    limits."""
    pos_tol, ori_tol = SELECTION_IK.position_tolerance, SELECTION_IK.orientation_tolerance
    for k, g in enumerate(sel.index):
        pre = world[g].copy()
        pre[:3, 3] -= distance * approach_world[g]
        for q, target in ((sel.q[k], world[g]), (sel.pregrasp_q[k], pre)):
            T = arm.fk(q, "hand_base")
            assert np.linalg.norm(T[:3, 3] - target[:3, 3]) <= pos_tol * (1 + 1e-9)
            R = T[:3, :3].T @ target[:3, :3]
            # the rotation angle from the skew part (accurate at small angles, unlike acos)
            angle = np.arcsin(min(np.linalg.norm([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]]) / 2, 1.0))
            assert angle <= ori_tol * (1 + 1e-6)
            assert arm.within_limits(q)


def test_with_a_real_map_what_is_kept_is_confirmed_and_the_far_grasp_dropped(robot, constructed, gcp_world):
    gs, T_obj, world, approach_world = constructed
    arm = robot.chain("torso_right_arm")
    rmap = ReachabilityMap.build(robot, joint_samples=200_000, seed=1, resolution=(0.05, 0.4))
    sel = select_grasps(gs, T_obj, robot, reachability=rmap, collision=False, ik=IKOptions(max_restarts=200, timeout=1.0))
    # The grasp 2 m away lies outside the map's position grid, so no cell can hold it.
    far = gcp_world[4, :3, 3]
    upper = rmap.origin + rmap.shape[:3] * rmap.position_resolution
    assert np.any((far < rmap.origin) | (far >= upper))
    assert sel.reasons[4] == "unreachable_map" and sel.reasons[5] == "not_force_closure"
    # Grasps 0-3 are reachable (made by FK; IK finds them, the first test): the map may pass
    # or miss each (a sampled map leaves cells empty), but IK never fails one it passes.
    assert set(sel.reasons[:4]) <= {"selected", "unreachable_map"}
    assert len(sel) >= 1  # measured: this map passes 1 of the 4 (grasp 0), so the check below has work
    assert_confirmed_by_fk(arm, sel, world, approach_world)


def test_planned_bottle_on_the_standard_table(robot):
    scene = standard_scene()
    mesh = matgrasp.load_mesh(matgrasp.resources.bundled_objects()["bottle"])
    gs = matgrasp.plan_grasps(mesh, seed=0, max_seeds=8)
    T_obj = scene.object_pose()
    sel = select_grasps(gs, T_obj, robot, object_mesh=mesh, ik=IKOptions(max_restarts=5, timeout=0.1))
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
    rmap = ReachabilityMap.build(robot, chain="right_arm", joint_samples=1000, bounds=([-1, -1, 0], [1, 1, 2]))
    with pytest.raises(ValueError, match="reachability"):
        select_grasps(gs, T_obj, robot, reachability=rmap)
    with pytest.raises(TypeError, match="ik_restarts"):       # a misspelt option is named, not ignored
        select_grasps(gs, T_obj, robot, ik_restarts=5)
    with pytest.raises(ValueError, match="max_restarts"):
        select_grasps(gs, T_obj, robot, ik=IKOptions(max_restarts=-1))


def test_folded_map_and_determinism(robot, constructed, gcp_world):
    from matgrasp.robot import FoldedReachabilityMap
    gs, T_obj, world, approach_world = constructed
    arm = robot.chain("torso_right_arm")
    fmap = FoldedReachabilityMap.build(robot, joint_samples=20_000, seed=1, resolution=(0.05, 0.4))
    sel = select_grasps(gs, T_obj, robot, reachability=fmap, collision=False, ik=IKOptions(max_restarts=200, timeout=1.0))
    # 2 m away is beyond the map's reach from the yaw axis (its rho grid), whatever the yaw.
    far = gcp_world[4, :3, 3]
    rho = np.hypot(*(far[:2] - fmap.axis_xy))
    assert rho >= fmap.origin[0] + fmap.shape[0] * fmap.position_resolution
    assert sel.reasons[4] == "unreachable_map"
    assert set(sel.reasons[:4]) <= {"selected", "unreachable_map"}
    assert len(sel) >= 1  # measured: the folded map passes 1 of the 4 (grasp 2)
    assert_confirmed_by_fk(arm, sel, world, approach_world)
    # Restart-bounded IK with seeded restarts: the same call gives the same answer.
    a = select_grasps(gs, T_obj, robot, collision=False, ik=IKOptions(max_restarts=30, timeout=0.1))
    b = select_grasps(gs, T_obj, robot, collision=False, ik=IKOptions(max_restarts=30, timeout=0.1))
    assert np.array_equal(a.index, b.index) and np.array_equal(a.q, b.q) and list(a.reasons) == list(b.reasons)


def test_shorter_pregrasp_where_the_first_is_out_of_reach(robot, constructed):
    # 1.5 m back along the approach no pre-grasp is reachable; with 0.1 m offered next each
    # selected grasp gets it, the first distance tried per grasp that is reachable
    gs, T_obj, world, approach_world = constructed
    arm = robot.chain("torso_right_arm")
    none = select_grasps(gs, T_obj, robot, collision=False, ik=IKOptions(max_restarts=50, timeout=0.1), pregrasp_distance=1.5)
    assert len(none) == 0 and none.dropped()["pregrasp_unreachable"] == 4
    sel = select_grasps(gs, T_obj, robot, collision=False, ik=IKOptions(max_restarts=200, timeout=1.0),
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


def test_approach_check_replaces_or_drops_the_pregrasp_joints(robot, constructed):
    """approach_check sees each grasp's joints and poses; what it returns becomes pregrasp_q,
    and None drops the grasp as approach_unreachable (every pre-grasp distance tried)."""
    gs, T_obj, world, approach_world = constructed
    seen = []

    def replace(q, q_pre, T_grasp, T_pre):
        seen.append((T_grasp.copy(), T_pre.copy()))
        return q_pre + 0.01

    sel = select_grasps(gs, T_obj, robot, collision=False, ik=IKOptions(max_restarts=200, timeout=1.0), approach_check=replace)
    assert sorted(sel.index.tolist()) == [0, 1, 2, 3] and len(seen) == 4
    arm = robot.chain("torso_right_arm")
    for k, g in enumerate(sel.index):
        # the replaced joints are 0.01 rad off the IK solution, which FK puts at the pre-grasp
        np.testing.assert_allclose(arm.fk(sel.pregrasp_q[k] - 0.01, "hand_base")[:3, 3],
                                   sel.pregrasp_poses[k][:3, 3], atol=1e-5)
    calls = []

    def refuse(q, q_pre, T_grasp, T_pre):
        calls.append(np.linalg.norm(T_grasp[:3, 3] - T_pre[:3, 3]))
        return None

    sel = select_grasps(gs, T_obj, robot, collision=False, ik=IKOptions(max_restarts=200, timeout=1.0),
                        pregrasp_distance=(0.1, 0.05), approach_check=refuse)
    assert len(sel) == 0 and sel.dropped() == {"approach_unreachable": 4, "ik_failed": 1, "not_force_closure": 1}
    # both distances asked for every grasp whose pre-grasp IK succeeded at both
    assert len(calls) >= 4 and set(np.round(calls, 6)) <= {0.1, 0.05}


def test_approach_check_may_name_the_reason(robot, constructed):
    gs, T_obj, world, approach_world = constructed
    sel = select_grasps(gs, T_obj, robot, collision=False, ik=IKOptions(max_restarts=200, timeout=1.0),
                        approach_check=lambda q, q_pre, T, P: "lift_unreachable")
    assert len(sel) == 0 and sel.dropped() == {"lift_unreachable": 4, "ik_failed": 1, "not_force_closure": 1}
