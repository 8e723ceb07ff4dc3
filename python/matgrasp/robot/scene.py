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
        x, y = self.object_xy
        cx, cy = self.table_centre_xy
        if abs(x - cx) > size[0] / 2 or abs(y - cy) > size[1] / 2:
            raise ValueError(f"object_xy: {self.object_xy} is not on the table "
                             f"(centre {self.table_centre_xy}, size {size[:2]})")

    @property
    def table_pose(self) -> np.ndarray:
        """(4, 4) pose of the table box's centre in the robot frame (axes aligned)."""
        T = np.eye(4)
        T[:3, 3] = (*self.table_centre_xy, self.table_top_height - self.table_size[2] / 2)
        return T

    @property
    def table(self):
        """(size (3,), pose (4, 4)): the table box as CollisionChecker takes it."""
        return np.asarray(self.table_size, dtype=float), self.table_pose

    @property
    def table_front_edge(self) -> float:
        return self.table_centre_xy[1] - self.table_size[1] / 2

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
