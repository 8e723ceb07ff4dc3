"""Why planning found no force-closure grasp, and what to try: the trials' statuses counted,
the object's size against the hand's, and one hint per dominant failure. ``matgrasp plan`` and
``matgrasp execute`` print it instead of carrying on with an empty grasp set."""

from __future__ import annotations

import collections
from typing import List, Optional

import numpy as np

from matgrasp import _core


def hand_size(hand: _core.HandModel) -> np.ndarray:
    """(3,) extents (m) of the open hand's collision shapes along its x (palm normal), y (index
    to pinky) and z (approach) axes: what has to fit beside an object on a table."""
    corners = np.array([[sx, sy, sz] for sx in (-0.5, 0.5) for sy in (-0.5, 0.5) for sz in (-0.5, 0.5)])
    pts = []
    for pose, shape in zip(hand.shape_poses(hand.open_preshape()), hand.collision_shapes):
        R, t = np.asarray(pose)[:3, :3], np.asarray(pose)[:3, 3]
        if shape.type.name == "mesh":  # its hull's own vertices: a mesh's frame need not be its centre
            pts.append(np.asarray(shape.vertices, dtype=float) @ R.T + t)
            continue
        size = np.asarray(shape.size, dtype=float)
        if shape.type.name == "cylinder":  # (radius, length): its bounding box
            size = np.array([2 * size[0], 2 * size[0], size[1]])
        elif shape.type.name == "sphere":
            size = np.full(3, 2 * size[0])
        pts.append((corners * size) @ R.T + t)
    return np.ptp(np.vstack(pts), axis=0)


def why_no_grasp(grasp_set, mesh, hand: Optional[_core.HandModel] = None) -> List[str]:
    """Lines saying why ``grasp_set`` (planned for ``mesh``) holds no force-closure grasp and
    what to try; [] when it holds one."""
    if int(np.sum(grasp_set.force_closure)) > 0:
        return []
    from matgrasp.planning.hand import load_hand
    from matgrasp.planning.mesh import as_mesh
    m = as_mesh(mesh)
    v = np.asarray(m.vertices)
    counts = collections.Counter(map(str, grasp_set.status))
    n = max(1, len(grasp_set))
    lines = [f"no force-closure grasp among {len(grasp_set):,} tried: " +
             ", ".join(f"{k} {c:,}" for k, c in counts.most_common()) if len(grasp_set) else
             "no grasp tried: the candidate stage gave none"]
    extent = np.ptp(v, axis=0)
    support = (grasp_set.info.get("parameters") or {}).get("support")
    try:
        hand = hand if isinstance(hand, _core.HandModel) else load_hand(grasp_set.info["hand"]["source"])
        palm = hand_size(hand)
    except (KeyError, ValueError, TypeError, OSError):
        palm = None
    size_txt = " x ".join(f"{100 * e:.1f}" for e in sorted(extent))
    if support is not None:
        normal = np.asarray(support[:3], dtype=float)
        height = float(np.max(v @ normal) - np.min(v @ normal))
        size_txt += f" cm, {100 * height:.1f} cm high as it stands on the table"
    else:
        size_txt += " cm"
    lines.append(f"object: {size_txt}" + (f"; the open hand spans {100 * palm[0]:.1f} x {100 * palm[1]:.1f} x "
                                          f"{100 * palm[2]:.1f} cm (across the palm, index to pinky, along the "
                                          "approach)" if palm is not None else ""))
    top = counts.most_common(1)[0][0] if counts else ""
    if not len(grasp_set):
        lines.append("try: no candidate at all; a smaller r_n or k (r >= k r_max) keeps more medial spheres")
    elif top == "support_collision":
        lines.append(f"try: the table blocks {counts[top]} of {n} candidates (the hand cannot reach the object "
                     "without crossing it); another resting pose, a base plate under the object "
                     "(Placement(base=...)), or a smaller hand")
    elif top == "no_contact":
        thin = float(np.min(extent))
        small = palm is not None and thin < 0.25 * palm[1]
        lines.append(f"try: the fingers close without touching in {counts[top]} of {n} trials"
                     + (f": at {100 * thin:.1f} cm the object is smaller than this hand grasps well; " if small
                        else "; ")
                     + "max_seeds=None (every candidate) or a smaller hand")
    elif top == "not_force_closure":
        lines.append(f"try: {counts[top]} of {n} grasps touch but do not resist every wrench: a higher friction "
                     "(mu) if the surfaces allow it, or max_seeds=None (every candidate)")
    elif top == "collision_after_retract":
        lines.append("try: the hand cannot be backed out of the object along most approaches; the object may be "
                     "too large for this hand or in the wrong units (units=, target_size=)")
    return lines


__all__ = ["why_no_grasp", "hand_size"]
