// The grasp trial: place the hand at a candidate, back it out of the object, close the fingers
// until they touch, and rate the resulting contacts (paper Sec. II-E; the procedure, its
// conventions and FCL pitfalls: docs/grasp-trial.md).
#pragma once

#include "matgrasp/geometry/prepared_object.hpp"
#include "matgrasp/grasp/candidates.hpp"
#include "matgrasp/grasp/quality.hpp"
#include "matgrasp/robot/hand.hpp"

namespace matgrasp {

struct GraspTrialOptions {
  // The quality measure of the final contacts: mu, cone_edges, method (Expanding: the same
  // epsilon as Hull, faster, volume NaN). Its center and torque_scale must stay unset: the
  // trial takes them from the object (volume centroid, 1 / largest centroid-to-vertex
  // distance: GraspIt's convention).
  QualityOptions quality = [] {
    QualityOptions q;
    q.method = EpsilonMethod::Expanding;
    return q;
  }();
  // Coarse step of the retract (metres) and of every finger's closing motion (metres of
  // travel of the finger's farthest point), refined by bisection to gap_tolerance.
  double retract_step = 0.003;
  double max_retract = 0.3;  // give up (collision_after_retract) beyond this, metres
  // Bisection stops when the hand (or a finger) is collision-free and less than this from the
  // pose where it collides, metres: the hand touches but does not penetrate.
  double gap_tolerance = 1e-4;
  // Shapes closer than this to the object count as touching it, metres. Must exceed
  // gap_tolerance, or a bisected finger may end just outside the contact band.
  double contact_distance = 1e-3;
  // Contacts (object-side points) closer than this are merged into one, metres.
  double cluster_radius = 0.003;
  // 0: one contact per touching shape (its nearest object point): point contacts, as Simox
  // and GraspIt rate grasps. n > 0: a touching box, or the flat face of a mesh hull, also
  // contributes the object points nearest to an n x n grid over its face toward the object,
  // where within contact_distance: a flat jaw on a flat face becomes a patch of contacts
  // (which resists torsion). -1 (default): the hand's own, kDefaultPatchGrid for a gripper (a
  // DoF that closes two opposing jaws, centre_on_object's rule) and 0 for any other hand: a
  // flat jaw's one point contact can never be force closure (the 2F-85 planned 0-10
  // force-closure grasps of pybullet's random objects on a table with 0), while fingertips
  // of multi-fingered hands are round (their grasps stay as planned with point contacts).
  int patch_grid = -1;
  // A closing DoF also stops when a link it moves touches another link of the hand (adjacent
  // links, and pairs already touching when open, excepted). Off: fingers may pass through
  // each other, as in a contact-only simulation.
  bool self_collision = true;
  // A DoF that closes two opposing jaws at once (a gripper's one actuator, through a mimic
  // joint or a four-bar linkage) stops when the first jaw touches. On a free object, or one
  // that slides on a table, that jaw pushes the object until the other touches too: the
  // gripper centres on it. On: the trial does the same in the object's frame, moving the hand
  // sideways while the DoF closes so the touching jaw stays in place, until something else
  // touches (the other jaw, the palm) or the DoF reaches its limit (then nothing is moved).
  // The grasp's pose is the centred one. Off: the first touch ends the closing, as for a
  // fixed object.
  bool centre_on_object = true;
  // A support the object rests on (a table), as the plane {x : support_normal . x =
  // support_offset} in the object frame, the normal pointing away from the table into the
  // object's side. No hand shape may cross it: the retract must clear it, a closing finger
  // stops on it (a touch of the table is not a contact on the object). A zero normal (the
  // default) means no support: the paper's planner, which plans for the object alone.
  Vec3 support_normal = Vec3::Zero();
  double support_offset = 0.0;
  // With a support: the shapes no DoF moves (palm, base) are kept this much farther above it
  // than the fingers, metres. The arm's error lowers the whole hand a few millimetres: a palm
  // on the table stalls the approach, a finger there only stops (plan_for_placement: the palm
  // 1 cm above the table, the fingers 5 mm, so fingertips reach under the rounded rim of an
  // object 2-3 cm thick: docs/grasp-trial.md).
  double palm_clearance = 0.0;
  // With a support: a grasp that is not force closure because the support stopped a closing
  // finger is tried again with the hand lifted until the posture it closes to against the
  // object alone clears the support (fingers that sweep down as they close: four-bar gripper
  // pads, Barrett fingertips). Off: fingers stop on the support where the hand was placed.
  bool lift_off_support = true;
  int threads = 0;  // 0 = all hardware threads; results do not depend on it
};

// Throws std::invalid_argument naming the field and its limits.
void check(const GraspTrialOptions& options);

// patch_grid's n for a gripper when options.patch_grid is -1 (docs/hands.md: 3 x 3 was
// measured on the bundled grippers).
inline constexpr int kDefaultPatchGrid = 3;

// The patch_grid a trial of this hand with these options uses: options.patch_grid, or where
// that is -1 the hand's own (kDefaultPatchGrid for a gripper, else 0).
int resolved_patch_grid(const HandModel& hand, const GraspTrialOptions& options);

enum class GraspStatus : std::int8_t {
  force_closure = 0,            // epsilon > 0
  not_force_closure = 1,        // >= 2 contacts, epsilon == 0
  no_contact = 2,               // fewer than 2 contacts after closing
  collision_after_retract = 3,  // still colliding after max_retract: nothing else tested
  support_collision = 4,        // the hand cannot be placed clear of the support plane
};

const char* to_string(GraspStatus s);

// The tried grasps, one row per candidate (G rows, D hand DoFs), in candidate order.
struct GraspTrials {
  // (G, 16) row-major 4x4: hand base in the object frame after the retract (the pose the
  // grasp is executed from).
  Eigen::Matrix<double, Eigen::Dynamic, 16, Eigen::RowMajor> poses;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> joint_values;  // (G, D) closed DoFs
  // (G, D) the hand's DoFs before closing: open, with the fingers that would cross the
  // support curled off it. The hand must approach in this posture (an open finger of a side
  // grasp at table height is under the table).
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> approach_joint_values;
  Vector epsilon;  // (G,) 0 unless force closure
  // (G,) GWS volume: NaN for rated grasps unless quality.method == Hull; 0 when nothing was
  // rated (no_contact, collision_after_retract).
  Vector volume;
  Vector retract;  // (G,) how far the hand was backed out along -approach, metres
  Eigen::Matrix<std::int8_t, Eigen::Dynamic, 1> status;  // (G,) GraspStatus
  // Contacts of grasp g: rows contact_offsets[g] .. contact_offsets[g + 1] of the arrays
  // below: object-side points (object frame) and unit inward object normals, after clustering.
  Eigen::Matrix<std::int64_t, Eigen::Dynamic, 1> contact_offsets;  // (G + 1,)
  Points contact_points;
  Points contact_normals;

  Eigen::Index size() const { return epsilon.size(); }
};

// One trial per candidate. Hand placement: the gcp frame's z axis along the approach, its y
// axis along the candidate orientation made perpendicular to the approach (for the bundled
// hands gcp y = hand +y), the gcp origin at the target. The object's inside test guards
// against hand links hidden inside it, which FCL does not see. Throws std::invalid_argument
// on bad options, candidates with non-finite or zero directions, or an orientation parallel
// to its approach.
GraspTrials try_grasps(const PreparedObject& object, const HandModel& hand, const Candidates& candidates,
                       const GraspTrialOptions& options = {});

}  // namespace matgrasp
