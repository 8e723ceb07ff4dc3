#include "matgrasp/grasp/planner.hpp"

#include <chrono>
#include <sstream>

#include "core/checks.hpp"

namespace matgrasp {

void check(const PlannerOptions& o) {
  check(o.medial_axis);
  check(o.candidates);
  check(o.trial);
  detail::require(o.min_extent >= 0 && detail::finite(o.min_extent), "plan_grasps", "min_extent",
                  "be a length >= 0 in metres", o.min_extent);
  detail::require(o.max_extent >= 0 && detail::finite(o.max_extent) && (o.max_extent == 0 || o.max_extent > o.min_extent),
                  "plan_grasps", "max_extent", "be 0 (off) or a length above min_extent", o.max_extent);
  detail::require(o.threads >= 0 && o.threads <= 1024, "plan_grasps", "threads", "be in 0..1024 (0 = all cores)",
                  o.threads);
}

std::string scale_problem(const MeshReport& report, const PlannerOptions& o) {
  const double extent = (report.bbox_max - report.bbox_min).maxCoeff();
  const bool small = o.min_extent > 0 && extent < o.min_extent;
  const bool big = o.max_extent > 0 && extent > o.max_extent;
  if (!small && !big) return "";
  std::ostringstream s;
  s.precision(4);
  s << "the object is " << extent << " m across (largest extent), " << (small ? "below " : "above ")
    << (small ? o.min_extent : o.max_extent) << " m: far outside a hand's scale. If the file's unit is not the one "
    << "it was loaded with" << (small ? "" : " (a file in millimetres or centimetres read as metres?)") << ", "
    << (small ? "load it with the right units= or target_size=0.15 (command line: --units, --target-size 0.15); if "
                "the object is that small, plan it with a hand that small and min_extent= (--min-extent) below it"
              : "load it with units='mm' / 'cm' or target_size=0.15 (command line: --units mm, --target-size 0.15); "
                "if it is that large, plan it with max_extent= (--max-extent) above it");
  return s.str();
}

Plan plan_grasps(const PreparedObject& object, const HandModel& hand, const PlannerOptions& options,
                 const std::optional<MedialAxis>& precomputed) {
  PlannerOptions o = options;
  o.medial_axis.threads = o.candidates.symmetry.threads = o.trial.threads = options.threads;
  check(o);
  const std::string scale = scale_problem(object.report(), o);
  if (!scale.empty()) throw MeshError(object.mesh().source + ": " + scale);
  using Clock = std::chrono::steady_clock;
  auto since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
  Plan plan;
  auto t = Clock::now();
  plan.medial_axis = precomputed ? *precomputed : medial_axis(object, o.medial_axis);
  plan.seconds.medial_axis = precomputed ? 0.0 : since(t);
  t = Clock::now();
  plan.symmetry = local_symmetry(plan.medial_axis, o.candidates.symmetry);
  plan.candidates = candidate_grasps(plan.medial_axis, plan.symmetry, o.candidates);
  plan.seconds.candidates = since(t);
  t = Clock::now();
  plan.trials = try_grasps(object, hand, plan.candidates, o.trial);
  plan.seconds.trials = since(t);
  return plan;
}

}  // namespace matgrasp
