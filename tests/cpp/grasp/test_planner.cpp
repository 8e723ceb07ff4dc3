// The end-to-end planner in C++: object -> MAT -> candidates -> trials, and its scale guard.
#include <gtest/gtest.h>

#include "../test_shapes.hpp"
#include "matgrasp/grasp/planner.hpp"
#include "matgrasp/mat/medial_axis.hpp"

using namespace matgrasp;
using matgrasp::test::kHandsDir;

TEST(Planner, BundledBoxGetsForceClosureGraspsWithTheArmarHand) {
  const PreparedObject box(load_mesh(std::string(MATGRASP_SOURCE_DIR) + "/data/objects/box.obj"));
  const auto hand = load_hand("armar3_right", kHandsDir);
  PlannerOptions o;
  o.medial_axis.samples = 8000;
  o.candidates.max_seeds = 8;
  const Plan plan = plan_grasps(box, *hand, o);
  ASSERT_GT(plan.candidates.size(), 0);
  ASSERT_EQ(plan.trials.size(), plan.candidates.size());
  ASSERT_EQ(plan.trials.joint_values.cols(), hand->num_dofs());
  int closure = 0;
  for (Eigen::Index g = 0; g < plan.trials.size(); ++g) {
    const bool fc = plan.trials.status[g] == static_cast<std::int8_t>(GraspStatus::force_closure);
    EXPECT_EQ(fc, plan.trials.epsilon[g] > 0);
    closure += fc;
  }
  // 8 seeds give 16 candidates (one rim approach, both hand orientations); 11 are force closure
  // when measured: a floor of 8 fails if a third of them is lost.
  EXPECT_EQ(plan.trials.size(), 16);
  EXPECT_GE(closure, 8);
  EXPECT_EQ(plan.trials.contact_offsets[plan.trials.size()], plan.trials.contact_points.rows());
  EXPECT_GT(plan.seconds.medial_axis, 0);
  EXPECT_GT(plan.seconds.trials, 0);  // 16 trials ran: their clock moved

  // The same medial axis passed back in gives the same trials, bit for bit.
  const Plan again = plan_grasps(box, *hand, o, plan.medial_axis);
  EXPECT_EQ(again.trials.epsilon, plan.trials.epsilon);
  EXPECT_EQ(again.seconds.medial_axis, 0.0);
}

TEST(Planner, UnthinnedCountsWhatEverySeedWouldGive) {
  // Thinned to 8 seeds or not, the candidates report how many all the seeds give; with the
  // table's options (plane normals, top-down rolls) as well as without.
  const PreparedObject box(load_mesh(std::string(MATGRASP_SOURCE_DIR) + "/data/objects/box.obj"));
  PlannerOptions o;
  o.medial_axis.samples = 8000;
  const MedialAxis ma = medial_axis(box, o.medial_axis);
  for (bool table : {false, true}) {
    CandidateOptions every = o.candidates;
    every.max_seeds = 0;
    if (table) {
      every.plane_normal_approaches = true;
      every.top_down = Vec3(0, 0, 1);
    }
    const Candidates all = candidate_grasps(ma, every);
    EXPECT_EQ(all.unthinned, all.size());
    auto few = every;
    few.max_seeds = 8;
    const Candidates thinned = candidate_grasps(ma, few);
    EXPECT_LT(thinned.size(), all.size());
    EXPECT_EQ(thinned.unthinned, all.size());
  }
}

TEST(Planner, RefusesObjectsOutsideTheHandsScale) {
  const auto hand = load_hand("armar3_right", kHandsDir);
  // A 10 cm box in millimetres read as metres: 100 m across.
  const PreparedObject huge(test::box(50, 30, 20));
  EXPECT_THROW(plan_grasps(huge, *hand), MeshError);
  // 4 mm: a box in metres scaled as if it were millimetres.
  const PreparedObject tiny(test::box(0.002, 0.001, 0.001));
  EXPECT_THROW(plan_grasps(tiny, *hand), MeshError);
  EXPECT_NE(scale_problem(huge.report()).find("--units"), std::string::npos);
  EXPECT_EQ(scale_problem(PreparedObject(test::box(0.05, 0.03, 0.02)).report()), "");
}
