"""Point the head's stereo pair at a point: the marker and the object must be in both images
for visual servoing. Two head joints (neck yaw, eye tilt) are solved by Gauss-Newton on the
robot model so that the point lies on the mean optical axis of the two cameras; the other
head joints keep their angles. Eye tilt turns the cameras about their own baseline, so looking
down does not lower them into the torso's collision box as a head tilt does."""

from __future__ import annotations

import numpy as np

from matgrasp.robot.driver import ArmarDriver

GAZE_JOINTS = ("neck_yaw", "eye_tilt")
CAMERAS = ("left_camera_optical", "right_camera_optical")


def _full_q(robot, positions: dict) -> np.ndarray:
    q = robot.neutral()
    for name, v in positions.items():
        if name in robot.joint_names:
            q[robot.joint_names.index(name)] = v
    return q


def _image_offset(robot, q, point) -> np.ndarray:
    """The point's direction in the mean camera frame: (x/z, y/z), zero on the axis."""
    poses = [robot.fk(q, c) for c in CAMERAS]
    centre = (poses[0][:3, 3] + poses[1][:3, 3]) / 2
    d = poses[0][:3, :3].T @ (np.asarray(point) - centre)
    return d[:2] / max(d[2], 1e-6)


def gaze_angles(robot, positions: dict, point, iterations: int = 8) -> dict:
    """Head joint angles (GAZE_JOINTS) that look at ``point`` (3,) robot frame, from the
    current joint ``positions`` (by name)."""
    positions = dict(positions)
    idx = [robot.joint_names.index(j) for j in GAZE_JOINTS]
    lo, hi = robot.lower_limits[idx], robot.upper_limits[idx]
    q = _full_q(robot, positions)
    for _ in range(iterations):
        e = _image_offset(robot, q, point)
        if np.linalg.norm(e) < 1e-3:
            break
        J = np.empty((2, 2))
        for k, i in enumerate(idx):
            dq = q.copy()
            dq[i] += 1e-4
            J[:, k] = (_image_offset(robot, dq, point) - e) / 1e-4
        step = np.linalg.lstsq(J, -e, rcond=None)[0]
        q[idx] = np.clip(q[idx] + step, lo, hi)
    return {j: float(q[i]) for j, i in zip(GAZE_JOINTS, idx)}


def look_at(driver: ArmarDriver, robot, point, duration: float = 0.5) -> dict:
    """Turn the head to look at ``point`` and wait until it has (returns the angles)."""
    angles = gaze_angles(robot, driver.joint_state().as_dict(), point)
    driver.move_joints(angles, duration)
    driver.wait(duration + 0.1)
    return angles


def marker_in_view(robot, chain, q, look, head_q, object_mesh=None, object_pose=None,
                   min_facing: float = 0.2, samples: int = 40) -> bool:
    """Would the head, looking at ``look`` (3,) with the other head joints at ``head_q`` (the
    head chain's order), see the wrist marker with ``chain`` at ``q``? The marker sits on the
    back of the hand (hand base +x): it must face both cameras (cosine of the angle between
    the back of the hand and the line to the camera at least ``min_facing``) and the line to
    each camera must not pass through the object (``object_mesh`` at ``object_pose``,
    ``samples`` points per line). A prediction from the model: the servo cannot correct a
    grasp whose marker it never sees (on the bundled clown lying down, such a grasp was closed
    29 mm off its planned pose)."""
    import matgrasp
    from matgrasp.execution.servo import HAND_FRAME, MARKER_FRAME
    positions = dict(zip(robot.chain("head").joint_names, head_q))
    positions.update(zip(chain.joint_names, q))
    positions.update(gaze_angles(robot, positions, look))
    full = _full_q(robot, positions)
    marker = robot.fk(full, MARKER_FRAME)[:3, 3]
    back = robot.fk(full, HAND_FRAME)[:3, 0]
    inv = None if object_mesh is None else np.linalg.inv(object_pose)
    radius = 0.02  # the marker ball's (data/robots/armar3b.urdf)
    for cam in CAMERAS:
        to_cam = robot.fk(full, cam)[:3, 3] - marker
        dist = float(np.linalg.norm(to_cam))
        if back @ to_cam < min_facing * dist:
            return False
        if inv is not None:
            s = np.linspace(radius / dist, 1.0, samples)[:, None]
            line = marker + s * to_cam
            if np.any(matgrasp.points_inside(object_mesh, line @ inv[:3, :3].T + inv[:3, 3])):
                return False
    return True


__all__ = ["GAZE_JOINTS", "gaze_angles", "look_at", "marker_in_view"]
