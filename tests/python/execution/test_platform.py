"""The platform's stand beside the table (execution/platform): the moves keep the table's edge
where the torso needs it and bring the object back in front of the right arm, turned; from a
stand where none of a lying bottle's grasps is reachable, choose_stand finds one where some
are and selection then finds them; select_at_stand moves only where the robot's own stand has
no grasp that passes the physics check, to the first stand that has one."""

import math

import numpy as np
import pytest

pytest.importorskip("pinocchio")

import matgrasp
from matgrasp.execution.placement import by_resting_pose, dropped_placements, plan_for_placement
from matgrasp.execution.platform import choose_stand, passes, select_at_stand, stand_change
from matgrasp.resources import bundled_objects
from matgrasp.robot import load_robot, standard_scene
from matgrasp.robot.scene import HIP
from matgrasp.robot.selection import select_grasps


def _edge_distance(scene):
    # the hip axis to the table's near edge line, along the table's own normal
    T = scene.table_pose
    normal = T[:3, 1]
    return float(normal[:2] @ (T[:2, 3] - HIP[:2])) - scene.table_size[1] / 2


@pytest.mark.parametrize("turn_deg", [-60, -30, 15, 45])
def test_a_stand_keeps_the_edge_distance_and_turns_the_object(turn_deg):
    scene = standard_scene()
    turn = math.radians(turn_deg)
    spot = np.array([0.27, 0.66])
    W = stand_change(turn, spot, target_x=0.25)
    moved = scene.moved(W)
    # a rigid turn about the vertical: the table turns by the same angle, its near edge stays
    # as far from the hip axis (0.272 m: the torso's corners sweep 0.233 m)
    assert np.allclose(W[:3, :3] @ W[:3, :3].T, np.eye(3)) and math.isclose(W[2, 3], 0.0)
    assert math.isclose(moved.table_yaw, turn)
    assert math.isclose(_edge_distance(moved), _edge_distance(scene), abs_tol=1e-12)
    assert math.isclose(_edge_distance(scene), 0.272, abs_tol=1e-9)
    # the object lands 0.25 m to the robot's right, turned with the table
    at = W @ np.r_[spot, 0.95, 1.0]
    assert math.isclose(at[0], 0.25, abs_tol=1e-12) and math.isclose(at[2], 0.95)
    assert np.allclose(moved.table_pose[:3, :3], W[:3, :3] @ scene.table_pose[:3, :3])


def test_moved_scene_refuses_a_tilt():
    W = np.eye(4)
    W[:3, :3] = [[1, 0, 0], [0, 0, -1], [0, 1, 0]]
    with pytest.raises(ValueError, match="turn about the vertical"):
        standard_scene().moved(W)


def test_turned_platform_reaches_a_lying_bottle_the_fixed_one_cannot():
    mesh = matgrasp.load_mesh(bundled_objects()["bottle"])
    placement = list(by_resting_pose(dropped_placements(mesh, 1, seed=0)))[0][0]
    gs = plan_for_placement(mesh, placement, seed=0, max_seeds=8)
    robot, scene = load_robot(), standard_scene()
    pose = placement.object_pose(scene.object_xy, math.pi, scene.table_top_height)
    before = select_grasps(gs, pose, robot, scene=scene, object_mesh=mesh)
    assert len(before) == 0 and gs.force_closure.sum() >= 5     # lying, turned away: out of reach
    stand = choose_stand(gs, pose, robot, scene, object_mesh=mesh, checked=10)
    assert stand.turn != 0 and stand.reachable[0.0] == 0
    assert stand.reachable[round(math.degrees(stand.turn), 3)] == max(stand.reachable.values()) > 0
    # the execution's reachability map spares the IK of grasps it never reached, and counts the same
    from matgrasp.robot.execution_map import execution_map
    mapped = choose_stand(gs, pose, robot, scene, object_mesh=mesh, checked=10, reachability=execution_map(robot))
    assert mapped.reachable == stand.reachable and mapped.turn == stand.turn
    after = select_grasps(gs, stand.world_change @ pose, robot, scene=scene.moved(stand.world_change),
                          object_mesh=mesh)
    assert len(after) > 0


def test_the_platform_stays_where_enough_grasps_are_reachable():
    # the same bottle turned the other way: 5 of its 9 force-closure grasps reachable where the
    # robot stands, so no other stand is tried
    mesh = matgrasp.load_mesh(bundled_objects()["bottle"])
    placement = list(by_resting_pose(dropped_placements(mesh, 1, seed=0)))[0][0]
    gs = plan_for_placement(mesh, placement, seed=0, max_seeds=8)
    robot, scene = load_robot(), standard_scene()
    pose = placement.object_pose(scene.object_xy, 1.5 * math.pi, scene.table_top_height)
    stand = choose_stand(gs, pose, robot, scene, object_mesh=mesh, checked=10, enough=3)
    assert stand.turn == 0 and list(stand.reachable) == [0.0] and stand.reachable[0.0] >= 3
    assert np.array_equal(stand.world_change, np.eye(4))


@pytest.fixture(scope="module")
def lying_bottle():
    mesh = matgrasp.load_mesh(bundled_objects()["bottle"])
    placement = list(by_resting_pose(dropped_placements(mesh, 1, seed=0)))[0][0]
    gs = plan_for_placement(mesh, placement, seed=0, max_seeds=8)
    return mesh, placement, gs, load_robot(), standard_scene()


def _selecting(gs, robot, mesh, scores):
    """A select(scene, pose) for select_at_stand: select_grasps' grasps there, with a physics
    check's verdict on the first grasp made up per stand (``scores``: table yaw in degrees ->
    score of 5, the head sees it); records the stands asked."""
    asked = []

    def select(scene, pose):
        yaw = round(math.degrees(scene.table_yaw), 3)
        asked.append(yaw)
        selection = select_grasps(gs, pose, robot, scene=scene, object_mesh=mesh, max_selected=3)
        n = len(selection)
        selection.info = dict(selection.info, physics_check={
            "scores": [scores.get(yaw, 0.0)] + [None] * (n - 1), "preferred": [True] * n, "of": 5})
        return selection
    return select, asked


def test_select_at_stand_stays_and_counts_nothing_where_the_first_grasp_passes(lying_bottle):
    mesh, placement, gs, robot, scene = lying_bottle
    pose = placement.object_pose(scene.object_xy, 1.5 * math.pi, scene.table_top_height)
    select, asked = _selecting(gs, robot, mesh, {0.0: 5.0})
    chosen = select_at_stand(gs, pose, robot, scene, select, object_mesh=mesh)
    assert asked == [0.0] and chosen.turn == 0.0 and chosen.reachable == {}
    assert passes(chosen.selection) and chosen.tried == {0.0: (3, 5.0)}


def test_select_at_stand_moves_where_nothing_is_reachable_to_the_first_stand_that_passes(lying_bottle):
    mesh, placement, gs, robot, scene = lying_bottle
    pose = placement.object_pose(scene.object_xy, math.pi, scene.table_top_height)
    select, asked = _selecting(gs, robot, mesh, {})      # no stand's grasp passes: the best is taken
    chosen = select_at_stand(gs, pose, robot, scene, select, object_mesh=mesh, stands=2)
    # where it stood nothing was reachable; it selected at the two stands reaching the most
    counted = {a: n for a, n in chosen.reachable.items() if a != 0.0 and n > 0}
    most = sorted(counted, key=lambda a: -counted[a])[:2]
    assert chosen.tried[0.0] == (0, None) and asked == [0.0] + most
    # none passed: the first of the best (a grasp, seen, score 0): the first stand tried
    assert chosen.turn == pytest.approx(math.radians(most[0])) and len(chosen.selection) > 0
    assert np.allclose(chosen.world_change, stand_change(chosen.turn, pose[:2, 3], scene.object_xy[0]))
    # now the second of them passes: taken, and no third asked
    select, asked = _selecting(gs, robot, mesh, {most[1]: 5.0})
    chosen = select_at_stand(gs, pose, robot, scene, select, object_mesh=mesh, stands=3)
    assert asked == [0.0] + most and chosen.turn == pytest.approx(math.radians(most[1])) and passes(chosen.selection)


def test_a_stand_that_only_ties_does_not_move_the_robot(lying_bottle):
    mesh, placement, gs, robot, scene = lying_bottle
    pose = placement.object_pose(scene.object_xy, 1.5 * math.pi, scene.table_top_height)
    select, asked = _selecting(gs, robot, mesh, {0.0: 2.0, -15.0: 2.0, 15.0: 2.0, -30.0: 2.0, 30.0: 2.0})
    chosen = select_at_stand(gs, pose, robot, scene, select, object_mesh=mesh)
    assert len(asked) >= 2 and chosen.turn == 0.0 and chosen.tried[0.0] == (3, 2.0)


def test_no_stand_puts_the_object_where_the_resting_hand_is():
    # the paper's upright bottle: slid to the -30 deg stand it comes 67 mm nearer the robot,
    # into the hanging hand's ring and little fingers (7-15 mm deep in MuJoCo), and the
    # simulator threw it off the table; that stand must reach nothing, a stand clear of it keeps its grasps
    from matgrasp.execution.placement import placement_for
    from matgrasp.execution.platform import rest_touches_object
    from matgrasp.robot.model import ARM_CHAIN
    mesh = matgrasp.load_mesh(bundled_objects()["bottle"])
    placement = placement_for(mesh, "bottle")
    gs = plan_for_placement(mesh, placement, seed=0, max_seeds=8)
    robot, scene = load_robot(), standard_scene()
    pose = placement.object_pose(scene.object_xy, 0.0, scene.table_top_height)
    kc = robot.chain(ARM_CHAIN)
    rest = np.zeros(kc.num_dofs)
    touching = {}
    for deg in (0, -30, 15):
        W = stand_change(math.radians(deg), pose[:2, 3], scene.object_xy[0]) if deg else np.eye(4)
        moved = scene.moved(W)
        checker = moved.collision_checker(kc, object_mesh=mesh, object_pose=W @ pose)
        touching[deg] = rest_touches_object(kc, checker, mesh, W @ pose, rest)
    assert touching == {0: False, -30: True, 15: False}
    stand = choose_stand(gs, pose, robot, scene, object_mesh=mesh, checked=10, enough=11,
                         turns=[0.0, math.radians(-30), math.radians(15)])
    # (IK reached one of the 10 best there before)
    assert stand.reachable[-30.0] == 0 and stand.reachable[15.0] > 0 and stand.turn == pytest.approx(math.radians(15))
