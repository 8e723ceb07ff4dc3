"""What one grasp attempt did: the chosen grasp, how far it got, why it stopped, errors, times."""

from __future__ import annotations

import dataclasses
from typing import Dict, List, Optional, Tuple

#: The stages of an attempt in order; ``AttemptRecord.stage`` is the last one reached.
STAGES = ("select", "calibrate", "pregrasp", "servo", "approach", "close", "lift", "hold", "done")


@dataclasses.dataclass
class AttemptRecord:
    """grasp: the GraspSet row executed (-1: none); tried: (row, why it was passed over) for
    grasps skipped before it; stage: last stage reached (STAGES); reason: "" when the sequence
    ran to the end, else why it stopped; servo_errors: the marker's distance (m) to where the
    grasp wants it, once per servo iteration (first = open-loop error); marker_seen: whether the
    servo saw the marker in both images; fingers_blocked: hand DoFs that stopped short of their
    target after closing (the driver's own sign of holding something); holding: the driver's
    judgement after the hold (at least two DoFs still blocked); calibration: the arm's
    self-calibration used (``ArmCalibration.as_dict()``; empty when none); sim_seconds /
    wall_seconds per stage and in total; arrival_error: the largest joint error (rad) left
    when the hand closes, at the approach's last waypoint (None: the approach was not reached)."""

    grasp: int = -1
    tried: List[Tuple[int, str]] = dataclasses.field(default_factory=list)
    stage: str = "select"
    reason: str = ""
    servo_errors: List[float] = dataclasses.field(default_factory=list)
    marker_seen: bool = False
    fingers_blocked: Tuple[str, ...] = ()
    holding: bool = False
    calibration: Dict[str, object] = dataclasses.field(default_factory=dict)
    arrival_error: Optional[float] = None
    sim_seconds: Dict[str, float] = dataclasses.field(default_factory=dict)
    wall_seconds: Dict[str, float] = dataclasses.field(default_factory=dict)

    @property
    def completed(self) -> bool:
        return self.stage == "done"

    @property
    def total_sim_seconds(self) -> float:
        return float(sum(self.sim_seconds.values()))

    @property
    def total_wall_seconds(self) -> float:
        return float(sum(self.wall_seconds.values()))

    def as_dict(self) -> dict:
        d = dataclasses.asdict(self)
        d["tried"] = [list(t) for t in self.tried]
        d["fingers_blocked"] = list(self.fingers_blocked)
        return d


__all__ = ["STAGES", "AttemptRecord"]
