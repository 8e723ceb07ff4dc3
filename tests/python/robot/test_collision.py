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


def test_checkers_of_one_object_share_its_bvh_and_still_see_it():
    # The object's BVH is built once per mesh content (execution builds a checker per
    # selection and platform turn): a copy of the mesh gets the same BVH, a moved mesh another,
    # and a checker on the shared BVH finds the same arm-object contacts as one built afresh.
    from matgrasp.robot import collision as C
    from matgrasp.robot import standard_scene
    robot, scene = load_robot(), standard_scene()
    V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], float)   # a 1 m tetrahedron
    F = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    assert C._object_bvh(V, F) is C._object_bvh(V.copy(), F.copy())
    assert C._object_bvh(V + 0.01, F) is not C._object_bvh(V, F)
    kc = robot.chain("torso_right_arm")
    T_obj = np.eye(4)
    T_obj[:3, 3] = kc.fk(np.zeros(kc.num_dofs), "gcp")[:3, 3] - [0.3, 0.3, 0.3]   # its faces cross the arm's reach
    shared = scene.collision_checker(kc, object_mesh=(V, F), object_pose=T_obj)
    C._BVHS.clear()
    fresh = scene.collision_checker(kc, object_mesh=(V, F), object_pose=T_obj)
    hits = 0
    for q in kc.random_q(200, seed=4):
        a, b = shared.colliding_pairs(q), fresh.colliding_pairs(q)
        assert a == b
        hits += any("object" in pair for pair in a)
    assert hits > 0
