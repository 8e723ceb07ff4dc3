"""The ARMAR-IIIb model: the URDF is its generator's output, zero-pose frames match the
Simox model's numbers, the vectorised FK agrees with Pinocchio, collisions are found."""

import importlib.util
import math
import pathlib
import xml.etree.ElementTree as ET

import numpy as np
import pytest

pytest.importorskip("pinocchio")

import matgrasp
from matgrasp.robot import CollisionChecker, load_robot, standard_scene
from matgrasp.robot.camera import ARMAR_WIDE

ROOT = pathlib.Path(__file__).resolve().parents[3]
URDF = ROOT / "data" / "robots" / "armar3b.urdf"
HIP = np.array([0.0, 0.158, 0.890])
DEG = math.pi / 180


@pytest.fixture(scope="module")
def robot():
    return load_robot("armar3b")


def test_urdf_is_the_generators_output(tmp_path):
    spec = importlib.util.spec_from_file_location("generate_robot", ROOT / "data" / "generate_robot.py")
    gen = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(gen)
    out = gen.write(tmp_path / "armar3b.urdf")
    assert pathlib.Path(out).read_bytes() == URDF.read_bytes()


def test_urdf_uses_primitives_keeps_mimic_joints_and_a_red_marker():
    root = ET.parse(URDF).getroot()
    kinds = {g[0].tag for c in root.iter("collision") for g in c.iter("geometry")}
    assert kinds <= {"box", "cylinder", "sphere"}
    assert sum(1 for _ in root.iter("mimic")) == 3  # ring_j1, pinky_j0, pinky_j1 follow ring_j0
    marker = next(l for l in root.iter("link") if l.get("name") == "wrist_marker")
    assert float(marker.find("collision/geometry/sphere").get("radius")) == pytest.approx(0.02)
    mat = marker.find("visual/material").get("name")
    rgba = next(m for m in root.findall("material") if m.get("name") == mat).find("color").get("rgba")
    assert [float(v) for v in rgba.split()] == [1, 0, 0, 1]


# Zero-pose joint positions (mm, torso frame at the hip) and axes of the right arm [Simox].
ARM_ZERO = [
    ("right_shoulder_1_link", (232, -35, 485), (-1, 0, 0)),
    ("right_shoulder_2_link", (232, -35, 485), (0, -1, 0)),
    ("right_upper_arm_link", (232, -35, 485), (-0.259, 0, 0.966)),
    ("right_elbow_link", (312.2, -15.0, 185.6), (0.966, 0, 0.259)),
    ("right_forearm_roll_link", (319.5, -15, 187.5), (0, -1, 0)),
    ("right_wrist_1_link", (319.5, 225, 187.5), (0.259, 0, -0.966)),
    ("right_wrist_2_link", (319.5, 225, 187.5), (-0.966, 0, -0.259)),
]


@pytest.mark.parametrize("link, pos_mm, axis", ARM_ZERO)
def test_zero_pose_arm_frames_match_simox(robot, link, pos_mm, axis):
    T = robot.fk(robot.neutral(), link)
    # Simox's numbers as we have them: positions to 0.1 mm, axes to 3 decimals.
    np.testing.assert_allclose((T[:3, 3] - HIP) * 1000, pos_mm, atol=1.0)
    np.testing.assert_allclose(T[:3, 2], axis, atol=1e-3)


def test_zero_pose_hand_head_and_camera_frames(robot):
    q = robot.neutral()
    hand = robot.fk(q, "hand_base")
    np.testing.assert_allclose(hand[:3, 3] - HIP, [0.3195, 0.225, 0.1875], atol=1e-3)
    np.testing.assert_allclose(hand[:3, 2], [0, 1, 0], atol=1e-9)  # forearm points forward
    local = lambda f: np.linalg.inv(hand) @ robot.fk(q, f)
    np.testing.assert_allclose(local("tcp")[:3, 3], [0, 0, 0.130], atol=1e-9)
    np.testing.assert_allclose(local("gcp")[:3, 3], [-0.040, 0.020, 0.090], atol=1e-9)
    np.testing.assert_allclose(local("gcp")[:3, 2], [-math.sqrt(0.5), 0, math.sqrt(0.5)], atol=1e-9)
    for side, sx in (("left", -1), ("right", 1)):
        eye = robot.fk(q, f"{side}_eye_pan_link")
        np.testing.assert_allclose((eye[:3, 3] - HIP) * 1000, [sx * 46.5, 85, 777.5], atol=1.0)
        cam = robot.fk(q, f"{side}_camera_optical")
        np.testing.assert_allclose(cam[:3, 3] - eye[:3, 3], [0, 0.020, 0], atol=1e-9)
        # optical frame: +z forward (robot +y), +x image right (robot +x), +y image down
        np.testing.assert_allclose(cam[:3, :3], [[1, 0, 0], [0, 0, 1], [0, -1, 0]], atol=1e-9)


def test_chains_joint_names_and_limits(robot):
    arm = robot.chain("torso_right_arm")
    assert arm.joint_names[0] == "hip_yaw" and arm.num_dofs == 8
    lim_deg = [(-45, 45), (-106.94, 80), (-13.85, 94.62), (-108.11, 73.94), (-114.58, 55),
               (-69.65, 108.25), (-29.18, 29.88), (-30.9, 50.87)]
    np.testing.assert_allclose(np.c_[arm.lower_limits, arm.upper_limits], np.array(lim_deg) * DEG, atol=1e-12)
    head = robot.chain("head")
    assert head.joint_names == ["neck_pitch", "neck_roll", "neck_yaw", "head_tilt", "eye_tilt",
                                "left_eye_pan", "right_eye_pan"]
    np.testing.assert_allclose(head.lower_limits[4:], np.array([-30, -30, -30]) * DEG)
    for frame in ("hand_base", "tcp", "gcp", "wrist_marker", "left_camera_optical", "right_camera_optical"):
        assert frame in robot.frame_names


@pytest.mark.parametrize("chain, frame", [("torso_right_arm", "gcp"), ("torso_right_arm", "wrist_marker"),
                                          ("head", "left_camera_optical"), ("head", "right_camera_optical")])
def test_batch_fk_and_jacobian_agree_with_pinocchio(robot, chain, frame):
    kc = robot.chain(chain)
    q = kc.random_q(200, seed=3)
    T = kc.batch_fk(q, frame)
    T_pin = np.stack([kc.fk(x, frame) for x in q])
    np.testing.assert_allclose(T, T_pin, atol=1e-9)
    _, J = kc.batch_jacobian(q[:20], frame)
    np.testing.assert_allclose(J, np.stack([kc.jacobian(x, frame) for x in q[:20]]), atol=1e-9)


def test_jacobian_matches_finite_differences(robot):
    kc = robot.chain("torso_right_arm")
    q = kc.random_q(1, seed=11)[0]
    J = kc.jacobian(q, "gcp")
    h = 1e-6
    for k in range(kc.num_dofs):
        dq = np.zeros(kc.num_dofs)
        dq[k] = h
        Tp, Tm = kc.fk(q + dq, "gcp"), kc.fk(q - dq, "gcp")
        np.testing.assert_allclose((Tp[:3, 3] - Tm[:3, 3]) / (2 * h), J[:3, k], atol=1e-6)
        dR = (Tp[:3, :3] - Tm[:3, :3]) / (2 * h) @ kc.fk(q, "gcp")[:3, :3].T
        np.testing.assert_allclose([dR[2, 1], dR[0, 2], dR[1, 0]], J[3:, k], atol=1e-6)


def test_stereo_camera_from_the_head(robot):
    cams = robot.stereo_camera()
    assert cams.baseline == pytest.approx(0.093, abs=1e-9)
    assert (cams.left.width, cams.left.height) == (ARMAR_WIDE["width"], ARMAR_WIDE["height"])
    assert cams.left.fx == ARMAR_WIDE["fx"] and cams.right.fy == ARMAR_WIDE["fy"]
    # A point straight ahead of the left camera projects onto its principal point.
    p = cams.left.pose[:3, 3] + 0.5 * cams.left.pose[:3, 2]
    np.testing.assert_allclose(cams.left.project(p)[0], [ARMAR_WIDE["cx"], ARMAR_WIDE["cy"]], atol=1e-9)
    # Looking down (+q of the pitch-like joints) turns the optical axis below the horizon.
    down = robot.stereo_camera(standard_scene().head_q)
    assert down.left.pose[2, 2] < -0.5


def test_bad_input_names_the_argument(robot):
    with pytest.raises(ValueError, match="load_robot"):
        load_robot("no_such_robot")
    with pytest.raises(ValueError, match="chain"):
        robot.chain("left_leg")
    arm = robot.chain("torso_right_arm")
    with pytest.raises(ValueError, match="q"):
        arm.fk(np.zeros(7))
    with pytest.raises(ValueError, match="frame"):
        arm.fk(np.zeros(8), "nose")
    with pytest.raises(ValueError, match="q"):
        arm.fk(np.full(8, np.nan))


def test_collision_with_table_object_and_self(robot):
    arm = robot.chain("torso_right_arm")
    q0 = np.zeros(8)
    scene = standard_scene()
    assert not scene.collision_checker(arm).in_collision(q0)
    hand_z = arm.fk(q0, "hand_base")[2, 3]
    # A table whose top is at the hand's height at the zero pose touches the hand.
    raised = standard_scene(table_top_height=hand_z + 0.01, table_centre_xy=(0.0, 0.6), object_xy=(0.0, 0.6))
    pairs = raised.collision_checker(arm).colliding_pairs(q0)
    assert pairs and all("table" in p for p in pairs)
    # An object around the elbow collides; around the fingers it does not (the grasp test
    # owns hand-object contact).
    box = matgrasp.load_mesh(matgrasp.resources.bundled_objects()["box"])
    for frame, expect in (("right_elbow_link", True), ("index_tip", False)):
        pose = np.eye(4)
        pose[:3, 3] = arm.fk(q0, frame)[:3, 3] - [0, 0, 0.02]
        checker = CollisionChecker(arm, object_mesh=box, object_pose=pose, self_collision=False)
        assert checker.in_collision(q0) == expect, frame
    # Self-collision: some random configurations put the arm or hand into the torso box;
    # the checker finds them and names the torso.
    self_check = CollisionChecker(arm)
    hits = [q for q in arm.random_q(300, seed=5) if self_check.in_collision(q)]
    assert hits, "no self-collision among 300 random configurations"
    torso_pairs = {p for q in hits for p in self_check.colliding_pairs(q)}
    assert any("torso_0" in p for p in torso_pairs)
