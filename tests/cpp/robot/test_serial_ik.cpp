// The native IK loop (serial_ik.hpp): forward kinematics and Jacobian against a planar two-link
// arm's closed form, the rotation log near 0 and pi, reachable targets solved within tolerance
// and limits, the unreachable ones refused after exactly max_restarts restarts, solutions the
// collision callback rejects, and bad chains refused.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "matgrasp/robot/serial_ik.hpp"

using namespace matgrasp;

namespace {

// Two revolute joints about z, links of 0.3 m and 0.2 m along x; a third about z at the tip
// gives the planar arm its orientation (3 joints: x, y and yaw are all reachable inside the annulus).
SerialChain planar_arm(double limit = M_PI) {
  SerialChain c;
  const double lengths[3] = {0.0, 0.3, 0.2};
  for (int j = 0; j < 3; ++j) {
    Eigen::Isometry3d M = Eigen::Isometry3d::Identity();
    M.translation() = Eigen::Vector3d(lengths[j], 0, 0);
    c.placements.push_back(M);
    c.axes.emplace_back(0, 0, 1);
    c.q_index.push_back(j);
  }
  c.tip.translation() = Eigen::Vector3d(0.1, 0, 0);
  c.lower = Eigen::Vector3d::Constant(-limit);
  c.upper = Eigen::Vector3d::Constant(limit);
  c.validate();
  return c;
}

std::function<Eigen::MatrixXd()> uniform_starts(const SerialChain& c, unsigned seed) {
  auto rng = std::make_shared<std::mt19937>(seed);
  return [c, rng]() {
    Eigen::MatrixXd s(8, c.num_dofs());
    for (Eigen::Index i = 0; i < s.rows(); ++i)
      for (Eigen::Index j = 0; j < s.cols(); ++j)
        s(i, j) = std::uniform_real_distribution<double>(c.lower[j], c.upper[j])(*rng);
    return s;
  };
}

SerialIKOptions generous() {
  SerialIKOptions o;
  o.timeout = 10.0;  // never the limit here: the tests count restarts, not time
  o.max_restarts = 50;
  return o;
}

}  // namespace

TEST(SerialIK, PlanarArmForwardKinematicsAndJacobianMatchTheClosedForm) {
  const SerialChain c = planar_arm();
  const Eigen::Vector3d q(0.4, -0.7, 1.1);
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, 3);
  const Eigen::Isometry3d T = c.fk(q, &J);
  const double a = q[0], b = q[0] + q[1], g = q[0] + q[1] + q[2];
  EXPECT_NEAR(T.translation().x(), 0.3 * std::cos(a) + 0.2 * std::cos(b) + 0.1 * std::cos(g), 1e-12);
  EXPECT_NEAR(T.translation().y(), 0.3 * std::sin(a) + 0.2 * std::sin(b) + 0.1 * std::sin(g), 1e-12);
  EXPECT_NEAR(T.translation().z(), 0.0, 1e-12);
  EXPECT_NEAR(std::atan2(T.linear()(1, 0), T.linear()(0, 0)), g, 1e-12);
  // d(x, y)/dq of a planar arm: joint k moves the tip about its own origin
  EXPECT_NEAR(J(0, 0), -(0.3 * std::sin(a) + 0.2 * std::sin(b) + 0.1 * std::sin(g)), 1e-12);
  EXPECT_NEAR(J(1, 1), 0.2 * std::cos(b) + 0.1 * std::cos(g), 1e-12);
  EXPECT_NEAR(J(0, 2), -0.1 * std::sin(g), 1e-12);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(J(5, k), 1.0, 1e-15);  // every axis is z
    EXPECT_NEAR(J(2, k), 0.0, 1e-15);
  }
}

TEST(SerialIK, RotationLogIsAccurateNearZeroAndPi) {
  for (double angle : {0.0, 1e-9, 1e-4, 1.0, M_PI - 1e-6, M_PI}) {
    const Eigen::Vector3d axis = Eigen::Vector3d(1, -2, 0.5).normalized();
    const Eigen::Vector3d w = log3(Eigen::AngleAxisd(angle, axis).toRotationMatrix());
    EXPECT_NEAR(w.norm(), angle, 1e-9) << angle;
    if (angle > 1e-6) EXPECT_NEAR(std::abs(w.normalized().dot(axis)), 1.0, 1e-9) << angle;
  }
}

TEST(SerialIK, ReachablePosesAreSolvedWithinToleranceAndLimits) {
  const SerialChain c = planar_arm(2.5);
  std::mt19937 rng(1);
  for (int i = 0; i < 50; ++i) {
    Eigen::Vector3d q;
    for (int j = 0; j < 3; ++j) q[j] = std::uniform_real_distribution<double>(-2.5, 2.5)(rng);
    const Eigen::Isometry3d target = c.fk(q);
    const SerialIKResult r = solve_serial_ik(c, target, Eigen::Vector3d::Zero(), generous(), uniform_starts(c, i));
    ASSERT_TRUE(r.success) << i;
    EXPECT_EQ(r.reason, "");
    EXPECT_LE(r.position_error, 1e-5);
    EXPECT_LE(r.orientation_error, 1e-5);
    EXPECT_LE((c.fk(r.q).translation() - target.translation()).norm(), 1e-5);
    EXPECT_TRUE((r.q.array() >= -2.5).all() && (r.q.array() <= 2.5).all());
  }
}

TEST(SerialIK, OutOfReachIsRefusedAfterEveryRestart) {
  const SerialChain c = planar_arm();
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  target.translation() = Eigen::Vector3d(0.7, 0, 0);  // the arm spans 0.6 m
  SerialIKOptions o = generous();
  o.max_restarts = 7;
  int asked = 0;
  auto starts = uniform_starts(c, 3);
  const SerialIKResult r = solve_serial_ik(c, target, Eigen::Vector3d::Zero(), o, [&] { ++asked; return starts(); });
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.reason, "not_converged");
  EXPECT_EQ(r.restarts, 7);
  EXPECT_EQ(asked, 1);  // one block of 8 starts served all 7 restarts
  EXPECT_NEAR(r.position_error, 0.1, 1e-4);  // the best it found: stretched out towards the target
}

TEST(SerialIK, SolutionsTheCallbackRejectsAreNotReturned) {
  const SerialChain c = planar_arm();
  const Eigen::Isometry3d target = c.fk(Eigen::Vector3d(0.3, 0.5, -0.2));
  SerialIKOptions o = generous();
  o.max_restarts = 5;
  int calls = 0;
  const SerialIKResult r = solve_serial_ik(c, target, Eigen::Vector3d::Zero(), o, uniform_starts(c, 4),
                                           [&](const Eigen::VectorXd&) { ++calls; return true; });
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.reason, "collision");
  EXPECT_EQ(calls, 6);  // every start converged, each solution was rejected
  // the callback rejects the elbow-up branch (q[1] > 0): a start that finds the other one succeeds
  const SerialIKResult up = solve_serial_ik(c, target, Eigen::Vector3d::Zero(), generous(), uniform_starts(c, 4),
                                            [](const Eigen::VectorXd& q) { return q[1] > 0; });
  ASSERT_TRUE(up.success);
  EXPECT_LT(up.q[1], 0);
}

TEST(SerialIK, BadChainsAndStartsAreRefused) {
  SerialChain c = planar_arm();
  c.axes[1] = Eigen::Vector3d(0, 0, 2);
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c = planar_arm();
  c.q_index[2] = 3;
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c = planar_arm();
  c.lower[0] = 1.0, c.upper[0] = -1.0;
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c = planar_arm();
  const Eigen::Isometry3d far = Eigen::Isometry3d(Eigen::Translation3d(2, 0, 0));
  EXPECT_THROW(solve_serial_ik(c, far, Eigen::Vector2d::Zero(), generous(), uniform_starts(c, 0)),
               std::invalid_argument);
  EXPECT_THROW(solve_serial_ik(c, far, Eigen::Vector3d::Zero(), generous(), [] { return Eigen::MatrixXd(0, 3); }),
               std::invalid_argument);
}
