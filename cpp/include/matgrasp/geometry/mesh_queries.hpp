// Point queries against a closed triangle mesh: inside test and closest surface point.
// Immutable after construction and safe to share between threads.
#pragma once

#include <memory>

#include "matgrasp/geometry/mesh.hpp"

namespace matgrasp {

struct ClosestPoint {
  Vec3 point;
  std::int32_t face;
  double distance;
};

class MeshQueries {
 public:
  // Needs a closed, manifold mesh; throws MeshError otherwise.
  explicit MeshQueries(const TriangleMesh& mesh);
  ~MeshQueries();
  MeshQueries(const MeshQueries&) = delete;
  MeshQueries& operator=(const MeshQueries&) = delete;

  // Strictly inside (points on the surface count as outside).
  bool inside(const Vec3& p) const;
  ClosestPoint closest(const Vec3& p) const;
  // The same, seeded with a surface point known to be near: prunes the search to faces
  // closer than the hint, which is what makes checking every medial ball affordable.
  ClosestPoint closest(const Vec3& p, const Vec3& hint_on_surface, std::int32_t hint_face) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Vectorised forms for Python and tests: (N,) flags, and (N,) distances with (N, 3) points.
Eigen::Matrix<bool, Eigen::Dynamic, 1> points_inside(const TriangleMesh& mesh, const Points& points);
void closest_points(const TriangleMesh& mesh, const Points& points, Vector& distances,
                    Points& closest, IndexVector& faces);

}  // namespace matgrasp
