"""The hand's MJCF pieces from its URDF: body tree, mimic equalities, compliant DoF actuators.

Used by the floating-hand rig (hand alone) and by SimulatedArmar (hand on the arm), so both
simulate the same hand the planner tested.
"""

from __future__ import annotations

import functools
import xml.etree.ElementTree as ET
from typing import Dict, List, Optional

import numpy as np

from matgrasp.sim.physics import PhysicsSettings
from matgrasp.sim.urdf_mjcf import UrdfModel, fmt


def hand_actuators(model: UrdfModel, dofs: List[str], settings: PhysicsSettings, prefix: str = "",
                   max_effort: Optional[float] = None) -> List[ET.Element]:
    """One position actuator per hand DoF: stiffness ``hand_kp``, torque clipped at
    ``hand_max_torque``, so a finger blocked by the object presses with a bounded torque
    (the pneumatic fingers of ARMAR-III are force-position controlled). ``max_effort`` (the
    hand file's, from the hand's published figures): the clip instead, in N m, or N for a
    sliding DoF."""
    out = []
    for name in dofs:
        j = model.joint(name)
        # a sliding DoF (a parallel jaw) presses as a finger of PRISMATIC_LEVER would: the gains
        # are per radian (ARMAR's fingers); per metre they gave the jaws 0.2 N and every grasp dropped
        scale = 1.0 / PRISMATIC_LEVER if j.type == "prismatic" else 1.0
        kp = settings.hand_kp * scale ** 2
        limit = settings.hand_max_torque * scale if max_effort is None else max_effort
        out.append(ET.Element("position", name=f"{prefix}{name}", joint=prefix + name, kp=fmt([kp]),
                              kv=fmt([0.05 * kp]), ctrlrange=fmt([j.lower, j.upper]),
                              forcerange=fmt([-limit, limit])))
    return out


#: The lever (m) that turns the hand's per-radian gains into per-metre ones for prismatic DoFs:
#: the ARMAR-IIIb finger's length to its fingertip contact, about 5 cm (docs/armar3-hand.md), where
#: hand_kp and hand_max_torque were tuned (2 N m there is 40 N at the fingertip).
PRISMATIC_LEVER = 0.05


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


def hand_parts(model: UrdfModel) -> Dict[str, str]:
    """{link: hand part} for every link of a hand, from the hand's tree alone (link names play
    no part in the grouping, so any hand's fingers are found, however its links are called).

    A branch (a joint with the subtree below it) *moves* when it carries collision shapes that
    a revolute, continuous or prismatic joint (a DoF or one that mimics it) turns or slides
    relative to the branch's parent. The palm is every link at which two or more moving
    branches fork, with the links above it (the palm carries the fingers: ARMAR-IIIb's
    finger_plate, which palm_flexion turns and the four fingers leave, stays the palm, as a
    wrist a DoF turns would); where nothing forks, the root. A link hanging off the palm in a
    branch that does not move (gcp, tcp, a bracket) is the palm too: no DoF moves it, as the
    planner's trial defines the palm. Every other branch leaving the palm is one finger: all its
    links, to the tips, are one part, labelled by the one finger name (``finger_of``) its
    links carry where no other finger carries it (ARMAR-IIIb: thumb, index, middle, ring,
    pinky; LEAP's thumb), else by its first link (Barrett's f1_knuckle, f2_knuckle,
    f3_knuckle; the 2F-85's left_outer_knuckle, right_outer_knuckle; LEAP's mcp_joint,
    mcp_joint_2, mcp_joint_3). Success needs two parts touching: classed by name, as before,
    every pip, dip and fingertip link of a LEAP hand counted as the palm, and held grasps failed."""
    children: Dict[str, list] = {link: [] for link in model.links}
    for j in model.joints:
        children[j.parent].append(j)

    @functools.lru_cache(maxsize=None)
    def has_shapes(link: str) -> bool:      # the link or a link below it carries collision shapes
        return bool(model.links[link].collisions) or any(has_shapes(j.child) for j in children[link])

    @functools.lru_cache(maxsize=None)
    def moves(joint: str) -> bool:          # the branch below the joint has shapes it or a joint below moves
        j = model.joint(joint)
        return (j.type in _MOVING and has_shapes(j.child)) or any(moves(k.name) for k in children[j.child])

    @functools.lru_cache(maxsize=None)
    def hub(link: str) -> bool:             # moving branches fork here or below
        return sum(moves(j.name) for j in children[link]) >= 2 or any(hub(j.child) for j in children[link])

    root = model.root
    palm = {link for link in model.links if hub(link)} or {root}
    parts: Dict[str, str] = {}
    tops = []                               # the first link of each finger, in tree order

    def walk(link: str, part: str) -> None:
        parts[link] = part
        for j in children[link]:
            if part != "palm":
                walk(j.child, part)
            elif j.child in palm or not moves(j.name):
                walk(j.child, "palm")
            else:
                tops.append(j.child)
                walk(j.child, j.child)

    walk(root, "palm")
    # a label only: the finger's one finger name (its links' finger_of) where no other finger has it
    names = {t: {finger_of(link) for link, part in parts.items() if part == t} - {"palm"} for t in tops}
    named = [next(iter(n)) for n in names.values() if len(n) == 1]
    label = {t: next(iter(n)) if len(n) == 1 and named.count(next(iter(n))) == 1 else t for t, n in names.items()}
    return {link: part if part == "palm" else label[part] for link, part in parts.items()}


_MOVING = ("revolute", "continuous", "prismatic")


def use_planner_hulls(model: UrdfModel, hand) -> None:
    """Give every mesh collision of ``model`` the planner's shape, ``hand.collision_shapes``
    (a HandModel of the same URDF): its convex hull, scaled, in the shape frame, as
    ``UrdfGeom.hull``. Why the planner's hull and not the file: MuJoCo reads STL, OBJ and MSH
    only, the planner every format assimp reads (DAE, PLY, ...), applying COLLADA's ``<unit>``;
    and MuJoCo collides a mesh by its convex hull anyway, which is what the planner tested:
    with the hull the rig touches where the planner's trial did whatever the file's format.
    The k-th mesh of a link is the k-th mesh shape of that link (both in the URDF's order); a
    shape whose frame is not the collision's origin (to 1e-9) is refused: ValueError."""
    from matgrasp.planning.hand_config import rpy_matrix
    shapes: Dict[str, list] = {}
    for s in hand.collision_shapes:
        if s.type.name == "mesh":
            shapes.setdefault(hand.links[s.link].name, []).append(s)
    for link in model.links.values():
        meshes = [g for g in link.collisions if g.kind == "mesh"]
        found = shapes.get(link.name, [])
        if len(found) != len(meshes):
            raise ValueError(f"FloatingHandRig: link {link.name!r} has {len(meshes)} mesh collisions in the URDF, "
                             f"the hand model {len(found)}")
        for g, s in zip(meshes, found):
            origin = np.eye(4)
            origin[:3, :3], origin[:3, 3] = rpy_matrix(g.rpy), g.xyz
            if not np.allclose(s.local, origin, atol=1e-9):
                raise ValueError(f"FloatingHandRig: link {link.name!r}: the hand model's mesh shape is not at the "
                                 f"URDF collision's origin")
            g.hull = (np.array(s.vertices, dtype=float), np.array(s.faces, dtype=int))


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


__all__ = ["hand_actuators", "hand_parts", "use_planner_hulls", "finger_of", "to_xml", "hand_dof_ranges"]
