"""Grasp exports (CSV, MoveIt YAML, GraspIt XML) read back with readers written here, the
`matgrasp export` command, and two CLI fixes of the same issue (plan -o into a missing folder,
--verbose after execute / batch)."""

import contextlib
import csv
import dataclasses
import json
import os
import re
import xml.etree.ElementTree as ET

import numpy as np
import pytest

import matgrasp
from matgrasp.cli import EXIT_BAD_INPUT, EXIT_OK, EXIT_USAGE, build_parser, main
from matgrasp.planning import export as E
from matgrasp.resources import bundled_objects


def axis_angle(axis, angle):
    a = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    K = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K


#: Rotations through every branch of the quaternion conversion (half turns included).
ROTATIONS = [np.eye(3), axis_angle([1, 0, 0], np.pi), axis_angle([0, 1, 0], np.pi), axis_angle([0, 0, 1], np.pi),
             axis_angle([1, 1, 0], np.pi), axis_angle([1, -2, 3], 3.0), axis_angle([0.3, 0.1, -1], 0.4),
             axis_angle([-1, 2, 0.5], 2.2)]


def make_set(hand_name="armar3_right", n=14, seed=0):
    """A GraspSet built by hand, as the planner makes them: poses of the hand base in the
    object frame (the rotations above, then random ones), the gcp's z axis as the approach,
    the hand's +y as the orientation, joint values inside the limits; force closure for some,
    with an epsilon tie and NaN volumes and robustness here and there."""
    hand = matgrasp.load_hand(hand_name)
    rng = np.random.default_rng(seed)
    gcp = hand.frame_pose("gcp")
    poses = np.tile(np.eye(4), (n, 1, 1))
    for g in range(n):
        if g < len(ROTATIONS):
            poses[g, :3, :3] = ROTATIONS[g]
        else:
            q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
            poses[g, :3, :3] = q * np.sign(np.linalg.det(q))
        poses[g, :3, 3] = rng.uniform(-0.12, 0.12, 3)
    approaches = poses[:, :3, :3] @ gcp[:3, 2]
    orientations = poses[:, :3, :3] @ np.array([0.0, 1.0, 0.0])
    targets = (poses @ gcp)[:, :3, 3] + 0.01 * approaches
    fc = np.arange(n) % 3 != 1
    eps = np.where(fc, rng.uniform(0.01, 0.2, n), 0.0)
    eps[3] = eps[0]  # a tie: the set's order decides
    counts = rng.integers(0, 4, n)
    c = int(counts.sum())
    gs = matgrasp.GraspSet(
        poses=poses, joint_values=rng.uniform(hand.lower_limits, hand.upper_limits, (n, hand.num_dofs)),
        epsilon=eps, volume=np.where(np.arange(n) % 4 == 0, np.nan, eps ** 2), force_closure=fc,
        status=np.where(fc, "force_closure", "not_force_closure"), candidate=np.arange(n),
        targets=targets, approaches=approaches, orientations=orientations,
        contact_offsets=np.concatenate([[0], np.cumsum(counts)]).astype(np.int64),
        contact_points=rng.normal(size=(c, 3)) * 0.03, contact_normals=rng.normal(size=(c, 3)),
        dof_names=list(hand.dof_names), robustness=np.where(fc, 0.5, np.nan),
        info={"object": {"source": "/somewhere/mug.obj", "mesh_hash": "0123456789abcdef", "extent": 0.12},
              "hand": {"name": hand.name, "source": hand.source}, "software": {"matgrasp": matgrasp.__version__},
              "parameters": {"support": None}})
    return gs._check()


@pytest.fixture(scope="module")
def planned(tmp_path_factory):
    """The hand-built set and the file it is saved in."""
    gs = make_set()
    path = tmp_path_factory.mktemp("planned") / "mug.json"
    gs.save(path)
    assert matgrasp.GraspSet.load(path) == gs
    return gs, path


def matrix(position, quat_xyzw):
    """4x4 transform from a position and a unit quaternion (x, y, z, w): the textbook formula,
    independent of the exporter's inverse."""
    x, y, z, w = quat_xyzw
    n = np.sqrt(x * x + y * y + z * z + w * w)
    assert abs(n - 1) < 1e-9, n
    T = np.eye(4)
    T[:3, :3] = [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                 [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                 [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]
    T[:3, 3] = position
    return T


def expected_order(gs, all=False):
    """Force closure first, larger epsilon first, then the set's order."""
    rows = sorted(range(len(gs)), key=lambda g: (not gs.force_closure[g], -gs.epsilon[g], g))
    return [g for g in rows if all or gs.force_closure[g]]


# --- quaternions ---------------------------------------------------------------------------

def test_rotation_quaternion_rebuilds_every_rotation():
    rng = np.random.default_rng(3)
    rotations = list(ROTATIONS)
    for _ in range(200):
        q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
        rotations.append(q * np.sign(np.linalg.det(q)))
    for R in rotations:
        q = E.rotation_quaternion(R)
        assert q[3] >= 0 and abs(np.linalg.norm(q) - 1) < 1e-15
        assert np.abs(matrix([0, 0, 0], q)[:3, :3] - R).max() < 1e-12


# --- CSV -----------------------------------------------------------------------------------

def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def check_csv_rows(rows, gs, order):
    assert [int(r["index"]) for r in rows] == order
    for r in rows:
        g = int(r["index"])
        T = matrix([float(r[k]) for k in "xyz"], [float(r[k]) for k in ("qx", "qy", "qz", "qw")])
        assert np.abs(T - gs.poses[g]).max() < 1e-9
        assert [float(r[d]) for d in gs.dof_names] == list(gs.joint_values[g])  # exact: shortest round trip
        assert float(r["epsilon"]) == gs.epsilon[g]
        assert r["force_closure"] == ("1" if gs.force_closure[g] else "0")
        assert r["status"] == gs.status[g]
        assert np.isnan(float(r["robustness"])) == np.isnan(gs.robustness[g])
        assert np.isnan(float(r["volume"])) or float(r["volume"]) == gs.volume[g]


def test_csv_force_closure_best_first(planned, tmp_path):
    gs, _ = planned
    out = E.export_csv(gs, tmp_path / "g.csv")
    with open(out, newline="") as f:
        header = next(csv.reader(f))
    assert header == ["index", "x", "y", "z", "qx", "qy", "qz", "qw", *gs.dof_names, "epsilon", "volume",
                      "force_closure", "status", "robustness"]
    rows = read_csv(out)
    check_csv_rows(rows, gs, expected_order(gs))
    eps = [float(r["epsilon"]) for r in rows]
    assert eps == sorted(eps, reverse=True) and all(r["status"] == "force_closure" for r in rows)


def test_csv_all(planned, tmp_path):
    gs, _ = planned
    rows = read_csv(E.export_csv(gs, tmp_path / "all.csv", all=True))
    check_csv_rows(rows, gs, expected_order(gs, all=True))
    assert len(rows) == len(gs) and {int(r["index"]) for r in rows} == set(range(len(gs)))


# --- MoveIt --------------------------------------------------------------------------------

def test_moveit_yaml_reads_back_as_grasp_messages(planned, tmp_path):
    yaml = pytest.importorskip("yaml")
    from matgrasp.execution.sequence import ExecutionOptions
    gs, _ = planned
    hand = matgrasp.load_hand("armar3_right")
    out = E.export_moveit(gs, tmp_path / "g.yaml", frame="mug_frame")
    msgs = yaml.safe_load(open(out))
    assert isinstance(msgs, list) and [m["id"] for m in msgs] == [f"grasp_{g}" for g in expected_order(gs)]
    o = ExecutionOptions()
    for m in msgs:
        assert set(m) == {"id", "pre_grasp_posture", "grasp_posture", "grasp_pose", "grasp_quality",
                          "pre_grasp_approach", "post_grasp_retreat", "max_contact_force", "allowed_touch_objects"}
        g = int(m["id"].split("_")[1])
        # Open to approach: the set's approach posture where GraspSet has one, else the open preshape.
        open_q = getattr(gs, "approach_joint_values", np.tile(hand.open_preshape(), (len(gs), 1)))[g]
        for posture, q in (("pre_grasp_posture", open_q), ("grasp_posture", gs.joint_values[g])):
            traj = m[posture]
            assert traj["joint_names"] == gs.dof_names and len(traj["points"]) == 1
            assert traj["points"][0]["positions"] == list(q)
            t = traj["points"][0]["time_from_start"]
            assert t["sec"] + 1e-9 * t["nanosec"] == pytest.approx(o.close_time)
        fingers = [k for k, d in enumerate(gs.dof_names) if d != "palm_flexion"]
        assert [m["pre_grasp_posture"]["points"][0]["positions"][k] for k in fingers] == [0.0] * len(fingers)
        pose = m["grasp_pose"]
        assert pose["header"]["frame_id"] == "mug_frame"
        p, q = pose["pose"]["position"], pose["pose"]["orientation"]
        T = matrix([p["x"], p["y"], p["z"]], [q["x"], q["y"], q["z"], q["w"]])
        assert np.abs(T - gs.poses[g]).max() < 1e-9
        assert m["grasp_quality"] == gs.epsilon[g]
        approach = m["pre_grasp_approach"]
        assert approach["direction"]["header"]["frame_id"] == hand.link_names[0]
        a = np.array([approach["direction"]["vector"][k] for k in "xyz"])
        # In the hand frame: turned into the object frame it is the grasp's approach, which is
        # the gcp's z axis.
        assert np.abs(gs.poses[g][:3, :3] @ a - gs.approaches[g]).max() < 1e-9
        assert np.abs(a - hand.frame_pose("gcp")[:3, 2]).max() < 1e-9
        assert approach["desired_distance"] == o.pregrasp_distance
        assert approach["min_distance"] == min(o.pregrasp_fallbacks)
        retreat = m["post_grasp_retreat"]  # planned without a table: back out along the approach
        assert retreat["direction"]["header"]["frame_id"] == hand.link_names[0]
        assert [retreat["direction"]["vector"][k] for k in "xyz"] == list(-a)
        assert retreat["desired_distance"] == o.lift
        assert m["allowed_touch_objects"] == ["mug_frame"] and m["max_contact_force"] == 0.0


def test_moveit_options_lift_on_a_table_and_ros1(planned, tmp_path):
    yaml = pytest.importorskip("yaml")
    gs, _ = planned
    on_table = dataclasses.replace(gs, info={**gs.info, "parameters": {**gs.info["parameters"],
                                                                       "support": [0.0, 0.0, 2.0, -0.05]}})
    msgs = yaml.safe_load(open(E.export_moveit(on_table, tmp_path / "t.yml", pregrasp_distance=0.2,
                                               min_distance=0.15, max_contact_force=5, ros=1,
                                               allowed_touch_objects=["mug", "table"])))
    m = msgs[0]
    assert m["post_grasp_retreat"]["direction"] == {"header": {"frame_id": "object"},
                                                   "vector": {"x": 0.0, "y": 0.0, "z": 1.0}}
    assert m["pre_grasp_approach"]["desired_distance"] == 0.2 and m["pre_grasp_approach"]["min_distance"] == 0.15
    assert m["max_contact_force"] == 5.0 and m["allowed_touch_objects"] == ["mug", "table"]
    assert set(m["grasp_posture"]["points"][0]["time_from_start"]) == {"secs", "nsecs"}
    with pytest.raises(ValueError, match="planned without a table"):
        E.moveit_grasps(gs, retreat="lift")
    with pytest.raises(ValueError, match="min_distance"):
        E.moveit_grasps(gs, pregrasp_distance=0.05, min_distance=0.08)
    with pytest.raises(ValueError, match="frame"):
        E.moveit_grasps(gs, frame="")
    with pytest.raises(ValueError, match="ros"):
        E.moveit_grasps(gs, ros=3)


def test_moveit_yaml_small_numbers_stay_numbers(planned, tmp_path):
    yaml = pytest.importorskip("yaml")
    gs, _ = planned
    small = dataclasses.replace(gs, epsilon=np.full(len(gs), 1e-5), force_closure=np.ones(len(gs), bool))
    msgs = yaml.safe_load(open(E.export_moveit(small, tmp_path / "r.yaml")))
    assert len(msgs) == len(gs)
    assert all(m["grasp_quality"] == 1e-5 for m in msgs)  # '1e-05' would read back as a string in YAML 1.1


# --- GraspIt -------------------------------------------------------------------------------

TRANSFORM = re.compile(r"^\(\s*(\S+)\s+(\S+)\s+(\S+)\s+(\S+)\s*\)\s*\[\s*(\S+)\s+(\S+)\s+(\S+)\s*\]$")


def read_graspit(path):
    """(robot pose in m, dof values, robot file, object pose) of a GraspIt world file."""
    root = ET.parse(path).getroot()
    assert root.tag == "world"

    def pose(element):
        m = TRANSFORM.match(element.find("transform/fullTransform").text.strip())
        w, x, y, z, tx, ty, tz = map(float, m.groups())
        return matrix(np.array([tx, ty, tz]) / 1000.0, [x, y, z, w])  # GraspIt: mm, (w x y z)
    body, robot = root.find("graspableBody"), root.find("robot")
    dofs = [float(v) for v in robot.find("dofValues").text.split()]
    return pose(robot), dofs, robot.find("filename").text, pose(body), body.find("filename").text


def test_graspit_folder_one_world_per_grasp(planned, tmp_path):
    gs, _ = planned
    written = E.export_graspit(gs, tmp_path / "worlds")  # a missing folder is made
    order = expected_order(gs)
    assert [os.path.basename(p) for p in written] == [f"{r:03d}_grasp_{g}.xml" for r, g in enumerate(order)]
    assert sorted(os.listdir(tmp_path / "worlds")) == [os.path.basename(p) for p in written]
    for path, g in zip(written, order):
        T, dofs, robot_file, body, body_file = read_graspit(path)
        assert np.abs(T - gs.poses[g]).max() < 1e-9  # written to 1e-9 mm and 15 digits of quaternion
        assert np.abs(np.array(dofs) - gs.joint_values[g]).max() < 1e-11
        assert np.array_equal(body, np.eye(4))
        assert robot_file == "models/robots/armar3_right_hand/armar3_right_hand.xml"
        assert body_file == "models/objects/mug.xml"


def test_graspit_one_world_chosen(planned, tmp_path):
    gs, _ = planned
    worst = expected_order(gs, all=True)[-1]
    (path,) = E.export_graspit(gs, tmp_path / "one.xml", grasp=int(worst), robot_file="models/robots/A/A.xml",
                               object_file="models/objects/cup.xml")
    T, dofs, robot_file, _, body_file = read_graspit(path)
    assert np.abs(T - gs.poses[worst]).max() < 1e-9 and robot_file.endswith("A/A.xml") and body_file.endswith("cup.xml")
    (best,) = E.export_graspit(gs, tmp_path / "best.xml")
    assert np.abs(read_graspit(best)[0] - gs.poses[expected_order(gs)[0]]).max() < 1e-9
    written = E.export_graspit(gs, tmp_path / "all", all=True)
    assert len(written) == len(gs)
    for path, g in zip(written, expected_order(gs, all=True)):
        assert np.abs(read_graspit(path)[0] - gs.poses[g]).max() < 1e-9
    with pytest.raises(ValueError, match="not in the set"):
        E.export_graspit(gs, tmp_path / "x.xml", grasp=len(gs))
    with pytest.raises(ValueError, match="one world file"):
        E.export_graspit(gs, tmp_path / "folder", grasp=0)


def test_graspit_prismatic_dofs_in_millimetres(tmp_path):
    gs = make_set("parallel_jaw", n=4)
    assert gs.dof_names == ["finger_left"] and gs.joint_values.max() > 0.001  # metres
    for path, g in zip(E.export_graspit(gs, tmp_path / "jaw", all=True), expected_order(gs, all=True)):
        T, dofs, robot_file, *_ = read_graspit(path)
        assert dofs[0] == pytest.approx(1000 * gs.joint_values[g, 0], abs=1e-9)
        assert np.abs(T - gs.poses[g]).max() < 1e-9 and "parallel_jaw" in robot_file


# --- errors and atomic writes -------------------------------------------------------------------

def test_bad_input_is_a_clear_value_error(planned, tmp_path):
    gs, _ = planned
    none_closing = dataclasses.replace(gs, force_closure=np.zeros(len(gs), bool))
    with pytest.raises(ValueError, match="no force-closure grasp.*all=True"):
        E.export_csv(none_closing, tmp_path / "n.csv")
    assert len(read_csv(E.export_csv(none_closing, tmp_path / "n.csv", all=True))) == len(gs)
    with pytest.raises(ValueError, match=r"ends in \.csv"):
        E.export_csv(gs, tmp_path / "g.txt")
    with pytest.raises(ValueError, match="does not exist"):
        E.export_csv(gs, tmp_path / "missing" / "g.csv")
    (tmp_path / "d.yaml").mkdir()
    with pytest.raises(ValueError, match="is a folder"):
        E.export_moveit(gs, tmp_path / "d.yaml")
    with pytest.raises(ValueError, match="expected a matgrasp.GraspSet"):
        E.export_csv({"poses": []}, tmp_path / "g.csv")
    with pytest.raises(ValueError, match="not the set's"):
        E.export_moveit(gs, tmp_path / "g.yaml", hand="parallel_jaw")
    with pytest.raises(ValueError, match="format"):
        E.export_grasps(gs, tmp_path / "g.csv", "json")
    broken = dataclasses.replace(gs, info={**gs.info, "hand": {}})
    with pytest.raises(ValueError, match="records no hand"):
        E.export_moveit(broken, tmp_path / "g.yaml")
    assert sorted(os.listdir(tmp_path)) == ["d.yaml", "n.csv"]


def test_failed_export_leaves_old_file_and_no_partial_one(planned, tmp_path, monkeypatch):
    gs, _ = planned
    out = tmp_path / "g.yaml"
    out.write_text("old\n")
    none_closing = dataclasses.replace(gs, force_closure=np.zeros(len(gs), bool))
    with pytest.raises(ValueError):
        E.export_moveit(none_closing, out)
    assert out.read_text() == "old\n"
    # A world that fails half-way through a folder: nothing is written, not even the first.
    real, calls = E.graspit_world, []

    def failing(*args, **kw):
        calls.append(1)
        if len(calls) == 2:
            raise RuntimeError("disk on fire")
        return real(*args, **kw)
    monkeypatch.setattr(E, "graspit_world", failing)
    with pytest.raises(RuntimeError):
        E.export_graspit(gs, tmp_path / "worlds")
    assert not (tmp_path / "worlds").exists()
    monkeypatch.undo()
    # Interrupted half-way through writing: the temporary file goes, the old file stays.
    real_write = E.atomic_write

    @contextlib.contextmanager
    def interrupted(path, mode="wb"):
        with real_write(path, mode) as f:
            class Half:
                def write(self, data):
                    f.write(data[:len(data) // 2])
                    raise KeyboardInterrupt
            yield Half()
    monkeypatch.setattr(E, "atomic_write", interrupted)
    (tmp_path / "g.csv").write_text("old csv\n")
    with pytest.raises(KeyboardInterrupt):
        E.export_csv(gs, tmp_path / "g.csv")
    assert (tmp_path / "g.csv").read_text() == "old csv\n"
    assert sorted(os.listdir(tmp_path)) == ["g.csv", "g.yaml"]


# --- the command line ---------------------------------------------------------------------------

def test_cli_export_every_format(planned, tmp_path, capsys):
    yaml = pytest.importorskip("yaml")
    gs, saved = planned
    assert main(["export", str(saved), "--format", "csv", "-o", str(tmp_path / "new" / "g.csv")]) == EXIT_OK
    check_csv_rows(read_csv(tmp_path / "new" / "g.csv"), gs, expected_order(gs))  # folder made, like plan -o
    assert f"wrote {len(expected_order(gs))} of {len(gs)} grasps" in capsys.readouterr().out
    assert main(["export", str(saved), "--format", "csv", "-o", str(tmp_path / "all.csv"), "--all"]) == EXIT_OK
    assert len(read_csv(tmp_path / "all.csv")) == len(gs)
    assert main(["export", str(saved), "--format", "moveit", "-o", str(tmp_path / "g.yaml"), "--frame", "mug"]) == 0
    msgs = yaml.safe_load(open(tmp_path / "g.yaml"))
    assert {m["grasp_pose"]["header"]["frame_id"] for m in msgs} == {"mug"} and len(msgs) == gs.force_closure.sum()
    assert main(["export", str(saved), "--format", "graspit", "-o", str(tmp_path / "worlds")]) == EXIT_OK
    assert len(os.listdir(tmp_path / "worlds")) == gs.force_closure.sum()
    assert main(["--verbose", "export", str(saved), "--format", "graspit", "-o", str(tmp_path / "w.xml"),
                 "--grasp", "0"]) == EXIT_OK
    assert np.abs(read_graspit(tmp_path / "w.xml")[0] - gs.poses[0]).max() < 1e-9


def test_cli_export_errors_and_exit_codes(planned, tmp_path, capsys):
    gs, saved = planned
    (tmp_path / "bad.json").write_text(json.dumps({"format": "something else"}))
    assert main(["export", str(tmp_path / "bad.json"), "--format", "csv", "-o", str(tmp_path / "o.csv")]) == EXIT_BAD_INPUT
    assert "bad.json: not a matgrasp.GraspSet/1 file" in capsys.readouterr().err
    assert main(["export", str(tmp_path / "none.json"), "--format", "csv", "-o", str(tmp_path / "o.csv")]) == EXIT_BAD_INPUT
    assert "No such file" in capsys.readouterr().err
    assert main(["export", str(saved), "--format", "csv", "-o", str(tmp_path / "o.yaml")]) == EXIT_BAD_INPUT
    assert main(["export", str(saved), "--format", "csv", "-o", str(tmp_path / "o.csv"), "--frame", "x"]) == EXIT_BAD_INPUT
    assert main(["export", str(saved), "--format", "moveit", "-o", str(tmp_path / "o.yaml"), "--grasp", "1"]) == EXIT_BAD_INPUT
    assert main(["export", str(saved), "--format", "graspit", "-o", str(tmp_path / "sub" / "w.xml"),
                 "--grasp", str(len(gs))]) == EXIT_BAD_INPUT
    assert "not in the set" in capsys.readouterr().err
    none_closing = dataclasses.replace(gs, force_closure=np.zeros(len(gs), bool))
    none_closing.save(tmp_path / "none_closing.json")
    assert main(["export", str(tmp_path / "none_closing.json"), "--format", "graspit",
                 "-o", str(tmp_path / "worlds")]) == EXIT_BAD_INPUT
    assert "--all" in capsys.readouterr().err
    for args in (["export", str(saved), "-o", str(tmp_path / "o.csv")],  # no --format
                 ["export", str(saved), "--format", "pdf", "-o", str(tmp_path / "o.pdf")]):
        with pytest.raises(SystemExit) as e:
            main(args)
        assert e.value.code == EXIT_USAGE
    # Nothing partial or stray: no outputs, no temporary files, no folders made.
    assert sorted(os.listdir(tmp_path)) == ["bad.json", "none_closing.json"]


def test_plan_output_into_a_missing_folder_is_made(tmp_path, capsys):
    out = tmp_path / "new" / "deeper" / "box.json"
    rc = main(["plan", str(bundled_objects()["box"]), "--samples", "3000", "--max-seeds", "2", "--quiet",
               "-o", str(out)])
    assert rc in (0, 1) and out.is_file()  # 1 only if no grasp closes; the file is saved either way
    assert len(matgrasp.GraspSet.load(out)) > 0
    (tmp_path / "afile").write_text("")
    assert main(["plan", str(bundled_objects()["box"]), "-o", str(tmp_path / "afile" / "g.json")]) == EXIT_BAD_INPUT
    assert "afile is not a folder" in capsys.readouterr().err


def test_verbose_after_execute_and_batch_is_accepted():
    parser = build_parser()
    commands = parser._subparsers._group_actions[0].choices
    if "execute" in commands:
        assert parser.parse_args(["execute", "box", "--verbose"]).verbose is True
        assert parser.parse_args(["--verbose", "execute", "box"]).verbose is True
        assert not getattr(parser.parse_args(["execute", "box"]), "verbose", False)
    if "batch" in commands:
        assert parser.parse_args(["batch", "objs/", "-o", "out/", "--verbose"]).verbose is True
    assert parser.parse_args(["export", "g.json", "--format", "csv", "-o", "g.csv", "--verbose"]).verbose is True
