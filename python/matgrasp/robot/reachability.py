"""The reachability space of a chain's frame (after N. Vahrenkamp et al., "Workspace Analysis
for Planning Human-Robot Interaction Tasks", Humanoids 2016, and Simox's
WorkspaceRepresentation / Reachability used on ARMAR-III).

Built by sampling the chain's joint space uniformly within the limits, computing the frame's
pose for every sample (vectorised forward kinematics) and counting the samples per cell of a
6D grid: position (x, y, z) cells of ``position_resolution`` metres over the sampled workspace
times orientation cells of ``orientation_resolution`` radians over extrinsic Euler XYZ angles
(roll, pitch, yaw; R = Rz(yaw) Ry(pitch) Rx(roll), Simox's convention). Simox's defaults are
50 mm and 0.2 rad. A pose is reachable where its cell holds at least one sample; the map only
says "maybe" for the poses of a hit cell, so grasp selection confirms with IK.

Storage is sparse: the sorted ids of the non-empty cells and their hit counts (a dense grid of
ARMAR's workspace at the default resolution has ~5e8 cells, of which a few percent are hit).
"""

from __future__ import annotations

import dataclasses
import time
from typing import Tuple

import numpy as np

from matgrasp.robot.map_store import load_map, reduce_by_key, save_map
from matgrasp.robot.model import ARM_CHAIN

from matgrasp.robot.ik import check_pose

FORMAT = "matgrasp.ReachabilityMap/1"
_CHUNK = 16384          # FK batch: cache-sized arrays (1.2 s per million here vs 2.8 s unchunked)
_STREAM_CHUNK = 65536   # the seeded sample stream is drawn in blocks of this size, so a map of
                        # N samples uses exactly the first N samples of a bigger map's stream
_MERGE_EVERY = 4_000_000


def euler_xyz(R: np.ndarray) -> np.ndarray:
    """(N, 3) extrinsic XYZ Euler angles (roll, pitch, yaw) of (N, 3, 3) rotations."""
    roll = np.arctan2(R[:, 2, 1], R[:, 2, 2])
    pitch = np.arcsin(np.clip(-R[:, 2, 0], -1.0, 1.0))
    yaw = np.arctan2(R[:, 1, 0], R[:, 0, 0])
    return np.stack([roll, pitch, yaw], axis=1)


@dataclasses.dataclass
class ReachabilityMap:
    """A 6D reachability grid of one frame of one chain; see the module docstring.

    keys (K,) int64: sorted ids of the non-empty cells; counts (K,) uint32: samples per cell.
    origin (3,): the position grid's lower corner (m), shape (6,): cells per axis (x, y, z,
    roll, pitch, yaw)."""

    robot: str
    chain: str
    frame: str
    origin: np.ndarray
    position_resolution: float
    orientation_resolution: float
    shape: np.ndarray
    keys: np.ndarray
    counts: np.ndarray
    joint_samples: int
    seed: int
    build_seconds: float = 0.0

    # --- building -------------------------------------------------------------------------

    @classmethod
    def build(cls, robot, chain: str = ARM_CHAIN, frame: str = "gcp", joint_samples: int = 1_000_000,
              resolution: Tuple[float, float] = (0.05, 0.2), bounds=None, seed: int = 0,
              progress=None) -> "ReachabilityMap":
        """Sample ``joint_samples`` joint vectors (seeded) and count them per cell.

        resolution: (position m, orientation rad). bounds: ((3,) lower, (3,) upper) corners
        of the position grid in the robot frame; default the box around 200,000 samples of
        a fixed seed, one cell wider on every side (the same for every map of this chain and
        frame, so maps of different sizes share one grid). progress: callable(done, total)."""
        samples = int(joint_samples)
        if samples < 1:
            raise ValueError(f"joint_samples: expected a positive count, got {joint_samples}")
        pos_res, ori_res = (float(v) for v in resolution)
        if not (pos_res > 0 and 0 < ori_res <= np.pi):
            raise ValueError(f"resolution: expected (position > 0 m, 0 < orientation <= pi rad), got {resolution}")
        kc = robot.chain(chain)
        kc.frame_id(frame)
        start = time.perf_counter()
        if bounds is None:
            pilot = np.random.default_rng(987654321).uniform(kc.lower_limits, kc.upper_limits, (200_000, kc.num_dofs))
            p = np.concatenate([kc.batch_fk(pilot[i:i + _CHUNK], frame)[:, :3, 3] for i in range(0, len(pilot), _CHUNK)])
            lower = np.floor(p.min(axis=0) / pos_res - 1) * pos_res
            upper = np.ceil(p.max(axis=0) / pos_res + 1) * pos_res
        else:
            lower, upper = (np.asarray(b, dtype=float).reshape(3) for b in bounds)
            if not np.all(upper > lower):
                raise ValueError(f"bounds: upper {upper} must exceed lower {lower} on every axis")
        n_pos = np.maximum(np.ceil((upper - lower) / pos_res - 1e-9).astype(int), 1)
        n_ori = np.array([int(np.ceil(2 * np.pi / ori_res - 1e-9)), int(np.ceil(np.pi / ori_res - 1e-9)),
                          int(np.ceil(2 * np.pi / ori_res - 1e-9))])
        m = cls(robot=robot.name, chain=chain, frame=frame, origin=lower, position_resolution=pos_res,
                orientation_resolution=ori_res, shape=np.concatenate([n_pos, n_ori]),
                keys=np.zeros(0, np.int64), counts=np.zeros(0, np.uint32), joint_samples=samples, seed=int(seed))
        rng = np.random.default_rng(seed)
        keys, counts = m.keys, m.counts.astype(np.int64)
        pending, n_pending = [], 0
        done = 0
        while done < samples:
            block = rng.uniform(kc.lower_limits, kc.upper_limits, (_STREAM_CHUNK, kc.num_dofs))[:samples - done]
            for i in range(0, len(block), _CHUNK):
                ids = m.cell_ids(kc.batch_fk(block[i:i + _CHUNK], frame), check=False)
                ids = ids[ids >= 0]
                pending.append(ids)
                n_pending += len(ids)
            done += len(block)
            if n_pending >= _MERGE_EVERY or done >= samples:
                keys, counts = _merge(keys, counts, np.concatenate(pending))
                pending, n_pending = [], 0
            if progress is not None:
                progress(done, samples)
        m.keys = keys
        m.counts = np.minimum(counts, np.iinfo(np.uint32).max).astype(np.uint32)
        m.build_seconds = time.perf_counter() - start
        return m

    # --- queries --------------------------------------------------------------------------

    @property
    def num_cells(self) -> int:
        return int(np.prod(self.shape.astype(np.int64)))

    def cell_ids(self, poses, check: bool = True) -> np.ndarray:
        """(N,) int64 cell ids of (N, 4, 4) poses; -1 for positions outside the grid."""
        T = check_pose(poses, "poses") if check else poses
        T = T.reshape(-1, 4, 4)
        ip = np.floor((T[:, :3, 3] - self.origin) / self.position_resolution).astype(np.int64)
        e = euler_xyz(T[:, :3, :3])
        e[:, 0] += np.pi
        e[:, 1] += np.pi / 2
        e[:, 2] += np.pi
        io = np.floor(e / self.orientation_resolution).astype(np.int64)
        shape = self.shape.astype(np.int64)
        io = np.minimum(io, shape[3:] - 1)  # angle == pi exactly
        inside = np.all((ip >= 0) & (ip < shape[:3]), axis=1)
        idx = np.concatenate([ip, io], axis=1)
        ids = np.ravel_multi_index(tuple(np.where(inside[:, None], idx, 0).T), tuple(shape))
        return np.where(inside, ids, -1)

    def counts_of(self, poses) -> np.ndarray:
        """(N,) samples in each pose's cell (0 where none or outside)."""
        ids = self.cell_ids(poses)
        if len(self.keys) == 0:
            return np.zeros(len(ids), np.int64)
        pos = np.minimum(np.searchsorted(self.keys, ids), len(self.keys) - 1)
        hit = (self.keys[pos] == ids) & (ids >= 0)
        return np.where(hit, self.counts[pos], 0).astype(np.int64)

    def is_reachable(self, poses) -> np.ndarray:
        """(N,) bool: the pose's cell holds at least one sample."""
        ids = self.cell_ids(poses)
        bits = self._bitset()
        safe = np.maximum(ids, 0)
        hit = (bits[safe >> 3] >> (safe & 7).astype(np.uint8)) & 1
        return (hit == 1) & (ids >= 0)

    def _bitset(self) -> np.ndarray:
        """One bit per cell (a 10 M-sample map at Simox's resolution: 48 MB), made on the
        first query: a lookup is one memory access where searchsorted over millions of keys
        costs ~20 (measured 3.4 vs ~1 us per pose here)."""
        bits = getattr(self, "_bits", None)
        if bits is None or getattr(self, "_bits_for", None) is not self.keys:
            bits = np.zeros((self.num_cells + 7) // 8, np.uint8)
            # Keys are unique, so the bits within one byte are distinct: adding == or-ing.
            np.add.at(bits, self.keys >> 3, (1 << (self.keys & 7)).astype(np.uint8))
            self._bits, self._bits_for = bits, self.keys
        return bits

    def score(self, poses) -> np.ndarray:
        """(N,) the cell's sample count over the map's largest count, in [0, 1]: how many
        configurations reach that neighbourhood (Vahrenkamp's reachability quality)."""
        top = int(self.counts.max()) if len(self.counts) else 1
        return self.counts_of(poses) / max(top, 1)

    def slice_fraction(self, z: float) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Reachable fraction of the orientation cells per (x, y) position cell of the
        horizontal layer containing height z: (nx, ny) array, x cell centres, y cell centres."""
        shape = self.shape.astype(np.int64)
        iz = int(np.floor((z - self.origin[2]) / self.position_resolution))
        if not 0 <= iz < shape[2]:
            raise ValueError(f"z: {z} m is outside the map's height range "
                             f"[{self.origin[2]}, {self.origin[2] + shape[2] * self.position_resolution}]")
        cells = np.unravel_index(self.keys, tuple(shape))
        layer = cells[2] == iz
        frac = np.zeros((shape[0], shape[1]))
        np.add.at(frac, (cells[0][layer], cells[1][layer]), 1.0)
        frac /= np.prod(shape[3:])
        xs = self.origin[0] + (np.arange(shape[0]) + 0.5) * self.position_resolution
        ys = self.origin[1] + (np.arange(shape[1]) + 0.5) * self.position_resolution
        return frac, xs, ys

    def __repr__(self) -> str:
        return (f"<ReachabilityMap {self.robot}/{self.chain}/{self.frame}: {self.joint_samples} joint samples, "
                f"{len(self.keys)} of {self.num_cells} cells hit, {self.position_resolution} m x "
                f"{self.orientation_resolution} rad>")

    # --- persistence ----------------------------------------------------------------------

    def save(self, path) -> str:
        """Write an .npz atomically (a temporary file beside it, then a rename)."""
        return save_map(path, FORMAT, dict(
            robot=self.robot, chain=self.chain, frame=self.frame, origin=self.origin,
            position_resolution=self.position_resolution, orientation_resolution=self.orientation_resolution,
            shape=self.shape, keys=self.keys, counts=self.counts, joint_samples=self.joint_samples, seed=self.seed,
            build_seconds=self.build_seconds))

    @classmethod
    def load(cls, path) -> "ReachabilityMap":
        z = load_map(path, FORMAT)
        return cls(robot=str(z["robot"]), chain=str(z["chain"]), frame=str(z["frame"]),
                   origin=z["origin"].astype(float), position_resolution=float(z["position_resolution"]),
                   orientation_resolution=float(z["orientation_resolution"]), shape=z["shape"].astype(np.int64),
                   keys=z["keys"].astype(np.int64), counts=z["counts"].astype(np.uint32),
                   joint_samples=int(z["joint_samples"] if "joint_samples" in z else z["samples"]), seed=int(z["seed"]), build_seconds=float(z["build_seconds"]))


def _merge(keys: np.ndarray, counts: np.ndarray, new_ids: np.ndarray):
    """Sorted unique keys with summed counts of (keys, counts) and new ids (one each)."""
    u, c = np.unique(new_ids, return_counts=True)
    allk, allc = reduce_by_key(np.concatenate([keys, u]), [(np.concatenate([counts, c]).astype(np.int64), np.add)])
    return allk, allc
