"""ArmarDriver: what grasp execution may ask of a robot, simulated or real.

The protocol holds only what a real ARMAR-IIIb offers: joint states, position commands for the
torso / arm / head chains over a duration, force-limited position commands for the pneumatic
hand's DoFs, hand angles and efforts, stereo images with the cameras' intrinsics and poses,
the robot's clock and a blocking wait. Commands are asynchronous (they start a motion and
return); time passes only in ``wait``. Nothing here knows about a simulator: ground truth,
contacts or object placement belong to a simulator's own class, so execution cannot cheat.

Units: metres, radians, seconds; hand efforts are joint torques in N m (a driver for the real
hand converts its valve pressures, which are proportional to torque).
"""

from __future__ import annotations

import dataclasses
from typing import Mapping, Protocol, Sequence, Tuple, runtime_checkable

import numpy as np

from matgrasp.robot.camera import StereoCamera

#: The position-controlled chains of ARMAR-IIIb that ``move_joints`` may command.
CHAINS = ("torso", "arm", "head")


@dataclasses.dataclass(frozen=True)
class JointState:
    """Positions (rad) and velocities (rad/s) of the named joints at ``time`` (s)."""

    names: Tuple[str, ...]
    positions: np.ndarray
    velocities: np.ndarray
    time: float

    def __post_init__(self):
        n = len(self.names)
        for field in ("positions", "velocities"):
            a = np.asarray(getattr(self, field), dtype=float)
            if a.shape != (n,):
                raise ValueError(f"JointState.{field}: expected shape ({n},), got {a.shape}")
            object.__setattr__(self, field, a)

    def position(self, name: str) -> float:
        return float(self.positions[self.names.index(name)])

    def as_dict(self) -> dict:
        return dict(zip(self.names, self.positions.tolist()))


@dataclasses.dataclass(frozen=True)
class HandState:
    """The hand's DoF angles (rad) and the effort (N m) each actuator applies at ``time``."""

    dof_names: Tuple[str, ...]
    angles: np.ndarray
    efforts: np.ndarray
    time: float

    def __post_init__(self):
        n = len(self.dof_names)
        for field in ("angles", "efforts"):
            a = np.asarray(getattr(self, field), dtype=float)
            if a.shape != (n,):
                raise ValueError(f"HandState.{field}: expected shape ({n},), got {a.shape}")
            object.__setattr__(self, field, a)


@dataclasses.dataclass(frozen=True)
class StereoImages:
    """One synchronised pair of RGB images (H, W, 3) uint8 and the cameras that took them
    (intrinsics and optical-frame poses in the robot frame at ``time``)."""

    left: np.ndarray
    right: np.ndarray
    camera: StereoCamera
    time: float

    def __post_init__(self):
        for side, cam in (("left", self.camera.left), ("right", self.camera.right)):
            img = np.asarray(getattr(self, side))
            if img.shape != (cam.height, cam.width, 3) or img.dtype != np.uint8:
                raise ValueError(f"StereoImages.{side}: expected uint8 ({cam.height}, {cam.width}, 3) "
                                 f"for its camera, got {img.dtype} {img.shape}")


@runtime_checkable
class ArmarDriver(Protocol):
    """The robot as grasp execution sees it."""

    def joint_names(self, chain: str) -> Tuple[str, ...]:
        """Joint names of one chain in ``CHAINS`` (torso, arm, head), base to tip."""

    def joint_state(self) -> JointState:
        """Positions and velocities of every torso, arm and head joint."""

    def move_joints(self, targets: Mapping[str, float], duration: float) -> None:
        """Start moving the named joints to ``targets`` (rad), arriving after ``duration`` s
        (joint-space interpolation); joints not named hold their current command."""

    def hand_dof_names(self) -> Tuple[str, ...]:
        """The hand's actuated DoFs (coupled joints follow their master)."""

    def command_hand(self, targets: Mapping[str, float], max_effort: float | Sequence[float]) -> None:
        """Drive hand DoFs toward ``targets`` (rad) with at most ``max_effort`` N m each: a
        finger that meets the object stops there and pushes with that effort."""

    def hand_state(self) -> HandState:
        """The hand's DoF angles and actuator efforts."""

    def stereo_images(self) -> StereoImages:
        """A stereo pair from the head cameras, with their intrinsics and current poses."""

    def time(self) -> float:
        """The robot's clock, seconds."""

    def wait(self, seconds: float) -> None:
        """Block while ``seconds`` of robot time pass (motions and the hand go on)."""


def check_duration(duration, name: str = "duration") -> float:
    """A motion duration as float seconds; ValueError naming ``name`` when not finite and > 0."""
    d = float(duration)
    if not np.isfinite(d) or d <= 0:
        raise ValueError(f"{name}: expected a finite duration > 0 s, got {duration!r}")
    return d


__all__ = ["CHAINS", "JointState", "HandState", "StereoImages", "ArmarDriver", "check_duration"]
