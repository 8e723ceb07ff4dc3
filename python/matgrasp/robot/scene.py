"""The standard world shared by the robot layer, the simulator and perception: ARMAR-IIIb
standing in front of a table (paper, Sec. III: the robot grasps known objects from a table).

Robot frame: the platform origin on the floor, x = the robot's right, y = forward, z = up;
the hip yaw joint at (0, 0.158, 0.890) m. The table top is 0.95 m above the floor (the issue's
0.9-1.0 m), the table 1.2 m wide and 0.7 m deep, its front edge 0.43 m ahead of the platform
origin: clear of the torso box at any hip yaw (its corner sweeps to y = 0.39 m). The object
stands 0.5 m in front of the hip (the near end of the paper's 0.5-0.7 m: the right arm's
reach over the table falls off beyond, see the reachability slice) and 0.25 m to the right,
in front of the right arm. Objects are placed by their own frame, which for the bundled
objects is the resting frame (bottom on z = 0).
"""

from __future__ import annotations

import dataclasses
import math
from typing import Optional, Tuple

import numpy as np

HIP = np.array([0.0, 0.158, 0.890])


@dataclasses.dataclass(frozen=True)
class Scene:
    """A table in front of the robot and where the object stands on it (metres, radians)."""

    table_size: Tuple[float, float, float] = (1.2, 0.7, 0.05)   # x (width), y (depth), thickness
    table_top_height: float = 0.95
    table_centre_xy: Tuple[float, float] = (0.0, 0.78)
    object_xy: Tuple[float, float] = (0.25, float(HIP[1] + 0.50))
    object_yaw: float = 0.0
    #: the table's turn about the vertical (rad): 0 with its edge square to the robot; the
    #: platform turned beside it (Scene.moved) turns it the other way
    table_yaw: float = 0.0
    # Head joints (neck_pitch, neck_roll, neck_yaw, head_tilt, eye_tilt, left/right_eye_pan)
    # that look down at the table: +q of the pitch-like joints looks down.
    head_q: Tuple[float, ...] = (0.35, 0.0, 0.0, 0.35, 0.0, 0.0, 0.0)

    def __post_init__(self):
        size = np.asarray(self.table_size, dtype=float)
        if size.shape != (3,) or np.any(size <= 0) or not np.all(np.isfinite(size)):
            raise ValueError(f"table_size: expected three positive lengths, got {self.table_size}")
        if not (np.isfinite(self.table_top_height) and self.table_top_height > size[2]):
            raise ValueError(f"table_top_height: expected more than the thickness {size[2]}, "
                             f"got {self.table_top_height}")
        if not np.isfinite(self.table_yaw):
            raise ValueError(f"table_yaw: expected a finite angle, got {self.table_yaw!r}")
        x, y = self.object_xy
        cx, cy = self.table_centre_xy
        c, s_ = math.cos(self.table_yaw), math.sin(self.table_yaw)
        u, v = c * (x - cx) + s_ * (y - cy), -s_ * (x - cx) + c * (y - cy)   # in the table's axes
        if abs(u) > size[0] / 2 or abs(v) > size[1] / 2:
            raise ValueError(f"object_xy: {self.object_xy} is not on the table "
                             f"(centre {self.table_centre_xy}, size {size[:2]})")

    @property
    def table_pose(self) -> np.ndarray:
        """(4, 4) pose of the table box's centre in the robot frame (turned by table_yaw)."""
        c, s = math.cos(self.table_yaw), math.sin(self.table_yaw)
        T = np.eye(4)
        T[:2, :2] = [[c, -s], [s, c]]
        T[:3, 3] = (*self.table_centre_xy, self.table_top_height - self.table_size[2] / 2)
        return T

    @property
    def table(self):
        """(size (3,), pose (4, 4)): the table box as CollisionChecker takes it."""
        return np.asarray(self.table_size, dtype=float), self.table_pose

    def moved(self, world_change) -> "Scene":
        """The scene as the robot sees it after its platform moved: ``world_change`` (4, 4)
        maps points of the old robot frame to the new one (a turn about the vertical and a
        shift); the table and the object's spot move with it."""
        W = np.asarray(world_change, dtype=float)
        if W.shape != (4, 4) or not np.all(np.isfinite(W)) or abs(W[2, 2] - 1) > 1e-9 or abs(W[2, 3]) > 1e-9:
            raise ValueError("world_change: expected a (4, 4) turn about the vertical and a horizontal shift")
        centre = W[:2, :2] @ np.asarray(self.table_centre_xy) + W[:2, 3]
        spot = W[:2, :2] @ np.asarray(self.object_xy) + W[:2, 3]
        turn = math.atan2(W[1, 0], W[0, 0])
        return dataclasses.replace(self, table_centre_xy=(float(centre[0]), float(centre[1])),
                                   object_xy=(float(spot[0]), float(spot[1])), table_yaw=self.table_yaw + turn,
                                   object_yaw=self.object_yaw + turn)

    def object_pose(self, xy: Optional[Tuple[float, float]] = None, yaw: Optional[float] = None) -> np.ndarray:
        """(4, 4) pose in the robot frame of an object resting on the table top at ``xy``
        (default the scene's), turned by ``yaw`` about the vertical."""
        x, y = self.object_xy if xy is None else xy
        a = self.object_yaw if yaw is None else float(yaw)
        T = np.eye(4)
        T[:2, :2] = [[math.cos(a), -math.sin(a)], [math.sin(a), math.cos(a)]]
        T[:3, 3] = (x, y, self.table_top_height)
        return T

    def collision_checker(self, chain, object_mesh=None, object_pose=None, self_collision: bool = True):
        """A CollisionChecker of ``chain`` against this table and, if given, the object."""
        from matgrasp.robot.collision import CollisionChecker
        if object_mesh is not None and object_pose is None:
            object_pose = self.object_pose()
        return CollisionChecker(chain, table=self.table, object_mesh=object_mesh, object_pose=object_pose,
                                self_collision=self_collision)


def standard_scene(**overrides) -> Scene:
    """The shared world (see the module docstring); keyword arguments override fields."""
    return Scene(**overrides)
