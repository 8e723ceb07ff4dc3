// The grasp trial's options, status names and candidate checks: the single home of its limits.
#include <algorithm>
#include <string>

#include "core/checks.hpp"
#include "grasp/trial_scene.hpp"

namespace matgrasp {

const char* to_string(GraspStatus s) {
  switch (s) {
    case GraspStatus::force_closure: return "force_closure";
    case GraspStatus::not_force_closure: return "not_force_closure";
    case GraspStatus::no_contact: return "no_contact";
    case GraspStatus::collision_after_retract: return "collision_after_retract";
    case GraspStatus::support_collision: return "support_collision";
  }
  return "unknown";
}

void check(const GraspTrialOptions& o) {
  using detail::finite;
  using detail::require;
  const char* at = "try_grasps";
  check(o.quality);
  require(!o.quality.center && !o.quality.torque_scale, at, "quality.center / quality.torque_scale",
          "stay unset (the trial takes them from the object)", "a value");
  require(finite(o.retract_step) && o.retract_step > 0, at, "retract_step", "be a length > 0 in metres", o.retract_step);
  require(finite(o.max_retract) && o.max_retract >= 0, at, "max_retract", "be a length >= 0 in metres", o.max_retract);
  // The retract and every finger's closing walk in steps of retract_step: bound their number
  // so a tiny step is an error, not a hang.
  require(std::max(o.max_retract, 0.3) / o.retract_step <= 1e5, at, "retract_step",
          "be large enough for at most 100,000 steps over max_retract (or 0.3 m of finger travel)", o.retract_step);
  require(finite(o.gap_tolerance) && o.gap_tolerance > 0, at, "gap_tolerance", "be a length > 0 in metres",
          o.gap_tolerance);
  require(finite(o.contact_distance) && o.contact_distance > o.gap_tolerance, at, "contact_distance",
          "exceed gap_tolerance (a touching finger ends up to gap_tolerance away)", o.contact_distance);
  require(finite(o.cluster_radius) && o.cluster_radius >= 0, at, "cluster_radius", "be a length >= 0 in metres",
          o.cluster_radius);
  require(o.patch_grid >= -1 && o.patch_grid <= 32, at, "patch_grid", "be in 0..32 (-1: the hand's own)",
          o.patch_grid);
  require(o.support_normal.allFinite() && (o.support_normal.isZero(0) || o.support_normal.norm() > 1e-9), at,
          "support_normal", "be finite: zero (no support) or a direction", o.support_normal.norm());
  require(finite(o.support_offset), at, "support_offset", "be finite, metres", o.support_offset);
  require(finite(o.palm_clearance) && o.palm_clearance >= 0, at, "palm_clearance", "be a length >= 0 in metres",
          o.palm_clearance);
  require(o.threads >= 0 && o.threads <= 1024, at, "threads", "be in 0..1024 (0 = all cores)", o.threads);
}

namespace detail {

void check_candidates(const Candidates& c) {
  const Eigen::Index m = c.targets.rows();
  if (c.approaches.rows() != m || c.orientations.rows() != m)
    throw std::invalid_argument("try_grasps: candidates have " + std::to_string(m) + " targets, " +
                                std::to_string(c.approaches.rows()) + " approaches and " +
                                std::to_string(c.orientations.rows()) + " orientations");
  for (Eigen::Index i = 0; i < m; ++i) {
    const Vec3 t = c.targets.row(i), a = c.approaches.row(i), o = c.orientations.row(i);
    const std::string at = "try_grasps: candidate " + std::to_string(i) + ": ";
    if (!t.allFinite() || !a.allFinite() || !o.allFinite())
      throw std::invalid_argument(at + "non-finite target, approach or orientation");
    if (a.norm() < 1e-9 || o.norm() < 1e-9) throw std::invalid_argument(at + "zero approach or orientation");
    if ((o.normalized() - o.normalized().dot(a.normalized()) * a.normalized()).norm() < 1e-6)
      throw std::invalid_argument(at + "orientation is parallel to the approach");
  }
}

}  // namespace detail
}  // namespace matgrasp
