"""The ArmarDriver protocol, exercised by a fake robot without physics: the driver's data types
validate, visual servoing on drawn marker images converges through the protocol alone."""

import math

import numpy as np
import pytest

cv2 = pytest.importorskip("cv2")
pytest.importorskip("pinocchio")

from matgrasp.robot import load_robot
from matgrasp.robot.camera import ARMAR_WIDE, PinholeCamera, StereoCamera
from matgrasp.robot.driver import ArmarDriver, HandState, JointState, StereoImages
from matgrasp.execution.marker import find_marker, locate_marker, sphere_image_centre
from matgrasp.execution.servo import servo_to, marker_in_hand

MARKER_RADIUS = 0.02


def look_at_pose(eye, target):
    """Optical frame at ``eye`` whose +z points at ``target`` (+y roughly down)."""
    z = np.asarray(target, float) - eye
    z /= np.linalg.norm(z)
    x = np.cross([0, 0, -1.0], z)
    x /= np.linalg.norm(x)
    T = np.eye(4)
    T[:3, :3] = np.column_stack([x, np.cross(z, x), z])
    T[:3, 3] = eye
    return T


class FakeArmar:
    """Kinematics only: commands arrive instantly at the next wait; the true arm sits at the
    commanded angles plus ``offsets`` (a calibration error); the cameras see a red disc where
    the true marker is."""

    def __init__(self, robot, offsets, look_at):
        self.robot = robot
        self.chain = robot.chain("torso_right_arm")
        self.names = {"torso": ("hip_yaw",), "arm": tuple(self.chain.joint_names[1:]),
                      "head": ("neck_pitch", "neck_roll", "neck_yaw", "head_tilt", "eye_tilt", "left_eye_pan",
                               "right_eye_pan")}
        self.q = {n: 0.0 for c in self.names.values() for n in c}
        self.pending = {}
        self.offsets = np.asarray(offsets, float)
        self.t = 0.0
        eye = np.array([0.0, 0.2, 1.55])
        left = PinholeCamera(**ARMAR_WIDE, pose=look_at_pose(eye - [0.045, 0, 0], look_at))
        right = PinholeCamera(**ARMAR_WIDE, pose=look_at_pose(eye + [0.045, 0, 0], look_at))
        self.camera = StereoCamera(left, right)
        self.images_taken = 0

    def joint_names(self, chain):
        return self.names[chain]

    def joint_state(self):
        names = tuple(self.q)
        return JointState(names, np.array([self.q[n] for n in names]), np.zeros(len(names)), self.t)

    def move_joints(self, targets, duration):
        self.pending.update(targets)

    def hand_dof_names(self):
        return ("thumb_j0",)

    def command_hand(self, targets, max_effort):
        pass

    def hand_state(self):
        return HandState(("thumb_j0",), np.zeros(1), np.zeros(1), self.t)

    def true_marker(self):
        q = np.array([self.q[n] for n in self.chain.joint_names]) + self.offsets
        return self.chain.fk(q, "wrist_marker")[:3, 3]

    def stereo_images(self):
        self.images_taken += 1
        imgs = []
        for cam in (self.camera.left, self.camera.right):
            img = np.full((cam.height, cam.width, 3), 90, np.uint8)
            p = self.true_marker()
            u, v = sphere_image_centre(cam, p, MARKER_RADIUS)   # a ball's image: off the axis, outward
            depth = (np.linalg.inv(cam.pose) @ np.append(p, 1))[2]
            r = cam.fx * MARKER_RADIUS / depth
            # sub-pixel drawing: 4 fractional bits
            cv2.circle(img, (int(round(u * 16)), int(round(v * 16))), int(round(r * 16)), (255, 0, 0), -1,
                       cv2.LINE_AA, 4)
            imgs.append(img)
        return StereoImages(imgs[0], imgs[1], self.camera, self.t)

    def time(self):
        return self.t

    def wait(self, seconds):
        self.q.update(self.pending)
        self.pending = {}
        self.t += seconds


class Incomplete:
    def joint_state(self):
        pass


@pytest.fixture(scope="module")
def robot():
    return load_robot()


def test_protocol_is_structural():
    assert isinstance(FakeArmar.__new__(FakeArmar), ArmarDriver)
    assert not isinstance(Incomplete(), ArmarDriver)


def test_data_types_validate_shapes():
    with pytest.raises(ValueError, match="positions"):
        JointState(("a", "b"), np.zeros(3), np.zeros(2), 0.0)
    with pytest.raises(ValueError, match="efforts"):
        HandState(("a",), np.zeros(1), np.zeros(2), 0.0)
    cam = PinholeCamera(**ARMAR_WIDE)
    with pytest.raises(ValueError, match="left"):
        StereoImages(np.zeros((10, 10, 3), np.uint8), np.zeros((480, 640, 3), np.uint8), StereoCamera(cam, cam), 0.0)
    s = JointState(("a", "b"), [1.0, 2.0], [0, 0], 0.5)
    assert s.position("b") == 2.0 and s.as_dict() == {"a": 1.0, "b": 2.0}


def test_find_marker_centre_subpixel():
    img = np.full((480, 640, 3), 90, np.uint8)
    cv2.circle(img, (int(300.25 * 16), int(200.75 * 16)), int(15 * 16), (255, 0, 0), -1, cv2.LINE_AA, 4)
    u, v, area = find_marker(img)
    # a filled, anti-aliased disc's centroid is its centre to well under a pixel
    assert abs(u - 300.25) < 0.3 and abs(v - 200.75) < 0.3
    assert abs(area - math.pi * 15 ** 2) < 0.1 * math.pi * 15 ** 2
    assert find_marker(np.full((480, 640, 3), 90, np.uint8)) is None
    with pytest.raises(ValueError, match="image"):
        find_marker(np.zeros((4, 4), np.uint8))


def test_locate_marker_triangulates_full_and_half_hidden_markers(robot):
    chain = robot.chain("torso_right_arm")
    q = (chain.lower_limits + chain.upper_limits) / 2
    fake = FakeArmar(robot, np.zeros(chain.num_dofs), chain.fk(q, "wrist_marker")[:3, 3])
    fake.q.update(zip(chain.joint_names, q))
    imgs = fake.stereo_images()
    truth = fake.true_marker()
    p = locate_marker(imgs)
    # 0.3 px at f = 530 px and ~0.8 m depth with a 9 cm baseline: a few mm in depth at most
    assert np.linalg.norm(p - truth) < 0.004
    # hide the left 60 % of the disc in the left image: its centroid moves by ~0.5 radius
    # (8 px), the circle through the visible outline does not
    u = imgs.camera.left.project([truth])[0, 0]
    hidden = imgs.left.copy()
    hidden[:, : int(u + 0.2 * 530 * 0.02 / 0.8)] = 90
    centroid = find_marker(hidden)[0]
    assert centroid - u > 4.0
    p = locate_marker(StereoImages(hidden, imgs.right, imgs.camera, 0.0))
    assert np.linalg.norm(p - truth) < 0.006
    blank = np.full_like(imgs.left, 90)
    assert locate_marker(StereoImages(blank, imgs.right, imgs.camera, 0.0)) is None


def test_servo_corrects_calibration_error_through_the_protocol(robot):
    chain = robot.chain("torso_right_arm")
    rng = np.random.default_rng(3)
    q_goal = (chain.lower_limits + chain.upper_limits) / 2 + rng.uniform(-0.2, 0.2, chain.num_dofs)
    offsets = rng.normal(0, 0.03, chain.num_dofs)
    target = chain.fk(q_goal, "hand_base")
    fake = FakeArmar(robot, offsets, target[:3, 3])
    fake.q.update(zip(chain.joint_names, q_goal))          # open loop: the model says we are there
    marker_goal = (target @ marker_in_hand(chain))[:3, 3]
    open_loop = np.linalg.norm(fake.true_marker() - marker_goal)
    assert open_loop > 0.01                                 # the error is worth servoing
    result = servo_to(fake, chain, target, threshold=0.003, max_iterations=8)
    assert result.seen
    assert abs(result.errors[0] - open_loop) < 0.004        # first measurement = open-loop error
    assert result.converged and result.errors[-1] < 0.003
    assert np.linalg.norm(fake.true_marker() - marker_goal) < 0.006   # truth agrees with vision
    assert fake.images_taken == len(result.errors)


def test_servo_without_error_stops_at_once(robot):
    chain = robot.chain("torso_right_arm")
    q = (chain.lower_limits + chain.upper_limits) / 2
    target = chain.fk(q, "hand_base")
    fake = FakeArmar(robot, np.zeros(chain.num_dofs), target[:3, 3])
    fake.q.update(zip(chain.joint_names, q))
    result = servo_to(fake, chain, target, threshold=0.005)
    assert result.converged and len(result.errors) == 1 and result.errors[0] < 0.004
