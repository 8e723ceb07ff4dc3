// HandModel collision primitives -> FCL shapes and per-thread collision objects.
#include "hand_fcl.hpp"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>

#include <stdexcept>

namespace matgrasp {

std::vector<HandFclShape> make_fcl_shapes(const HandModel& hand) {
  std::vector<HandFclShape> out;
  out.reserve(hand.collision_shapes().size());
  for (const CollisionShape& s : hand.collision_shapes()) {
    HandFclShape f;
    f.link = s.link;
    f.local = s.local;
    // URDF and FCL agree: boxes by full edge lengths, cylinders centred along local z.
    switch (s.type) {
      case ShapeType::Box:
        f.geometry = std::make_shared<fcl::Boxd>(s.size.x(), s.size.y(), s.size.z());
        break;
      case ShapeType::Cylinder:
        f.geometry = std::make_shared<fcl::Cylinderd>(s.size.x(), s.size.y());
        break;
      case ShapeType::Sphere:
        f.geometry = std::make_shared<fcl::Sphered>(s.size.x());
        break;
    }
    f.geometry->computeLocalAABB();
    out.push_back(std::move(f));
  }
  return out;
}

std::vector<std::unique_ptr<fcl::CollisionObjectd>> make_fcl_objects(
    const std::vector<HandFclShape>& shapes) {
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> out;
  out.reserve(shapes.size());
  for (const HandFclShape& s : shapes)
    out.push_back(std::make_unique<fcl::CollisionObjectd>(s.geometry));
  return out;
}

void place_fcl_objects(const std::vector<HandFclShape>& shapes,
                       const std::vector<Eigen::Isometry3d>& link_poses,
                       const Eigen::Isometry3d& hand_pose,
                       std::vector<std::unique_ptr<fcl::CollisionObjectd>>& objects) {
  if (objects.size() != shapes.size())
    throw std::invalid_argument("place_fcl_objects: " + std::to_string(objects.size()) +
                                " objects for " + std::to_string(shapes.size()) + " shapes");
  for (size_t i = 0; i < shapes.size(); ++i) {
    const HandFclShape& s = shapes[i];
    if (s.link < 0 || s.link >= static_cast<int>(link_poses.size()))
      throw std::invalid_argument("place_fcl_objects: link poses do not match the hand");
    objects[i]->setTransform(hand_pose * link_poses[s.link] * s.local);
    objects[i]->computeAABB();
  }
}

}  // namespace matgrasp
