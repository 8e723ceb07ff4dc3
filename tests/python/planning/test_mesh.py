"""Mesh import, repair, validation and sampling through the Python API."""

import numpy as np
import pytest

import matgrasp
import shapes
from mesh_files import write_dae
from conftest import shared_mesh_paths


def write_obj(path, V, F):
    with open(path, "w") as f:
        for v in V:
            f.write("v %.17g %.17g %.17g\n" % tuple(v))
        for t in F:
            f.write("f %d %d %d\n" % tuple(np.asarray(t) + 1))


def write_stl(path, V, F):
    with open(path, "w") as f:
        f.write("solid t\n")
        for t in F:
            a, b, c = V[t]
            n = np.cross(b - a, c - a)
            n /= np.linalg.norm(n)
            f.write("facet normal %g %g %g\n outer loop\n" % tuple(n))
            for p in (a, b, c):
                f.write("  vertex %.17g %.17g %.17g\n" % tuple(p))
            f.write(" endloop\nendfacet\n")
        f.write("endsolid t\n")


def test_box_from_arrays_reports_exact_volume_and_bbox():
    V, F = shapes.box(1.0, 0.75, 0.5)
    m = matgrasp.load_mesh((V, F))
    r = matgrasp.validate_mesh(m)
    assert r.closed and r.manifold and r.oriented and r.outward
    assert r.components == 1
    assert r.volume == pytest.approx(2 * 1.5 * 1.0, rel=1e-12)
    assert r.area == pytest.approx(2 * (2 * 1.5 + 2 * 1 + 1.5 * 1), rel=1e-12)
    np.testing.assert_allclose(r.bbox_min, [-1, -0.75, -0.5])
    np.testing.assert_allclose(r.bbox_max, [1, 0.75, 0.5])


def test_inward_mesh_is_flipped_outward():
    V, F = shapes.box()
    m = matgrasp.load_mesh((V, F[:, ::-1]))
    assert m.report.flipped_faces == len(F)
    assert matgrasp.validate_mesh(m).volume == pytest.approx(3.0)


def test_inconsistent_faces_are_made_consistent():
    V, F = shapes.box()
    F = F.copy()
    F[3] = F[3, ::-1]  # one face against its neighbours
    raw = matgrasp.validate_mesh((V, F))
    assert not raw.oriented and raw.misoriented_edges == 3
    m = matgrasp.load_mesh((V, F))
    r = matgrasp.validate_mesh(m)
    assert r.oriented and r.outward and r.volume == pytest.approx(3.0)


def test_stl_soup_is_welded(tmp_path):
    V, F = shapes.box()
    p = tmp_path / "box.stl"
    write_stl(p, V, F)
    m = matgrasp.load_mesh(p)
    assert m.vertices.shape == (8, 3) and m.faces.shape == (12, 3)
    assert m.report.merged_vertices == 36 - 8
    assert matgrasp.validate_mesh(m).closed


def test_units_and_target_size(tmp_path):
    V, F = shapes.box()
    p = tmp_path / "box.obj"
    write_obj(p, V * 1000, F)  # millimetres
    m = matgrasp.load_mesh(p, units="mm")
    np.testing.assert_allclose(matgrasp.validate_mesh(m).bbox_max, [1, 0.75, 0.5], rtol=1e-12)
    m = matgrasp.load_mesh(p, target_size=0.1)
    r = matgrasp.validate_mesh(m)
    assert (r.bbox_max - r.bbox_min).max() == pytest.approx(0.1, rel=1e-12)


def test_trimesh_like_object_is_accepted():
    class Like:
        def __init__(self, v, f):
            self.vertices, self.faces = v, f

    V, F = shapes.box()
    m = matgrasp.load_mesh(Like(V, F))
    assert matgrasp.validate_mesh(m).volume == pytest.approx(3.0)


def test_degenerate_face_is_dropped_and_duplicate_vertex_merged():
    V, F = shapes.box()
    V2 = np.vstack([V, V[0]])  # a duplicate of vertex 0 ...
    F2 = np.vstack([F, [[0, 8, 1]]])  # ... used only by a zero-area face
    F2[0, 0] = 8  # and by one real face, so the raw mesh has a crack
    m = matgrasp.load_mesh((V2, F2))
    assert m.report.merged_vertices == 1
    assert m.report.removed_degenerate_faces == 1
    assert matgrasp.validate_mesh(m).closed


@pytest.mark.parametrize("fmt", ["obj", "stl", "ply", "off", "gltf", "dae"])
def test_every_supported_format_round_trips_a_box(tmp_path, fmt):
    V, F = shapes.box()
    p = tmp_path / ("box." + fmt)
    if fmt == "obj":
        write_obj(p, V, F)
    elif fmt == "stl":
        write_stl(p, V, F)
    elif fmt == "off":
        p.write_text("OFF\n8 12 0\n" + "".join("%.17g %.17g %.17g\n" % tuple(v) for v in V) +
                     "".join("3 %d %d %d\n" % tuple(t) for t in F))
    elif fmt == "ply":
        p.write_text("ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\n"
                     "property float z\nelement face 12\nproperty list uchar int vertex_indices\n"
                     "end_header\n" + "".join("%.17g %.17g %.17g\n" % tuple(v) for v in V) +
                     "".join("3 %d %d %d\n" % tuple(t) for t in F))
    elif fmt == "gltf":
        import base64, json
        blob = V.astype(np.float32).tobytes() + F.astype(np.uint32).tobytes()
        doc = {
            "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
            "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
            "buffers": [{"byteLength": len(blob),
                         "uri": "data:application/octet-stream;base64," + base64.b64encode(blob).decode()}],
            "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 96},
                            {"buffer": 0, "byteOffset": 96, "byteLength": 144}],
            "accessors": [
                {"bufferView": 0, "componentType": 5126, "count": 8, "type": "VEC3",
                 "min": V.min(0).tolist(), "max": V.max(0).tolist()},
                {"bufferView": 1, "componentType": 5125, "count": 36, "type": "SCALAR"}],
        }
        p.write_text(json.dumps(doc))
    elif fmt == "dae":
        write_dae(p, V, F)
    m = matgrasp.load_mesh(p)
    r = matgrasp.validate_mesh(m)
    assert r.closed and r.outward
    assert r.volume == pytest.approx(3.0, rel=1e-6)  # float32 storage in PLY/glTF/DAE
    # in the file's own frame: a COLLADA Z_UP file is not turned into assimp's Y-up
    np.testing.assert_allclose(r.bbox_min, V.min(0), atol=1e-6)
    np.testing.assert_allclose(r.bbox_max, V.max(0), atol=1e-6)


# An L-shaped prism, 60 x 60 mm with a 30 x 30 mm notch, 30 mm tall: each end face one concave
# hexagon (the notch's corner is reflex), the sides quads. A fan from the first corner covers the
# notch and its triangles cross; ear clipping gives the solid exactly (2.7e-5 m^3), unrepaired.
L_OUTLINE = [(0, 0), (0.06, 0), (0.06, 0.03), (0.03, 0.03), (0.03, 0.06), (0, 0.06)]


def l_prism():
    V = [(x, y, 0.0) for x, y in L_OUTLINE] + [(x, y, 0.03) for x, y in L_OUTLINE]
    bottom, top = [5, 4, 3, 2, 1, 0], [6, 7, 8, 9, 10, 11]
    sides = [[i, (i + 1) % 6, (i + 1) % 6 + 6, i + 6] for i in range(6)]
    return np.array(V), [bottom, top] + sides


@pytest.mark.parametrize("fmt", ["obj", "off", "ply"])
def test_concave_polygons_are_ear_clipped_not_fanned(tmp_path, fmt):
    V, polys = l_prism()
    p = tmp_path / f"l.{fmt}"
    verts = "".join("%.17g %.17g %.17g\n" % tuple(v) for v in V)
    if fmt == "obj":
        p.write_text("".join("v %.17g %.17g %.17g\n" % tuple(v) for v in V) +
                     "".join("f " + " ".join(str(i + 1) for i in poly) + "\n" for poly in polys))
    elif fmt == "off":
        p.write_text(f"OFF\n{len(V)} {len(polys)} 0\n" + verts +
                     "".join(f"{len(poly)} " + " ".join(map(str, poly)) + "\n" for poly in polys))
    else:
        p.write_text(f"ply\nformat ascii 1.0\nelement vertex {len(V)}\nproperty double x\nproperty double y\n"
                     f"property double z\nelement face {len(polys)}\nproperty list uchar int vertex_indices\n"
                     "end_header\n" + verts +
                     "".join(f"{len(poly)} " + " ".join(map(str, poly)) + "\n" for poly in polys))
    m = matgrasp.load_mesh(p)
    assert len(m.faces) == 2 * 4 + 6 * 2 and m.report.repair_method == ""
    r = matgrasp.validate_mesh(m)
    assert r.closed and r.manifold and r.outward
    assert r.volume == pytest.approx(0.06 * 0.06 * 0.03 - 0.03 * 0.03 * 0.03, rel=1e-12)


def test_a_binary_stl_padded_past_its_triangles_loads(tmp_path):
    # some exporters write bytes after the n triangles the header counts; other readers take them
    import struct
    V, F = shapes.box()
    body = b"".join(struct.pack("<12fH", 0, 0, 0, *V[a], *V[b], *V[c], 0) for a, b, c in F)
    p = tmp_path / "padded.stl"
    p.write_bytes(b"binary STL".ljust(80, b" ") + struct.pack("<I", len(F)) + body + b"\0" * 7)
    r = matgrasp.validate_mesh(matgrasp.load_mesh(p))
    assert r.closed and r.volume == pytest.approx(3.0, rel=1e-6)


# --- bad input: a clear MeshError naming the source and the problem, never a crash ---------

def test_missing_file(tmp_path):
    with pytest.raises(matgrasp.MeshError, match="does not exist"):
        matgrasp.load_mesh(tmp_path / "nope.obj")


def test_empty_file(tmp_path):
    p = tmp_path / "empty.stl"
    p.write_bytes(b"")
    with pytest.raises(matgrasp.MeshError, match="empty"):
        matgrasp.load_mesh(p)


def test_unknown_format(tmp_path):
    p = tmp_path / "thing.xyz123"
    p.write_text("this is not a mesh\n")
    with pytest.raises(matgrasp.MeshError, match="cannot import"):
        matgrasp.load_mesh(p)


def test_garbage_obj_names_the_line(tmp_path):
    p = tmp_path / "bad.obj"
    p.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n")
    with pytest.raises(matgrasp.MeshError, match="line 4"):
        matgrasp.load_mesh(p)


def test_mesh_error_is_a_value_error():
    assert issubclass(matgrasp.MeshError, ValueError)


def test_empty_arrays():
    with pytest.raises(matgrasp.MeshError, match="empty"):
        matgrasp.load_mesh((np.zeros((0, 3)), np.zeros((0, 3), int)))


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_non_finite_coordinates(bad):
    V, F = shapes.box()
    V = V.copy()
    V[5, 1] = bad
    with pytest.raises(matgrasp.MeshError, match="vertex 5 is not finite"):
        matgrasp.load_mesh((V, F))


@pytest.mark.parametrize("index", [8, -1, 2**40])
def test_out_of_range_indices(index):
    V, F = shapes.box()
    F = F.copy()
    F[2, 1] = index
    with pytest.raises(matgrasp.MeshError, match="face 2 has vertex index"):
        matgrasp.load_mesh((V, F))


def test_zero_volume():
    # Two copies of one triangle, back to back: closed, but flat.
    V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], float)
    F = np.array([[0, 1, 2], [0, 2, 1]])
    with pytest.raises(matgrasp.MeshError, match="zero volume"):
        matgrasp.load_mesh((V, F))




def test_open_mesh_boundary_edges_counted():
    V, F = shapes.box()
    with pytest.raises(matgrasp.MeshError, match=r"not closed: 3 boundary edge\(s\)"):
        matgrasp.load_mesh((V, F[1:]), repair="off")
    m = matgrasp.load_mesh((V, F[1:]), allow_open=True)
    r = matgrasp.validate_mesh(m)
    assert not r.closed and r.boundary_edges == 3


def test_bad_units_and_shapes():
    V, F = shapes.box()
    with pytest.raises(matgrasp.MeshError, match="units"):
        matgrasp.load_mesh((V, F), units="furlong")
    with pytest.raises(matgrasp.MeshError, match="vertices must be a numeric"):
        matgrasp.load_mesh((V[:, :2], F))
    with pytest.raises(matgrasp.MeshError, match="source must be"):
        matgrasp.load_mesh(42)


def test_two_components_counted():
    V, F = shapes.box()
    V2 = np.vstack([V, V + [5, 0, 0]])
    F2 = np.vstack([F, F + 8])
    r = matgrasp.validate_mesh(matgrasp.load_mesh((V2, F2)))
    assert r.components == 2 and r.volume == pytest.approx(6.0)


# --- sampling --------------------------------------------------------------------------------

def test_sampling_is_area_uniform_and_on_the_surface():
    V, F = shapes.box(1.0, 0.75, 0.5)
    m = matgrasp.load_mesh((V, F))
    s = matgrasp.sample_surface(m, 200000, seed=3)
    P = s.points
    # On the surface: one coordinate at its half-extent.
    d = np.min(np.abs(np.abs(P) - [1, 0.75, 0.5]), axis=1)
    assert d.max() < 1e-12
    # Share on the two z faces = their area share (2*2*1.5 / 13); binomial sigma ~ 0.0007.
    share = np.mean(np.abs(np.abs(P[:, 2]) - 0.5) < 1e-12)
    assert share == pytest.approx(6.0 / 13.0, abs=0.004)
    # Normals are the outward face normals.
    assert np.allclose(np.linalg.norm(s.normals, axis=1), 1)
    assert np.all(np.einsum("ij,ij->i", s.normals, P) > 0)


def test_sampling_same_seed_same_bits():
    m = matgrasp.load_mesh(shapes.box())
    a = matgrasp.sample_surface(m, 1000, seed=7)
    b = matgrasp.sample_surface(m, 1000, seed=7)
    c = matgrasp.sample_surface(m, 1000, seed=8)
    assert np.array_equal(a.points, b.points) and np.array_equal(a.face_ids, b.face_ids)
    assert not np.array_equal(a.points, c.points)


def test_smooth_sampling_lies_on_the_sphere_better_than_facets():
    m = matgrasp.load_mesh(shapes.sphere(n=24))
    flat = matgrasp.sample_surface(m, 20000, seed=1)
    smooth = matgrasp.sample_surface(m, 20000, seed=1, smooth=True)
    err_flat = np.abs(np.linalg.norm(flat.points, axis=1) - 1).max()
    err_smooth = np.abs(np.linalg.norm(smooth.points, axis=1) - 1).max()
    # Phong patches (alpha 3/4) halve the facet error here (measured 0.0021 vs 0.0043).
    assert err_smooth < 0.6 * err_flat


def test_shared_meshes_load_closed_and_outward(shared_meshes):
    for p in shared_meshes:
        m = matgrasp.load_mesh(p)
        r = matgrasp.validate_mesh(m)
        assert r.closed and r.oriented and r.outward and r.components >= 1, p.name
