"""Looking at the table before the object's pose is known: the right arm moved out of the head
cameras' view, the head turned to the spot where objects are put.

At rest the right arm reaches forward over the table's edge, and with the arm's calibration
error its hand hid part of the object in 14 of the 15 placements (of 80) perception did not
recognise (benchmarks/README_execution.md). The arm is therefore first swung out to the right
and back (shoulder abduction 0.8 rad, upper arm -1.0, elbow -0.8; every other joint as at
rest): the hand ~0.7 m to the right of the body, 1.3 m high, out of both images for joint
errors of 0.05 rad (tests/python/execution/test_observe.py); the straight joint-space move from
rest takes the hand away from the table.
"""

from __future__ import annotations

import numpy as np

from matgrasp.execution.gaze import gaze_angles
from matgrasp.execution.servo import CHAIN, move_chain
from matgrasp.robot.driver import ArmarDriver

#: The arm out of view, by joint name (the chain's other joints at 0).
ARM_OUT_OF_VIEW = {"right_shoulder_2": 0.8, "right_upper_arm": -1.0, "right_elbow": -0.8}
#: Above the table spot (m): the middle of a small object rather than its foot.
LOOK_HEIGHT = 0.05


def arm_out_of_view_q(robot) -> np.ndarray:
    """(dofs,) the torso_right_arm joints of ARM_OUT_OF_VIEW."""
    chain = robot.chain(CHAIN)
    return np.array([ARM_OUT_OF_VIEW.get(n, 0.0) for n in chain.joint_names])


def look_at_table(driver: ArmarDriver, robot, scene, joint_speed: float = 0.6) -> None:
    """Move the right arm out of view, then look at the scene's object spot (LOOK_HEIGHT above
    the table top), waiting until both have arrived."""
    chain = robot.chain(CHAIN)
    move_chain(driver, chain, arm_out_of_view_q(robot), joint_speed, 0.6)
    spot = scene.object_pose()[:3, 3] + [0.0, 0.0, LOOK_HEIGHT]
    driver.move_joints(gaze_angles(robot, driver.joint_state().as_dict(), spot), 1.0)
    driver.wait(1.2)


__all__ = ["ARM_OUT_OF_VIEW", "LOOK_HEIGHT", "arm_out_of_view_q", "look_at_table"]
