"""Execution with another hand, floating (matgrasp.execution.floating, ``matgrasp execute
--hand``): the selection's geometry, one seeded attempt of the parallel jaw on the standing box
that lifts it, and the refusals of what only the arm has."""

import argparse
import json
import re

import numpy as np
import pytest

pytest.importorskip("mujoco", reason="the sim extra (mujoco) is not installed")
import matgrasp.sim  # noqa: E402,F401  the project's own module: imported plainly, never skipped

import matgrasp  # noqa: E402
from matgrasp.execution.command import add_execute_command, run_execute  # noqa: E402
from matgrasp.execution.floating import floating_selection, run_floating_trials  # noqa: E402
from matgrasp.execution.placement import placement_for, plan_for_placement  # noqa: E402
from matgrasp.resources import bundled_objects  # noqa: E402
from matgrasp.robot.scene import standard_scene  # noqa: E402


@pytest.fixture(scope="module")
def standing_box():
    mesh = matgrasp.load_mesh(bundled_objects()["box"])
    placement = placement_for(mesh, "box")
    gs = plan_for_placement(mesh, placement, hand="parallel_jaw", seed=0, top=100, patch_grid=3)
    return mesh, placement, gs


def test_selection_backs_off_along_the_approach_above_the_table(standing_box):
    mesh, placement, gs = standing_box
    scene = standard_scene()
    T = placement.object_pose(scene.object_xy, 0.3, scene.table_top_height)
    sel = floating_selection(gs, T, scene.table_top_height, pregrasp_distance=0.1)
    assert len(sel) > 0 and np.all(np.asarray(gs.force_closure)[sel.index])
    approach = np.asarray(gs.approaches)[sel.index] @ T[:3, :3].T
    approach /= np.linalg.norm(approach, axis=1, keepdims=True)
    np.testing.assert_allclose(sel.poses, T @ np.asarray(gs.poses)[sel.index], atol=1e-12)
    # the pre-grasp is the grasp 10 cm back along the approach, the hand turned alike
    np.testing.assert_allclose(sel.poses[:, :3, 3] - sel.pregrasp_poses[:, :3, 3], 0.1 * approach, atol=1e-12)
    np.testing.assert_allclose(sel.pregrasp_poses[:, :3, :3], sel.poses[:, :3, :3], atol=1e-12)
    assert np.all(sel.pregrasp_poses[:, 2, 3] > scene.table_top_height)
    # a table top raised above every pre-grasp leaves nothing, each force-closure grasp named why
    high = floating_selection(gs, T, table_top=10.0)
    assert len(high) == 0
    assert set(high.reasons[np.asarray(gs.force_closure)]) == {"pregrasp_below_table"}


def test_the_parallel_jaw_lifts_the_standing_box(standing_box):
    mesh, placement, gs = standing_box
    got = run_floating_trials(mesh, gs, "parallel_jaw", placement, trials=1, seed=0, name="box")
    (a,) = got
    assert a.success and a.reason == "lifted" and a.grasp in set(np.flatnonzero(gs.force_closure))
    assert 0.08 <= a.rise <= 0.105                    # lifted the 10 cm with the hand (soft contacts)
    assert a.physics_score == "5.00/5"                # it held in every trial of the check


def parser():
    p = argparse.ArgumentParser(prog="matgrasp")
    add_execute_command(p.add_subparsers(dest="command"))
    return p


def test_execute_with_another_hand_runs_floating(tmp_path):
    lines = []
    args = parser().parse_args(["execute", "box", "--hand", "parallel_jaw", "--patch-grid", "3", "--trials", "1",
                                "--placement", "paper", "--top", "100", "--output", str(tmp_path)])
    assert run_execute(args, out=lines.append) == 0
    assert lines[-1] == "success 1/1 (hand parallel_jaw, floating)", lines
    assert re.search(r"hand parallel_jaw floating$", lines[0]), lines[0]
    records = json.loads((tmp_path / "execution_box_parallel_jaw.json").read_text())
    assert len(records) == 1 and records[0]["success"] and records[0]["rise"] > 0.08
    assert not list(tmp_path.glob("*.part"))
    from PIL import Image
    with Image.open(tmp_path / "floating_box_0.png") as img:   # three 480 x 360 frames, halved, and a title line
        assert img.size == (3 * 240, 180 + 22)
        assert len(np.unique(np.asarray(img.convert("L")))) > 50   # a rendered scene, not a blank panel


@pytest.mark.parametrize("extra, message", [
    (["--perception"], "--perception: needs the arm-mounted armar3_right hand; a floating --hand has no robot"),
    (["--fixed-platform"], "--fixed-platform: needs the arm-mounted armar3_right hand"),
    (["--grasps", "box.grasps.json"], "--grasps: needs the arm-mounted armar3_right hand"),
    (["--condition", "open_loop"], "--condition open_loop: the conditions are the arm's; a floating --hand is exact"),
    (["--hand-config", "x.toml"], "--hand-config describes a URDF file: give --hand PATH.urdf, not 'parallel_jaw'"),
])
def test_what_only_the_arm_has_is_refused(extra, message):
    args = parser().parse_args(["execute", "box", "--hand", "parallel_jaw", *extra])
    with pytest.raises(ValueError) as e:
        run_execute(args, out=lambda s: None)
    assert str(e.value).startswith(message)


def test_patch_grid_is_refused_for_the_arms_hand():
    args = parser().parse_args(["execute", "box", "--patch-grid", "3"])
    with pytest.raises(ValueError, match="--patch-grid: the armar3_right hand's fingertips are round"):
        run_execute(args, out=lambda s: None)
