"""Inverse kinematics: poses made by FK are solved within tolerance and limits; poses out of
reach are refused; the batched solver and its rotation log agree with Pinocchio."""

import numpy as np
import pytest

pin = pytest.importorskip("pinocchio")

from matgrasp.robot import load_robot, solve_ik, solve_ik_batch, solve_ik_dls, standard_scene
from matgrasp.robot.ik import batch_log3, pose_errors


@pytest.fixture(scope="module")
def arm():
    return load_robot().chain("torso_right_arm")


def test_fk_poses_are_solved_within_tolerance_and_limits(arm):
    q_true = arm.random_q(30, seed=21)
    targets = arm.batch_fk(q_true, "gcp")
    for T in targets:
        r = arm.ik(T, frame="gcp", timeout=0.05)
        assert r.success, r
        assert r.position_error <= 1e-5 and r.orientation_error <= 1e-5
        assert arm.within_limits(r.q)
        ep, eo = pose_errors(arm.batch_fk(r.q[None], "gcp"), T[None])
        assert ep[0] <= 1e-5 and eo[0] <= 1e-5


def test_robot_level_ik_and_the_head_chain():
    robot = load_robot()
    head = robot.chain("head")
    T = head.fk(head.random_q(1, seed=3)[0], "left_camera_optical")
    r = robot.ik(T, chain="head", frame="left_camera_optical", timeout=0.05)
    assert r.success and len(r.q) == 7
    np.testing.assert_allclose(head.fk(r.q, "left_camera_optical")[:3, 3], T[:3, 3], atol=1e-5)


def test_other_frames_and_a_start_near_the_answer(arm):
    q_true = arm.random_q(1, seed=4)[0]
    T = arm.fk(q_true, "hand_base")
    r = solve_ik(arm, T, frame="hand_base", q0=q_true + 0.05)
    assert r.success and r.restarts == 0 and r.iterations < 20
    # The plain DLS baseline solves it too from that close start.
    assert solve_ik_dls(arm, T, frame="hand_base", q0=q_true + 0.05, timeout=0.05).success


def test_out_of_reach_pose_is_refused(arm):
    T = np.eye(4)
    T[:3, 3] = [0.0, 2.5, 1.2]  # 2.4 m ahead of a 0.65 m arm
    r = arm.ik(T, timeout=0.01)
    assert not r.success and r.reason == "not_converged"
    assert r.position_error > 1.5
    assert arm.within_limits(r.q)
    b = solve_ik_batch(arm, T[None], max_iterations=100)
    assert not b.success[0] and b.position_error[0] > 1.5


def test_solution_avoids_the_table_when_asked(arm):
    scene = standard_scene()
    checker = scene.collision_checker(arm)
    # A reachable pose 5 cm above the table top, palm down-ish: from FK of a configuration
    # that is collision-free, so a collision-free answer exists.
    rng = np.random.default_rng(2)
    while True:
        q = arm.random_q(1, seed=rng)[0]
        T = arm.fk(q, "gcp")
        if 0.6 < T[1, 3] < 0.9 and T[2, 3] > scene.table_top_height + 0.05 and not checker.in_collision(q):
            break
    r = arm.ik(T, collision=checker, timeout=0.1)
    assert r.success and not checker.in_collision(r.q)


def test_batch_solver_solves_fk_poses(arm):
    targets = arm.batch_fk(arm.random_q(300, seed=8), "gcp")
    b = solve_ik_batch(arm, targets)
    assert b.success.mean() >= 0.99
    assert np.all(b.position_error[b.success] <= 1e-5) and np.all(b.orientation_error[b.success] <= 1e-5)
    assert np.all(arm.within_limits(b.q))


def test_batch_log3_matches_pinocchio_including_near_pi():
    rng = np.random.default_rng(0)
    axes = rng.normal(size=(200, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    angles = np.concatenate([rng.uniform(0, np.pi, 194), [0.0, 1e-9, np.pi - 1e-6, np.pi - 1e-9, np.pi, 1e-5]])
    R = np.stack([pin.exp3(a * w) for a, w in zip(angles, axes)])
    w = batch_log3(R)
    np.testing.assert_allclose(np.linalg.norm(w, axis=1), angles, atol=1e-6)
    # exp(log(R)) == R, also where the axis sign is ambiguous (angle pi).
    np.testing.assert_allclose(np.stack([pin.exp3(v) for v in w]), R, atol=1e-6)


def test_bad_targets_raise(arm):
    with pytest.raises(ValueError, match="target"):
        arm.ik(np.eye(3))
    skew = np.eye(4)
    skew[0, 1] = 0.5
    with pytest.raises(ValueError, match="target"):
        arm.ik(skew)
    with pytest.raises(ValueError, match="timeout"):
        arm.ik(np.eye(4), timeout=0)
    with pytest.raises(TypeError, match="restarts"):       # not an IKOptions field: named, not ignored
        arm.ik(np.eye(4), restarts=False)
    with pytest.raises(ValueError, match="targets"):
        solve_ik_batch(arm, np.eye(4))


def test_native_loop_gives_the_python_loops_answers(arm):
    # The C++ loop is the Python loop moved (the same starts, tests and step): on reachable and
    # unreachable poses alike, the same outcome, iterations and restarts, and joint values equal
    # to rounding (the two solve the same 6 x 6 systems with different LU codes).
    from matgrasp.robot.ik import IKOptions
    rng = np.random.default_rng(11)
    targets = arm.batch_fk(arm.random_q(60, seed=12), "gcp")
    targets[1::2, :3, 3] += rng.normal(0, 0.3, (30, 3))   # half moved off: many out of reach
    o = IKOptions(max_restarts=10, timeout=10.0)          # restarts bound the work, not the clock
    outcomes = set()
    for i, T in enumerate(targets):
        a = solve_ik(arm, T, options=o, seed=i)
        b = solve_ik(arm, T, options=o, seed=i, native=False)
        assert (a.success, a.iterations, a.restarts, a.reason) == (b.success, b.iterations, b.restarts, b.reason)
        np.testing.assert_allclose(a.q, b.q, atol=1e-9)
        assert a.position_error == pytest.approx(b.position_error, abs=1e-9)
        outcomes.add(a.success)
    assert outcomes == {True, False}


def test_native_loop_with_collisions_and_other_clocks(arm):
    scene = standard_scene()
    checker = scene.collision_checker(arm)
    T = arm.fk(arm.random_q(1, seed=5)[0], "gcp")
    calls = []

    def rejecting(q):
        calls.append(q.copy())
        return True
    r = solve_ik(arm, T, collision=type("C", (), {"in_collision": staticmethod(rejecting)})(), max_restarts=4,
                 timeout=10.0)
    assert not r.success and r.reason == "collision" and r.restarts == 4
    assert len(calls) >= 1 and all(arm.within_limits(q) for q in calls)
    # a checker's error reaches the caller as itself
    def broken(q):
        raise RuntimeError("checker failed")
    with pytest.raises(RuntimeError, match="checker failed"):
        solve_ik(arm, T, collision=type("C", (), {"in_collision": staticmethod(broken)})())
    # a clock of the caller's own runs the Python loop, with the same answer
    import time
    a = solve_ik(arm, T, collision=checker, seed=3, timeout=10.0, max_restarts=20)
    b = solve_ik(arm, T, collision=checker, seed=3, timeout=10.0, max_restarts=20, clock=lambda: time.thread_time())
    assert (a.success, a.restarts, a.iterations) == (b.success, b.restarts, b.iterations)
    np.testing.assert_allclose(a.q, b.q, atol=1e-9)
