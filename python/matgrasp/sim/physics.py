"""Physics settings shared by every generated scene: solver, contact model, collision groups,
and the hand's compliant actuation.

Objects slipping from simulated hands is MuJoCo's most reported grasping problem (mujoco
issues #239, #433, #698, #786, #1592); the remedies given there and used in MuJoCo Menagerie's
hands are elliptic friction cones with impratio ~10, convex collision geoms, and squeeze (a
position actuator commanded past the contact, so its force kp x overshoot presses). The values
below were measured with the floating-hand benchmark (docs/simulation.md).
"""

from __future__ import annotations

import dataclasses

# Collision bits (MuJoCo: two geoms collide when contype_a & conaffinity_b or contype_b &
# conaffinity_a). Robot and hand geoms do not collide with each other (the planner checks the
# hand's own collisions kinematically), but do with objects and the table.
ROBOT_CONTYPE, ROBOT_CONAFFINITY = 1, 2
WORLD_CONTYPE, WORLD_CONAFFINITY = 2, 3


@dataclasses.dataclass(frozen=True)
class PhysicsSettings:
    """Solver and contact options of a generated scene (seconds, N, N m / rad)."""

    timestep: float = 0.002
    integrator: str = "implicitfast"
    cone: str = "elliptic"
    impratio: float = 10.0
    noslip_iterations: int = 0
    #: sliding friction of hand and robot geoms (objects carry their own; MuJoCo uses the max)
    friction: float = 1.0
    #: contact dimensionality: 3 (sliding friction only) or 4 (adds torsional friction,
    #: ``torsional`` m: the torque about the normal a contact resists per newton of normal
    #: force; DexGraspBench uses 4 with 0.02). Measured (bundled dog, 2F-85-sized gripper,
    #: friction 0.6, six-force test): 2/10 held with 3, 10/10 with 4 and 0.02: one point
    #: contact per pad lets a two-finger grasp turn freely about the line between the pads.
    #: MuJoCo's multiccd flag (several contact points per convex pair) changed nothing there.
    condim: int = 3
    torsional: float = 0.005
    #: hand DoF position actuators: stiffness and torque limit (the pneumatic fingers are
    #: force-position controlled: they stop at the object and press with a bounded torque)
    hand_kp: float = 10.0
    hand_max_torque: float = 2.0
    #: arm / torso / head position servos: stiffness and damping per joint, torque limit
    arm_kp: float = 400.0
    arm_kv: float = 40.0
    arm_max_torque: float = 150.0

    def __post_init__(self):
        for name in ("timestep", "impratio", "friction", "hand_kp", "hand_max_torque", "arm_kp", "arm_max_torque"):
            v = getattr(self, name)
            if not (v > 0):
                raise ValueError(f"PhysicsSettings.{name}: expected > 0, got {v!r}")
        if self.condim not in (3, 4):
            raise ValueError(f"PhysicsSettings.condim: 3 or 4, got {self.condim!r}")
        if not (self.torsional >= 0):
            raise ValueError(f"PhysicsSettings.torsional: expected >= 0 m, got {self.torsional!r}")
        if self.cone not in ("elliptic", "pyramidal"):
            raise ValueError(f"PhysicsSettings.cone: 'elliptic' or 'pyramidal', got {self.cone!r}")

    def option_xml(self) -> str:
        return (f'<option timestep="{self.timestep}" integrator="{self.integrator}" cone="{self.cone}" '
                f'impratio="{self.impratio}" noslip_iterations="{self.noslip_iterations}" gravity="0 0 -9.81"/>')

    def defaults_xml(self) -> str:
        return ("<default>"
                f'<geom friction="{self.friction} {self.torsional:g} 0.0001" condim="{self.condim}" solref="0.004 1" solimp="0.95 0.99 0.001"/>'
                f'<default class="object_collision"><geom contype="{WORLD_CONTYPE}" conaffinity="{WORLD_CONAFFINITY}" '
                'group="3" rgba="0.2 0.6 0.9 0.4"/></default>'
                "</default>")


#: Rendering: no multisampling and no shadows make a 640 x 480 frame ~10 ms instead of ~140 ms
#: on llvmpipe; offscreen buffer big enough for the head cameras and the picture camera.
VISUAL_XML = ('<visual><quality offsamples="0" shadowsize="0"/><global offwidth="1280" offheight="960"/>'
              '<headlight ambient="0.35 0.35 0.35" diffuse="0.5 0.5 0.5"/></visual>')

__all__ = ["PhysicsSettings", "ROBOT_CONTYPE", "ROBOT_CONAFFINITY", "WORLD_CONTYPE", "WORLD_CONAFFINITY", "VISUAL_XML"]
