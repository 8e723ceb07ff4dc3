"""Hybrid position-based visual servoing on the wrist marker (after Vahrenkamp, Wieland, Azad
et al., Humanoids 2008): the stereo head measures where the marker really is, the kinematic
model where it thinks it is; their difference is the arm's calibration error at this
configuration. The arm is commanded to the target shifted by that error, the marker measured
again, until the marker is within the threshold of where the grasp wants it. Orientation comes
from the kinematic model (the marker is one point).
"""

from __future__ import annotations

import dataclasses
from typing import List, Optional

import numpy as np

from matgrasp.execution.marker import MarkerThresholds, locate_marker
from matgrasp.robot.driver import ArmarDriver
from matgrasp.robot.ik import IKOptions
from matgrasp.robot.model import ARM_CHAIN

MARKER_FRAME = "wrist_marker"
HAND_FRAME = "hand_base"
#: The chain execution moves: hip yaw and the right arm.
CHAIN = ARM_CHAIN
#: A local IK step that ends further than this from its target (m, rad) has failed: the arm
#: is at a limit or the pose is out of reach (the sequence's moves and the servo's steps) ...
STEP_TOLERANCE = (0.005, 0.05)
#: ... except a servo correction, which may stop up to 1 cm short and still be a step toward
#: the marker's target (the next measurement corrects the rest).
SERVO_STEP_TOLERANCE = (0.01, 0.05)
#: What each IK solve of execution aims for (m, rad): 0.1 mm and 1 mrad, well inside the step
#: tolerances above, so a solve that stops at its budget still passes where the pose is reachable.
EXECUTION_IK = IKOptions(position_tolerance=1e-4, orientation_tolerance=1e-3)


def local_ik(chain, target, q0, timeout: float = 0.02):
    """IK from ``q0`` alone (no random restarts: the arm moves a short way from where it is)."""
    return chain.ik(target, frame=HAND_FRAME, q0=q0, options=EXECUTION_IK, max_restarts=0, timeout=timeout)


def step_failed(r, tolerance=STEP_TOLERANCE) -> bool:
    """Whether IK result ``r`` ends further from its target than ``tolerance`` (m, rad)."""
    return r.position_error > tolerance[0] or r.orientation_error > tolerance[1]


@dataclasses.dataclass
class ServoResult:
    """errors: marker to target (m) per measurement; offset (3,): the last measured
    calibration error (true minus model marker position, robot frame), zero if never seen;
    converged: the last error is below the threshold; seen: the marker was found."""

    errors: List[float]
    offset: np.ndarray
    converged: bool
    seen: bool


def chain_q(driver: ArmarDriver, chain) -> np.ndarray:
    state = driver.joint_state()
    return np.array([state.position(n) for n in chain.joint_names])


def move_chain(driver: ArmarDriver, chain, q, joint_speed: float, min_time: float, settle: float = 0.2) -> float:
    """Joint-space move of the chain to q at ``joint_speed`` rad/s for the largest joint,
    at least ``min_time`` s; waits until it should have arrived plus ``settle``. Returns the
    duration."""
    q0 = chain_q(driver, chain)
    duration = max(min_time, float(np.max(np.abs(np.asarray(q) - q0))) / joint_speed)
    driver.move_joints(dict(zip(chain.joint_names, np.asarray(q, dtype=float))), duration)
    driver.wait(duration + settle)
    return duration


#: A chain has arrived when every joint is this close to its command (rad): 1 mrad, 0.6 mm at
#: the hand from hip_yaw 0.6 m away.
ARRIVAL_TOLERANCE = 1e-3


def wait_until_arrived(driver: ArmarDriver, chain, q, *, tolerance: float = ARRIVAL_TOLERANCE,
                       timeout: float = 1.5, step: float = 0.05, stalled: float = 0.01) -> float:
    """Wait (robot time, in ``step`` s) until every joint of the chain is within ``tolerance``
    rad of ``q``, or the chain has stopped short of it (every joint slower than ``stalled``
    rad/s: held by contact or a joint limit), at most ``timeout`` s; returns the largest joint
    error left (rad).

    Why: the arm's position servos lag a moving command; after the approach's last waypoint
    hip_yaw was measured 2.1 deg behind (the hand 30 mm across the approach line) when the
    hand closed after a fixed 0.3 s."""
    q = np.asarray(q, dtype=float)
    waited, index = 0.0, None
    while True:
        state = driver.joint_state()
        if index is None:
            index = [state.names.index(n) for n in chain.joint_names]
        error = float(np.max(np.abs(state.positions[index] - q)))
        speed = float(np.max(np.abs(state.velocities[index])))
        if error <= tolerance or waited >= timeout or (waited > 0 and speed < stalled):
            return error
        driver.wait(step)
        waited += step


def marker_in_hand(chain) -> np.ndarray:
    """(4, 4) the marker frame in the hand base frame (both on the wrist's last link)."""
    q = (chain.lower_limits + chain.upper_limits) / 2
    return np.linalg.solve(chain.fk(q, HAND_FRAME), chain.fk(q, MARKER_FRAME))


#: The servo stops once the marker is this close to its target (m).
SERVO_THRESHOLD = 0.005


def servo_to(driver: ArmarDriver, chain, hand_target, *, threshold: float = SERVO_THRESHOLD, max_iterations: int = 8,
             joint_speed: float = 0.6, min_time: float = 0.4, thresholds: MarkerThresholds = MarkerThresholds(),
             offset: Optional[np.ndarray] = None) -> ServoResult:
    """Servo the hand base to ``hand_target`` (4, 4, robot frame). ``offset``: a calibration
    error measured before (start from it). Each iteration: stereo images -> marker -> error;
    stop below ``threshold`` m; else IK (from the current joints, no restarts) of the target
    moved by minus the offset, and a short joint move."""
    T = np.asarray(hand_target, dtype=float)
    marker_target = (T @ marker_in_hand(chain))[:3, 3]
    offset = np.zeros(3) if offset is None else np.asarray(offset, dtype=float).copy()
    errors: List[float] = []
    seen = False
    for it in range(max_iterations + 1):
        measured = locate_marker(driver.stereo_images(), thresholds)
        if measured is None:
            break
        seen = True
        q = chain_q(driver, chain)
        offset = measured - chain.fk(q, MARKER_FRAME)[:3, 3]
        errors.append(float(np.linalg.norm(measured - marker_target)))
        if errors[-1] < threshold or it == max_iterations:
            break
        command = T.copy()
        command[:3, 3] -= offset
        r = local_ik(chain, command, q)
        if step_failed(r, SERVO_STEP_TOLERANCE):
            break
        move_chain(driver, chain, r.q, joint_speed, min_time)
    return ServoResult(errors, offset, bool(errors) and errors[-1] < threshold, seen)


__all__ = ["ServoResult", "servo_to", "move_chain", "chain_q", "marker_in_hand", "step_failed", "MARKER_FRAME", "HAND_FRAME",
           "CHAIN", "STEP_TOLERANCE", "SERVO_STEP_TOLERANCE"]
