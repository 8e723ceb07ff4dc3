"""The arm's self-calibration on the wrist marker: the least squares recovers joint offsets
from marker positions (synthetic, and in the simulator from the head cameras), drops a wrong
observation, and CalibratedDriver shifts what a driver reports and is told by the offsets."""

import json

import numpy as np
import pytest

pytest.importorskip("pinocchio")

from matgrasp.execution.calibration import (CalibratedDriver, calibration_poses, estimate_joint_offsets,
                                            MARKER_FRAME, marker_model)
from matgrasp.robot import load_robot, standard_scene
from matgrasp.robot.driver import HandState, JointState, StereoImages
from matgrasp.resources import data_dir


@pytest.fixture(scope="module")
def chain():
    return load_robot().chain("torso_right_arm")


def _observed(chain, poses, offsets, noise, seed=0):
    rng = np.random.default_rng(seed)
    seen = np.array([chain.fk(q + offsets, MARKER_FRAME)[:3, 3] for q in poses])
    return seen + rng.normal(0.0, noise, seen.shape)


def test_offsets_recovered_from_marker_positions(chain):
    poses = calibration_poses(load_robot())
    truth = np.random.default_rng(3).normal(0.0, 0.03, chain.num_dofs)
    # offsets alone, the error this model describes exactly (link shifts: the test below)
    est = estimate_joint_offsets(chain, poses, _observed(chain, poses, truth, 0.0003), link_prior_std=0.0)
    err = est.offsets - truth
    # the six joints before the wrist move the marker by 10-60 cm per rad: within 3 of the
    # fit's own standard deviations (assumed 1 mm noise, 0.3 mm given) and 5 mrad
    assert np.all(np.abs(err[:6]) < np.minimum(3 * est.std[:6], 0.005) + 1e-4), (err, est.std)
    # the wrist joints hardly move the marker (7 cm off their axes): 3 sigma still holds
    assert np.all(np.abs(err) < 3 * est.std + 1e-4)
    assert est.used.all() and np.max(est.residuals) < 0.002
    # what it is for: the hand base where the model, corrected, says
    q = poses[0] + 0.1
    before = np.linalg.norm(chain.fk(q + truth, "hand_base")[:3, 3] - chain.fk(q, "hand_base")[:3, 3])
    after = np.linalg.norm(chain.fk(q + truth, "hand_base")[:3, 3] - chain.fk(q + est.offsets, "hand_base")[:3, 3])
    assert before > 0.005 and after < 0.001


def test_marker_model_is_the_chains_kinematics_and_its_jacobians(chain):
    path = chain.serial_path(MARKER_FRAME)
    q = chain.random_q(1, 3)[0]
    zero = np.zeros((len(path.placements) + 1, 3))
    m, Jq, Js = marker_model(path, q, zero)
    assert np.allclose(m, chain.fk(q, MARKER_FRAME)[:3, 3], atol=1e-12)
    assert np.allclose(Jq, chain.jacobian(q, MARKER_FRAME)[:3], atol=1e-12)
    # the shifts enter linearly: a finite difference is the Jacobian to rounding
    shifted = zero.copy()
    shifted[3, 1] = 1e-4
    assert np.allclose((marker_model(path, q, shifted)[0] - m) / 1e-4, Js[:, 10], atol=1e-9)


def test_link_shifts_are_not_taken_for_joint_offsets(chain):
    # joint origins 2 mm off (the simulator's REALISTIC_ERRORS): fitted with offsets alone,
    # the wrists the marker is 7 cm from turn to explain the shifts and the modelled hand is
    # turned more than it was; estimated beside the offsets, they leave it about half
    robot = load_robot()
    poses = calibration_poses(robot)
    path = chain.serial_path(MARKER_FRAME)
    angle = lambda R: np.degrees(np.arccos(np.clip((np.trace(R) - 1) / 2, -1, 1)))
    turned = {"shifts": [], "offsets alone": []}
    for seed in range(10):
        rng = np.random.default_rng(seed)
        truth = rng.normal(0.0, 0.03, chain.num_dofs)
        shifts = rng.normal(0.0, 0.002, (len(path.placements) + 1, 3))
        shifts[-1] = 0.0
        seen = np.array([marker_model(path, q + truth, shifts)[0] for q in poses])
        seen += rng.normal(0.0, 0.0003, seen.shape)
        q = poses[0] + 0.1
        true_hand = chain.fk(q + truth, "hand_base")[:3, :3]
        for key, link_prior_std in (("shifts", 0.004), ("offsets alone", 0.0)):
            est = estimate_joint_offsets(chain, poses, seen, link_prior_std=link_prior_std)
            turned[key].append(angle(true_hand.T @ chain.fk(q + est.offsets, "hand_base")[:3, :3]))
    # measured medians 1.5 and 3.5 deg
    assert np.median(turned["shifts"]) < 2.0 < 3.0 < np.median(turned["offsets alone"])


def test_a_wrong_observation_is_dropped(chain):
    poses = calibration_poses(load_robot())
    truth = np.random.default_rng(4).normal(0.0, 0.03, chain.num_dofs)
    seen = _observed(chain, poses, truth, 0.0003)
    seen[2] += (0.0, 0.05, 0.0)                          # another red blob, 5 cm off
    est = estimate_joint_offsets(chain, poses, seen)
    assert not est.used[2] and est.used.sum() == len(poses) - 1
    assert np.all(np.abs(est.offsets - truth)[:5] < 0.01)


def test_no_motion_no_offsets(chain):
    # the exact model: every offset within the noise of zero
    poses = calibration_poses(load_robot())
    est = estimate_joint_offsets(chain, poses, _observed(chain, poses, np.zeros(chain.num_dofs), 0.0))
    assert np.max(np.abs(est.offsets)) < 1e-6


def test_bad_input(chain):
    poses = calibration_poses(load_robot())
    with pytest.raises(ValueError, match="as many"):
        estimate_joint_offsets(chain, poses, np.zeros((2, 3)))
    with pytest.raises(ValueError, match="joint"):
        estimate_joint_offsets(chain, np.zeros((3, 2)), np.zeros((3, 3)))
    with pytest.raises(ValueError, match="not finite"):
        CalibratedDriver(_RecordingDriver(), {"hip_yaw": float("nan")})


def test_shipped_poses_keep_the_hand_high_over_the_table(chain):
    doc = json.loads((data_dir() / "robots" / "armar3b_calibration_poses.json").read_text())
    assert doc["joint_names"] == list(chain.joint_names)
    poses = np.array(doc["poses"])
    assert len(poses) >= 4 and chain.within_limits(poses).all()
    from matgrasp.execution.sweep import hand_points
    points = hand_points()
    top = standard_scene().table_top_height
    for q in poses:
        T = chain.fk(q, "hand_base")
        lowest = np.min(points @ T[:3, :3].T + T[:3, 3], axis=0)[2]
        assert lowest > top + 0.25 - 1e-6


class _RecordingDriver:
    """A fake driver: joints where they are told, a closed hand, no images."""

    def __init__(self):
        self.q = {"hip_yaw": 0.1, "right_elbow": -0.5, "neck_yaw": 0.0}
        self.commands = []

    def joint_names(self, chain):
        return tuple(self.q)

    def joint_state(self):
        return JointState(tuple(self.q), np.array(list(self.q.values())), np.zeros(len(self.q)), 0.0)

    def move_joints(self, targets, duration):
        self.commands.append(dict(targets))
        self.q.update(targets)

    def hand_dof_names(self):
        return ("thumb",)

    def command_hand(self, targets, max_effort):
        pass

    def hand_state(self):
        return HandState(("thumb",), np.zeros(1), np.zeros(1), 0.0)

    def stereo_images(self) -> StereoImages:
        raise RuntimeError("no cameras")

    def time(self):
        return 0.0

    def wait(self, seconds):
        pass


def test_calibrated_driver_shifts_states_and_commands():
    from matgrasp.robot.driver import ArmarDriver
    raw = _RecordingDriver()
    d = CalibratedDriver(raw, {"hip_yaw": 0.02, "right_elbow": -0.01})
    assert isinstance(d, ArmarDriver)
    s = d.joint_state()
    assert s.position("hip_yaw") == pytest.approx(0.12) and s.position("right_elbow") == pytest.approx(-0.51)
    assert s.position("neck_yaw") == 0.0                  # not calibrated: as reported
    d.move_joints({"hip_yaw": 0.3, "neck_yaw": 0.2}, 1.0)
    assert raw.commands[-1] == pytest.approx({"hip_yaw": 0.28, "neck_yaw": 0.2})
    assert d.joint_state().position("hip_yaw") == pytest.approx(0.3)   # arrives where it was told
    with pytest.raises(ValueError, match=r"camera_rotation: expected a finite rotation vector \(3,\)"):
        CalibratedDriver(raw, {}, camera_rotation=[0.0, 1.0])


def test_calibration_in_the_simulator_corrects_the_hand():
    pytest.importorskip("mujoco", reason="the sim extra (mujoco) is not installed")
    import matgrasp.sim  # noqa: F401
    pytest.importorskip("cv2")
    from matgrasp.execution.calibration import calibrate_arm
    from matgrasp.sim.armar import DEFAULT_JOINT_OFFSET_STD, SimulatedArmar
    robot = load_robot()
    chain = robot.chain("torso_right_arm")
    sim = SimulatedArmar(None, joint_offset_std=DEFAULT_JOINT_OFFSET_STD, seed=3, settle=0.0)
    # joint offsets alone, fitted by the model that describes exactly them
    cal = calibrate_arm(sim, robot, link_prior_std=0.0)
    truth = np.array([sim.joint_offsets[sim.body_joints.index(n)] for n in chain.joint_names])
    est = np.array([cal.offsets[n] for n in chain.joint_names])
    # seed 3 is the largest error of seeds 0-9 (4 cm): one view of the ball is partly hidden
    assert cal.shown == cal.poses and cal.skipped == 0 and cal.residual_rms < 0.003
    q = calibration_poses(robot)[0]
    true_hand = chain.fk(q + truth, "hand_base")
    # seed 3: the uncorrected model puts the hand 4 cm and several degrees off
    before = chain.fk(q, "hand_base")
    after = chain.fk(q + est, "hand_base")
    assert np.linalg.norm(before[:3, 3] - true_hand[:3, 3]) > 0.02
    assert np.linalg.norm(after[:3, 3] - true_hand[:3, 3]) < 0.002
    assert _angle(after[:3, :3].T @ true_hand[:3, :3]) < 1.5 < _angle(before[:3, :3].T @ true_hand[:3, :3])
    sim.close()


def _angle(R):
    return np.degrees(np.arccos(np.clip((np.trace(R) - 1) / 2, -1, 1)))


def test_calibration_with_link_errors_turns_the_hand_right():
    # joint origins 2 mm off and the cameras 0.6 deg turned besides the offsets (the
    # simulator's REALISTIC_ERRORS): with the shifts estimated, the modelled hand's turn
    # (median over six poses) falls from 2.5-7.0 deg to 0.6-1.3 deg on these seeds; offsets
    # alone left 1.9-3.1 deg
    pytest.importorskip("mujoco", reason="the sim extra (mujoco) is not installed")
    import matgrasp.sim  # noqa: F401
    pytest.importorskip("cv2")
    from matgrasp.execution.calibration import calibrate_arm
    from matgrasp.sim.armar import DEFAULT_JOINT_OFFSET_STD, REALISTIC_ERRORS, SimulatedArmar
    robot = load_robot()
    chain = robot.chain("torso_right_arm")
    path = chain.serial_path(MARKER_FRAME)
    tests = calibration_poses(robot) + 0.1
    for seed in (1, 2, 4):
        sim = SimulatedArmar(None, joint_offset_std=DEFAULT_JOINT_OFFSET_STD, seed=seed, settle=0.0,
                             **REALISTIC_ERRORS)
        cal = calibrate_arm(sim, robot)
        est = np.array([cal.offsets[n] for n in chain.joint_names])
        assert cal.shown == cal.poses and np.shape(cal.link_shifts) == (len(path.placements) + 1, 3)
        before, after = [], []
        for q in tests:
            sim.teleport(dict(zip(chain.joint_names, q)))
            true_hand = sim.hand_pose()[:3, :3]
            before.append(_angle(chain.fk(q, "hand_base")[:3, :3].T @ true_hand))
            after.append(_angle(chain.fk(q + est, "hand_base")[:3, :3].T @ true_hand))
        sim.close()
        assert np.median(after) < 2.0 and np.median(after) < 0.6 * np.median(before), (seed, before, after)


def test_marker_located_to_a_fraction_of_a_millimetre_at_the_calibration_poses():
    # the rendered ball, whole in both images, is found within 0.3 mm of the exact model's
    # marker (what data/generate_calibration_poses.py selected the poses by); without the
    # perspective correction of the ball's image centre it came out ~0.7 mm too near the head
    pytest.importorskip("mujoco", reason="the sim extra (mujoco) is not installed")
    import matgrasp.sim  # noqa: F401
    pytest.importorskip("cv2")
    from matgrasp.execution.gaze import gaze_angles
    from matgrasp.execution.marker import locate_marker, sphere_image_centre
    from matgrasp.sim.armar import SimulatedArmar
    robot = load_robot()
    chain = robot.chain("torso_right_arm")
    sim = SimulatedArmar(None, settle=0.0)
    shifts = []
    for q in calibration_poses(robot):
        state = sim.joint_state().as_dict()
        state.update(zip(chain.joint_names, q))
        truth = chain.fk(q, MARKER_FRAME)[:3, 3]
        state.update(gaze_angles(robot, state, truth))
        sim.teleport(state)
        images = sim.stereo_images()
        assert np.linalg.norm(locate_marker(images) - truth) < 3e-4
        cam = images.camera.left
        shifts.append(np.linalg.norm(sphere_image_centre(cam, truth, 0.02) - cam.project([truth])[0]))
    assert 0.01 < np.median(shifts) < 1.0           # pixels: small, but 7.5 mm of depth per pixel of disparity
    sim.close()


def test_calibrated_chain_limits_are_what_the_driver_can_reach(chain):
    from matgrasp.execution.calibration import chain_within_encoder_limits
    offsets = {"hip_yaw": 0.04, "right_shoulder_2": -0.03}
    lo, hi = chain.lower_limits.copy(), chain.upper_limits.copy()
    narrowed = chain_within_encoder_limits(chain, offsets)
    off = np.array([offsets.get(n, 0.0) for n in chain.joint_names])
    # a positive offset raises the lower limit (the command q - off must stay above lo), a
    # negative one lowers the upper; the other joints keep the URDF's
    assert narrowed.lower_limits == pytest.approx(lo + np.maximum(off, 0))
    assert narrowed.upper_limits == pytest.approx(hi + np.minimum(off, 0))
    assert chain.lower_limits == pytest.approx(lo) and chain.upper_limits == pytest.approx(hi)   # not changed
    q = np.random.default_rng(0).uniform(narrowed.lower_limits, narrowed.upper_limits, (1000, chain.num_dofs))
    assert chain.within_limits(q - off).all() and chain.within_limits(q).all()
    assert narrowed.fk(q[0], "hand_base") == pytest.approx(chain.fk(q[0], "hand_base"))   # same kinematics


def test_a_command_past_the_calibrated_limit_stops_short_in_the_simulator(chain):
    pytest.importorskip("mujoco", reason="the sim extra (mujoco) is not installed")
    import matgrasp.sim  # noqa: F401
    from matgrasp.execution.calibration import chain_within_encoder_limits
    from matgrasp.execution.servo import ARRIVAL_TOLERANCE, move_chain, wait_until_arrived
    from matgrasp.sim.armar import SimulatedArmar
    sim = SimulatedArmar(None, settle=0.0)
    sim.joint_offsets[sim.body_joints.index("hip_yaw")] = -0.04     # the encoder reads 0.04 rad high
    d = CalibratedDriver(sim, {"hip_yaw": -0.04})                 # ... and the calibration knows it
    narrowed = chain_within_encoder_limits(chain, d.offsets)
    q = np.zeros(chain.num_dofs)
    q[0] = narrowed.upper_limits[0]                                 # reachable: arrives
    move_chain(d, chain, q, joint_speed=0.6, min_time=0.5, settle=0.0)
    assert wait_until_arrived(d, chain, q) <= ARRIVAL_TOLERANCE
    q[0] = chain.upper_limits[0]                                    # the URDF's limit: the command is clamped
    move_chain(d, chain, q, joint_speed=0.6, min_time=0.5, settle=0.0)
    assert wait_until_arrived(d, chain, q) == pytest.approx(0.04, abs=2 * ARRIVAL_TOLERANCE)
    sim.close()
