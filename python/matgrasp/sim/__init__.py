"""matgrasp.sim: MuJoCo physics for the planner's hand and for a simulated ARMAR-IIIb.

Scenes are generated from the project's URDFs (data/hands, data/robots). Rendering is
headless (MUJOCO_GL=egl unless set; see ``matgrasp.sim._mujoco``). This package implements
the ``matgrasp.robot.driver.ArmarDriver`` protocol and never imports ``matgrasp.execution``.
Needs the ``sim`` extra: mujoco, vhacdx (or coacd), opencv-contrib-python-headless.
"""

from matgrasp.sim._mujoco import mujoco  # noqa: F401  (sets the GL backend first)
from matgrasp.sim.physics import PhysicsSettings
from matgrasp.sim.objects import SimObject, sim_object, convex_decomposition, Decomposition
from matgrasp.sim.floating_hand import FloatingHandRig, ForceResult, HoldResult
from matgrasp.sim.armar import SimulatedArmar

__all__ = ["PhysicsSettings", "SimObject", "sim_object", "convex_decomposition", "Decomposition",
           "FloatingHandRig", "ForceResult", "HoldResult", "SimulatedArmar"]
