"""``matgrasp execute``: the parser cli.py wires in, and one seeded attempt on the
bundled bottle that ends with the ``success K/N`` line, writes its record and frames."""

import argparse
import json
import re

import pytest

pytest.importorskip("mujoco", reason="the sim extra (mujoco) is not installed")
import matgrasp.sim  # noqa: E402,F401  the project's own module: imported plainly, never skipped
pytest.importorskip("pinocchio")
pytest.importorskip("cv2")

import numpy as np  # noqa: E402

import matgrasp  # noqa: E402
from matgrasp.execution.command import add_execute_command, run_execute
from matgrasp.resources import bundled_objects  # noqa: E402


def parser():
    p = argparse.ArgumentParser(prog="matgrasp")
    add_execute_command(p.add_subparsers(dest="command"))
    return p


def test_parser_defaults_and_options():
    args = parser().parse_args(["execute", "mug.obj", "--trials", "3", "--seed", "7", "--output", "out"])
    assert args.func is run_execute
    assert (args.mesh, args.trials, args.seed, args.output, args.condition) == ("mug.obj", 3, 7, "out", "servo_error")
    with pytest.raises(SystemExit):
        parser().parse_args(["execute", "mug.obj", "--condition", "telepathy"])
    assert not args.no_physics_check and parser().parse_args(["execute", "mug.obj", "--no-physics-check"]).no_physics_check
    assert not args.fixed_platform and parser().parse_args(["execute", "mug.obj", "--fixed-platform"]).fixed_platform
    assert not args.no_reachability_map and parser().parse_args(["execute", "mug.obj", "--no-reachability-map"]).no_reachability_map


def test_one_attempt_on_the_bottle(tmp_path):
    lines = []
    args = parser().parse_args(["execute", "bottle", "--trials", "1", "--condition", "open_loop", "--top", "100",
                                "--placement", "paper", "--output", str(tmp_path)])
    assert run_execute(args, out=lines.append) == 0
    assert re.fullmatch(r"success 1/1", lines[-1]), lines
    assert lines[1].startswith("placement 0 open_loop: success (held)")
    assert re.search(r"physics check held [0-5]\.\d\d of 5(,|$)", lines[1]), lines[1]   # the executed grasp's score
    records = json.loads((tmp_path / "execution_bottle.json").read_text())
    assert len(records) == 1 and records[0]["success"] and records[0]["rise"] > 0.08
    assert records[0]["record"]["stage"] == "done"
    assert (tmp_path / "execution_bottle_open_loop.png").stat().st_size > 10_000
    from PIL import Image
    png = np.asarray(Image.open(tmp_path / "execution_bottle_open_loop.png").convert("L"))
    # three half-size 640 x 480 frames under a 22 px title band with the attempt written in it
    assert png.shape == (240 + 22, 3 * 320) and (png[:22] < 100).any() and (png[:22] == 255).mean() > 0.8


def test_bad_arguments_raise(tmp_path):
    with pytest.raises(ValueError, match="mesh"):
        run_execute(parser().parse_args(["execute", str(tmp_path / "missing.obj")]), out=lambda s: None)
    with pytest.raises(ValueError, match="trials"):
        run_execute(parser().parse_args(["execute", "bottle", "--trials", "0"]), out=lambda s: None)
    with pytest.raises(ValueError, match="top"):
        run_execute(parser().parse_args(["execute", "bottle", "--top", "0"]), out=lambda s: None)


def test_wrong_units_message_names_options_execute_has():
    # a metre file read as mm is refused; the options the message suggests are execute's own
    lines = []
    args = parser().parse_args(["execute", "bottle", "--units", "mm", "--trials", "1"])
    args.mesh = str(bundled_objects()["bottle"])
    with pytest.raises(matgrasp.MeshError, match="command line: --units, --target-size 0.15") as e:
        run_execute(args, out=lines.append)
    fixed = parser().parse_args(["execute", args.mesh, "--units", "mm", "--target-size", "0.2"])
    assert fixed.target_size == 0.2 and fixed.units == "mm"
    mesh = matgrasp.load_mesh(args.mesh, units="mm", target_size=0.2)
    assert np.ptp(np.asarray(mesh.vertices), axis=0).max() == pytest.approx(0.2, rel=1e-9)
    assert "0.0002" in str(e.value)


def test_dropped_objects_success_floor():
    # The bundled bottle, mug and box put down as they fall (seed 1: three placements each;
    # the bottle lying on its side every time), planned for each table, executed with the
    # default errors (joint offsets, link origins, camera mounting, image noise),
    # self-calibration and servoing. Measured at 7 of 9 (bottle 1: one grasp lifts 7.8 cm of
    # the 8 needed, one placement has no reachable grasp; mug 3; box 3). Before the trial
    # modelled the table a lying bottle got no force-closure grasp, and before grasps approached
    # with their fingers curled off the table the bundled objects as they fell lifted 6 of 24:
    # a floor of 5 of 9 fails if either comes back, and leaves room for an attempt or two that
    # sit on a threshold (the bottle's 7.8 cm).
    lifted = total = 0
    for name in ("bottle", "mug", "box"):
        lines = []
        args = parser().parse_args(["execute", name, "--trials", "3", "--seed", "1"])
        assert args.placement == "dropped"
        assert run_execute(args, out=lines.append) == 0
        assert all("dropped: resting pose" in line for line in lines if line.startswith(f"{name}: placed")), lines
        ok, n = map(int, re.fullmatch(r"success (\d+)/(\d+)", lines[-1]).groups())
        lifted, total = lifted + ok, total + n
    assert total == 9 and lifted >= 5, (lifted, total)


#: three scans of the test split of benchmarks/unseen_objects.py (the even-numbered shared meshes),
#: never tuned on: (file, largest extent in m, or None for a YCB scan in metres at its true size)
HELD_OUT = (("koala_low_resolution.obj", 0.12), ("star.off", 0.12), ("power_drill.obj", None))


def test_held_out_scans_success_floor(shared_meshes):
    # Put down as they fall, two placements each (seed 11), the default errors, self-calibration
    # and servoing, through the command a user runs. Measured at 6 of 6 (commit d99cef3: each
    # grasp held 5 of 5 in the physics check; the star's second placement after the platform
    # turned the table -30 deg), as the benchmark's four test draws lift 95 % with the true
    # pose. A floor of 4 of 6 fails if the held-out rate falls to about half, and leaves room
    # for one attempt on a threshold.
    by_name = {p.name: p for p in shared_meshes}
    lifted = total = 0
    for name, size in HELD_OUT:
        lines = []
        argv = ["execute", str(by_name[name]), "--trials", "2", "--seed", "11"]
        args = parser().parse_args(argv + (["--target-size", str(size)] if size else []))
        assert run_execute(args, out=lines.append) == 0
        ok, n = map(int, re.fullmatch(r"success (\d+)/(\d+)", lines[-1]).groups())
        lifted, total = lifted + ok, total + n
    assert total == 6 and lifted >= 4, (lifted, total)


def test_saved_grasp_set_is_executed_on_its_own_table_and_checked(tmp_path):
    from matgrasp.execution.placement import placement_for, plan_for_placement
    mesh = matgrasp.load_mesh(bundled_objects()["bottle"])
    gs = plan_for_placement(mesh, placement_for(mesh, "bottle"), top=100)
    gs.save(tmp_path / "bottle.json")
    lines = []
    args = parser().parse_args(["execute", "bottle", "--trials", "1", "--condition", "open_loop",
                                "--grasps", str(tmp_path / "bottle.json")])
    assert run_execute(args, out=lines.append) == 0
    assert lines[0].startswith("bottle: 100 saved grasps (100 force closure) for the table"), lines
    assert re.fullmatch(r"success 1/1", lines[-1]), lines
    # a set of another object, or one planned without a table, is refused before any motion
    with pytest.raises(ValueError, match="planned for another object"):
        run_execute(parser().parse_args(["execute", "mug", "--grasps", str(tmp_path / "bottle.json")]),
                    out=lambda s: None)
    matgrasp.plan_grasps(mesh, max_seeds=2, samples=2000).save(tmp_path / "no_table.json")
    with pytest.raises(ValueError, match="planned without a table"):
        run_execute(parser().parse_args(["execute", "bottle", "--grasps", str(tmp_path / "no_table.json")]),
                    out=lambda s: None)
