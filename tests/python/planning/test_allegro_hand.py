"""The bundled hand with the Allegro Hand's published kinematics (data/hands/allegro_right.urdf
in the Allegro description's own conventions, with its hand file allegro_right.toml; both
written by data/generate_allegro.py): the files, the hand file applied by name, the fingertips
against the published numbers, and force-closure grasps."""

import importlib.util
import math
import pathlib

import numpy as np
import pytest

import matgrasp
from matgrasp.planning.hand import hand_description
from matgrasp.resources import bundled_objects

ROOT = pathlib.Path(__file__).resolve().parents[3]
HANDS = ROOT / "data" / "hands"

# The published numbers, restated so that the model is checked against them and not against
# itself (the Allegro Hand's ROS description; sources in data/generate_allegro.py): finger link
# lengths 16.4, 54, 38.4 mm and 26.7 mm to the tip centre; the middle finger's base 0.7 mm above
# the palm origin, the index's at y = 43.5 mm, z = -1.542 mm, rolled -5 deg; the thumb's base at
# (-18.2, 19.333, -45.987) mm, rpy (0, -95, -90) deg, joint 13 at (-27, 5, 39.9) mm in link 12,
# then 17.7, 51.4 and 42.3 mm.
L0, L1, L2, L3 = 0.0164, 0.054, 0.0384, 0.0267
THUMB_BASE, THUMB_RPY = np.array([-0.0182, 0.019333, -0.045987]), np.radians([0.0, -95.0, -90.0])
J13, T1, T2, T3 = np.array([-0.027, 0.005, 0.0399]), 0.0177, 0.0514, 0.0423


def load_generator():
    spec = importlib.util.spec_from_file_location("generate_allegro", ROOT / "data" / "generate_allegro.py")
    gen = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(gen)
    return gen


def rot(axis, a):
    """Rotation by a about the unit axis (Rodrigues)."""
    k = np.asarray(axis, float)
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + math.sin(a) * K + (1 - math.cos(a)) * K @ K


def rpy(r, p, y):
    return rot([0, 0, 1], y) @ rot([0, 1, 0], p) @ rot([1, 0, 0], r)


@pytest.fixture(scope="module")
def hand():
    return matgrasp.load_hand("allegro_right")


def test_bundled_files_are_the_generators_output(tmp_path):
    gen = load_generator()
    for path in gen.write(tmp_path):
        assert pathlib.Path(path).read_bytes() == (HANDS / pathlib.Path(path).name).read_bytes()


def test_loads_by_name_with_its_hand_file(hand):
    assert "allegro_right" in matgrasp.bundled_hands()
    # 16 joints; the three abductions and the thumb's two turning joints are held by the hand file
    flex = [1, 2, 3, 5, 6, 7, 9, 10, 11, 14, 15]
    assert hand.dof_names == [f"joint_{j}" for j in flex]
    d = hand_description(hand)
    assert d is not None
    urdf = d.urdf_joint_values(np.zeros(hand.num_dofs))
    assert urdf["joint_0"] == urdf["joint_4"] == urdf["joint_8"] == 0.0
    assert urdf["joint_12"] == pytest.approx(1.396) and urdf["joint_13"] == pytest.approx(0.15)
    # the name a grasp set records loads the same hand, with its hand file
    assert matgrasp.load_hand(hand.name).dof_names == hand.dof_names


def test_fingertips_match_the_published_lengths(hand):
    q = np.zeros(hand.num_dofs)
    np.testing.assert_allclose(hand.frame_pose("link_7_tip", q)[:3, 3], [0, 0, 0.0007 + L0 + L1 + L2 + L3], atol=1e-9)
    index = np.array([0, 0.0435, -0.001542]) + rot([1, 0, 0], math.radians(-5)) @ [0, 0, L0 + L1 + L2 + L3]
    np.testing.assert_allclose(hand.frame_pose("link_3_tip", q)[:3, 3], index, atol=1e-9)
    # the middle finger flexed at its first flexion joint: the rest of it turns about y there
    a = 0.8
    q[hand.dof_names.index("joint_5")] = a
    tip = np.array([0, 0, 0.0007 + L0]) + rot([0, 1, 0], a) @ [0, 0, L1 + L2 + L3]
    np.testing.assert_allclose(hand.frame_pose("link_7_tip", q)[:3, 3], tip, atol=1e-9)
    # the thumb as held (joint 12 at 1.396 about its base's -x, joint 13 at 0.15 about z), flexed by b
    b = 0.5
    q[hand.dof_names.index("joint_14")] = b
    R12 = rpy(*THUMB_RPY) @ rot([-1, 0, 0], 1.396)
    R13 = R12 @ rot([0, 0, 1], 0.15)
    p14 = THUMB_BASE + R12 @ J13 + R13 @ [0, 0, T1]
    expected = p14 + R13 @ rot([0, 1, 0], b) @ [0, 0, T2 + T3]
    np.testing.assert_allclose(hand.frame_pose("link_15_tip", q)[:3, 3], expected, atol=1e-9)


def test_force_closure_grasps_of_the_bottle(hand):
    # measured 88 of 116 at these settings (docs/hands.md; 92 with the thumb at (1.1, 0.6)); the floor leaves room for one seed's
    # candidates (8) to change
    mesh = matgrasp.load_mesh(bundled_objects()["bottle"])
    gs = matgrasp.plan_grasps(mesh, hand="allegro_right", samples=5000, max_seeds=16, seed=0)
    assert gs.force_closure.sum() >= 80 and len(gs) == 116
    assert gs.info["hand"]["name"] == "allegro_right"
