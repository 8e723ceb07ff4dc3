"""SimulatedArmar: the MuJoCo robot generated from data/robots/armar3b.urdf implements the
ArmarDriver protocol: servos track commands, the calibration error moves the true hand, the
hand is force-limited, the head cameras see what the camera model predicts."""

import numpy as np
import pytest

pytest.importorskip("mujoco", reason="the sim extra (mujoco) is not installed")
import matgrasp.sim  # noqa: E402,F401  the project's own module: imported plainly, never skipped
pytest.importorskip("pinocchio")

import matgrasp
from matgrasp.resources import bundled_objects
from matgrasp.robot import load_robot
from matgrasp.robot.driver import ArmarDriver
from matgrasp.sim import sim_object
from matgrasp.sim.armar import DEFAULT_JOINT_OFFSET_STD, SimulatedArmar

ARM_Q = {"hip_yaw": 0.2, "right_shoulder_1": -0.3, "right_shoulder_2": 0.5, "right_upper_arm": 0.2,
         "right_elbow": -0.8, "right_forearm_roll": 0.4, "right_wrist_1": 0.2, "right_wrist_2": -0.1}


@pytest.fixture(scope="module")
def robot():
    return load_robot()


@pytest.fixture(scope="module")
def box():
    return sim_object(matgrasp.load_mesh(bundled_objects()["box"]), "box", rgba=(0.95, 0.8, 0.1, 1))


def chain_error(sim, robot):
    chain = robot.chain("torso_right_arm")
    q = np.array([sim.joint_state().position(n) for n in chain.joint_names])
    return float(np.linalg.norm(sim.hand_pose()[:3, 3] - chain.fk(q, "hand_base")[:3, 3]))


def test_is_a_driver_and_tracks_commands(robot):
    sim = SimulatedArmar()
    assert isinstance(sim, ArmarDriver)
    assert sim.joint_names("torso") == ("hip_yaw",) and len(sim.joint_names("arm")) == 7
    t0 = sim.time()
    sim.move_joints(ARM_Q, 2.0)
    sim.wait(0.5)
    sim.move_joints({"neck_yaw": -0.3}, 1.0)      # a head command does not cancel the arm's
    sim.wait(2.0)
    assert abs(sim.time() - t0 - 2.5) < 1e-6
    s = sim.joint_state()
    for name, v in {**ARM_Q, "neck_yaw": -0.3}.items():
        assert abs(s.position(name) - v) < 0.01, name          # gravity-compensated servos
    assert np.abs(s.velocities).max() < 0.05
    assert chain_error(sim, robot) < 0.002                     # no calibration error: model = truth
    with pytest.raises(ValueError, match="unknown joint"):
        sim.move_joints({"no_such_joint": 0.0}, 1.0)
    with pytest.raises(ValueError, match="duration"):
        sim.move_joints(ARM_Q, 0.0)
    with pytest.raises(ValueError, match="chain"):
        sim.joint_names("leg")


def test_calibration_error_moves_the_true_hand(robot):
    sim = SimulatedArmar(joint_offset_std=DEFAULT_JOINT_OFFSET_STD, seed=0)
    sim.move_joints(ARM_Q, 1.5)
    sim.wait(2.0)
    s = sim.joint_state()
    for name, v in ARM_Q.items():
        assert abs(s.position(name) - v) < 0.01                # the encoders report the command
    err = chain_error(sim, robot)
    assert 0.005 < err < 0.05                                  # 1-3 cm typical, seed 0 here
    assert abs(err - sim.typical_hand_error(robot, ARM_Q)) < 0.002
    with pytest.raises(ValueError, match="joint_offset_std"):
        SimulatedArmar(joint_offset_std=-1)


def test_hand_is_force_limited():
    sim = SimulatedArmar()
    dofs = sim.hand_dof_names()
    sim.command_hand({d: 1.2 for d in dofs if d != "ring_j0"} | {"ring_j0": 0.7}, 1.0)
    sim.wait(1.5)
    h = sim.hand_state()
    for d, a in zip(h.dof_names, h.angles):
        if d != "palm_flexion":
            assert abs(a - (0.7 if d == "ring_j0" else 1.2)) < 0.08, d
    assert np.abs(h.efforts).max() <= 1.0 + 1e-9
    with pytest.raises(ValueError, match="max_effort"):
        sim.command_hand({"thumb_j0": 0.5}, 5.0)
    with pytest.raises(ValueError, match="unknown hand DoF"):
        sim.command_hand({"wrist": 0.5}, 1.0)


def test_head_cameras_see_what_the_camera_model_predicts(box):
    sim = SimulatedArmar(box)
    imgs = sim.stereo_images()
    assert imgs.left.shape == (480, 640, 3) and imgs.camera.left.fx == 530.0
    assert 0.08 < imgs.camera.baseline < 0.1
    centre = sim.object_pose()[:3, 3] + [0, 0, 0.02]          # the box's centre, 40 mm tall
    for img, cam in ((imgs.left, imgs.camera.left), (imgs.right, imgs.camera.right)):
        yellow = (img[..., 0] > 150) & (img[..., 1] > 120) & (img[..., 2] < 80)
        vs, us = np.nonzero(yellow)
        assert len(us) > 500
        u, v = cam.project([centre])[0]
        # the projected centre lies within the box's image (its bounding box, 3 px margin)
        assert us.min() - 3 <= u <= us.max() + 3 and vs.min() - 3 <= v <= vs.max() + 3
        assert abs(u - us.mean()) < 10 and abs(v - vs.mean()) < 10
    pic = sim.picture()
    assert pic.shape == (480, 640, 3) and pic.std() > 10
    sim.close()


def test_object_rests_on_the_table_and_shakes(box):
    sim = SimulatedArmar(box)
    z = sim.object_pose()[2, 3]
    assert abs(z - sim.scene.table_top_height) < 0.002         # resting on the top (soft contact)
    sim.push_object([0.0, 0.0, 3 * sim.object_mass * 9.81], 0.2)   # lifted by an external force
    assert sim.object_pose()[2, 3] > z + 0.02
    with pytest.raises(ValueError, match="pose"):
        sim.set_object_pose(np.eye(3))


def test_errors_beyond_the_joint_offsets(robot, box):
    """Link-origin errors move the true hand with exact encoders; a camera mounting error
    moves where the object appears while the reported camera poses stay the model's; image
    noise has the asked standard deviation; none of them changes a seed's joint offsets."""
    base = SimulatedArmar(joint_offset_std=DEFAULT_JOINT_OFFSET_STD, seed=4, settle=0.0)
    more = SimulatedArmar(joint_offset_std=DEFAULT_JOINT_OFFSET_STD, seed=4, settle=0.0, link_error_std=0.002,
                          camera_error_std=0.01, image_noise_std=2.0)
    assert np.array_equal(base.joint_offsets, more.joint_offsets)
    links = SimulatedArmar(seed=4, settle=0.0, link_error_std=0.002)
    links.move_joints(ARM_Q, 1.5)
    links.wait(2.0)
    # 9 joint origins, 2 mm per axis each: the hand moves by millimetres, not centimetres
    assert 0.001 < chain_error(links, robot) < 0.02
    clean, turned = SimulatedArmar(box, settle=0.0), SimulatedArmar(box, settle=0.0, seed=4, camera_error_std=0.01)
    a, b = clean.stereo_images(), turned.stereo_images()
    assert np.allclose(a.camera.left.pose, b.camera.left.pose)   # the model's poses in both
    centroid = lambda img: np.argwhere((img[..., 0] > 150) & (img[..., 1] > 120) & (img[..., 2] < 80)).mean(axis=0)
    shift = np.linalg.norm(centroid(a.left) - centroid(b.left))
    angle = np.linalg.norm(np.log(np.linalg.eigvals(turned.camera_error)).imag) / np.sqrt(2)
    # a turn of the camera by angle moves the image by about f * angle pixels (530 px focal)
    assert 0.5 * 530 * angle < shift < 1.5 * 530 * angle + 1
    noisy = SimulatedArmar(box, settle=0.0, image_noise_std=2.0).stereo_images()
    d = noisy.left.astype(float) - a.left.astype(float)
    assert 1.6 < d.std() < 2.4
    with pytest.raises(ValueError, match="camera_error_std"):
        SimulatedArmar(camera_error_std=float("nan"))
    for s in (base, more, links, clean, turned):
        s.close()
