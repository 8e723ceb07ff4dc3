"""A reachability map folded over the hip yaw: the 6D map's one dimension that sampling need
not cover.

When the chain's first joint turns about a vertical axis (ARMAR-III's hip yaw), every pose
of the chain is that of the arm alone (yaw 0) turned about that axis: T(psi, q) =
Rz_hip(psi) T(0, q). Write a pose by its azimuth phi about the hip axis and its "canonical"
part c: the horizontal distance rho to the axis, the height z and the orientation turned back
by phi, Rz(-phi) R. Then T is reachable iff the arm alone reaches c at some azimuth phi - psi
with psi within the yaw limits. So the map stores, per cell of the 5D canonical grid
(rho, z, and Euler XYZ of Rz(-phi) R), a 64-bit mask of the azimuth sectors (5.6 degrees
each) in which some sample of the arm alone reached that cell, and a query asks whether any
sector of [phi - yaw_upper, phi - yaw_lower] is set. The yaw range (90 degrees on ARMAR-III)
spans 17 sectors, so a sample counts for every yaw within the limits: the samples only have
to cover 5 dimensions and the arm-alone azimuth. (RM4D, Rudorfer et al. 2025, folds a map
over the base's yaw in the same spirit, for a full turn.) A single interval per cell instead
of the mask was measured worse: the arm alone reaches one canonical cell at azimuths spread
over the whole circle in 10 % of the cells, and the interval filled the gaps (44 % false
positives at 1 M samples).
"""

from __future__ import annotations

import dataclasses
import time
from typing import Tuple

import numpy as np

from matgrasp import _core
from matgrasp.robot.map_store import load_map, reduce_by_key, save_map
from matgrasp.robot.model import ARM_CHAIN

from matgrasp.robot.ik import check_pose
from matgrasp.robot.reachability import _CHUNK, _STREAM_CHUNK, euler_xyz

FORMAT = "matgrasp.FoldedReachabilityMap/1"
_SECTORS = 64
_MERGE_EVERY = 4_000_000


def _yaw_axis(chain):
    """(x, y) of the chain's first joint axis, which must be vertical; the sign of its
    rotation about +z; its limits as world yaw angles."""
    M = np.asarray(chain.model.jointPlacements[1].homogeneous)
    from matgrasp.robot.model import _axis_of
    axis = M[:3, :3] @ _axis_of(chain.model.joints[1])
    if abs(abs(axis[2]) - 1.0) > 1e-9:
        raise ValueError(f"chain: {chain.name}'s first joint {chain.joint_names[0]} does not turn about "
                         f"a vertical axis (axis {axis}); the folded map needs a yaw joint first")
    lo, hi = chain.lower_limits[0], chain.upper_limits[0]
    sign = 1.0 if axis[2] > 0 else -1.0
    if sign < 0:
        lo, hi = -hi, -lo
    return M[:2, 3].copy(), sign, float(lo), float(hi)


@dataclasses.dataclass
class FoldedReachabilityMap:
    """Reachability of a chain whose first joint is a vertical yaw; see the module docstring.
    keys (K,) int64: sorted 5D cell ids (rho, z, roll, pitch, yaw of the canonical pose);
    sectors (K,) uint64: bit k set where the arm alone reached the cell at an azimuth in
    [-pi + k 2 pi / 64, -pi + (k + 1) 2 pi / 64); counts (K,) uint32. axis_xy: the yaw axis;
    yaw_limits: its range (world yaw, rad)."""

    robot: str
    chain: str
    frame: str
    axis_xy: np.ndarray
    yaw_limits: np.ndarray
    origin: np.ndarray          # (rho, z) lower corner
    position_resolution: float
    orientation_resolution: float
    shape: np.ndarray           # (5,) cells per axis
    keys: np.ndarray
    sectors: np.ndarray
    counts: np.ndarray
    joint_samples: int
    seed: int
    build_seconds: float = 0.0

    @classmethod
    def build(cls, robot, chain: str = ARM_CHAIN, frame: str = "gcp", joint_samples: int = 1_000_000,
              resolution: Tuple[float, float] = (0.05, 0.2), seed: int = 0, progress=None) -> "FoldedReachabilityMap":
        """Sample ``joint_samples`` joint vectors of the chain (the same seeded stream as
        ReachabilityMap.build) and record per canonical cell the arm-alone azimuth sectors."""
        samples = int(joint_samples)
        if samples < 1:
            raise ValueError(f"joint_samples: expected a positive count, got {joint_samples}")
        pos_res, ori_res = (float(v) for v in resolution)
        if not (pos_res > 0 and 0 < ori_res <= np.pi):
            raise ValueError(f"resolution: expected (position > 0 m, 0 < orientation <= pi rad), got {resolution}")
        kc = robot.chain(chain)
        kc.frame_id(frame)
        axis_xy, sign, lo, hi = _yaw_axis(kc)
        start = time.perf_counter()
        # The grid: rho from 0, z over the heights of 200,000 pilot samples (+1 cell).
        pilot = np.random.default_rng(987654321).uniform(kc.lower_limits, kc.upper_limits, (200_000, kc.num_dofs))
        p = np.concatenate([kc.batch_fk(pilot[i:i + _CHUNK], frame)[:, :3, 3] for i in range(0, len(pilot), _CHUNK)])
        d = p[:, :2] - axis_xy
        rho_max = np.hypot(d[:, 0], d[:, 1]).max()
        origin = np.array([0.0, np.floor(p[:, 2].min() / pos_res - 1) * pos_res])
        top = np.array([np.ceil(rho_max / pos_res + 1) * pos_res, np.ceil(p[:, 2].max() / pos_res + 1) * pos_res])
        n_pos = np.maximum(np.ceil((top - origin) / pos_res - 1e-9).astype(int), 1)
        n_ori = np.array([int(np.ceil(2 * np.pi / ori_res - 1e-9)), int(np.ceil(np.pi / ori_res - 1e-9)),
                          int(np.ceil(2 * np.pi / ori_res - 1e-9))])
        m = cls(robot=robot.name, chain=chain, frame=frame, axis_xy=axis_xy, yaw_limits=np.array([lo, hi]),
                origin=origin, position_resolution=pos_res, orientation_resolution=ori_res,
                shape=np.concatenate([n_pos, n_ori]), keys=np.zeros(0, np.int64),
                sectors=np.zeros(0, np.uint64), counts=np.zeros(0, np.uint32), joint_samples=samples, seed=int(seed))
        rng = np.random.default_rng(seed)
        acc = (np.zeros(0, np.int64), np.zeros(0, np.uint64), np.zeros(0, np.int64))
        pending, n_pending, done = [], 0, 0
        while done < samples:
            block = rng.uniform(kc.lower_limits, kc.upper_limits, (_STREAM_CHUNK, kc.num_dofs))[:samples - done]
            for i in range(0, len(block), _CHUNK):
                q = block[i:i + _CHUNK]
                ids, phi = m._canonical(kc.batch_fk(q, frame))
                keep = ids >= 0
                # The arm alone (yaw 0) reached this canonical cell at azimuth phi - yaw.
                arm_phi = _wrap(phi[keep] - sign * q[keep, 0])
                pending.append((ids[keep], arm_phi))
                n_pending += int(keep.sum())
            done += len(block)
            if n_pending >= _MERGE_EVERY or done >= samples:
                ids = np.concatenate([a for a, _ in pending])
                bit = np.left_shift(np.uint64(1), _sector(np.concatenate([b for _, b in pending])).astype(np.uint64))
                acc = _merge(acc, (ids, bit, np.ones(len(ids), np.int64)))
                pending, n_pending = [], 0
            if progress is not None:
                progress(done, samples)
        m.keys, m.sectors = acc[0], acc[1]
        m.counts = np.minimum(acc[2], np.iinfo(np.uint32).max).astype(np.uint32)
        m.build_seconds = time.perf_counter() - start
        return m

    # --- geometry -------------------------------------------------------------------------

    def _coordinates(self, T):
        """(N, 5) continuous cell coordinates (rho, z, roll, pitch, yaw of the canonical pose,
        in cells: the integer part is the cell) and (N,) azimuths of (N, 4, 4) poses."""
        d = T[:, :2, 3] - self.axis_xy
        rho = np.hypot(d[:, 0], d[:, 1])
        phi = np.arctan2(d[:, 1], d[:, 0])
        c, s = np.cos(phi), np.sin(phi)
        # Rz(-phi) R: rows 0 and 1 of R mixed.
        R = T[:, :3, :3]
        Rc = np.empty_like(R)
        Rc[:, 0] = c[:, None] * R[:, 0] + s[:, None] * R[:, 1]
        Rc[:, 1] = -s[:, None] * R[:, 0] + c[:, None] * R[:, 1]
        Rc[:, 2] = R[:, 2]
        e = euler_xyz(Rc)
        e[:, 0] += np.pi
        e[:, 1] += np.pi / 2
        e[:, 2] += np.pi
        pos = (np.stack([rho, T[:, 2, 3]], axis=1) - self.origin) / self.position_resolution
        return np.concatenate([pos, e / self.orientation_resolution], axis=1), phi

    def _ids(self, cells):
        """(N,) ids of (N, 5) integer cells, -1 outside the position grid."""
        shape = self.shape.astype(np.int64)
        io = np.minimum(cells[:, 2:], shape[2:] - 1)
        inside = np.all((cells[:, :2] >= 0) & (cells[:, :2] < shape[:2]), axis=1)
        idx = np.where(inside[:, None], np.concatenate([cells[:, :2], io], axis=1), 0)
        return np.where(inside, np.ravel_multi_index(tuple(idx.T), tuple(shape)), -1)

    def _canonical(self, T):
        """(N,) canonical cell ids (-1 outside) and (N,) azimuths of (N, 4, 4) poses."""
        x, phi = self._coordinates(T)
        return self._ids(np.floor(x).astype(np.int64)), phi

    def _row_table(self):
        # A dense cell -> row table (4 bytes per canonical cell, 31 MB at the default
        # resolution), made on the first query: one lookup instead of a binary search over
        # the keys (measured 4.7 vs ~1 us per pose here).
        table = getattr(self, "_table", None)
        if table is None or getattr(self, "_table_for", None) is not self.keys:
            table = np.full(int(np.prod(self.shape.astype(np.int64))), -1, np.int32)
            table[self.keys] = np.arange(len(self.keys), dtype=np.int32)
            self._table, self._table_for = table, self.keys
        return table

    def _rows(self, poses):
        """(N,) row of each pose's canonical cell (-1: never reached) and (N,) azimuths."""
        T = check_pose(poses, "poses").reshape(-1, 4, 4)
        ids, phi = self._canonical(T)
        return np.where(ids >= 0, self._row_table()[np.maximum(ids, 0)], -1), phi

    def is_reachable(self, poses, neighbours: bool = False) -> np.ndarray:
        """(N,) bool: the canonical cell was reached by the arm alone at an azimuth that some
        yaw within the limits turns into the pose's azimuth. With ``neighbours``, a pose also
        counts where a cell around its point was reached, at an azimuth one sector wider on
        each side: its own cell and, per axis, the next cell on the side its point is nearer to
        (2^5 cells; roll and yaw wrap, pitch stays in range; the last roll and yaw cells end at
        2 pi, short of a whole cell, so a point in one is within half a cell of both neighbours
        and the 32 are taken again with that axis's other neighbour). So every pose within
        half a cell of a sample's canonical coordinates, at its azimuth, is accepted: a filter
        that misses fewer reachable poses (one near a cell's border whose own cell no sample
        hit) and lets more unreachable ones through. The lookup is C++
        (``_core._folded_map_reachable``): in numpy it took 8-24 us per pose batched and 0.8 ms
        for one pose, per-call overhead over the 64 cells (the same answers on 40,000 poses)."""
        T = np.asarray(poses, dtype=float)
        if T.shape[-2:] != (4, 4):
            raise ValueError(f"poses: expected finite (4, 4) homogeneous transforms, got shape {T.shape}")
        # (the C++ side checks each pose as check_pose does)
        return _core._folded_map_reachable(T.reshape(-1, 4, 4), *self._lookup_args(), bool(neighbours))

    def _lookup_args(self) -> Tuple[list, list, list, float, float, list, np.ndarray, np.ndarray]:
        """The grid, cell table and sector masks as _core._folded_map_reachable takes them,
        made once (a query of one pose costs microseconds; converting them each time, tens)."""
        args = getattr(self, "_args", None)
        if args is None or getattr(self, "_args_for", None) is not self.keys:
            args = (self.axis_xy.tolist(), self.yaw_limits.tolist(), self.origin.tolist(),
                    float(self.position_resolution), float(self.orientation_resolution),
                    self.shape.astype(np.int64).tolist(), self._row_table(),
                    np.ascontiguousarray(self.sectors, dtype=np.uint64))
            self._args, self._args_for = args, self.keys
        return args

    def _window(self, phi, widen: int = 0):
        """(N,) uint64 masks of the sectors of the arm-alone azimuths phi - yaw, yaw in limits
        (and ``widen`` sectors more on each side)."""
        w = widen * 2 * np.pi / _SECTORS
        a = _sector(phi - self.yaw_limits[1] - w)
        b = _sector(phi - self.yaw_limits[0] + w)
        width = (b - a) % _SECTORS + 1
        ones = np.where(width >= _SECTORS, np.uint64(0xFFFFFFFFFFFFFFFF),
                        np.left_shift(np.uint64(1), np.minimum(width, 63).astype(np.uint64)) - np.uint64(1))
        a = a.astype(np.uint64)
        rotated = np.left_shift(ones, a) | np.right_shift(ones, (np.uint64(_SECTORS) - a) % np.uint64(_SECTORS))
        return np.where(a == 0, ones, rotated)

    def score(self, poses) -> np.ndarray:
        """(N,) the canonical cell's sample count over the largest, 0 where unreachable."""
        rows, _ = self._rows(poses)
        reach = self.is_reachable(poses)
        top = max(int(self.counts.max()) if len(self.counts) else 1, 1)
        return np.where(reach, self.counts[np.maximum(rows, 0)] / top, 0.0)

    def slice_fraction(self, z: float, xs=None, ys=None):
        """Reachable fraction of the canonical orientation cells per (x, y) point of the
        horizontal plane at height z (default: a 50 mm grid over +-1 m around the axis)."""
        shape = self.shape.astype(np.int64)
        iz = int(np.floor((z - self.origin[1]) / self.position_resolution))
        if not 0 <= iz < shape[1]:
            raise ValueError(f"z: {z} m is outside the map's height range")
        r = self.position_resolution
        xs = self.axis_xy[0] + np.arange(-1.0, 1.0 + 1e-9, r) if xs is None else np.asarray(xs, float)
        ys = self.axis_xy[1] + np.arange(-1.0, 1.0 + 1e-9, r) if ys is None else np.asarray(ys, float)
        cells = np.unravel_index(self.keys, tuple(shape))
        layer = cells[1] == iz
        irho, sec = cells[0][layer], self.sectors[layer]
        X, Y = np.meshgrid(xs, ys, indexing="ij")
        rho = np.hypot(X - self.axis_xy[0], Y - self.axis_xy[1])
        window = self._window(np.arctan2(Y - self.axis_xy[1], X - self.axis_xy[0]).ravel()).reshape(X.shape)
        frac = np.zeros(X.shape)
        ir = np.floor(rho / r).astype(int)
        for i in np.unique(ir):
            sel = irho == i
            if sel.any():
                mask = ir == i
                frac[mask] = ((window[mask][:, None] & sec[sel][None]) != 0).sum(axis=1) / np.prod(shape[2:])
        return frac, xs, ys

    def __repr__(self) -> str:
        return (f"<FoldedReachabilityMap {self.robot}/{self.chain}/{self.frame}: {self.joint_samples} joint samples, "
                f"{len(self.keys)} of {int(np.prod(self.shape.astype(np.int64)))} canonical cells hit, "
                f"{self.position_resolution} m x {self.orientation_resolution} rad>")

    # --- persistence ----------------------------------------------------------------------

    _FIELDS = ("axis_xy", "yaw_limits", "origin", "shape", "keys", "sectors", "counts")

    def save(self, path) -> str:
        """Write an .npz atomically (a temporary file beside it, then a rename)."""
        return save_map(path, FORMAT, dict(
            robot=self.robot, chain=self.chain, frame=self.frame, position_resolution=self.position_resolution,
            orientation_resolution=self.orientation_resolution, joint_samples=self.joint_samples, seed=self.seed,
            build_seconds=self.build_seconds, **{k: getattr(self, k) for k in self._FIELDS}))

    @classmethod
    def load(cls, path) -> "FoldedReachabilityMap":
        z = load_map(path, FORMAT)
        return cls(robot=str(z["robot"]), chain=str(z["chain"]), frame=str(z["frame"]),
                   position_resolution=float(z["position_resolution"]),
                   orientation_resolution=float(z["orientation_resolution"]), joint_samples=int(z["joint_samples"] if "joint_samples" in z else z["samples"]),
                   seed=int(z["seed"]), build_seconds=float(z["build_seconds"]), **{k: z[k] for k in cls._FIELDS})


def _wrap(a):
    return (a + np.pi) % (2 * np.pi) - np.pi


def _sector(phi):
    """Sector index 0..63 of azimuths (any real angle)."""
    return (np.floor((_wrap(phi) + np.pi) / (2 * np.pi) * _SECTORS).astype(np.int64)) % _SECTORS


def _merge(a, b):
    """Per key: or of the sector masks, sum of the counts, of two (keys, masks, counts) sets."""
    return reduce_by_key(np.concatenate([a[0], b[0]]), [(np.concatenate([a[1], b[1]]), np.bitwise_or),
                                                        (np.concatenate([a[2], b[2]]), np.add)])
