"""GraspSet: the planner's result with its provenance, saved and loaded losslessly (JSON for
people, NPZ for arrays)."""

from __future__ import annotations

import dataclasses
import json
import os
from typing import Any, Dict, List

import numpy as np

from matgrasp.fileio import atomic_write

_ARRAYS = ("poses", "joint_values", "epsilon", "volume", "force_closure", "candidate",
           "targets", "approaches", "orientations", "contact_offsets", "contact_points", "contact_normals",
           "robustness", "approach_joint_values")
#: Arrays a file may lack (written before they existed): filled in on loading (robustness NaN,
#: approach_joint_values as execution approached before it was planned: see __post_init__).
_OPTIONAL = ("robustness", "approach_joint_values")
FORMAT = "matgrasp.GraspSet/1"


@dataclasses.dataclass(eq=False)
class GraspSet:
    """Tried grasps of one object, in the object frame (metres, radians).

    poses (G, 4, 4): hand base frame in the object frame; joint_values (G, D): the hand's DoFs;
    epsilon, volume (G,): Ferrari-Canny epsilon and GWS volume; force_closure (G,) bool;
    status (G,) str: why a grasp failed ("force_closure" when it did not; names of
    ``matgrasp.GraspStatus``); candidate (G,) int: the candidate it came from, whose targets /
    approaches / orientations (G, 3) are kept too; contacts of grasp g:
    contact_points[contact_offsets[g]:contact_offsets[g+1]] (C, 3), with inward normals
    contact_normals; info: parameters, counts, timings and provenance: ``info["object"]``
    (source, mesh_hash of the mesh at its scale, extent), ``info["hand"]`` (name, source),
    ``info["software"]``. robustness (G,): the share of force-closure trials with the hand
    shifted off its pose (``matgrasp.planning.robustness``), NaN where not computed.
    approach_joint_values (G, D): the hand's DoFs to approach with (open; with a table, the
    fingers that would cross it curled off it); sets without it get the open hand (0) with
    palm_flexion at its planned value.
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
    robustness: Any = None
    approach_joint_values: Any = None

    def __post_init__(self):
        g = len(self.poses)  # the grasp count every other field is checked against
        if self.approach_joint_values is None:
            jv = np.asarray(self.joint_values, dtype=float)
            self.approach_joint_values = np.zeros_like(jv)
            if "palm_flexion" in self.dof_names and jv.ndim == 2:
                k = self.dof_names.index("palm_flexion")
                self.approach_joint_values[:, k] = jv[:, k]
        self.approach_joint_values = np.asarray(self.approach_joint_values, dtype=float)
        if self.robustness is None:
            self.robustness = np.full(g, np.nan)
        self.robustness = np.asarray(self.robustness, dtype=float)
        if self.robustness.shape != (g,):
            raise ValueError(f"robustness: expected shape ({g},) for {g} grasps, got {self.robustness.shape}")

    def _check(self) -> "GraspSet":
        """Raises ValueError naming the field and the problem: shapes that disagree, values that
        are not finite, poses that are not rigid transforms, contact offsets out of order (what
        a hand-edited file gets wrong; ``load`` checks every set it reads). Returns self."""
        g = len(np.atleast_1d(self.poses)) if np.ndim(self.poses) else 0
        self.poses = np.asarray(self.poses, dtype=float)
        if self.poses.shape != (g, 4, 4):
            raise ValueError(f"poses: expected shape (G, 4, 4), got {self.poses.shape}")
        shapes = {"epsilon": (g,), "volume": (g,), "force_closure": (g,), "status": (g,), "candidate": (g,),
                  "robustness": (g,), "targets": (g, 3), "approaches": (g, 3), "orientations": (g, 3),
                  "contact_offsets": (g + 1,)}
        for name, shape in shapes.items():
            a = np.asarray(getattr(self, name))
            if a.shape != shape:
                raise ValueError(f"{name}: expected shape {shape} for {g} grasps, got {a.shape}")
        self.robustness = np.asarray(self.robustness, dtype=float)
        for name in ("joint_values", "approach_joint_values"):
            jv = np.asarray(getattr(self, name), dtype=float)
            if jv.ndim != 2 or jv.shape[0] != g or jv.shape[1] != len(self.dof_names):
                raise ValueError(f"{name}: expected shape ({g}, {len(self.dof_names)}) (grasps x dof_names), "
                                 f"got {jv.shape}")
        if not all(isinstance(n, str) and n for n in self.dof_names):
            raise ValueError("dof_names: expected non-empty strings")
        for name in ("poses", "joint_values", "approach_joint_values", "epsilon", "targets", "approaches", "orientations", "contact_points",
                     "contact_normals"):
            a = np.asarray(getattr(self, name), dtype=float)
            if not np.all(np.isfinite(a)):
                bad = np.argwhere(~np.isfinite(a))[0].tolist()
                raise ValueError(f"{name}: not finite at {bad}")
        if np.any(np.asarray(self.epsilon, dtype=float) < 0):
            raise ValueError("epsilon: expected values >= 0")
        from matgrasp.planning.trial import STATUS_NAMES
        status = np.asarray(self.status).astype(str)
        unknown = sorted(set(status.tolist()) - set(STATUS_NAMES))
        if unknown:
            raise ValueError(f"status: {unknown[0]!r} is not a grasp status; expected one of {', '.join(STATUS_NAMES)}")
        if g:
            R = self.poses[:, :3, :3]
            err = np.abs(R @ np.transpose(R, (0, 2, 1)) - np.eye(3)).max(axis=(1, 2))
            bottom = np.abs(self.poses[:, 3] - [0, 0, 0, 1]).max(axis=1)
            bad = np.flatnonzero((err > 1e-6) | (np.linalg.det(R) < 0) | (bottom > 1e-12))
            if len(bad):
                raise ValueError(f"poses: grasp {bad[0]} is not a rigid transform (rotation off by "
                                 f"{err[bad[0]]:.3g}, last row {self.poses[bad[0], 3].tolist()})")
            extent = float((self.info.get("object") or {}).get("extent") or 1.0)
            far = np.abs(self.poses[:, :3, 3]).max(axis=1) > 100 * max(extent, 0.01)
            if far.any():
                raise ValueError(f"poses: grasp {np.flatnonzero(far)[0]} lies {np.abs(self.poses[far][0, :3, 3]).max():.3g}"
                                 f" m from the object, over 100 times its size")
        off = np.asarray(self.contact_offsets)
        points = np.asarray(self.contact_points)
        if off[0] != 0 or np.any(np.diff(off) < 0) or off[-1] != len(points) or points.shape != (len(points), 3) \
                or np.asarray(self.contact_normals).shape != points.shape:
            raise ValueError(f"contact_offsets: expected 0, ..., {len(points)} non-decreasing over (C, 3) "
                             f"contact_points and contact_normals, got offsets ending {off[-1]} for "
                             f"{points.shape} points")
        return self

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

    def subset(self, rows) -> "GraspSet":
        """The grasps at ``rows`` (indices or a boolean mask), in that order, with their
        contacts; parameters and provenance are kept."""
        idx = np.arange(len(self))[np.asarray(rows)] if np.asarray(rows).dtype == bool else np.asarray(rows, dtype=np.int64)
        counts = np.diff(self.contact_offsets)[idx]
        pieces = [np.arange(self.contact_offsets[g], self.contact_offsets[g + 1]) for g in idx]
        take = np.concatenate(pieces) if pieces else np.zeros(0, dtype=np.int64)
        arrays = {k: getattr(self, k)[idx] for k in _ARRAYS if k not in ("contact_offsets", "contact_points",
                                                                         "contact_normals")}
        return GraspSet(status=self.status[idx], contact_offsets=np.concatenate([[0], np.cumsum(counts)]).astype(np.int64),
                        contact_points=self.contact_points[take].reshape(-1, 3),
                        contact_normals=self.contact_normals[take].reshape(-1, 3),
                        dof_names=list(self.dof_names), info=dict(self.info), **arrays)

    def __repr__(self) -> str:
        fc = int(np.sum(self.force_closure))
        best = f", best epsilon {self.epsilon[self.best(1)[0]]:.4f}" if fc else ""
        obj = self.info.get("object", {}).get("source")
        hand = self.info.get("hand", {}).get("name")
        about = f" of {os.path.basename(str(obj))}" if obj else ""
        about += f" with {hand}" if hand else ""
        return f"<GraspSet{about}: {len(self)} grasps, {fc} force closure{best}>"

    # --- provenance ------------------------------------------------------------------------

    def check_matches(self, mesh=None, hand=None) -> None:
        """Raises ValueError unless this set was planned for ``mesh`` (same content hash: the
        same vertices at the same scale) and ``hand`` (same name and DoFs). Sets from files
        without provenance are refused too: nothing says what they belong to."""
        from matgrasp.fingerprint import mesh_hash

        if mesh is not None:
            recorded = self.info.get("object", {}).get("mesh_hash")
            if recorded is None:
                raise ValueError("this grasp set records no object (saved by an older matgrasp?): "
                                 "cannot tell which mesh it belongs to; plan it again")
            actual = mesh_hash(mesh)
            if actual != recorded:
                src = self.info.get("object", {}).get("source", "?")
                raise ValueError(
                    f"this grasp set was planned for another object or scale ({src}, mesh hash {recorded}); "
                    f"the mesh given has hash {actual}. Load the same file with the same --units / "
                    "--target-size, or plan again")
        if hand is not None:
            recorded = self.info.get("hand", {})
            if recorded.get("name") != hand.name or list(self.dof_names) != list(hand.dof_names):
                raise ValueError(f"this grasp set was planned for the hand {recorded.get('name')!r} "
                                 f"({len(self.dof_names)} DoFs), not {hand.name!r} ({hand.num_dofs} DoFs)")

    # --- persistence -----------------------------------------------------------------------

    def save(self, path) -> str:
        """Write to ``path``: ``.json`` (readable, every number round-trips exactly) or
        ``.npz`` (arrays). Atomic: a temporary file beside it, then a rename; an interrupted
        save leaves the old file (or none), never a partial one. The file gets the usual
        permissions (0666 less the umask), not the temporary file's 0600."""
        path = os.fspath(path)
        kind = os.path.splitext(path)[1].lower()
        if kind not in (".json", ".npz"):
            raise ValueError(f"GraspSet.save: use a .json or .npz path, got {path!r}")
        directory = os.path.dirname(os.path.abspath(path))
        if not os.path.isdir(directory):
            raise ValueError(f"GraspSet.save: the folder {directory} does not exist")
        try:
            with atomic_write(path) as f:
                if kind == ".json":
                    f.write(json.dumps(self._to_json(), indent=1).encode())
                else:
                    np.savez(f, format=np.array(FORMAT), status=self.status.astype(str),
                             dof_names=np.array(self.dof_names, dtype=str),
                             info=np.array(json.dumps(self.info)),
                             **{k: getattr(self, k) for k in _ARRAYS})
        except OSError as e:
            raise OSError(f"GraspSet.save: cannot write {path}: {e.strerror or e}") from None
        return path

    @classmethod
    def load(cls, path) -> "GraspSet":
        """The set saved at ``path`` (.json or .npz), every field checked. Raises ValueError
        naming the file, the field and the problem (also for a file that does not parse)."""
        path = os.fspath(path)
        kind = os.path.splitext(path)[1].lower()
        if kind not in (".json", ".npz"):
            raise ValueError(f"GraspSet.load: use a .json or .npz path, got {path!r}")
        try:
            if kind == ".json":
                with open(path) as f:
                    d = json.load(f)
                if not isinstance(d, dict) or d.get("format") != FORMAT:
                    raise ValueError(f"not a {FORMAT} file")
                return cls._from_json(d)._check()
            with np.load(path, allow_pickle=False) as z:
                if "format" not in z.files or str(z["format"]) != FORMAT:
                    raise ValueError(f"not a {FORMAT} file")
                missing = [k for k in ("status", "dof_names", "info", *_ARRAYS) if k not in z.files and k not in _OPTIONAL]
                if missing:
                    raise ValueError(f"missing field {missing[0]!r}")
                return cls(status=z["status"].astype(str), dof_names=[str(s) for s in z["dof_names"]],
                           info=json.loads(str(z["info"])),
                           **{k: z[k] for k in _ARRAYS if k in z.files})._check()
        except json.JSONDecodeError as e:
            raise ValueError(f"{path}: not valid JSON (line {e.lineno}, column {e.colno}: {e.msg})") from None
        except (ValueError, TypeError, KeyError) as e:
            what = f"missing field {e.args[0]!r}" if isinstance(e, KeyError) else str(e)
            raise ValueError(f"{path}: {what}") from None

    def _to_json(self) -> dict:
        d = {"format": FORMAT, "dof_names": list(self.dof_names), "info": self.info,
             "status": [str(s) for s in self.status]}
        for k in _ARRAYS:
            a = getattr(self, k)
            d[k] = {"dtype": str(a.dtype), "shape": list(a.shape), "data": a.ravel().tolist()}
        return d

    @classmethod
    def _from_json(cls, d) -> "GraspSet":
        arrays = {}
        for k in _ARRAYS:
            if k not in d and k in _OPTIONAL:
                continue
            field = d[k]
            if not isinstance(field, dict) or not {"data", "dtype", "shape"} <= set(field):
                raise ValueError(f"{k}: expected {{dtype, shape, data}}, got {type(field).__name__}")
            try:
                arrays[k] = np.array(field["data"], dtype=field["dtype"]).reshape(field["shape"])
            except (ValueError, TypeError) as e:
                raise ValueError(f"{k}: {e}") from None
        if not isinstance(d["info"], dict):
            raise ValueError(f"info: expected an object, got {type(d['info']).__name__}")
        return cls(status=np.array(d["status"], dtype=str), dof_names=list(d["dof_names"]), info=d["info"], **arrays)

    def __eq__(self, other) -> bool:
        if not isinstance(other, GraspSet):
            return NotImplemented
        return (all(np.array_equal(getattr(self, k), getattr(other, k), equal_nan=getattr(self, k).dtype.kind == "f")
                    for k in _ARRAYS)
                and np.array_equal(self.status, other.status) and self.dof_names == other.dof_names
                and self.info == other.info)
