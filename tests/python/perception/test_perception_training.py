"""Offline stage of the perception: views, normalisation, eigenspaces, symmetry detection and
the database's save/load. No rendering by MuJoCo here: silhouettes are drawn by fillPoly."""

import numpy as np
import pytest

cv2 = pytest.importorskip("cv2")

import perception_frames as pf  # noqa: E402

import matgrasp  # noqa: E402
from matgrasp.perception import ObjectDatabase, SilhouetteModel, TrainOptions, detect_symmetry  # noqa: E402
from matgrasp.perception.eigenspace import Eigenspace  # noqa: E402
from matgrasp.perception.symmetry import axis_angle  # noqa: E402
from matgrasp.perception.views import (look_rotation, normalise, render_direction_contours,  # noqa: E402
                                       roll, training_views, view_rotations)
from matgrasp.resources import bundled_objects  # noqa: E402


def model(name):
    m = matgrasp.load_mesh(bundled_objects()[name])
    return SilhouetteModel(np.asarray(m.vertices), np.asarray(m.faces))


def test_centroid_and_diameter_of_a_box_are_exact():
    m = SilhouetteModel(*pf.box_mesh((0, 0, 0), (0.1, 0.06, 0.04)))
    assert m.centroid == pytest.approx([0.05, 0.03, 0.02], abs=1e-12)
    assert m.diameter == pytest.approx(np.sqrt(0.1 ** 2 + 0.06 ** 2 + 0.04 ** 2), abs=1e-12)
    # seen head-on from a camera on its axis, only the near face (z = 0) is front-facing:
    # the silhouette edges are that face's four outline edges, not its diagonal
    pose = np.eye(4)
    pose[:3, 3] = (-0.05, -0.03, 0.5)
    gen = m.contour_generator(pose)
    expected = [[0.05, 0, 0], [0, 0.03, 0], [0.1, 0.03, 0], [0.05, 0.06, 0]]
    assert sorted(map(tuple, gen.round(12))) == sorted(map(tuple, np.round(expected, 12)))


def test_rendered_box_area_matches_its_projection():
    m = SilhouetteModel(*pf.box_mesh((-0.05, -0.03, -0.02), (0.05, 0.03, 0.02)))
    pose = np.eye(4)
    pose[:3, 3] = (0, 0, 0.5)
    K = np.array([[500.0, 0, 99.5], [0, 500.0, 99.5], [0, 0, 1]])
    mask = m.render(pose, K, (200, 200))
    # front face at z = 0.48: 0.1 x 0.06 m -> 104.2 x 62.5 px; the outline may add a pixel
    area = 500 * 0.1 / 0.48 * 500 * 0.06 / 0.48
    assert area <= np.count_nonzero(mask) <= area + 2 * (104.2 + 62.5) + 4


def test_normalised_view_ignores_position_and_scale():
    a = [np.array([[10, 10], [50, 12], [40, 60], [12, 40]], float)]
    b = [c * 2.7 + (100, -30) for c in a]
    other = [np.array([[10, 10], [50, 10], [50, 20], [10, 20]], float)]
    va, vb, vo = normalise(a, 32), normalise(b, 32), normalise(other, 32)
    assert np.linalg.norm(va) == pytest.approx(1.0, abs=1e-5) and abs(va.mean()) < 1e-6
    assert va @ vb > 0.99
    assert va @ vo < 0.8


def test_roll_of_a_view_is_a_rotation_of_its_image():
    """Rotating the object about the optical axis through its centroid rotates the image
    about the principal point, so training rolls one rendered contour."""
    m = model("mug")
    d = np.array([0.3, -0.5, 0.6])
    views, rots, offsets = training_views(m, 1, 8, 32)  # a 1-point Fibonacci sphere: (0,0,1)-ish
    assert np.allclose(rots, view_rotations(1, 8))
    # the centroid offset turns with the roll, its length stays
    assert np.allclose(np.linalg.norm(offsets, axis=1), np.linalg.norm(offsets[0]), atol=1e-12)
    for k in (1, 3, 6):
        direct = normalise(render_direction_contours(m, rots[k], 530.0, 0.75), 32)
        assert views[k] @ direct > 0.97
    r = roll(0.4) @ look_rotation(d)
    assert np.allclose(r @ r.T, np.eye(3)) and np.linalg.det(r) == pytest.approx(1.0)
    # the camera looks at the object: the viewing direction maps to -z of the camera
    assert look_rotation(d) @ (d / np.linalg.norm(d)) == pytest.approx([0, 0, -1])


def test_eigenspace_finds_a_stored_view_and_its_neighbour():
    m = model("box")
    views, _, _ = training_views(m, 60, 12, 32)
    space = Eigenspace.fit(views, 20)
    assert space.basis.shape == (20, 1024)
    assert np.allclose(space.basis @ space.basis.T, np.eye(20), atol=1e-4)
    for i in (0, 100, 555):
        idx, dist = space.nearest(space.project(views[i])[0], k=1)
        # the view itself, or a symmetric twin (the box looks the same turned by 180 deg)
        assert dist[0] < 1e-6 or views[idx[0]] @ views[i] > 0.999


@pytest.mark.parametrize("name,label,count", [("bottle", "continuous", 1), ("box", "finite(4)", 4),
                                              ("mug", "none", 1), ("star", "finite(10)", 10)])
def test_detected_symmetries_of_the_bundled_objects(name, label, count):
    s = detect_symmetry(model(name))
    assert s.label == label and len(s.rotations) == count
    if name == "bottle":
        assert s.axis == pytest.approx([0, 0, 1])
    if name == "box":  # the identity and half turns about x, y and z
        angles = sorted(np.degrees(np.arccos(np.clip((np.trace(r) - 1) / 2, -1, 1))) for r in s.rotations)
        assert angles == pytest.approx([0, 180, 180, 180], abs=0.5)


def _orthonormality_error(rotations) -> float:
    return max(float(np.abs(r @ r.T - np.eye(3)).max()) for r in rotations)


def test_symmetry_rotations_are_projected_onto_rotations():
    from matgrasp.perception.symmetry import ObjectSymmetry
    drifted = axis_angle([0, 0, 1], 0.3) * (1 + 2e-4)            # 2e-4 off, as a long closure drifts
    sym = ObjectSymmetry(np.zeros(3), np.array([np.eye(3), drifted]))
    assert _orthonormality_error(sym.transforms()[:, :3, :3]) < 1e-12
    assert np.linalg.det(sym.rotations[1]) == pytest.approx(1.0, abs=1e-12)
    assert sym.rotations[1] == pytest.approx(axis_angle([0, 0, 1], 0.3), abs=1e-9)   # the same turn


def test_a_long_group_closure_stays_orthonormal(shared_meshes):
    # the shared star's near-symmetries do not close: the closure stops at its cap of 48
    # products, which drifted 2e-4 from orthonormal before each was projected
    star = [p for p in shared_meshes if p.stem == "star"]
    if not star:
        pytest.skip("../shared/meshes has no star")
    mesh = matgrasp.load_mesh(star[0], target_size=0.12)
    sym = detect_symmetry(SilhouetteModel(np.asarray(mesh.vertices), np.asarray(mesh.faces)))
    assert len(sym.rotations) > 10 and _orthonormality_error(sym.rotations) < 1e-12


def test_chiral_tripod_has_no_symmetry_and_errors_count_modulo_symmetry():
    assert detect_symmetry(SilhouetteModel(*pf.tripod_mesh())).label == "none"
    box = detect_symmetry(model("box"))
    tilt = axis_angle([1, 0, 0], np.radians(4.0))
    assert box.rotation_error(axis_angle([0, 0, 1], np.pi), np.eye(3)) == pytest.approx(0, abs=1e-6)
    assert np.degrees(box.rotation_error(tilt @ axis_angle([0, 1, 0], np.pi), np.eye(3))) == pytest.approx(4, abs=1e-6)
    bottle = detect_symmetry(model("bottle"))
    assert bottle.rotation_error(axis_angle([0, 0, 1], 1.1), np.eye(3)) == pytest.approx(0, abs=1e-6)
    assert np.degrees(bottle.rotation_error(tilt, np.eye(3))) == pytest.approx(4, abs=1e-6)


def test_database_saves_and_loads_with_content_hashes(tmp_path):
    box = matgrasp.load_mesh(bundled_objects()["box"])
    meshes = {"box": box, "tripod": pf.tripod_mesh()}
    db = ObjectDatabase.train(meshes, n_directions=40, n_rolls=12, universal_dims=12, object_dims=10)
    assert db.names == ["box", "tripod"]
    assert db.object("box").mesh_hash == matgrasp.mesh_hash(box)
    assert db.universal.coords.shape == (2 * 40 * 12, 12) and len(db.labels) == 960
    path = tmp_path / "objects.npz"
    db.save(path)
    back = ObjectDatabase.load(path)
    assert back.names == db.names and back.options == db.options
    for a, b in zip(db.objects, back.objects):
        assert a.mesh_hash == b.mesh_hash and a.symmetry.label == b.symmetry.label
        assert np.array_equal(a.rotations, b.rotations) and np.array_equal(a.eigenspace.coords, b.eigenspace.coords)
    assert np.array_equal(db.universal.coords, back.universal.coords)
    np.savez(tmp_path / "other.npz", x=np.zeros(3))
    with pytest.raises(ValueError, match="path"):
        ObjectDatabase.load(tmp_path / "other.npz")


def test_bad_training_input_is_refused():
    with pytest.raises(ValueError, match="n_rolls"):
        TrainOptions(n_rolls=0)
    with pytest.raises(ValueError, match="meshes"):
        ObjectDatabase.train({})
    with pytest.raises(ValueError, match="meshes"):
        ObjectDatabase.train({"unknown": pf.tripod_mesh()})
    with pytest.raises(ValueError, match="faces"):
        SilhouetteModel(np.zeros((3, 3)), np.array([[0, 1, 5]]))
