// Sphere filtering and local symmetry of the medial axis (paper Sec. II-D; the original
// implementation's rules and defaults: docs/planner.md).
#pragma once

#include "matgrasp/mat/medial_axis.hpp"

namespace matgrasp {

struct SphereFilterOptions {
  double min_object_angle = 2.0943951023931953;  // 120 deg: "do not touch" below
  double k = 0.0;                                // k in r >= k r_max (paper: 0.3, 0.5, 0.7)
  double max_diameter = 0.0;                     // > 0: drop spheres with 2r above it (hand aperture)
};

// (N,) flags of the spheres that pass the filters.
Eigen::Matrix<bool, Eigen::Dynamic, 1> filter_spheres(const MedialAxis& ma, const SphereFilterOptions& options = {});

enum class SymmetryClass : std::int8_t {
  filtered = 0,      // did not pass the sphere filters
  too_few = 1,       // fewer than min_neighbours filtered spheres within r_N
  axis = 2,          // rho_N <= axis_threshold: a local symmetry axis
  plane_rim = 3,     // axis_threshold < rho_N <= plane_threshold
  plane_inside = 4,  // rho_N > plane_threshold: no candidate
  // Beyond the paper: the filtered spheres within r_N all lie within point_spread r_N of their
  // mean (the largest principal spread): the medial axis is a point there, the object a ball
  // around it (a ball, an apple, an orange). The paper's classes give such an object no
  // candidate at all; a point sphere is approached from every side (candidate_grasps).
  point = 5,
};

struct LocalSymmetryOptions {
  SphereFilterOptions filter;
  double r_n = 0.01;            // neighbourhood radius, metres (paper also 0.03)
  double axis_threshold = 0.01;
  double plane_threshold = 0.4;
  // A neighbourhood whose largest principal spread (the square root of lambda1) is below this
  // fraction of r_N is a point (SymmetryClass::point). Measured at r_N = 1 cm: a 66 mm ball's
  // neighbourhoods spread 0.009 r_N, a bumpy one's 0.031; an ellipsoid's 0.25, and every
  // bundled object's 0.07 or more (axes about 0.5, plane rims 0.3-0.6).
  double point_spread = 0.05;
  // The original accepted 2 spheres; a PCA of 2 points always says "axis" (rho = 0), so the
  // default asks for 3.
  int min_neighbours = 3;
  int threads = 0;
};

const char* to_string(SymmetryClass c);
void check(const SphereFilterOptions& options);
void check(const LocalSymmetryOptions& options);

struct LocalSymmetry {
  LocalSymmetryOptions options;  // what it was computed with (r_N, k, ...)
  Eigen::Matrix<bool, Eigen::Dynamic, 1> passed;  // (N,) passed the filters
  Eigen::Matrix<std::int8_t, Eigen::Dynamic, 1> classes;  // (N,) SymmetryClass
  Vector rho;          // (N,) lambda2 / lambda1; NaN where not computed
  Points e1, e2, e3;   // (N, 3) principal directions, lambda1 >= lambda2 >= lambda3
  Points centroids;    // (N, 3) centre of gravity of the neighbourhood
  IndexVector neighbours;  // (N,) filtered spheres within r_N, itself included
  double r_max = 0;    // largest radius of the MAT
};

LocalSymmetry local_symmetry(const MedialAxis& ma, const LocalSymmetryOptions& options = {});

}  // namespace matgrasp
