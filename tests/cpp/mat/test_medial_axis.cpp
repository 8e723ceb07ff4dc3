// The medial axis on solids with known medial axes.
#include <gtest/gtest.h>

#include "matgrasp/mat/medial_axis.hpp"
#include "../test_shapes.hpp"

using namespace matgrasp;

TEST(MedialAxis, BoxCentralSheetHasRadiusHalfThicknessAndAngle180) {
  MedialAxisOptions o;
  o.samples = 40000;
  const MedialAxis ma = medial_axis(test::box(), o);
  int central = 0, straight = 0;
  for (Eigen::Index i = 0; i < ma.size(); ++i) {
    const Vec3 c = ma.centers.row(i).transpose();
    // Depth of the centre = distance to the nearest face; the ball may exceed it by the
    // protrusion tolerance at most.
    const double depth = std::min({1 - std::abs(c.x()), 0.75 - std::abs(c.y()), 0.5 - std::abs(c.z())});
    ASSERT_GT(depth, 0);
    ASSERT_LE(ma.radii[i] - depth, 2.5e-3 * ma.diagonal);
    if (std::abs(c.z()) < 1e-3 && std::abs(c.x()) < 0.4 && std::abs(c.y()) < 0.15) {
      ++central;
      EXPECT_NEAR(ma.radii[i], 0.5, 3e-3);
      straight += std::abs(ma.object_angles[i] - M_PI) < 2 * M_PI / 180;
    }
  }
  EXPECT_GT(central, 100);
  EXPECT_GE(straight, 0.95 * central);
}

TEST(MedialAxis, TorusCoreCircle) {
  MedialAxisOptions o;
  o.samples = 30000;
  const MedialAxis ma = medial_axis(test::torus(), o);
  int skeleton = 0, near_core = 0;
  for (Eigen::Index i = 0; i < ma.size(); ++i) {
    if (ma.object_angles[i] < 120 * M_PI / 180) continue;
    ++skeleton;
    const Vec3 c = ma.centers.row(i).transpose();
    const double core = std::hypot(std::hypot(c.x(), c.y()) - 1.0, c.z());
    near_core += core < 0.01 && std::abs(ma.radii[i] - 0.3) < 0.01;
  }
  EXPECT_GT(skeleton, 5000);
  EXPECT_GE(near_core, 0.95 * skeleton);
}

TEST(MedialAxis, DeterministicAcrossThreadCounts) {
  MedialAxisOptions o;
  o.samples = 8000;
  o.threads = 1;
  const MedialAxis a = medial_axis(test::box(), o);
  o.threads = 2;
  const MedialAxis b = medial_axis(test::box(), o);
  EXPECT_TRUE(a.centers == b.centers);
  EXPECT_TRUE(a.touching_indices == b.touching_indices);
}

TEST(MedialAxis, LargestAngle) {
  EXPECT_NEAR(largest_angle({Vec3::UnitX(), Vec3::UnitY(), -Vec3::UnitX()}), M_PI, 1e-12);
  EXPECT_NEAR(largest_angle({Vec3::UnitX(), Vec3::UnitY()}), M_PI / 2, 1e-12);
  EXPECT_EQ(largest_angle({Vec3::UnitZ()}), 0.0);
}
