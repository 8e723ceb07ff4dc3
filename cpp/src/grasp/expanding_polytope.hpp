// Distance from the origin to the boundary of the convex hull of points in R^6, without
// building the whole hull: an expanding polytope (the EPA of collision detection; for grasps
// Zheng, "An efficient algorithm for a grasp quality measure", IEEE T-RO 2013).
#pragma once

#include "matgrasp/grasp/quality.hpp"

namespace matgrasp::detail {

enum class ExpandStatus {
  Ok,
  Flat,      // no 7 affinely independent points: the hull has no interior
  Unstable,  // a thin facet or a broken horizon: the answer would not be exact, use qhull
};

struct ExpandResult {
  ExpandStatus status = ExpandStatus::Unstable;
  // Signed distance from the origin to the nearest facet plane of the hull (negative when
  // the origin is outside); exact up to `tolerance` (absolute).
  double min_distance = 0;
  int iterations = 0;
  int facets = 0;  // facets created in all
};

// points: (K, 6) with K >= 7. tolerance: absolute slack of the stopping and visibility tests
// (a point this close to a facet plane counts as on it).
ExpandResult expanding_min_distance(const Wrenches& points, double tolerance);

}  // namespace matgrasp::detail
