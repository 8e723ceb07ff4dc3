"""Recognition on rendered stereo frames with known answers: objects at known poses are found
within tolerance, several in one view each, and an unknown or mirrored object is not forced
onto a model."""

import numpy as np
import pytest

import perception_frames as pf  # sets MUJOCO_GL before mujoco is first imported

pytest.importorskip("cv2")
pytest.importorskip("mujoco")

import matgrasp  # noqa: E402
from matgrasp.perception import ObjectDatabase, pair_regions, segment  # noqa: E402
from matgrasp.perception import metrics as M  # noqa: E402
from matgrasp.perception import ppf_baseline as B  # noqa: E402
from matgrasp.resources import bundled_objects  # noqa: E402

TRAINED = ("mug", "box", "bottle", "clown", "tripod")


@pytest.fixture(scope="module")
def world():
    objs = bundled_objects()
    meshes = {}
    for n in ("mug", "box", "bottle", "clown", "dog"):
        m = matgrasp.load_mesh(objs[n])
        meshes[n] = (np.asarray(m.vertices), np.asarray(m.faces))
    meshes["tripod"] = pf.tripod_mesh()
    meshes["tripod_mirrored"] = pf.mirrored(*meshes["tripod"])
    # coarser views than the default (200 x 30 instead of 500 x 36) keep training short;
    # the refinement still converges from them
    db = ObjectDatabase.train({n: meshes[n] for n in TRAINED}, n_directions=200, n_rolls=30)
    r = pf.FrameRenderer(meshes, copies=1)
    yield db, r, meshes
    r.close()


def pose_errors(db, name, est, gt):
    obj = db.object(name)
    return (np.degrees(obj.symmetry.rotation_error(est[:3, :3], gt[:3, :3])),
            1000 * M.centroid_error(est, gt, obj.silhouette.centroid))


@pytest.mark.parametrize("name", TRAINED)
def test_object_at_a_known_pose_is_found_within_tolerance(world, name):
    db, r, _ = world
    for x, y, yaw in ((-0.08, 0.62, 0.4), (0.10, 0.74, 2.5)):
        gt = pf.table_pose(x, y, yaw)
        dets = db.recognize(*r.render([(name, gt, pf.PALETTE["green"])]), r.stereo)
        assert [d.name for d in dets] == [name]
        rot, trans = pose_errors(db, name, dets[0].pose, gt)
        # the goals are 3 mm and 3 deg median; single frames get 2x that margin
        assert rot < 3.0 and trans < 4.0, (rot, trans)
        assert dets[0].score > 0.9
        assert dets[0].symmetry is db.object(name).symmetry


def test_several_objects_in_one_view_are_each_found(world):
    db, r, _ = world
    pl = [("mug", pf.table_pose(-0.12, 0.60, 1.0), pf.PALETTE["red"]),
          ("bottle", pf.table_pose(0.02, 0.72, 0.0), pf.PALETTE["blue"]),
          ("box", pf.table_pose(0.13, 0.58, -0.6), pf.PALETTE["yellow"])]
    dets = db.recognize(*r.render(pl), r.stereo)
    assert sorted(d.name for d in dets) == ["bottle", "box", "mug"]
    for name, gt, _ in pl:
        d = next(d for d in dets if d.name == name)
        rot, trans = pose_errors(db, name, d.pose, gt)
        assert rot < 3.0 and trans < 4.0, (name, rot, trans)


def test_unknown_object_is_reported_unknown(world):
    db, r, _ = world
    for yaw in (0.3, 1.9):
        dets = db.recognize(*r.render([("dog", pf.table_pose(0.0, 0.68, yaw), pf.PALETTE["cyan"])]), r.stereo)
        assert len(dets) == 1 and dets[0].name == "unknown" and dets[0].symmetry is None
        assert dets[0].score < 0.9


def test_mirrored_object_is_not_taken_for_the_original(world):
    db, r, _ = world
    for x, yaw in ((-0.05, 0.5), (0.08, 2.2)):
        seen = db.recognize(*r.render([("tripod", pf.table_pose(x, 0.66, yaw), pf.PALETTE["magenta"])]), r.stereo)
        mirror = db.recognize(*r.render([("tripod_mirrored", pf.table_pose(x, 0.66, yaw), pf.PALETTE["magenta"])]), r.stereo)
        assert [d.name for d in seen] == ["tripod"]
        assert len(mirror) == 1 and mirror[0].name != "tripod"
        # no pose of the tripod explains both images of its mirror image as well as its own
        assert mirror[0].score < seen[0].score - 0.03


def test_regions_pair_across_the_stereo_images(world):
    _, r, meshes = world
    rng = np.random.default_rng(5)
    pl = pf.random_scene(rng, meshes, ["mug", "box", "clown"])
    left, right = r.render(pl)
    pairs = pair_regions(segment(left), segment(right), r.stereo)
    assert sorted(a.colour for a, _ in pairs) == sorted(
        next(k for k, v in pf.PALETTE.items() if v == c) for _, _, c in pl)
    for a, b in pairs:
        assert a.colour == b.colour
        # parallel cameras: epipolar lines are image rows
        assert abs(a.centroid[1] - b.centroid[1]) < 3.0 and a.centroid[0] > b.centroid[0]


def test_stereo_cloud_of_the_baseline_lies_on_table_and_object(world):
    db, r, meshes = world
    gt = pf.table_pose(0.0, 0.66, 0.8)
    left, right = r.render([("box", gt, pf.PALETTE["red"])])
    cloud = B.stereo_point_cloud(left, right, r.stereo)
    above, normal, offset = B.remove_plane(cloud, np.random.default_rng(0))
    # the table plane: level within 1.5 deg, at the table's height under the object within 3 mm
    x, y = gt[:2, 3]
    assert np.degrees(np.arccos(normal[2])) < 1.5
    assert (offset - normal[0] * x - normal[1] * y) / normal[2] == pytest.approx(pf.TABLE_TOP_Z, abs=0.003)
    clusters = B.clusters_over_plane(above, normal)
    centre = gt[:3, :3] @ db.object("box").silhouette.centroid + gt[:3, 3]
    nearest = min(clusters, key=lambda c: np.linalg.norm(c.mean(0) - centre))
    assert np.linalg.norm(nearest.mean(0) - centre) < 0.03
    # half a pixel of disparity noise is ~7.5 mm of depth at 0.85 m (f 530 px, baseline 9 cm):
    # SGBM on a single-coloured, untextured object does about that well
    surf = M._apply(gt, pf.surface_samples_for_tests(*meshes["box"]))
    from matgrasp.perception.symmetry import nearest_distances
    assert np.median(nearest_distances(nearest, surf)) < 0.0075


def test_bad_recognition_input_is_refused(world):
    db, r, _ = world
    img = np.zeros((480, 640, 3), np.uint8)
    with pytest.raises(ValueError, match="left"):
        db.recognize(img[:100], img, r.stereo)
    with pytest.raises(ValueError, match="right"):
        db.recognize(img, img.astype(float), r.stereo)
    with pytest.raises(ValueError, match="min_score"):
        db.recognize(img, img, r.stereo, min_score=2.0)
    assert db.recognize(img, img, r.stereo) == []


def test_upright_prior_keeps_standing_hypotheses(world):
    # How the object was put down (the mug's z axis up): the detection stands that way and is as
    # accurate as without the prior; a prior no hypothesis meets falls back to all of them.
    db, r, _ = world
    gt = pf.table_pose(0.02, 0.68, 1.1)
    frame = r.render([("mug", gt, pf.PALETTE["green"])])
    dets = db.recognize(*frame, r.stereo, upright={"mug": (0.0, 0.0, 1.0)})
    assert [d.name for d in dets] == ["mug"]
    assert (dets[0].pose[:3, :3] @ [0.0, 0.0, 1.0])[2] > np.cos(np.pi / 4)
    rot, trans = pose_errors(db, "mug", dets[0].pose, gt)
    assert rot < 3.0 and trans < 4.0, (rot, trans)
    assert len(db.recognize(*frame, r.stereo, upright={"mug": (1.0, 0.0, 0.0)})) == 1


def test_a_box_partly_hidden_behind_a_bottle_is_still_found(world):
    """The box ~72 % visible behind the bottle (as the left eye sees it): its cut silhouette's
    nearest views in the universal eigenspace are other objects', so the region, cut along more
    than 5 % of its outline, is tried against the 8 nearest objects with 2 more views each
    (recognize's occluded_candidates, occluded_extra_views). Without that it scores an IoU of
    0.84 and is reported unknown. The hidden quarter leaves the pose loose: the fit found is
    turned ~60 deg about the vertical with its centroid ~5 mm off, the visible outline matched."""
    db, r, _ = world
    pl = [("bottle", pf.table_pose(-0.06322, 0.51906, 1.80803), pf.PALETTE["magenta"]),
          ("box", pf.table_pose(-0.03451, 0.61471, 2.8573), pf.PALETTE["green"])]
    left, right = r.render(pl)
    dets = {d.colour: d for d in db.recognize(left, right, r.stereo)}
    assert dets["magenta"].name == "bottle"
    box = dets["green"]
    assert box.name == "box" and box.score > 0.9
    _, trans = pose_errors(db, "box", box.pose, pl[1][1])
    assert trans < 8.0, trans
    # the same frame without the cut-silhouette rule: unknown, never another object
    plain = {d.colour: d for d in db.recognize(left, right, r.stereo, occlusion_threshold=1.0)}
    assert plain["green"].name in ("box", "unknown")


def test_recognize_refuses_bad_occlusion_settings(world):
    db, r, _ = world
    left, right = r.render([("box", pf.table_pose(0.0, 0.65, 0.3), pf.PALETTE["green"])])
    for kw in (dict(occlusion_threshold=1.5), dict(occluded_candidates=0), dict(occluded_extra_views=-1),
               dict(occluded_upright_yaws=-1)):
        with pytest.raises(ValueError):
            db.recognize(left, right, r.stereo, **kw)


def test_rotation_taking_an_up_axis_to_the_vertical():
    # the upright hypotheses stand an object on each of its up axes: the least rotation taking
    # the axis to +z, also for the axis pointing straight down (half a turn)
    from matgrasp.planning.resting import rotation_to_z
    z = np.array([0.0, 0.0, 1.0])
    rng = np.random.default_rng(3)
    axes = list(rng.normal(size=(20, 3))) + [z, -z, np.array([1.0, 0.0, 0.0]), np.array([0.0, -1e-9, -1.0])]
    for a in axes:
        a = a / np.linalg.norm(a)
        R = rotation_to_z(a)
        np.testing.assert_allclose(R @ a, z, atol=1e-9)
        np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-9)
        assert np.linalg.det(R) == pytest.approx(1.0, abs=1e-9)
        # the least rotation: its angle is the angle between the two
        angle = np.arccos(np.clip((np.trace(R) - 1) / 2, -1, 1))
        assert angle == pytest.approx(np.arccos(np.clip(a @ z, -1, 1)), abs=1e-6)


def test_upright_hypotheses_alone_find_a_cut_silhouette(world, monkeypatch):
    """With the objects' up axes given (as execution gives its resting poses' normals), a cut
    region is also tried standing on each up axis at occluded_upright_yaws yaws. With every view
    hypothesis spoiled (put 30 cm off), those alone find the box ~72 % visible behind the bottle;
    without them it is unknown, never another object."""
    from matgrasp.perception import recognition as R
    db, r, _ = world
    pl = [("bottle", pf.table_pose(-0.06322, 0.51906, 1.80803), pf.PALETTE["magenta"]),
          ("box", pf.table_pose(-0.03451, 0.61471, 2.8573), pf.PALETTE["green"])]
    left, right = r.render(pl)
    original = R._initial_pose

    def spoiled(*args):
        pose = original(*args)
        pose[:3, 3] += [0.3, 0.0, 0.0]
        return pose
    monkeypatch.setattr(R, "_initial_pose", spoiled)
    up = {n: (0.0, 0.0, 1.0) for n in TRAINED}
    box = {d.colour: d for d in db.recognize(left, right, r.stereo, upright=up)}["green"]
    assert box.name == "box" and box.score > 0.9 and box.view_index == -1
    _, trans = pose_errors(db, "box", box.pose, pl[1][1])
    assert trans < 8.0, trans
    none = {d.colour: d for d in db.recognize(left, right, r.stereo, upright=up, occluded_upright_yaws=0)}["green"]
    assert none.name == "unknown"
