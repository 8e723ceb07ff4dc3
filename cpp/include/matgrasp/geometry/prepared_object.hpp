// An object prepared once for every stage that queries it: the medial axis (inside test,
// closest points) and the grasp trials (collision BVH, face normals, volume centroid).
#pragma once

#include <memory>
#include <vector>

#include "matgrasp/geometry/mesh.hpp"
#include "matgrasp/geometry/mesh_queries.hpp"

namespace matgrasp {

class PreparedObject {
 public:
  // Needs a closed, manifold mesh with positive volume; throws MeshError otherwise. The
  // collision BVH is built on first use (thread-safe), so a caller that only computes the
  // medial axis does not pay for it.
  explicit PreparedObject(TriangleMesh mesh);

  const TriangleMesh& mesh() const;
  const MeshReport& report() const;   // validation of the mesh as prepared
  const MeshQueries& queries() const;  // inside test, closest surface point
  const Points& face_normals() const;  // (F, 3) unit outward
  // Faces around each vertex (for resolving contact normals on edges).
  const std::vector<std::vector<std::int32_t>>& vertex_faces() const;
  const Vec3& centroid() const;        // volume centroid (uniform density), metres
  double max_radius() const;           // largest centroid-to-vertex distance, metres
  double diagonal() const;             // bounding-box diagonal, metres

  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  std::shared_ptr<Impl> impl_;  // shared: copies of a PreparedObject are cheap and equal
};

}  // namespace matgrasp
