"""The bundled two-finger adaptive gripper the size of a Robotiq 2F-85
(data/hands/robotiq_2f85.urdf, written by data/generate_robotiq_2f85.py): its linkage against the
published numbers, the pads kept parallel, the stroke, and force-closure grasps with patch
contacts."""

import importlib.util
import math
import pathlib

import numpy as np
import pytest

import matgrasp
from matgrasp.resources import bundled_objects

ROOT = pathlib.Path(__file__).resolve().parents[3]
URDF = ROOT / "data" / "hands" / "robotiq_2f85.urdf"
MM = 1e-3

# The published linkage, restated so that the URDF is checked against it and not against itself
# (ROS-Industrial's 2F-85 description; sources in data/generate_robotiq_2f85.py), in one finger's
# plane (out from the centre, up from the mounting face): outer knuckle joint (30.6011, 54.904),
# outer finger (31.5, -4.1) from it, inner finger joint (6.1, 47.1) from that, pad centre
# (-22.0203447, 32.42) from the inner finger joint; pad 6.35 mm thick; the driving joint 0..0.8.
K = np.array([30.6011, 54.904]) * MM
TO_INNER = np.array([31.5 + 6.1, -4.1 + 47.1]) * MM
PAD = np.array([-22.0203447, 32.42]) * MM
PAD_THICKNESS = 6.35 * MM
STROKE = 85 * MM       # Robotiq's published stroke


def load_generator():
    spec = importlib.util.spec_from_file_location("generate_robotiq_2f85", ROOT / "data" / "generate_robotiq_2f85.py")
    gen = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(gen)
    return gen


@pytest.fixture(scope="module")
def hand():
    return matgrasp.load_hand("robotiq_2f85")


def expected_pad(q):
    """The right pad's centre (out, up) at driving angle q: the outer link turns by q (up and
    in), the inner finger back by q, so the pad keeps its offset."""
    c, s = math.cos(q), math.sin(q)
    inner = K + np.array([c * TO_INNER[0] - s * TO_INNER[1], s * TO_INNER[0] + c * TO_INNER[1]])
    return inner + PAD


def test_bundled_file_is_the_generators_output(tmp_path):
    gen = load_generator()
    out = gen.write(tmp_path / "robotiq_2f85.urdf")
    assert pathlib.Path(out).read_bytes() == URDF.read_bytes()
    assert gen.build() == gen.build()


def test_one_dof_and_the_published_range(hand):
    assert "robotiq_2f85" in matgrasp.bundled_hands()
    assert hand.name == "robotiq_2f85"
    assert hand.dof_names == ["finger_joint"]
    np.testing.assert_allclose(hand.lower_limits, [0.0], atol=1e-12)
    np.testing.assert_allclose(hand.upper_limits, [0.8], atol=1e-12)


@pytest.mark.parametrize("q", [0.0, 0.2, 0.4, 0.6, 0.8])
def test_pads_follow_the_linkage_and_stay_parallel(hand, q):
    out, up = expected_pad(q)
    R = hand.frame_pose("right_pad", [q])
    L = hand.frame_pose("left_pad", [q])
    np.testing.assert_allclose(R[:3, 3], [out, 0.0, up], atol=1e-9)
    np.testing.assert_allclose(L[:3, 3], [-out, 0.0, up], atol=1e-9)   # mirrored
    # the four-bar keeps the pads parallel: the right pad's frame is the hand's, the left one's
    # the same turned half a turn about the approach
    np.testing.assert_allclose(R[:3, :3], np.eye(3), atol=1e-9)
    np.testing.assert_allclose(L[:3, :3], np.diag([-1.0, -1.0, 1.0]), atol=1e-9)


def test_stroke_and_rise(hand):
    def gap(q):
        return hand.frame_pose("right_pad", [q])[0, 3] - hand.frame_pose("left_pad", [q])[0, 3] - PAD_THICKNESS
    # the linkage's numbers give 86.0 mm open; Robotiq quotes an 85 mm stroke
    assert gap(0.0) == pytest.approx(2 * (expected_pad(0.0)[0] - PAD_THICKNESS / 2), abs=1e-9)
    assert abs(gap(0.0) - STROKE) < 1.5 * MM
    assert gap(0.8) == pytest.approx(1.5 * MM, abs=0.1 * MM)          # closed: 1.5 mm apart
    rise = hand.frame_pose("right_pad", [0.8])[2, 3] - hand.frame_pose("right_pad", [0.0])[2, 3]
    assert rise == pytest.approx(13.9 * MM, abs=0.1 * MM)
    gcp = hand.frame_pose("gcp", [0.0])
    np.testing.assert_allclose(gcp[:3, 3], [0.0, 0.0, expected_pad(0.0)[1]], atol=1e-9)


def test_flat_pads_need_patch_contacts_for_force_closure():
    # the bundled box (10 x 6 x 4 cm): with one point contact per flat pad nothing is force
    # closure (two points cannot resist a turn about the line between them); with a 3 x 3
    # patch per pad (a gripper's default) every grasp that closes on two faces is (measured: 32
    # of 32, 0 of 32)
    mesh = matgrasp.load_mesh(bundled_objects()["box"])
    point = matgrasp.plan_grasps(mesh, hand="robotiq_2f85", samples=5000, max_seeds=16, seed=0, patch_grid=0)
    patch = matgrasp.plan_grasps(mesh, hand="robotiq_2f85", samples=5000, max_seeds=16, seed=0)
    assert patch.info["parameters"]["patch_grid"] == 3
    assert len(point) == len(patch) >= 20
    assert point.force_closure.sum() == 0
    assert patch.force_closure.mean() >= 0.9
    g = patch.best(1)[0]
    q = patch.joint_values[g, 0]
    assert 0 < q < 0.8          # closed on the box, not to the end of the range
