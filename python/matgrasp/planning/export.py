"""Grasps out of the project: a GraspSet as CSV, as ROS/MoveIt ``moveit_msgs/Grasp`` messages
(YAML) or as GraspIt! world files (XML).

Every export writes the hand base frame in the object frame (``GraspSet.poses``; see
docs/frames.md): CSV and MoveIt in metres with a quaternion (x, y, z, w), GraspIt in
millimetres with a quaternion (w, x, y, z). Quaternions have w >= 0. By default only the
force-closure grasps are written, best epsilon first (``export_order``); ``all=True`` writes
every grasp, force-closure ones first, each ranked by epsilon. Each row, message or world
names the grasp's index in the set.

Joint values are written as the hand's URDF states them, under its joint names: for a hand
loaded with a hand file (a URDF of other conventions, docs/hands.md) the planned DoF values
(q = 0 open, +q closes) are mapped back with ``hand_description(hand).urdf_joint_values``; a
hand in matgrasp's conventions (the bundled ones but allegro_right) maps 1:1.

Files are written atomically (``matgrasp.fileio``): a failed export leaves the old file or
none, never a part of one. Bad input raises ValueError naming the problem.
"""

from __future__ import annotations

import json
import math
import os
import pathlib
from typing import Dict, List, Optional, Sequence

import numpy as np

from matgrasp.fileio import atomic_write

FORMATS = ("csv", "moveit", "graspit")
#: The CSV columns before the hand's DoFs and after them (the DoF columns are named by dof_names).
CSV_POSE_COLUMNS = ("index", "x", "y", "z", "qx", "qy", "qz", "qw")
CSV_QUALITY_COLUMNS = ("epsilon", "volume", "force_closure", "status", "robustness")


# --- choosing and converting -------------------------------------------------------------------

def export_order(grasp_set, all: bool = False) -> np.ndarray:  # noqa: A002 - mirrors --all
    """Indices of the grasps an export writes: the force-closure ones, best epsilon first;
    with ``all`` every grasp, the force-closure ones first, each group by epsilon (largest
    first; ties keep the set's order). Raises ValueError when that leaves nothing."""
    gs = _checked(grasp_set)
    eps = np.asarray(gs.epsilon, dtype=float)
    fc = np.asarray(gs.force_closure, dtype=bool)
    order = np.lexsort((np.arange(len(gs)), -eps, ~fc))  # last key first: closure, epsilon, index
    if not all:
        order = order[fc[order]]
    if not len(order):
        if not len(gs):
            raise ValueError("the grasp set is empty: nothing to export")
        raise ValueError(f"the grasp set has no force-closure grasp ({len(gs)} grasps tried): nothing to export; "
                         "export all of them with all=True (--all)")
    return order.astype(np.int64)


def pose_quaternion(pose) -> np.ndarray:
    """(7,) position x, y, z and unit quaternion qx, qy, qz, qw (w >= 0) of a (4, 4) rigid
    transform."""
    T = np.asarray(pose, dtype=float)
    if T.shape != (4, 4):
        raise ValueError(f"pose_quaternion: expected a (4, 4) transform, got shape {T.shape}")
    return np.concatenate([T[:3, 3], rotation_quaternion(T[:3, :3])])


def rotation_quaternion(R) -> np.ndarray:
    """(4,) unit quaternion x, y, z, w (w >= 0) of a (3, 3) rotation matrix (Shepperd's
    method: the largest of the four diagonal combinations, so no precision is lost near
    any angle)."""
    R = np.asarray(R, dtype=float)
    t = np.trace(R)
    d = np.array([t, R[0, 0], R[1, 1], R[2, 2]])
    k = int(np.argmax(d))
    if k == 0:
        s = 2.0 * math.sqrt(max(1.0 + t, 0.0))
        q = [(R[2, 1] - R[1, 2]) / s, (R[0, 2] - R[2, 0]) / s, (R[1, 0] - R[0, 1]) / s, s / 4]
    elif k == 1:
        s = 2.0 * math.sqrt(max(1.0 + 2 * R[0, 0] - t, 0.0))
        q = [s / 4, (R[0, 1] + R[1, 0]) / s, (R[0, 2] + R[2, 0]) / s, (R[2, 1] - R[1, 2]) / s]
    elif k == 2:
        s = 2.0 * math.sqrt(max(1.0 + 2 * R[1, 1] - t, 0.0))
        q = [(R[0, 1] + R[1, 0]) / s, s / 4, (R[1, 2] + R[2, 1]) / s, (R[0, 2] - R[2, 0]) / s]
    else:
        s = 2.0 * math.sqrt(max(1.0 + 2 * R[2, 2] - t, 0.0))
        q = [(R[0, 2] + R[2, 0]) / s, (R[1, 2] + R[2, 1]) / s, s / 4, (R[1, 0] - R[0, 1]) / s]
    quat = np.asarray(q, dtype=np.float64)
    quat /= np.linalg.norm(quat)
    return -quat if quat[3] < 0 else quat


def approach_in_hand(grasp_set, g: int) -> np.ndarray:
    """(3,) unit approach direction of grasp g in its hand base frame (the gcp's z axis:
    ``approaches`` are in the object frame)."""
    R = np.asarray(grasp_set.poses[g], dtype=float)[:3, :3]
    a = R.T @ np.asarray(grasp_set.approaches[g], dtype=float)
    n = np.linalg.norm(a)
    if not n > 0:
        raise ValueError(f"approaches: grasp {g} has a zero approach direction")
    return a / n


# --- CSV ---------------------------------------------------------------------------------------

def csv_text(grasp_set, all: bool = False, hand=None) -> str:  # noqa: A002
    """The CSV ``export_csv`` writes, as a string."""
    import csv
    import io

    gs = _checked(grasp_set)
    clash = set(gs.dof_names) & set(CSV_POSE_COLUMNS + CSV_QUALITY_COLUMNS)
    if clash:
        raise ValueError(f"dof_names: {sorted(clash)} would repeat a CSV column name")
    out = io.StringIO()
    w = csv.writer(out, lineterminator="\n")
    w.writerow([*CSV_POSE_COLUMNS, *gs.dof_names, *CSV_QUALITY_COLUMNS])
    # The hand is needed only to map DoF values to a hand file's URDF; a set planned without
    # one maps 1:1 and exports without its hand loaded.
    urdf = _urdf_values(gs, _hand_of(gs, hand) if hand is not None or _recorded_config(gs) else None)
    for g in export_order(gs, all):
        q = urdf(gs.joint_values[g])
        w.writerow([int(g), *map(_num, pose_quaternion(gs.poses[g])), *(_num(q[n]) for n in gs.dof_names),
                    _num(gs.epsilon[g]), _num(gs.volume[g]), int(bool(gs.force_closure[g])), str(gs.status[g]),
                    _num(gs.robustness[g])])
    return out.getvalue()


def export_csv(grasp_set, path, all: bool = False, hand=None) -> str:  # noqa: A002
    """Write one row per grasp to ``path`` (.csv): index (in the set), x y z (m) and qx qy qz
    qw of the hand base in the object frame, one column per DoF (named by ``dof_names``, the
    URDF's actuated joints; the URDF's joint value in radians or metres, see the module's
    docstring), epsilon, volume (nan where not computed), force_closure (1/0), status,
    robustness (nan where not computed). Floats are written so they read back exactly.
    ``hand``: as in ``moveit_grasps``; loaded only for a set planned with a hand file.
    Returns the path."""
    return export_grasps(grasp_set, path, "csv", all=all, hand=hand)[0]


# --- ROS / MoveIt ------------------------------------------------------------------------------

def moveit_grasps(grasp_set, all: bool = False, frame: str = "object", hand=None,  # noqa: A002
                  pregrasp_distance: Optional[float] = None, min_distance: Optional[float] = None,
                  retreat: Optional[str] = None, retreat_distance: Optional[float] = None,
                  max_contact_force: float = 0.0, allowed_touch_objects: Optional[Sequence[str]] = None,
                  ros: int = 2) -> List[dict]:
    """The grasps as ``moveit_msgs/Grasp`` messages (plain dicts, field names as in the .msg).

    grasp_pose: the hand base (the end effector's parent link, as MoveIt wants it) in ``frame``,
    the object's frame in the planning scene. pre_grasp_posture: the hand open, as the set's
    ``approach_joint_values`` where it has them, else ``hand.open_preshape()`` (q = 0 for the
    bundled hands); grasp_posture: the planned joint values; both reached in
    ``ExecutionOptions.close_time`` seconds. Both postures name the URDF's joints with the
    URDF's values: a hand in matgrasp's conventions its DoFs (MoveIt sets their ``<mimic>``
    joints); a hand loaded with a hand file every movable joint of its URDF, because a joint
    the hand file holds open or couples is a free joint to MoveIt and must be commanded, and
    listing a ``<mimic>`` joint is harmless (MoveIt sets it from its leader; its pick-and-place
    tutorial lists both finger joints of the panda). pre_grasp_approach: the
    approach direction in the hand base frame (header frame = the hand's root link),
    ``pregrasp_distance`` (default ``ExecutionOptions.pregrasp_distance``) desired and
    ``min_distance`` (default the shortest of ``ExecutionOptions.pregrasp_fallbacks``, the
    nearest pre-grasp the execution still accepts) at least. post_grasp_retreat: ``retreat``
    "lift" (up the table normal the set was planned for, in ``frame``; the default when the
    set has one) or "back" (out along the approach, in the hand base frame; the default
    without a table), ``ExecutionOptions.lift`` metres (desired and minimum: the execution
    always lifts that far). grasp_quality: epsilon. max_contact_force: newtons, <= 0 leaves it
    to MoveIt (disabled). allowed_touch_objects: default ``[frame]`` (the collision object
    usually shares the object frame's name). ros: 1 (durations as secs/nsecs) or 2
    (sec/nanosec). hand: the HandModel (default: loaded as the set records it,
    ``info["hand"]["source"]`` with its hand file ``info["hand"]["config"]`` where it has one;
    a name or URDF path is loaded without a hand file).
    """
    from matgrasp.execution.sequence import ExecutionOptions  # the execution's numbers, read not repeated

    gs = _checked(grasp_set)
    hand = _hand_of(gs, hand)
    ex = ExecutionOptions()
    frame = _frame_name(frame, "frame")
    if ros not in (1, 2):
        raise ValueError(f"ros: expected 1 or 2, got {ros!r}")
    desired = ex.pregrasp_distance if pregrasp_distance is None else _distance(pregrasp_distance, "pregrasp_distance")
    if min_distance is None:
        min_distance = min([d for d in ex.pregrasp_fallbacks if d <= desired] or [desired])
    min_distance = _distance(min_distance, "min_distance")
    if min_distance > desired:
        raise ValueError(f"min_distance: expected <= pregrasp_distance ({desired} m), got {min_distance} m")
    support = (gs.info.get("parameters") or {}).get("support")
    if retreat is None:
        retreat = "lift" if support else "back"
    if retreat not in ("lift", "back"):
        raise ValueError(f"retreat: expected 'lift' or 'back', got {retreat!r}")
    table_up = None
    if retreat == "lift":
        if not support:
            raise ValueError("retreat 'lift': the grasp set was planned without a table, so nothing says which "
                             "way is up in the object frame; use retreat='back'")
        table_up = np.asarray(support[:3], dtype=np.float64)
        table_up = table_up / np.linalg.norm(table_up)
    lift = ex.lift if retreat_distance is None else _distance(retreat_distance, "retreat_distance")
    if not (isinstance(max_contact_force, (int, float)) and math.isfinite(max_contact_force)):
        raise ValueError(f"max_contact_force: expected a finite number of newtons, got {max_contact_force!r}")
    touch = [frame] if allowed_touch_objects is None else [str(s) for s in allowed_touch_objects]
    base = hand.link_names[0]
    duration = _duration(ex.close_time, ros)
    # The posture to approach with: the set's own where it records one (the open hand, fingers
    # that would cross a table curled off it), else the hand's open preshape.
    approach_q = getattr(gs, "approach_joint_values", None)
    if approach_q is None or np.shape(approach_q) != np.shape(gs.joint_values):
        approach_q = np.tile(hand.open_preshape(), (len(gs), 1))
    urdf = _urdf_values(gs, hand)
    names = _posture_joints(gs, hand)
    messages = []
    for g in export_order(gs, all):
        p = pose_quaternion(gs.poses[g])
        a = approach_in_hand(gs, g)
        if table_up is not None:
            up_frame, up = frame, table_up
        else:
            up_frame, up = base, -a
        messages.append({
            "id": f"grasp_{int(g)}",
            "pre_grasp_posture": _posture(names, _at(urdf(approach_q[g]), names), duration),
            "grasp_posture": _posture(names, _at(urdf(gs.joint_values[g]), names), duration),
            "grasp_pose": {"header": {"frame_id": frame},
                           "pose": {"position": dict(zip("xyz", map(float, p[:3]))),
                                    "orientation": dict(zip("xyzw", map(float, p[3:])))}},
            "grasp_quality": float(gs.epsilon[g]),
            "pre_grasp_approach": {"direction": {"header": {"frame_id": base}, "vector": dict(zip("xyz", map(float, a)))},
                                   "desired_distance": float(desired), "min_distance": float(min_distance)},
            "post_grasp_retreat": {"direction": {"header": {"frame_id": up_frame},
                                                 "vector": dict(zip("xyz", map(float, up)))},
                                   "desired_distance": float(lift), "min_distance": float(lift)},
            "max_contact_force": float(max_contact_force),
            "allowed_touch_objects": touch,
        })
    return messages


def moveit_text(grasp_set, all: bool = False, **options) -> str:  # noqa: A002
    """The YAML ``export_moveit`` writes, as a string (options as in ``moveit_grasps``)."""
    gs = _checked(grasp_set)
    messages = moveit_grasps(gs, all=all, **options)
    src = (gs.info.get("object") or {}).get("source", "?")
    lines = ["# moveit_msgs/Grasp[] written by matgrasp " + _version(),
             f"# object: {src}; hand: {(gs.info.get('hand') or {}).get('name', '?')}; poses: hand base in the "
             "object frame (m), see docs/frames.md"]
    for m, g in zip(messages, export_order(gs, all)):
        lines.append(f"# grasp {int(g)}: {gs.status[g]}, epsilon {float(gs.epsilon[g]):.6g}")
        lines += _yaml_item(m)
    return "\n".join(lines) + "\n"


def export_moveit(grasp_set, path, all: bool = False, **options) -> str:  # noqa: A002
    """Write the grasps as a YAML list of ``moveit_msgs/Grasp`` messages to ``path`` (.yaml or
    .yml); options as in ``moveit_grasps`` (frame, hand, pregrasp_distance, min_distance,
    retreat, retreat_distance, max_contact_force, allowed_touch_objects, ros). Returns the path."""
    return export_grasps(grasp_set, path, "moveit", all=all, **options)[0]


# --- GraspIt! ----------------------------------------------------------------------------------

def graspit_world(grasp_set, g: int, hand=None, robot_file: Optional[str] = None,
                  object_file: Optional[str] = None) -> str:
    """The GraspIt! world (XML) of grasp g: the object as the graspable body at the world
    origin (world = object frame), the hand as the robot at the grasp's pose, in GraspIt's
    units: ``<fullTransform>(w x y z)[x y z]</fullTransform>`` with the translation in
    millimetres, ``<dofValues>`` in the set's DoF order (radians; prismatic DoFs in mm).
    GraspIt's dofValues are in its robot model's own DoF coordinates, and matgrasp writes no
    such model: the one a user has is made from the hand's URDF (urdf2graspit, or by hand),
    whose joints read the URDF's values, so each DoF is written as its URDF joint's value
    (``hand_description(hand).urdf_joint_values`` for a hand file's hand, 1:1 otherwise), not
    matgrasp's normalised q; joints a hand file holds open are named, with their values, in
    the world's comment.
    robot_file / object_file: the paths GraspIt resolves against $GRASPIT (defaults
    ``models/robots/<hand name>/<hand name>.xml`` and ``models/objects/<mesh stem>.xml``); a
    GraspIt robot model of the hand with the same DoF order and base frame is needed to open it."""
    from xml.sax.saxutils import escape

    gs = _checked(grasp_set)
    if not (isinstance(g, (int, np.integer)) and 0 <= g < len(gs)):
        raise ValueError(f"grasp: {g!r} is not in the set (0..{len(gs) - 1})")
    hand = _hand_of(gs, hand)
    name = hand.name
    if robot_file is None:
        robot_file = f"models/robots/{name}/{name}.xml"
    if object_file is None:
        src = (gs.info.get("object") or {}).get("source") or "object"
        object_file = f"models/objects/{pathlib.Path(str(src)).stem}.xml"
    prismatic = _prismatic_dofs(hand)
    urdf = _urdf_values(gs, hand)(gs.joint_values[g])
    dofs = [urdf[n] * 1000.0 if p else urdf[n] for n, p in zip(gs.dof_names, prismatic)]
    p = pose_quaternion(gs.poses[g])
    t_mm, q = p[:3] * 1000.0, p[3:]
    transform = (f"({q[3]:+.15f} {q[0]:+.15f} {q[1]:+.15f} {q[2]:+.15f})"
                 f"[{t_mm[0]:+.9f} {t_mm[1]:+.9f} {t_mm[2]:+.9f}]")
    comment = (f"matgrasp {_version()}: grasp {int(g)} of {len(gs)}, {gs.status[g]}, epsilon "
               f"{float(gs.epsilon[g]):.6g}; dofs {' '.join(gs.dof_names)}" + _held_note(hand))
    return "\n".join([
        '<?xml version="1.0" ?>',
        "<world>",
        f"  <!-- {comment.replace('--', '- -')} -->",
        "  <graspableBody>",
        f"    <filename>{escape(str(object_file))}</filename>",
        "    <transform>",
        "      <fullTransform>(+1 +0 +0 +0)[+0 +0 +0]</fullTransform>",
        "    </transform>",
        "  </graspableBody>",
        "  <robot>",
        f"    <filename>{escape(str(robot_file))}</filename>",
        f"    <dofValues>{' '.join(f'{v:+.12f}' for v in dofs)}</dofValues>",
        "    <transform>",
        f"      <fullTransform>{transform}</fullTransform>",
        "    </transform>",
        "  </robot>",
        "</world>",
        ""])


def export_graspit(grasp_set, path, all: bool = False, grasp: Optional[int] = None, hand=None,  # noqa: A002
                   robot_file: Optional[str] = None, object_file: Optional[str] = None) -> List[str]:
    """GraspIt! worlds, one grasp per file (GraspIt's convention; see ``graspit_world``).

    ``path`` ending in .xml: one world, of grasp index ``grasp`` (default: the first that
    ``export_order`` gives, the best force-closure grasp). Any other ``path`` is a folder
    (created if missing) that gets ``NNN_grasp_G.xml`` for every grasp ``export_order``
    picks, NNN its rank (000 the best), G its index in the set; ``grasp`` is refused there.
    Every world is made before the first is written. Returns the paths written."""
    return export_grasps(grasp_set, path, "graspit", all=all, grasp=grasp, hand=hand, robot_file=robot_file,
                         object_file=object_file)


# --- one entry point ---------------------------------------------------------------------------

def export_texts(grasp_set, path, format: str, all: bool = False, make_folders: bool = False,  # noqa: A002
                 **options) -> Dict[str, str]:
    """What ``export_grasps`` would write: {path: text}, every check made, nothing written.
    With ``make_folders`` a missing parent folder of ``path`` is no error."""
    if format not in FORMATS:
        raise ValueError(f"format: expected one of {', '.join(FORMATS)}, got {format!r}")
    gs = _checked(grasp_set)
    if format == "csv":
        unknown = set(options) - {"hand"}
        if unknown:
            raise ValueError(f"CSV export takes no options but hand, got {', '.join(sorted(unknown))}")
        return {_file_path(path, (".csv",), "CSV", make_folders): csv_text(gs, all, hand=options.get("hand"))}
    if format == "moveit":
        out = _file_path(path, (".yaml", ".yml"), "YAML", make_folders)
        return {out: moveit_text(gs, all, **options)}
    grasp = options.pop("grasp", None)
    unknown = set(options) - {"hand", "robot_file", "object_file"}
    if unknown:
        raise ValueError(f"GraspIt export: unknown options {', '.join(sorted(unknown))}")
    target = pathlib.Path(os.fspath(path))
    if target.suffix.lower() == ".xml":
        out = _file_path(target, (".xml",), "GraspIt XML", make_folders)
        g = int(export_order(gs, all)[0]) if grasp is None else grasp
        return {out: graspit_world(gs, g, **options)}
    if grasp is not None:
        raise ValueError(f"grasp {grasp}: one grasp goes to one world file; give a path ending in .xml, "
                         f"not the folder {target}")
    if target.exists() and not target.is_dir():
        raise ValueError(f"output {target}: exists and is not a folder (a single world needs a .xml name)")
    options["hand"] = _hand_of(gs, options.get("hand"))
    return {str(target / f"{rank:03d}_grasp_{int(g)}.xml"): graspit_world(gs, int(g), **options)
            for rank, g in enumerate(export_order(gs, all))}


def export_grasps(grasp_set, path, format: str, all: bool = False, make_folders: bool = False,  # noqa: A002
                  **options) -> List[str]:
    """Export in ``format`` ("csv", "moveit", "graspit") with that exporter's options
    (``export_csv``, ``export_moveit``, ``export_graspit``); returns the paths written. Every
    file is made in memory first, so bad input writes nothing; each is then written
    atomically. ``make_folders``: make the missing parent folders of the output (a GraspIt
    folder output is always made)."""
    texts = export_texts(grasp_set, path, format, all=all, make_folders=make_folders, **options)
    folders = {os.path.dirname(os.path.abspath(p)) for p in texts}
    if make_folders or (format == "graspit" and pathlib.Path(os.fspath(path)).suffix.lower() != ".xml"):
        for folder in sorted(folders):
            os.makedirs(folder, exist_ok=True)
    return _write(texts)


# --- helpers -----------------------------------------------------------------------------------

def _checked(grasp_set):
    from matgrasp.planning.graspset import GraspSet
    if not isinstance(grasp_set, GraspSet):
        raise ValueError(f"expected a matgrasp.GraspSet, got {type(grasp_set).__name__}")
    return grasp_set._check()


def _recorded_config(gs) -> Optional[str]:
    """The hand file the set's hand was loaded with (a path, or "config dict"); None without."""
    return (gs.info.get("hand") or {}).get("config") or None


def _hand_of(gs, hand):
    """The hand the set was planned with: ``hand`` (checked against the set) or the URDF its
    provenance names, loaded with the hand file it records."""
    from matgrasp.planning.hand import hand_description, load_hand
    config = _recorded_config(gs)
    if hand is None:
        src = (gs.info.get("hand") or {}).get("source")
        if not src:
            raise ValueError("the grasp set records no hand (info['hand']['source']): pass hand= (--hand)")
        if config == "config dict":
            raise ValueError(f"the grasp set's hand {src} was loaded with a hand file given as a dict, which the set "
                             "does not record: pass hand= (a HandModel loaded with it; --hand-config PATH.toml)")
        try:
            hand = load_hand(src, config=config)
        except (ValueError, OSError) as e:
            with_file = f" with its hand file {config}" if config else ""
            raise ValueError(f"the grasp set's hand {src}{with_file} does not load ({e}): pass hand= "
                             "(--hand, --hand-config)") from None
    elif isinstance(hand, (str, os.PathLike)):
        try:
            hand = load_hand(hand)
        except (ValueError, OSError) as e:
            if not config:
                raise
            raise ValueError(f"{e} (the grasp set was planned with the hand file {config}: pass a hand loaded with "
                             "it, load_hand(urdf, config=...) or --hand-config)") from None
    if list(hand.dof_names) != list(gs.dof_names):
        raise ValueError(f"hand {hand.name!r}: its DoFs {list(hand.dof_names)} are not the set's {list(gs.dof_names)}")
    if config and hand_description(hand) is None:
        # the set's values are that file's normalised DoFs: written 1:1 they would be wrong on the robot
        raise ValueError(f"hand {hand.name!r} was loaded without a hand file, but the grasp set was planned with "
                         f"the hand file {config}: load it with load_hand(urdf, config=...) (--hand-config)")
    return hand


def _urdf_values(gs, hand):
    """A function of a (num_dofs,) row of the set's DoF values giving {URDF joint: URDF value}:
    through the hand's description where it was loaded with a hand file, else 1:1."""
    from matgrasp.planning.hand import hand_description
    d = None if hand is None else hand_description(hand)
    if d is None:
        return lambda q: {n: float(v) for n, v in zip(gs.dof_names, q)}
    return lambda q: {n: float(v) for n, v in d.urdf_joint_values(np.asarray(q, dtype=float)).items()}


def _posture_joints(gs, hand) -> List[str]:
    """The joints a MoveIt posture names: the DoFs, or with a hand file every movable URDF
    joint, in the URDF's order (see ``moveit_grasps``)."""
    from matgrasp.planning.hand import hand_description
    d = hand_description(hand)
    if d is None:
        return list(gs.dof_names)
    order = [j.name for j in hand.joints]
    return sorted(d.joints, key=lambda n: (order.index(n) if n in order else len(order), n))


def _held_note(hand) -> str:
    """'; held open by the hand file: j = v ...' for the joints a hand file holds ('' if none)."""
    from matgrasp.planning.hand import hand_description
    d = hand_description(hand)
    held = [] if d is None else [j for j in d.joints.values() if j.leader is None and j.close == 0]
    return ("; held open by the hand file (URDF values): " + " ".join(f"{j.name}={j.open:.12g}" for j in held)
            if held else "")


def _at(values: Dict[str, float], names) -> List[float]:
    return [float(values[n]) for n in names]


def _prismatic_dofs(hand) -> List[bool]:
    from matgrasp._core import JointType
    kind = {j.name: j.type for j in hand.joints if not j.mimic}
    return [kind.get(n) == JointType.prismatic for n in hand.dof_names]


def _file_path(path, suffixes, what, missing_folder_ok: bool = False) -> str:
    path = os.fspath(path)
    if pathlib.Path(path).suffix.lower() not in suffixes:
        raise ValueError(f"output {path}: a {what} file name ends in {' or '.join(suffixes)}")
    if os.path.isdir(path):
        raise ValueError(f"output {path}: is a folder; give a file name ending in {' or '.join(suffixes)}")
    folder = os.path.dirname(os.path.abspath(path))
    if os.path.exists(folder) and not os.path.isdir(folder):
        raise ValueError(f"output {path}: {folder} is not a folder")
    if not missing_folder_ok and not os.path.isdir(folder):
        raise ValueError(f"output {path}: the folder {folder} does not exist")
    return path


def _write(texts: Dict[str, str]) -> List[str]:
    """Each text to its path, atomically (made in full before any is written)."""
    for path, text in texts.items():
        with atomic_write(path) as f:
            f.write(text.encode("utf-8"))
    return list(texts)


def _num(v) -> str:
    """A float as the shortest text that reads back exactly ('nan' for NaN)."""
    v = float(v)
    return "nan" if math.isnan(v) else repr(v)


def _distance(v, name) -> float:
    if not (isinstance(v, (int, float, np.floating)) and math.isfinite(v) and v >= 0):
        raise ValueError(f"{name}: expected a distance >= 0 m, got {v!r}")
    return float(v)


def _frame_name(v, name) -> str:
    if not (isinstance(v, str) and v.strip() and v == v.strip()):
        raise ValueError(f"{name}: expected a frame name (non-empty, no surrounding spaces), got {v!r}")
    return v


def _duration(seconds: float, ros: int) -> dict:
    sec = int(math.floor(seconds))
    nsec = int(round((seconds - sec) * 1e9))
    return {"secs": sec, "nsecs": nsec} if ros == 1 else {"sec": sec, "nanosec": nsec}


def _posture(names, positions, duration) -> dict:
    return {"joint_names": list(names), "points": [{"positions": positions, "time_from_start": duration}]}


def _version() -> str:
    import matgrasp
    return matgrasp.__version__


# The YAML is written here rather than with PyYAML: matgrasp's only run-time dependency is
# numpy (PyYAML is in the test environment only through dask), and the messages are a small
# fixed nesting of mappings, lists and scalars. Strings are JSON-quoted (valid YAML
# double-quoted scalars); floats always carry a '.' so YAML 1.1 readers (PyYAML) read them as
# floats, not strings ('1e-05' would be a string there).

def _yaml_scalar(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, np.integer)):
        return str(int(v))
    if isinstance(v, (float, np.floating)):
        v = float(v)
        if math.isnan(v):
            return ".nan"
        if math.isinf(v):
            return ".inf" if v > 0 else "-.inf"
        r = repr(v)
        if "e" in r and "." not in r.split("e")[0]:
            mantissa, exponent = r.split("e")
            r = f"{mantissa}.0e{exponent}"
        return r
    return json.dumps(str(v))


def _yaml_flow(v) -> str:
    """Lists of scalars and mappings of scalars on one line."""
    if isinstance(v, dict):
        return "{" + ", ".join(f"{k}: {_yaml_scalar(x)}" for k, x in v.items()) + "}"
    return "[" + ", ".join(_yaml_scalar(x) for x in v) + "]"


def _flat(v) -> bool:
    items = v.values() if isinstance(v, dict) else v
    return not any(isinstance(x, (dict, list, tuple)) for x in items)


def _yaml_block(d: dict, indent: int) -> List[str]:
    pad = " " * indent
    lines = []
    for k, v in d.items():
        if isinstance(v, (dict, list, tuple)) and (_flat(v) and (not isinstance(v, dict) or len(v) <= 4)):
            lines.append(f"{pad}{k}: {_yaml_flow(v)}")
        elif isinstance(v, dict):
            lines.append(f"{pad}{k}:")
            lines += _yaml_block(v, indent + 2)
        elif isinstance(v, (list, tuple)):
            lines.append(f"{pad}{k}:")
            for item in v:
                lines += _yaml_item(item, indent + 2)
        else:
            lines.append(f"{pad}{k}: {_yaml_scalar(v)}")
    return lines


def _yaml_item(d: dict, indent: int = 0) -> List[str]:
    """One mapping as a block list item ('- ' then its keys)."""
    block = _yaml_block(d, indent + 2)
    first = block[0][indent + 2:]
    return [" " * indent + "- " + first] + block[1:]


__all__ = ["FORMATS", "export_order", "pose_quaternion", "rotation_quaternion", "approach_in_hand", "csv_text",
           "export_csv", "moveit_grasps", "moveit_text", "export_moveit", "graspit_world", "export_graspit",
           "export_texts", "export_grasps"]
