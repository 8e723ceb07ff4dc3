"""GraspSet: the planner's result, saved and loaded losslessly (JSON for people, NPZ for arrays)."""

from __future__ import annotations

import dataclasses
import json
import os
import tempfile
from typing import Any, Dict, List

import numpy as np

_ARRAYS = ("poses", "joint_values", "epsilon", "volume", "force_closure", "candidate",
           "targets", "approaches", "orientations", "contact_offsets", "contact_points", "contact_normals")
FORMAT = "matgrasp.GraspSet/1"


@dataclasses.dataclass
class GraspSet:
    """Tested grasps of one object, in the object frame (metres, radians).

    poses (G, 4, 4): hand base frame in the object frame; joint_values (G, D): the hand's DoFs;
    epsilon, volume (G,): Ferrari-Canny epsilon and GWS volume; force_closure (G,) bool;
    status (G,) str: why a grasp failed ("force_closure" when it did not); candidate (G,) int:
    the candidate it came from, whose targets / approaches / orientations (G, 3) are kept too;
    contacts of grasp g: contact_points[contact_offsets[g]:contact_offsets[g+1]] (C, 3), with
    inward normals contact_normals; info: parameters, sources, per-stage timings.
    """

    poses: np.ndarray
    joint_values: np.ndarray
    epsilon: np.ndarray
    volume: np.ndarray
    force_closure: np.ndarray
    status: np.ndarray
    candidate: np.ndarray
    targets: np.ndarray
    approaches: np.ndarray
    orientations: np.ndarray
    contact_offsets: np.ndarray
    contact_points: np.ndarray
    contact_normals: np.ndarray
    dof_names: List[str] = dataclasses.field(default_factory=list)
    info: Dict[str, Any] = dataclasses.field(default_factory=dict)

    def __len__(self) -> int:
        return len(self.epsilon)

    def contacts(self, g: int):
        """(C, 3) contact points and (C, 3) inward normals of grasp g."""
        a, b = self.contact_offsets[g], self.contact_offsets[g + 1]
        return self.contact_points[a:b], self.contact_normals[a:b]

    def best(self, n: int = 5) -> np.ndarray:
        """Indices of the n force-closure grasps with the largest epsilon, best first."""
        idx = np.flatnonzero(self.force_closure)
        return idx[np.argsort(-self.epsilon[idx], kind="stable")][:n]

    def __repr__(self) -> str:
        fc = int(np.sum(self.force_closure))
        best = f", best epsilon {self.epsilon[self.best(1)[0]]:.4f}" if fc else ""
        return f"<GraspSet {len(self)} grasps, {fc} force closure{best}>"

    # --- persistence -----------------------------------------------------------------------

    def save(self, path) -> str:
        """Write to ``path``: ``.json`` (readable, every number round-trips exactly) or
        ``.npz`` (arrays). Atomic: a temporary file beside it, then a rename; an interrupted
        save leaves the old file (or none), never a partial one."""
        path = os.fspath(path)
        kind = os.path.splitext(path)[1].lower()
        if kind not in (".json", ".npz"):
            raise ValueError(f"GraspSet.save: use a .json or .npz path, got {path!r}")
        directory = os.path.dirname(os.path.abspath(path))
        fd, tmp = tempfile.mkstemp(prefix=".graspset-", suffix=kind, dir=directory)
        try:
            with os.fdopen(fd, "wb") as f:
                if kind == ".json":
                    f.write(json.dumps(self._to_json(), indent=1).encode())
                else:
                    np.savez(f, format=np.array(FORMAT), status=self.status.astype(str),
                             dof_names=np.array(self.dof_names, dtype=str),
                             info=np.array(json.dumps(self.info)),
                             **{k: getattr(self, k) for k in _ARRAYS})
                f.flush()
                os.fsync(f.fileno())
            os.replace(tmp, path)
        except BaseException:
            if os.path.exists(tmp):
                os.remove(tmp)
            raise
        return path

    @classmethod
    def load(cls, path) -> "GraspSet":
        path = os.fspath(path)
        kind = os.path.splitext(path)[1].lower()
        if kind == ".json":
            with open(path) as f:
                d = json.load(f)
            if d.get("format") != FORMAT:
                raise ValueError(f"{path}: not a {FORMAT} file")
            return cls._from_json(d)
        if kind == ".npz":
            with np.load(path, allow_pickle=False) as z:
                if str(z["format"]) != FORMAT:
                    raise ValueError(f"{path}: not a {FORMAT} file")
                return cls(status=z["status"].astype(str), dof_names=[str(s) for s in z["dof_names"]],
                           info=json.loads(str(z["info"])), **{k: z[k] for k in _ARRAYS})
        raise ValueError(f"GraspSet.load: use a .json or .npz path, got {path!r}")

    def _to_json(self) -> dict:
        d = {"format": FORMAT, "dof_names": list(self.dof_names), "info": self.info,
             "status": [str(s) for s in self.status]}
        for k in _ARRAYS:
            a = getattr(self, k)
            d[k] = {"dtype": str(a.dtype), "shape": list(a.shape), "data": a.ravel().tolist()}
        return d

    @classmethod
    def _from_json(cls, d) -> "GraspSet":
        arrays = {k: np.array(d[k]["data"], dtype=d[k]["dtype"]).reshape(d[k]["shape"]) for k in _ARRAYS}
        return cls(status=np.array(d["status"], dtype=str), dof_names=list(d["dof_names"]), info=d["info"], **arrays)

    def __eq__(self, other) -> bool:
        if not isinstance(other, GraspSet):
            return NotImplemented
        return (all(np.array_equal(getattr(self, k), getattr(other, k)) for k in _ARRAYS)
                and np.array_equal(self.status, other.status) and self.dof_names == other.dof_names
                and self.info == other.info)
