// A uniform 3D grid over points (sphere centres, surface samples) for radius queries.
#pragma once

#include <vector>

#include "matgrasp/types.hpp"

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

  double cell_size() const { return cell_; }
  Eigen::Index size() const { return points_.rows(); }
  const Points& points() const { return points_; }
  std::int64_t occupied_cells() const { return static_cast<std::int64_t>(cell_keys_.size()); }

 private:
  template <class Visit>
  void visit_cells(const Vec3& query, double radius, Visit&& visit) const;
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
};

}  // namespace matgrasp
