#include "matgrasp/mat/symmetry.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

#include "matgrasp/geometry/sphere_grid.hpp"
#include "core/checks.hpp"
#include "core/parallel.hpp"

namespace matgrasp {

const char* to_string(SymmetryClass c) {
  switch (c) {
    case SymmetryClass::filtered: return "filtered";
    case SymmetryClass::too_few: return "too_few";
    case SymmetryClass::axis: return "axis";
    case SymmetryClass::plane_rim: return "plane_rim";
    case SymmetryClass::plane_inside: return "plane_inside";
    case SymmetryClass::point: return "point";
  }
  return "unknown";
}

void check(const SphereFilterOptions& o) {
  using detail::require;
  require(o.min_object_angle >= 0 && o.min_object_angle <= 3.15, "filter", "min_object_angle",
          "be an angle in [0, pi] radians", o.min_object_angle);
  require(o.k >= 0 && o.k <= 1, "filter", "k (r >= k r_max)",
          "lie in [0, 1]", o.k);
  require(o.max_diameter >= 0 && detail::finite(o.max_diameter), "filter", "max_diameter",
          "be a length >= 0 in metres (0 = off)", o.max_diameter);
}

void check(const LocalSymmetryOptions& o) {
  using detail::require;
  check(o.filter);
  require(o.r_n > 0 && detail::finite(o.r_n), "local_symmetry", "r_n", "be a positive length in metres", o.r_n);
  require(o.axis_threshold >= 0 && o.axis_threshold <= 1, "local_symmetry", "axis_threshold", "lie in [0, 1]",
          o.axis_threshold);
  require(o.point_spread >= 0 && o.point_spread <= 1, "local_symmetry", "point_spread", "lie in [0, 1] (0 = off)",
          o.point_spread);
  require(o.plane_threshold >= o.axis_threshold && o.plane_threshold <= 1, "local_symmetry", "plane_threshold",
          "lie in [axis_threshold, 1]", o.plane_threshold);
  require(o.min_neighbours >= 2, "local_symmetry", "min_neighbours", "be >= 2", o.min_neighbours);
  require(o.threads >= 0 && o.threads <= 1024, "local_symmetry", "threads", "be in 0..1024 (0 = all cores)", o.threads);
}

Eigen::Matrix<bool, Eigen::Dynamic, 1> filter_spheres(const MedialAxis& ma, const SphereFilterOptions& o) {
  check(o);
  const double r_max = ma.size() ? ma.radii.maxCoeff() : 0.0;
  Eigen::Matrix<bool, Eigen::Dynamic, 1> keep(ma.size());
  for (Eigen::Index i = 0; i < ma.size(); ++i) {
    const double r = ma.radii[i];
    keep[i] = ma.object_angles[i] >= o.min_object_angle && r >= o.k * r_max &&
              (o.max_diameter <= 0 || 2 * r <= o.max_diameter);
  }
  return keep;
}

LocalSymmetry local_symmetry(const MedialAxis& ma, const LocalSymmetryOptions& o) {
  check(o);
  const Eigen::Index n = ma.size();
  LocalSymmetry out;
  out.options = o;
  out.passed = filter_spheres(ma, o.filter);
  out.classes = Eigen::Matrix<std::int8_t, Eigen::Dynamic, 1>::Constant(n, static_cast<std::int8_t>(SymmetryClass::filtered));
  out.rho = Vector::Constant(n, std::numeric_limits<double>::quiet_NaN());
  out.e1 = out.e2 = out.e3 = out.centroids = Points::Zero(n, 3);
  out.neighbours = IndexVector::Zero(n);
  out.r_max = n ? ma.radii.maxCoeff() : 0.0;

  // Grid over the filtered centres only: neighbourhoods are made of filtered spheres.
  std::vector<std::int32_t> kept;
  for (Eigen::Index i = 0; i < n; ++i)
    if (out.passed[i]) kept.push_back(static_cast<std::int32_t>(i));
  Points kept_centers(static_cast<Eigen::Index>(kept.size()), 3);
  for (size_t j = 0; j < kept.size(); ++j) kept_centers.row(j) = ma.centers.row(kept[j]);
  const SphereGrid grid(kept_centers, o.r_n);

  detail::parallel_chunks(kept.size(), o.threads, [&](size_t begin, size_t end) {
    for (size_t j = begin; j < end; ++j) {
      const std::int32_t i = kept[j];
      // First and second moments in one pass, relative to the query centre (no cancellation
      // at object coordinates far from the origin).
      const Vec3 q = kept_centers.row(j).transpose();
      Vec3 sum = Vec3::Zero();
      Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
      int count = 0;
      grid.for_each_within(q, o.r_n, [&](std::int32_t, const auto& p) {
        const Vec3 d = p.transpose() - q;
        sum += d;
        outer.noalias() += d * d.transpose();
        ++count;
      });
      out.neighbours[i] = count;
      if (count < std::max(2, o.min_neighbours)) {
        out.classes[i] = static_cast<std::int8_t>(SymmetryClass::too_few);
        continue;
      }
      const Vec3 offset = sum / count;
      const Vec3 mean = q + offset;
      const Eigen::Matrix3d cov = outer / count - offset * offset.transpose();
      // Eigenvalues of the covariance are the squared singular values of the centred
      // centres over n: the same ratios as the original's SVD.
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
      const Vec3 lambda = eig.eigenvalues();  // ascending
      out.centroids.row(i) = mean.transpose();
      out.e1.row(i) = eig.eigenvectors().col(2).transpose();
      out.e2.row(i) = eig.eigenvectors().col(1).transpose();
      out.e3.row(i) = eig.eigenvectors().col(0).transpose();
      if (!(lambda[2] > 0) || std::sqrt(lambda[2]) < o.point_spread * o.r_n) {
        // all at (or about) one point: a ball
        out.classes[i] = static_cast<std::int8_t>(o.point_spread > 0 ? SymmetryClass::point : SymmetryClass::too_few);
        if (lambda[2] > 0) out.rho[i] = std::max(0.0, lambda[1]) / lambda[2];
        continue;
      }
      const double rho = std::max(0.0, lambda[1]) / lambda[2];
      out.rho[i] = rho;
      out.classes[i] = static_cast<std::int8_t>(rho <= o.axis_threshold    ? SymmetryClass::axis
                                                : rho <= o.plane_threshold ? SymmetryClass::plane_rim
                                                                           : SymmetryClass::plane_inside);
    }
  });
  return out;
}

}  // namespace matgrasp
