"""The floating-hand rig: a planned force-closure grasp lifts the box and survives the shake; the
same grasp at thin air holds nothing; the hand MJCF follows the URDF (mimic joints, frames)."""

import numpy as np
import pytest

pytest.importorskip("mujoco", reason="the sim extra (mujoco) is not installed")
import matgrasp.sim  # noqa: E402,F401  the project's own module: imported plainly, never skipped

import matgrasp
from matgrasp.resources import bundled_objects, data_dir
from matgrasp.sim import FloatingHandRig, sim_object
from matgrasp.sim._mujoco import mujoco
from matgrasp.sim.urdf_mjcf import read_urdf


@pytest.fixture(scope="module")
def box_rig():
    mesh = matgrasp.load_mesh(bundled_objects()["box"])
    gs = matgrasp.plan_grasps(mesh, hand="armar3_right", seed=0)
    return FloatingHandRig(sim_object(mesh, "box")), gs


def test_best_box_grasp_lifts_and_survives_shake(box_rig):
    rig, gs = box_rig
    g = gs.best(1)[0]
    r = rig.trial(gs.poses[g], gs.joint_values[g])
    assert r.held and r.reason == "held"
    assert 0.08 <= r.rise <= 0.105           # lifted 0.10 m with the hand (soft contacts sag < 5 mm)
    assert r.slip < 0.01
    assert "thumb" in r.fingers_in_contact and len(r.fingers_in_contact) >= 2
    assert r.shake_held and r.shake_slip < 0.02


def test_grasp_at_thin_air_fails(box_rig):
    rig, gs = box_rig
    g = gs.best(1)[0]
    pose = gs.poses[g].copy()
    pose[:3, 3] += [0.3, 0.0, 0.0]           # the same grasp 0.3 m beside the box
    r = rig.trial(pose, gs.joint_values[g])
    assert not r.held and r.reason == "no_contact"
    assert r.rise < -0.5                     # the box fell freely once gravity came on
    assert r.fingers_in_contact == () and r.shake_held is None


def test_best_box_grasp_passes_the_six_force_test(box_rig):
    rig, gs = box_rig
    g = gs.best(1)[0]
    r = rig.force_test(gs.poses[g], gs.joint_values[g])
    assert r.held() and len(r.moved) == len(r.turned) == 6
    assert max(r.moved) < 0.01               # 1 m g for 2 s moves a held box by millimetres (soft contacts)
    assert "thumb" in r.fingers_in_contact


def test_six_force_test_at_thin_air_pushes_the_object_freely(box_rig):
    rig, gs = box_rig
    g = gs.best(1)[0]
    pose = gs.poses[g].copy()
    pose[:3, 3] += [0.3, 0.3, 0.3]           # off every axis the box is pushed along
    r = rig.force_test(pose, gs.joint_values[g], force_per_kg=10.0, force_time=2.0)
    assert not r.held() and r.fingers_in_contact == ()
    # free body, no gravity: 10 N/kg at the centre of mass for 2 s moves it a t^2 / 2 = 20 m
    np.testing.assert_allclose(r.moved, 20.0, rtol=0.01)
    assert max(r.turned) < 1.0               # a force through the centre of mass turns nothing


def test_trial_rejects_bad_input(box_rig):
    rig, gs = box_rig
    with pytest.raises(ValueError, match="grasp_pose"):
        rig.trial(np.eye(3), gs.joint_values[0])
    with pytest.raises(ValueError, match="joint_values"):
        rig.trial(np.eye(4), np.zeros(3))


def test_closing_from_a_pregrasp_starts_each_finger_that_far_short(box_rig):
    # DexGraspBench's pregrasp_qpos: every finger DoF open_by short of its planned value, never
    # past open (0); palm_flexion, not a finger, at its planned value
    rig, gs = box_rig
    g = gs.best(1)[0]
    q = gs.joint_values[g]
    seen = {}
    r = rig.trial(gs.poses[g], q, open_by=0.2, on_stage=lambda s: seen.setdefault(s, rig.data.qpos[rig._dof_qadr].copy()))
    fingers = np.array([d != "palm_flexion" for d in rig.dofs])
    np.testing.assert_allclose(seen["grasp"][fingers], np.maximum(q[fingers] - 0.2, 0.0), atol=1e-12)
    np.testing.assert_allclose(seen["grasp"][~fingers], q[~fingers], atol=1e-12)
    assert r.held and r.closing_shift < 0.01   # the best box grasp holds from there as from open
    with pytest.raises(ValueError, match="open_by"):
        rig.trial(gs.poses[g], q, open_by=-0.1)


def test_mimic_joints_follow_their_master(box_rig):
    rig, _ = box_rig
    m, d = rig.model, rig.data
    mujoco.mj_resetData(m, d)
    m.opt.gravity[:] = 0
    d.qpos[rig._obj_qadr:rig._obj_qadr + 3] = [1.0, 0, 0]            # object out of the way
    d.ctrl[rig.dofs.index("ring_j0")] = 0.5
    for _ in range(1000):
        mujoco.mj_step(m, d)
    q = lambda n: d.qpos[m.jnt_qposadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, n)]]
    assert abs(q("ring_j0") - 0.5) < 0.02                              # kp 10 N m/rad, no load
    assert abs(q("ring_j1") - 2 * q("ring_j0")) < 0.01                 # URDF: multiplier 2
    assert abs(q("pinky_j0") - q("ring_j0")) < 0.01                    # multiplier 1
    assert abs(q("pinky_j1") - 2 * q("ring_j0")) < 0.01


def test_mjcf_frames_match_the_hand_model(box_rig):
    rig, _ = box_rig
    hand = matgrasp.load_hand("armar3_right")
    assert rig.dofs == list(hand.dof_names)        # trial() takes GraspSet.joint_values as they are
    m, d = rig.model, rig.data
    mujoco.mj_resetData(m, d)
    dofs = np.array([0.3, 0.4, 0.5, 0.6, 0.7, 0.2, 0.9, 0.3])
    for name, v in zip(hand.dof_names, dofs):
        d.qpos[m.jnt_qposadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, name)]] = v
    urdf = read_urdf(data_dir() / "hands" / "armar3_right.urdf")
    for j in urdf.joints:                                              # mimic joints by their rule
        if j.mimic:
            master = d.qpos[m.jnt_qposadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, j.mimic)]]
            d.qpos[m.jnt_qposadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, j.name)]] = j.offset + j.multiplier * master
    mujoco.mj_kinematics(m, d)
    base = rig.hand_pose()
    for frame in ("index_tip", "thumb_tip", "pinky_tip", "gcp"):
        b = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, frame)
        T = np.eye(4)
        T[:3, :3] = d.xmat[b].reshape(3, 3)
        T[:3, 3] = d.xpos[b]
        np.testing.assert_allclose(np.linalg.solve(base, T), hand.frame_pose(frame, dofs), atol=1e-6)


def test_hand_parts_by_the_tree():
    from matgrasp.sim.floating_hand import _hand_urdf
    from matgrasp.sim.hand_mjcf import finger_of, hand_parts
    hands = data_dir() / "hands"
    armar = hand_parts(read_urdf(hands / "armar3_right.urdf"))
    assert {"thumb", "index", "middle", "ring", "pinky", "palm"} == set(armar.values())
    # the tree gives ARMAR-IIIb's parts as its link names do: finger_plate, which palm_flexion
    # turns and the four fingers leave, is the palm; each finger is labelled by its name
    assert armar == {link: finger_of(link) for link in armar}
    # hands without finger names: one part per branch of the tree that moves, named by its first link
    allegro = hand_parts(_hand_urdf("allegro_right")[0])   # as the rig simulates it: abductions held
    assert set(allegro.values()) == {"palm", "link_0", "link_4", "link_8", "link_12"}
    assert allegro["link_3_tip"] == allegro["link_0"] == "link_0" and allegro["link_15_tip"] == "link_12"
    barrett = hand_parts(read_urdf(hands / "barrett_bh8_282.urdf"))
    assert set(barrett.values()) == {"palm", "f1_knuckle", "f2_knuckle", "f3_knuckle"}
    assert barrett["f3_distal"] == "f3_knuckle" and barrett["hand_base"] == "palm" and barrett["gcp"] == "palm"
    gripper = hand_parts(read_urdf(hands / "robotiq_2f85.urdf"))
    assert gripper["left_pad"] == gripper["left_inner_finger"] == "left_outer_knuckle"
    assert gripper["right_inner_finger"] == "right_outer_knuckle"
    assert set(gripper.values()) == {"palm", "left_outer_knuckle", "right_outer_knuckle"}


@pytest.mark.parametrize("hand", ["parallel_jaw", "robotiq_2f85"])
def test_two_finger_grippers_lift_the_box(hand):
    # both jaws touching are two parts (a hand without finger names used to count as the palm
    # alone and never hold), and the sliding jaw presses as a 5 cm finger would (with the
    # per-radian gains per metre, it pressed 0.2 N and dropped every grasp)
    mesh = matgrasp.load_mesh(bundled_objects()["box"])
    gs = matgrasp.plan_grasps(mesh, hand=hand, seed=0, max_seeds=16, samples=5000, patch_grid=3)
    rig = FloatingHandRig(sim_object(mesh, "box"), hand=hand)
    g = gs.best(1)[0]
    r = rig.trial(gs.poses[g], gs.joint_values[g])
    assert r.held and len(r.fingers_in_contact) == 2 and "palm" not in r.fingers_in_contact
    assert r.slip < 0.01


def test_a_hand_with_a_hand_file_is_simulated_as_rewritten():
    # allegro_right.urdf keeps the Allegro description's conventions; the rig simulates it as
    # load_hand rewrites it (held joints fixed), so its DoFs are the planner's 11 flexion joints
    mesh = matgrasp.load_mesh(bundled_objects()["bottle"])
    gs = matgrasp.plan_grasps(mesh, hand="allegro_right", seed=0, max_seeds=8, samples=5000)
    rig = FloatingHandRig(sim_object(mesh, "bottle"), hand="allegro_right")
    assert rig.dofs == list(gs.dof_names) and len(rig.dofs) == 11
    g = gs.best(1)[0]
    r = rig.trial(gs.poses[g], gs.joint_values[g])
    assert r.held and len(r.fingers_in_contact) >= 2


def test_the_hand_files_max_effort_bounds_every_finger_actuator():
    # without the key the rig's default clip (PhysicsSettings.hand_max_torque, 2 N m); with it
    # the hand file's, so a hand presses as hard as its published figures allow, no harder
    import tomllib
    from matgrasp.planning.hand import hand_description, load_hand
    from matgrasp.sim import PhysicsSettings
    mesh = matgrasp.load_mesh(bundled_objects()["bottle"])
    obj = sim_object(mesh, "bottle")
    default = FloatingHandRig(obj, hand="allegro_right")
    np.testing.assert_array_equal(default.model.actuator_forcerange[:, 1], PhysicsSettings().hand_max_torque)
    cfg = tomllib.loads((data_dir() / "hands" / "allegro_right.toml").read_text())
    hand = load_hand(data_dir() / "hands" / "allegro_right.urdf", config=dict(cfg, max_effort=0.7))
    assert hand_description(hand).max_effort == 0.7
    rig = FloatingHandRig(obj, hand=hand)
    assert rig.dofs == default.dofs
    np.testing.assert_array_equal(rig.model.actuator_forcerange, np.tile([-0.7, 0.7], (len(rig.dofs), 1)))



def test_closed_contacts_lie_on_the_box_and_push_into_it(box_rig):
    # The box is [-5, 5] x [-3, 3] x [0, 4] cm: every contact MuJoCo reports after the squeeze
    # is on its surface (soft contacts: within the few millimetres the squeeze presses in, and
    # MuJoCo puts the point midway through the overlap) and pushes into it: on a convex body
    # an inward normal at a surface point (a face's, or one between two faces on an edge)
    # points toward the centre, n . (c - p) > 0.
    rig, gs = box_rig
    g = gs.best(1)[0]
    points, normals = rig.closed_contacts(gs.poses[g], gs.joint_values[g])
    assert len(points) >= 3 and points.shape == normals.shape
    lo, hi = np.array([-0.05, -0.03, 0.0]), np.array([0.05, 0.03, 0.04])
    depth = np.minimum(points - lo, hi - points).min(axis=1)   # inward distance to the nearest face
    assert np.all(np.abs(depth) < 0.003)
    assert np.allclose(np.linalg.norm(normals, axis=1), 1.0, atol=1e-9)
    assert np.all(np.einsum("ij,ij->i", normals, (lo + hi) / 2 - points) > 0.01)   # the box is >= 2 cm thick
    far = gs.poses[g].copy()
    far[:3, 3] += [0.3, 0.0, 0.0]
    assert rig.closed_contacts(far, gs.joint_values[g])[0].shape == (0, 3)   # thin air: none
