"""Hand models: URDF hands (primitive or mesh collision shapes), forward kinematics, frames;
a hand from its own URDF through a hand file (planning/hand_config.py)."""

from __future__ import annotations

import functools
import os
import weakref
from pathlib import Path
from typing import Dict, Sequence, Union

import numpy as np

from matgrasp import _core
from matgrasp.resources import data_dir
from matgrasp._core import CollisionShape, HandJoint, HandLink, HandModel, JointType, ShapeType

#: The bundled hand URDFs (data/hands in the source tree, matgrasp/data/hands in a wheel).
HANDS_DIR = data_dir() / "hands"


def bundled_hands() -> list:
    """Names accepted by ``load_hand``: the URDF files shipped with matgrasp."""
    return _core._bundled_hands(str(HANDS_DIR))


def load_hand(name_or_path: Union[str, os.PathLike], config=None, package_dirs=None) -> HandModel:
    """A hand model: a bundled hand by name (``"armar3_right"``, ``"parallel_jaw"``, see
    ``bundled_hands()``; also by the URDF's robot name, ``HandModel.name``, which grasp sets
    record: ``"armar3_right_hand"``; a bundled hand with a hand file beside it, ``"allegro_right"``,
    loads with it) or any URDF file by path.

    Without ``config`` the URDF must follow matgrasp's conventions: q = 0 is the open hand and
    +q closes, at least one movable joint without ``<mimic>``, a link named ``gcp`` (grasp
    centre point, z along the approach). Collision geometry: box, cylinder, sphere, and
    ``<mesh filename scale>`` (STL, OBJ, DAE, any format assimp reads), which becomes its
    convex hull; relative mesh paths start beside the URDF.

    ``config`` (a dict or a ``.toml`` hand file; docs/hands.md) describes a URDF written to
    other conventions in its own terms: the grasp frame (``grasp_frame.link`` plus ``xyz`` /
    ``rpy``, ``approach`` and ``closing`` axes), per actuated joint ``close`` (+1, -1, 0 = held)
    and ``open``, ``couplings``, ``squeeze``. The URDF is rewritten in memory so that q = 0 is
    open and +q closes, with every link frame where the URDF puts it; ``hand_description(hand)``
    maps the hand's DoF values back to the URDF's joint values. ``package_dirs`` (a folder or
    a list; default: the URDF's folder, its parent and grandparent, then ``$ROS_PACKAGE_PATH``)
    resolves ``package://`` and relative mesh paths, with a hand file or without.

    The returned HandModel is immutable: ``dof_names``, ``lower_limits``/``upper_limits``
    (num_dofs,), ``link_poses(dofs)`` (L, 4, 4), ``frame_pose(name, dofs)`` (4, 4),
    ``collision_shapes``; metres, radians. Raises ValueError naming the file (the URDF, the
    hand file, the mesh and its link) and the key or problem.
    """
    if isinstance(name_or_path, os.PathLike):
        name_or_path = os.fspath(name_or_path)
    if not isinstance(name_or_path, str):
        raise ValueError(f"load_hand: expected a hand name or a URDF path, got {type(name_or_path).__name__}")
    # the name a GraspSet records (info["hand"]["name"]) is the URDF's robot name: it loads
    # the same bundled hand back
    name_or_path = _bundled_by_robot_name().get(name_or_path, name_or_path)
    # a bundled name, else a file: a URDF in the working folder may be named kg2.xml or KG2.URDF
    bundled = not ("/" in name_or_path or name_or_path.endswith(".urdf") or
                   (os.path.isfile(name_or_path) and name_or_path not in bundled_hands()))
    if not bundled and "/" not in name_or_path:
        name_or_path = os.path.join(".", name_or_path)  # the C++ loader takes it for a path, not a name
    path = str(HANDS_DIR / f"{name_or_path}.urdf") if bundled else name_or_path
    if bundled and config is None and (HANDS_DIR / f"{name_or_path}.toml").is_file():
        # a bundled hand in its own URDF's conventions comes with its hand file (allegro_right)
        config = str(HANDS_DIR / f"{name_or_path}.toml")
    if config is None and package_dirs is None and not bundled and _has_package_paths(path):
        return _load_resolving_meshes(path, None)  # the default dirs, as with a hand file
    if config is not None or package_dirs is not None:
        from matgrasp.planning import hand_config
        if config is None:
            hand = _load_resolving_meshes(path, package_dirs)
        else:
            hand, description = hand_config.load_hand_with_config(path, config, package_dirs)
            _DESCRIPTIONS[hand] = description
        return hand
    try:
        stamp = os.stat(path).st_mtime_ns
    except OSError:
        stamp = None  # let the C++ loader name the problem
    return _load_cached(name_or_path, stamp)


def hand_description(hand: HandModel):
    """The HandDescription (planning/hand_config.py) of a hand loaded with a hand file: its
    squeeze, grasp frame, and ``urdf_joint_values(dofs)`` / ``dofs_from_urdf(values)``
    between its DoF values and the URDF's own joint values; None for a hand loaded without."""
    return _DESCRIPTIONS.get(hand)


# HandModels are immutable C++ objects without room for Python data: their descriptions live
# here, as long as the hand does.
_DESCRIPTIONS: "weakref.WeakKeyDictionary" = weakref.WeakKeyDictionary()


def _has_package_paths(path: str) -> bool:
    """Whether the URDF file names a mesh by package:// (read as text: the loaders parse it)."""
    try:
        with open(path, "rb") as f:
            return b"package://" in f.read()
    except OSError:
        return False  # the loader names the problem


def _load_resolving_meshes(path: str, package_dirs) -> HandModel:
    """A matgrasp-convention URDF whose package:// mesh paths are found in package_dirs."""
    from matgrasp.planning import hand_config
    import xml.etree.ElementTree as ET
    root = hand_config._parse_urdf(path)
    hand_config.resolve_mesh_paths(root, path, package_dirs)
    return _core._hand_from_urdf_string(ET.tostring(root, encoding="unicode"), path,
                                        str(Path(path).resolve().parent))


#: How far past the planned contact angles (rad) a closing command drives every finger DoF.
#: The planner stops each finger at first touch, where a position-controlled finger presses
#: with ~0 N m: in the simulator planned force-closure grasps held 49 % without and 79 % with
#: this squeeze at the planner's friction 0.5 (55 % and 95 % at 1.0; benchmarks/README_execution.md,
#: floating hand, commit 3deb970); closing every DoF to its limit instead held 72 % (87 % at
#: 1.0: fingers curl past thin handles). The palm flexion, a posture rather than a grip, is
#: not squeezed.
SQUEEZE = 0.15


def closing_targets(joint_values, dof_names: Sequence[str], squeeze: float = SQUEEZE,
                    lower=None, upper=None) -> np.ndarray:
    """The DoF targets that execute a planned grasp: its closed joint values plus ``squeeze``
    on every finger DoF (all but "palm_flexion"), clipped to [lower, upper] when given."""
    q = np.asarray(joint_values, dtype=float).copy()
    if q.shape != (len(dof_names),):
        raise ValueError(f"closing_targets: {q.shape} joint values for {len(dof_names)} DoFs")
    if not (np.isfinite(squeeze) and squeeze >= 0):
        raise ValueError(f"closing_targets: squeeze must be >= 0 rad, got {squeeze!r}")
    fingers = np.array([d != "palm_flexion" for d in dof_names])
    q[fingers] += squeeze
    if lower is not None or upper is not None:
        q = np.clip(q, -np.inf if lower is None else lower, np.inf if upper is None else upper)
    return q


@functools.lru_cache(maxsize=1)
def _bundled_by_robot_name() -> Dict[str, str]:
    """{URDF robot name: bundled file name} of the bundled hands whose two names differ."""
    import xml.etree.ElementTree as ET
    out: Dict[str, str] = {}
    for n in bundled_hands():
        robot = ET.parse(HANDS_DIR / f"{n}.urdf").getroot().get("name")
        if robot and robot != n:
            out[robot] = n
    return out


@functools.lru_cache(maxsize=16)
def _load_cached(name_or_path: str, stamp) -> HandModel:
    # HandModel is immutable, so one model per file (and modification time) is shared: its
    # collision set-up, built on the first grasp trial, then serves every later call.
    return _core._load_hand(name_or_path, str(HANDS_DIR))


__all__ = [
    "HandModel", "HandLink", "HandJoint", "CollisionShape", "JointType", "ShapeType",
    "HANDS_DIR", "SQUEEZE", "bundled_hands", "closing_targets", "hand_description", "load_hand",
]
