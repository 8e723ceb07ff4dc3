// SphereGrid radius and nearest queries against brute force.
#include <gtest/gtest.h>

#include <random>

#include "matgrasp/geometry/sphere_grid.hpp"

using namespace matgrasp;

TEST(SphereGrid, WithinAndNearestMatchBruteForce) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  Points p(3000, 3);
  for (Eigen::Index i = 0; i < p.rows(); ++i) p.row(i) << u(rng), 0.3 * u(rng), 2 * u(rng);
  for (double cell : {0.05, 0.2, 1.5}) {
    const SphereGrid g(p, cell);
    for (int q = 0; q < 200; ++q) {
      const Vec3 x(1.2 * u(rng), 0.5 * u(rng), 2.2 * u(rng));
      const double r = 0.3 * (u(rng) + 1);
      std::vector<std::int32_t> brute;
      std::int32_t best = -1;
      double best_d = 1e300;
      for (Eigen::Index i = 0; i < p.rows(); ++i) {
        const double d = (p.row(i).transpose() - x).norm();
        if (d <= r) brute.push_back(static_cast<std::int32_t>(i));
        if (d <= r && d < best_d) best_d = d, best = static_cast<std::int32_t>(i);
      }
      ASSERT_EQ(g.within(x, r), brute) << "cell " << cell;
      ASSERT_EQ(g.nearest(x, r), best);
    }
  }
}

TEST(SphereGrid, EmptyAndBadInput) {
  const SphereGrid empty(Points(0, 3), 0.1);
  EXPECT_TRUE(empty.within(Vec3::Zero(), 1.0).empty());
  EXPECT_EQ(empty.nearest(Vec3::Zero(), 1.0), -1);
  EXPECT_THROW(SphereGrid(Points::Zero(2, 3), 0.0), std::invalid_argument);
  // A tiny cell over a huge extent must not overflow the cell keys.
  Points far(2, 3);
  far << 0, 0, 0, 1e9, 1e9, 1e9;
  const SphereGrid g(far, 1e-9);
  EXPECT_EQ(g.nearest(Vec3(1e9, 1e9, 1e9), 1.0), 1);
}
