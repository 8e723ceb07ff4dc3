"""The reachability map that grasp selection filters with before IK in execution: a folded map
(``FoldedReachabilityMap``) of the arm, built once per robot model and cached on disk.

Why these settings. They were measured against selection's own IK on the table poses execution
asks about: every force-closure grasp of the eight bundled objects lying as they fall, at two
yaws (7,408 poses, 1,824 of them IK-solvable). See benchmarks/README_robot.md, "Reachability
as grasp selection's first filter".

- 40 M joint samples at 50 mm x 0.2 rad, each pose looked up with the cells around its point
  (``is_reachable(..., neighbours=True)``). It lost none of the 1,824 IK-solvable poses and
  rejected 56 % of all poses: 74 % of the unreachable ones, whose failing IK (every restart
  run out) is most of selection's time.
- Without the neighbours, or with fewer samples or coarser cells, it either lost reachable
  grasps or rejected less. With 10 M samples at 0.4 rad, each pose's own cell only, it missed
  15 % of the reachable poses and changed the grasps chosen on 8 of 16 tables.
- Building it takes about 105 s of one core. The file (5 MB) is cached, keyed by the robot's URDF,
  chain, frame and settings, so a changed robot gets a new map.
"""

from __future__ import annotations

import hashlib
import sys
import threading
from pathlib import Path
from typing import Callable, Dict, Optional, Tuple

from matgrasp.resources import user_cache_dir
from matgrasp.robot.model import ARM_CHAIN
from matgrasp.robot.reachability_folded import FORMAT, FoldedReachabilityMap

#: joint samples and (position m, orientation rad) resolution of the execution map (measured, above)
EXECUTION_MAP_SAMPLES = 40_000_000
EXECUTION_MAP_RESOLUTION = (0.05, 0.2)

#: measured: 40 M samples in 105 s of one core (FK in numpy, binning, merges)
BUILD_SECONDS_PER_SAMPLE = 2.7e-6

_loaded: Dict[tuple, FoldedReachabilityMap] = {}
_lock = threading.Lock()


def execution_map_path(robot, chain: str = ARM_CHAIN, frame: str = "gcp", joint_samples: int = EXECUTION_MAP_SAMPLES,
                       resolution: Tuple[float, float] = EXECUTION_MAP_RESOLUTION, seed: int = 0) -> Path:
    """Where the map of ``robot`` (a RobotModel) with these settings is cached: the file name
    carries a hash of the URDF's content and the settings."""
    key = hashlib.sha256(Path(robot.urdf_path).read_bytes())
    key.update(repr((FORMAT, chain, frame, int(joint_samples), tuple(float(r) for r in resolution), int(seed))).encode())
    return user_cache_dir("reachability") / f"{robot.name}-{chain}-{key.hexdigest()[:16]}.npz"


def execution_map(robot, chain: str = ARM_CHAIN, frame: str = "gcp", joint_samples: int = EXECUTION_MAP_SAMPLES,
                  resolution: Tuple[float, float] = EXECUTION_MAP_RESOLUTION, seed: int = 0,
                  say: Optional[Callable[[str], None]] = None) -> FoldedReachabilityMap:
    """The folded map of ``robot``'s ``chain``: loaded from the cache, else built (one line
    through ``say``, default stderr, naming the time and the file) and cached atomically. A cached
    file that does not load (truncated, another format) is built again. Kept in memory per
    process after the first call."""
    urdf = Path(robot.urdf_path)
    stat = urdf.stat()
    # in memory by file and settings, so a repeated call neither reads nor hashes the URDF
    memo = (str(urdf.resolve()), stat.st_mtime_ns, stat.st_size, chain, frame, int(joint_samples),
            tuple(float(r) for r in resolution), int(seed))
    with _lock:
        if memo in _loaded:
            return _loaded[memo]
        path = execution_map_path(robot, chain, frame, joint_samples, resolution, seed)
        m = None
        if path.is_file():
            try:
                m = FoldedReachabilityMap.load(path)
            except (OSError, ValueError, KeyError, EOFError):
                m = None                                  # unreadable: build it again
        if m is None:
            (say or _stderr)(f"matgrasp: building the reachability map of {robot.name}'s {chain} for grasp "
                             f"selection ({joint_samples / 1e6:g} M joint samples; once, about "
                             f"{max(1, round(joint_samples * BUILD_SECONDS_PER_SAMPLE))} s; cached in {path})")
            m = FoldedReachabilityMap.build(robot, chain=chain, frame=frame, joint_samples=joint_samples,
                                            resolution=resolution, seed=seed)
            path.parent.mkdir(parents=True, exist_ok=True)
            m.save(path)
        _loaded[memo] = m
        return m


def _stderr(line: str) -> None:
    print(line, file=sys.stderr, flush=True)


__all__ = ["EXECUTION_MAP_SAMPLES", "EXECUTION_MAP_RESOLUTION", "execution_map", "execution_map_path"]
