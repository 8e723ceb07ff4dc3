"""The floating-hand rig on hands written as published URDFs are: a root link with an
<inertial>, a root link named "world", collision meshes in formats MuJoCo does not read (DAE,
PLY), links named as the LEAP hand's (pip, dip, fingertip beside thumb_*). Each hand is written
here under tmp_path: a small two-finger hand in its own conventions (fingers closing with -q)
plus a hand file, or a LEAP-style hand in matgrasp's."""

import struct

import numpy as np
import pytest

pytest.importorskip("mujoco", reason="the sim extra (mujoco) is not installed")
import matgrasp.sim  # noqa: E402,F401  the project's own module: imported plainly, never skipped

import matgrasp
from matgrasp.resources import bundled_objects
from matgrasp.sim import FloatingHandRig, sim_object
from matgrasp.sim._mujoco import mujoco
from matgrasp.sim.hand_mjcf import hand_parts
from matgrasp.sim.urdf_mjcf import read_urdf
from mesh_files import write_dae

BOX = '<box size="0.01 0.02 0.06"/>'
ROOT_INERTIAL = ('<inertial><origin xyz="0 0 0.005"/><mass value="0.5"/>'
                 '<inertia ixx="1e-3" ixy="0" ixz="0" iyy="1e-3" iyz="0" izz="1e-3"/></inertial>')
F2_INERTIAL = ('<inertial><origin xyz="0 0 0.03"/><mass value="0.02"/>'
               '<inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="1e-6"/></inertial>')


def two_finger_urdf(root="base", root_extra="", f1_geom=BOX, f2_extra=""):
    """A 10 x 5 x 2 cm palm and two 1 x 2 x 6 cm fingers 8 cm apart, closing with -q (f1) and
    +q (f2) about y, as a published description might write them."""
    return f"""<?xml version="1.0"?>
<robot name="two_finger">
  <link name="{root}"><collision><geometry><box size="0.1 0.05 0.02"/></geometry></collision>{root_extra}</link>
  <link name="f1"><collision><origin xyz="0 0 0.03"/><geometry>{f1_geom}</geometry></collision></link>
  <joint name="j1" type="revolute"><parent link="{root}"/><child link="f1"/><origin xyz="0.04 0 0.01"/>
    <axis xyz="0 1 0"/><limit lower="-1" upper="0.1" effort="1" velocity="1"/></joint>
  <link name="f2"><collision><origin xyz="0 0 0.03"/><geometry>{BOX}</geometry></collision>{f2_extra}</link>
  <joint name="j2" type="revolute"><parent link="{root}"/><child link="f2"/><origin xyz="-0.04 0 0.01"/>
    <axis xyz="0 1 0"/><limit lower="-0.1" upper="1" effort="1" velocity="1"/></joint>
</robot>
"""


def write_hand(folder, urdf, root="base"):
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "hand.urdf").write_text(urdf)
    (folder / "hand.toml").write_text(f'[grasp_frame]\nlink = "{root}"\nxyz = [0, 0, 0.06]\n')
    return matgrasp.load_hand(folder / "hand.urdf", config=folder / "hand.toml")


@pytest.fixture(scope="module")
def box_object():
    return sim_object(matgrasp.load_mesh(bundled_objects()["box"]), "box")


def body_pose(m, d, body):
    t = np.eye(4)
    t[:3, :3], t[:3, 3] = d.xmat[body].reshape(3, 3), d.xpos[body]
    return t


def set_dofs(rig, q):
    m, d = rig.model, rig.data
    mujoco.mj_resetData(m, d)
    d.qpos[rig._dof_qadr] = q
    mujoco.mj_kinematics(m, d)


def test_a_root_inertial_leaves_the_rig_as_without_it(tmp_path, box_object):
    # MuJoCo takes one <inertial> per body, and the rig gives its mocap-welded base its own
    # 0.3 kg: before, a root <inertial> made two ("unique element 'inertial' found 2 times").
    # The root's is replaced, so the rig is the one built without it; other links keep theirs.
    plain = FloatingHandRig(box_object, hand=write_hand(tmp_path / "plain", two_finger_urdf(f2_extra=F2_INERTIAL)))
    rig = FloatingHandRig(box_object, hand=write_hand(tmp_path / "inertial", two_finger_urdf(
        root_extra=ROOT_INERTIAL, f2_extra=F2_INERTIAL)))
    assert rig.xml == plain.xml
    m = rig.model
    assert m.body_mass[rig._hand_body] == pytest.approx(0.3, abs=1e-12)
    np.testing.assert_allclose(m.body_ipos[rig._hand_body], [0, 0, 0.03], atol=1e-12)
    f2 = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, "f2")
    assert m.body_mass[f2] == pytest.approx(0.02, abs=1e-12)            # the URDF's, not the box's volume


def test_a_root_link_named_world_is_the_free_hand_base(tmp_path, box_object):
    # MuJoCo's world body is "world": before, "repeated name 'world' in body". The link's body
    # is renamed; it is the free, welded hand base, counted as the palm, and the fingers sit
    # where the planner's HandModel puts them.
    hand = write_hand(tmp_path / "world", two_finger_urdf(root="world"), root="world")
    rig = FloatingHandRig(box_object, hand=hand)
    m = rig.model
    base = rig._hand_body
    assert mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_BODY, base) == "world_link"
    assert m.body_parentid[base] == 0 and m.jnt_type[m.body_jntadr[base]] == mujoco.mjtJoint.mjJNT_FREE
    assert m.body_geomnum[0] == 0                                      # no hand geometry on MuJoCo's world
    assert m.body_geomnum[base] == 1 and rig._body_finger[base] == "palm"
    assert m.eq_obj2id[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_EQUALITY, "hand_weld")] == base
    names = list(hand.link_names)
    for q in ([0.0, 0.0], [0.3, 0.7], [0.9, 0.1]):
        set_dofs(rig, q)
        planner = hand.link_poses(np.array(q))
        for link in ("f1", "f2"):
            b = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, link)
            sim = np.linalg.solve(body_pose(m, rig.data, base), body_pose(m, rig.data, b))
            np.testing.assert_allclose(sim, planner[names.index(link)], atol=1e-9)


def box_mesh(lo, hi):
    v = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])], float)
    f = np.array([[0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5], [0, 4, 5], [0, 5, 1],
                  [2, 3, 7], [2, 7, 6], [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3]])
    return v, f


def write_ply(path, v, f):
    # binary little-endian, as CAD exports write it
    head = (f"ply\nformat binary_little_endian 1.0\nelement vertex {len(v)}\nproperty float x\nproperty float y\n"
            f"property float z\nelement face {len(f)}\nproperty list uchar int vertex_indices\nend_header\n")
    body = b"".join(struct.pack("<3f", *p) for p in v) + b"".join(struct.pack("<B3i", 3, *t) for t in f)
    path.write_bytes(head.encode() + body)


@pytest.mark.parametrize("fmt", ["dae", "ply"])
def test_dae_and_ply_finger_meshes_are_simulated_as_the_planners_hull(tmp_path, box_object, fmt):
    # MuJoCo reads STL, OBJ and MSH only: before, "no decoder found for mesh file". The rig
    # now gives MuJoCo the planner's hull of the mesh. The finger is a 10 x 20 x 60 mm box in
    # millimetres, scaled by the DAE's <unit> (which MuJoCo would not apply) or by the URDF's
    # scale (PLY); the rig's mesh vertices, where MuJoCo puts them, are the planner's hull
    # vertices where the HandModel puts them (MuJoCo keeps mesh vertices as float32 about the
    # mesh's centre of mass: ~1e-9 m at a few centimetres, hence 1e-7).
    v, f = box_mesh((-5, -10, -30), (5, 10, 30))
    folder = tmp_path / fmt
    folder.mkdir()
    if fmt == "dae":
        write_dae(folder / "f1.dae", v, f, meter=0.001)
        geom = '<mesh filename="f1.dae"/>'
    else:
        write_ply(folder / "f1.ply", v, f)
        geom = '<mesh filename="f1.ply" scale="0.001 0.001 0.001"/>'
    hand = write_hand(folder, two_finger_urdf(f1_geom=geom))
    rig = FloatingHandRig(box_object, hand=hand)
    shape = assert_simulated_as_the_planners_hull(rig, hand, "f1", [[0.0, 0.0], [0.6, 0.2]])
    lo, hi = np.asarray(shape.vertices).min(axis=0), np.asarray(shape.vertices).max(axis=0)
    np.testing.assert_allclose(hi - lo, [0.01, 0.02, 0.06], atol=1e-9)     # metres: the unit / scale applied


def assert_simulated_as_the_planners_hull(rig, hand, link, dof_values):
    """The rig's one mesh geom on ``link``, its vertices where MuJoCo puts them, against the
    planner's hull vertices where the HandModel puts them, in the hand base frame; returns the
    planner's shape."""
    m, d = rig.model, rig.data
    (shape,) = [s for s in hand.collision_shapes if s.type.name == "mesh" and hand.links[s.link].name == link]
    body = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, link)
    (g,) = [g for g in range(m.ngeom) if m.geom_bodyid[g] == body and m.geom_type[g] == mujoco.mjtGeom.mjGEOM_MESH]
    k = m.geom_dataid[g]
    local = m.mesh_vert[m.mesh_vertadr[k]:m.mesh_vertadr[k] + m.mesh_vertnum[k]].astype(float)
    names = list(hand.link_names)
    for q in dof_values:
        set_dofs(rig, q)
        sim = local @ d.geom_xmat[g].reshape(3, 3).T + d.geom_xpos[g]
        sim = (np.c_[sim, np.ones(len(sim))] @ np.linalg.inv(body_pose(m, d, rig._hand_body)).T)[:, :3]
        t = hand.link_poses(np.array(q, dtype=float))[names.index(link)] @ shape.local
        planner = np.asarray(shape.vertices) @ t[:3, :3].T + t[:3, 3]
        assert len(sim) == len(planner)
        gap = np.linalg.norm(sim[:, None] - planner[None], axis=2)
        assert gap.min(axis=0).max() < 1e-7 and gap.min(axis=1).max() < 1e-7
    return shape


def test_a_urdf_path_with_a_package_dae_mesh_is_simulated_as_the_planners_hull(tmp_path, box_object):
    # a hand given by its URDF path (matgrasp's conventions), its DAE behind package://, as
    # load_hand resolves it (the URDF's folder, its parent and grandparent)
    urdf = tmp_path / "leap_description" / "urdf" / "leap.urdf"
    (tmp_path / "leap_description" / "meshes").mkdir(parents=True)
    urdf.parent.mkdir()
    v, f = box_mesh((-5, -10, 0), (5, 10, 20))
    write_dae(tmp_path / "leap_description" / "meshes" / "dip.dae", v, f, meter=0.001)
    text = leap_style_urdf().replace(
        '<link name="dip"><collision><origin xyz="0 0 0.01"/><geometry><box size="0.01 0.02 0.02"/></geometry>',
        '<link name="dip"><collision><geometry><mesh filename="package://leap_description/meshes/dip.dae"/></geometry>')
    assert "dip.dae" in text
    urdf.write_text(text)
    rig = FloatingHandRig(box_object, hand=str(urdf))
    assert_simulated_as_the_planners_hull(rig, matgrasp.load_hand(urdf, package_dirs=tmp_path), "dip",
                                          [[0.0, 0.0, 0.0, 0.0, 0.0], [0.5, 0.8, 0.1, 0.2, 0.3]])
    # without a grasp frame load_hand refuses the hand, and MuJoCo cannot read the DAE: a clear error
    frameless = text.replace('<link name="gcp"/>', "").replace(
        '<joint name="gcp_fixed" type="fixed"><parent link="palm_lower"/><child link="gcp"/>'
        '<origin xyz="0 0 0.05"/></joint>', "")
    assert "gcp" not in frameless
    urdf.write_text(frameless)
    with pytest.raises(ValueError, match="MuJoCo cannot read .*dip.dae"):
        FloatingHandRig(box_object, hand=str(urdf))


def leap_style_urdf():
    """LEAP-hand names (numbered joints; mcp_joint, pip, dip, fingertip; pip_4 and thumb_*)
    on two opposed fingers and a short thumb behind the palm that never reaches the object, in
    matgrasp's conventions (+q closes, a gcp link)."""
    seg = '<collision><origin xyz="0 0 0.01"/><geometry><box size="0.01 0.02 0.02"/></geometry></collision>'

    def finger(suffix, mcp_joint, pip_joint, x, axis):
        return f"""
  <link name="mcp_joint{suffix}">{seg}</link>
  <joint name="{mcp_joint}" type="revolute"><parent link="palm_lower"/><child link="mcp_joint{suffix}"/>
    <origin xyz="{x} 0 0.01"/><axis xyz="{axis}"/><limit lower="0" upper="1" effort="1" velocity="1"/></joint>
  <link name="pip{suffix}">{seg}</link>
  <joint name="{pip_joint}" type="revolute"><parent link="mcp_joint{suffix}"/><child link="pip{suffix}"/>
    <origin xyz="0 0 0.02"/><axis xyz="{axis}"/><limit lower="0" upper="1" effort="1" velocity="1"/></joint>
  <link name="dip{suffix}">{seg}</link>
  <joint name="dip{suffix}_fixed" type="fixed"><parent link="pip{suffix}"/><child link="dip{suffix}"/>
    <origin xyz="0 0 0.02"/></joint>
  <link name="fingertip{suffix}"/>
  <joint name="fingertip{suffix}_fixed" type="fixed"><parent link="dip{suffix}"/><child link="fingertip{suffix}"/>
    <origin xyz="0 0 0.02"/></joint>"""

    return f"""<?xml version="1.0"?>
<robot name="leap_style">
  <link name="palm_lower"><collision><geometry><box size="0.1 0.05 0.02"/></geometry></collision></link>
{finger("", "1", "0", 0.04, "0 -1 0")}
{finger("_2", "5", "4", -0.04, "0 1 0")}
  <link name="pip_4"><collision><origin xyz="0 0 -0.01"/><geometry><box size="0.01 0.01 0.02"/></geometry></collision></link>
  <joint name="12" type="revolute"><parent link="palm_lower"/><child link="pip_4"/><origin xyz="0 0.02 -0.01"/>
    <axis xyz="1 0 0"/><limit lower="0" upper="0.5" effort="1" velocity="1"/></joint>
  <link name="thumb_fingertip"><collision><origin xyz="0 0 -0.005"/><geometry><box size="0.01 0.01 0.01"/></geometry></collision></link>
  <joint name="13" type="fixed"><parent link="pip_4"/><child link="thumb_fingertip"/><origin xyz="0 0 -0.02"/></joint>
  <link name="gcp"/>
  <joint name="gcp_fixed" type="fixed"><parent link="palm_lower"/><child link="gcp"/><origin xyz="0 0 0.05"/></joint>
</robot>
"""


def test_leap_style_links_are_hand_parts_by_the_tree(tmp_path):
    # Before, a link named thumb_* made the rig class every link by name, and LEAP's pip, dip
    # and fingertip links (no finger names) all counted as the palm.
    (tmp_path / "leap.urdf").write_text(leap_style_urdf())
    parts = hand_parts(read_urdf(tmp_path / "leap.urdf"))
    assert {parts[n] for n in ("mcp_joint", "pip", "dip", "fingertip")} == {"mcp_joint"}
    assert {parts[n] for n in ("mcp_joint_2", "pip_2", "dip_2", "fingertip_2")} == {"mcp_joint_2"}
    assert parts["pip_4"] == parts["thumb_fingertip"] == "thumb"   # its one finger name labels it
    assert parts["palm_lower"] == parts["gcp"] == "palm"


def test_a_leap_style_pinch_that_lifts_the_bottle_is_held(tmp_path):
    # The two fingers pinch the bottle, the thumb behind the palm touches nothing: with the
    # fingers counted as the palm every such grasp failed ("slipped" or "knocked_away") after
    # lifting the bottle 0.10 m with it barely moving in the hand.
    (tmp_path / "leap.urdf").write_text(leap_style_urdf())
    mesh = matgrasp.load_mesh(bundled_objects()["bottle"])
    gs = matgrasp.plan_grasps(mesh, hand=str(tmp_path / "leap.urdf"), seed=0, max_seeds=4, samples=3000)
    rig = FloatingHandRig(sim_object(mesh, "bottle"), hand=str(tmp_path / "leap.urdf"))
    best = gs.best(3)
    assert len(best) == 3
    for g in best:
        r = rig.trial(gs.poses[g], gs.joint_values[g], shake=False)
        assert r.rise >= 0.08 and r.slip < 0.01             # it came up with the hand, barely moving in it
        assert r.fingers_in_contact == ("mcp_joint", "mcp_joint_2")
        assert r.held and r.reason == "held"


def test_the_official_2f85_mimic_limits_are_ignored_as_ros_ignores_them(tmp_path):
    # ros-industrial's Robotiq 2F-85 description gives each inner finger joint limits 0 .. 0.8757
    # with <mimic multiplier="-1"> of finger_joint (0 .. 0.8): kept, they would leave the gripper
    # no room to close. ROS's tools ignore a mimic joint's limits; the loader and the rig do too
    # (the rig leaves those joints unlimited, held by their equality). The bundled 2F-85 writes
    # the limits the motion needs (-0.8757 .. 0): both plan the same grasps to the bit and hold
    # the same in physics.
    from matgrasp.resources import data_dir
    text = (data_dir() / "hands" / "robotiq_2f85.urdf").read_text()
    assert text.count('<limit lower="-0.8757" upper="0" effort="1" velocity="1"/>') == 2
    (tmp_path / "official.urdf").write_text(text.replace('<limit lower="-0.8757" upper="0" effort="1" velocity="1"/>',
                                                         '<limit lower="0" upper="0.8757" effort="1" velocity="1"/>'))
    official, bundled = matgrasp.load_hand(tmp_path / "official.urdf"), matgrasp.load_hand("robotiq_2f85")
    np.testing.assert_array_equal(official.upper_limits, bundled.upper_limits)   # 0.8: it closes
    mesh = matgrasp.load_mesh(bundled_objects()["box"])
    a = matgrasp.plan_grasps(mesh, hand=official, seed=0, max_seeds=4, samples=3000)
    b = matgrasp.plan_grasps(mesh, hand=bundled, seed=0, max_seeds=4, samples=3000)
    assert np.array_equal(a.poses, b.poses) and np.array_equal(a.epsilon, b.epsilon) and a.force_closure.sum() >= 3
    box = sim_object(mesh, "box")
    rig_a, rig_b = FloatingHandRig(box, hand=str(tmp_path / "official.urdf")), FloatingHandRig(box, hand="robotiq_2f85")
    inner = [j for j in read_urdf(tmp_path / "official.urdf").joints if j.name.endswith("inner_finger_joint")]
    assert len(inner) == 2
    for j in inner:
        jid = mujoco.mj_name2id(rig_a.model, mujoco.mjtObj.mjOBJ_JOINT, j.name)
        assert jid >= 0 and not rig_a.model.jnt_limited[jid]
    for g in a.best(2):
        ra = rig_a.trial(a.poses[g], a.joint_values[g], shake=False)
        rb = rig_b.trial(b.poses[g], b.joint_values[g], shake=False)
        assert ra.held and rb.held
        assert abs(ra.rise - rb.rise) < 2e-3 and abs(ra.slip - rb.slip) < 2e-3   # the limits were not reached
