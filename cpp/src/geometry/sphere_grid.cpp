#include "matgrasp/geometry/sphere_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace matgrasp {

SphereGrid::SphereGrid(const Points& points, double cell_size) : points_(points), cell_(cell_size) {
  if (!(cell_size > 0) || !std::isfinite(cell_size))
    throw std::invalid_argument("SphereGrid: cell_size must be a positive number, got " +
                                std::to_string(cell_size));
  if (!points.allFinite()) throw std::invalid_argument("SphereGrid: points contain NaN or infinity");
  const Eigen::Index n = points.rows();
  if (n == 0) {
    origin_.setZero();
    dims_[0] = dims_[1] = dims_[2] = 1;
    cell_start_.push_back(0);
    return;
  }
  origin_ = points.colwise().minCoeff().transpose();
  const Vec3 extent = points.colwise().maxCoeff().transpose() - origin_;
  // Keep the key space inside int64: coarsen the cells if the extent would overflow it.
  for (;;) {
    double total = 1;
    for (int k = 0; k < 3; ++k) total *= std::floor(extent[k] / cell_) + 1;
    if (total < 4e18) break;
    cell_ *= 2;
  }
  for (int k = 0; k < 3; ++k) dims_[k] = static_cast<std::int64_t>(std::floor(extent[k] / cell_)) + 1;

  std::vector<std::int64_t> keys(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    std::int64_t c[3];
    for (int k = 0; k < 3; ++k)
      c[k] = std::min<std::int64_t>(dims_[k] - 1, static_cast<std::int64_t>((points(i, k) - origin_[k]) / cell_));
    keys[i] = key(c[0], c[1], c[2]);
  }
  order_.resize(n);
  std::iota(order_.begin(), order_.end(), 0);
  std::stable_sort(order_.begin(), order_.end(), [&](std::int32_t a, std::int32_t b) { return keys[a] < keys[b]; });
  for (Eigen::Index j = 0; j < n; ++j) {
    const std::int64_t k = keys[order_[j]];
    if (cell_keys_.empty() || cell_keys_.back() != k) {
      cell_keys_.push_back(k);
      cell_start_.push_back(static_cast<std::int32_t>(j));
    }
  }
  cell_start_.push_back(static_cast<std::int32_t>(n));
  sorted_.resize(n, 3);
  for (Eigen::Index j = 0; j < n; ++j) sorted_.row(j) = points.row(order_[j]);
  const double cells = double(dims_[0]) * double(dims_[1]) * double(dims_[2]);
  if (cells <= kDenseCells) {
    dense_first_.assign(static_cast<size_t>(cells) + 1, 0);
    size_t c = 0;  // the next occupied cell
    for (size_t k = 0; k + 1 < dense_first_.size(); ++k) {
      while (c < cell_keys_.size() && cell_keys_[c] < static_cast<std::int64_t>(k)) ++c;
      dense_first_[k] = cell_start_[c];
    }
    dense_first_.back() = static_cast<std::int32_t>(n);
  }
}

void SphereGrid::within(const Vec3& q, double radius, std::vector<std::int32_t>& out) const {
  const double r2 = radius * radius;
  visit_cells(q, radius, [&](std::int32_t i, const auto& p) {
    if ((p.transpose() - q).squaredNorm() <= r2) out.push_back(i);
  });
}

std::vector<std::int32_t> SphereGrid::within(const Vec3& q, double radius) const {
  std::vector<std::int32_t> out;
  within(q, radius, out);
  std::sort(out.begin(), out.end());
  return out;
}

std::int32_t SphereGrid::nearest(const Vec3& q, double max_radius) const {
  std::int32_t best = -1;
  double best_d2 = std::numeric_limits<double>::infinity();
  const double limit2 = max_radius * max_radius;
  visit_cells(q, max_radius, [&](std::int32_t i, const auto& p) {
    const double d2 = (p.transpose() - q).squaredNorm();
    // Ties go to the lower index so the answer does not depend on cell order.
    if (d2 <= limit2 && (d2 < best_d2 || (d2 == best_d2 && i < best))) {
      best_d2 = d2;
      best = i;
    }
  });
  return best;
}

}  // namespace matgrasp
