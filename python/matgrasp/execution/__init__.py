"""matgrasp.execution: executing a planned grasp against any ArmarDriver (paper, Sec. II-E):
the arm's self-calibration on the wrist marker, pre-grasp, visual servoing, approach,
force-limited closing, lift, hold.

It uses only the driver protocol (matgrasp.robot.driver), the robot model and grasp selection
(matgrasp.robot); a simulator's ground truth never enters it.
"""

from matgrasp.execution.records import STAGES, AttemptRecord
from matgrasp.execution.sequence import CHAIN, ExecutionOptions, execute_grasp
from matgrasp.execution.servo import ServoResult, servo_to
from matgrasp.execution.marker import MarkerThresholds, find_marker, locate_marker
from matgrasp.execution.calibration import ArmCalibration, CalibratedDriver, calibrate_arm, estimate_joint_offsets

__all__ = ["STAGES", "AttemptRecord", "CHAIN", "ExecutionOptions", "execute_grasp", "ServoResult", "servo_to",
           "MarkerThresholds", "find_marker", "locate_marker", "ArmCalibration", "CalibratedDriver", "calibrate_arm",
           "estimate_joint_offsets"]
