// Voronoi poles on a CGAL Delaunay triangulation of surface samples, guarded against slivers
// (inside test plus a protrusion check, reference/medial-axis-facts.md).
#include "matgrasp/medial_axis.hpp"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <unordered_map>

#include "matgrasp/mesh_queries.hpp"
#include "matgrasp/sphere_grid.hpp"
#include "parallel.hpp"

namespace matgrasp {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_3<std::int32_t, K>;
using Tds = CGAL::Triangulation_data_structure_3<Vb>;
using Delaunay = CGAL::Delaunay_triangulation_3<K, Tds>;

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

inline Vec3 to_vec(const K::Point_3& p) { return {p.x(), p.y(), p.z()}; }

// A pole before filtering: its Delaunay cell's four samples and circumcentre.
struct Pole {
  Vec3 center;
  double radius;
  std::int32_t samples[4];
};

// For every sample, the farthest circumcentre of its incident cells on the inner (-n) side:
// the inner Voronoi pole (Amenta, Choi, Kolluri: The power crust). Cells chosen by several
// samples become one pole, numbered in order of their first sample (deterministic).
std::vector<Pole> inner_poles(const Delaunay& dt, const SurfaceSamples& s) {
  const Eigen::Index n = s.points.rows();
  std::vector<double> best_d2(n, -1.0);
  std::vector<Delaunay::Cell_handle> best_cell(n);
  for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c) {
    const Vec3 cc = to_vec(CGAL::circumcenter(c->vertex(0)->point(), c->vertex(1)->point(),
                                              c->vertex(2)->point(), c->vertex(3)->point()));
    for (int k = 0; k < 4; ++k) {
      const std::int32_t i = c->vertex(k)->info();
      const Vec3 d = cc - s.points.row(i).transpose();
      if (d.dot(s.normals.row(i).transpose()) >= 0) continue;
      const double d2 = d.squaredNorm();
      if (d2 > best_d2[i]) {
        best_d2[i] = d2;
        best_cell[i] = c;
      }
    }
  }
  std::vector<Pole> poles;
  std::unordered_map<const void*, std::int32_t> seen;
  seen.reserve(static_cast<size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    if (best_d2[i] < 0) continue;
    const auto c = best_cell[i];
    if (!seen.emplace(&*c, static_cast<std::int32_t>(poles.size())).second) continue;
    Pole p;
    p.center = to_vec(CGAL::circumcenter(c->vertex(0)->point(), c->vertex(1)->point(),
                                         c->vertex(2)->point(), c->vertex(3)->point()));
    p.radius = std::sqrt(best_d2[i]);
    for (int k = 0; k < 4; ++k) p.samples[k] = c->vertex(k)->info();
    poles.push_back(p);
  }
  return poles;
}

}  // namespace

double object_angle(const Vec3& center, const std::vector<Vec3>& touching) {
  double min_cos = 1.0;
  std::vector<Vec3> u;
  u.reserve(touching.size());
  for (const Vec3& t : touching) {
    const double len = (t - center).norm();
    if (len > 0) u.push_back((t - center) / len);
  }
  for (size_t a = 0; a < u.size(); ++a)
    for (size_t b = a + 1; b < u.size(); ++b) min_cos = std::min(min_cos, u[a].dot(u[b]));
  return std::acos(std::clamp(min_cos, -1.0, 1.0));
}

MedialAxis medial_axis(const TriangleMesh& mesh, const MedialAxisOptions& o) {
  if (o.samples < 8) throw std::invalid_argument("medial_axis: samples must be >= 8, got " + std::to_string(o.samples));
  if (!(o.touch_tolerance >= 0) || !(o.protrusion_tolerance >= 0))
    throw std::invalid_argument("medial_axis: touch_tolerance and protrusion_tolerance must be >= 0");
  const MeshQueries queries(mesh);  // refuses meshes that are not manifold
  MedialAxis ma;
  MedialAxisStats& st = ma.stats;

  auto t = Clock::now();
  SamplingOptions so;
  so.seed = o.seed;
  so.smooth = o.smooth;
  so.crease_angle = o.crease_angle;
  ma.samples = sample_surface(mesh, o.samples, so);
  const SurfaceSamples& s = ma.samples;
  st.samples = o.samples;
  st.seconds_sampling = seconds_since(t);

  t = Clock::now();
  std::vector<std::pair<K::Point_3, std::int32_t>> input;
  input.reserve(o.samples);
  for (int i = 0; i < o.samples; ++i) input.emplace_back(K::Point_3(s.points(i, 0), s.points(i, 1), s.points(i, 2)), i);
  const Delaunay dt(input.begin(), input.end());
  st.seconds_delaunay = seconds_since(t);

  t = Clock::now();
  const std::vector<Pole> poles = inner_poles(dt, s);
  st.poles = static_cast<int>(poles.size());
  st.seconds_poles = seconds_since(t);

  t = Clock::now();
  const Vec3 lo = mesh.vertices.colwise().minCoeff().transpose();
  const Vec3 hi = mesh.vertices.colwise().maxCoeff().transpose();
  ma.diagonal = (hi - lo).norm();
  const double protrusion = o.protrusion_tolerance * ma.diagonal;
  // No inscribed ball is wider than the box's smallest extent (up to the protrusion we
  // tolerate): a cheap first sliver guard.
  const double max_radius = 0.5 * (hi - lo).minCoeff() + protrusion;
  const double check_cos = std::cos(o.tangency_tolerance);

  // Nearest-sample grid for the antipodal touching points; h = mean sample spacing.
  const double area = face_areas(mesh).sum();
  const double spacing = std::sqrt(area / o.samples);
  const SphereGrid sample_grid(s.points, 2 * spacing);

  // Each pole is judged on its own (in parallel), then the kept ones are gathered in order.
  enum class Verdict : std::uint8_t { kept, outside, protruding };
  struct Judged {
    Verdict verdict = Verdict::outside;
    bool checked = false;
    int count = 0;
    std::int32_t touching[8];
    double angle = 0;
  };
  std::vector<Judged> judged(poles.size());
  detail::parallel_chunks(poles.size(), o.threads, [&](std::size_t begin, std::size_t end) {
    std::vector<Vec3> pts;
    for (std::size_t i = begin; i < end; ++i) {
      const Pole& p = poles[i];
      Judged& j = judged[i];
      if (p.radius > max_radius || (p.center.array() < lo.array()).any() ||
          (p.center.array() > hi.array()).any() || !queries.inside(p.center))
        continue;
      pts.clear();
      for (int k = 0; k < 4; ++k) pts.push_back(s.points.row(p.samples[k]).transpose());
      // A medial ball is tangent to the surface where it touches it: the sample normals point
      // radially. Slivers and balls slipping past sharp edges or through thin walls break that,
      // and only those pay for the exact (closest-point) protrusion check; so do balls barely
      // wider than the sample spacing, which the samples cannot pin down.
      double min_cos = 1;
      for (int k = 0; k < 4; ++k)
        min_cos = std::min(min_cos, s.normals.row(p.samples[k]).dot((pts[k] - p.center).transpose()) / p.radius);
      if (o.check_all || min_cos < check_cos || p.radius < o.thin_radius * spacing) {
        j.checked = true;
        const std::int32_t h = p.samples[0];
        if (p.radius - queries.closest(p.center, s.points.row(h).transpose(), s.face_ids[h]).distance > protrusion) {
          j.verdict = Verdict::protruding;
          continue;
        }
      }
      // The cell's samples lie on the ball; add the sample opposite each of them when it
      // touches too, so a ball pinched between two sides gets its object angle near 180 deg.
      for (int k = 0; k < 4; ++k) j.touching[j.count++] = p.samples[k];
      const double reach = p.radius * (1 + o.touch_tolerance);
      for (int k = 0; k < 4; ++k) {
        const std::int32_t q = sample_grid.nearest(2 * p.center - pts[k], 2 * spacing);
        if (q < 0 || (s.points.row(q).transpose() - p.center).norm() > reach) continue;
        if (std::find(j.touching, j.touching + j.count, q) != j.touching + j.count) continue;
        j.touching[j.count++] = q;
        pts.push_back(s.points.row(q).transpose());
      }
      j.angle = object_angle(p.center, pts);
      j.verdict = Verdict::kept;
    }
  });

  std::vector<Vec3> centers;
  std::vector<double> radii, angles;
  std::vector<std::int32_t> offsets{0}, touching;
  for (std::size_t i = 0; i < poles.size(); ++i) {
    const Judged& j = judged[i];
    st.protrusion_checked += j.checked;
    if (j.verdict == Verdict::outside) ++st.rejected_outside;
    if (j.verdict == Verdict::protruding) ++st.rejected_protruding;
    if (j.verdict != Verdict::kept) continue;
    centers.push_back(poles[i].center);
    radii.push_back(poles[i].radius);
    angles.push_back(j.angle);
    touching.insert(touching.end(), j.touching, j.touching + j.count);
    offsets.push_back(static_cast<std::int32_t>(touching.size()));
  }
  const Eigen::Index m = static_cast<Eigen::Index>(centers.size());
  ma.centers.resize(m, 3);
  for (Eigen::Index i = 0; i < m; ++i) ma.centers.row(i) = centers[i].transpose();
  ma.radii = Eigen::Map<const Vector>(radii.data(), m);
  ma.object_angles = Eigen::Map<const Vector>(angles.data(), m);
  ma.touching_offsets = Eigen::Map<const IndexVector>(offsets.data(), m + 1);
  ma.touching_indices = Eigen::Map<const IndexVector>(touching.data(), static_cast<Eigen::Index>(touching.size()));
  st.seconds_filter = seconds_since(t);
  return ma;
}

}  // namespace matgrasp
