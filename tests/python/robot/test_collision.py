"""CollisionChecker: the hand's shapes moved to another posture without rebuilding."""

import numpy as np
import pytest

pytest.importorskip("pinocchio", reason="the robot extra (pinocchio) is not installed")

from matgrasp.robot import load_robot  # noqa: E402
def test_set_hand_moves_the_hand_shapes_as_a_chain_built_with_that_posture():
    """set_hand on a checker built with the open hand places every hand shape where a checker
    built for that hand posture has it (mimic joints following), to rounding."""
    import pinocchio as pin
    from matgrasp.robot import standard_scene
    robot = load_robot()
    scene = standard_scene()
    posture = {"thumb_j0": 0.8, "thumb_j1": 0.6, "index_j0": 0.7, "ring_j0": 0.5, "palm_flexion": 0.3}
    ref = robot.neutral().copy()
    for name, v in posture.items():
        ref[robot.model.joints[robot.model.getJointId(name)].idx_q] = v
    for name, (lead, mult, off) in robot.mimic.items():
        if lead in posture:
            ref[robot.model.joints[robot.model.getJointId(name)].idx_q] = mult * posture[lead] + off
    assert robot.mimic["pinky_j0"][0] == "ring_j0"      # the ring-pinky coupling of the URDF
    moved = scene.collision_checker(robot.chain("torso_right_arm"))
    moved.set_hand(posture)
    built = scene.collision_checker(robot.chain("torso_right_arm", reference_q=ref))
    q = np.zeros(moved.chain.num_dofs)
    for c in (moved, built):
        pin.updateGeometryPlacements(c.chain.model, c.data, c.geom, c.geom_data, q)
    diff = max(np.abs(a.homogeneous - b.homogeneous).max() for a, b in zip(moved.geom_data.oMg, built.geom_data.oMg))
    assert diff < 1e-12
    with pytest.raises(ValueError, match="not a joint"):
        moved.set_hand({"wrist_9": 0.1})
