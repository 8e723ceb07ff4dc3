// Candidate grasps from the local symmetry of the medial axis (paper Sec. II-D).
#pragma once

#include "matgrasp/mat/symmetry.hpp"

namespace matgrasp {

struct CandidateOptions {
  LocalSymmetryOptions symmetry;
  int axis_directions = 4;  // approach directions on the circle around a symmetry axis
  bool flipped = true;      // each candidate also with the hand orientation negated
  // Rim spheres also get approaches along both normals of their local symmetry plane (fingers
  // still spread along the rim, closing across it): top grasps of flat objects lying on a
  // table, whose in-plane rim approaches run into the table. Off: the paper's candidates.
  bool plane_normal_approaches = false;
  // With a table: every seed sphere is also approached straight down, against this up
  // direction of the table (object frame; zero = off, the paper's candidates), the hand
  // turned to top_down_rolls orientations spread over a half turn (and their twins with
  // flipped). Why: the object's yaw on the table is not known when planning, and an arm
  // reaches a hand from above at about half of its rolls, from the side only from its own
  // side of the object: grasps from above at spread rolls leave some executable at any yaw.
  Vec3 top_down = Vec3::Zero();
  int top_down_rolls = 2;
  // Each top-down approach also tilted by +-top_down_tilt (radians, 0 = off) about the hand's
  // +y, so that the thumb or the fingers reach lower on one side: a pinch of an object too
  // thin for the hand to close around above the table (the bundled moon lying flat, 2.3 cm:
  // no force-closure grasp straight down; 14 of 17 found over 0-80 deg of tilt were at 35 deg).
  double top_down_tilt = 0.0;
  // Fewer, well-spread candidates: at most one seed sphere per cube of this size (metres,
  // 0 = off), and at most max_seeds seed spheres (0 = off; the cube size then grows until
  // the count fits). Ties are broken by a seeded shuffle: deterministic.
  double spread = 0.0;
  int max_seeds = 0;
  std::uint64_t seed = 0;
};

struct Candidates {
  Points targets;       // (M, 3) target points (sphere centres), metres
  Points approaches;    // (M, 3) unit approach directions, from the hand toward the object
  Points orientations;  // (M, 3) unit hand orientations: the hand's +y axis (index -> pinky)
  Eigen::Matrix<std::int8_t, Eigen::Dynamic, 1> classes;  // (M,) SymmetryClass axis or plane_rim
  IndexVector sphere_index;  // (M,) into the MedialAxis
  Vector rho;                // (M,) rho_N of the seed sphere
  // How many candidates every seed sphere would give, before thinning by spread / max_seeds.
  Eigen::Index unthinned = 0;

  Eigen::Index size() const { return targets.rows(); }
};

void check(const CandidateOptions& options);

// Candidates from a precomputed symmetry analysis (so notebooks can reuse one). Throws
// std::invalid_argument when the symmetry was computed with other parameters than
// options.symmetry.
Candidates candidate_grasps(const MedialAxis& ma, const LocalSymmetry& symmetry, const CandidateOptions& options = {});
// The whole stage: filter, neighbourhoods, PCA, candidates.
Candidates candidate_grasps(const MedialAxis& ma, const CandidateOptions& options = {});

}  // namespace matgrasp
