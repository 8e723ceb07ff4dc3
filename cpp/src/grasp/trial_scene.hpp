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
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> grown;  // TrialScene::grown's; null where it has none
  std::unique_ptr<fcl::CollisionObjectd> object;      // for distance queries (OBBRSS tree)
  std::unique_ptr<fcl::CollisionObjectd> object_obb;  // for collision queries (OBB tree)
};

using LinkPoses = std::vector<Eigen::Isometry3d>;

struct TrialScene {
  const PreparedObject& object;
  const HandModel& hand;
  const HandCollision& setup;
  const GraspTrialOptions& options;
  // The support plane (options.support_normal made unit; has_support false without one).
  bool has_support = false;
  Vec3 support_normal = Vec3::Zero();
  double support_offset = 0.0;

  TrialWorkspace workspace() const;
  // How far the lowest point of any of the given shapes lies above the support plane
  // (negative: it crosses it), metres; +infinity without a support.
  double support_clearance(const std::vector<int>& ids, const LinkPoses& links, const Eigen::Isometry3d& pose) const;
  // Moves shape s to its pose in the object frame (returned in t) and says whether its
  // bounding box meets `box`: the cheap test before any FCL query.
  bool place_near(int s, const LinkPoses& links, const Eigen::Isometry3d& pose, const fcl::AABBd& box,
                  TrialWorkspace& w, Eigen::Isometry3d& t) const;
  // Any of the given shapes crossing the support plane or intersecting the object, or (FCL's
  // blind spot: a shape wholly inside a mesh does not collide with it) with its centre inside it.
  bool collides(const std::vector<int>& ids, const LinkPoses& links, const Eigen::Isometry3d& pose,
                TrialWorkspace& w) const;
  // The same against the object only.
  bool collides_object(const std::vector<int>& ids, const LinkPoses& links, const Eigen::Isometry3d& pose,
                       TrialWorkspace& w) const;
  // The shapes on links no DoF moves (palm and base): what the retract keeps off the support;
  // fingers that cross it are curled off it instead (trial.cpp).
  std::vector<int> palm_shapes = {};
  // The object's highest point above the support, metres (0 without one): a hand lifted off
  // the support keeps its grasp centre below it.
  double object_top = 0.0;
  // Per shape the same primitive grown by contact_distance (null for a mesh hull): it holds
  // every point that near the shape, so where it does not collide with the object the shape
  // has no contact and collect_contacts skips FCL's distance query (half the trial's time
  // before: a distance query costs several collision queries, and most shapes of a closed
  // hand touch nothing).
  std::vector<std::shared_ptr<fcl::CollisionGeometryd>> grown = {};
  // Per DoF whether it closes two opposing jaws (centre_on_object; the rule: jaw_dofs in
  // trial.cpp).
  std::vector<char> closes_jaws = {};
  // options.patch_grid, or the hand's own where that is -1 (resolved_patch_grid).
  int patch_grid = 0;
};

// Per DoF whether it closes two opposing jaws (the rule: trial.cpp); `step` is the coarse
// step of the motion test, metres.
std::vector<char> jaw_dofs(const HandModel& hand, const HandCollision& setup, double step);

// options.patch_grid, or where that is -1 the hand's own: kDefaultPatchGrid where a DoF
// closes jaws, else 0.
int patch_grid_for(const std::vector<char>& closes_jaws, const GraspTrialOptions& options);

// The scene of one try_grasps call: the support normal normalised.
TrialScene make_trial_scene(const PreparedObject& object, const HandModel& hand, const GraspTrialOptions& options);

// Curls the fingers that cross the support off it, before closing (closing.cpp): while a
// shape crosses, the DoF that moves it with the fewest other shapes (the most distal joint
// first) steps toward closed, until the shape clears; a DoF stops early where it would touch
// the object. False when some shape still crosses with every DoF that moves it spent.
bool curl_off_support(const TrialScene& scene, Vector& q, const Eigen::Isometry3d& pose, TrialWorkspace& w);

// Closes every DoF from q toward the closed preshape until it touches the object, or crosses
// the support with with_support (closing.cpp). lowest, if given: lowered to the least support
// clearance of the hand over the postures it passed through; support_stopped, if given: set
// when the support stopped a DoF.
void close_fingers(const TrialScene& scene, Vector& q, const Eigen::Isometry3d& pose, TrialWorkspace& w,
                   bool with_support = true, double* lowest = nullptr, bool* support_stopped = nullptr);

// With centre_on_object: for each DoF that closes opposing jaws and was stopped by one jaw
// touching the object, keeps closing it while the hand moves so that jaw stays where it is,
// until another shape touches (bisected to gap_tolerance) (closing.cpp). A DoF that reaches
// its limit that way is left as it was. Updates q and pose.
void centre_on_object(const TrialScene& scene, Vector& q, Eigen::Isometry3d& pose, TrialWorkspace& w);

// The clustered object-side contacts of the hand at these link poses (contacts.cpp).
void collect_contacts(const TrialScene& scene, const LinkPoses& links, const Eigen::Isometry3d& pose,
                      TrialWorkspace& w, Points& points, Points& normals);

// Throws std::invalid_argument for candidates the trial cannot place (trial_options.cpp).
void check_candidates(const Candidates& c);

}  // namespace matgrasp::detail
