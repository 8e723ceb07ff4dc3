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

  // The object as an FCL BVH (OBBRSS), built on first use.
  const std::shared_ptr<fcl::CollisionGeometryd>& collision_geometry() const;

 private:
  mutable std::once_flag bvh_once_;
  mutable std::shared_ptr<fcl::CollisionGeometryd> bvh_;
};

}  // namespace matgrasp
