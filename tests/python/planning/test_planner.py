"""The end-to-end planner and the command line, on the project's own objects."""

import json
import subprocess
import sys

import numpy as np
import pytest

import matgrasp
from matgrasp.planning.graspset import GraspSet
from matgrasp.planning.planner import plan_grasps
from matgrasp.resources import bundled_objects


@pytest.fixture(scope="module")
def bottle_plan():
    return plan_grasps(bundled_objects()["bottle"], samples=8000, max_seeds=16)


def test_bottle_plan_has_force_closure_grasps_that_hold_the_bottle(bottle_plan):
    gs = bottle_plan
    assert len(gs) > 0 and len(gs) <= 16 * 8
    # 69 of the 94 candidates of 16 seeds (73 %) are force closure when measured: 60 % fails if
    # a sixth of them is lost
    assert gs.force_closure.sum() >= 0.6 * len(gs)
    best = gs.best(1)[0]
    p, n = gs.contacts(best)
    assert len(p) >= 3 and gs.epsilon[best] > 0
    # Contacts lie on the bottle's surface, normals point inward (toward its axis, z).
    mesh = matgrasp.load_mesh(bundled_objects()["bottle"])
    d, _, _ = matgrasp.closest_points(mesh, p)
    assert d.max() < 1e-6
    radial = p[:, :2] / np.linalg.norm(p[:, :2], axis=1)[:, None]
    side = np.linalg.norm(p[:, :2], axis=1) > 0.02  # contacts on the body, not the base
    assert np.all(np.einsum("ij,ij->i", n[side, :2], radial[side]) < 0)
    # Statuses name why the others failed; force closure <=> epsilon > 0.
    assert set(gs.status) <= {"force_closure", "not_force_closure", "no_contact", "collision_after_retract"}
    assert np.array_equal(gs.force_closure, gs.epsilon > 0)
    assert np.array_equal(gs.force_closure, gs.status == "force_closure")


def test_plan_info_counts_and_times_each_quantity_once(bottle_plan):
    # One key per quantity: "tried" is the candidates tested (one row each), "candidates_all"
    # what the symmetry gave before thinning to 16 seeds; the stage times add up to the total.
    c, s = bottle_plan.info["counts"], bottle_plan.info["seconds"]
    assert set(c) == {"spheres", "candidates_all", "tried", "force_closure", "axis_candidates", "rim_candidates",
                      "point_candidates"}
    assert c["point_candidates"] == 0  # the bottle has no ball-like part
    assert c["tried"] == len(bottle_plan) == c["axis_candidates"] + c["rim_candidates"] < c["candidates_all"]
    assert c["force_closure"] == int(bottle_plan.force_closure.sum())
    assert set(s) == {"medial_axis", "candidates", "trials", "total"}
    assert 0 < s["medial_axis"] + s["candidates"] + s["trials"] <= s["total"]


def test_poses_are_rigid_and_match_the_candidates(bottle_plan):
    gs = bottle_plan
    R = gs.poses[:, :3, :3]
    np.testing.assert_allclose(R @ R.transpose(0, 2, 1), np.broadcast_to(np.eye(3), R.shape), atol=1e-9)
    np.testing.assert_allclose(np.linalg.det(R), 1, atol=1e-9)
    np.testing.assert_allclose(gs.poses[:, 3], np.broadcast_to([0, 0, 0, 1], (len(gs), 4)))
    # The hand's +y follows the candidate orientation (made perpendicular to the approach).
    o = gs.orientations - np.einsum("ij,ij->i", gs.orientations, gs.approaches)[:, None] * gs.approaches
    o /= np.linalg.norm(o, axis=1)[:, None]
    assert np.all(np.einsum("ij,ij->i", R[:, :, 1], o) > 1 - 1e-9)


def test_plan_is_reproducible_and_thread_independent():
    a = plan_grasps(bundled_objects()["box"], samples=6000, max_seeds=8, threads=1)
    b = plan_grasps(bundled_objects()["box"], samples=6000, max_seeds=8, threads=2)
    for k in ("poses", "joint_values", "epsilon", "contact_points"):
        assert np.array_equal(getattr(a, k), getattr(b, k)), k


@pytest.mark.parametrize("suffix", [".json", ".npz"])
def test_saved_plan_loads_back_equal(bottle_plan, tmp_path, suffix):
    back = GraspSet.load(bottle_plan.save(tmp_path / ("bottle" + suffix)))
    assert np.array_equal(back.poses, bottle_plan.poses)
    assert np.array_equal(back.epsilon, bottle_plan.epsilon)
    assert back.info == json.loads(json.dumps(bottle_plan.info))


def cli(*args):
    return subprocess.run([sys.executable, "-m", "matgrasp.cli", *args], capture_output=True, text=True)


def test_cli_plan_saves_a_grasp_set(tmp_path):
    out = tmp_path / "box.json"
    r = cli("plan", str(bundled_objects()["box"]), "--samples", "5000", "--max-seeds", "6", "-o", str(out), "--quiet")
    assert r.returncode == 0, r.stderr
    assert "closure" in r.stdout and out.exists()
    assert len(GraspSet.load(out)) > 0


def test_cli_errors_are_one_line_with_exit_codes(tmp_path):
    r = cli("info", str(tmp_path / "missing.obj"))
    assert r.returncode == 3
    assert r.stderr.count("\n") == 1 and "does not exist" in r.stderr and "Traceback" not in r.stderr
    assert cli().returncode == 2
    assert cli("plan").returncode == 2  # argparse: missing mesh
    r = cli("info", str(bundled_objects()["mug"]))
    assert r.returncode == 0 and "closed / manifold / oriented / outward  True / True / True / True" in r.stdout


def test_cli_show_writes_figures(tmp_path, bottle_plan):
    saved = bottle_plan.save(tmp_path / "bottle.json")
    r = cli("show", str(bundled_objects()["bottle"]), "--grasps", saved, "--samples", "5000",
            "--output", str(tmp_path))
    assert r.returncode == 0, r.stderr
    for name in ("bottle_grasps.png", "bottle_medial_axis.png", "bottle_candidates.png"):
        assert (tmp_path / name).stat().st_size > 10_000
