// The end-to-end planner in C++: mesh -> MAT -> candidates -> tests.
#include <gtest/gtest.h>

#include "matgrasp/planner.hpp"

using namespace matgrasp;

TEST(Planner, BundledBoxGetsForceClosureGraspsWithTheArmarHand) {
  const TriangleMesh mesh = load_mesh(std::string(MATGRASP_SOURCE_DIR) + "/data/objects/box.obj").mesh;
  const auto hand = load_hand("armar3_right");
  PlannerOptions o;
  o.medial_axis.samples = 8000;
  o.candidates.max_seeds = 8;
  const Plan plan = plan_grasps(mesh, *hand, o);
  ASSERT_GT(plan.candidates.size(), 0);
  ASSERT_EQ(static_cast<Eigen::Index>(plan.grasps.size()), plan.candidates.size());
  int closure = 0;
  for (size_t g = 0; g < plan.grasps.size(); ++g) {
    const GraspResult& r = plan.grasps[g];
    EXPECT_EQ(r.candidate, static_cast<int>(g));
    EXPECT_EQ(r.status == GraspStatus::force_closure, r.epsilon > 0);
    closure += r.status == GraspStatus::force_closure;
  }
  EXPECT_GT(closure, 0);
  EXPECT_GT(plan.seconds.medial_axis, 0);
  EXPECT_GE(plan.seconds.test, 0);
}
