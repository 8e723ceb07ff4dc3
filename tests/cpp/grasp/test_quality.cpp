// Known answers and invariances of the epsilon measure (docs/grasp-quality.md),
// for both epsilon routines.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <thread>
#include <vector>

#include "matgrasp/grasp/quality.hpp"

using namespace matgrasp;

namespace {

constexpr double kKnown = 1e-6;  // the facts' answers are given to 9 digits
constexpr double kExact = 1e-9;  // two exact routines on the same input
const EpsilonMethod kMethods[] = {EpsilonMethod::Hull, EpsilonMethod::Expanding};

double eps(const Wrenches& w, EpsilonMethod m) { return epsilon_from_wrenches(w, m).epsilon; }

Wrenches rows(const std::vector<Eigen::Matrix<double, 6, 1>>& v) {
  Wrenches w(v.size(), 6);
  for (size_t i = 0; i < v.size(); ++i) w.row(i) = v[i].transpose();
  return w;
}

// Vertices of a centred regular 6-simplex with circumradius R: the standard basis of R^7
// minus its centroid, expressed in an orthonormal basis of the hyperplane sum(x) = 0.
Wrenches regular_simplex(double R) {
  Eigen::Matrix<double, 7, 7> e = Eigen::Matrix<double, 7, 7>::Identity();
  e.rowwise() -= e.colwise().mean();
  Eigen::Matrix<double, 7, 6> basis =
      Eigen::HouseholderQR<Eigen::Matrix<double, 7, 6>>(e.leftCols<6>()).householderQ() *
      Eigen::Matrix<double, 7, 6>::Identity();
  Wrenches v = e * basis;
  v *= R / v.row(0).norm();
  return v;
}

struct Grasp {
  Points p, n;
};

// Contacts on a unit sphere around the origin with normals tilted off the inward radial
// direction: a mix of force-closure and non-force-closure grasps.
Grasp random_grasp(std::mt19937& rng, int contacts) {
  std::normal_distribution<double> g(0.0, 1.0);
  Grasp out{Points(contacts, 3), Points(contacts, 3)};
  for (int i = 0; i < contacts; ++i) {
    Vec3 p(g(rng), g(rng), g(rng));
    p.normalize();
    Vec3 tilt(g(rng), g(rng), g(rng));
    out.p.row(i) = p.transpose();
    out.n.row(i) = (-p + 0.3 * tilt).normalized().transpose();
  }
  return out;
}

QualityOptions opts(double mu, int m = 8) {
  QualityOptions o;
  o.mu = mu;
  o.cone_edges = m;
  o.center = Vec3::Zero();
  o.torque_scale = 1.0;
  return o;
}

Grasp tetrahedron() {
  Grasp t{Points(4, 3), Points(4, 3)};
  t.p << 1, 1, 1, 1, -1, -1, -1, 1, -1, -1, -1, 1;
  t.p /= std::sqrt(3.0);
  t.n = -t.p;
  return t;
}

}  // namespace

TEST(EpsilonFromWrenches, CrossPolytope) {
  std::vector<Eigen::Matrix<double, 6, 1>> v;
  for (int k = 0; k < 6; ++k)
    for (double s : {1.0, -1.0}) v.push_back(s * Eigen::Matrix<double, 6, 1>::Unit(k));
  for (auto m : kMethods) {
    QualityResult r = epsilon_from_wrenches(rows(v), m);
    EXPECT_NEAR(r.epsilon, 1 / std::sqrt(6.0), kKnown);
    EXPECT_TRUE(r.force_closure);
    EXPECT_EQ(r.num_wrenches, 12);
  }
  // 2^6 / 6!: the L1 unit ball of R^6.
  EXPECT_NEAR(epsilon_from_wrenches(rows(v)).volume, 64.0 / 720.0, 1e-12);
}

TEST(EpsilonFromWrenches, CubeCorners) {
  Wrenches w(64, 6);
  for (int i = 0; i < 64; ++i)
    for (int k = 0; k < 6; ++k) w(i, k) = (i >> k) & 1 ? 1.0 : -1.0;
  for (auto m : kMethods) EXPECT_NEAR(eps(w, m), 1.0, kKnown);
  EXPECT_NEAR(epsilon_from_wrenches(w).volume, 64.0, 1e-9);
}

TEST(EpsilonFromWrenches, RegularSimplexAndShifts) {
  const double R = 2.0;
  Wrenches s = regular_simplex(R);
  for (auto m : kMethods) EXPECT_NEAR(eps(s, m), R / 6, kKnown);
  // Shifted by v, facet f (outward normal a_f = -vertex_f / R) moves to distance
  // R/6 + a_f . v; epsilon is the smallest of these while positive, else 0.
  std::mt19937 rng(7);
  std::normal_distribution<double> g(0.0, 1.0);
  int inside = 0, outside = 0;
  for (int t = 0; t < 40; ++t) {
    Eigen::Matrix<double, 6, 1> v;
    for (int k = 0; k < 6; ++k) v[k] = g(rng);
    v *= (0.02 + 0.02 * t) / v.norm();  // up to 0.8 > R/6: the origin leaves the hull
    double expected = R / 6 + (-s / R * v).minCoeff();
    expected = std::max(expected, 0.0);
    (expected > 0 ? inside : outside)++;
    Wrenches shifted = s.rowwise() + v.transpose();
    for (auto m : kMethods) EXPECT_NEAR(eps(shifted, m), expected, kKnown) << "shift " << t;
  }
  EXPECT_GT(inside, 3);
  EXPECT_GT(outside, 3);
}

TEST(EpsilonFromWrenches, FlatAndTooFew) {
  std::mt19937 rng(3);
  std::normal_distribution<double> g(0.0, 1.0);
  Wrenches w(40, 6);
  for (int i = 0; i < 40; ++i)
    for (int k = 0; k < 6; ++k) w(i, k) = k == 4 ? 0.0 : g(rng);
  for (auto m : kMethods) {
    QualityResult r = epsilon_from_wrenches(w, m);
    EXPECT_EQ(r.epsilon, 0.0);
    EXPECT_FALSE(r.force_closure);
  }
  // Affinely flat but of full linear rank: all points on the plane x_0 = 1.
  w.col(4).setConstant(1.0);
  w.col(0).setConstant(1.0);
  for (auto m : kMethods) EXPECT_EQ(eps(w, m), 0.0);
  // Six points can span R^6 linearly but enclose no volume.
  Wrenches six = Wrenches::Identity(6, 6);
  EXPECT_FALSE(epsilon_from_wrenches(six).force_closure);
}

TEST(EpsilonFromWrenches, NeverNegative) {
  // A simplex far from the origin: the origin is outside, epsilon is 0, not the distance.
  Wrenches s = regular_simplex(1.0);
  s.col(0).array() += 5.0;
  for (auto m : kMethods) {
    QualityResult r = epsilon_from_wrenches(s, m);
    EXPECT_EQ(r.epsilon, 0.0);
    EXPECT_FALSE(r.force_closure);
  }
}

TEST(GraspQuality, AntipodalSphereContactsHaveRankFive) {
  Points p(2, 3), n(2, 3);
  p << 0, 0, 1, 0, 0, -1;
  n = -p;
  for (double mu : {0.1, 0.5, 1.0, 3.0})
    for (int m : {4, 8, 16})
      for (auto method : kMethods) {
        QualityOptions o = opts(mu, m);
        o.method = method;
        QualityResult r = grasp_quality(p, n, o);
        EXPECT_EQ(r.epsilon, 0.0);
        EXPECT_FALSE(r.force_closure);
      }
}

TEST(GraspQuality, FrictionlessSixContactsNeverForceClosure) {
  std::mt19937 rng(11);
  for (int t = 0; t < 50; ++t) {
    Grasp g = random_grasp(rng, 1 + t % 6);
    for (auto method : kMethods) {
      QualityOptions o = opts(0.0);
      o.method = method;
      EXPECT_FALSE(grasp_quality(g.p, g.n, o).force_closure);
    }
  }
  // The cube's six face contacts without friction: still not.
  Points p(6, 3);
  p << 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1;
  EXPECT_FALSE(grasp_quality(p, -p, opts(0.0)).force_closure);
}

TEST(GraspQuality, CubeFaceCentres) {
  for (double h : {1.0, 0.05}) {
    Points p(6, 3);
    p << 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1;
    p *= h;
    for (double mu : {0.5, 1.0})
      for (auto method : kMethods) {
        QualityOptions o = opts(mu);
        o.torque_scale = 1 / h;
        o.method = method;
        QualityResult r = grasp_quality(p, -p, o);
        EXPECT_NEAR(r.epsilon, mu * std::sqrt(2.0 / 3.0), kKnown) << "h " << h << " mu " << mu;
        EXPECT_TRUE(r.force_closure);
        EXPECT_EQ(r.num_wrenches, 48);
      }
  }
}

TEST(GraspQuality, RegularTetrahedron) {
  Grasp t = tetrahedron();
  const double mus[] = {0.3, 0.5, 1.0};
  const double expected[] = {0.206996300, 0.343027459, 0.689185670};
  for (int i = 0; i < 3; ++i)
    for (auto method : kMethods) {
      QualityOptions o = opts(mus[i]);
      o.method = method;
      EXPECT_NEAR(grasp_quality(t.p, t.n, o).epsilon, expected[i], kKnown);
    }
  // Bounds for any edge count: mu cos(pi/m) / sqrt(2) <= epsilon_m <= mu / sqrt(2).
  for (int m : {6, 12, 32}) {
    double e = grasp_quality(t.p, t.n, opts(0.5, m)).epsilon;
    EXPECT_GE(e, 0.5 * std::cos(M_PI / m) / std::sqrt(2.0) - kKnown);
    EXPECT_LE(e, 0.5 / std::sqrt(2.0) + kKnown);
  }
}

TEST(GraspQuality, DefaultsUseCentroidAndLargestArm) {
  // The tetrahedron's centroid is the origin and every contact is at distance 1, so the
  // defaults reproduce center = 0, lambda = 1.
  Grasp t = tetrahedron();
  QualityOptions o;
  o.mu = 0.5;
  EXPECT_NEAR(grasp_quality(t.p, t.n, o).epsilon, 0.343027459, kKnown);
}

TEST(GraspQuality, InvariantToTranslationPermutationAndScale) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  int closures = 0;
  for (int t = 0; t < 30; ++t) {
    Grasp g = random_grasp(rng, 4 + t % 4);
    QualityOptions o = opts(0.6);
    double e0 = grasp_quality(g.p, g.n, o).epsilon;
    closures += e0 > 0;

    Vec3 shift(u(rng), u(rng), u(rng));
    QualityOptions moved = o;
    moved.center = shift;
    Points p1 = g.p.rowwise() + shift.transpose();
    EXPECT_NEAR(grasp_quality(p1, g.n, moved).epsilon, e0, kExact);

    std::vector<int> perm(g.p.rows());
    for (size_t i = 0; i < perm.size(); ++i) perm[i] = static_cast<int>(perm.size() - 1 - i);
    std::shuffle(perm.begin(), perm.end(), rng);
    Points p2(g.p.rows(), 3), n2(g.p.rows(), 3);
    for (size_t i = 0; i < perm.size(); ++i) p2.row(i) = g.p.row(perm[i]), n2.row(i) = g.n.row(perm[i]);
    EXPECT_NEAR(grasp_quality(p2, n2, o).epsilon, e0, kExact);

    // Scaling the object by s with lambda = 1 / r_max leaves epsilon unchanged.
    const double s = 0.037;
    QualityOptions scaled = o;
    scaled.torque_scale = 1.0 / s;
    EXPECT_NEAR(grasp_quality(g.p * s, g.n, scaled).epsilon, e0, kExact);
  }
  EXPECT_GT(closures, 5);
}

TEST(GraspQuality, MonotoneInFrictionEdgesAndContacts) {
  std::mt19937 rng(9);
  for (int t = 0; t < 30; ++t) {
    Grasp g = random_grasp(rng, 4 + t % 3);
    double last = 0;
    for (double mu : {0.2, 0.4, 0.6, 0.9, 1.3}) {
      double e = grasp_quality(g.p, g.n, opts(mu)).epsilon;
      EXPECT_GE(e, last - kExact) << "mu " << mu;
      last = e;
    }
    // Edges at t_j = 2 pi j / m: the 4 edges are among the 8, the 8 among the 16.
    last = 0;
    for (int m : {4, 8, 16}) {
      double e = grasp_quality(g.p, g.n, opts(0.7, m)).epsilon;
      EXPECT_GE(e, last - kExact) << "m " << m;
      last = e;
    }
    Grasp more = random_grasp(rng, 2);
    Points p(g.p.rows() + 2, 3), n(g.p.rows() + 2, 3);
    p << g.p, more.p;
    n << g.n, more.n;
    EXPECT_GE(grasp_quality(p, n, opts(0.5)).epsilon,
              grasp_quality(g.p, g.n, opts(0.5)).epsilon - kExact);
  }
}

TEST(GraspQuality, WrongTorqueCentreChangesEpsilon) {
  Grasp t = tetrahedron();
  QualityOptions o = opts(0.5);
  o.center = Vec3(0.5, -0.4, 0.3);
  EXPECT_LT(grasp_quality(t.p, t.n, o).epsilon, 0.343027459 - 0.05);
}

TEST(EpsilonMethods, AgreeOnRandomGrasps) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> mu(0.1, 1.2);
  int closures = 0;
  for (int t = 0; t < 300; ++t) {
    Grasp g = random_grasp(rng, 2 + t % 9);
    QualityOptions o = opts(mu(rng), t % 3 == 0 ? 4 : 8);
    Wrenches w = contact_wrenches(g.p, g.n, o);
    QualityResult hull = epsilon_from_wrenches(w, EpsilonMethod::Hull);
    QualityResult fast = epsilon_from_wrenches(w, EpsilonMethod::Expanding);
    EXPECT_NEAR(fast.epsilon, hull.epsilon, kExact) << "grasp " << t;
    EXPECT_EQ(fast.force_closure, hull.force_closure) << "grasp " << t;
    closures += hull.force_closure;
  }
  EXPECT_GT(closures, 60);
  EXPECT_LT(closures, 280);
}

TEST(EpsilonMethods, AgreeOnNearlySymmetricGrasps) {
  // The cube's face contacts perturbed by 1e-14 .. 1e-3: nearly coplanar wrenches, where
  // qhull meets precision errors and the expanding polytope thin facets (both fall back).
  std::mt19937 rng(21);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> decade(-14.0, -3.0);
  for (int t = 0; t < 60; ++t) {
    double noise = std::pow(10.0, decade(rng));
    Points p(6, 3);
    p << 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1;
    Points n = -p;
    for (int i = 0; i < 6; ++i)
      for (int k = 0; k < 3; ++k) p(i, k) += noise * g(rng), n(i, k) += noise * g(rng);
    QualityOptions o = opts(t % 2 ? 1.0 : 0.5, t % 3 == 0 ? 16 : 8);
    Wrenches w = contact_wrenches(p, n, o);
    // (No comparison with the unperturbed answer: near n = +-e_x the tangent rule switches
    // frames, so a tiny tilt can turn the cone edges.)
    EXPECT_NEAR(eps(w, EpsilonMethod::Expanding), eps(w, EpsilonMethod::Hull), kExact) << "grasp " << t;
  }
}

TEST(EpsilonMethods, ThreadSafe) {
  std::mt19937 rng(2);
  std::vector<Wrenches> ws;
  for (int t = 0; t < 40; ++t) {
    Grasp g = random_grasp(rng, 5 + t % 4);
    ws.push_back(contact_wrenches(g.p, g.n, opts(0.7)));
  }
  std::vector<double> serial;
  for (const auto& w : ws) serial.push_back(eps(w, EpsilonMethod::Hull));
  std::vector<std::vector<double>> par(4, std::vector<double>(ws.size()));
  std::vector<std::thread> threads;
  for (int k = 0; k < 4; ++k)
    threads.emplace_back([&, k] {
      for (size_t i = 0; i < ws.size(); ++i)
        par[k][i] = eps(ws[i], k % 2 ? EpsilonMethod::Hull : EpsilonMethod::Expanding);
    });
  for (auto& th : threads) th.join();
  for (int k = 0; k < 4; ++k)
    for (size_t i = 0; i < ws.size(); ++i) EXPECT_NEAR(par[k][i], serial[i], kExact);
}

TEST(ContactWrenches, LayoutAndFrame) {
  Points p(1, 3), n(1, 3);
  p << 0.1, 0.2, 0.3;
  n << 2, 0, 0;  // not unit, and along e_x: the e_z rule applies
  QualityOptions o = opts(0.5, 4);
  Wrenches w = contact_wrenches(p, n, o);
  ASSERT_EQ(w.rows(), 4);
  // a = e_x x e_z = -e_y, b = e_x x a = -e_z; edge 0 = n + mu a.
  EXPECT_NEAR((w.row(0).head<3>() - Eigen::RowVector3d(1, -0.5, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((w.row(1).head<3>() - Eigen::RowVector3d(1, 0, -0.5)).norm(), 0, 1e-15);
  Vec3 f = w.row(0).head<3>().transpose();
  EXPECT_NEAR((w.row(0).tail<3>().transpose() - p.row(0).transpose().cross(f)).norm(), 0, 1e-15);
}

TEST(ContactWrenches, RejectsBadInput) {
  Points p(2, 3), n(2, 3);
  p << 0, 0, 1, 0, 0, -1;
  n = -p;
  Points n1 = n.topRows(1);
  EXPECT_THROW(contact_wrenches(p, n1), std::invalid_argument);
  Points nan = p;
  nan(1, 2) = NAN;
  EXPECT_THROW(contact_wrenches(nan, n), std::invalid_argument);
  EXPECT_THROW(contact_wrenches(p, nan), std::invalid_argument);
  Points zero = n;
  zero.row(0).setZero();
  EXPECT_THROW(contact_wrenches(p, zero), std::invalid_argument);
  QualityOptions o;
  o.mu = -0.1;
  EXPECT_THROW(contact_wrenches(p, n, o), std::invalid_argument);
  o = {};
  o.cone_edges = 2;
  EXPECT_THROW(contact_wrenches(p, n, o), std::invalid_argument);
  o = {};
  o.torque_scale = 0.0;
  EXPECT_THROW(contact_wrenches(p, n, o), std::invalid_argument);
  o = {};
  o.center = Vec3(0, INFINITY, 0);
  EXPECT_THROW(contact_wrenches(p, n, o), std::invalid_argument);
  Wrenches w = Wrenches::Zero(8, 6);
  w(3, 3) = NAN;
  EXPECT_THROW(epsilon_from_wrenches(w), std::invalid_argument);
  try {
    contact_wrenches(p, n1);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("2 points and 1 normals"), std::string::npos) << e.what();
  }
}

// Two antipodal contacts on the unit sphere: point contacts leave the turn about their line
// free (rank 5); soft-finger contacts (torsional_friction > 0) hold it, by both routines alike.
TEST(GraspQuality, AntipodalSoftFingerContactsAreForceClosure) {
  Points p(2, 3);
  p << 0, 0, 1, 0, 0, -1;
  const Points n = -p;
  for (EpsilonMethod m : kMethods) {
    QualityOptions o;
    o.center = Vec3::Zero();
    o.torque_scale = 1.0;
    o.method = m;
    EXPECT_FALSE(grasp_quality(p, n, o).force_closure);
    o.torsional_friction = 0.2;
    const QualityResult soft = grasp_quality(p, n, o);
    EXPECT_TRUE(soft.force_closure);
    EXPECT_EQ(soft.num_wrenches, 2 * (o.cone_edges + 2));
    o.method = EpsilonMethod::Hull;
    EXPECT_NEAR(soft.epsilon, grasp_quality(p, n, o).epsilon, kExact);
  }
  QualityOptions bad;
  bad.torsional_friction = -1e-3;
  EXPECT_THROW(check(bad), std::invalid_argument);
}
