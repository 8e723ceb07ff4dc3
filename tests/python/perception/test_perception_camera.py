"""The rendered test frames agree with the shared camera model: a known 3D point lands on the
pixel the pinhole model predicts, and the fillPoly silhouette of a mesh matches MuJoCo's."""

import numpy as np
import pytest

import perception_frames as pf  # sets MUJOCO_GL before mujoco is first imported

cv2 = pytest.importorskip("cv2")
pytest.importorskip("mujoco")

import matgrasp  # noqa: E402
from matgrasp.perception import SilhouetteModel, pair_regions, segment  # noqa: E402
from matgrasp.resources import bundled_objects  # noqa: E402


@pytest.fixture(scope="module")
def scene():
    mug = matgrasp.load_mesh(bundled_objects()["mug"])
    meshes = {"marker": pf.sphere_mesh(0.004), "mug": (np.asarray(mug.vertices), np.asarray(mug.faces))}
    r = pf.FrameRenderer(meshes, copies=3)
    yield r, meshes
    r.close()


def test_head_cameras_are_armar_wide_and_look_at_the_table():
    st = pf.head_stereo_camera()
    assert st.baseline == pytest.approx(0.09, abs=1e-12)
    assert (st.left.width, st.left.height, st.left.fx) == (640, 480, 530.0)
    # the optical axis meets the table top 0.6-0.8 m in front of the robot
    c, z = st.left.pose[:3, 3], st.left.pose[:3, 2]
    hit = c + z * (pf.TABLE_TOP_Z - c[2]) / z[2]
    assert 0.6 < hit[1] < 0.8


def test_known_points_project_to_the_rendered_pixel(scene):
    r, _ = scene
    points = np.array([[0.0, 0.65, 1.0], [-0.12, 0.55, 0.97], [0.14, 0.80, 1.05]])
    pl = []
    for p, colour in zip(points, ("red", "green", "blue")):
        pose = np.eye(4)
        pose[:3, 3] = p
        pl.append(("marker", pose, pf.PALETTE[colour]))
    for image, cam in zip(r.render(pl), (r.stereo.left, r.stereo.right)):
        regions = {reg.colour: reg for reg in segment(image, min_area=10)}
        for p, colour in zip(points, ("red", "green", "blue")):
            # a 4 mm ball's image centroid sits within 0.01 px of its centre's projection
            # at these distances, so the tolerance is the renderer's and the model's
            assert np.linalg.norm(regions[colour].centroid - cam.project(p)[0]) < 1.0, colour


def test_triangulated_marker_within_a_few_millimetres(scene):
    r, _ = scene
    pose = np.eye(4)
    pose[:3, 3] = (0.05, 0.70, 1.0)
    left, right = r.render([("marker", pose, pf.PALETTE["red"])])
    pairs = pair_regions(segment(left, min_area=10), segment(right, min_area=10), r.stereo)
    assert len(pairs) == 1
    p = r.stereo.triangulate(pairs[0][0].centroid, pairs[0][1].centroid)[0]
    # 0.1 px of centroid error is ~1.5 mm of depth at 0.85 m with a 90 mm baseline
    assert np.linalg.norm(p - pose[:3, 3]) < 0.003


def test_fillpoly_silhouette_matches_the_mujoco_rendering(scene):
    r, meshes = scene
    pose = pf.table_pose(0.03, 0.68, 0.7)
    left, right = r.render([("mug", pose, pf.PALETTE["yellow"])])
    model = SilhouetteModel(*meshes["mug"])
    for image, cam in zip((left, right), (r.stereo.left, r.stereo.right)):
        region = segment(image)[0]
        mine = model.render(np.linalg.inv(cam.pose) @ pose, cam.K, (cam.height, cam.width)) > 0
        seen = region.mask > 0
        # fillConvexPoly also sets pixels its edges only graze, so the two masks may differ
        # on the outline, by one pixel at most, and nowhere else
        ring = cv2.dilate(region.mask, np.ones((3, 3), np.uint8)) > 0
        core = cv2.erode(region.mask, np.ones((3, 3), np.uint8)) > 0
        assert np.all(ring[mine]) and np.all(mine[core])
        assert np.count_nonzero(mine & seen) / np.count_nonzero(mine | seen) > 0.95
        ys, xs = np.nonzero(mine)
        assert np.linalg.norm(region.centroid - (xs.mean(), ys.mean())) < 0.5


def test_coverage_silhouette_matches_the_mujoco_rendering_closer(scene):
    """The IoU score's silhouette (pixels at least half covered, from 4 x 4 samples per pixel)
    against MuJoCo's (pixel centres): the two rules disagree only where the outline passes
    near a pixel's centre, so on a few outline pixels, never inside or outside the ring."""
    from matgrasp.perception.refine import _render_pixel_centres

    r, meshes = scene
    pose = pf.table_pose(0.03, 0.68, 0.7)
    left, right = r.render([("mug", pose, pf.PALETTE["yellow"])])
    model = SilhouetteModel(*meshes["mug"])
    for image, cam in zip((left, right), (r.stereo.left, r.stereo.right)):
        region = segment(image)[0]
        t_co = np.linalg.inv(cam.pose) @ pose
        mine = _render_pixel_centres(model, t_co, cam.K, (cam.height, cam.width), (0, 0))
        seen = region.mask > 0
        ring = cv2.dilate(region.mask, np.ones((3, 3), np.uint8)) > 0
        core = cv2.erode(region.mask, np.ones((3, 3), np.uint8)) > 0
        assert np.all(ring[mine]) and np.all(mine[core])
        iou = np.count_nonzero(mine & seen) / np.count_nonzero(mine | seen)
        assert iou > 0.99  # 0.995-0.997 here; fillConvexPoly's grazing rule gets 0.967-0.970
        # a window around the object's upper left part is that crop of the full image
        ys, xs = np.nonzero(mine)
        x0, y0 = int(xs.min()) - 5, int(ys.min()) - 5
        window = _render_pixel_centres(model, t_co, cam.K, (40, 60), (x0, y0))
        np.testing.assert_array_equal(window, mine[y0:y0 + 40, x0:x0 + 60])
        assert 0 < np.count_nonzero(window) < window.size
