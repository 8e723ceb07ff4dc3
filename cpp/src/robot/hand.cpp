// HandModel's kinematics: DoF limits and preshapes, joint values of mimic chains, forward kinematics.
#include "matgrasp/robot/hand.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace matgrasp {

std::vector<std::string> HandModel::dof_names() const {
  std::vector<std::string> names;
  for (const auto& d : dofs_) names.push_back(d.name);
  return names;
}

Vector HandModel::lower_limits() const {
  Vector v(num_dofs());
  for (int i = 0; i < num_dofs(); ++i) v[i] = dofs_[i].lower;
  return v;
}

Vector HandModel::upper_limits() const {
  Vector v(num_dofs());
  for (int i = 0; i < num_dofs(); ++i) v[i] = dofs_[i].upper;
  return v;
}

Vector HandModel::open_preshape() const { return clamp(Vector::Zero(num_dofs())); }

Vector HandModel::closed_preshape() const { return upper_limits(); }

Vector HandModel::close_direction() const {
  const Vector open = open_preshape();
  Vector v(num_dofs());
  for (int i = 0; i < num_dofs(); ++i) v[i] = dofs_[i].upper > open[i] ? 1.0 : 0.0;
  return v;
}

Vector HandModel::clamp(const Vector& dofs) const {
  if (dofs.size() != num_dofs())
    throw std::invalid_argument("clamp: expected " + std::to_string(num_dofs()) +
                                " DoF values, got " + std::to_string(dofs.size()));
  return dofs.cwiseMax(lower_limits()).cwiseMin(upper_limits());
}

int HandModel::link_index(const std::string& name) const {
  for (int i = 0; i < num_links(); ++i)
    if (links_[i].name == name) return i;
  return -1;
}

int HandModel::joint_index(const std::string& name) const {
  for (int i = 0; i < static_cast<int>(joints_.size()); ++i)
    if (joints_[i].name == name) return i;
  return -1;
}

Vector HandModel::joint_positions(const Vector& dofs) const {
  if (dofs.size() != num_dofs())
    throw std::invalid_argument("hand '" + name_ + "': expected " + std::to_string(num_dofs()) +
                                " DoF values, got " + std::to_string(dofs.size()));
  if (!dofs.allFinite())
    throw std::invalid_argument("hand '" + name_ + "': DoF values must be finite");
  Vector q = Vector::Zero(static_cast<Eigen::Index>(joints_.size()));
  for (size_t i = 0; i < joints_.size(); ++i) {
    const HandJoint& j = joints_[i];
    if (j.dof >= 0) q[i] = j.multiplier * dofs[j.dof] + j.offset;
  }
  return q;
}

std::vector<Eigen::Isometry3d> HandModel::link_poses(const Vector& dofs) const {
  const Vector q = joint_positions(dofs);
  std::vector<Eigen::Isometry3d> poses(links_.size(), Eigen::Isometry3d::Identity());
  for (size_t i = 0; i < joints_.size(); ++i) {
    const HandJoint& j = joints_[i];
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    switch (j.type) {
      case JointType::Revolute:
      case JointType::Continuous:
        motion.linear() = Eigen::AngleAxisd(q[i], j.axis).toRotationMatrix();
        break;
      case JointType::Prismatic:
        motion.translation() = q[i] * j.axis;
        break;
      case JointType::Fixed:
        break;
    }
    poses[j.child_link] = poses[j.parent_link] * j.origin * motion;
  }
  return poses;
}

Eigen::Isometry3d HandModel::frame_pose(const std::string& name, const Vector& dofs) const {
  const int i = link_index(name);
  if (i < 0) {
    std::string known;
    for (const auto& l : links_) known += (known.empty() ? "" : ", ") + l.name;
    throw std::invalid_argument("hand '" + name_ + "': no frame (link) named '" + name +
                                "'; frames: " + known);
  }
  return link_poses(dofs)[i];
}

}  // namespace matgrasp
