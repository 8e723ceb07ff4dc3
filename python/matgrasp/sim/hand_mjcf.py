"""The hand's MJCF pieces from its URDF: body tree, mimic equalities, compliant DoF actuators.

Used by the floating-hand rig (hand alone) and by SimulatedArmar (hand on the arm), so both
simulate the same hand the planner tested.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from typing import Dict, List

from matgrasp.sim.physics import PhysicsSettings
from matgrasp.sim.urdf_mjcf import UrdfModel, fmt


def hand_actuators(model: UrdfModel, dofs: List[str], settings: PhysicsSettings, prefix: str = "") -> List[ET.Element]:
    """One position actuator per hand DoF: stiffness ``hand_kp``, torque clipped at
    ``hand_max_torque``, so a finger blocked by the object presses with a bounded torque
    (the pneumatic fingers of ARMAR-III are force-position controlled)."""
    out = []
    for name in dofs:
        j = model.joint(name)
        out.append(ET.Element("position", name=f"{prefix}{name}", joint=prefix + name, kp=fmt([settings.hand_kp]),
                              kv=fmt([0.05 * settings.hand_kp]), ctrlrange=fmt([j.lower, j.upper]),
                              forcerange=fmt([-settings.hand_max_torque, settings.hand_max_torque])))
    return out


def parts_touching(model, data, body: int, part_of_body: dict) -> tuple:
    """Hand parts (``part_of_body``: body id -> part name) in contact with ``body`` now, sorted."""
    parts = set()
    for c in data.contact[: data.ncon]:
        b1, b2 = model.geom_bodyid[c.geom1], model.geom_bodyid[c.geom2]
        if body in (b1, b2):
            other = b2 if b1 == body else b1
            if other in part_of_body:
                parts.add(part_of_body[other])
    return tuple(sorted(parts))


def finger_of(link: str) -> str:
    """Which part of the hand a link belongs to: thumb, index, middle, ring, pinky or palm."""
    for finger in ("thumb", "index", "middle", "ring", "pinky"):
        if link.startswith(finger):
            return finger
    return "palm"


def to_xml(elements) -> str:
    return "".join(ET.tostring(e, encoding="unicode") for e in elements)


def hand_dof_ranges(model: UrdfModel, dofs: List[str]) -> Dict[str, tuple]:
    return {d: (model.joint(d).lower, model.joint(d).upper) for d in dofs}


__all__ = ["hand_actuators", "finger_of", "to_xml", "hand_dof_ranges"]
