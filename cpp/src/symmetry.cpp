#include "matgrasp/symmetry.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

#include "matgrasp/sphere_grid.hpp"
#include "parallel.hpp"

namespace matgrasp {

Eigen::Matrix<bool, Eigen::Dynamic, 1> filter_spheres(const MedialAxis& ma, const SphereFilterOptions& o) {
  if (!(o.min_radius_ratio >= 0) || !(o.max_diameter >= 0))
    throw std::invalid_argument("filter: min_radius_ratio and max_diameter must be >= 0");
  const double r_max = ma.size() ? ma.radii.maxCoeff() : 0.0;
  Eigen::Matrix<bool, Eigen::Dynamic, 1> keep(ma.size());
  for (Eigen::Index i = 0; i < ma.size(); ++i) {
    const double r = ma.radii[i];
    keep[i] = ma.object_angles[i] >= o.min_object_angle && r >= o.min_radius_ratio * r_max &&
              (o.max_diameter <= 0 || 2 * r <= o.max_diameter);
  }
  return keep;
}

LocalSymmetry local_symmetry(const MedialAxis& ma, const LocalSymmetryOptions& o) {
  if (!(o.r_n > 0) || !std::isfinite(o.r_n))
    throw std::invalid_argument("local_symmetry: r_n must be a positive length in metres, got " + std::to_string(o.r_n));
  if (!(o.axis_threshold >= 0) || !(o.plane_threshold >= o.axis_threshold))
    throw std::invalid_argument("local_symmetry: need 0 <= axis_threshold <= plane_threshold");
  const Eigen::Index n = ma.size();
  LocalSymmetry out;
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
      if (!(lambda[2] > 0)) {
        out.classes[i] = static_cast<std::int8_t>(SymmetryClass::too_few);  // all at one point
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
