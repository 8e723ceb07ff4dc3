// Mesh repair, validation and sampling.
#include <gtest/gtest.h>

#include "matgrasp/geometry/mesh.hpp"
#include "matgrasp/geometry/sampling.hpp"

#include <filesystem>
#include <fstream>
#include "../test_shapes.hpp"

using namespace matgrasp;
using matgrasp::test::LongFaces;

TEST(Mesh, BoxReportIsExact) {
  const MeshReport r = validate_mesh(test::box());
  EXPECT_TRUE(r.closed && r.manifold && r.oriented && r.outward);
  EXPECT_EQ(r.components, 1);
  EXPECT_NEAR(r.volume, 3.0, 1e-12);
  EXPECT_NEAR(r.area, 13.0, 1e-12);
  EXPECT_NEAR(r.diagonal(), std::sqrt(4 + 2.25 + 1), 1e-12);
}

TEST(Mesh, InwardBoxIsFlipped) {
  Points v;
  LongFaces f;
  test::box_arrays(1, 0.75, 0.5, v, f);
  f.col(1).swap(f.col(2));
  const TriangleMesh l = make_mesh(v, f);
  EXPECT_EQ(l.report->flipped_faces, 12);
  EXPECT_NEAR(l.report->volume, 3.0, 1e-12);
}

TEST(Mesh, OpenMeshRefusedWithBoundaryCountWhenRepairIsOff) {
  Points v;
  LongFaces f;
  test::box_arrays(1, 0.75, 0.5, v, f);
  const LongFaces open = f.bottomRows(11);
  MeshOptions off;
  off.repair = MeshRepair::off;
  try {
    make_mesh(v, open, off);
    FAIL() << "an open mesh must be refused";
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("3 boundary edge"), std::string::npos) << e.what();
  }
  MeshOptions o;
  o.allow_open = true;
  EXPECT_EQ(make_mesh(v, open, o).report->boundary_edges, 3);
}

// The missing triangle of a box is a flat hole: filling it restores the box exactly.
TEST(Mesh, HoleOfABoxIsFilledExactly) {
  Points v;
  LongFaces f;
  test::box_arrays(1, 0.75, 0.5, v, f);
  const TriangleMesh m = make_mesh(v, f.bottomRows(11));
  ASSERT_TRUE(m.report->closed);
  EXPECT_EQ(m.report->repair_method, "hole_filling");
  EXPECT_EQ(m.report->filled_holes, 1);
  EXPECT_EQ(m.report->repair_reason, "3 boundary edges");
  EXPECT_NEAR(m.report->volume, 3.0, 1e-9);
  // the patch is the missing triangle: its points lie at most its inradius from the rest of
  // the box (its edges); the largest inradius of the box's half-faces is (2 + 1.5 - 2.5) / 2
  EXPECT_GT(m.report->repair_distance, 0.0);
  EXPECT_LE(m.report->repair_distance, 0.5);
}

// Two boxes overlapping (each closed, together self-intersecting) are wrapped into one solid
// that encloses their union: wrap volume between the union's and the union grown by the
// offset plus the alpha-sized facets' bulge, and no point of it farther than alpha + offset.
TEST(Mesh, OverlappingComponentsAreAlphaWrapped) {
  Points v1, v2;
  LongFaces f1, f2;
  test::box_arrays(0.05, 0.03, 0.02, v1, f1);
  test::box_arrays(0.03, 0.05, 0.02, v2, f2);
  v2.col(2).array() += 0.01;
  Points v(v1.rows() + v2.rows(), 3);
  v << v1, v2;
  LongFaces f(f1.rows() + f2.rows(), 3);
  f << f1, (f2.array() + v1.rows()).matrix();
  const TriangleMesh m = make_mesh(v, f);
  const MeshReport& r = *m.report;
  ASSERT_TRUE(r.closed);
  EXPECT_EQ(r.components, 1);
  EXPECT_EQ(r.repair_method, "alpha_wrap");
  EXPECT_NE(r.repair_reason.find("crossing"), std::string::npos) << r.repair_reason;
  // union: 0.1 x 0.06 x 0.04 + 0.06 x 0.1 x 0.04 less the overlap, 0.06 x 0.06 x 0.03 (the
  // second box spans z in [-0.01, 0.03], the first [-0.02, 0.02])
  const double uni = 0.1 * 0.06 * 0.04 + 0.06 * 0.1 * 0.04 - 0.06 * 0.06 * 0.03;
  EXPECT_GT(r.volume, uni);
  EXPECT_LT(r.volume, uni + r.area * (r.wrap_offset + r.wrap_alpha));
  EXPECT_LE(r.repair_distance, r.wrap_alpha + r.wrap_offset);
  EXPECT_GE(r.repair_distance, 0.9 * r.wrap_offset);
}

TEST(Mesh, FlatSheetCannotBeMadeSolid) {
  Points v(4, 3);
  v << 0, 0, 0, 0.1, 0, 0, 0.1, 0.1, 0, 0, 0.1, 0;
  LongFaces f(2, 3);
  f << 0, 1, 2, 0, 2, 3;
  try {
    make_mesh(v, f, {}, "sheet");
    FAIL() << "a flat sheet must be refused";
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("sheet: cannot be made a solid (4 boundary edges): it is a flat sheet"),
              std::string::npos)
        << e.what();
  }
}

TEST(Mesh, NonFiniteAndBadIndicesRaise) {
  Points v;
  LongFaces f;
  test::box_arrays(1, 0.75, 0.5, v, f);
  Points nan = v;
  nan(3, 2) = std::nan("");
  EXPECT_THROW(make_mesh(nan, f), MeshError);
  LongFaces bad = f;
  bad(0, 0) = 8;
  EXPECT_THROW(make_mesh(v, bad), MeshError);
  EXPECT_THROW(load_mesh("/nonexistent/file.obj"), MeshError);
}

TEST(Sampling, SeededAndOnTheSurface) {
  const TriangleMesh m = test::box();
  SamplingOptions o;
  o.seed = 11;
  const SurfaceSamples a = sample_surface(m, 5000, o), b = sample_surface(m, 5000, o);
  EXPECT_TRUE(a.points == b.points);
  for (Eigen::Index i = 0; i < a.points.rows(); ++i) {
    const Vec3 p = a.points.row(i).transpose();
    const double off = std::min({std::abs(std::abs(p.x()) - 1), std::abs(std::abs(p.y()) - 0.75),
                                 std::abs(std::abs(p.z()) - 0.5)});
    ASSERT_LT(off, 1e-12);
    ASSERT_GT(a.normals.row(i).dot(p), 0);  // outward
  }
}

// Two unit cubes sharing one edge, as an STL writer would leave them (every triangle with its
// own three vertices): the weld pinches the shared edge into a non-manifold one (four faces),
// and splitting the pinched vertices gives back two closed cubes.
TEST(MeshRepair, SplitsVerticesPinchedByAWeld) {
  Points cube;
  test::LongFaces cf;
  test::box_arrays(0.5, 0.5, 0.5, cube, cf);
  Points soup(72, 3);
  test::LongFaces faces(24, 3);
  for (int c = 0; c < 2; ++c)
    for (Eigen::Index f = 0; f < 12; ++f)
      for (int k = 0; k < 3; ++k) {
        const Eigen::Index row = 36 * c + 3 * f + k;
        // The second cube sits diagonally: it touches the first along the edge x = y = 0.5.
        soup.row(row) = cube.row(cf(f, k)) + (c ? Eigen::RowVector3d(1, 1, 0) : Eigen::RowVector3d::Zero());
        faces(12 * c + f, k) = row;
      }
  const TriangleMesh m = make_mesh(soup, faces);
  ASSERT_TRUE(m.report);
  EXPECT_TRUE(m.report->closed);
  EXPECT_EQ(m.report->non_manifold_edges, 0);
  EXPECT_EQ(m.report->components, 2);
  EXPECT_EQ(m.report->split_vertices, 2);  // the shared edge's two end points
  EXPECT_EQ(m.vertices.rows(), 16);
  EXPECT_NEAR(m.report->volume, 2.0, 1e-12);
}

namespace {

std::string write_file(const std::string& name, const std::string& bytes) {
  const std::string path = std::filesystem::temp_directory_path() / ("matgrasp-test-" + name);
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

}  // namespace

// Regressions of what fuzzing found (scripts/fuzz): each input must fail with a MeshError at
// once instead of allocating without bound, hanging in assimp or leaking.
TEST(MeshFuzzRegressions, OffFaceWithAbsurdCornerCount) {
  const std::string path = write_file("corners.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n6666666666 0 1 2\n");
  EXPECT_THROW(load_mesh(path), MeshError);
}

TEST(MeshFuzzRegressions, PlyHeaderPromisingMoreThanTheFileHolds) {
  const std::string path = write_file(
      "huge.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nproperty float x\n"
                  "property float y\nproperty float z\nend_header\n");
  EXPECT_THROW(load_mesh(path), MeshError);
  const std::string garbled = write_file(
      "garbled.ply", "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty floatply\nfor zmat\ne asc\n");
  EXPECT_THROW(load_mesh(garbled), MeshError);
}

TEST(MeshFuzzRegressions, StlReadWithoutAssimpBinaryAndAscii) {
  // A tetrahedron, binary: every triangle with its own vertices, welded on load.
  const float v[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const int tri[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  std::string bin(80, '\0');
  const std::uint32_t n = 4;
  bin.append(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : tri) {
    float rec[12] = {0, 0, 0};
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c) rec[3 + 3 * k + c] = v[t[k]][c];
    bin.append(reinterpret_cast<const char*>(rec), sizeof rec);
    bin.append(2, '\0');
  }
  const TriangleMesh b = load_mesh(write_file("tetra.stl", bin));
  ASSERT_TRUE(b.report);
  EXPECT_TRUE(b.report->closed);
  EXPECT_EQ(b.vertices.rows(), 4);
  EXPECT_NEAR(b.report->volume, 1.0 / 6.0, 1e-7);
  std::string ascii = "solid t\n";
  for (const auto& t : tri) {
    ascii += "facet normal 0 0 0\nouter loop\n";
    for (int k = 0; k < 3; ++k)
      ascii += "vertex " + std::to_string(v[t[k]][0]) + " " + std::to_string(v[t[k]][1]) + " " +
               std::to_string(v[t[k]][2]) + "\n";
    ascii += "endloop\nendfacet\n";
  }
  const TriangleMesh a = load_mesh(write_file("tetra_ascii.stl", ascii + "endsolid t\n"));
  EXPECT_TRUE(a.report->closed);
  EXPECT_NEAR(a.report->volume, 1.0 / 6.0, 1e-7);
  EXPECT_THROW(load_mesh(write_file("bad.stl", "not an stl at all")), MeshError);
  EXPECT_THROW(load_mesh(write_file("nan.stl", "solid t\nfacet normal 0 0 0\nouter loop\nvertex nan 0 0\n")), MeshError);
}

TEST(MeshFuzzRegressions, PlyReadWithoutAssimp) {
  const std::string header =
      "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n";
  std::string body;
  const float v[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (const auto& p : v) body.append(reinterpret_cast<const char*>(p), sizeof p);
  const int tri[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  for (const auto& t : tri) {
    body.push_back(3);
    body.append(reinterpret_cast<const char*>(t), sizeof t);
  }
  const TriangleMesh b = load_mesh(write_file("tetra.ply", header + body));
  EXPECT_TRUE(b.report->closed);
  EXPECT_NEAR(b.report->volume, 1.0 / 6.0, 1e-9);
  const TriangleMesh a = load_mesh(write_file(
      "tetra_ascii.ply", "ply\nformat ascii 1.0\ncomment x\nelement vertex 4\nproperty double x\nproperty double y\n"
                         "property double z\nproperty uchar red\nelement face 4\nproperty list uchar int vertex_index\n"
                         "end_header\n0 0 0 9\n1 0 0 9\n0 1 0 9\n0 0 1 9\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"));
  EXPECT_TRUE(a.report->closed);
  EXPECT_NEAR(a.report->volume, 1.0 / 6.0, 1e-12);
  // A corrupt binary body (indices out of range, a list count past the vertex count) crashed
  // assimp's post-processing; now it is a MeshError.
  std::string corrupt = body;
  corrupt[4 * 12 + 1] = '\x7f';  // the first face's first index: 127
  EXPECT_THROW(load_mesh(write_file("corrupt.ply", header + corrupt)), MeshError);
  std::string huge_list = body;
  huge_list[4 * 12] = '\xff';  // 255 corners
  EXPECT_THROW(load_mesh(write_file("list.ply", header + huge_list)), MeshError);
  EXPECT_THROW(load_mesh(write_file("short.ply", header + body.substr(0, 20))), MeshError);
}

TEST(MeshFuzzRegressions, PlyIndexBeyondAnyInteger) {
  // Found by fuzzing under UBSan: an ASCII index of 2e68 was cast to an integer.
  const std::string path = write_file(
      "index.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                   "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2e68\n");
  EXPECT_THROW(load_mesh(path), MeshError);
}

TEST(MeshFuzzRegressions, PlyListCountBeyondAnyInteger) {
  // Found by fuzzing under UBSan: the message for an ASCII list count of 1e86 cast it to an integer.
  const std::string path = write_file(
      "count.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                   "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n1e86 0 1 2\n");
  EXPECT_THROW(load_mesh(path), MeshError);
}

TEST(MeshFuzzRegressions, PlyElementWithoutProperties) {
  // Found by fuzzing: 5e17 vertices of an element with no properties read nothing each.
  const std::string path = write_file(
      "empty.ply", "ply\nformat ascii 1.0\nelement vertex 499999999999999999\nelement face 0\n"
                   "property list uchar int vertex_indices\nend_header\n");
  EXPECT_THROW(load_mesh(path), MeshError);
}
