// Area-uniform surface sampling with a generator whose output is fixed by the seed alone.
#include <algorithm>
#include <random>

#include "matgrasp/geometry/sampling.hpp"
#include "core/checks.hpp"

namespace matgrasp {

namespace {
// 53 random bits -> [0, 1); std::uniform_real_distribution is implementation-defined.
inline double unit(std::mt19937_64& rng) { return double(rng() >> 11) * 0x1.0p-53; }
}  // namespace

Points corner_normals(const TriangleMesh& mesh, double crease_angle) {
  const Eigen::Index nf = mesh.faces.rows(), nv = mesh.vertices.rows();
  const Points fn = face_normals(mesh);
  // Vertex -> incident faces, as compressed rows.
  std::vector<std::int32_t> start(nv + 1, 0), incident(3 * nf);
  for (Eigen::Index f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) ++start[mesh.faces(f, k) + 1];
  for (Eigen::Index v = 0; v < nv; ++v) start[v + 1] += start[v];
  std::vector<std::int32_t> fill(start.begin(), start.end() - 1);
  for (Eigen::Index f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) incident[fill[mesh.faces(f, k)]++] = static_cast<std::int32_t>(f);
  auto corner_angle = [&](Eigen::Index g, std::int32_t v) {
    int k = 0;
    while (mesh.faces(g, k) != v) ++k;
    const Vec3 p = mesh.vertices.row(v);
    const Vec3 a = Vec3(mesh.vertices.row(mesh.faces(g, (k + 1) % 3))) - p;
    const Vec3 b = Vec3(mesh.vertices.row(mesh.faces(g, (k + 2) % 3))) - p;
    return std::atan2(a.cross(b).norm(), a.dot(b));
  };
  const double cos_crease = std::cos(crease_angle);
  Points out(3 * nf, 3);
  for (Eigen::Index f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const std::int32_t v = mesh.faces(f, k);
      Vec3 n = Vec3::Zero();
      for (std::int32_t j = start[v]; j < start[v + 1]; ++j) {
        const std::int32_t g = incident[j];
        if (fn.row(g).dot(fn.row(f)) >= cos_crease) n += corner_angle(g, v) * fn.row(g).transpose();
      }
      const double len = n.norm();
      out.row(3 * f + k) = len > 0 ? Vec3(n / len) : Vec3(fn.row(f).transpose());
    }
  return out;
}

void check(const SamplingOptions& o) {
  detail::require(o.crease_angle >= 0 && o.crease_angle <= 3.15, "sampling", "crease_angle",
                  "be an angle in [0, pi] radians", o.crease_angle);
  detail::require(o.phong_alpha >= 0 && o.phong_alpha <= 1, "sampling", "phong_alpha", "be in [0, 1]", o.phong_alpha);
}

SurfaceSamples sample_surface(const TriangleMesh& mesh, int count, const SamplingOptions& options) {
  check(options);
  const std::uint64_t seed = options.seed;
  if (count <= 0) throw MeshError("sample count must be positive, got " + std::to_string(count));
  if (count > kMaxSamples)
    throw MeshError("sample count " + std::to_string(count) + " is above the limit of " + std::to_string(kMaxSamples) +
                    " (about 0.5 GB of medial-axis work per million samples)");
  if (mesh.faces.rows() == 0) throw MeshError("cannot sample a mesh without faces");
  const Vector area = face_areas(mesh);
  std::vector<double> cumulative(area.size());
  double total = 0;
  for (Eigen::Index f = 0; f < area.size(); ++f) cumulative[f] = (total += area[f]);
  if (!(total > 0)) throw MeshError("cannot sample a mesh of zero area");
  const Points normals = face_normals(mesh);
  const Points corners = options.smooth ? corner_normals(mesh, options.crease_angle) : Points();
  const double alpha = options.phong_alpha;

  SurfaceSamples s;
  s.points.resize(count, 3);
  s.normals.resize(count, 3);
  s.face_ids.resize(count);
  std::mt19937_64 rng(seed);
  for (int i = 0; i < count; ++i) {
    const double pick = unit(rng) * total;
    const auto f = static_cast<Eigen::Index>(
        std::min<size_t>(std::upper_bound(cumulative.begin(), cumulative.end(), pick) - cumulative.begin(),
                         cumulative.size() - 1));
    // Uniform on the triangle: fold the unit square onto it.
    double u = unit(rng), w = unit(rng);
    if (u + w > 1) {
      u = 1 - u;
      w = 1 - w;
    }
    const Vec3 a = mesh.vertices.row(mesh.faces(f, 0));
    const Vec3 b = mesh.vertices.row(mesh.faces(f, 1));
    const Vec3 c = mesh.vertices.row(mesh.faces(f, 2));
    const Vec3 p = a + u * (b - a) + w * (c - a);
    if (!options.smooth) {
      s.points.row(i) = p.transpose();
      s.normals.row(i) = normals.row(f);
    } else {
      // Phong tessellation: blend the projections of p onto the three corner tangent planes.
      const double bary[3] = {1 - u - w, u, w};
      const Vec3 corner[3] = {a, b, c};
      Vec3 lifted = Vec3::Zero(), n = Vec3::Zero();
      for (int k = 0; k < 3; ++k) {
        const Vec3 nk = corners.row(3 * f + k).transpose();
        lifted += bary[k] * (p - (p - corner[k]).dot(nk) * nk);
        n += bary[k] * nk;
      }
      s.points.row(i) = ((1 - alpha) * p + alpha * lifted).transpose();
      s.normals.row(i) = n.normalized().transpose();
    }
    s.face_ids[i] = static_cast<std::int32_t>(f);
  }
  return s;
}

}  // namespace matgrasp
