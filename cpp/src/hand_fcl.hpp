// FCL geometry for a HandModel's collision primitives. Private to cpp/src so that FCL stays
// out of the public headers; the grasp test includes this.
#pragma once

#include <fcl/narrowphase/collision_object.h>

#include <memory>
#include <vector>

#include "matgrasp/hand.hpp"

namespace matgrasp {

// One FCL shape per CollisionShape, in the same order. The geometries are immutable after
// construction (local AABBs computed), so one set is shared by every thread's objects.
struct HandFclShape {
  int link = -1;
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
  Eigen::Isometry3d local = Eigen::Isometry3d::Identity();  // shape frame in its link frame
};

std::vector<HandFclShape> make_fcl_shapes(const HandModel& hand);

// A thread's own collision objects over the shared geometries (unique_ptr because
// fcl::CollisionObjectd holds fixed-size Eigen members and is placed by pointer in managers).
std::vector<std::unique_ptr<fcl::CollisionObjectd>> make_fcl_objects(
    const std::vector<HandFclShape>& shapes);

// Set every object's world transform: hand_pose * link_poses[link] * local.
void place_fcl_objects(const std::vector<HandFclShape>& shapes,
                       const std::vector<Eigen::Isometry3d>& link_poses,
                       const Eigen::Isometry3d& hand_pose,
                       std::vector<std::unique_ptr<fcl::CollisionObjectd>>& objects);

}  // namespace matgrasp
