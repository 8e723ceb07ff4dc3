#include "matgrasp/grasp/quality.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "core/checks.hpp"
#include "grasp/expanding_polytope.hpp"
#include "grasp/qhull_hull.hpp"

namespace matgrasp {
namespace {

using detail::HullStatus;

[[noreturn]] void bad(const std::string& what) { throw std::invalid_argument(what); }

std::string row_text(const Eigen::Ref<const Eigen::RowVectorXd>& r) {
  std::ostringstream s;
  s << "[";
  for (Eigen::Index k = 0; k < r.size(); ++k) s << (k ? ", " : "") << r[k];
  s << "]";
  return s.str();
}

template <class M>
void require_finite(const M& m, const char* name, const char* where) {
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    if (!m.row(i).allFinite())
      bad(std::string(where) + ": " + name + " must be finite; row " + std::to_string(i) +
          " is " + row_text(m.row(i)));
}

// Tangent frame of an inward normal (docs/grasp-quality.md): a = n x e_x, or
// n x e_z when n is (nearly) parallel to e_x; b = n x a. The known answers depend on it.
void tangent_frame(const Vec3& n, Vec3& a, Vec3& b) {
  a = n.cross(Vec3::UnitX());
  if (a.norm() < 1e-6) a = n.cross(Vec3::UnitZ());
  a.normalize();
  b = n.cross(a);
}

// Absolute slack for "on the facet plane" and "origin strictly inside": a few hundred units of
// roundoff in the largest wrench coordinate.
double tolerance_of(const Wrenches& w) {
  double scale = w.rows() ? w.cwiseAbs().maxCoeff() : 0.0;
  return 1e-12 * std::max(scale, std::numeric_limits<double>::min());
}

// rank(W) < 6 by the singular values: sigma_6 / sigma_1 < 1e-9. QR first, so the SVD runs on
// a 6 x 6 triangle whatever K is.
bool full_rank(const Wrenches& w) {
  Eigen::HouseholderQR<Eigen::Matrix<double, Eigen::Dynamic, 6>> qr(w);
  Eigen::Matrix<double, 6, 6> r = qr.matrixQR().topRows<6>().triangularView<Eigen::Upper>();
  Eigen::JacobiSVD<Eigen::Matrix<double, 6, 6>> svd(r);
  const auto& s = svd.singularValues();
  return s[0] > 0 && s[5] >= 1e-9 * s[0];
}

QualityResult from_distance(double distance, double volume, const Wrenches& w) {
  QualityResult out;
  out.num_wrenches = static_cast<int>(w.rows());
  out.volume = volume;
  // Origin strictly inside: every facet at a positive distance beyond roundoff. Otherwise
  // report 0, never the negative distance (its value depends on the hull routine's options).
  out.force_closure = distance > tolerance_of(w);
  out.epsilon = out.force_closure ? distance : 0.0;
  return out;
}

QualityResult not_force_closure(const Wrenches& w, double volume) {
  QualityResult out;
  out.num_wrenches = static_cast<int>(w.rows());
  out.volume = volume;
  return out;
}

QualityResult by_hull(const Wrenches& w) {
  const int K = static_cast<int>(w.rows());
  // "Q0" (no premerging) is the fastest; very symmetric input can make it fail with a
  // precision error, "Qt" (merge, then triangulate) copes (docs/grasp-quality.md).
  // Nearly symmetric input (symmetric up to ~1e-13) can still end in a wide-merge error;
  // searching all points for the initial simplex ("Qs") got past every such case we met, and
  // joggling ("QJ", answers off by ~1e-10) is the last resort. "QJ" is not tried earlier: on
  // flat input it reports a tiny positive epsilon (flat input stops at "Q0" or "Qt" anyway).
  static const char* const attempts[] = {"Q0", "Qt", "Qt Qs", "QJ"};
  detail::HullSummary h;
  std::string messages;
  for (const char* options : attempts) {
    h = detail::qhull_summary(w.data(), K, 6, options);
    if (h.status != HullStatus::Failed) break;
    messages += std::string("\n[") + options + "] " + h.message.substr(0, 300);
  }
  if (h.status == HullStatus::Flat) return not_force_closure(w, 0.0);
  if (h.status == HullStatus::Failed) {
    // Last resort before giving up: the expanding polytope needs no hull of everything.
    detail::ExpandResult e = detail::expanding_min_distance(w, tolerance_of(w));
    if (e.status == detail::ExpandStatus::Ok)
      return from_distance(e.min_distance, std::numeric_limits<double>::quiet_NaN(), w);
    if (e.status == detail::ExpandStatus::Flat) return not_force_closure(w, 0.0);
    throw std::runtime_error("epsilon_from_wrenches: convex hull of " + std::to_string(K) +
                             " wrenches failed with every qhull option tried:" + messages);
  }
  return from_distance(h.min_distance, h.volume, w);
}

}  // namespace

void check(const QualityOptions& o) {
  using detail::require;
  require(detail::finite(o.mu) && o.mu >= 0, "quality", "mu", "be a finite number >= 0", o.mu);
  require(o.cone_edges >= 3 && o.cone_edges <= 1024, "quality", "cone_edges", "be in 3..1024", o.cone_edges);
  require(detail::finite(o.torsional_friction) && o.torsional_friction >= 0, "quality", "torsional_friction",
          "be a finite length >= 0 in metres", o.torsional_friction);
  if (o.center) require(o.center->allFinite(), "quality", "center", "be finite", o.center->transpose());
  if (o.torque_scale)
    require(detail::finite(*o.torque_scale) && *o.torque_scale > 0, "quality", "torque_scale", "be a finite number > 0",
            *o.torque_scale);
}

Wrenches contact_wrenches(const Points& points, const Points& normals,
                          const QualityOptions& options) {
  const char* where = "contact_wrenches";
  if (points.rows() != normals.rows())
    bad(std::string(where) + ": points and normals must have the same shape (N, 3); got " +
        std::to_string(points.rows()) + " points and " + std::to_string(normals.rows()) +
        " normals");
  check(options);
  // Bound the wrench array (and the hull work on it) instead of exhausting memory.
  const int per_contact = options.cone_edges + (options.torsional_friction > 0 ? 2 : 0);
  if (static_cast<double>(points.rows()) * per_contact > 1e6)
    bad(std::string(where) + ": contacts x wrenches per contact must be at most 1,000,000, got " +
        std::to_string(points.rows()) + " x " + std::to_string(per_contact));
  require_finite(points, "points", where);
  require_finite(normals, "normals", where);
  const Eigen::Index N = points.rows();

  Vec3 c = Vec3::Zero();
  if (options.center) {
    c = *options.center;
    if (!c.allFinite()) bad(std::string(where) + ": center must be finite, got " + row_text(c.transpose()));
  } else if (N > 0) {
    c = points.colwise().mean().transpose();
  }
  double lambda = 1.0;
  if (options.torque_scale) {
    lambda = *options.torque_scale;
    if (!(std::isfinite(lambda) && lambda > 0))
      bad(std::string(where) + ": torque_scale must be a finite number > 0, got " +
          std::to_string(lambda));
  } else if (N > 0) {
    double r = (points.rowwise() - c.transpose()).rowwise().norm().maxCoeff();
    // All contacts at the centre: torques vanish whatever lambda is.
    lambda = r > 0 ? 1.0 / r : 1.0;
  }

  const int m = options.cone_edges;
  const double t = options.torsional_friction;
  Wrenches w(N * per_contact, 6);
  for (Eigen::Index i = 0; i < N; ++i) {
    Vec3 n = normals.row(i).transpose();
    double len = n.norm();
    // Normals are directions: any finite nonzero length is accepted and normalised.
    if (!(len > 1e-12))
      bad(std::string(where) + ": normals must be nonzero inward directions; row " +
          std::to_string(i) + " is " + row_text(normals.row(i)));
    n /= len;
    Vec3 a, b;
    tangent_frame(n, a, b);
    Vec3 arm = lambda * (points.row(i).transpose() - c);
    for (int j = 0; j < m; ++j) {
      double t = 2.0 * M_PI * j / m;
      Vec3 f = n + options.mu * (std::cos(t) * a + std::sin(t) * b);
      w.row(i * m + j).head<3>() = f.transpose();
      w.row(i * m + j).tail<3>() = arm.cross(f).transpose();
    }
    if (t > 0)
      for (int side = 0; side < 2; ++side) {
        const Eigen::Index r = N * m + 2 * i + side;
        w.row(r).head<3>() = n.transpose();
        w.row(r).tail<3>() = (arm.cross(n) + (side ? -1.0 : 1.0) * lambda * t * n).transpose();
      }
  }
  return w;
}

QualityResult epsilon_from_wrenches(const Wrenches& wrenches, EpsilonMethod method) {
  require_finite(wrenches, "wrenches", "epsilon_from_wrenches");
  const double no_volume = std::numeric_limits<double>::quiet_NaN();
  // Fewer than 7 points or rank < 6: the hull has no interior in R^6.
  if (wrenches.rows() < 7 || !full_rank(wrenches)) return not_force_closure(wrenches, 0.0);
  if (method == EpsilonMethod::Expanding) {
    detail::ExpandResult e = detail::expanding_min_distance(wrenches, tolerance_of(wrenches));
    if (e.status == detail::ExpandStatus::Ok) return from_distance(e.min_distance, no_volume, wrenches);
    if (e.status == detail::ExpandStatus::Flat) return not_force_closure(wrenches, 0.0);
    // Unstable: a thin facet would make the answer inexact; qhull decides.
  }
  return by_hull(wrenches);
}

QualityResult grasp_quality(const Points& points, const Points& normals,
                            const QualityOptions& options) {
  return epsilon_from_wrenches(contact_wrenches(points, normals, options), options.method);
}

}  // namespace matgrasp
