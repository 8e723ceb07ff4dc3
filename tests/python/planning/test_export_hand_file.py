"""Exports of grasps planned with a hand file (a URDF of other conventions, docs/hands.md): the
joint values are the URDF's, not the normalised DoFs; `matgrasp export` reloads the hand with its
recorded hand file and takes --hand / --hand-config; `matgrasp plan`'s hint with such a hand.

The hand, written under tmp_path: a Franka-style gripper, two prismatic fingers open at 0.04 m
and closing with -q (the second a <mimic>), a palm mesh behind a package:// path (so that the
URDF does not load without its hand file) and a revolute joint the hand file holds at 0.3 rad."""

import re
import shutil
import xml.etree.ElementTree as ET

import numpy as np
import pytest

import matgrasp
from matgrasp.planning.diagnosis import why_no_grasp
from matgrasp.cli import EXIT_BAD_INPUT, EXIT_FAILED, EXIT_OK, main
from matgrasp.planning import export as E

OPEN = 0.04   # m, the fingers' open value in the URDF
HELD = 0.3    # rad, cam_joint as the hand file holds it
JOINT_Z = 0.04  # the finger joints' origin above the palm frame


def write_box_obj(path, lo, hi):
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    V = [[(lo, hi)[i >> 2 & 1][0], (lo, hi)[i >> 1 & 1][1], (lo, hi)[i & 1][2]] for i in range(8)]
    F = [(0, 1, 3), (0, 3, 2), (4, 6, 7), (4, 7, 5), (0, 4, 5), (0, 5, 1), (2, 3, 7), (2, 7, 6), (0, 2, 6),
         (0, 6, 4), (1, 5, 7), (1, 7, 3)]
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("".join(f"v {float(x)!r} {float(y)!r} {float(z)!r}\n" for x, y, z in V)
                    + "".join(f"f {a + 1} {b + 1} {c + 1}\n" for a, b, c in F))
    return path


def write_hand(root, finger_lower=0.0):
    """(URDF, hand file) of the gripper; finger_lower > 0 shortens the fingers' stroke."""
    write_box_obj(root / "pkg" / "meshes" / "palm.obj", [-0.02, -0.1, 0], [0.02, 0.1, 0.04])
    urdf = root / "pkg" / "urdf" / "hand.urdf"
    urdf.parent.mkdir(parents=True, exist_ok=True)
    urdf.write_text(f"""<?xml version="1.0"?>
<robot name="slide_hand">
  <link name="hand"><collision><geometry><mesh filename="package://pkg/meshes/palm.obj"/></geometry></collision></link>
  <link name="left"><collision><origin xyz="0 0.01 0.025"/><geometry><box size="0.02 0.02 0.05"/></geometry></collision></link>
  <link name="right"><collision><origin xyz="0 -0.01 0.025"/><geometry><box size="0.02 0.02 0.05"/></geometry></collision></link>
  <link name="cam"/>
  <joint name="finger_joint1" type="prismatic"><parent link="hand"/><child link="left"/>
    <origin xyz="0 0 {JOINT_Z}"/><axis xyz="0 1 0"/><limit lower="{finger_lower}" upper="{OPEN}" effort="70" velocity="0.2"/></joint>
  <joint name="finger_joint2" type="prismatic"><parent link="hand"/><child link="right"/>
    <origin xyz="0 0 {JOINT_Z}"/><axis xyz="0 -1 0"/><limit lower="{finger_lower}" upper="{OPEN}" effort="70" velocity="0.2"/>
    <mimic joint="finger_joint1"/></joint>
  <joint name="cam_joint" type="revolute"><parent link="hand"/><child link="cam"/>
    <origin xyz="0.02 0 0.02"/><axis xyz="1 0 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>
""")
    config = root / "hand.toml"
    config.write_text(f'[grasp_frame]\nlink = "hand"\nxyz = [0, 0, 0.07]\nclosing = [0, 1, 0]\n'
                      f'[joints.finger_joint1]\nopen = {OPEN}\nclose = -1\n'
                      f'[joints.cam_joint]\nclose = 0\nopen = {HELD}\n')
    return urdf, config


def urdf_finger_values(hand, q):
    """(finger_joint1, finger_joint2) as the URDF reads them, from where the hand model puts the
    fingers at DoF values q: a URDF prismatic child frame is its joint origin moved by value *
    axis, so the value is the finger frame's offset from the origin along the URDF's axis."""
    poses = hand.link_poses(np.atleast_1d(q))
    left, right = (poses[hand.link_names.index(n)] for n in ("left", "right"))
    origin = np.array([0.0, 0.0, JOINT_Z])
    return float((left[:3, 3] - origin) @ [0, 1, 0]), float((right[:3, 3] - origin) @ [0, -1, 0])


@pytest.fixture
def gripper(tmp_path):
    urdf, config = write_hand(tmp_path)
    block = write_box_obj(tmp_path / "block.obj", [-0.012, -0.025, -0.04], [0.012, 0.025, 0.04])
    return urdf, config, block


def read_yaml(path):
    yaml = pytest.importorskip("yaml")
    with open(path) as f:
        return yaml.safe_load(f)


def read_graspit_dofs(path):
    robot = ET.parse(path).getroot().find("robot")
    return [float(v) for v in robot.find("dofValues").text.split()]


def test_export_writes_the_urdf_joint_values_of_a_hand_file_hand(gripper, tmp_path):
    urdf, config, block = gripper
    hand = matgrasp.load_hand(urdf, config=config)
    gs = matgrasp.plan_grasps(matgrasp.load_mesh(block), hand=hand, samples=3000, max_seeds=4, threads=1)
    assert gs.info["hand"]["config"] == str(config) and len(gs) >= 2
    q = gs.joint_values[:, 0]
    # The exported value must put the fingers where the planned grasp has them (FK of the hand);
    # the normalised q = 0.04 - value would not: check the grasps tell the two apart.
    expected = np.array([urdf_finger_values(hand, v) for v in q])
    assert np.abs(expected - (OPEN - q)[:, None]).max() < 1e-12  # the hand file's map, both fingers
    assert np.abs(expected[:, 0] - q).min() > 1e-3
    order = E.export_order(gs, all=True)

    rows = E.csv_text(gs, all=True).splitlines()
    header = rows[0].split(",")
    col = header.index("finger_joint1")
    assert "finger_joint2" not in header and "cam_joint" not in header  # one column per DoF
    written = np.array([float(r.split(",")[col]) for r in rows[1:]])
    # exact: the CSV writes repr() of 0.04 + (-1) q, which is what FK reproduces to 1e-12
    assert np.abs(written - expected[order, 0]).max() < 1e-12

    msgs = read_yaml(E.export_moveit(gs, tmp_path / "g.yaml", all=True))
    for m, g in zip(msgs, order):
        pre, grip = m["pre_grasp_posture"], m["grasp_posture"]
        # every movable URDF joint: the DoF, its <mimic> and the joint the hand file holds
        assert pre["joint_names"] == grip["joint_names"] == ["finger_joint1", "finger_joint2", "cam_joint"]
        assert pre["points"][0]["positions"] == pytest.approx([OPEN, OPEN, HELD], abs=1e-15)  # open: 0.04 m
        assert grip["points"][0]["positions"] == pytest.approx([*expected[g], HELD], abs=1e-12)

    worlds = E.export_graspit(gs, tmp_path / "worlds", all=True)
    for path, g in zip(worlds, order):
        # millimetres with 12 decimals: 5e-13 mm rounding
        assert read_graspit_dofs(path) == pytest.approx([1000 * expected[g, 0]], abs=1e-9)
        assert f"cam_joint={HELD}" in open(path).read()  # the held joint is named in the comment

    # A hand file given as a dict is not recorded: the export asks for the hand, and takes it.
    as_dict = matgrasp.load_hand(urdf, config={"grasp_frame": {"link": "hand", "xyz": [0, 0, 0.07],
                                                               "closing": [0, 1, 0]},
                                               "joints": {"finger_joint1": {"open": OPEN, "close": -1},
                                                          "cam_joint": {"close": 0, "open": HELD}}})
    gd = matgrasp.plan_grasps(matgrasp.load_mesh(block), hand=as_dict, samples=3000, max_seeds=4, threads=1)
    with pytest.raises(ValueError, match="hand file given as a dict"):
        E.moveit_grasps(gd, all=True)
    first = E.moveit_grasps(gd, all=True, hand=as_dict)[0]
    g0 = int(E.export_order(gd, all=True)[0])
    assert first["grasp_posture"]["points"][0]["positions"][0] == pytest.approx(OPEN - gd.joint_values[g0, 0],
                                                                                abs=1e-15)


def test_cli_export_reloads_the_recorded_hand_file_and_takes_overrides(gripper, tmp_path, capsys):
    urdf, config, block = gripper
    saved = tmp_path / "block.json"
    assert main(["plan", str(block), "--hand", str(urdf), "--hand-config", str(config), "--samples", "3000",
                 "--max-seeds", "4", "--quiet", "-o", str(saved)]) == EXIT_OK
    gs = matgrasp.GraspSet.load(saved)
    hand = matgrasp.load_hand(urdf, config=config)
    order = E.export_order(gs)
    grasped = [urdf_finger_values(hand, gs.joint_values[g, 0])[0] for g in order]
    capsys.readouterr()

    def grasp_values(path):
        return [m["grasp_posture"]["points"][0]["positions"][0] for m in read_yaml(path)]

    # as recorded: the URDF with its hand file
    assert main(["export", str(saved), "--format", "moveit", "-o", str(tmp_path / "a.yaml")]) == EXIT_OK
    assert grasp_values(tmp_path / "a.yaml") == pytest.approx(grasped, abs=1e-12)
    assert main(["export", str(saved), "--format", "graspit", "-o", str(tmp_path / "w.xml")]) == EXIT_OK
    assert read_graspit_dofs(tmp_path / "w.xml") == pytest.approx([1000 * grasped[0]], abs=1e-9)
    assert main(["export", str(saved), "--format", "csv", "-o", str(tmp_path / "a.csv")]) == EXIT_OK
    rows = (tmp_path / "a.csv").read_text().splitlines()
    col = rows[0].split(",").index("finger_joint1")
    assert [float(r.split(",")[col]) for r in rows[1:]] == pytest.approx(grasped, abs=1e-12)
    capsys.readouterr()

    # the hand file moved: the recorded one is gone, --hand-config gives the new one
    moved = tmp_path / "elsewhere" / "gripper.toml"
    moved.parent.mkdir()
    shutil.move(config, moved)
    assert main(["export", str(saved), "--format", "moveit", "-o", str(tmp_path / "b.yaml")]) == EXIT_BAD_INPUT
    assert "--hand-config" in capsys.readouterr().err
    assert main(["export", str(saved), "--format", "moveit", "-o", str(tmp_path / "b.yaml"),
                 "--hand-config", str(moved)]) == EXIT_OK
    assert grasp_values(tmp_path / "b.yaml") == pytest.approx(grasped, abs=1e-12)
    assert main(["export", str(saved), "--format", "csv", "-o", str(tmp_path / "b.csv"),
                 "--hand-config", str(moved)]) == EXIT_OK
    assert (tmp_path / "b.csv").read_text() == (tmp_path / "a.csv").read_text()
    # both moved: --hand and --hand-config, as `plan` takes them
    shutil.copytree(tmp_path / "pkg", tmp_path / "copy" / "pkg")
    assert main(["export", str(saved), "--format", "moveit", "-o", str(tmp_path / "c.yaml"),
                 "--hand", str(tmp_path / "copy" / "pkg" / "urdf" / "hand.urdf"), "--hand-config", str(moved)]) == 0
    assert grasp_values(tmp_path / "c.yaml") == pytest.approx(grasped, abs=1e-12)
    capsys.readouterr()
    # --hand alone loads the URDF without a hand file: refused, saying which file the set needs
    assert main(["export", str(saved), "--format", "moveit", "-o", str(tmp_path / "d.yaml"),
                 "--hand", str(urdf)]) == EXIT_BAD_INPUT
    err = capsys.readouterr().err
    assert str(config) in err and "--hand-config" in err
    assert not (tmp_path / "d.yaml").exists()


def test_plan_hint_with_a_hand_file_hand_is_a_whole_sentence(tmp_path, capsys):
    # Fingers with a 5 mm stroke cannot reach a 3 cm cube: every trial ends without contact.
    urdf, config = write_hand(tmp_path, finger_lower=0.035)
    cube = write_box_obj(tmp_path / "cube.obj", [-0.015] * 3, [0.015] * 3)
    rc = main(["plan", str(cube), "--hand", str(urdf), "--hand-config", str(config), "--samples", "3000",
               "--max-seeds", "4", "--quiet", "-o", str(tmp_path / "cube.json")])
    out = capsys.readouterr().out
    assert rc == EXIT_FAILED and "failed: no force-closure grasp" in out
    # the hand is known to the hint (its recorded URDF alone does not load: package://, no gcp)
    assert re.search(r"object: 3\.0 x 3\.0 x 3\.0 cm; the open hand spans [\d.]+ x 20\.0 x [\d.]+ cm", out), out
    hint = [line for line in out.splitlines() if line.strip().startswith("try:")]
    assert len(hint) == 1, out
    # 3 cm is under a quarter of the hand's 20 cm span, so the sentence names the size problem
    assert re.fullmatch(r"  try: the fingers close without touching in \d+ of \d+ trials: at 3\.0 cm the object "
                        r"is smaller than this hand grasps well; max_seeds=None \(every candidate\) or a smaller "
                        r"hand", hint[0]), hint[0]


def test_no_contact_hint_is_whole_when_the_object_is_not_small(tmp_path):
    # a 5 mm stroke from 8 cm apart never reaches a 6 cm block; 6 cm is over a quarter of the 20 cm span
    urdf, config = write_hand(tmp_path, finger_lower=0.035)
    hand = matgrasp.load_hand(urdf, config=config)
    mesh = matgrasp.load_mesh(write_box_obj(tmp_path / "b.obj", [-0.03, -0.03, -0.04], [0.03, 0.03, 0.04]))
    gs = matgrasp.plan_grasps(mesh, hand=hand, samples=3000, max_seeds=4, threads=1)
    statuses = list(map(str, gs.status))
    assert "force_closure" not in statuses and max(set(statuses), key=statuses.count) == "no_contact", statuses
    hint = why_no_grasp(gs, mesh, hand=hand)[-1]
    assert re.fullmatch(rf"try: the fingers close without touching in \d+ of {len(gs)} trials; max_seeds=None "
                        r"\(every candidate\) or a smaller hand", hint), hint
