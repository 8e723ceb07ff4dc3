// A uniform 3D grid over points (sphere centres, surface samples) for radius queries.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "matgrasp/core/types.hpp"

namespace matgrasp {

class SphereGrid {
 public:
  // cell_size > 0, in metres; a good choice is the typical query radius.
  SphereGrid(const Points& points, double cell_size);

  // Indices of all points p with |p - query| <= radius, in increasing index order.
  std::vector<std::int32_t> within(const Vec3& query, double radius) const;
  // The same, appended to `out` (unsorted), for loops that reuse one buffer.
  void within(const Vec3& query, double radius, std::vector<std::int32_t>& out) const;
  // The nearest point within max_radius, or -1.
  std::int32_t nearest(const Vec3& query, double max_radius) const;
  // Calls visit(index, point) for every point within radius of query, in no fixed order:
  // for accumulating over a neighbourhood without building a list.
  template <class Visit>
  void for_each_within(const Vec3& query, double radius, Visit&& visit) const {
    const double r2 = radius * radius;
    visit_cells(query, radius, [&](std::int32_t i, const auto& p) {
      if ((p.transpose() - query).squaredNorm() <= r2) visit(i, p);
    });
  }

  double cell_size() const { return cell_; }
  Eigen::Index size() const { return points_.rows(); }
  const Points& points() const { return points_; }
  std::int64_t occupied_cells() const { return static_cast<std::int64_t>(cell_keys_.size()); }

 private:
  // visit(index, point) for the points of the cells the query box overlaps, cell by cell in
  // key order. The points are read from sorted_, a copy in cell order: the medial axis asks
  // ~400,000 of these per 100k samples, and reading them through order_ from the caller's
  // order was a cache miss each (SphereGrid::nearest was a fifth of the medial axis's time).
  template <class Visit>
  void visit_cells(const Vec3& q, double radius, Visit&& visit) const {
    if (cell_keys_.empty() || !(radius >= 0)) return;
    std::int64_t lo[3], hi[3];
    for (int k = 0; k < 3; ++k) {
      const double a = std::floor((q[k] - radius - origin_[k]) / cell_);
      const double b = std::floor((q[k] + radius - origin_[k]) / cell_);
      if (b < 0 || a > double(dims_[k] - 1)) return;
      lo[k] = std::max<std::int64_t>(0, static_cast<std::int64_t>(a));
      hi[k] = std::min<std::int64_t>(dims_[k] - 1, static_cast<std::int64_t>(b));
    }
    for (std::int64_t iz = lo[2]; iz <= hi[2]; ++iz)
      for (std::int64_t iy = lo[1]; iy <= hi[1]; ++iy) {
        // Cells along x are contiguous keys, so their points are one run of sorted_: found in
        // the dense table where the grid is small enough, else by one binary search per row.
        const std::int64_t first = key(lo[0], iy, iz), last = key(hi[0], iy, iz);
        std::int32_t begin, end;
        if (!dense_first_.empty()) {
          begin = dense_first_[static_cast<size_t>(first)];
          end = dense_first_[static_cast<size_t>(last) + 1];
        } else {
          auto a = std::lower_bound(cell_keys_.begin(), cell_keys_.end(), first);
          auto b = std::upper_bound(a, cell_keys_.end(), last);
          begin = cell_start_[static_cast<size_t>(a - cell_keys_.begin())];
          end = cell_start_[static_cast<size_t>(b - cell_keys_.begin())];
        }
        for (std::int32_t j = begin; j < end; ++j) visit(order_[j], sorted_.row(j));
      }
  }
  std::int64_t key(std::int64_t ix, std::int64_t iy, std::int64_t iz) const {
    return ix + dims_[0] * (iy + dims_[1] * iz);
  }

  Points points_;
  double cell_;
  Vec3 origin_;
  std::int64_t dims_[3];
  std::vector<std::int64_t> cell_keys_;    // sorted, unique occupied cells
  std::vector<std::int32_t> cell_start_;   // into order_, one more than cell_keys_
  std::vector<std::int32_t> order_;        // point indices sorted by cell
  Points sorted_;                          // the points in that order
  // Where the grid has at most kDenseCells cells: per cell key, the first position in order_
  // of its points (one more entry than cells); empty otherwise.
  std::vector<std::int32_t> dense_first_;
  static constexpr double kDenseCells = 8e6;
};

}  // namespace matgrasp
