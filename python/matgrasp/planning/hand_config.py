"""A hand from its own URDF: a small hand description (a dict or a TOML file) says, in the URDF's
own terms, where the grasp frame is, which way each joint closes and from where, and how joints
are coupled; the URDF is then rewritten into matgrasp's conventions (q = 0 open, +q closes, a
``gcp`` link, mesh paths resolved) and handed to the C++ loader as text, so nothing is written
to disk.

The rewrite keeps every link frame where the URDF puts it: joint i of the normalised hand at
q' is the URDF's joint at ``q = open + close * q'`` (mimic joints follow their leader through
the same map), so link poses agree exactly and ``HandDescription.urdf_joint_values`` turns a
planned grasp's joint values back into the URDF's.

Hand file keys (all optional; docs/hands.md)::

    name = "my_hand"              # default: the URDF's robot name
    squeeze = 0.15                # rad (or m) past contact when executing; default SQUEEZE
    max_effort = 0.7              # N m (N for a sliding DoF) each DoF's actuator presses with at
                                  # most, from the hand's published figures; default: the
                                  # simulator's (PhysicsSettings.hand_max_torque)
    [grasp_frame]
    link = "palm"                 # default: the URDF's "gcp" link if it has one, else required
    xyz = [0, 0, 0.1]             # offset in that link, metres; default 0
    rpy = [0, 0, 0]               # radians; default 0
    approach = [0, 0, 1]          # approach axis in the offset frame; default +z
    closing = [1, 0, 0]           # the axis the fingers close along; default from their motion
    [joints.<joint>]              # an actuated joint (no <mimic>, not coupled)
    close = -1                    # +1, -1, or 0 (held at its open value); default: the side of
                                  # `open` with the larger range
    open = 0.0                    # default: 0 clipped into the limits
    [couplings.<joint>]           # <joint> follows another: q = multiplier * q_joint + offset
    joint = "<leader>"
    multiplier = 1.0
    offset = 0.0
"""

from __future__ import annotations

import dataclasses
import math
import os
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path
from typing import Dict, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

#: The keys a hand file may hold, per table; anything else is an error naming it.
TOP_KEYS = ("name", "squeeze", "max_effort", "grasp_frame", "joints", "couplings")
FRAME_KEYS = ("link", "xyz", "rpy", "approach", "closing")
JOINT_KEYS = ("close", "open")
COUPLING_KEYS = ("joint", "multiplier", "offset")

#: The names the rewrite adds; a URDF that already uses them for something else is refused.
GCP_LINK = "gcp"
GCP_JOINT = "matgrasp_gcp_fixed"

_MOVABLE = ("revolute", "continuous", "prismatic")


@dataclass(frozen=True)
class JointMap:
    """How one URDF joint is driven by the normalised hand: ``q = open + close * q'``, where q'
    is the normalised joint's value; close 0 means held at ``open`` (a fixed joint now)."""
    name: str
    type: str          # the URDF's joint type
    open: float
    close: int         # +1, -1, 0 for actuated joints; +1 for coupled ones
    leader: Optional[str] = None   # the actuated URDF joint it follows (coupled / mimic joints)
    multiplier: float = 1.0        # URDF terms: q = multiplier * q_leader + offset
    offset: float = 0.0


@dataclass(frozen=True)
class HandDescription:
    """What load_hand(..., config=) made of a URDF and its hand file."""
    urdf: str                       # the URDF file
    config_source: str              # the hand file, or "config dict"
    name: str
    squeeze: float
    grasp_link: str
    grasp_offset: np.ndarray        # (4, 4) gcp in grasp_link: offset and approach alignment
    joints: Dict[str, JointMap]     # every movable URDF joint
    dof_names: Tuple[str, ...]      # the normalised hand's DoFs (URDF joint names)
    mesh_files: Dict[str, str] = field(default_factory=dict)  # URDF filename -> resolved file
    normalised_urdf: str = ""       # the rewritten URDF text the hand was built from (the simulator's too)
    max_effort: Optional[float] = None  # N m (N sliding) per DoF actuator; None: the simulator's default

    def urdf_joint_values(self, dofs) -> Dict[str, float]:
        """{URDF joint name: value} for the normalised hand's (num_dofs,) DoF values: what to
        command a robot or simulator that uses the URDF as published."""
        d = np.asarray(dofs, dtype=float)
        if d.shape != (len(self.dof_names),):
            raise ValueError(f"urdf_joint_values: expected ({len(self.dof_names)},) DoF values, got {d.shape}")
        norm = dict(zip(self.dof_names, d))
        out = {}
        for name, j in self.joints.items():
            if j.leader is None:
                out[name] = j.open + j.close * norm.get(name, 0.0)
            else:
                lead = self.joints[j.leader]
                out[name] = j.multiplier * (lead.open + lead.close * norm.get(j.leader, 0.0)) + j.offset
        return out

    def dofs_from_urdf(self, values: Mapping[str, float]) -> np.ndarray:
        """The inverse for the actuated joints: (num_dofs,) normalised DoF values from
        {URDF joint name: value}; joints not given are taken as open."""
        out = np.zeros(len(self.dof_names))
        for i, n in enumerate(self.dof_names):
            j = self.joints[n]
            if n in values:
                out[i] = (float(values[n]) - j.open) * j.close
        return out


class _Where:
    """Names the config in errors: the hand file (or "config dict") and the URDF."""

    def __init__(self, config_source: str, urdf: str):
        self.config = config_source if config_source != "config dict" else f"hand config (dict) for {urdf}"
        self.urdf = urdf

    def error(self, key: str, what: str) -> ValueError:
        return ValueError(f"{self.config}: {key}: {what}")


def read_config(config) -> Tuple[dict, str]:
    """(the hand description as a dict, where it came from) from a dict or a TOML file path."""
    if config is None:
        return {}, "config dict"
    if isinstance(config, Mapping):
        return dict(config), "config dict"
    if isinstance(config, (str, os.PathLike)):
        path = os.fspath(config)
        if not path.lower().endswith(".toml"):
            raise ValueError(f"{path}: a hand file must be TOML (*.toml)")
        import tomllib
        try:
            with open(path, "rb") as f:
                return tomllib.load(f), path
        except FileNotFoundError:
            raise ValueError(f"{path}: no such hand file") from None
        except tomllib.TOMLDecodeError as e:
            raise ValueError(f"{path}: not valid TOML ({e})") from None
    raise ValueError(f"load_hand: config must be a dict or a path to a .toml file, got {type(config).__name__}")


def _check_keys(table, known, prefix: str, where: _Where):
    if not isinstance(table, Mapping):
        raise where.error(prefix or "config", f"expected a table, got {table!r}")
    unknown = sorted(k for k in table if k not in known)
    if unknown:
        names = ", ".join(f"{prefix}.{k}" if prefix else k for k in unknown)
        raise ValueError(f"{where.config}: unknown key{'s' if len(unknown) > 1 else ''} {names} "
                         f"(known{' in ' + prefix if prefix else ''}: {', '.join(known)})")


def _number(value, key: str, where: _Where) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise where.error(key, f"expected a finite number, got {value!r}")
    return float(value)


def _vector(value, key: str, where: _Where, unit: bool = False) -> np.ndarray:
    if (not isinstance(value, (list, tuple)) or len(value) != 3
            or any(isinstance(v, bool) or not isinstance(v, (int, float)) for v in value)):
        raise where.error(key, f"expected three numbers [x, y, z], got {value!r}")
    v = np.asarray(value, dtype=float)
    if not np.all(np.isfinite(v)):
        raise where.error(key, f"expected finite numbers, got {value!r}")
    if unit:
        n = np.linalg.norm(v)
        if n < 1e-12:
            raise where.error(key, f"an axis must not be zero, got {value!r}")
        v = v / n
    return v


# --- small rigid-body helpers (URDF conventions: rpy = fixed-axis roll, pitch, yaw) ----------

def rpy_matrix(rpy) -> np.ndarray:
    """URDF's fixed-axis roll, pitch, yaw: R = Rz(yaw) Ry(pitch) Rx(roll) (also the
    simulator's URDF reader's)."""
    r, p, y = rpy
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


def _matrix_rpy(R) -> Tuple[float, float, float]:
    # The inverse of rpy_matrix; at pitch +-90 deg roll is folded into yaw.
    sp = -R[2, 0]
    if abs(sp) < 1.0 - 1e-12:
        return math.atan2(R[2, 1], R[2, 2]), math.asin(sp), math.atan2(R[1, 0], R[0, 0])
    yaw = math.atan2(-R[0, 1], R[1, 1])
    return 0.0, math.copysign(math.pi / 2, sp), yaw


def _axis_angle(axis, angle) -> np.ndarray:
    a = np.asarray(axis, dtype=float)
    a = a / np.linalg.norm(a)
    K = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + math.sin(angle) * K + (1 - math.cos(angle)) * K @ K


def _transform(xyz, R) -> np.ndarray:
    T = np.eye(4)
    T[:3, :3] = R
    T[:3, 3] = xyz
    return T


def _origin(el) -> np.ndarray:
    o = el.find("origin")
    xyz = [float(v) for v in (o.get("xyz", "0 0 0") if o is not None else "0 0 0").split()]
    rpy = [float(v) for v in (o.get("rpy", "0 0 0") if o is not None else "0 0 0").split()]
    return _transform(xyz, rpy_matrix(rpy))


def _set_origin(el, T):
    o = el.find("origin")
    if o is None:
        o = ET.SubElement(el, "origin")
    o.set("xyz", " ".join(repr(float(v)) for v in T[:3, 3]))
    o.set("rpy", " ".join(repr(float(v)) for v in _matrix_rpy(T[:3, :3])))


def _fmt(v: float) -> str:
    return repr(float(v))


# --- the rewrite ---------------------------------------------------------------------------

def _resolve_mesh(filename: str, link: str, urdf_dir: Path, package_dirs: Sequence[Path], urdf: str) -> str:
    tried: List[Path] = []
    if filename.startswith("package://"):
        rest = filename[len("package://"):]
        pkg, _, sub = rest.partition("/")
        for d in package_dirs:
            tried += [d / pkg / sub, d / sub] if d.name != pkg else [d / sub]
    elif filename.startswith("file://"):
        tried.append(Path(filename[len("file://"):]))
    else:
        p = Path(filename)
        tried += [p] if p.is_absolute() else [urdf_dir / p] + [d / p for d in package_dirs]
    for p in tried:
        if p.is_file():
            return str(p.resolve())
    dirs = ", ".join(str(d) for d in package_dirs)
    raise ValueError(f"{urdf}: link '{link}': collision mesh '{filename}' not found (looked in "
                     f"{', '.join(dict.fromkeys(str(t) for t in tried))}; package_dirs: [{dirs}])")


def _default_package_dirs(urdf_dir: Path) -> List[Path]:
    # "beside the URDF", and the package layouts <pkg>/urdf/x.urdf + <pkg>/meshes/... that
    # package:// paths usually assume; then ROS's own search path, where a URDF written by
    # xacro outside its package finds it
    dirs = [urdf_dir, urdf_dir.parent, urdf_dir.parent.parent]
    dirs += [Path(d).resolve() for d in os.environ.get("ROS_PACKAGE_PATH", "").split(os.pathsep) if d]
    return list(dict.fromkeys(dirs))


def resolve_mesh_paths(root, urdf: str, package_dirs) -> Dict[str, str]:
    """Rewrites every collision <mesh filename> of the parsed URDF to an absolute path;
    returns {as written: resolved}. Visual meshes are left alone (the planner never reads them)."""
    urdf_dir = Path(urdf).resolve().parent
    dirs = _default_package_dirs(urdf_dir) if package_dirs is None else [
        Path(os.fspath(d)).resolve() for d in ([package_dirs] if isinstance(package_dirs, (str, os.PathLike)) else package_dirs)]
    found = {}
    for link in root.findall("link"):
        for mesh in link.findall("collision/geometry/mesh"):
            name = mesh.get("filename")
            if not name:
                continue  # the C++ loader names a mesh without a filename
            path = _resolve_mesh(name, link.get("name", "?"), urdf_dir, dirs, urdf)
            found[name] = path
            mesh.set("filename", path)
    return found


def _parse_urdf(urdf: str):
    try:
        tree = ET.parse(urdf)
    except FileNotFoundError:
        raise ValueError(f"{urdf}: no such URDF file") from None
    except ET.ParseError as e:
        raise ValueError(f"{urdf}: not well-formed XML: {e}") from None
    root = tree.getroot()
    if root.tag != "robot":
        raise ValueError(f"{urdf}: not a URDF: no <robot> element")
    return root


def _check_joint_values(root, urdf: str) -> None:
    """Every number the rewrite reads from the URDF's joints, checked before it reads them, so a
    bad value is a ValueError naming the file, the joint and the attribute (not Python's "could
    not convert string to float"): origin xyz / rpy and axis xyz three numbers, limit lower <=
    upper, mimic multiplier / offset numbers. The C++ loader refuses the same URDF without a
    hand file; the rewrite must not turn it into a valid one (inverted limits sorted, say)."""
    def numbers(text):
        try:
            values = [float(v) for v in text.split()]
        except ValueError:
            return None
        return values if all(math.isfinite(v) for v in values) else None

    for j in root.findall("joint"):
        name = j.get("name")
        at = f"{urdf}: joint '{name}'"
        for tag, attrs, count in (("origin", ("xyz", "rpy"), 3), ("axis", ("xyz",), 3),
                                  ("limit", ("lower", "upper"), 1), ("mimic", ("multiplier", "offset"), 1)):
            el = j.find(tag)
            for attr in attrs:
                text = None if el is None else el.get(attr)
                if text is None:
                    continue
                values = numbers(text)
                if values is None or len(values) != count:
                    need = "three numbers" if count == 3 else "a finite number"
                    hint = " (a xacro expression: run xacro on the file first)" if "$" in text else ""
                    raise ValueError(f'{at}: <{tag} {attr}="{text}"> must be {need}{hint}')
        lim = j.find("limit")
        if j.get("type") in ("revolute", "prismatic") and lim is not None:
            lo, hi = float(lim.get("lower", "0")), float(lim.get("upper", "0"))
            if lo > hi:
                raise ValueError(f"{at}: limits must be finite with lower <= upper, got {lim.get('lower')} .. "
                                 f"{lim.get('upper')}")


def _limits(j) -> Tuple[float, float]:
    if j.get("type") == "continuous":
        return -math.pi, math.pi
    lim = j.find("limit")
    if lim is None:
        raise ValueError(f"joint '{j.get('name')}': no <limit>")
    return float(lim.get("lower", "0")), float(lim.get("upper", "0"))


def normalise_urdf(urdf: str, cfg: dict, source: str, package_dirs=None) -> Tuple[str, "HandDescription", Optional[np.ndarray]]:
    """The URDF rewritten to matgrasp's conventions as XML text, what was done, and, where the
    hand file gives no closing axis, the offset frame (4, 4) in its link in which load_hand
    infers one (closing_axis); None otherwise."""
    where = _Where(source, urdf)
    _check_keys(cfg, TOP_KEYS, "", where)
    frame = cfg.get("grasp_frame", {})
    _check_keys(frame, FRAME_KEYS, "grasp_frame", where)
    joints_cfg = cfg.get("joints", {})
    _check_keys(joints_cfg, tuple(joints_cfg) if isinstance(joints_cfg, Mapping) else (), "joints", where)
    couplings = cfg.get("couplings", {})
    _check_keys(couplings, tuple(couplings) if isinstance(couplings, Mapping) else (), "couplings", where)

    root = _parse_urdf(urdf)
    _check_joint_values(root, urdf)
    links = [l.get("name") for l in root.findall("link")]
    joints = {j.get("name"): j for j in root.findall("joint")}
    urdf_name = Path(urdf).name

    # couplings first: they decide which joints are actuated
    for name, c in couplings.items():
        key = f"couplings.{name}"
        _check_keys(c, COUPLING_KEYS, key, where)
        if name not in joints:
            raise where.error(key, f"'{name}' is not a joint of {urdf_name} (joints: {', '.join(joints)})")
        if joints[name].get("type") not in _MOVABLE:
            raise where.error(key, f"'{name}' is a {joints[name].get('type')} joint; only movable joints can be coupled")
        if "joint" not in c:
            raise where.error(f"{key}.joint", "missing: the joint that it follows")
        lead = c["joint"]
        if lead not in joints or joints[lead].get("type") not in _MOVABLE:
            raise where.error(f"{key}.joint", f"'{lead}' is not a movable joint of {urdf_name}")
        mult = _number(c.get("multiplier", 1.0), f"{key}.multiplier", where)
        off = _number(c.get("offset", 0.0), f"{key}.offset", where)
        m = joints[name].find("mimic")
        if m is None:
            m = ET.SubElement(joints[name], "mimic")
        m.attrib.clear()
        m.set("joint", lead); m.set("multiplier", _fmt(mult)); m.set("offset", _fmt(off))

    maps: Dict[str, JointMap] = {}
    movable = [n for n, j in joints.items() if j.get("type") in _MOVABLE]
    actuated = [n for n in movable if joints[n].find("mimic") is None]
    for name in joints_cfg:
        key = f"joints.{name}"
        if name not in joints:
            raise where.error(key, f"'{name}' is not a joint of {urdf_name} (movable joints: {', '.join(movable)})")
        if name not in actuated:
            why = "a fixed joint" if name not in movable else "coupled to another joint (<mimic> or couplings): it follows its leader"
            raise where.error(key, f"'{name}' is {why}; give close and open for actuated joints only")
    for name in actuated:
        key = f"joints.{name}"
        jc = joints_cfg.get(name, {})
        _check_keys(jc, JOINT_KEYS, key, where)
        try:
            lo, hi = _limits(joints[name])
        except ValueError as e:
            raise ValueError(f"{urdf}: {e}") from None
        if "open" in jc:
            open_ = _number(jc["open"], f"{key}.open", where)
            if not lo - 1e-12 <= open_ <= hi + 1e-12:
                raise where.error(f"{key}.open", f"{open_!r} is outside the joint's limits {lo!r} .. {hi!r} in {urdf_name}")
        else:
            open_ = min(max(0.0, lo), hi)
        if "close" in jc:
            close = jc["close"]
            if isinstance(close, bool) or close not in (1, -1, 0):
                raise where.error(f"{key}.close", f"expected +1, -1 or 0 (held open), got {close!r}")
            close = int(close)
            if close and (hi - open_ if close > 0 else open_ - lo) <= 0:
                raise where.error(f"{key}.close", f"{close:+d} cannot close: the joint is at its limit "
                                  f"({'upper' if close > 0 else 'lower'} = {hi if close > 0 else lo!r}) when open")
        else:
            up, down = hi - open_, open_ - lo
            if hi - lo <= 0:
                raise ValueError(f"{urdf}: joint '{name}': its limits {lo!r} .. {hi!r} leave it no motion (a "
                                 f"revolute or prismatic joint needs <limit lower=... upper=...>; URDF reads a "
                                 f"missing one as 0), or hold it with {key}.close = 0")
            if abs(up - down) <= 1e-9 * max(1.0, up + down):
                raise ValueError(f"{where.config}: {key}.close: needed: the joint's limits {lo!r} .. {hi!r} in {urdf} "
                                 f"are symmetric about its open value {open_!r}, so its closing direction "
                                 f"cannot be told (give +1, -1, or 0 to hold it open)")
            close = 1 if up > down else -1
        maps[name] = JointMap(name, joints[name].get("type"), open_, close)

    # mimic / coupled joints: through any chain to an actuated leader, in URDF terms
    def leader_of(name, seen):
        m = joints[name].find("mimic")
        if m is None:
            return name, 1.0, 0.0
        target = m.get("joint")
        if target not in joints or joints[target].get("type") not in _MOVABLE:
            raise ValueError(f"{urdf}: joint '{name}' mimics '{target}', which is not a movable joint")
        if target in seen:
            raise ValueError(f"{urdf}: <mimic> loop: {' -> '.join(seen + [target])}")
        lead, mult, off = leader_of(target, seen + [target])
        k, c = float(m.get("multiplier", "1")), float(m.get("offset", "0"))
        return lead, k * mult, k * off + c  # q = k (mult q_lead + off) + c
    for name in movable:
        if name in maps:
            continue
        lead, mult, off = leader_of(name, [name])
        open_ = mult * maps[lead].open + off
        maps[name] = JointMap(name, joints[name].get("type"), open_, 1 if maps[lead].close else 0, lead, mult, off)

    # rewrite each movable joint so that q' = 0 is its open value and +q' closes
    for name in movable:
        j, jm = joints[name], maps[name]
        ax_el = j.find("axis")
        axis = np.array([float(v) for v in (ax_el.get("xyz", "1 0 0") if ax_el is not None else "1 0 0").split()])
        if not np.all(np.isfinite(axis)) or np.linalg.norm(axis) < 1e-12:
            raise ValueError(f"{urdf}: joint '{name}': zero axis")
        axis = axis / np.linalg.norm(axis)
        motion = (_transform(axis * jm.open, np.eye(3)) if jm.type == "prismatic"
                  else _transform(np.zeros(3), _axis_angle(axis, jm.open)))
        _set_origin(j, _origin(j) @ motion)
        if jm.close == 0:
            # held at its open value: a fixed joint
            j.set("type", "fixed")
            for tag in ("axis", "limit", "mimic", "dynamics", "safety_controller", "calibration"):
                for child in j.findall(tag):
                    j.remove(child)
            continue
        direction = jm.close if jm.leader is None else 1
        if ax_el is None:
            ax_el = ET.SubElement(j, "axis")
        ax_el.set("xyz", " ".join(_fmt(v) for v in direction * axis))
        if jm.type != "continuous":
            try:
                lo, hi = _limits(j)
            except ValueError as e:
                raise ValueError(f"{urdf}: {e}") from None
            a, b = sorted((direction * (lo - jm.open), direction * (hi - jm.open)))
            j.find("limit").set("lower", _fmt(a)); j.find("limit").set("upper", _fmt(b))
        for child in j.findall("safety_controller") + j.findall("calibration"):
            j.remove(child)  # stated in the URDF's joint coordinates, which changed
        m = j.find("mimic")
        if jm.leader is not None:
            m.attrib.clear()
            # q' = multiplier * close_lead * q'_lead in the normalised coordinates
            m.set("joint", jm.leader)
            m.set("multiplier", _fmt(jm.multiplier * maps[jm.leader].close))
            m.set("offset", "0")

    # the grasp frame
    has_gcp = GCP_LINK in links
    if GCP_JOINT in joints or (has_gcp and frame):
        raise where.error("grasp_frame", f"{urdf_name} already has a link '{GCP_LINK}'; either use it "
                          f"(leave grasp_frame out) or rename that link")
    provisional = None
    if not frame and has_gcp:
        grasp_link, offset = GCP_LINK, np.eye(4)
    else:
        if "link" not in frame:
            raise ValueError(f"{where.config}: grasp_frame.link: needed: {urdf_name} has no '{GCP_LINK}' link, so "
                             f"the hand file must name the link the grasp frame is fixed to (links: {', '.join(links)})")
        grasp_link = frame["link"]
        if grasp_link not in links:
            raise where.error("grasp_frame.link", f"'{grasp_link}' is not a link of {urdf_name} (links: {', '.join(links)})")
        xyz = _vector(frame.get("xyz", [0, 0, 0]), "grasp_frame.xyz", where)
        rpy = _vector(frame.get("rpy", [0, 0, 0]), "grasp_frame.rpy", where)
        approach = _vector(frame.get("approach", [0, 0, 1]), "grasp_frame.approach", where, unit=True)
        if "closing" in frame:
            closing = _vector(frame["closing"], "grasp_frame.closing", where, unit=True)
            closing = closing - closing.dot(approach) * approach
            if np.linalg.norm(closing) < 1e-6:
                raise where.error("grasp_frame.closing", "must not be parallel to the approach axis")
        else:
            provisional = _transform(xyz, rpy_matrix(rpy))
            closing = _perpendicular(approach)
        offset = _transform(xyz, rpy_matrix(rpy)) @ _align(approach, closing)
        gl = ET.SubElement(root, "link"); gl.set("name", GCP_LINK)
        gj = ET.SubElement(root, "joint"); gj.set("name", GCP_JOINT); gj.set("type", "fixed")
        ET.SubElement(gj, "parent").set("link", grasp_link)
        ET.SubElement(gj, "child").set("link", GCP_LINK)
        _set_origin(gj, offset)

    squeeze = cfg.get("squeeze")
    if squeeze is not None:
        squeeze = _number(squeeze, "squeeze", where)
        if squeeze < 0:
            raise where.error("squeeze", f"must be >= 0, got {squeeze!r}")
    max_effort = cfg.get("max_effort")
    if max_effort is not None:
        max_effort = _number(max_effort, "max_effort", where)
        if not max_effort > 0:
            raise where.error("max_effort", f"must be > 0 (N m, or N for a sliding DoF), got {max_effort!r}")
    name = cfg.get("name", root.get("name") or Path(urdf).stem)
    if not isinstance(name, str) or not name:
        raise where.error("name", f"expected a non-empty string, got {name!r}")
    root.set("name", name)
    meshes = resolve_mesh_paths(root, urdf, package_dirs)
    dofs = tuple(n for n in joints if n in maps and maps[n].leader is None and maps[n].close != 0)
    from matgrasp.planning.hand import SQUEEZE
    desc = HandDescription(urdf=urdf, config_source=source, name=name,
                           squeeze=SQUEEZE if squeeze is None else squeeze, grasp_link=grasp_link,
                           grasp_offset=offset, joints=maps, dof_names=dofs, mesh_files=meshes,
                           max_effort=max_effort)
    return ET.tostring(root, encoding="unicode"), desc, provisional


def _perpendicular(a) -> np.ndarray:
    # the frame's x made perpendicular to a (its y where x is nearly parallel)
    for e in (np.array([1.0, 0, 0]), np.array([0, 1.0, 0])):
        p = e - e.dot(a) * a
        if np.linalg.norm(p) > 0.1:
            return p / np.linalg.norm(p)
    raise AssertionError("unreachable")


def _align(approach, closing) -> np.ndarray:
    """The rotation whose z is the approach and whose x is the closing axis (made
    perpendicular): the gcp's orientation in the offset frame."""
    z = approach / np.linalg.norm(approach)
    x = closing - closing.dot(z) * z
    x = x / np.linalg.norm(x)
    return _transform(np.zeros(3), np.column_stack([x, np.cross(z, x), z]))


def closing_axis(hand, grasp_link: str, offset_frame: np.ndarray, approach: np.ndarray) -> np.ndarray:
    """The direction the fingers close along, in the grasp frame's offset frame (offset_frame:
    (4, 4) in grasp_link), made perpendicular to the approach: the principal axis of how far
    each moving shape's centre travels from the open to the closed hand (a parallel jaw: its
    stroke; opposed fingers: the line they meet on). Sign: its largest component positive.
    The offset frame's x (or y) where nothing moves across the approach."""
    frame = hand.link_poses()[hand.link_index(grasp_link)] @ offset_frame
    R_inv = frame[:3, :3].T
    open_, closed = hand.shape_poses(hand.open_preshape()), hand.shape_poses(hand.closed_preshape())
    S = np.zeros((3, 3))
    for s, shape in enumerate(hand.collision_shapes):
        if not _moves(hand, shape.link):
            continue
        inner = _inner(shape)
        d = R_inv @ ((closed[s] @ inner)[:3] - (open_[s] @ inner)[:3])
        d = d - d.dot(approach) * approach
        S += np.outer(d, d)
    w, V = np.linalg.eigh(S)
    if w[-1] < 1e-12:
        return _perpendicular(approach)
    x = V[:, -1]
    return x * np.sign(x[np.argmax(np.abs(x))])


def load_hand_with_config(urdf, config=None, package_dirs=None):
    """(HandModel, HandDescription) of a URDF and its hand file; see matgrasp.load_hand."""
    from matgrasp import _core
    urdf = os.fspath(urdf)
    cfg, source = read_config(config)
    xml, desc, provisional = normalise_urdf(urdf, cfg, source, package_dirs)
    mesh_dir = str(Path(urdf).resolve().parent)
    hand = _core._hand_from_urdf_string(xml, urdf, mesh_dir)
    if provisional is not None:
        # no closing axis given: infer it from the provisional hand, then rebuild with it
        approach = _vector(cfg["grasp_frame"].get("approach", [0, 0, 1]), "grasp_frame.approach",
                           _Where(source, urdf), unit=True)
        axis = closing_axis(hand, desc.grasp_link, provisional, approach)
        cfg = dict(cfg, grasp_frame=dict(cfg["grasp_frame"], closing=[float(v) for v in axis]))
        xml, desc, _ = normalise_urdf(urdf, cfg, source, package_dirs)
        hand = _core._hand_from_urdf_string(xml, urdf, mesh_dir)
    if tuple(hand.dof_names) != desc.dof_names:  # the C++ loader numbers DoFs in URDF order too
        raise AssertionError(f"{urdf}: DoFs {hand.dof_names} != {desc.dof_names}")
    return hand, dataclasses.replace(desc, normalised_urdf=xml)


def _inner(shape) -> np.ndarray:
    c = np.asarray(shape.vertices).mean(axis=0) if shape.type.name == "mesh" else np.zeros(3)
    return np.append(c, 1.0)


def _moves(hand, link: int) -> bool:
    joints = hand.joints
    while link > 0:
        j = joints[hand.links[link].parent_joint]
        if j.dof >= 0:
            return True
        link = j.parent_link
    return False
