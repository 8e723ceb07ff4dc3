// The grasp test: place the hand at a candidate, back it out of the object, close the fingers
// until they touch, and rate the resulting contacts (paper Sec. II-E; the procedure and its
// FCL pitfalls: reference/force-closure-facts.md, reference/mat-planner-facts.md).
#pragma once

#include <vector>

#include "matgrasp/candidates.hpp"
#include "matgrasp/grasp_quality.hpp"
#include "matgrasp/hand.hpp"
#include "matgrasp/mesh.hpp"

namespace matgrasp {

struct GraspTestOptions {
  double mu = 0.5;     // friction coefficient of the quality measure (>= 0)
  int cone_edges = 8;  // friction cone edges (>= 3)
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
  // and GraspIt rate grasps. n > 0: a touching box also contributes the object points
  // nearest to an n x n grid over its face toward the object, where within contact_distance:
  // a flat jaw on a flat face becomes a patch of contacts (which resists torsion).
  int patch_grid = 0;
  // A closing DoF also stops when a link it moves touches another link of the hand (adjacent
  // links, and pairs already touching when open, excepted). Off: fingers may pass through
  // each other, as in a contact-only simulation.
  bool self_collision = true;
  // Hull: epsilon and GWS volume. Expanding: the same epsilon, faster, volume NaN.
  EpsilonMethod method = EpsilonMethod::Expanding;
  int threads = 0;  // 0 = all hardware threads; results do not depend on it
};

enum class GraspStatus {
  force_closure,            // epsilon > 0
  not_force_closure,        // >= 2 contacts, epsilon == 0
  no_contact,               // fewer than 2 contacts after closing
  collision_after_retract,  // still colliding after max_retract: nothing else tested
};

const char* to_string(GraspStatus s);

struct GraspResult {
  // Hand base in the object frame after the retract (the pose the grasp is executed from).
  Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
  Vector dofs;      // (D,) closed DoF values, metres / radians
  Points contacts;  // (C, 3) object-side contact points after clustering, object frame
  Points normals;   // (C, 3) unit inward object normals at the contacts
  double epsilon = 0.0;  // 0 unless force closure
  // GWS volume: NaN for rated grasps unless options.method == Hull; 0 when nothing was rated
  // (no_contact, collision_after_retract).
  double volume = 0.0;
  double retract = 0.0;  // how far the hand was backed out along -approach, metres
  GraspStatus status = GraspStatus::no_contact;
  int candidate = -1;  // index into the Candidates
};

// One result per candidate, in order. The object needs a closed, manifold, outward mesh (the
// inside test guards against hand links hidden inside the object, which FCL does not see).
// Hand placement: the gcp frame's z axis along the approach, its y axis along the candidate
// orientation made perpendicular to the approach (for the bundled hands gcp y = hand +y),
// the gcp origin at the target. Quality: torques about the mesh's volume centroid, lambda =
// 1 / largest centroid-to-vertex distance (GraspIt's convention).
// Throws std::invalid_argument (MeshError for the mesh) on bad options, candidates with
// non-finite or zero directions, or an orientation parallel to its approach.
std::vector<GraspResult> test_grasps(const TriangleMesh& mesh, const HandModel& hand,
                                     const Candidates& candidates,
                                     const GraspTestOptions& options = {});

}  // namespace matgrasp
