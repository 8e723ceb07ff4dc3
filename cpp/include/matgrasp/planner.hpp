// The whole planning pipeline in one call: mesh -> medial axis -> candidates -> grasp tests.
#pragma once

#include "matgrasp/candidates.hpp"
#include "matgrasp/grasp_test.hpp"
#include "matgrasp/medial_axis.hpp"

namespace matgrasp {

struct PlannerOptions {
  MedialAxisOptions medial_axis;
  CandidateOptions candidates;  // includes the filter and symmetry options
  GraspTestOptions test;
  PlannerOptions() { candidates.max_seeds = 64; }  // <= 512 candidates: a plan in about a second
};

struct PlanTimings {
  double medial_axis = 0, candidates = 0, test = 0;
};

struct Plan {
  MedialAxis medial_axis;
  LocalSymmetry symmetry;
  Candidates candidates;
  std::vector<GraspResult> grasps;  // one per candidate, in order
  PlanTimings seconds;
};

Plan plan_grasps(const TriangleMesh& mesh, const HandModel& hand, const PlannerOptions& options = {});

}  // namespace matgrasp
