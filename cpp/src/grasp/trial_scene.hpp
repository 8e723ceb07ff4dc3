// Private to the grasp trial: what one trial sees (object, hand, options) and a thread's FCL
// objects, shared by the placing/retract (trial.cpp), closing (closing.cpp) and contact
// (contacts.cpp) steps.
#pragma once

#include <fcl/narrowphase/collision_object.h>

#include <memory>
#include <vector>

#include "geometry/prepared_object_impl.hpp"
#include "matgrasp/grasp/trial.hpp"
#include "robot/hand_collision.hpp"

namespace matgrasp::detail {

// One thread's FCL objects; the geometries underneath are shared.
struct TrialWorkspace {
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> hand;
  std::unique_ptr<fcl::CollisionObjectd> object;
};

using LinkPoses = std::vector<Eigen::Isometry3d>;

struct TrialScene {
  const PreparedObject& object;
  const HandModel& hand;
  const HandCollision& setup;
  const GraspTrialOptions& options;

  TrialWorkspace workspace() const;
  // Moves shape s to its pose in the object frame (returned in t) and says whether its
  // bounding box meets `box`: the cheap test before any FCL query.
  bool place_near(int s, const LinkPoses& links, const Eigen::Isometry3d& pose, const fcl::AABBd& box,
                  TrialWorkspace& w, Eigen::Isometry3d& t) const;
  // Any of the given shapes intersecting the object, or (FCL's blind spot: a shape wholly
  // inside a mesh does not collide with it) with its centre inside it.
  bool collides(const std::vector<int>& ids, const LinkPoses& links, const Eigen::Isometry3d& pose,
                TrialWorkspace& w) const;
};

// Closes every DoF from q toward the closed preshape until it touches (closing.cpp).
void close_fingers(const TrialScene& scene, Vector& q, const Eigen::Isometry3d& pose, TrialWorkspace& w);

// The clustered object-side contacts of the hand at these link poses (contacts.cpp).
void collect_contacts(const TrialScene& scene, const LinkPoses& links, const Eigen::Isometry3d& pose,
                      TrialWorkspace& w, Points& points, Points& normals);

// Throws std::invalid_argument for candidates the trial cannot place (trial_options.cpp).
void check_candidates(const Candidates& c);

}  // namespace matgrasp::detail
