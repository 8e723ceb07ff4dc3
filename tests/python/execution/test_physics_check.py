"""The physics check before execution: the hand alone, on the table, approaches, closes and
lifts each selected grasp; a grasp that lifts the bottle goes before one that closes on thin
air, whatever order the selection had; bad input gets clear errors."""

import dataclasses

import numpy as np
import pytest

pytest.importorskip("mujoco", reason="the sim extra (mujoco) is not installed")
import matgrasp.sim  # noqa: E402,F401  the project's own module: imported plainly, never skipped
pytest.importorskip("pinocchio")

import matgrasp
from matgrasp.execution.physics_check import PhysicsCheck, rank_by_physics
from matgrasp.resources import bundled_objects
from matgrasp.robot import load_robot, select_grasps, standard_scene
from matgrasp.sim import FloatingHandRig, sim_object


@pytest.fixture(scope="module")
def bottle():
    mesh = matgrasp.load_mesh(bundled_objects()["bottle"])
    gs = matgrasp.plan_grasps(mesh, hand="armar3_right", seed=0)
    gs = gs.subset(gs.best(40))
    robot, scene = load_robot(), standard_scene()
    pose = scene.object_pose()      # standing upright on the table, as modelled
    selection = select_grasps(gs, pose, robot, scene=scene, object_mesh=mesh, max_selected=3)
    assert len(selection) == 3
    return mesh, gs, scene, pose, selection


def _moved_aside(selection, row, by):
    """The selection with grasp ``row``'s pre-grasp and grasp poses moved by ``by`` (m)."""
    poses, pre = selection.poses.copy(), selection.pregrasp_poses.copy()
    poses[row, :3, 3] += by
    pre[row, :3, 3] += by
    return dataclasses.replace(selection, poses=poses, pregrasp_poses=pre)


def test_a_grasp_at_thin_air_goes_after_grasps_that_lift(bottle):
    mesh, gs, scene, pose, selection = bottle
    # the first grasp 0.3 m beside the bottle: the hand closes on nothing
    bad = _moved_aside(selection, 0, [0.3, 0.0, 0.0])
    ranked = rank_by_physics(bad, mesh, pose, scene, PhysicsCheck(enough=3), dof_names=list(gs.dof_names))
    check = ranked.info["physics_check"]
    assert check["of"] == 5                              # the planned pose and four shifts
    assert list(ranked.index) == [selection.index[1], selection.index[2], selection.index[0]]
    assert check["scores"][-1] == 0 and check["reasons"][-1] == "no_contact"
    # both real grasps hold the check's 0.5 kg at mu 0.5 at every perturbation
    assert check["scores"][:2] == [5, 5] and check["reasons"][:2] == ["held", "held"]
    # every row moved with its grasp
    for k, g in enumerate(ranked.index):
        j = int(np.flatnonzero(bad.index == g)[0])
        np.testing.assert_array_equal(ranked.poses[k], bad.poses[j])
        np.testing.assert_array_equal(ranked.q[k], bad.q[j])
        np.testing.assert_array_equal(ranked.joint_values[k], bad.joint_values[j])


def test_grasps_past_enough_are_not_tried_and_keep_their_order(bottle):
    mesh, gs, scene, pose, selection = bottle
    ranked = rank_by_physics(selection, mesh, pose, scene, PhysicsCheck(enough=1), dof_names=list(gs.dof_names))
    check = ranked.info["physics_check"]
    assert list(ranked.index) == list(selection.index)
    assert check["scores"] == [5, None, None] and check["reasons"][1:] == ["not_tried", "not_tried"]


def test_a_seen_grasp_that_lifts_nothing_goes_after_unseen_ones_that_hold(bottle):
    mesh, gs, scene, pose, selection = bottle
    bad = _moved_aside(selection, 0, [0.3, 0.0, 0.0])
    seen = np.array([True, False, False])      # only the grasp at thin air is seen by the head
    ranked = rank_by_physics(bad, mesh, pose, scene, PhysicsCheck(enough=3), dof_names=list(gs.dof_names),
                             preferred=seen)
    check = ranked.info["physics_check"]
    assert list(ranked.index) == [selection.index[1], selection.index[2], selection.index[0]]
    assert check["scores"] == [5, 5, 0] and check["preferred"] == [False, False, True]


def test_a_cache_shared_by_stands_gives_the_same_ranking_without_simulating(bottle):
    mesh, gs, scene, pose, selection = bottle
    bad = _moved_aside(selection, 0, [0.3, 0.0, 0.0])
    cache = {}
    first = rank_by_physics(bad, mesh, pose, scene, PhysicsCheck(enough=3), dof_names=list(gs.dof_names), cache=cache)
    assert first.info["physics_check"]["simulated"] == 3 and len(cache) == 3
    # keyed by grasp and pre-grasp distance: all three 10 cm back
    assert sorted(k[0] for k in cache) == sorted(int(i) for i in bad.index) and {k[1] for k in cache} == {0.1}
    again = rank_by_physics(bad, mesh, pose, scene, PhysicsCheck(enough=3), dof_names=list(gs.dof_names), cache=cache)
    assert again.info["physics_check"]["simulated"] == 0
    assert list(again.index) == list(first.index)
    assert again.info["physics_check"]["scores"] == first.info["physics_check"]["scores"]
    assert again.info["physics_check"]["reasons"] == first.info["physics_check"]["reasons"]


def test_approach_trial_lifts_the_bottle_from_the_table(bottle):
    mesh, gs, scene, pose, selection = bottle
    rig = FloatingHandRig(sim_object(mesh, "bottle", density=200.0), table=scene.table)
    order = [list(gs.dof_names).index(d) for d in rig.dofs]
    r = rig.approach_trial(pose, selection.pregrasp_poses[0], selection.poses[0],
                           selection.approach_joint_values[0][order], selection.joint_values[0][order])
    assert r.held and r.reason == "held"
    assert 0.08 <= r.rise <= 0.105      # lifted 0.10 m with the hand (soft contacts sag < 5 mm)
    assert r.closing_shift < 0.01       # the approach and the closing moved it less than 1 cm
    # a weight hung on it: 0.3 kg more is held, 20 kg (200 N against 2 N m fingers) is not
    args = (pose, selection.pregrasp_poses[0], selection.poses[0], selection.approach_joint_values[0][order],
            selection.joint_values[0][order])
    assert rig.approach_trial(*args, load=0.3).held_load == pytest.approx(0.3)
    heavy = rig.approach_trial(*args, load=20.0)
    assert heavy.held and 0.0 <= heavy.held_load < 20.0


def test_bad_input_is_refused(bottle):
    mesh, gs, scene, pose, selection = bottle
    for kw, name in ((dict(mass=0.0), "mass"), (dict(friction=-1.0), "friction"),
                     (dict(position_error=float("nan")), "position_error")):
        with pytest.raises(ValueError, match=f"PhysicsCheck.{name}"):
            PhysicsCheck(**kw)
    with pytest.raises(ValueError, match="PhysicsCheck.lift_mass"):
        PhysicsCheck(lift_mass=0.6)
    with pytest.raises(ValueError, match="max_checked >= 1"):
        PhysicsCheck(max_checked=0)
    no_table = FloatingHandRig(sim_object(mesh, "bottle"))
    with pytest.raises(ValueError, match="has no table"):
        no_table.approach_trial(pose, pose, pose, np.zeros(len(no_table.dofs)), np.zeros(len(no_table.dofs)))
    rig = FloatingHandRig(sim_object(mesh, "bottle"), table=scene.table)
    with pytest.raises(ValueError, match="pregrasp_pose"):
        rig.approach_trial(pose, np.eye(3), pose, np.zeros(len(rig.dofs)), np.zeros(len(rig.dofs)))
    with pytest.raises(ValueError, match="joint_values"):
        rig.approach_trial(pose, pose, pose, np.zeros(len(rig.dofs)), np.zeros(2))
    with pytest.raises(ValueError, match="hand values for DoFs"):
        rank_by_physics(selection, mesh, pose, scene, dof_names=["a", "b"])


def test_marker_in_view_is_blocked_by_an_object_between_marker_and_camera(bottle):
    """The prediction the ranking uses: with the facing test off, the marker is seen unless an
    object lies on the line to a camera; a facing threshold above 1 (no cosine reaches it)
    hides it whatever the hand's orientation."""
    from shapes import box
    from matgrasp.execution.gaze import CAMERAS, gaze_angles, marker_in_view, _full_q
    mesh, gs, scene, pose, selection = bottle
    robot = load_robot()
    chain = robot.chain("torso_right_arm")
    q = selection.pregrasp_q[0]
    look = (selection.pregrasp_poses[0][:3, 3] + selection.poses[0][:3, 3]) / 2
    assert marker_in_view(robot, chain, q, look, scene.head_q, min_facing=-1.0)
    assert not marker_in_view(robot, chain, q, look, scene.head_q, min_facing=1.01)
    # a 6 cm cube halfway between the marker and the left camera
    positions = dict(zip(robot.chain("head").joint_names, scene.head_q))
    positions.update(zip(chain.joint_names, q))
    positions.update(gaze_angles(robot, positions, look))
    full = _full_q(robot, positions)
    middle = (robot.fk(full, "wrist_marker")[:3, 3] + robot.fk(full, CAMERAS[0])[:3, 3]) / 2
    cube = matgrasp.load_mesh(box(0.03, 0.03, 0.03))
    at = np.eye(4)
    at[:3, 3] = middle
    assert not marker_in_view(robot, chain, q, look, scene.head_q, cube, at, min_facing=-1.0)
    at[:3, 3] = middle + [0.0, 0.0, 0.5]      # the same cube half a metre above the line
    assert marker_in_view(robot, chain, q, look, scene.head_q, cube, at, min_facing=-1.0)


def test_the_check_stands_the_moon_on_its_base_plate():
    """The paper wired the moon upright onto cardboard: on the rig's table it stands with the
    placement's base plate and falls over without it (why rank_by_physics takes ``base``:
    without the plate every grasp of the upright moon scored 0)."""
    from matgrasp.execution.placement import placement_for
    mesh = matgrasp.load_mesh(bundled_objects()["moon"])
    placement = placement_for(mesh, "moon")
    assert placement.base > 0
    scene = standard_scene()
    pose = placement.object_pose(scene.object_xy, 0.0, scene.table_top_height)
    far = np.eye(4)
    far[:3, 3] = pose[:3, 3] + [0.0, 0.0, 0.5]          # the hand half a metre above: it touches nothing
    up = placement.pose.normal                          # the placement's up axis in the object frame
    tilts = {}
    for base in (placement.base_box(), None):
        rig = FloatingHandRig(sim_object(mesh, "moon", base=base), table=scene.table)
        r = rig.approach_trial(pose, far, far, np.zeros(len(rig.dofs)), np.zeros(len(rig.dofs)))
        assert r.reason == "no_contact"
        world_up = rig.object_pose()[:3, :3] @ np.asarray(up)
        tilts[base is None] = np.degrees(np.arccos(np.clip(world_up[2], -1, 1)))
    assert tilts[False] < 5.0 and tilts[True] > 30.0, tilts
