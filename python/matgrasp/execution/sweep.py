"""Does the open hand pass through the object? The robot's collision checker leaves the hand
out of the arm-object test (a grasp touches the object by design), but on the way to a grasp
(or while the arm shows its marker for calibration) the hand must not push the object over."""

from __future__ import annotations

import numpy as np

from matgrasp.execution.servo import HAND_FRAME


def hand_points(joint_values=None, margin: float = 0.005) -> np.ndarray:
    """(N, 3) points on the ARMAR-IIIb hand's collision boxes at DoF angles ``joint_values`` (the
    hand model's order; None: open, every DoF at 0), hand base frame: the corners grown by
    ``margin`` and the centres."""
    import matgrasp
    hand = matgrasp.load_hand("armar3_right")
    q = np.zeros(hand.num_dofs) if joint_values is None else np.asarray(joint_values, dtype=float)
    poses = hand.shape_poses(q)
    signs = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)] + [[0, 0, 0]], float)
    pts = []
    for shape, pose in zip(hand.collision_shapes, poses):
        half = np.asarray(shape.size, dtype=float)[:3] / 2 + margin
        pts.append((signs * half) @ pose[:3, :3].T + pose[:3, 3])
    return np.vstack(pts)


class HandSweep:
    """The hand at DoF angles ``joint_values`` (the hand model's order) as points on its collision
    boxes (corners grown by ``margin``, centres); ``collides(q)``: is one inside the object
    mesh at ``object_pose`` with the chain at q?"""

    def __init__(self, chain, joint_values, object_mesh, object_pose, margin: float = 0.005):  # joint_values None: open
        self.chain, self.mesh = chain, object_mesh
        self.inv_obj = np.linalg.inv(object_pose)
        self.points = hand_points(joint_values, margin)        # in the hand base frame

    def collides(self, q) -> bool:
        import matgrasp
        T = self.inv_obj @ self.chain.fk(q, HAND_FRAME)
        return bool(np.any(matgrasp.points_inside(self.mesh, self.points @ T[:3, :3].T + T[:3, 3])))


__all__ = ["HandSweep", "hand_points"]
