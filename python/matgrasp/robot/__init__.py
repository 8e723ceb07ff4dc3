"""The robot layer: ARMAR-IIIb's model and kinematics, inverse kinematics, its reachability
space and the selection of the grasps its arm can execute (paper, Sec. II-E).

Needs Pinocchio (PyPI ``pin``). Frames: the robot frame is the platform origin on the floor,
x = the robot's right, y = forward, z = up. See docs/robot.md.
"""

from matgrasp.robot.model import CHAINS, KinematicChain, RobotModel, bundled_robots, load_robot
from matgrasp.robot.ik import BatchIKResult, IKOptions, IKResult, solve_ik, solve_ik_batch, solve_ik_dls
from matgrasp.robot.collision import CollisionChecker
from matgrasp.robot.reachability import ReachabilityMap
from matgrasp.robot.reachability_folded import FoldedReachabilityMap
from matgrasp.robot.scene import Scene, standard_scene
from matgrasp.robot.selection import SelectedGrasps, SelectionOptions, select_grasps

__all__ = [
    "CHAINS", "KinematicChain", "RobotModel", "bundled_robots", "load_robot",
    "IKOptions", "IKResult", "BatchIKResult", "solve_ik", "solve_ik_batch", "solve_ik_dls",
    "CollisionChecker", "ReachabilityMap", "FoldedReachabilityMap", "Scene", "standard_scene",
    "SelectedGrasps", "SelectionOptions", "select_grasps",
]
