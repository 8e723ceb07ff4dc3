"""Hand models through Python: bundled URDFs, forward kinematics against
the ARMAR-IIIb numbers of docs/armar3-hand.md, mimic coupling, and clear load errors."""

from pathlib import Path

import numpy as np
import pytest

import matgrasp
from matgrasp import HandModel, load_hand
from matgrasp.resources import bundled_objects

MM = 1e-3

# Zero-pose joint positions in the hand base frame (mm), from the facts file's hand table.
ZERO_POSE = {
    "palm_flexion": (-8.7, -13.5, 65.25),
    "thumb_j0": (-48.9, 0, 65.25),
    "thumb_j1": (-48.9 - 40.2, 0, 65.25),
    "index_j0": (-8.7, -13.5, 105.45),
    "index_j1": (-8.7, -13.5, 145.65),
    "middle_j0": (-8.7, 13.5, 105.65),
    "middle_j1": (-8.7, 13.5, 145.85),
    "ring_j0": (-8.7, 37.5, 105.65),
    "ring_j1": (-8.7, 37.5, 145.85),
    "pinky_j0": (-8.7, 59.5, 105.65),
    "pinky_j1": (-8.7, 59.5, 145.85),
}


@pytest.fixture(scope="module")
def armar() -> HandModel:
    return load_hand("armar3_right")


def dofs(hand, **values):
    q = hand.open_preshape()
    for name, v in values.items():
        q[hand.dof_names.index(name)] = v
    return q


def test_bundled_hands_ship_inside_the_package():
    assert {"armar3_right", "parallel_jaw"} <= set(matgrasp.bundled_hands())
    for name in ("armar3_right", "parallel_jaw"):
        path = Path(matgrasp.planning.hand.HANDS_DIR) / f"{name}.urdf"
        assert path.is_file()
        assert Path(path).resolve().is_relative_to(Path(matgrasp.__file__).resolve().parent)
        assert load_hand(path).num_dofs == load_hand(name).num_dofs


def test_armar_has_the_real_hands_8_dofs(armar):
    assert armar.num_dofs == 8
    assert armar.dof_names == ["palm_flexion", "thumb_j0", "thumb_j1", "index_j0", "index_j1",
                               "middle_j0", "middle_j1", "ring_j0"]
    np.testing.assert_allclose(armar.lower_limits, [-np.pi / 2] + [0.0] * 7, atol=1e-12)
    np.testing.assert_allclose(armar.upper_limits, [np.pi / 2] * 7 + [np.pi / 4], atol=1e-12)
    np.testing.assert_array_equal(armar.open_preshape(), np.zeros(8))
    np.testing.assert_array_equal(armar.close_direction(), np.ones(8))


def test_armar_zero_pose_matches_the_facts(armar):
    poses = armar.link_poses()
    assert poses.shape == (armar.num_links, 4, 4) and poses.dtype == np.float64
    for joint, expected in ZERO_POSE.items():
        j = armar.joints[armar.joint_index(joint)]
        np.testing.assert_allclose(poses[j.child_link][:3, 3], np.array(expected) * MM, atol=1e-6,
                                   err_msg=joint)
        np.testing.assert_allclose(poses[j.child_link][:3, :3], np.eye(3), atol=1e-12, err_msg=joint)


def test_open_index_fingertip_is_204mm_from_the_wrist(armar):
    tip = armar.frame_pose("index_tip")[:3, 3]
    assert abs(np.linalg.norm(tip) - 0.204) < 0.002


def test_tcp_and_gcp(armar):
    tcp = armar.frame_pose("tcp", armar.open_preshape())
    expected = np.eye(4)
    expected[2, 3] = 0.130
    np.testing.assert_allclose(tcp, expected, atol=1e-12)
    gcp = armar.frame_pose("gcp")
    np.testing.assert_allclose(gcp[:3, 3], [-0.040, 0.020, 0.090], atol=1e-12)
    np.testing.assert_allclose(gcp[:3, 2], [-np.sqrt(0.5), 0, np.sqrt(0.5)], atol=1e-9)
    assert armar.gcp_link == armar.link_index("gcp") and armar.tcp_link == armar.link_index("tcp")


def test_ring_and_pinky_follow_one_dof(armar):
    a = 0.3
    q = armar.joint_positions(dofs(armar, ring_j0=a))
    expected = {"ring_j0": a, "ring_j1": 2 * a, "pinky_j0": a, "pinky_j1": 2 * a, "index_j0": 0.0}
    for name, v in expected.items():
        assert q[armar.joint_index(name)] == pytest.approx(v, abs=1e-15)
    # Closed form: about -y, angle t takes (0, 0, L) to (-L sin t, 0, L cos t); the distal turns 3a.
    tip = armar.frame_pose("pinky_tip", dofs(armar, ring_j0=a))[:3, 3]
    want = np.array([-8.7 - 40.2 * np.sin(a) - 43.8 * np.sin(3 * a), 59.5,
                     105.65 + 40.2 * np.cos(a) + 43.8 * np.cos(3 * a)]) * MM
    np.testing.assert_allclose(tip, want, atol=1e-9)


def test_fingers_close_toward_the_palm_side(armar):
    tip = armar.frame_pose("index_tip", dofs(armar, index_j0=np.pi / 2))[:3, 3]
    np.testing.assert_allclose(tip, np.array([-8.7 - 40.2 - 58.8, -13.5, 105.45]) * MM, atol=1e-9)


def test_collision_shapes(armar):
    shapes = armar.collision_shapes
    assert len(shapes) == 12
    assert all(s.type == matgrasp._core.ShapeType.box for s in shapes)
    palm = next(s for s in shapes if armar.link_names[s.link] == "palm")
    np.testing.assert_allclose(palm.size, [0.073, 0.092, 0.046])
    poses = armar.shape_poses()
    assert poses.shape == (12, 4, 4)
    # The open index's distal box ends at its fingertip (z = 204.45 mm).
    i = next(k for k, s in enumerate(shapes) if armar.link_names[s.link] == "index_distal")
    assert poses[i][2, 3] + shapes[i].size[2] / 2 == pytest.approx(0.20445, abs=1e-12)


def test_parallel_jaw_has_one_dof():
    jaw = load_hand("parallel_jaw")
    assert jaw.num_dofs == 1 and jaw.dof_names == ["finger_left"]
    poses = jaw.link_poses([0.04])
    assert poses[jaw.link_index("finger_left")][0, 3] == pytest.approx(0.005)
    assert poses[jaw.link_index("finger_right")][0, 3] == pytest.approx(-0.005)
    assert jaw.has_frame("gcp")


# --- load errors: each bad URDF is written to a temporary file -------------------------------

GCP = '<link name="gcp"/><joint name="g" type="fixed"><parent link="base"/><child link="gcp"/></joint>'


def revolute(name, parent, child, extra=""):
    return (f'<link name="{child}"/><joint name="{name}" type="revolute"><parent link="{parent}"/>'
            f'<child link="{child}"/><axis xyz="0 1 0"/>'
            f'<limit lower="0" upper="1" effort="1" velocity="1"/>{extra}</joint>')


def urdf(body, gcp=True):
    return f'<?xml version="1.0"?><robot name="t"><link name="base"/>{GCP if gcp else ""}{body}</robot>'


@pytest.mark.parametrize("tag, text, message", [
    ("badxml", "<robot name='x'><link name='a'></robot>", "not well-formed XML"),
    ("notrobot", "<?xml version='1.0'?><hand/>", "no <robot> element"),
    ("mesh", urdf('<link name="finger"><collision><geometry><mesh filename="finger.stl"/></geometry>'
                  '</collision></link>' + revolute("j", "base", "l")
                  + '<joint name="f" type="fixed"><parent link="l"/><child link="finger"/></joint>'),
     "link 'finger': collision mesh file '"),  # meshes load; this one is not there
    ("noactuated", urdf('<link name="a"/><joint name="f" type="fixed"><parent link="base"/>'
                        '<child link="a"/></joint>'), "no actuated joint"),
    ("loop", urdf(revolute("j0", "base", "l0") + revolute("j1", "l0", "l1", '<mimic joint="j2"/>')
                  + revolute("j2", "l1", "l2", '<mimic joint="j1"/>')), "<mimic> loop"),
    ("missing", urdf(revolute("j0", "base", "l0") + revolute("j1", "l0", "l1", '<mimic joint="gone"/>')),
     "'j1' mimics 'gone', which does not exist"),
    ("nogcp", urdf(revolute("j0", "base", "l0"), gcp=False), "no 'gcp' link"),
    # collision geometry urdfdom cannot read: it drops the element with a log line, and the link
    # would load with no shape (plans passing through that finger)
    ("box2", urdf(revolute("j", "base", "l") + '<link name="f"><collision><geometry><box size="0.01 0.02"/>'
                  '</geometry></collision></link><joint name="x" type="fixed"><parent link="l"/><child link="f"/></joint>'),
     "link 'f': collision <box> needs size=\"x y z\" (three numbers)"),
    ("cyl", urdf(revolute("j", "base", "l") + '<link name="f"><collision><geometry><cylinder radius="0.01"/>'
                 '</geometry></collision></link><joint name="x" type="fixed"><parent link="l"/><child link="f"/></joint>'),
     "link 'f': collision <cylinder> needs a radius and a length"),
    ("capsule", urdf(revolute("j", "base", "l") + '<link name="f"><collision><geometry><capsule radius="0.01" '
                     'length="0.05"/></geometry></collision></link><joint name="x" type="fixed"><parent link="l"/>'
                     '<child link="f"/></joint>'),
     "link 'f': unsupported collision geometry <capsule> (box, cylinder, sphere or mesh)"),
    ("scale1", urdf(revolute("j", "base", "l") + '<link name="f"><collision><geometry><mesh filename="f.obj" '
                    'scale="0.001"/></geometry></collision></link><joint name="x" type="fixed"><parent link="l"/>'
                    '<child link="f"/></joint>'),
     "link 'f': collision <mesh> scale must be three numbers"),
    # a hand that would load and never close (a mimic whose limits contradict its leader's
    # closing is not that: test_the_official_2f85_mimic_limits_are_ignored_as_ros_ignores_them)
    ("minusq", urdf('<link name="l"/><joint name="j" type="revolute"><parent link="base"/><child link="l"/>'
                    '<axis xyz="0 1 0"/><limit lower="-1" upper="0" effort="1" velocity="1"/></joint>'),
     "no DoF can close: q = 0 is open and +q closes"),
    ("nogeom", urdf(revolute("j", "base", "l") + '<link name="f"><collision><origin xyz="0 0 0"/></collision>'
                    '</link><joint name="x" type="fixed"><parent link="l"/><child link="f"/></joint>'),
     "link 'f': collision without <geometry>"),
])
def test_bad_urdfs_raise_clear_errors(tmp_path, tag, text, message):
    path = tmp_path / f"{tag}.urdf"
    path.write_text(text)
    with pytest.raises(ValueError) as err:
        load_hand(path)
    assert message in str(err.value)
    assert str(path) in str(err.value)


def test_unknown_names_and_bad_arguments(armar, tmp_path):
    with pytest.raises(ValueError, match="armar3_right"):
        load_hand("no_such_hand")
    with pytest.raises(ValueError, match="no such URDF file"):
        load_hand(tmp_path / "absent.urdf")
    with pytest.raises(ValueError, match="expected 8 DoF values, got 3"):
        armar.link_poses([0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="finite"):
        armar.link_poses([np.nan] * 8)
    with pytest.raises(ValueError, match="no frame"):
        armar.frame_pose("wrist")
    with pytest.raises(ValueError):
        load_hand(42)


def test_the_name_a_grasp_set_records_loads_the_same_hand():
    for name in matgrasp.bundled_hands():
        hand = matgrasp.load_hand(name)
        back = matgrasp.load_hand(hand.name)       # what GraspSet.info["hand"]["name"] holds
        assert back.source == hand.source and back.dof_names == hand.dof_names
    with pytest.raises(ValueError):
        matgrasp.load_hand("no_such_hand")


def test_patch_contacts_let_a_parallel_jaw_hold_a_box():
    # Each flat jaw touching a box face is one point contact without patches (no force closure
    # can come of two points); a 3 x 3 patch per touching pad resists torques about the
    # squeeze axis, so jaw grasps across the box close. Patches are a gripper's default; the
    # record names the n used, and the same set comes of asking for 3.
    from matgrasp.cli import build_parser
    box = bundled_objects()["box"]
    point = matgrasp.plan_grasps(box, hand="parallel_jaw", max_seeds=16, samples=5000, patch_grid=0)
    patch = matgrasp.plan_grasps(box, hand="parallel_jaw", max_seeds=16, samples=5000)
    assert point.force_closure.sum() == 0 and patch.force_closure.sum() >= 10
    assert patch.info["parameters"]["patch_grid"] == 3 and point.info["parameters"]["patch_grid"] == 0
    asked = matgrasp.plan_grasps(box, hand="parallel_jaw", max_seeds=16, samples=5000, patch_grid=3)
    assert np.array_equal(asked.epsilon, patch.epsilon) and np.array_equal(asked.poses, patch.poses)
    # a hand with round fingertips keeps point contacts
    assert matgrasp.plan_grasps(box, max_seeds=2, samples=2000).info["parameters"]["patch_grid"] == 0
    assert build_parser().parse_args(["plan", "box.obj", "--patch-grid", "3"]).patch_grid == 3
    assert build_parser().parse_args(["plan", "box.obj"]).patch_grid == -1


def test_a_wider_contact_band_changes_the_contacts_not_the_closing():
    # contact_distance only decides which shapes of the closed hand count as touching: the
    # retract and the closing (bisected to gap_tolerance, 0.1 mm) are the same to the bit, and a
    # 3 mm band finds contacts on at least as many grasps as the 1 mm default.
    box = bundled_objects()["box"]
    narrow = matgrasp.plan_grasps(box, max_seeds=16, samples=5000)
    wide = matgrasp.plan_grasps(box, max_seeds=16, samples=5000, contact_distance=0.003)
    assert np.array_equal(narrow.poses, wide.poses) and np.array_equal(narrow.joint_values, wide.joint_values)
    assert narrow.info["parameters"]["contact_distance"] == 0.001
    assert wide.info["parameters"]["contact_distance"] == 0.003
    touching = lambda gs: np.diff(gs.contact_offsets) >= 2
    assert np.all(touching(wide) | ~touching(narrow)) and wide.contact_points.shape[0] > narrow.contact_points.shape[0]
    with pytest.raises(ValueError, match="contact_distance"):
        matgrasp.plan_grasps(box, max_seeds=1, samples=2000, contact_distance=1e-5)  # under gap_tolerance


@pytest.mark.parametrize("hand_name", ["parallel_jaw", "robotiq_2f85"])
def test_a_gripper_placed_off_centre_centres_on_the_box(hand_name):
    # The box is 60 mm across y. A top grasp whose jaws close along y, its centre 10 mm off the
    # box's middle: one jaw touches first. Without centring that is where closing ends (one
    # face touched); with it the hand moves 10 mm back while the jaws close, both faces touch
    # (the same jaw opening as the grasp placed on the middle, to the trial's 0.1 mm) and the
    # grasp is force closure.
    box = bundled_objects()["box"]
    hand = load_hand(hand_name)
    def grasp(y, **options):
        t = matgrasp.try_grasps(box, hand, (np.array([[0.0, y, 0.03]]), np.array([[0.0, 0.0, -1.0]]),
                                            np.array([[1.0, 0.0, 0.0]])), patch_grid=3, **options)
        return t.poses[0], t.joint_values[0], str(t.status[0]), t.contacts(0)[0]
    middle, q_middle, status_middle, _ = grasp(0.0)
    pose, q, status, points = grasp(0.01)
    stopped, q_stopped, _, stopped_points = grasp(0.01, centre_on_object=False)
    assert status_middle == status == "force_closure"
    assert np.ptp(stopped_points[:, 1]) < 1e-6                   # one face (y = -30 mm) only
    assert abs(stopped[1, 3] - 0.01 - middle[1, 3]) < 1e-9       # the hand where it was placed
    assert abs(pose[1, 3] - middle[1, 3]) < 2e-4                 # moved back onto the middle
    assert abs(q[0] - q_middle[0]) * hand_lever(hand_name) < 2e-4
    assert points[:, 1].min() < -0.0299 and points[:, 1].max() > 0.0299   # both faces


def hand_lever(name):
    """Metres of jaw travel per unit of the DoF, near closed: 1 for the sliding jaw, the four-bar's
    ~57 mm arm for the 2F-85-sized gripper (an upper bound: the test's tolerance stays loose)."""
    return 1.0 if name == "parallel_jaw" else 0.06
