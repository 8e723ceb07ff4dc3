// Mesh repair, validation and sampling.
#include <gtest/gtest.h>

#include "matgrasp/geometry/mesh.hpp"
#include "matgrasp/geometry/sampling.hpp"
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

TEST(Mesh, OpenMeshRefusedWithBoundaryCount) {
  Points v;
  LongFaces f;
  test::box_arrays(1, 0.75, 0.5, v, f);
  const LongFaces open = f.bottomRows(11);
  try {
    make_mesh(v, open);
    FAIL() << "an open mesh must be refused";
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("3 boundary edge"), std::string::npos) << e.what();
  }
  MeshOptions o;
  o.allow_open = true;
  EXPECT_EQ(make_mesh(v, open, o).report->boundary_edges, 3);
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
