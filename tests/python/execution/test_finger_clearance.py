"""The fingers may come closer to the table than the palm (plan_for_placement's
finger_clearance and palm_clearance): on the bundled moon lying flat (2.3 cm, a rounded rim)
fingertips kept 1 cm above the table pinch it above its widest line and it slides out
downward; kept 5 mm above, the planned grasps hold in physics."""

import numpy as np
import pytest

import matgrasp
from matgrasp.execution.floating import floating_selection
from matgrasp.execution.physics_check import PhysicsCheck, rank_by_physics
from matgrasp.execution.placement import (FINGER_TABLE_CLEARANCE, TABLE_CLEARANCE, Placement,
                                          plan_for_placement)
from matgrasp.planning.resting import resting_poses
from matgrasp.resources import bundled_objects
from matgrasp.robot.scene import standard_scene


@pytest.fixture(scope="module")
def moon_flat():
    mesh = matgrasp.load_mesh(bundled_objects()["moon"])
    pose = resting_poses(mesh)[0]
    assert abs(pose.normal[2]) > 0.99     # on one of its flat faces
    return mesh, Placement(pose, dropped=True, note="flat")


def test_palm_and_fingers_keep_their_own_clearance_from_the_table(moon_flat):
    mesh, pl = moon_flat
    gs = plan_for_placement(mesh, pl, robustness=False)
    p = gs.info["parameters"]
    # the support is the table raised by the fingers' clearance; the palm's adds the rest
    assert p["support"][3] == pytest.approx(pl.pose.offset + FINGER_TABLE_CLEARANCE)
    assert p["palm_clearance"] == pytest.approx(TABLE_CLEARANCE - FINGER_TABLE_CLEARANCE)
    # enough force-closure grasps in the first pass: no leaning or every-seed fallback ran
    # (measured 167 of 2,100; with the fingers also at 1 cm, 0 without the fallbacks)
    assert p["top_down_tilt"] == 0 and p["max_seeds"] == 256
    assert gs.force_closure.sum() >= 100
    with pytest.raises(ValueError, match="finger_clearance"):
        plan_for_placement(mesh, pl, clearance=0.004)
    with pytest.raises(ValueError, match="finger_clearance"):
        plan_for_placement(mesh, pl, finger_clearance=-0.001)


def test_the_moon_lying_flat_is_held_by_its_planned_grasps(moon_flat):
    # The floating hand on the simulated table, the physics check's five trials per grasp
    # (planned pose, four shifted by 4 mm and tilted 0.05 rad; 0.5 kg hung on the moon,
    # friction 0.5; a trial scores the share of 0.5 kg it held): of the first 10 grasps in
    # selection order, measured 7 held in all five and the others scored 4.3-4.9 of 5 (with
    # the fingers kept 1 cm above the table: the best of 60 scored 3.1).
    mesh, pl = moon_flat
    gs = plan_for_placement(mesh, pl)
    scene = standard_scene()
    rest = pl.object_pose([0.0, 0.75], 0.3, scene.table_top_height)
    selection = floating_selection(gs, rest, scene.table_top_height)
    ranked = rank_by_physics(selection, mesh, rest, scene, PhysicsCheck(max_checked=10, enough=10),
                             dof_names=list(gs.dof_names))
    scores = [s for s in ranked.info["physics_check"]["scores"] if s is not None]
    assert len(scores) == 10
    assert sum(s >= 5 - 1e-9 for s in scores) >= 5 and min(scores) >= 4, scores
