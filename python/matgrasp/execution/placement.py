"""How an object is put on the robot's table for execution: which way up, and whether it is
fixed on a base plate, as the paper's experimenters did (Sec. IV: "In case of the moon and the
star, we fixed the object with wire on a small piece of cardboard in order to ensure an
upright pose of the object. In case of the clown, we put the object on a small pedestal in
order to reduce the risk of collision between the hand and the table.").

The placement fixes the table's plane in the object frame, so grasps are planned for it
(``plan_grasps(mesh, support=placement.pose)``: no hand link below the table) and the
simulator builds the same thing (the base plate fixed to the object, lifted with it).

Any mesh: its modelled pose (object z up) when that pose stands by itself (tipping angle of at
least MIN_TIPPING_ANGLE), else its most probable stable resting pose (``resting_poses``). The
bundled objects: data/objects/placements.json, the paper's set-up (see that file's notes).
"""

from __future__ import annotations

import dataclasses
import json
import math
from typing import Any, Dict, Optional

import numpy as np

from matgrasp.planning.resting import RestingPose, pose_with_up, resting_poses

#: An object whose modelled pose topples at a smaller tilt than this is laid down instead
#: (a nudge of the hand or a settling drop tilts it a few degrees).
MIN_TIPPING_ANGLE = math.radians(10.0)
#: A base plate reaches this far beyond the object's footprint on every side (m) ...
BASE_MARGIN = 0.015
#: ... and is at least this wide (m).
BASE_MIN_WIDTH = 0.06


@dataclasses.dataclass(frozen=True)
class Placement:
    """pose: how the object rests (its table plane in the object frame; pass it to
    ``plan_grasps(support=...)``); base: thickness (m) of a plate fixed under it (0: none);
    note: why this placement; dropped: the object was put down as it fell (in one of its
    stable resting poses, which one not known to the robot), not stood up by a person."""

    pose: RestingPose
    base: float = 0.0
    note: str = ""
    dropped: bool = False

    def __post_init__(self):
        if not (np.isfinite(self.base) and self.base >= 0):
            raise ValueError(f"Placement.base: expected a thickness >= 0 m, got {self.base!r}")

    def object_pose(self, xy, yaw: float, table_height: float) -> np.ndarray:
        """(4, 4) object pose in the robot frame on a table top at ``table_height``: the base
        (if any) on the table, the object on the base, its centre of mass above ``xy``."""
        return self.pose.placed(xy, yaw, table_height + self.base)

    def base_box(self):
        """(pose (4, 4) of the plate's centre in the object frame, sizes (3,)), or None."""
        if self.base <= 0:
            return None
        p = self.pose
        R = p.rotation.T  # columns: the plate's x, y and the table normal, in the object frame
        pts = p.support_points if len(p.support_points) else p.centre_of_mass[None]
        # The plate covers the object's footprint (its points near the table) plus a margin.
        a, b = pts @ R[:, 0], pts @ R[:, 1]
        lo = np.array([a.min(), b.min()]) - BASE_MARGIN
        hi = np.array([a.max(), b.max()]) + BASE_MARGIN
        centre2 = (lo + hi) / 2
        size2 = np.maximum(hi - lo, BASE_MIN_WIDTH)
        T = np.eye(4)
        T[:3, :3] = R
        T[:3, 3] = R[:, 0] * centre2[0] + R[:, 1] * centre2[1] + p.normal * (p.offset - self.base / 2)
        return T, np.array([size2[0], size2[1], self.base])

    def __repr__(self) -> str:
        n = ", ".join(f"{v:+.2f}" for v in self.pose.normal)
        base = f", on a {1000 * self.base:.0f} mm base" if self.base else ""
        return f"<Placement up ({n}){base}: {self.note}>"


#: Planning for the table: more seed spheres than plan_grasps' default 64, since the table
#: blocks most candidates (on the gnome 48 force-closure grasps of 388 with 64 seeds and a
#: grasp for 7 of 10 placements; 159 of 1366 and 10 of 10 with 256).
TABLE_MAX_SEEDS = 256
#: ... and where that leaves fewer force-closure grasps than this, every seed sphere: the moon
#: and the star upright on their tips got 5 and 43 of ~1,250 (the table blocks 70-85 % of the
#: candidates; a grasp for 7 and 6 of 10 placements), with every seed 276 of 45,258 and 511 of
#: 11,244 in 7-9 s.
TABLE_MIN_FORCE_CLOSURE = 100
#: ... first, before every seed: the same seeds with the top-down approaches at this many rolls,
#: each also tilted by TABLE_TILT (radians) about the hand's +y (candidate_grasps'
#: top_down_tilt; a superset of the first pass's candidates). Why: the moon lying flat (2.3 cm)
#: got 0 force-closure grasps of 45,000 straight down with every seed (450 s CPU), 171 of 8,820
#: this way (102 s): a pinch of a thin object needs the thumb lower than the fingers.
TABLE_TILT_ROLLS = 6
TABLE_TILT = 0.6


#: ... and the palm is kept this far above the table (m): a hand planned to graze it ends a
#: few millimetres lower under the arm's calibration error and drags its palm on the table,
#: stalling the approach (the bottle: 3 of 10 attempts with the error and servoing). 2 cm
#: cost the clown on its pedestal 5 of 10 placements (no grasp left).
TABLE_CLEARANCE = 0.01
#: ... and the fingers this far (m): a finger the arm's error lowers onto the table stops
#: there; the palm does not. With the fingers also kept 1 cm above, the moon lying flat
#: (2.3 cm, a rounded rim) was pinched above its widest line and slid out downward: its best
#: grasps held 0.5 kg in at most 3.1 of the physics check's 5 trials, and the arm lifted it
#: in 0 of 3 placements; with 5 mm (the palm still 1 cm) 44 of the first 60 checked grasps
#: held in all 5 (the fingers at 2 mm and 0 mm the same), the tilted and every-seed passes
#: were no longer needed (6 s instead of 25 s) and the arm lifted it in 3 of 3.
FINGER_TABLE_CLEARANCE = 0.005


def table_medial_axis(mesh, seed: int = 0, samples: Optional[int] = None):
    """The medial axis ``plan_for_placement`` plans with: the object's own, the same whatever
    table it stands on, so a caller planning several placements of one object computes it once
    and passes it as ``medial_axis=`` (each table then skips 0.3-0.9 s: the mug's 0.87 s of a
    4.1 s table). ``samples`` (None: the planner's default) and ``seed`` as given to
    ``plan_for_placement``; the same options the planner would build, so the same spheres."""
    import matgrasp
    from matgrasp.planning.planner import planner_options
    o = planner_options(seed=seed) if samples is None else planner_options(seed=seed, samples=samples)
    obj = matgrasp.prepare(mesh)
    problem = matgrasp._core._scale_problem(obj.report, o)  # refused before the work, as the planner does
    if problem:
        raise matgrasp.MeshError(f"{obj.mesh.source}: {problem}")
    return matgrasp._core._medial_axis(obj, o.medial_axis)


def plan_for_placement(mesh, placement: Placement, hand="armar3_right", seed: int = 0,
                       top: Optional[int] = None, clearance: float = TABLE_CLEARANCE,
                       finger_clearance: float = FINGER_TABLE_CLEARANCE, robustness: bool = True,
                       neighbours: bool = False, **options):
    """``plan_grasps`` for the object standing as ``placement`` says: the table as support
    plane, the palm kept ``clearance`` (m) above it and the fingers ``finger_clearance``, top
    grasps of flat parts (plane_normal_approaches), every seed also approached from straight
    above at several hand rolls (top_down), and TABLE_MAX_SEEDS seeds; where those give fewer
    than TABLE_MIN_FORCE_CLOSURE force-closure grasps, the same seeds again with the top-down
    approaches at TABLE_TILT_ROLLS rolls and tilted by +-TABLE_TILT, and where that is still too
    few, every seed (the pass with more force-closure grasps is kept; keyword arguments
    override, and giving max_seeds, top_down_rolls or top_down_tilt turns these fallbacks off);
    neighbours: where even every seed gives fewer than TABLE_MIN_FORCE_CLOSURE, add the
    force-closure neighbours of those found (planning.neighbours; off by default: on the
    held-out split, seed 2, it turned one attempt into a success and one success into no grasp
    selected, and on the dev split it changed nothing, benchmarks/README_unseen.md); with
    ``top``, only its ``top`` force-closure grasps of largest epsilon (None: all tried grasps;
    selection with max_selected tries them best first and stops early); robustness: rate each
    force-closure grasp's robustness to a 1 cm pose error (selection ranks by it first).
    The mesh is prepared and its medial axis computed once for every pass (``medial_axis=``
    gives one from ``table_medial_axis``, for several placements of one object)."""
    from matgrasp.planning.neighbours import with_neighbours
    from matgrasp.planning.robustness import with_robustness
    import matgrasp
    if not (np.isfinite(finger_clearance) and finger_clearance >= 0):
        raise ValueError(f"plan_for_placement: finger_clearance must be >= 0 m, got {finger_clearance!r}")
    if not (np.isfinite(clearance) and clearance >= finger_clearance):
        raise ValueError(f"plan_for_placement: clearance (the palm's) must be >= finger_clearance "
                         f"({finger_clearance!r} m), got {clearance!r}")
    support = (placement.pose.normal, placement.pose.offset + finger_clearance)
    kw: Dict[str, Any] = dict(support=support, palm_clearance=clearance - finger_clearance,
                              plane_normal_approaches=True, top_down=placement.pose.normal,
                              max_seeds=TABLE_MAX_SEEDS)
    kw.update(options)
    mesh = matgrasp.prepare(mesh)
    hand = hand if not isinstance(hand, str) else matgrasp.load_hand(hand)
    if kw.get("medial_axis") is None:
        kw["medial_axis"] = table_medial_axis(mesh, seed=seed, samples=kw.get("samples"))
    gs = matgrasp.plan_grasps(mesh, hand=hand, seed=seed, **kw)
    fallback = not {"max_seeds", "top_down_rolls", "top_down_tilt"} & set(options)
    if fallback and gs.force_closure.sum() < TABLE_MIN_FORCE_CLOSURE:
        tilted: Dict[str, Any] = dict(kw, top_down_rolls=TABLE_TILT_ROLLS, top_down_tilt=TABLE_TILT)
        gs = matgrasp.plan_grasps(mesh, hand=hand, seed=seed, **tilted)
    if fallback and gs.force_closure.sum() < TABLE_MIN_FORCE_CLOSURE:
        every_seed: Dict[str, Any] = dict(kw, max_seeds=None)
        more = matgrasp.plan_grasps(mesh, hand=hand, seed=seed, **every_seed)
        gs = more if more.force_closure.sum() > gs.force_closure.sum() else gs
    if neighbours:
        gs = with_neighbours(gs, mesh, hand, below=TABLE_MIN_FORCE_CLOSURE)
    if top is not None:
        gs = gs.subset(gs.best(top))
    return with_robustness(gs, mesh, hand) if robustness else gs


def stable_up_axes(mesh) -> np.ndarray:
    """(K, 3) the object-frame axes that point up in the object's stable resting poses (the
    table normals of ``resting_poses``): what perception may assume of an object put down as
    it fell, without knowing which pose it fell into."""
    return np.array([r.normal for r in resting_poses(mesh)], dtype=float).reshape(-1, 3)


def upright_equivalent(pose, symmetry, placement: Placement) -> np.ndarray:
    """Of the poses a symmetric object looks the same in (``pose`` composed with each
    transform of ``symmetry``, a matgrasp.perception ObjectSymmetry), the one whose planned
    "up" (``placement.pose.normal``) points most nearly up. Perception cannot tell them apart
    (the box on its end is the same turned over), but grasps planned for the table are only
    right in the one that stands as placed: turned over, the table would be on top."""
    T = np.asarray(pose, dtype=float)
    if symmetry is None:
        return T
    candidates = T[None] @ symmetry.transforms()
    up = candidates[:, :3, :3] @ placement.pose.normal
    return candidates[int(np.argmax(up[:, 2]))]


def default_placement(mesh) -> Placement:
    """The modelled pose (object z up) if it stands by itself, else the most probable stable
    resting pose of the object."""
    upright = pose_with_up(mesh, (0.0, 0.0, 1.0))
    if upright.tipping_angle >= MIN_TIPPING_ANGLE:
        return Placement(upright, note="as modelled (z up)")
    poses = resting_poses(mesh)
    steady = [r for r in poses if r.tipping_angle >= MIN_TIPPING_ANGLE] or poses
    if not steady:
        raise ValueError("default_placement: the object has no stable resting pose on a flat table")
    why = (f"topples at {math.degrees(upright.tipping_angle):.1f} deg of tilt" if upright.tipping_angle > 0 else
           "does not stand: its centre of mass is outside its footprint")
    return Placement(steady[0], note=f"in its most probable resting pose (p = {steady[0].probability:.2f}); "
                                     f"as modelled (z up) it {why}")


def dropped_placements(mesh, n: int, seed: int = 0, min_probability: float = 0.0) -> list:
    """n placements of an object put down as it falls: each a stable resting pose drawn with
    its quasi-static probability (``resting_poses``; poses rarer than ``min_probability`` are
    left out and the rest renormalised), seeded. Keep min_probability at 0 for round objects:
    a lying bottle's probability is spread over dozens of facets of its hull, 1 % each. Position and yaw on the table are drawn where
    the poses are used (``trials.placements``)."""
    if n < 1:
        raise ValueError(f"dropped_placements: n must be >= 1, got {n}")
    poses = [r for r in resting_poses(mesh) if r.probability >= min_probability] or resting_poses(mesh)[:1]
    if not poses:
        raise ValueError("dropped_placements: the object has no stable resting pose on a flat table")
    p = np.array([r.probability for r in poses])
    rng = np.random.default_rng([seed, 0x0D50])
    drawn = rng.choice(len(poses), size=n, p=p / p.sum())
    return [Placement(poses[i], note=f"dropped: resting pose {i} of {len(poses)} (p = {poses[i].probability:.2f})",
                      dropped=True)
            for i in drawn]


def by_resting_pose(drawn) -> list:
    """[(placement, times drawn)] of a list of placements, one entry per resting pose in the
    order first drawn: what to plan once and execute that many times."""
    counts: Dict[str, tuple] = {}
    for p in drawn:
        first, n = counts.get(p.note, (p, 0))
        counts[p.note] = (first, n + 1)
    return list(counts.values())


def bundled_placements() -> dict:
    """{name: entry} of data/objects/placements.json (up axis, base thickness, note)."""
    from matgrasp.resources import data_dir
    return json.loads((data_dir() / "objects" / "placements.json").read_text())["objects"]


def placement_for(mesh, name: Optional[str] = None) -> Placement:
    """The bundled object's placement (the paper's set-up) when ``mesh`` is that bundled
    object (same content), else ``default_placement(mesh)``."""
    from matgrasp.fingerprint import mesh_hash
    from matgrasp.resources import bundled_objects
    import matgrasp
    entries, files = bundled_placements(), bundled_objects()
    if name in entries and name in files and mesh_hash(mesh) == mesh_hash(matgrasp.load_mesh(files[name])):
        e = entries[name]
        return Placement(pose_with_up(mesh, e["up"]), base=float(e.get("base", 0.0)), note=e["note"])
    return default_placement(mesh)


__all__ = ["Placement", "by_resting_pose", "default_placement", "dropped_placements", "upright_equivalent", "placement_for", "plan_for_placement", "table_medial_axis", "bundled_placements", "stable_up_axes",
           "MIN_TIPPING_ANGLE", "TABLE_CLEARANCE", "TABLE_MAX_SEEDS", "TABLE_MIN_FORCE_CLOSURE",
           "TABLE_TILT", "TABLE_TILT_ROLLS"]
