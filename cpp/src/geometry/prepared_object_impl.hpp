// PreparedObject's private parts: the FCL collision geometry stays out of public headers.
#pragma once

#include <fcl/narrowphase/collision_object.h>

#include <memory>
#include <mutex>

#include "matgrasp/geometry/prepared_object.hpp"

namespace matgrasp {

struct PreparedObject::Impl {
  explicit Impl(TriangleMesh m);
  TriangleMesh mesh;
  MeshReport report;
  MeshQueries queries;
  Points face_normals;
  std::vector<std::vector<std::int32_t>> vertex_faces;
  Vec3 centroid = Vec3::Zero();
  double max_radius = 0;
  double diagonal = 0;

  // The object as an FCL BVH (OBBRSS), built on first use: for distance queries.
  const std::shared_ptr<fcl::CollisionGeometryd>& collision_geometry() const;
  // The same triangles in an OBB tree, for collision queries. Why a second tree: against an
  // OBBRSS tree FCL fits the hand shape's OBBRSS from its vertices on every query (a
  // covariance and an eigen-decomposition: 16 % of the grasp trial's time), while a box's,
  // cylinder's or sphere's OBB it writes down exactly; the leaf tests are the same.
  const std::shared_ptr<fcl::CollisionGeometryd>& collision_obb() const;

 private:
  mutable std::once_flag bvh_once_, obb_once_;
  mutable std::shared_ptr<fcl::CollisionGeometryd> bvh_, obb_;
};

}  // namespace matgrasp
