"""Execution with the object's pose from the head cameras (matgrasp.perception) instead of the
simulator's truth: the pose is estimated, grasps are selected and executed on that estimate,
and ground truth only judges the outcome."""

import numpy as np
import pytest

pytest.importorskip("mujoco")
pytest.importorskip("cv2")
pytest.importorskip("pinocchio")

import matgrasp  # noqa: E402
from matgrasp.resources import bundled_objects  # noqa: E402


@pytest.fixture(scope="module")
def database():
    from matgrasp.perception import ObjectDatabase
    meshes = {n: matgrasp.load_mesh(bundled_objects()[n]) for n in ("bottle", "box", "mug")}
    return ObjectDatabase.train(meshes)


def test_bottle_executed_on_its_perceived_pose(database):
    from matgrasp.execution.placement import placement_for
    from matgrasp.execution.trials import run_trials
    mesh = matgrasp.load_mesh(bundled_objects()["bottle"])
    # planned for the table it stands on, the whole hand kept 1 cm above it
    upright = placement_for(mesh, "bottle").pose
    # all of its 124 force-closure grasps: of its best 20 none is within the arm's reach at
    # these two placements (IK), and which of the next ones is depends on the perceived pose
    gs = matgrasp.plan_grasps(mesh, seed=0, support=(upright.normal, upright.offset + 0.01))
    trials = run_trials(mesh, gs, name="bottle", trials=2, seed=0, conditions=("servo_error_perception",),
                        database=database, shake=False)
    assert len(trials) == 2
    for t in trials:
        # The perception goals: median translation <= 3 mm, rotation <= 3 deg (symmetry-aware).
        assert t.pose_error < 0.003 and np.degrees(t.rotation_error) < 3.0, (t.pose_error, t.rotation_error)
        assert t.success == (t.reason == "held")
    # Both lift when measured (with the default errors: joint offsets, link origins, camera
    # mounting, image noise; perceived 2.9 and 0.9 mm off): the seeds fix the simulation, so
    # either failing is a change in perception, selection or execution.
    assert sum(t.success for t in trials) == 2


def test_perception_condition_needs_a_database_that_knows_the_object(database):
    from matgrasp.execution.trials import run_trials
    mesh = matgrasp.load_mesh(bundled_objects()["dog"])
    with pytest.raises(ValueError, match="needs a database"):
        run_trials(mesh, None, name="dog", trials=1, conditions=("servo_error_perception",), database=database)
    with pytest.raises(ValueError, match="needs a database"):
        run_trials(mesh, None, name="dog", trials=1, conditions=("servo_error_perception",))
