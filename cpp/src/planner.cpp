#include "matgrasp/planner.hpp"

#include <chrono>

namespace matgrasp {

Plan plan_grasps(const TriangleMesh& mesh, const HandModel& hand, const PlannerOptions& o) {
  using Clock = std::chrono::steady_clock;
  auto since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
  Plan plan;
  auto t = Clock::now();
  plan.medial_axis = medial_axis(mesh, o.medial_axis);
  plan.seconds.medial_axis = since(t);
  t = Clock::now();
  plan.symmetry = local_symmetry(plan.medial_axis, o.candidates.symmetry);
  plan.candidates = candidate_grasps(plan.medial_axis, plan.symmetry, o.candidates);
  plan.seconds.candidates = since(t);
  t = Clock::now();
  plan.grasps = test_grasps(mesh, hand, plan.candidates, o.test);
  plan.seconds.test = since(t);
  return plan;
}

}  // namespace matgrasp
