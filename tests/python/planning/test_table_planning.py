"""Planning for a table: resting poses (known answers on a box and a tetrahedron), the support
plane of the grasp trial as seen from Python, plane-normal approaches, and placements (the
paper's base plates) in the simulator."""

import math

import numpy as np
import pytest

import matgrasp
import shapes
from matgrasp.planning.resting import pose_with_up, resting_poses
from matgrasp.resources import bundled_objects


def box_mesh(a=0.05, b=0.03, c=0.02):
    V, F = shapes.box(a, b, c)
    return matgrasp.load_mesh((V, F))


def lowest_above(hand, pose, q, normal, offset) -> float:
    """How far the lowest corner of any (box) shape of the hand at pose, in posture q, lies
    above the plane normal . x = offset (negative: under it)."""
    sizes = np.array([sh.size for sh in hand.collision_shapes])
    corners = np.array([[sx, sy, sz] for sx in (-0.5, 0.5) for sy in (-0.5, 0.5) for sz in (-0.5, 0.5)])
    S = hand.shape_poses(q)
    pts = np.einsum("sij,skj->ski", S[:, :3, :3], corners[None] * sizes[:, None]) + S[:, None, :3, 3]
    world = pts.reshape(-1, 3) @ pose[:3, :3].T + pose[:3, 3]
    return float(np.min(world @ np.asarray(normal, float)) - offset)


def test_box_resting_poses_known_answers():
    # A 10 x 6 x 4 cm box: six stable faces. On a face the centre of mass stands h above it
    # and the nearest edge is m away: it topples at atan(m / h).
    poses = resting_poses(box_mesh())
    assert len(poses) == 6
    assert sum(p.probability for p in poses) == pytest.approx(1.0, abs=1e-9)
    by_axis = {}
    for p in poses:
        axis = int(np.argmax(np.abs(p.normal)))
        assert abs(p.normal[axis]) == pytest.approx(1.0, abs=1e-9)
        by_axis.setdefault(axis, []).append(p)
    expected = {2: (0.02, 0.03), 1: (0.03, 0.02), 0: (0.05, 0.02)}  # axis: (height, margin)
    for axis, (h, m) in expected.items():
        pair = by_axis[axis]
        assert len(pair) == 2
        for p in pair:
            assert p.com_height == pytest.approx(h, abs=1e-9)
            assert math.degrees(p.tipping_angle) == pytest.approx(math.degrees(math.atan2(m, h)), abs=1e-6)
            assert p.offset == pytest.approx(-h, abs=1e-9)
        # opposite faces are equally likely (20,000 directions: +-0.01)
        assert pair[0].probability == pytest.approx(pair[1].probability, abs=0.01)
    # bigger faces are likelier
    share = {a: sum(p.probability for p in ps) for a, ps in by_axis.items()}
    assert share[2] > share[1] > share[0] > 0.05


def test_tetrahedron_lands_on_each_face_alike():
    V = np.array([[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]], float) * 0.03
    F = np.array([[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]])
    poses = resting_poses(matgrasp.load_mesh((V, F)))
    assert len(poses) == 4
    for p in poses:
        assert p.probability == pytest.approx(0.25, abs=0.01)
        # centroid over the face's centroid, 1/3 of the face-to-face distance (inradius):
        # the nearest edge is at the incircle radius r_in of the face, the height the inradius.
        side = math.sqrt(8) * 0.03
        inradius, incircle = side / math.sqrt(24), side / math.sqrt(12)
        assert p.com_height == pytest.approx(inradius, rel=1e-9)
        assert p.tipping_angle == pytest.approx(math.atan2(incircle, inradius), rel=1e-9)


def test_one_triangle_faces_done_at_once_match_the_face_by_face_footprint():
    # The bundled bottle's hull is mostly faces of one triangle, which resting_poses does in
    # one vectorised pass: each must give what _footprint gives for that triangle alone.
    from scipy.spatial import ConvexHull
    from matgrasp.planning.resting import _footprint, _triangle_faces
    from matgrasp.planning.mesh import prepare
    obj = prepare(matgrasp.load_mesh(bundled_objects()["bottle"]))
    v, com = np.asarray(obj.mesh.vertices, float), np.asarray(obj.centroid, float)
    hull = ConvexHull(v)
    pick = np.arange(0, len(hull.simplices), 7)
    done = _triangle_faces(v, com, hull.equations[pick], hull.simplices[pick])
    assert done.ok.all()
    for k, t in enumerate(pick):
        idx = np.unique(hull.simplices[t])
        nrm = hull.equations[t, :3] / np.linalg.norm(hull.equations[t, :3])
        ring, d = _footprint(v[idx], com, nrm)
        e = int(np.argmin(d))
        np.testing.assert_allclose(done.normal[k], nrm, atol=1e-15)
        assert done.margin[k] == pytest.approx(d.min(), abs=1e-12)  # rounding: sums in another order
        np.testing.assert_array_equal(done.corners[k], v[idx][ring])
        assert tuple(done.edge[k]) == (idx[ring[e]], idx[ring[(e + 1) % 3]])
        assert done.height[k] == pytest.approx(np.max(v[idx] @ nrm) - com @ nrm, abs=1e-12)


def test_drop_directions_land_on_each_face_by_the_solid_angle_it_subtends():
    # An irregular tetrahedron, every face stable: a direction from the centre of mass lands on
    # the face its ray meets first, so each face's probability is the solid angle it subtends
    # from the centre over 4 pi (Van Oosterom and Strackee's formula for a triangle).
    V = np.array([[1.0, 1.1, 0.9], [1.2, -1, -1], [-0.8, 1, -1.1], [-1, -0.9, 1]]) * 0.03
    F = np.array([[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]])
    com = V.mean(axis=0)
    poses = resting_poses(matgrasp.load_mesh((V, F)))
    assert len(poses) == 4
    for p in poses:
        face = [i for i in range(4) if np.isclose(V[i] @ p.normal, p.offset, atol=1e-9)]
        a, b, c = (V[i] - com for i in face)
        la, lb, lc = np.linalg.norm(a), np.linalg.norm(b), np.linalg.norm(c)
        omega = 2 * math.atan2(abs(a @ np.cross(b, c)), la * lb * lc + (a @ b) * lc + (a @ c) * lb + (b @ c) * la)
        # 20,000 Fibonacci directions estimate a share to about +-0.005
        assert p.probability == pytest.approx(omega / (4 * math.pi), abs=0.005)


def test_placed_pose_puts_the_lowest_point_on_the_table_under_the_centre():
    mesh = box_mesh()
    p = [q for q in resting_poses(mesh) if q.normal[0] > 0.9][0]
    T = p.placed((0.3, 0.6), yaw=0.7, table_height=0.95)
    V = np.asarray(mesh.vertices) @ T[:3, :3].T + T[:3, 3]
    assert V[:, 2].min() == pytest.approx(0.95, abs=1e-12)
    com = T[:3, :3] @ p.centre_of_mass + T[:3, 3]
    assert com[:2] == pytest.approx([0.3, 0.6], abs=1e-12)
    assert T[:3, :3] @ p.normal == pytest.approx([0, 0, 1], abs=1e-12)


def test_pose_with_up_says_which_bundled_figures_topple():
    # the look-alikes' centres of mass: the clown topples at ~5 deg, the gnome at once; the
    # bottle stands (the simulator agrees: tests/python/sim/test_sim_objects.py, and below).
    objects = bundled_objects()
    tip = {n: math.degrees(pose_with_up(matgrasp.load_mesh(objects[n])).tipping_angle)
           for n in ("clown", "gnome", "bottle")}
    assert tip["clown"] < 10
    assert tip["gnome"] < 1
    assert tip["bottle"] > 15


def test_support_argument_is_checked():
    mesh = box_mesh()
    for bad in ("table", ((0, 0, 0), 0.0), ((0, 0, 1), float("nan")), ((0, 1), 0.0)):
        with pytest.raises(ValueError, match="support"):
            matgrasp.plan_grasps(mesh, support=bad)


def test_support_plane_keeps_every_grasp_above_the_table():
    # The bundled box standing on its end: every placed hand has all its shapes' corners on
    # the table's side (the plane x = -0.05 of the box frame); without the table some go under.
    from matgrasp.execution.placement import placement_for
    mesh = matgrasp.load_mesh(bundled_objects()["box"])
    pl = placement_for(mesh, "box")
    hand = matgrasp.load_hand("armar3_right")

    def lowest(gs, g):
        return lowest_above(hand, gs.poses[g], gs.joint_values[g], pl.pose.normal, pl.pose.offset)

    with_table = matgrasp.plan_grasps(mesh, support=pl.pose, seed=0)
    without = matgrasp.plan_grasps(mesh, seed=0)
    placed = np.flatnonzero(with_table.status != "support_collision")
    assert len(placed) > 10 and with_table.force_closure.sum() > 5
    assert min(lowest(with_table, g) for g in placed) >= -1e-6
    assert min(lowest(without, g) for g in range(len(without))) < -0.005
    assert with_table.info["parameters"]["support"] == pytest.approx([*pl.pose.normal, pl.pose.offset])


def test_plane_normal_approaches_add_two_per_rim_candidate():
    mesh = box_mesh()
    ma = matgrasp.medial_axis(mesh, seed=0)
    plain = matgrasp.candidate_grasps(ma)
    more = matgrasp.candidate_grasps(ma, plane_normal_approaches=True)
    rim = int(np.sum(plain.classes == "plane_rim"))
    assert rim > 0
    assert len(more) == len(plain) + 2 * rim
    # the box's medial plane is z = 0: the new approaches run along +-z, perpendicular to the
    # orientations (along the rims)
    vertical = lambda c: int(np.sum(np.abs(c.approaches[:, 2]) > 0.99))
    assert vertical(more) - vertical(plain) == 2 * rim
    assert np.abs(np.einsum("ij,ij->i", more.approaches, more.orientations)).max() < 1e-9


def test_top_down_approaches_come_from_above_at_spread_rolls():
    # Every seed sphere gets rolls x 2 (flipped) approaches straight down against the table's
    # up (tilted here, so nothing is axis-aligned by accident), their orientations horizontal
    # and 180/rolls degrees apart.
    mesh = box_mesh()
    ma = matgrasp.medial_axis(mesh, seed=0)
    up = np.array([0.3, -0.2, 0.93])
    up /= np.linalg.norm(up)
    plain = matgrasp.candidate_grasps(ma)
    seeds = len(np.unique(plain.sphere_index))
    for rolls in (2, 3):
        more = matgrasp.candidate_grasps(ma, top_down=up, top_down_rolls=rolls)
        assert len(more) == len(plain) + 2 * rolls * seeds
        down = np.flatnonzero(more.approaches @ up < -1 + 1e-9)
        assert len(down) >= 2 * rolls * seeds
        o = more.orientations[down]
        assert np.abs(o @ up).max() < 1e-9
        first = down[more.sphere_index[down] == more.sphere_index[down[0]]]
        angles = np.degrees(np.arctan2(np.cross(more.orientations[first[0]], more.orientations[first]) @ up,
                                       more.orientations[first] @ more.orientations[first[0]])) % 360
        assert np.allclose(np.sort(angles), np.arange(2 * rolls) * 180 / rolls, atol=1e-6)
    with pytest.raises(ValueError, match="top_down"):
        matgrasp.candidate_grasps(ma, top_down=(0, 0, 0))


def test_tilted_top_down_approaches_lean_about_the_hand_y_axis():
    # top_down_tilt t adds, per straight-down approach, two leaning by exactly +-t from
    # straight down about the hand's +y: the same orientation, the approach still
    # perpendicular to it, one leaning to each side; the count is the plain one x 3.
    mesh = box_mesh()
    ma = matgrasp.medial_axis(mesh, seed=0)
    up = np.array([0.3, -0.2, 0.93])
    up /= np.linalg.norm(up)
    straight = matgrasp.candidate_grasps(ma, top_down=up, top_down_rolls=3)
    tilt = 0.6
    tilted = matgrasp.candidate_grasps(ma, top_down=up, top_down_rolls=3, top_down_tilt=tilt)
    down = lambda c: np.flatnonzero(c.approaches @ up < -1 + 1e-9)
    lean = np.flatnonzero(np.abs(tilted.approaches @ up + np.cos(tilt)) < 1e-9)
    assert len(down(tilted)) == len(down(straight)) and len(lean) == 2 * len(down(straight))
    assert len(tilted) == len(straight) + len(lean) and tilted.unthinned == len(tilted)
    a, o = tilted.approaches[lean], tilted.orientations[lean]
    assert np.abs(np.einsum("ij,ij->i", a, o)).max() < 1e-9 and np.abs(o @ up).max() < 1e-9
    side = np.einsum("ij,ij->i", a, np.cross(o, up))
    assert np.allclose(np.sort(side), np.repeat([-np.sin(tilt), np.sin(tilt)], len(lean) // 2), atol=1e-9)
    with pytest.raises(ValueError, match="top_down_tilt"):
        matgrasp.candidate_grasps(ma, top_down=up, top_down_tilt=-0.1)


def test_tilted_approaches_pinch_the_moon_lying_flat():
    # The bundled moon lying flat is 2.3 cm high: straight down the open hand closes above it
    # (3 force-closure grasps of 234 with 16 seeds at 6 rolls); leaning 0.6 rad about the
    # hand's +y brings the thumb down to its rim (10 of 546 when written; the bar is half that).
    mesh = matgrasp.load_mesh(bundled_objects()["moon"])
    r = resting_poses(mesh)[0]
    assert abs(r.normal[2]) > 0.99  # lying on one of its flat faces
    counts = {}
    for tilt in (0.0, 0.6):
        gs = matgrasp.plan_grasps(mesh, support=(r.normal, r.offset + 0.01), plane_normal_approaches=True,
                                  top_down=r.normal, max_seeds=16, top_down_rolls=6, top_down_tilt=tilt)
        counts[tilt] = int(gs.force_closure.sum())
        assert gs.info["parameters"]["top_down_tilt"] == tilt
    assert counts[0.6] >= 5 and counts[0.6] >= 2 * counts[0.0], counts


def test_base_plate_holds_a_toppling_figure_upright():
    pytest.importorskip("mujoco")
    from matgrasp.execution.placement import Placement, placement_for
    from matgrasp.robot import standard_scene
    from matgrasp.sim import sim_object
    from matgrasp.sim.armar import SimulatedArmar
    mesh = matgrasp.load_mesh(bundled_objects()["gnome"])
    scene = standard_scene()
    tilts = {}
    for label, pl in (("base", placement_for(mesh, "gnome")), ("none", Placement(pose_with_up(mesh)))):
        T = pl.object_pose(scene.object_xy, 0.4, scene.table_top_height)
        sim = SimulatedArmar(sim_object(mesh, "gnome", base=pl.base_box()), T, scene=scene, settle=0.0)
        rest = sim.settle_object()
        sim.close()
        R = T[:3, :3].T @ rest[:3, :3]
        tilts[label] = math.degrees(math.acos(np.clip((np.trace(R) - 1) / 2, -1, 1)))
    assert placement_for(mesh, "gnome").base > 0
    assert tilts["base"] < 1.0
    assert tilts["none"] > 30.0


def test_closing_targets_squeeze_fingers_not_the_palm():
    from matgrasp.planning.hand import SQUEEZE, closing_targets
    names = ["palm_flexion", "thumb_j0", "index_j0"]
    q = closing_targets([0.3, 0.5, 1.5], names, lower=[-1.6, 0, 0], upper=[1.6, 1.57, 1.57])
    assert q == pytest.approx([0.3, 0.5 + SQUEEZE, 1.57])   # the last clipped at its limit
    assert closing_targets([0.3, 0.5, 1.5], names, squeeze=0.0) == pytest.approx([0.3, 0.5, 1.5])
    with pytest.raises(ValueError, match="squeeze"):
        closing_targets([0.3, 0.5, 1.5], names, squeeze=-0.1)
    with pytest.raises(ValueError, match="joint values"):
        closing_targets([0.3, 0.5], names)


def test_trials_warn_when_grasps_ignore_the_table():
    from matgrasp.execution.placement import placement_for, plan_for_placement
    from matgrasp.execution.trials import check_support
    mesh = matgrasp.load_mesh(bundled_objects()["box"])
    pl = placement_for(mesh, "box")
    with pytest.warns(UserWarning, match="planned for support None"):
        check_support(matgrasp.plan_grasps(mesh, seed=0, max_seeds=8), pl)
    import warnings
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        gs = plan_for_placement(mesh, pl, max_seeds=8)
        check_support(gs, pl)   # the fingers' 5 mm clearance is the same table
    assert gs.info["parameters"]["support"][3] == pytest.approx(pl.pose.offset + 0.005)


def test_robustness_shares_and_limits():
    from matgrasp.planning.robustness import with_robustness
    mesh = box_mesh()
    gs = matgrasp.plan_grasps(mesh, seed=0, max_seeds=16)
    fc = gs.force_closure
    assert fc.sum() > 3 and np.isnan(gs.robustness).all()   # not computed by the planner
    rob = with_robustness(gs, mesh, shift=0.01).robustness
    assert set(np.unique(rob)) <= {0.0, 0.25, 0.5, 0.75, 1.0}
    assert (rob[~fc] == 0).all()
    # a shift far below the trial's bisection tolerance changes nothing; one of 30 cm
    # leaves the hand beside the 10 cm box: no contact, nothing holds
    assert with_robustness(gs, mesh, shift=1e-7).robustness[fc].mean() > 0.95
    assert (with_robustness(gs, mesh, shift=0.3).robustness == 0).all()
    with pytest.raises(ValueError, match="another object"):
        with_robustness(gs, box_mesh(0.05, 0.03, 0.025))


def test_robustness_trials_follow_the_plans_trial_rules():
    # A flat jaw is force closure only with patch contacts (planned with patch_grid=3): the
    # shifted trials use the plan's rules, so a shift far below the bisection tolerance keeps
    # its grasps force closure (with point contacts none would be: a flat pad touches at one point).
    from matgrasp.planning.robustness import with_robustness
    mesh = box_mesh()
    gs = matgrasp.plan_grasps(mesh, hand="parallel_jaw", seed=0, max_seeds=16, patch_grid=3)
    fc = gs.force_closure
    assert fc.sum() > 3
    assert with_robustness(gs, mesh, "parallel_jaw", shift=1e-7).robustness[fc].mean() > 0.95
    point = matgrasp.plan_grasps(mesh, hand="parallel_jaw", seed=0, max_seeds=16, patch_grid=0)
    assert point.force_closure.sum() < fc.sum() / 2      # what point contacts would have made of them


def test_graspset_keeps_robustness_through_subset_and_files(tmp_path):
    from matgrasp.planning.graspset import GraspSet
    from matgrasp.planning.robustness import with_robustness
    mesh = box_mesh()
    gs = with_robustness(matgrasp.plan_grasps(mesh, seed=0, max_seeds=8), mesh)
    for ext in ("json", "npz"):
        back = GraspSet.load(gs.save(tmp_path / f"g.{ext}"))
        assert back == gs
        assert np.array_equal(back.robustness, gs.robustness)
    rows = gs.best(3)
    assert np.array_equal(gs.subset(rows).robustness, gs.robustness[rows])
    # a file written before robustness existed loads with NaN
    import json
    d = json.loads((tmp_path / "g.json").read_text())
    del d["robustness"]
    (tmp_path / "old.json").write_text(json.dumps(d))
    assert np.isnan(GraspSet.load(tmp_path / "old.json").robustness).all()


def test_selection_ranks_robust_grasps_first():
    import dataclasses
    pytest.importorskip("pinocchio")
    from matgrasp.robot import load_robot, select_grasps, standard_scene
    mesh = box_mesh()
    gs = matgrasp.plan_grasps(mesh, seed=0, max_seeds=16)
    fc = np.flatnonzero(gs.force_closure)
    by_eps = fc[np.argsort(-gs.epsilon[fc])]
    rob = np.zeros(len(gs))
    rob[by_eps] = np.linspace(0, 1, len(by_eps))    # the least epsilon is the most robust
    scene = standard_scene()
    robot = load_robot()
    plain = select_grasps(gs, scene.object_pose(), robot, ik=None)
    ranked = select_grasps(dataclasses.replace(gs, robustness=rob), scene.object_pose(), robot, ik=None)
    assert list(plain.index) == list(by_eps)
    assert list(ranked.index) == list(by_eps[::-1])


def test_symmetric_lookalike_pose_is_turned_to_stand_as_placed():
    # The box on its end looks the same turned over (a half turn about its centre): perception
    # may return either pose; only the one with the planned "up" pointing up fits the grasps.
    from matgrasp.execution.placement import placement_for, upright_equivalent
    from matgrasp.perception.symmetry import axis_angle, detect_symmetry
    mesh = matgrasp.load_mesh(bundled_objects()["box"])
    pl = placement_for(mesh, "box")
    from types import SimpleNamespace
    centre = np.asarray(matgrasp.prepare(mesh).centroid)
    sym = detect_symmetry(SimpleNamespace(vertices=np.asarray(mesh.vertices), faces=np.asarray(mesh.faces),
                                          centroid=centre))
    assert len(sym.rotations) >= 2
    truth = pl.object_pose((0.25, 0.66), 0.3, 0.95)
    flip = np.eye(4)
    flip[:3, :3] = axis_angle([0, 0, 1], np.pi)       # about the box's long axis, through its centre
    flip[:3, 3] = centre - flip[:3, :3] @ centre
    seen = truth @ flip
    assert (seen[:3, :3] @ pl.pose.normal)[2] < -0.99      # turned over
    fixed = upright_equivalent(seen, sym, pl)
    assert (fixed[:3, :3] @ pl.pose.normal)[2] > 0.99
    # the same box in the same place: truth composed with one of its symmetries
    relative = np.linalg.inv(truth) @ fixed
    assert min(np.abs(relative - S).max() for S in sym.transforms()) < 1e-6
    assert upright_equivalent(truth, None, pl) is not None


def test_approach_posture_clears_the_table_and_closing_starts_from_it(tmp_path):
    # The bundled bottle lying on its side: grasps at table height need fingers curled off the
    # table while the hand approaches. Every placed hand in its approach posture has all its
    # shapes' corners above the table; with the open hand some go under; each DoF closes from
    # its approach value onward (the ARMAR hand closes with +q); without a table the approach
    # posture is the open hand.
    from matgrasp.planning.graspset import GraspSet
    mesh = matgrasp.load_mesh(bundled_objects()["bottle"])
    lying = min(resting_poses(mesh), key=lambda r: r.com_height)
    hand = matgrasp.load_hand("armar3_right")

    def lowest(pose, q):
        return lowest_above(hand, pose, q, lying.normal, lying.offset)

    gs = matgrasp.plan_grasps(mesh, support=lying, seed=0, plane_normal_approaches=True)
    placed = np.flatnonzero(gs.status != "support_collision")
    assert gs.force_closure.sum() >= 10
    assert min(lowest(gs.poses[g], gs.approach_joint_values[g]) for g in placed) >= -1e-6
    curled = [g for g in placed if np.any(gs.approach_joint_values[g] != hand.open_preshape())]
    assert len(curled) > 0
    assert min(lowest(gs.poses[g], hand.open_preshape()) for g in curled) < -0.002
    fc = np.flatnonzero(gs.force_closure)
    assert np.all(gs.joint_values[fc] >= gs.approach_joint_values[fc] - 1e-9)
    free = matgrasp.plan_grasps(mesh, seed=0, max_seeds=8)
    assert np.array_equal(free.approach_joint_values, np.tile(hand.open_preshape(), (len(free), 1)))
    back = GraspSet.load(gs.save(tmp_path / "g.npz"))
    assert np.array_equal(back.approach_joint_values, gs.approach_joint_values)


def test_a_gripper_stopped_by_the_table_is_lifted_until_its_closed_pads_clear_it():
    # A 10 x 4 x 2.5 cm bar lying flat, the table 2 mm under it, and the 2F-85-sized gripper
    # from straight above: its four-bar swings the pads down toward the table as they close,
    # so placed with the pads just off the table every closing stops on it. Lifted until the
    # posture it closes to against the bar alone clears the table, each top-down grasp that is
    # force closure without a table (4 of 96, measured) is force closure again, the hand
    # higher than where it was placed and no shape below the table.
    V, F = shapes.box(0.05, 0.02, 0.0125)
    mesh = matgrasp.load_mesh((V, F))
    hand = matgrasp.load_hand("robotiq_2f85")
    kw = dict(top_down=[0, 0, 1], plane_normal_approaches=True, max_seeds=16, patch_grid=3, threads=1)
    table = ([0, 0, 1], -0.0125 - 0.002)
    free = matgrasp.plan_grasps(mesh, hand=hand, **kw)
    stopped = matgrasp.plan_grasps(mesh, hand=hand, support=table, lift_off_support=False, **kw)
    lifted = matgrasp.plan_grasps(mesh, hand=hand, support=table, **kw)
    assert lifted.info["parameters"]["lift_off_support"] and not stopped.info["parameters"]["lift_off_support"]
    down = np.flatnonzero((free.approaches[:, 2] < -0.99) & free.force_closure)
    assert len(down) >= 2
    assert not stopped.force_closure[down].any()
    assert lifted.force_closure[down].all()
    assert np.all(lifted.poses[down, 2, 3] > stopped.poses[down, 2, 3] + 0.005)
    # grasps that were force closure where placed keep that pose
    kept = np.flatnonzero(stopped.force_closure)
    assert np.array_equal(lifted.poses[kept], stopped.poses[kept])
    for g in down:
        assert lowest_above(hand, lifted.poses[g], lifted.joint_values[g], *table) >= -1e-9


@pytest.mark.parametrize("counts, passes, kept", [
    ((150,), ["first"], "first"),                               # enough: no fallback
    ((20, 120), ["first", "tilted"], "tilted"),                 # the leaning pass suffices
    ((20, 40, 300), ["first", "tilted", "every"], "every"),     # every seed, which found more
    ((20, 60, 30), ["first", "tilted", "every"], "tilted"),     # every seed found fewer: kept out
])
def test_plan_for_placement_falls_back_to_leaning_then_every_seed(monkeypatch, counts, passes, kept):
    # The passes' order and which is kept, with plan_grasps replaced by a recorder that
    # returns a set with the given number of force-closure grasps per pass.
    from types import SimpleNamespace
    from matgrasp.execution import placement as P
    calls = []

    def fake_plan(mesh, **kw):
        name = ("every" if kw["max_seeds"] is None else "tilted" if kw.get("top_down_tilt") else "first")
        calls.append((name, kw))
        return SimpleNamespace(force_closure=np.ones(counts[len(calls) - 1], bool), name=name)

    monkeypatch.setattr(matgrasp, "plan_grasps", fake_plan)
    mesh = box_mesh()
    gs = P.plan_for_placement(mesh, P.Placement(pose_with_up(mesh)), robustness=False)
    assert [c[0] for c in calls] == passes and gs.name == kept
    if len(calls) > 1:
        tilted = calls[1][1]
        assert tilted["top_down_tilt"] == P.TABLE_TILT and tilted["top_down_rolls"] == P.TABLE_TILT_ROLLS
        assert tilted["max_seeds"] == P.TABLE_MAX_SEEDS
    calls.clear()
    P.plan_for_placement(mesh, P.Placement(pose_with_up(mesh)), robustness=False, top_down_rolls=4)
    assert [c[0] for c in calls] == ["first"]  # a caller's own rolls turn the fallbacks off
