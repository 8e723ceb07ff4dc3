"""The line each attempt prints says what was measured and nothing that was not: an attempt
that stopped before the lift has no rise, slip or shake to print (it used to print "rise nan
m slip nan mm shake None ... servo: marker not seen")."""

import numpy as np

from matgrasp.execution.records import AttemptRecord
from matgrasp.execution.trials import Trial, trial_line


def test_an_attempt_stopped_at_the_calibration_prints_no_measurements():
    rec = AttemptRecord()
    rec.grasp, rec.stage = 3, "calibrate"
    line = trial_line(Trial(0, "servo_error", np.eye(4), rec, False, "all_paths_collide"))
    assert "FAIL (all_paths_collide) grasp 3 stage calibrate never lifted" in line
    assert "nan" not in line and "None" not in line and "marker" not in line and "shake" not in line


def test_a_lifted_attempt_prints_rise_slip_shake_and_the_servo():
    rec = AttemptRecord()
    rec.grasp, rec.stage, rec.servo_errors = 7, "done", [0.009, 0.001]
    t = Trial(1, "servo_error", np.eye(4), rec, True, "held", rise=0.099, slip=0.0004, contacts=("index", "thumb"),
              shake_held=True, hand_error=0.02, calibrated_hand_error=0.005, grasp_error=0.0016,
              grasp_rotation_error=np.radians(2.0))
    line = trial_line(t)
    assert "success (held) grasp 7 stage done rise 0.099 m slip 0.4 mm contacts index,thumb shake held" in line
    assert "calibration error 20.0 mm (5.0 mm calibrated), hand off the grasp 1.6 mm 2.0 deg servo 9.0->1.0 mm" in line
    assert "nan" not in line


def test_a_servoed_attempt_whose_marker_was_never_seen_says_so():
    rec = AttemptRecord()
    rec.grasp, rec.stage = 2, "close"
    line = trial_line(Trial(2, "servo_error", np.eye(4), rec, False, "not_lifted"))
    assert "servo: marker not seen" in line and "never lifted" in line


def test_no_grasp_on_the_perceived_pose_says_the_stands_were_chosen_on_the_first_look():
    # With perception the platform's stand is chosen on a first look and selection runs on
    # the pose perceived again after the cameras' calibration: "64 selected" at a stand and
    # "no grasp selected" are then two different poses, and the line says so.
    rec = AttemptRecord()
    rec.stage = "select"
    t = Trial(0, "servo_error_perception", np.eye(4), rec, False, "no_grasp_selected", pose_error=0.0021,
              rotation_error=np.radians(1.5), stands={0.0: (64, 5.0), 15.0: (80, 5.0)})
    line = trial_line(t)
    assert "no grasp selected on the perceived pose, stands tried on the first look: +0 deg 64 selected" in line
    assert line.endswith("; perceived pose off by 2.1 mm, 1.5 deg"), line
    truth = trial_line(Trial(0, "servo_error", np.eye(4), rec, False, "no_grasp_selected"))
    assert truth.endswith("no grasp selected") and "perceived" not in truth
