"""Collision checks of a chain's configuration: self-collision and collision with the table
and the object (Pinocchio's GeometryModel over coal).

Pairs checked:
- self: robot shapes on different moving bodies, except bodies one or two joints apart and
  pairs that already touch at the chain's reference configuration (the practice of Simox's
  and MoveIt's "disabled collisions": such pairs are in contact by construction, e.g. a
  shoulder housing around the upper arm's root). Two joints apart: ARMAR-III's shoulder
  axes meet in one point, as do its wrist axes, and the elbow's limits keep the forearm off
  the upper arm; bodies joined through such a group do not collide mechanically, while our
  boxes, coarser than the real hulls, would (measured: torso vs shoulder 2 housing and
  forearm vs palm in 98 % of random configurations));
- table: every robot shape, the hand included;
- object: every robot shape except the hand's (the links below hand_base, the marker ball
  included). The grasp planner already tested the hand against the object at the grasp; the
  fingers touch it there by design.
The hand's joints are locked at the chain's reference configuration (open by default);
``set_hand`` puts them at another posture (the one a grasp approaches with: fingers that
would cross the table curled off it) without rebuilding the checker (building one takes
~7 ms, the first one for an object ~37 ms with its BVH, which later checkers share; moving
the hand's shapes 0.16 ms).
"""

from __future__ import annotations

import collections
import hashlib
from typing import List, Optional, Tuple

import numpy as np

from matgrasp.robot.model import HAND_ROOT, KinematicChain, _pinocchio


def _coal():
    import coal
    return coal


def _under(robot_model, frame_name: str, root: str) -> bool:
    """Whether frame_name is root or below it in the robot's frame tree."""
    m = robot_model
    fid = m.getFrameId(frame_name)
    root_id = m.getFrameId(root)
    while True:
        if fid == root_id:
            return True
        parent = m.frames[fid].parentFrame
        if parent == fid or fid == 0:
            return False
        fid = parent


def _joint_distance(model, a: int, b: int) -> int:
    """Number of joints between two joints of a tree (0: the same body)."""
    def ancestry(j):
        out = [j]
        while j > 0:
            j = model.parents[j]
            out.append(j)
        return out
    pa, pb = ancestry(a), ancestry(b)
    common = next(j for j in pa if j in pb)
    return pa.index(common) + pb.index(common)


#: content hash of (vertices, faces) -> the object's coal BVH. Why: execution builds a checker
#: per selection, pre-grasp fallback and platform turn (11 for one select_for_execution of the
#: bundled bottle), and the BVH of its 11,520 faces took 30 ms of each checker's 37 ms; the hash
#: costs under 1 ms. A BVH is only read by the collision queries, so checkers can share one.
_BVHS: "collections.OrderedDict[bytes, object]" = collections.OrderedDict()
_BVH_KEEP = 8


def _object_bvh(V: np.ndarray, F: np.ndarray):
    key = hashlib.blake2b(np.ascontiguousarray(V).tobytes() + np.ascontiguousarray(F).tobytes(),
                          digest_size=16).digest() + repr((V.shape, F.shape)).encode()
    if key in _BVHS:
        _BVHS.move_to_end(key)
        return _BVHS[key]
    coal = _coal()
    bvh = coal.BVHModelOBBRSS()
    bvh.beginModel(len(F), len(V))
    bvh.addVertices(V)
    bvh.addTriangles(F)
    bvh.endModel()
    _BVHS[key] = bvh
    while len(_BVHS) > _BVH_KEEP:
        _BVHS.popitem(last=False)
    return bvh


class CollisionChecker:
    """Collision queries for one chain in one world (a table box and an object mesh, both
    optional, poses in the robot frame). ``in_collision(q)`` -> bool;
    ``colliding_pairs(q)`` -> the names of the pairs in contact."""

    def __init__(self, chain: KinematicChain, table: Optional[Tuple[np.ndarray, np.ndarray]] = None,
                 object_mesh=None, object_pose=None, self_collision: bool = True):
        pin = _pinocchio()
        coal = _coal()
        self.chain = chain
        geom = pin.GeometryModel(chain.collision_model)
        full = chain.robot.model
        robot_ids = list(range(geom.ngeoms))
        names = [g.name for g in geom.geometryObjects]
        hand = {i for i in robot_ids
                if _under(full, chain.model.frames[geom.geometryObjects[i].parentFrame].name, HAND_ROOT)}
        pairs: List[Tuple[int, int]] = []
        if self_collision:
            model = chain.model
            for a in robot_ids:
                for b in robot_ids[a + 1:]:
                    ja, jb = geom.geometryObjects[a].parentJoint, geom.geometryObjects[b].parentJoint
                    if _joint_distance(model, ja, jb) <= 2:
                        continue
                    pairs.append((a, b))
        if table is not None:
            size, pose = table
            size = np.asarray(size, dtype=float)
            if size.shape != (3,) or np.any(size <= 0):
                raise ValueError(f"table: expected a (3,) positive box size, got {size}")
            box = coal.Box(*size)
            t = geom.addGeometryObject(pin.GeometryObject("table", 0, 0, pin.SE3(np.asarray(pose, float)), box))
            names.append("table")
            pairs += [(i, t) for i in robot_ids]
        if object_mesh is not None:
            V = np.asarray(object_mesh.vertices if hasattr(object_mesh, "vertices") else object_mesh[0], dtype=float)
            F = np.asarray(object_mesh.faces if hasattr(object_mesh, "faces") else object_mesh[1], dtype=np.int64)
            if V.ndim != 2 or V.shape[1] != 3 or F.ndim != 2 or F.shape[1] != 3 or len(F) == 0:
                raise ValueError(f"object_mesh: expected vertices (V, 3) and faces (F, 3), got {V.shape}, {F.shape}")
            if object_pose is None:
                raise ValueError("object_pose: required with object_mesh (the object's (4, 4) pose in the robot frame)")
            bvh = _object_bvh(V, F)
            o = geom.addGeometryObject(pin.GeometryObject("object", 0, 0, pin.SE3(np.asarray(object_pose, float)), bvh))
            names.append("object")
            pairs += [(i, o) for i in robot_ids if i not in hand]
        for a, b in pairs:
            geom.addCollisionPair(pin.CollisionPair(a, b))
        self._hand_geoms = self._hand_shapes(geom, sorted(hand))
        self._full_data = full.createData()
        self.geom = geom
        self.names = names
        self.data = chain.model.createData()
        self.geom_data = pin.GeometryData(geom)
        if self_collision:
            # Pairs in contact at the reference configuration are in contact by construction.
            q_ref = np.clip(np.zeros(chain.num_dofs), chain.lower_limits, chain.upper_limits)
            touching = [p for p in self._colliding(q_ref, stop_at_first=False)
                        if "table" not in p and "object" not in p]
            if touching:
                keep = [(a, b) for a, b in pairs if (names[a], names[b]) not in set(touching)]
                geom.removeAllCollisionPairs()
                for a, b in keep:
                    geom.addCollisionPair(pin.CollisionPair(a, b))
                self.geom_data = pin.GeometryData(geom)
            self.disabled_pairs = touching
        else:
            self.disabled_pairs = []

    def _hand_shapes(self, geom, hand_ids):
        """[(reduced geometry id, its placement on its full-model joint, that joint, the joint it
        rides on in the reduced model, as a full-model id)] of the hand's shapes, for set_hand."""
        full, full_geom = self.chain.robot.model, self.chain.robot.collision_model
        by_name = {g.name: g for g in full_geom.geometryObjects}
        out = []
        for i in hand_ids:
            g = geom.geometryObjects[i]
            src = by_name.get(g.name)
            if src is None:
                continue
            carrier = full.getJointId(self.chain.model.names[g.parentJoint])
            out.append((i, src.placement.copy(), src.parentJoint, carrier))
        return out

    def set_hand(self, values) -> None:
        """Put the hand's joints at ``values`` ({robot joint name: value}; the URDF's mimic
        joints follow the joints they mimic; joints not named keep the chain's reference) for
        the checks that follow."""
        pin = _pinocchio()
        robot = self.chain.robot
        values = {name: float(v) for name, v in dict(values).items()}
        values.update({name: mult * values[lead] + off for name, (lead, mult, off) in robot.mimic.items()
                       if lead in values})
        q = self.chain.reference_q.copy()
        for name, v in values.items():
            if name not in robot.joint_names:
                raise ValueError(f"set_hand: {name!r} is not a joint of {robot.name}")
            q[robot.model.joints[robot.model.getJointId(name)].idx_q] = v
        data = self._full_data
        pin.forwardKinematics(robot.model, data, q)
        for i, local, parent, carrier in self._hand_geoms:
            self.geom.geometryObjects[i].placement = data.oMi[carrier].inverse() * data.oMi[parent] * local

    @property
    def num_pairs(self) -> int:
        return len(self.geom.collisionPairs)

    def _colliding(self, q, stop_at_first: bool):
        pin = _pinocchio()
        q = self.chain.check_q(q)
        pin.updateGeometryPlacements(self.chain.model, self.data, self.geom, self.geom_data, q)
        hit = pin.computeCollisions(self.geom, self.geom_data, stop_at_first)
        if stop_at_first:
            return hit
        out = []
        for k, p in enumerate(self.geom.collisionPairs):
            if self.geom_data.collisionResults[k].isCollision():
                out.append((self.names[p.first], self.names[p.second]))
        return out

    def in_collision(self, q) -> bool:
        return bool(self._colliding(q, stop_at_first=True))

    def colliding_pairs(self, q) -> List[Tuple[str, str]]:
        return self._colliding(q, stop_at_first=False)
