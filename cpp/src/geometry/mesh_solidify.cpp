// Making a solid of a scanned surface: hole filling and alpha wrapping (CGAL), the
// self-intersection test that decides whether a closed scan needs it, and the distance the
// repair moved the surface.
#include "geometry/mesh_solidify.hpp"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/alpha_wrap_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <random>
#include <vector>

namespace matgrasp::detail {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;
namespace PMP = CGAL::Polygon_mesh_processing;

std::vector<Point> cgal_points(const TriangleMesh& m) {
  std::vector<Point> pts;
  pts.reserve(static_cast<size_t>(m.vertices.rows()));
  for (Eigen::Index i = 0; i < m.vertices.rows(); ++i)
    pts.emplace_back(m.vertices(i, 0), m.vertices(i, 1), m.vertices(i, 2));
  return pts;
}

std::vector<std::array<std::size_t, 3>> cgal_faces(const TriangleMesh& m) {
  std::vector<std::array<std::size_t, 3>> faces(static_cast<size_t>(m.faces.rows()));
  for (Eigen::Index f = 0; f < m.faces.rows(); ++f)
    for (int k = 0; k < 3; ++k) faces[f][k] = static_cast<std::size_t>(m.faces(f, k));
  return faces;
}

// False when the faces do not form a polygon mesh (non-manifold edges or vertices).
bool to_surface_mesh(const TriangleMesh& m, SurfaceMesh& sm) {
  const auto faces = cgal_faces(m);
  if (!PMP::is_polygon_soup_a_polygon_mesh(faces)) return false;
  PMP::polygon_soup_to_polygon_mesh(cgal_points(m), faces, sm);
  return true;
}

TriangleMesh from_surface_mesh(const SurfaceMesh& sm, const std::string& source) {
  TriangleMesh out;
  out.source = source;
  std::vector<std::int32_t> index(sm.number_of_vertices() + sm.number_of_removed_vertices(), -1);
  out.vertices.resize(static_cast<Eigen::Index>(sm.number_of_vertices()), 3);
  std::int32_t next = 0;
  for (auto v : sm.vertices()) {
    const Point& p = sm.point(v);
    out.vertices.row(next) << p.x(), p.y(), p.z();
    index[v.idx()] = next++;
  }
  out.faces.resize(static_cast<Eigen::Index>(sm.number_of_faces()), 3);
  Eigen::Index f = 0;
  for (auto face : sm.faces()) {
    int k = 0;
    for (auto v : CGAL::vertices_around_face(sm.halfedge(face), sm)) {
      if (k < 3) out.faces(f, k) = index[v.idx()];
      ++k;
    }
    ++f;
  }
  return out;
}

// The triangles of any mesh, open or not, for distance queries.
class TriangleSoupTree {
 public:
  explicit TriangleSoupTree(const TriangleMesh& m) {
    triangles_.reserve(static_cast<size_t>(m.faces.rows()));
    auto p = [&](std::int32_t i) { return Point(m.vertices(i, 0), m.vertices(i, 1), m.vertices(i, 2)); };
    for (Eigen::Index f = 0; f < m.faces.rows(); ++f) {
      K::Triangle_3 t(p(m.faces(f, 0)), p(m.faces(f, 1)), p(m.faces(f, 2)));
      if (!t.is_degenerate()) triangles_.push_back(t);
    }
    tree_.insert(triangles_.begin(), triangles_.end());
    tree_.accelerate_distance_queries();
  }
  double distance(const Vec3& q) const {
    return std::sqrt(tree_.squared_distance(Point(q.x(), q.y(), q.z())));
  }

 private:
  using Primitive = CGAL::AABB_triangle_primitive<K, std::vector<K::Triangle_3>::const_iterator>;
  std::vector<K::Triangle_3> triangles_;
  CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>> tree_;
};

// Vertices of `from` plus `samples` area-uniform points on it (seeded), farthest from `to`.
double one_sided(const TriangleMesh& from, const TriangleSoupTree& to, int samples) {
  double worst = 0;
  for (Eigen::Index i = 0; i < from.vertices.rows(); ++i)
    worst = std::max(worst, to.distance(from.vertices.row(i).transpose()));
  const Vector area = face_areas(from);
  std::vector<double> cumulative(static_cast<size_t>(area.size()));
  double total = 0;
  for (Eigen::Index f = 0; f < area.size(); ++f) cumulative[f] = total += area[f];
  if (!(total > 0)) return worst;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int s = 0; s < samples; ++s) {
    const auto it = std::lower_bound(cumulative.begin(), cumulative.end(), u(rng) * total);
    const Eigen::Index f = std::min<Eigen::Index>(it - cumulative.begin(), area.size() - 1);
    double a = u(rng), b = u(rng);
    if (a + b > 1) a = 1 - a, b = 1 - b;
    const Vec3 p0 = from.vertices.row(from.faces(f, 0)), p1 = from.vertices.row(from.faces(f, 1)),
               p2 = from.vertices.row(from.faces(f, 2));
    worst = std::max(worst, to.distance(p0 + a * (p1 - p0) + b * (p2 - p0)));
  }
  return worst;
}

}  // namespace

bool self_intersects(const TriangleMesh& mesh) {
  SurfaceMesh sm;
  if (!to_surface_mesh(mesh, sm)) return true;  // not even a polygon mesh: not a clean solid
  std::vector<std::pair<SurfaceMesh::Face_index, SurfaceMesh::Face_index>> pairs;
  PMP::self_intersections(sm, std::back_inserter(pairs));
  // Faces that meet at coincident (but distinct) vertices only touch: two parts of a closed
  // solid touching along an edge or at a point, split apart again by the pinch repair. CGAL
  // counts them, since they share no vertex index; they do not make the solid ambiguous.
  auto touching = [&](SurfaceMesh::Face_index a, SurfaceMesh::Face_index b) {
    for (auto u : CGAL::vertices_around_face(sm.halfedge(a), sm))
      for (auto v : CGAL::vertices_around_face(sm.halfedge(b), sm))
        if (sm.point(u) == sm.point(v)) return true;
    return false;
  };
  return std::any_of(pairs.begin(), pairs.end(), [&](const auto& p) { return !touching(p.first, p.second); });
}

bool fill_holes(const TriangleMesh& mesh, TriangleMesh& out, int& holes_filled, bool& intersecting) {
  SurfaceMesh sm;
  if (!to_surface_mesh(mesh, sm)) {
    // Holes that touch at a vertex make it non-manifold (a bowtie): CGAL's soup orientation
    // gives each fan its own copy, after which each hole is one boundary cycle.
    auto points = cgal_points(mesh);
    auto faces = cgal_faces(mesh);
    PMP::orient_polygon_soup(points, faces);
    if (!PMP::is_polygon_soup_a_polygon_mesh(faces)) return false;
    PMP::polygon_soup_to_polygon_mesh(points, faces, sm);
  }
  // Loose fragments a hole cut off (or a scanner left floating) cannot be closed into
  // anything graspable: components of fewer than 1 % of the faces are dropped.
  PMP::keep_large_connected_components(sm, std::max<std::size_t>(4, sm.number_of_faces() / 100));
  sm.collect_garbage();
  std::vector<SurfaceMesh::Halfedge_index> holes;
  PMP::extract_boundary_cycles(sm, std::back_inserter(holes));
  for (auto h : holes) {
    std::vector<SurfaceMesh::Face_index> patch;
    std::vector<SurfaceMesh::Vertex_index> added;
    PMP::triangulate_and_refine_hole(sm, h, std::back_inserter(patch), std::back_inserter(added));
    if (patch.empty()) return false;
  }
  if (!CGAL::is_closed(sm)) return false;
  intersecting = PMP::does_self_intersect(sm);
  out = from_surface_mesh(sm, mesh.source);
  holes_filled = static_cast<int>(holes.size());
  return true;
}

TriangleMesh alpha_wrap(const TriangleMesh& soup, double alpha, double offset) {
  SurfaceMesh wrap;
  CGAL::alpha_wrap_3(cgal_points(soup), cgal_faces(soup), alpha, offset, wrap);
  // The wrap is oriented outward by construction (it bounds the outside of the offset
  // surface); the caller validates it like any loaded mesh.
  return from_surface_mesh(wrap, soup.source);
}

double distance_from(const TriangleMesh& repaired, const TriangleMesh& input, int samples) {
  return one_sided(repaired, TriangleSoupTree(input), samples);
}

}  // namespace matgrasp::detail
