// CGAL AABB tree over the mesh faces; Side_of_triangle_mesh for the inside test.
#include "matgrasp/geometry/mesh_queries.hpp"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

namespace matgrasp {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Surface = CGAL::Surface_mesh<K::Point_3>;
using Primitive = CGAL::AABB_face_graph_triangle_primitive<Surface>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;
using Side = CGAL::Side_of_triangle_mesh<Surface, K, CGAL::Default, Tree>;
}  // namespace

struct MeshQueries::Impl {
  Surface surface;
  std::unique_ptr<Tree> tree;
  std::unique_ptr<Side> side;
};

MeshQueries::MeshQueries(const TriangleMesh& mesh) : impl_(std::make_unique<Impl>()) {
  Surface& s = impl_->surface;
  std::vector<Surface::Vertex_index> vids;
  vids.reserve(mesh.vertices.rows());
  for (Eigen::Index i = 0; i < mesh.vertices.rows(); ++i)
    vids.push_back(s.add_vertex(K::Point_3(mesh.vertices(i, 0), mesh.vertices(i, 1), mesh.vertices(i, 2))));
  for (Eigen::Index f = 0; f < mesh.faces.rows(); ++f) {
    const auto face = s.add_face(vids[mesh.faces(f, 0)], vids[mesh.faces(f, 1)], vids[mesh.faces(f, 2)]);
    if (face == Surface::null_face())
      throw MeshError("inside/distance queries need a manifold, consistently oriented mesh; face " +
                      std::to_string(f) + " breaks that");
  }
  impl_->tree = std::make_unique<Tree>(faces(s).first, faces(s).second, s);
  impl_->tree->accelerate_distance_queries();
  impl_->side = std::make_unique<Side>(*impl_->tree);
}

MeshQueries::~MeshQueries() = default;

bool MeshQueries::inside(const Vec3& p) const {
  return (*impl_->side)(K::Point_3(p.x(), p.y(), p.z())) == CGAL::ON_BOUNDED_SIDE;
}

ClosestPoint MeshQueries::closest(const Vec3& p) const {
  const K::Point_3 q(p.x(), p.y(), p.z());
  const auto [point, face] = impl_->tree->closest_point_and_primitive(q);
  const Vec3 c(point.x(), point.y(), point.z());
  return {c, static_cast<std::int32_t>(face.idx()), (c - p).norm()};
}

ClosestPoint MeshQueries::closest(const Vec3& p, const Vec3& hint, std::int32_t hint_face) const {
  const K::Point_3 q(p.x(), p.y(), p.z());
  const auto [point, face] = impl_->tree->closest_point_and_primitive(
      q, {K::Point_3(hint.x(), hint.y(), hint.z()), Surface::Face_index(static_cast<Surface::size_type>(hint_face))});
  const Vec3 c(point.x(), point.y(), point.z());
  return {c, static_cast<std::int32_t>(face.idx()), (c - p).norm()};
}

Eigen::Matrix<bool, Eigen::Dynamic, 1> points_inside(const TriangleMesh& mesh, const Points& points) {
  const MeshQueries q(mesh);
  Eigen::Matrix<bool, Eigen::Dynamic, 1> out(points.rows());
  for (Eigen::Index i = 0; i < points.rows(); ++i) out[i] = q.inside(points.row(i).transpose());
  return out;
}

void closest_points(const TriangleMesh& mesh, const Points& points, Vector& distances, Points& closest,
                    IndexVector& faces) {
  const MeshQueries q(mesh);
  distances.resize(points.rows());
  closest.resize(points.rows(), 3);
  faces.resize(points.rows());
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    const ClosestPoint c = q.closest(points.row(i).transpose());
    distances[i] = c.distance;
    closest.row(i) = c.point.transpose();
    faces[i] = c.face;
  }
}

}  // namespace matgrasp
