"""A hand from its own URDF: URDFs written here in other projects' styles (mesh collisions in
STL / OBJ / DAE, joints that close with -q, no grasp frame, package:// paths, mimic and
configured couplings) load through a hand file; the normalised hand's links are where the URDF
puts them at the mapped joint values (Pinocchio on the original URDF as the oracle), mesh
shapes keep the mesh's scaled bounds, and the hand plans force-closure grasps."""

import collections
import math
import pathlib
import subprocess
import sys

import numpy as np
import pytest

import matgrasp
from mesh_files import write_dae
from matgrasp.planning.hand import SQUEEZE, hand_description, load_hand

pin = pytest.importorskip("pinocchio")

BOX_OBJ = pathlib.Path(__file__).resolve().parents[3] / "data" / "objects" / "box.obj"


# --- mesh files written by the tests ---------------------------------------------------------

def box_corners(lo, hi):
    return np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])], float)


# outward triangles of box_corners' vertex order (x major, then y, then z)
BOX_FACES = np.array([[0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5], [0, 4, 5], [0, 5, 1],
                      [2, 3, 7], [2, 7, 6], [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3]])


def write_stl(path, V, F):
    """ASCII STL, as CAD exports write it."""
    lines = ["solid part"]
    for f in F:
        lines += ["  facet normal 0 0 0", "    outer loop"] + [f"      vertex {V[i][0]} {V[i][1]} {V[i][2]}" for i in f] + \
                 ["    endloop", "  endfacet"]
    path.write_text("\n".join(lines + ["endsolid part", ""]))


def write_obj(path, V, F):
    path.write_text("".join(f"v {x} {y} {z}\n" for x, y, z in V) + "".join(f"f {a + 1} {b + 1} {c + 1}\n" for a, b, c in F))



# --- a three-finger gripper in ROS package style ---------------------------------------------
# Palm and finger meshes in millimetres (scale 0.001), the palm by package://, the fingers by a
# relative path; two fingers at +x close with -q about y, the thumb at -x is coupled in the hand
# file (ratio -1), finger_b mimics finger_a in the URDF; no grasp frame.

PALM_MM = ((-60, -30, 0), (60, 30, 40))
FINGER_MM = ((-5, -7.5, 0), (5, 7.5, 60))

GRIPPER_URDF = """<?xml version="1.0"?>
<robot name="tri_gripper" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <link name="base_link">
    <visual><geometry><mesh filename="package://tri_gripper/meshes/visual/palm_fine.dae"/></geometry></visual>
    <collision><geometry><mesh filename="package://tri_gripper/meshes/palm.stl" scale="0.001 0.001 0.001"/></geometry></collision>
  </link>
  <link name="finger_a"><collision><geometry><mesh filename="../meshes/finger.obj" scale="0.001 0.001 0.001"/></geometry></collision></link>
  <link name="finger_b"><collision><geometry><mesh filename="../meshes/finger.obj" scale="0.001 0.001 0.001"/></geometry></collision></link>
  <link name="thumb"><collision><geometry><mesh filename="../meshes/finger.obj" scale="0.001 0.001 0.001"/></geometry></collision></link>
  <joint name="finger_a_joint" type="revolute">
    <parent link="base_link"/><child link="finger_a"/>
    <origin xyz="0.045 0.02 0.04" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-0.8" upper="0.05" effort="5" velocity="1"/>
  </joint>
  <joint name="finger_b_joint" type="revolute">
    <parent link="base_link"/><child link="finger_b"/>
    <origin xyz="0.045 -0.02 0.04" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-0.8" upper="0.05" effort="5" velocity="1"/>
    <mimic joint="finger_a_joint" multiplier="1" offset="0"/>
  </joint>
  <joint name="thumb_joint" type="revolute">
    <parent link="base_link"/><child link="thumb"/>
    <origin xyz="-0.045 0 0.04" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-0.05" upper="0.8" effort="5" velocity="1"/>
  </joint>
</robot>
"""

GRIPPER_TOML = """# tri_gripper: the grasp frame 8 cm above the palm's base, the thumb coupled to finger_a
[grasp_frame]
link = "base_link"
xyz = [0.0, 0.0, 0.08]

[couplings.thumb_joint]
joint = "finger_a_joint"
multiplier = -1.0
"""


@pytest.fixture()
def gripper(tmp_path):
    pkg = tmp_path / "tri_gripper"
    (pkg / "urdf").mkdir(parents=True)
    (pkg / "meshes").mkdir()
    write_stl(pkg / "meshes" / "palm.stl", box_corners(*PALM_MM), BOX_FACES)
    write_obj(pkg / "meshes" / "finger.obj", box_corners(*FINGER_MM), BOX_FACES)
    urdf = pkg / "urdf" / "tri_gripper.urdf"
    urdf.write_text(GRIPPER_URDF)
    toml = pkg / "tri_gripper.toml"
    toml.write_text(GRIPPER_TOML)
    return urdf, toml


def pin_link_poses(urdf, values):
    """{link: (4, 4)} of the original URDF at {joint: value}, by Pinocchio (mimic joints are
    given their own values, as the URDF's <mimic> defines them)."""
    model = pin.buildModelFromUrdf(str(urdf))
    data = model.createData()
    q = pin.neutral(model)
    for name, v in values.items():
        if model.existJointName(name):
            j = model.joints[model.getJointId(name)]
            if j.nq == 1:
                q[j.idx_q] = v
            else:  # continuous: (cos, sin)
                q[j.idx_q:j.idx_q + 2] = math.cos(v), math.sin(v)
    pin.framesForwardKinematics(model, data, q)
    return {f.name: data.oMf[i].homogeneous for i, f in enumerate(model.frames) if f.type == pin.FrameType.BODY}


def assert_links_match_urdf(hand, urdf, dofs):
    values = hand_description(hand).urdf_joint_values(dofs)
    expected = pin_link_poses(urdf, values)
    got = hand.link_poses(np.asarray(dofs, float))
    root = hand.link_names[0]
    base = np.linalg.inv(expected[root])
    for i, name in enumerate(hand.link_names):
        if name == "gcp":
            continue
        np.testing.assert_allclose(got[i], base @ expected[name], atol=1e-9, err_msg=f"{name} at {dofs}")
    return values


# --- the gripper --------------------------------------------------------------------------

def test_minus_q_closing_joint_closes_with_plus_q_and_links_match_the_urdf(gripper):
    urdf, toml = gripper
    hand = load_hand(urdf, config=toml)
    assert hand.dof_names == ["finger_a_joint"]  # finger_b mimics it, the thumb is coupled to it
    # the URDF's -0.8 .. 0.05 (closing toward -0.8) becomes -0.05 .. 0.8 closing toward +0.8
    assert hand.lower_limits[0] == pytest.approx(-0.05, abs=1e-15)
    assert hand.upper_limits[0] == pytest.approx(0.8, abs=1e-15)
    assert list(hand.close_direction()) == [1.0] and list(hand.open_preshape()) == [0.0]
    for q in (0.0, 0.3, 0.8, -0.05):
        values = assert_links_match_urdf(hand, urdf, [q])
        assert values == pytest.approx({"finger_a_joint": -q, "finger_b_joint": -q, "thumb_joint": q}, abs=1e-15)
    # +q closes: finger_a's tip (60 mm along its z) moves toward -x, the thumb's toward +x
    tip = np.array([0, 0, 0.06, 1.0])
    a = [hand.frame_pose("finger_a", [q]) @ tip for q in (0.0, 0.4, 0.8)]
    t = [hand.frame_pose("thumb", [q]) @ tip for q in (0.0, 0.4, 0.8)]
    assert a[0][0] == pytest.approx(0.045) and a[2][0] == pytest.approx(0.045 - 0.06 * math.sin(0.8), abs=1e-12)
    assert a[0][0] > a[1][0] > a[2][0] and t[0][0] < t[1][0] < t[2][0]
    d = hand_description(hand)
    assert d.squeeze == SQUEEZE and d.config_source == str(toml) and d.grasp_link == "base_link"
    np.testing.assert_allclose(d.dofs_from_urdf({"finger_a_joint": -0.3}), [0.3])


def test_mesh_shapes_keep_the_scaled_mesh_bounds_and_package_paths_resolve(gripper, tmp_path):
    urdf, toml = gripper
    hand = load_hand(urdf, config=toml)
    shapes = {hand.link_names[s.link]: s for s in hand.collision_shapes}
    assert set(shapes) == {"base_link", "finger_a", "finger_b", "thumb"}
    for link, (lo, hi) in [("base_link", PALM_MM), ("finger_a", FINGER_MM), ("thumb", FINGER_MM)]:
        s = shapes[link]
        assert s.type == matgrasp._core.ShapeType.mesh
        np.testing.assert_allclose(np.asarray(s.vertices).min(axis=0), np.array(lo) * 1e-3, atol=1e-12)
        np.testing.assert_allclose(np.asarray(s.vertices).max(axis=0), np.array(hi) * 1e-3, atol=1e-12)
        np.testing.assert_allclose(s.size, (np.array(hi) - np.array(lo)) * 1e-3, atol=1e-12)
        assert len(s.vertices) == 8 and len(s.faces) == 12  # a box's hull: its corners, two triangles a face
    pkg = urdf.parents[1]
    assert shapes["base_link"].mesh_file == str(pkg / "meshes" / "palm.stl")  # package:// beside the URDF's package
    assert shapes["finger_a"].mesh_file == str(pkg / "meshes" / "finger.obj")  # relative to the URDF
    # a URDF moved away from its meshes finds them through package_dirs
    moved = tmp_path / "elsewhere" / "tri_gripper.urdf"
    moved.parent.mkdir()
    moved.write_text(GRIPPER_URDF.replace("../meshes/finger.obj", "package://tri_gripper/meshes/finger.obj"))
    h2 = load_hand(moved, config=toml, package_dirs=[tmp_path])
    assert [s.mesh_file for s in h2.collision_shapes] == [s.mesh_file for s in hand.collision_shapes]
    with pytest.raises(ValueError) as err:
        load_hand(moved, config=toml, package_dirs=[tmp_path / "elsewhere"])
    assert (f"{moved}: link 'base_link': collision mesh 'package://tri_gripper/meshes/palm.stl' not found (looked in "
            f"{tmp_path / 'elsewhere' / 'tri_gripper' / 'meshes' / 'palm.stl'}, {tmp_path / 'elsewhere' / 'meshes' / 'palm.stl'}; "
            f"package_dirs: [{tmp_path / 'elsewhere'}])") == str(err.value)


def test_grasp_frame_from_link_offset_and_closing_axis_from_the_fingers(gripper):
    urdf, toml = gripper
    hand = load_hand(urdf, config=toml)
    gcp = hand.frame_pose("gcp")
    np.testing.assert_allclose(gcp[:3, 3], [0, 0, 0.08], atol=1e-15)
    np.testing.assert_allclose(gcp[:3, 2], [0, 0, 1], atol=1e-12)   # approach: the frame's +z
    # no closing axis given: the fingers move along x (finger_a, finger_b toward -x, the thumb +x)
    np.testing.assert_allclose(gcp[:3, 0], [1, 0, 0], atol=1e-12)
    # a closing axis given is used (made perpendicular to the approach)
    h2 = load_hand(urdf, config={"grasp_frame": {"link": "base_link", "xyz": [0, 0, 0.08], "closing": [0, 1, 0.3]},
                                 "couplings": {"thumb_joint": {"joint": "finger_a_joint", "multiplier": -1}}})
    np.testing.assert_allclose(h2.frame_pose("gcp")[:3, :3], [[0, -1, 0], [1, 0, 0], [0, 0, 1]], atol=1e-12)


def test_the_gripper_plans_force_closure_grasps_of_the_box(gripper):
    urdf, toml = gripper
    hand = load_hand(urdf, config=toml)
    gs = matgrasp.plan_grasps(matgrasp.load_mesh(BOX_OBJ), hand=hand, samples=6000, max_seeds=8, threads=1)
    fc = int(np.sum(gs.force_closure))
    # measured at 8 seeds: see the count printed on failure; three fingers, two on one face
    assert fc >= 3, (fc, len(gs), gs.info["counts"])
    assert gs.info["hand"] == {"name": "tri_gripper", "source": str(urdf), "config": str(toml)}
    # the closed fingers of a force-closure grasp touch the box, at joint values inside the URDF's limits
    g = int(np.flatnonzero(gs.force_closure)[0])
    values = hand_description(hand).urdf_joint_values(gs.joint_values[g])
    assert -0.8 <= values["finger_a_joint"] < 0 and 0 < values["thumb_joint"] <= 0.8


def test_cli_plan_takes_a_hand_file(gripper, tmp_path):
    urdf, toml = gripper
    out = tmp_path / "box.json"
    r = subprocess.run([sys.executable, "-m", "matgrasp.cli", "plan", str(BOX_OBJ), "--hand", str(urdf),
                        "--hand-config", str(toml), "--samples", "4000", "--max-seeds", "4", "--quiet", "-o", str(out)],
                       capture_output=True, text=True)
    assert r.returncode in (0, 1), r.stderr  # 1: planned, but no force-closure grasp
    gs = matgrasp.GraspSet.load(out)
    assert gs.info["hand"]["name"] == "tri_gripper" and gs.info["hand"]["config"] == str(toml)
    assert gs.joint_values.shape[1] == 1
    bad = subprocess.run([sys.executable, "-m", "matgrasp.cli", "plan", str(BOX_OBJ), "--hand", "parallel_jaw",
                          "--hand-config", str(toml)], capture_output=True, text=True)
    assert bad.returncode != 0
    assert "--hand-config describes a URDF file: give --hand PATH.urdf, not 'parallel_jaw'" in bad.stderr


# --- a hand pointing along its root's x, with a DAE palm, a spread joint, a non-zero open value,
# a distal joint coupled by a ratio and a continuous wrist roll -----------------------------

SIDEWAYS_URDF = """<?xml version="1.0"?>
<robot name="sideways">
  <link name="root"/>
  <link name="palm"><collision><origin xyz="0.01 0 0" rpy="0 0.2 0"/><geometry><mesh filename="palm.dae" scale="1 2 1"/></geometry></collision></link>
  <link name="knuckle"/>
  <link name="proximal"><collision><origin xyz="0.02 0 0"/><geometry><box size="0.04 0.01 0.01"/></geometry></collision></link>
  <link name="distal"><collision><origin xyz="0.015 0 0"/><geometry><cylinder radius="0.005" length="0.03"/></geometry></collision></link>
  <link name="opposed"><collision><origin xyz="0.02 0 0"/><geometry><sphere radius="0.008"/></geometry></collision></link>
  <joint name="roll" type="continuous"><parent link="root"/><child link="palm"/><origin xyz="0 0 0" rpy="0.1 0 0"/><axis xyz="1 0 0"/></joint>
  <joint name="spread" type="revolute"><parent link="palm"/><child link="knuckle"/><origin xyz="0.05 0.02 0"/>
    <axis xyz="0 0 1"/><limit lower="-0.5" upper="0.5" effort="1" velocity="1"/></joint>
  <joint name="flex" type="revolute"><parent link="knuckle"/><child link="proximal"/><origin xyz="0.01 0 0" rpy="0 0 0.3"/>
    <axis xyz="0 0 -1"/><limit lower="-1.2" upper="0.6" effort="1" velocity="1"/></joint>
  <joint name="flex_distal" type="revolute"><parent link="proximal"/><child link="distal"/><origin xyz="0.04 0 0"/>
    <axis xyz="0 0 -1"/><limit lower="-1.5" upper="0.4" effort="1" velocity="1"/></joint>
  <joint name="slide" type="prismatic"><parent link="palm"/><child link="opposed"/><origin xyz="0.05 -0.03 0"/>
    <axis xyz="0 -1 0"/><limit lower="-0.04" upper="0.01" effort="1" velocity="1"/></joint>
</robot>
"""

SIDEWAYS_CONFIG = {
    "name": "sideways_hand",
    "squeeze": 0.05,
    "grasp_frame": {"link": "palm", "xyz": [0.07, 0, 0], "rpy": [0, 0, 0.1], "approach": [1, 0, 0]},
    "joints": {"roll": {"close": 0, "open": 0.25}, "spread": {"close": 0, "open": 0.2},
               "flex": {"close": -1, "open": 0.3}, "slide": {"close": -1}},
    "couplings": {"flex_distal": {"joint": "flex", "multiplier": 0.8, "offset": -0.05}},
}

DAE_PALM = ((-0.01, -0.015, -0.012), (0.05, 0.015, 0.012))


@pytest.fixture()
def sideways(tmp_path):
    write_dae(tmp_path / "palm.dae", box_corners(*DAE_PALM), BOX_FACES)
    urdf = tmp_path / "sideways.urdf"
    urdf.write_text(SIDEWAYS_URDF)
    return urdf


def test_held_joints_open_values_and_ratio_couplings_keep_every_link_where_the_urdf_puts_it(sideways):
    hand = load_hand(sideways, config=SIDEWAYS_CONFIG)
    assert hand.name == "sideways_hand"
    assert hand.dof_names == ["flex", "slide"]  # roll and spread held at their open values
    # flex: URDF -1.2 .. 0.6, open 0.3, closes toward -1.2: 0 .. 1.5 here, minus what keeps
    # flex_distal = 0.8 flex - 0.05 inside its -1.5 .. 0.4 (flex <= 0.5625, i.e. q' >= -0.2625)
    np.testing.assert_allclose(hand.lower_limits, [-0.26249999999999996, -0.01], atol=1e-12)
    np.testing.assert_allclose(hand.upper_limits, [1.5, 0.04], atol=1e-12)
    lo, hi = hand.lower_limits, hand.upper_limits
    for dofs in ([0, 0], [0.7, 0.02], [1.5, 0.04], [lo[0], lo[1]]):
        values = assert_links_match_urdf(hand, sideways, dofs)
        assert values["roll"] == 0.25 and values["spread"] == 0.2
        assert values["flex"] == pytest.approx(0.3 - dofs[0], abs=1e-15)
        assert values["flex_distal"] == pytest.approx(0.8 * (0.3 - dofs[0]) - 0.05, abs=1e-15)
        assert values["slide"] == pytest.approx(-dofs[1], abs=1e-15)
    gcp = hand.frame_pose("gcp")
    palm = hand.frame_pose("palm")
    rz = np.array([[math.cos(0.1), -math.sin(0.1), 0], [math.sin(0.1), math.cos(0.1), 0], [0, 0, 1]])
    np.testing.assert_allclose(gcp[:3, 3], palm[:3, 3] + palm[:3, :3] @ [0.07, 0, 0], atol=1e-12)
    np.testing.assert_allclose(gcp[:3, 2], palm[:3, :3] @ rz @ [1, 0, 0], atol=1e-12)  # approach: offset frame's x
    assert hand_description(hand).squeeze == 0.05


def test_a_dae_mesh_keeps_its_bounds_with_per_axis_scale(sideways):
    hand = load_hand(sideways, config=SIDEWAYS_CONFIG)
    (palm,) = [s for s in hand.collision_shapes if hand.link_names[s.link] == "palm"]
    lo, hi = np.array(DAE_PALM) * [1, 2, 1]
    np.testing.assert_allclose(np.asarray(palm.vertices).min(axis=0), lo, atol=1e-7)  # float32 in the file
    np.testing.assert_allclose(np.asarray(palm.vertices).max(axis=0), hi, atol=1e-7)
    np.testing.assert_allclose(palm.mesh_scale, [1, 2, 1])
    rpy = np.array([[math.cos(0.2), 0, math.sin(0.2)], [0, 1, 0], [-math.sin(0.2), 0, math.cos(0.2)]])
    np.testing.assert_allclose(palm.local[:3, :3], rpy, atol=1e-12)


def test_a_matgrasp_convention_urdf_with_meshes_needs_no_hand_file(tmp_path):
    write_obj(tmp_path / "jaw.obj", box_corners((-0.005, -0.01, 0), (0.005, 0.01, 0.05)), BOX_FACES)
    urdf = tmp_path / "own.urdf"
    urdf.write_text("""<robot name="own"><link name="base"/><link name="gcp"/><link name="jaw">
      <collision><geometry><mesh filename="jaw.obj"/></geometry></collision></link>
      <joint name="g" type="fixed"><parent link="base"/><child link="gcp"/><origin xyz="0 0 0.07"/></joint>
      <joint name="j" type="prismatic"><parent link="base"/><child link="jaw"/><axis xyz="-1 0 0"/>
      <limit lower="0" upper="0.04" effort="1" velocity="1"/></joint></robot>""")
    hand = load_hand(urdf)
    assert hand_description(hand) is None
    np.testing.assert_allclose(np.asarray(hand.collision_shapes[0].vertices).max(axis=0), [0.005, 0.01, 0.05])



def test_a_jaw_with_mesh_pads_gets_the_patch_contacts_of_box_pads(tmp_path):
    # The bundled parallel jaw with each 10 x 20 x 50 mm pad given as an STL box instead of a
    # <box>: a Franka-style gripper. Its one DoF closes two opposing jaws, so both hands plan
    # with 3 x 3 patches by default, and a pad's hull face gets the grid the box face gets.
    # Closed across the 60 mm box from above: the same pose, and the same 12 patch contacts
    # (two rows of three per pad lie on the box) to the bit. Each pad adds one more, the
    # nearest point FCL reports, which is arbitrary on a face-to-face touch (the box
    # primitive's and the hull's may differ; not merged with a patch point, they stay). One point contact per pad is never
    # force closure.
    from matgrasp.resources import data_dir
    write_stl(tmp_path / "pad.stl", box_corners((-0.005, -0.01, -0.025), (0.005, 0.01, 0.025)), BOX_FACES)
    text = (data_dir() / "hands" / "parallel_jaw.urdf").read_text()
    assert text.count('<box size="0.010 0.020 0.050"/>') == 2
    urdf = tmp_path / "mesh_jaw.urdf"
    urdf.write_text(text.replace('<box size="0.010 0.020 0.050"/>', '<mesh filename="pad.stl"/>'))
    mesh_jaw, box_jaw = load_hand(urdf), load_hand("parallel_jaw")
    assert [s.type.name for s in mesh_jaw.collision_shapes][1:] == ["mesh", "mesh"]
    box = matgrasp.load_mesh(BOX_OBJ)
    top = (np.array([[0.0, 0.0, 0.03]]), np.array([[0.0, 0.0, -1.0]]), np.array([[1.0, 0.0, 0.0]]))
    a, b = matgrasp.try_grasps(box, mesh_jaw, top), matgrasp.try_grasps(box, box_jaw, top)
    assert str(a.status[0]) == str(b.status[0]) == "force_closure"
    np.testing.assert_array_equal(a.poses, b.poses)
    pa, pb = a.contacts(0)[0], b.contacts(0)[0]
    shared = [p for p in pa if np.min(np.linalg.norm(pb - p, axis=1)) < 1e-9]
    assert len(pa) == len(pb) == 14 and len(shared) >= 12
    assert np.allclose(np.abs(pa[:, 1]), 0.03) and np.allclose(np.abs(pb[:, 1]), 0.03)  # on the faces y = -+30 mm
    point = matgrasp.try_grasps(box, mesh_jaw, top, patch_grid=0)
    assert len(point.contacts(0)[0]) == 2 and str(point.status[0]) == "not_force_closure"
    gs = matgrasp.plan_grasps(box, hand=mesh_jaw, max_seeds=16, samples=5000)
    assert gs.info["parameters"]["patch_grid"] == 3 and gs.force_closure.sum() >= 10

# --- every error names the key (or link) and the file ---------------------------------------

def errors_of(urdf, config, **kw):
    with pytest.raises(ValueError) as err:
        load_hand(urdf, config=config, **kw)
    return str(err.value)


GF = {"link": "base_link", "xyz": [0, 0, 0.08]}


@pytest.mark.parametrize("config, message", [
    ({"grasp_frme": {}}, "{cfg}: unknown key grasp_frme (known: name, squeeze, max_effort, grasp_frame, joints, couplings)"),
    ({"grasp_frame": dict(GF, aproach=[0, 0, 1], offset=1)},
     "{cfg}: unknown keys grasp_frame.aproach, grasp_frame.offset (known in grasp_frame: link, xyz, rpy, approach, closing)"),
    ({"grasp_frame": GF, "joints": {"finger_a_joint": {"direction": -1}}},
     "{cfg}: unknown key joints.finger_a_joint.direction (known in joints.finger_a_joint: close, open)"),
    ({"grasp_frame": {"xyz": [0, 0, 0.08]}},
     "{cfg}: grasp_frame.link: needed: tri_gripper.urdf has no 'gcp' link, so the hand file must name the link "
     "the grasp frame is fixed to (links: base_link, finger_a, finger_b, thumb)"),
    ({}, "{cfg}: grasp_frame.link: needed: tri_gripper.urdf has no 'gcp' link, so the hand file must name the link "
     "the grasp frame is fixed to (links: base_link, finger_a, finger_b, thumb)"),
    ({"grasp_frame": {"link": "palm"}},
     "{cfg}: grasp_frame.link: 'palm' is not a link of tri_gripper.urdf (links: base_link, finger_a, finger_b, thumb)"),
    ({"grasp_frame": dict(GF, xyz=[0, 0])}, "{cfg}: grasp_frame.xyz: expected three numbers [x, y, z], got [0, 0]"),
    ({"grasp_frame": dict(GF, approach=[0, 0, 0])}, "{cfg}: grasp_frame.approach: an axis must not be zero, got [0, 0, 0]"),
    ({"grasp_frame": dict(GF, closing=[0, 0, -2])}, "{cfg}: grasp_frame.closing: must not be parallel to the approach axis"),
    ({"grasp_frame": GF, "joints": {"wrist": {"close": 1}}},
     "{cfg}: joints.wrist: 'wrist' is not a joint of tri_gripper.urdf (movable joints: finger_a_joint, finger_b_joint, thumb_joint)"),
    ({"grasp_frame": GF, "joints": {"finger_b_joint": {"close": 1}}},
     "{cfg}: joints.finger_b_joint: 'finger_b_joint' is coupled to another joint (<mimic> or couplings): it follows "
     "its leader; give close and open for actuated joints only"),
    ({"grasp_frame": GF, "joints": {"finger_a_joint": {"close": 2}}},
     "{cfg}: joints.finger_a_joint.close: expected +1, -1 or 0 (held open), got 2"),
    ({"grasp_frame": GF, "joints": {"finger_a_joint": {"open": 0.5}}},
     "{cfg}: joints.finger_a_joint.open: 0.5 is outside the joint's limits -0.8 .. 0.05 in tri_gripper.urdf"),
    ({"grasp_frame": GF, "joints": {"finger_a_joint": {"open": -0.8, "close": -1}}},
     "{cfg}: joints.finger_a_joint.close: -1 cannot close: the joint is at its limit (lower = -0.8) when open"),
    ({"grasp_frame": GF, "joints": {"finger_a_joint": {"open": -0.375}}},
     "{cfg}: joints.finger_a_joint.close: needed: the joint's limits -0.8 .. 0.05 in {urdf} are symmetric about its "
     "open value -0.375, so its closing direction cannot be told (give +1, -1, or 0 to hold it open)"),
    ({"grasp_frame": GF, "couplings": {"thumb_joint": {"multiplier": -1}}},
     "{cfg}: couplings.thumb_joint.joint: missing: the joint that it follows"),
    ({"grasp_frame": GF, "couplings": {"thumb_joint": {"joint": "base_link"}}},
     "{cfg}: couplings.thumb_joint.joint: 'base_link' is not a movable joint of tri_gripper.urdf"),
    ({"grasp_frame": GF, "couplings": {"finger_a_joint": {"joint": "finger_b_joint"}}},
     "{urdf}: <mimic> loop: finger_a_joint -> finger_b_joint -> finger_a_joint"),
    ({"grasp_frame": GF, "squeeze": -0.1}, "{cfg}: squeeze: must be >= 0, got -0.1"),
    ({"grasp_frame": GF, "max_effort": 0}, "{cfg}: max_effort: must be > 0 (N m, or N for a sliding DoF), got 0.0"),
    ({"grasp_frame": GF, "max_effort": "strong"}, "{cfg}: max_effort: expected a finite number, got 'strong'"),
    ({"grasp_frame": GF, "name": ""}, "{cfg}: name: expected a non-empty string, got ''"),
])
def test_config_errors_name_the_key_and_the_file(gripper, config, message):
    urdf, _ = gripper
    cfg = f"hand config (dict) for {urdf}"
    assert errors_of(urdf, config) == message.format(cfg=cfg, urdf=urdf)


def test_hand_file_errors_name_the_file(gripper, tmp_path):
    urdf, toml = gripper
    bad = tmp_path / "bad.toml"
    bad.write_text('[grasp_frame]\nlink = "base_link"\n[joints.finger_a_joint]\nclose = "in"\n')
    assert errors_of(urdf, bad) == f"{bad}: joints.finger_a_joint.close: expected +1, -1 or 0 (held open), got 'in'"
    broken = tmp_path / "broken.toml"
    broken.write_text("[grasp_frame\n")
    assert errors_of(urdf, broken).startswith(f"{broken}: not valid TOML (")
    assert errors_of(urdf, tmp_path / "gone.toml") == f"{tmp_path / 'gone.toml'}: no such hand file"
    yaml = tmp_path / "hand.yaml"
    yaml.write_text("grasp_frame: {}\n")
    assert errors_of(urdf, yaml) == f"{yaml}: a hand file must be TOML (*.toml)"
    assert errors_of(urdf, 3) == "load_hand: config must be a dict or a path to a .toml file, got int"


def test_mesh_and_urdf_errors_name_the_file_and_the_link(gripper, tmp_path):
    urdf, toml = gripper
    (urdf.parents[1] / "meshes" / "finger.obj").unlink()
    msg = errors_of(urdf, toml)
    assert msg.startswith(f"{urdf}: link 'finger_a': collision mesh '../meshes/finger.obj' not found (looked in "
                          f"{urdf.parent / '..' / 'meshes' / 'finger.obj'}, "), msg
    gcp_urdf = tmp_path / "has_gcp.urdf"
    gcp_urdf.write_text(GRIPPER_URDF.replace('<link name="thumb">', '<link name="gcp"/><joint name="gf" type="fixed">'
                                             '<parent link="base_link"/><child link="gcp"/></joint><link name="thumb">'))
    assert errors_of(gcp_urdf, {"grasp_frame": GF}, package_dirs=[urdf.parents[2]]) == (
        f"hand config (dict) for {gcp_urdf}: grasp_frame: has_gcp.urdf already has a link 'gcp'; either use it "
        f"(leave grasp_frame out) or rename that link")
    assert errors_of(tmp_path / "none.urdf", toml) == f"{tmp_path / 'none.urdf'}: no such URDF file"
    notxml = tmp_path / "notxml.urdf"
    notxml.write_text("<robot name='x'><link name='a'></robot>")
    assert errors_of(notxml, toml).startswith(f"{notxml}: not well-formed XML: mismatched tag: line 1")


def test_figures_draw_a_mesh_shape_as_its_hull_edges(gripper):
    from matgrasp.viz.figures import _shape_edges
    urdf, toml = gripper
    hand = load_hand(urdf, config=toml)
    (finger,) = [s for s in hand.collision_shapes if hand.link_names[s.link] == "finger_a"]
    segs = _shape_edges(finger)
    # a triangulated box: its 12 edges and one diagonal on each of its 6 faces, each once
    assert segs.shape == (18, 2, 3)
    lengths = sorted(np.round(np.linalg.norm(segs[:, 1] - segs[:, 0], axis=1) * 1e3, 6))
    dx, dy, dz = 10, 15, 60
    faces = sorted(np.round([math.hypot(dx, dy), math.hypot(dx, dz), math.hypot(dy, dz)] * 2, 6))
    assert lengths == sorted([dx] * 4 + [dy] * 4 + [dz] * 4 + faces)


def test_on_a_table_no_mesh_hull_of_a_planned_grasp_goes_below_it(gripper):
    urdf, toml = gripper
    hand = load_hand(urdf, config=toml)
    # the box rests on z = 0 (its mesh spans z 0 .. 4 cm): the table is the plane z = 0
    gs = matgrasp.plan_grasps(matgrasp.load_mesh(BOX_OBJ), hand=hand, samples=6000, max_seeds=8, threads=1,
                              support=([0, 0, 1], 0.0), top_down=[0, 0, 1])
    # measured: 32 of 48 tried keep clear of the table (20 no contact, 12 not force closure)
    ok = [g for g in range(len(gs)) if gs.status[g] != "support_collision"]
    assert len(ok) >= 16, collections.Counter(gs.status)
    lowest = min(
        float(np.min((gs.poses[g] @ T @ np.c_[np.asarray(s.vertices), np.ones(len(s.vertices))].T)[2]))
        for g in ok for s, T in zip(hand.collision_shapes, hand.shape_poses(gs.joint_values[g])))
    assert lowest >= -1e-9, lowest


def test_a_urdf_in_the_working_folder_loads_whatever_its_extension(gripper, tmp_path, monkeypatch):
    # "kg2.xml" or "TRI.URDF" given without a folder is that file, not a bundled hand's name.
    urdf, toml = gripper
    monkeypatch.chdir(urdf.parent)
    for name in ("tri_gripper.xml", "TRI_GRIPPER.URDF"):
        (urdf.parent / name).write_text(urdf.read_text())
        hand = load_hand(name, config=toml)
        assert hand.name == "tri_gripper" and hand.num_dofs == load_hand(urdf, config=toml).num_dofs


@pytest.mark.parametrize("edit, message", [
    (("<origin xyz=\"0.045 0.02 0.04\" rpy=\"0 0 0\"/>", "<origin xyz=\"${x} 0.02 0.04\"/>"),
     "joint 'finger_a_joint': <origin xyz=\"${x} 0.02 0.04\"> must be three numbers (a xacro expression: "
     "run xacro on the file first)"),
    (("<origin xyz=\"0.045 0.02 0.04\" rpy=\"0 0 0\"/>", "<origin xyz=\"0.045 0.02 0.04\" rpy=\"0 0\"/>"),
     "joint 'finger_a_joint': <origin rpy=\"0 0\"> must be three numbers"),
    (("<axis xyz=\"0 1 0\"/>", "<axis xyz=\"0 1\"/>"), "joint 'finger_a_joint': <axis xyz=\"0 1\"> must be three numbers"),
    (("<mimic joint=\"finger_a_joint\" multiplier=\"1\"", "<mimic joint=\"finger_a_joint\" multiplier=\"abc\""),
     "joint 'finger_b_joint': <mimic multiplier=\"abc\"> must be a finite number"),
    (("lower=\"-0.05\" upper=\"0.8\"", "lower=\"0.8\" upper=\"-0.05\""),
     "joint 'thumb_joint': limits must be finite with lower <= upper, got 0.8 .. -0.05"),
    (("lower=\"-0.05\" upper=\"0.8\"", "lower=\"-inf\" upper=\"0.8\""),
     "joint 'thumb_joint': <limit lower=\"-inf\"> must be a finite number"),
    (("<limit lower=\"-0.8\" upper=\"0.05\"", "<limit"),
     "joint 'finger_a_joint': its limits 0.0 .. 0.0 leave it no motion (a revolute or prismatic joint needs "
     "<limit lower=... upper=...>; URDF reads a missing one as 0), or hold it with joints.finger_a_joint.close = 0"),
])
def test_bad_urdf_values_name_the_file_joint_and_attribute(gripper, edit, message):
    # with a hand file the URDF is rewritten in Python: its numbers are checked first, as the C++
    # loader checks them without one (inverted limits are refused, not sorted into a range)
    urdf, toml = gripper
    old, new = edit
    text = urdf.read_text()
    assert old in text
    urdf.write_text(text.replace(old, new, 1))
    assert errors_of(urdf, toml) == f"{urdf}: {message}"


def test_hand_size_of_an_off_centre_mesh_is_its_hull(tmp_path):
    # A pad mesh written from its corner (0..10 x 0..20 x 0..50 mm) with the collision origin
    # moved back by half of it is the bundled jaw's pad exactly: the no-grasp hint's hand size
    # must be the same, 120 x 40 x 90 mm (it took the mesh's extents about its frame's origin).
    from matgrasp.planning.diagnosis import hand_size
    from matgrasp.resources import data_dir
    write_stl(tmp_path / "pad.stl", box_corners((0, 0, 0), (0.01, 0.02, 0.05)), BOX_FACES)
    text = (data_dir() / "hands" / "parallel_jaw.urdf").read_text()
    for old, new in (('<origin xyz="0.005 0 0.025" rpy="0 0 0"/>', '<origin xyz="0 -0.01 0" rpy="0 0 0"/>'),
                     ('<origin xyz="-0.005 0 0.025" rpy="0 0 0"/>', '<origin xyz="-0.01 -0.01 0" rpy="0 0 0"/>')):
        assert text.count(old) == 1
        text = text.replace(old, new)
    (tmp_path / "jaw.urdf").write_text(text.replace('<box size="0.010 0.020 0.050"/>', '<mesh filename="pad.stl"/>'))
    np.testing.assert_allclose(hand_size(load_hand(tmp_path / "jaw.urdf")), [0.12, 0.04, 0.09], atol=1e-12)
    np.testing.assert_allclose(hand_size(load_hand("parallel_jaw")), [0.12, 0.04, 0.09], atol=1e-12)


def test_package_paths_resolve_without_a_hand_file_and_through_ros_package_path(tmp_path, monkeypatch):
    # A matgrasp-convention URDF (a gcp link, +q closing) whose jaw mesh is a package:// path:
    # found without a hand file in the package layout beside the URDF (as with one), through
    # $ROS_PACKAGE_PATH where the URDF was written elsewhere (xacro's output), and through
    # --package-dirs on the command line.
    pkg = tmp_path / "src" / "own_jaw"
    (pkg / "meshes").mkdir(parents=True)
    (pkg / "urdf").mkdir()
    write_obj(pkg / "meshes" / "jaw.obj", box_corners((-0.005, -0.01, 0), (0.005, 0.01, 0.05)), BOX_FACES)
    text = """<robot name="own"><link name="base"/><link name="gcp"/><link name="jaw">
      <collision><geometry><mesh filename="package://own_jaw/meshes/jaw.obj"/></geometry></collision></link>
      <joint name="g" type="fixed"><parent link="base"/><child link="gcp"/><origin xyz="0 0 0.07"/></joint>
      <joint name="j" type="prismatic"><parent link="base"/><child link="jaw"/><axis xyz="-1 0 0"/>
      <limit lower="0" upper="0.04" effort="1" velocity="1"/></joint></robot>"""
    (pkg / "urdf" / "own.urdf").write_text(text)
    mesh_file = str(pkg / "meshes" / "jaw.obj")
    assert [s.mesh_file for s in load_hand(pkg / "urdf" / "own.urdf").collision_shapes] == [mesh_file]
    elsewhere = tmp_path / "build" / "own.urdf"
    elsewhere.parent.mkdir()
    elsewhere.write_text(text)
    monkeypatch.delenv("ROS_PACKAGE_PATH", raising=False)
    with pytest.raises(ValueError, match="collision mesh 'package://own_jaw/meshes/jaw.obj' not found"):
        load_hand(elsewhere)
    monkeypatch.setenv("ROS_PACKAGE_PATH", str(tmp_path / "src"))
    assert [s.mesh_file for s in load_hand(elsewhere).collision_shapes] == [mesh_file]
    monkeypatch.delenv("ROS_PACKAGE_PATH")
    out = tmp_path / "box.json"
    r = subprocess.run([sys.executable, "-m", "matgrasp.cli", "plan", str(BOX_OBJ), "--hand", str(elsewhere),
                        "--package-dirs", str(tmp_path / "src"), "--samples", "3000", "--max-seeds", "2", "--quiet",
                        "-o", str(out)], capture_output=True, text=True)
    assert r.returncode in (0, 1), r.stderr
    assert matgrasp.GraspSet.load(out).info["hand"]["name"] == "own"


def test_a_urdf_without_gcp_is_told_about_hand_files(tmp_path):
    (tmp_path / "pub.urdf").write_text("""<robot name="pub"><link name="base"/><link name="f"/>
      <joint name="j" type="revolute"><parent link="base"/><child link="f"/><axis xyz="0 1 0"/>
      <limit lower="0" upper="1" effort="1" velocity="1"/></joint></robot>""")
    message = errors_of(tmp_path / "pub.urdf", None)
    assert "no 'gcp' link" in message and "--hand-config FILE.toml" in message and "config=FILE.toml" in message
