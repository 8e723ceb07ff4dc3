"""execute_grasp on the simulated ARMAR-IIIb: a known-good bottle grasp is executed with the
calibration error and visual servoing and lifts the bottle (ground truth); the same sequence
told a wrong object pose grasps thin air and nothing reports success."""

import numpy as np
import pytest

pytest.importorskip("mujoco", reason="the sim extra (mujoco) is not installed")
import matgrasp.sim  # noqa: E402,F401  the project's own module: imported plainly, never skipped
pytest.importorskip("pinocchio")
pytest.importorskip("cv2")

import matgrasp
from matgrasp.execution import ExecutionOptions, execute_grasp
from matgrasp.resources import bundled_objects
from matgrasp.robot import load_robot, select_grasps, standard_scene
from matgrasp.sim import sim_object
from matgrasp.sim.armar import DEFAULT_JOINT_OFFSET_STD, SimulatedArmar
from matgrasp.sim.monitor import HoldMonitor


@pytest.fixture(scope="module")
def bottle():
    mesh = matgrasp.load_mesh(bundled_objects()["bottle"])
    gs = matgrasp.plan_grasps(mesh, hand="armar3_right", seed=0)
    gs = gs.subset(gs.best(40))                  # a shorter grasp selection
    robot, scene = load_robot(), standard_scene()
    sim = SimulatedArmar(sim_object(mesh, "bottle"), scene=scene)
    selection = select_grasps(gs, sim.object_pose(), robot, scene=scene, object_mesh=mesh)
    assert len(selection) > 0
    return mesh, gs, robot, scene, selection


def run(bottle, moved_by=(0.0, 0.0, 0.0), servo=True, **options):
    mesh, gs, robot, scene, selection = bottle
    sim = SimulatedArmar(sim_object(mesh, "bottle", rgba=(0.95, 0.8, 0.1, 1)), scene=scene,
                         joint_offset_std=DEFAULT_JOINT_OFFSET_STD, seed=1)
    monitor = HoldMonitor(sim)
    told = sim.object_pose()
    if np.any(moved_by):
        # the bottle is really elsewhere on the table; execution is told the old pose
        real = told.copy()
        real[:3, 3] += moved_by
        sim.set_object_pose(real)
        sim.wait(0.3)
    stages = []

    def on_stage(stage):
        stages.append(stage)
        if stage == "close":
            monitor.grasped()

    rec = execute_grasp(sim, gs, told, robot, scene=scene, object_mesh=mesh, on_stage=on_stage,
                        selection=selection, options=ExecutionOptions(visual_servoing=servo, **options))
    return sim, monitor, rec, stages


def test_known_good_grasp_lifts_the_bottle(bottle):
    sim, monitor, rec, stages = run(bottle)
    assert rec.completed and rec.reason == "" and rec.grasp >= 0
    assert stages == ["calibrate", "pregrasp", "servo", "approach", "close", "hold"]
    assert rec.calibration["shown"] >= 4                          # the marker seen at most poses
    # the arm arrived before closing: a quarter of the 37 mrad hip_yaw lagged on the clown
    # after the fixed 0.3 s wait (the thumb may touch the bottle and stop the arm short)
    assert rec.arrival_error is not None and rec.arrival_error < 0.01
    truth = monitor.judge()
    assert truth.success, truth
    assert truth.rise > 0.09 and truth.slip < 0.02 and len(truth.contacts) >= 2
    assert rec.holding and len(rec.fingers_blocked) >= 2          # the driver's view agrees
    assert monitor.shake(truth).shake_held
    # robot time spent: ~8 s calibration, moves, closing, 1.5 s lift, 2 s hold; faster than
    # real time on 2 cores is a benchmark's business, here only the sequence's own length
    assert 12.0 < rec.total_sim_seconds < 30.0
    sim.close()


def test_grasp_at_thin_air_is_no_success(bottle):
    # the bottle stands 15 cm to the left of where execution is told: the hand closes on nothing
    sim, monitor, rec, _ = run(bottle, moved_by=(-0.15, 0.0, 0.0), servo=False)
    assert rec.completed
    truth = monitor.judge()
    assert not truth.success and truth.reason == "not_lifted"
    assert truth.rise < 0.01
    assert not rec.holding and len(rec.fingers_blocked) < 2      # the fingers closed on air
    sim.close()


def test_second_servo_at_the_grasp_pose(bottle):
    sim, monitor, rec, _ = run(bottle, servo_at_grasp=True)
    first = run(bottle)[2].servo_errors
    assert rec.completed and monitor.judge().success
    # the pre-grasp servo as before, then more measurements at the grasp, ending in tolerance
    assert rec.servo_errors[:len(first)] == pytest.approx(first, abs=1e-9)
    assert len(rec.servo_errors) > len(first) and rec.servo_errors[-1] < 0.005
    sim.close()


def test_bad_input_raises(bottle):
    mesh, gs, robot, scene, _ = bottle
    with pytest.raises(ValueError, match="object_pose"):
        execute_grasp(SimulatedArmar(), gs, np.eye(3), robot)
    with pytest.raises(ValueError, match="driver"):
        execute_grasp(object(), gs, np.eye(4), robot)
    with pytest.raises(ValueError, match="servo_threshold"):
        ExecutionOptions(servo_threshold=0)
