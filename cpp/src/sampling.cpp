// Area-uniform surface sampling with a generator whose output is fixed by the seed alone.
#include <algorithm>
#include <random>

#include "matgrasp/mesh.hpp"

namespace matgrasp {

namespace {
// 53 random bits -> [0, 1); std::uniform_real_distribution is implementation-defined.
inline double unit(std::mt19937_64& rng) { return double(rng() >> 11) * 0x1.0p-53; }
}  // namespace

SurfaceSamples sample_surface(const TriangleMesh& mesh, int count, std::uint64_t seed) {
  if (count <= 0) throw MeshError("sample count must be positive, got " + std::to_string(count));
  if (mesh.faces.rows() == 0) throw MeshError("cannot sample a mesh without faces");
  const Vector area = face_areas(mesh);
  std::vector<double> cumulative(area.size());
  double total = 0;
  for (Eigen::Index f = 0; f < area.size(); ++f) cumulative[f] = (total += area[f]);
  if (!(total > 0)) throw MeshError("cannot sample a mesh of zero area");
  const Points normals = face_normals(mesh);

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
    s.points.row(i) = (a + u * (b - a) + w * (c - a)).transpose();
    s.normals.row(i) = normals.row(f);
    s.face_ids[i] = static_cast<std::int32_t>(f);
  }
  return s;
}

}  // namespace matgrasp
