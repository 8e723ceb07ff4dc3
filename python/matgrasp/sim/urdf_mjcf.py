"""URDF -> MJCF: the simulated robot and hand are generated from the project's URDFs (one
source of truth for the planner, the kinematics and the physics).

Mapping (URDF spec, MuJoCo XML reference): a link becomes a body placed at its joint's origin
(xyz, rpy = fixed-axis roll-pitch-yaw, i.e. R = Rz(yaw) Ry(pitch) Rx(roll)); a revolute or
prismatic joint becomes a hinge or slide of that body about its axis with its limits; a fixed
joint leaves the body welded to its parent; a ``<mimic>`` joint becomes a joint equality
``q = offset + multiplier q_master`` (MuJoCo's ``polycoef``). Collision boxes, cylinders,
spheres and meshes become geoms; a link without geometry gets a tiny inertia so MuJoCo accepts
it as a moving body. A body is named as its link, except a link named as a body MuJoCo keeps for
itself (``world``, the root of many Gazebo and MoveIt descriptions): ``body_names``.
"""

from __future__ import annotations

import dataclasses
import os
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Dict, List, Optional, Tuple

import numpy as np

from matgrasp.planning.hand_config import rpy_matrix


@dataclasses.dataclass
class UrdfGeom:
    kind: str                       # box | cylinder | sphere | mesh
    size: Tuple[float, ...]         # box: full lengths; cylinder: radius, length; sphere: radius
    xyz: np.ndarray
    rpy: np.ndarray
    mesh: Optional[str] = None      # absolute path for kind == "mesh"
    scale: Tuple[float, float, float] = (1.0, 1.0, 1.0)
    rgba: Optional[Tuple[float, float, float, float]] = None
    # mesh: (vertices (V, 3), faces (F, 3)) simulated instead of the file, scaled, in the geom's
    # frame (the planner's convex hull: FloatingHandRig, hand_mjcf.use_planner_hulls); None: the file
    hull: Optional[Tuple[np.ndarray, np.ndarray]] = None


@dataclasses.dataclass
class UrdfLink:
    name: str
    collisions: List[UrdfGeom]
    visuals: List[UrdfGeom]
    mass: Optional[float] = None
    com: Optional[np.ndarray] = None
    inertia: Optional[np.ndarray] = None   # ixx iyy izz ixy ixz iyz


@dataclasses.dataclass
class UrdfJoint:
    name: str
    type: str
    parent: str
    child: str
    xyz: np.ndarray
    rpy: np.ndarray
    axis: np.ndarray
    lower: float = 0.0
    upper: float = 0.0
    effort: float = 0.0
    mimic: Optional[str] = None
    multiplier: float = 1.0
    offset: float = 0.0


@dataclasses.dataclass
class UrdfModel:
    name: str
    links: Dict[str, UrdfLink]
    joints: List[UrdfJoint]

    @property
    def root(self) -> str:
        children = {j.child for j in self.joints}
        roots = [n for n in self.links if n not in children]
        if len(roots) != 1:
            raise ValueError(f"URDF {self.name}: expected one root link, found {roots}")
        return roots[0]

    def children(self, link: str) -> List[UrdfJoint]:
        return [j for j in self.joints if j.parent == link]

    def joint(self, name: str) -> UrdfJoint:
        for j in self.joints:
            if j.name == name:
                return j
        raise KeyError(name)

    def actuated_joints(self) -> List[UrdfJoint]:
        """Movable joints that follow no other (the DoFs), in file order."""
        return [j for j in self.joints if j.type in ("revolute", "prismatic", "continuous") and j.mimic is None]


def _floats(text, n, default):
    if text is None:
        return np.array(default, dtype=float)
    v = np.array([float(x) for x in text.split()], dtype=float)
    if v.shape != (n,):
        raise ValueError(f"URDF: expected {n} numbers, got {text!r}")
    return v


def _element(el: ET.Element) -> str:
    name = el.get("name")
    return f"<{el.tag}>" if name is None else f"<{el.tag} name={name!r}>"


def _attribute(el: ET.Element, name: str, path: Path) -> str:
    value = el.get(name)
    if value is None:
        raise ValueError(f"read_urdf: {path}: {_element(el)} has no {name!r} attribute")
    return value


def _child(el: ET.Element, tag: str, path: Path) -> ET.Element:
    child = el.find(tag)
    if child is None:
        raise ValueError(f"read_urdf: {path}: {_element(el)} has no <{tag}>")
    return child


def _origin(el):
    o = el.find("origin") if el is not None else None
    if o is None:
        return np.zeros(3), np.zeros(3)
    return _floats(o.get("xyz"), 3, [0, 0, 0]), _floats(o.get("rpy"), 3, [0, 0, 0])


def _geom(el, base_dir: Path, materials: Dict[str, tuple]) -> Optional[UrdfGeom]:
    g = el.find("geometry")
    if g is None or len(g) == 0:
        return None
    shape = g[0]
    xyz, rpy = _origin(el)
    rgba = None
    material = el.find("material")
    if material is not None:
        color = material.find("color")
        rgba = (tuple(_floats(color.get("rgba"), 4, [0.5, 0.5, 0.5, 1])) if color is not None
                else materials.get(material.get("name")))
    if shape.tag == "box":
        return UrdfGeom("box", tuple(_floats(shape.get("size"), 3, None)), xyz, rpy, rgba=rgba)
    if shape.tag == "cylinder":
        return UrdfGeom("cylinder", (float(shape.get("radius")), float(shape.get("length"))), xyz, rpy, rgba=rgba)
    if shape.tag == "sphere":
        return UrdfGeom("sphere", (float(shape.get("radius")),), xyz, rpy, rgba=rgba)
    if shape.tag == "mesh":
        name = shape.get("filename", "")
        if name.startswith("package://"):
            name = name[len("package://"):].split("/", 1)[-1]
        path = name if os.path.isabs(name) else str((base_dir / name).resolve())
        scale = tuple(_floats(shape.get("scale"), 3, [1, 1, 1]))
        return UrdfGeom("mesh", (), xyz, rpy, mesh=path, scale=scale, rgba=rgba)
    raise ValueError(f"URDF: unsupported geometry <{shape.tag}>")


def read_urdf(path) -> UrdfModel:
    """Parse a URDF file into plain data (links with geometry and inertia, joints with origin,
    axis, limits and mimic). ValueError naming the file on malformed input."""
    path = Path(path)
    if not path.is_file():
        raise ValueError(f"read_urdf: path {str(path)!r} is not a file")
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as e:
        raise ValueError(f"read_urdf: {path}: not valid XML ({e})") from None
    materials = {}
    for mat in root.findall("material"):
        color = mat.find("color")
        if color is not None:
            materials[_attribute(mat, "name", path)] = tuple(_floats(color.get("rgba"), 4, [0.5, 0.5, 0.5, 1]))
    links = {}
    for l in root.findall("link"):
        link = UrdfLink(_attribute(l, "name", path), [], [])
        for c in l.findall("collision"):
            g = _geom(c, path.parent, materials)
            if g is not None:
                link.collisions.append(g)
        for v in l.findall("visual"):
            g = _geom(v, path.parent, materials)
            if g is not None:
                link.visuals.append(g)
        # collision shapes carry no material in URDF: they take the link's visual colour
        colour = next((g.rgba for g in link.visuals if g.rgba is not None), None)
        for g in link.collisions:
            if g.rgba is None:
                g.rgba = colour
        inertial = l.find("inertial")
        mass = inertial.find("mass") if inertial is not None else None
        if inertial is not None and mass is not None:
            link.mass = float(_attribute(mass, "value", path))
            link.com = _origin(inertial)[0]
            i = inertial.find("inertia")
            if i is not None:
                link.inertia = np.array([float(i.get(k, 0)) for k in ("ixx", "iyy", "izz", "ixy", "ixz", "iyz")])
        links[link.name] = link
    joints = []
    for j in root.findall("joint"):
        xyz, rpy = _origin(j)
        axis = j.find("axis")
        limit = j.find("limit")
        mimic = j.find("mimic")
        joints.append(UrdfJoint(
            name=_attribute(j, "name", path), type=_attribute(j, "type", path),
            parent=_attribute(_child(j, "parent", path), "link", path),
            child=_attribute(_child(j, "child", path), "link", path), xyz=xyz, rpy=rpy,
            axis=_floats(axis.get("xyz") if axis is not None else None, 3, [1, 0, 0]),
            lower=float(limit.get("lower", 0)) if limit is not None else 0.0,
            upper=float(limit.get("upper", 0)) if limit is not None else 0.0,
            effort=float(limit.get("effort", 0)) if limit is not None else 0.0,
            mimic=mimic.get("joint") if mimic is not None else None,
            multiplier=float(mimic.get("multiplier", 1)) if mimic is not None else 1.0,
            offset=float(mimic.get("offset", 0)) if mimic is not None else 0.0))
    model = UrdfModel(root.get("name", path.stem), links, joints)
    _ = model.root
    return model


def matrix_quat(r) -> np.ndarray:
    """Unit quaternion (w, x, y, z), MuJoCo's order, of a rotation matrix."""
    r = np.asarray(r, dtype=float)
    w = np.sqrt(max(0.0, 1 + r[0, 0] + r[1, 1] + r[2, 2])) / 2
    x = np.sqrt(max(0.0, 1 + r[0, 0] - r[1, 1] - r[2, 2])) / 2
    y = np.sqrt(max(0.0, 1 - r[0, 0] + r[1, 1] - r[2, 2])) / 2
    z = np.sqrt(max(0.0, 1 - r[0, 0] - r[1, 1] + r[2, 2])) / 2
    x = np.copysign(x, r[2, 1] - r[1, 2])
    y = np.copysign(y, r[0, 2] - r[2, 0])
    z = np.copysign(z, r[1, 0] - r[0, 1])
    q = np.array([w, x, y, z])
    return q / np.linalg.norm(q)


def fmt(v) -> str:
    return " ".join(f"{float(x):.9g}" for x in np.ravel(v))


def _place(el: ET.Element, xyz, rpy) -> None:
    if np.any(xyz):
        el.set("pos", fmt(xyz))
    if np.any(rpy):
        el.set("quat", fmt(matrix_quat(rpy_matrix(rpy))))


#: Body names MuJoCo reserves: its world body is "world" ("repeated name 'world' in body" for a
#: URDF link of that name).
RESERVED_BODY_NAMES = ("world",)


def body_names(model: UrdfModel, prefix: str = "", reserved=RESERVED_BODY_NAMES) -> Dict[str, str]:
    """{link: MJCF body name}: ``prefix`` + the link's name, or, for a name in ``reserved``,
    that name + ``_link`` (+ ``_`` until it is no other link's)."""
    taken = {prefix + n for n in model.links} | set(reserved)
    out = {}
    for link in model.links:
        name = prefix + link
        if name in reserved:
            name += "_link"
            while name in taken:
                name += "_"
            taken.add(name)
        out[link] = name
    return out


@dataclasses.dataclass
class GeomStyle:
    """Contact filter and look of the generated geoms (MuJoCo's contype / conaffinity bits)."""

    contype: int = 1
    conaffinity: int = 1
    rgba: Tuple[float, float, float, float] = (0.7, 0.7, 0.72, 1.0)
    density: float = 1000.0


def build_body_tree(model: UrdfModel, assets: ET.Element, style: GeomStyle = GeomStyle(),
                    root: Optional[str] = None, prefix: str = "", joint_damping: float = 0.1,
                    joint_armature: float = 0.001, reserved=RESERVED_BODY_NAMES) -> ET.Element:
    """The MJCF ``<body>`` of ``root`` (default: the URDF root link) with its subtree, bodies
    named by ``body_names(model, prefix, reserved)``. Meshes are added to ``assets``: a geom's
    ``hull`` as vertex and face data, else its file. The root body gets no joint: the caller
    places it (fixed, free or welded). Collision geometry is used for both contact and looks."""
    root = root or model.root
    names = body_names(model, prefix, reserved)
    meshes: Dict[Tuple[str, Tuple[float, ...], bool], str] = {}

    def add_geoms(body: ET.Element, link: UrdfLink) -> None:
        geoms = link.collisions or []
        for k, g in enumerate(geoms):
            el = ET.SubElement(body, "geom", name=f"{prefix}{link.name}_{k}")
            _place(el, g.xyz, g.rpy)
            if g.kind == "box":
                el.set("type", "box"); el.set("size", fmt(np.asarray(g.size) / 2))
            elif g.kind == "cylinder":
                el.set("type", "cylinder"); el.set("size", fmt([g.size[0], g.size[1] / 2]))
            elif g.kind == "sphere":
                el.set("type", "sphere"); el.set("size", fmt(g.size))
            else:
                assert g.mesh is not None, g  # _geom sets the path of every mesh
                key = (g.mesh, tuple(g.scale), g.hull is not None)
                if key not in meshes:
                    meshes[key] = f"{prefix}mesh{len(meshes)}"
                    if g.hull is None:
                        ET.SubElement(assets, "mesh", name=meshes[key], file=g.mesh, scale=fmt(g.scale))
                    else:  # already scaled
                        ET.SubElement(assets, "mesh", name=meshes[key], vertex=fmt(g.hull[0]),
                                      face=" ".join(str(int(i)) for i in np.ravel(g.hull[1])))
                el.set("type", "mesh"); el.set("mesh", meshes[key])
            el.set("contype", str(style.contype)); el.set("conaffinity", str(style.conaffinity))
            el.set("rgba", fmt(g.rgba if g.rgba is not None else style.rgba))
            el.set("density", fmt([style.density]))
        if link.mass is not None:
            inertial = ET.SubElement(body, "inertial", pos=fmt(link.com), mass=fmt([max(link.mass, 1e-6)]))
            i = link.inertia if link.inertia is not None else np.full(6, 0.0)
            if np.all(i[3:] == 0):
                inertial.set("diaginertia", fmt(np.maximum(i[:3], 1e-8)))
            else:
                inertial.set("fullinertia", fmt([max(i[0], 1e-8), max(i[1], 1e-8), max(i[2], 1e-8), i[3], i[4], i[5]]))

    def build(link_name: str, joint: Optional[UrdfJoint]) -> ET.Element:
        body = ET.Element("body", name=names[link_name])
        if joint is not None:
            _place(body, joint.xyz, joint.rpy)
            if joint.type in ("revolute", "continuous", "prismatic"):
                el = ET.SubElement(body, "joint", name=prefix + joint.name,
                                   type="slide" if joint.type == "prismatic" else "hinge",
                                   axis=fmt(joint.axis), damping=fmt([joint_damping]),
                                   armature=fmt([joint_armature]))
                if joint.type != "continuous" and not mimic_limits_ignored(model, joint):
                    el.set("range", fmt([joint.lower, joint.upper])); el.set("limited", "true")
            elif joint.type != "fixed":
                raise ValueError(f"URDF {model.name}: joint {joint.name} of type {joint.type} is not supported")
        link = model.links[link_name]
        add_geoms(body, link)
        has_dof = joint is not None and joint.type != "fixed"
        if has_dof and link.mass is None and not link.collisions:
            # MuJoCo refuses massless moving bodies; a gram at the joint changes nothing.
            ET.SubElement(body, "inertial", pos="0 0 0", mass="0.001", diaginertia="1e-7 1e-7 1e-7")
        for child in model.children(link_name):
            body.append(build(child.child, child))
        # a link without geometry or DoF (a frame such as a fingertip or TCP) also gets a site
        if not link.collisions and not has_dof:
            ET.SubElement(body, "site", name=prefix + link_name, size="0.003", rgba="1 0 0 0")
        return body

    return build(root, None)


def mimic_limits_ignored(model: UrdfModel, joint: UrdfJoint) -> bool:
    """Whether a mimic joint's own limits hold the closing it mimics at open (its leader an
    actuated joint, q = 0 open and +q closing; the limits admit 0 but nothing above): the
    planner's loader ignores them then (hand_urdf.cpp, narrow_dof_limits), as ROS's tools ignore a mimic joint's limits (the
    official Robotiq 2F-85 description: inner fingers 0 .. 0.8757 rad at multiplier -1), and so
    does the rig, leaving the joint unlimited, held to its leader by its equality."""
    if joint.mimic is None or joint.multiplier == 0:
        return False
    lead = next((j for j in model.joints if j.name == joint.mimic), None)
    if lead is None or lead.mimic is not None:
        return False
    lo, hi = sorted(((joint.lower - joint.offset) / joint.multiplier, (joint.upper - joint.offset) / joint.multiplier))
    return lead.upper > 1e-9 and lo <= 1e-9 and abs(hi) <= 1e-9


def mimic_equalities(model: UrdfModel, prefix: str = "", solref: str = "0.005 1") -> List[ET.Element]:
    """One ``<joint>`` equality per mimic joint: q = offset + multiplier q_master."""
    out = []
    for j in model.joints:
        if j.mimic is not None:
            out.append(ET.Element("joint", name=f"{prefix}mimic_{j.name}", joint1=prefix + j.name,
                                  joint2=prefix + j.mimic, polycoef=fmt([j.offset, j.multiplier, 0, 0, 0]),
                                  solref=solref))
    return out


__all__ = ["UrdfModel", "UrdfLink", "UrdfJoint", "UrdfGeom", "GeomStyle", "read_urdf", "rpy_matrix",
           "matrix_quat", "build_body_tree", "body_names", "RESERVED_BODY_NAMES", "mimic_equalities", "mimic_limits_ignored", "fmt"]
