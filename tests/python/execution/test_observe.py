"""The arm out of the head cameras' view while perception looks at the table: no point of the
arm or the open hand projects into either image, also with 0.05 rad joint errors, and the move
there from rest collides with nothing."""

import numpy as np
import pytest

pytest.importorskip("pinocchio")

from matgrasp.execution.gaze import gaze_angles
from matgrasp.execution.observe import LOOK_HEIGHT, arm_out_of_view_q
from matgrasp.execution.sweep import hand_points
from matgrasp.robot import load_robot, standard_scene
from matgrasp.robot.camera import ARMAR_WIDE

ARM_FRAMES = ("right_shoulder_1_link", "right_upper_arm_link", "right_elbow_link", "right_forearm_roll_link",
              "right_wrist_1_link", "hand_base")
HEAD = ("neck_pitch", "neck_roll", "neck_yaw", "head_tilt", "eye_tilt", "left_eye_pan", "right_eye_pan")


def _points_in_images(robot, scene, q):
    chain = robot.chain("torso_right_arm")
    joints = [chain.fk(q, f)[:3, 3] for f in ARM_FRAMES]
    pts = [a + (b - a) * s for a, b in zip(joints[:-1], joints[1:]) for s in np.linspace(0, 1, 10)]
    T = chain.fk(q, "hand_base")
    pts = np.vstack([np.array(pts), hand_points() @ T[:3, :3].T + T[:3, 3]])
    state = dict(zip(chain.joint_names, q))
    state.update(zip(HEAD, scene.head_q))
    state.update(gaze_angles(robot, state, scene.object_pose()[:3, 3] + [0, 0, LOOK_HEIGHT]))
    full = robot.neutral()
    for n, v in state.items():
        full[robot.joint_names.index(n)] = v
    inside = 0
    for cam in ("left_camera_optical", "right_camera_optical"):
        Tc = robot.fk(full, cam)
        pc = (pts - Tc[:3, 3]) @ Tc[:3, :3]
        u = ARMAR_WIDE["fx"] * pc[:, 0] / pc[:, 2] + ARMAR_WIDE["cx"]
        v = ARMAR_WIDE["fy"] * pc[:, 1] / pc[:, 2] + ARMAR_WIDE["cy"]
        inside += int(np.sum((pc[:, 2] > 0) & (u > -10) & (u < ARMAR_WIDE["width"] + 10)
                             & (v > -10) & (v < ARMAR_WIDE["height"] + 10)))
    return inside


def test_arm_out_of_view_while_looking_at_the_table():
    robot, scene = load_robot(), standard_scene()
    chain = robot.chain("torso_right_arm")
    q = arm_out_of_view_q(robot)
    assert _points_in_images(robot, scene, np.zeros(chain.num_dofs)) > 50      # at rest it is in view
    assert _points_in_images(robot, scene, q) == 0
    rng = np.random.default_rng(0)
    for error in rng.normal(0.0, 0.05, (10, chain.num_dofs)):
        assert _points_in_images(robot, scene, q + error) == 0
    checker = scene.collision_checker(chain)
    assert not any(checker.in_collision(q * s) for s in np.linspace(0, 1, 30))
