// The whole planning pipeline in one call: object -> medial axis -> candidates -> grasp trials.
#pragma once

#include <optional>

#include "matgrasp/grasp/candidates.hpp"
#include "matgrasp/grasp/trial.hpp"
#include "matgrasp/mat/medial_axis.hpp"

namespace matgrasp {

struct PlannerOptions {
  MedialAxisOptions medial_axis;
  CandidateOptions candidates = [] {  // includes the filter and symmetry options
    CandidateOptions c;
    c.max_seeds = 64;  // <= 512 candidates: a plan in about a second
    return c;
  }();
  GraspTrialOptions trial;
  // The hand's scale: an object whose largest extent lies outside [min_extent, max_extent]
  // (metres) is refused, since it is almost surely in the wrong unit (a drill in millimetres
  // read as metres is 180 m long). 0 turns a bound off.
  double min_extent = 0.01;
  double max_extent = 1.0;
  // Worker threads of every stage (0 = all cores); overrides the stages' own fields.
  int threads = 0;
};

void check(const PlannerOptions& options);

struct PlanTimings {
  double medial_axis = 0, candidates = 0, trials = 0;
};

struct Plan {
  MedialAxis medial_axis;
  LocalSymmetry symmetry;
  Candidates candidates;
  GraspTrials trials;  // one per candidate, in order
  PlanTimings seconds;
};

// Throws MeshError for an object outside the hand's scale (see min_extent), std::invalid_argument
// for bad options. A precomputed medial axis of this object may be passed to skip that stage.
Plan plan_grasps(const PreparedObject& object, const HandModel& hand, const PlannerOptions& options = {},
                 const std::optional<MedialAxis>& medial_axis = std::nullopt);

// The largest bounding-box extent of the object against the planner's bounds: "" when it fits,
// else the message plan_grasps raises (for `matgrasp info`).
std::string scale_problem(const MeshReport& report, const PlannerOptions& options = {});

}  // namespace matgrasp
