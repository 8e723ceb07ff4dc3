// Grasp quality from contacts: the grasp wrench space (GWS) of linearised friction cones, its
// epsilon measure (radius of the largest origin-centred ball inside the GWS) and its volume.
// Conventions and known answers: docs/grasp-quality.md.
#pragma once

#include <optional>

#include "matgrasp/core/types.hpp"

namespace matgrasp {

// (K, 6) wrenches [force; lambda * torque], one per row.
using Wrenches = Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor>;

enum class EpsilonMethod {
  // Full convex hull with qhull ("Q0", retried with "Qt" on a precision error): epsilon and
  // volume.
  Hull,
  // Expanding polytope (EPA-style, cf. Zheng 2013): grows an inner hull only where it is
  // closer to the origin than the wrench set's support, so it stops long before the full hull
  // is built. Same epsilon as Hull; volume is not computed (NaN). Falls back to Hull by itself
  // when it meets a numerically thin facet (nearly symmetric input), and then reports the
  // hull's volume.
  Expanding,
};

struct QualityOptions {
  // Coulomb friction coefficient (>= 0). 0 = frictionless: each contact pushes along n only.
  double mu = 0.5;
  // Edges m of the linearised friction cone (>= 3).
  int cone_edges = 8;
  // Soft-finger contacts (metres, >= 0): each contact also resists a moment about its normal
  // of up to torsional_friction times its normal force, as a soft pad pressed over an area
  // does (the soft-finger model of Dex-Net and of MuJoCo's condim 4, whose torsional
  // coefficient is this length). 0: point contacts with friction (GraspIt, Simox, the paper).
  double torsional_friction = 0.0;
  // Torque reference point, metres: the object's centre of mass. Unset = centroid of the
  // contact points, which is only right when the contacts surround the centre of mass.
  std::optional<Vec3> center;
  // lambda in [f; lambda (p - c) x f], 1/metres. Unset = 1 / (largest distance from the
  // centre to a contact point). GraspIt's convention is 1 / (largest distance from the centre
  // of mass to an object vertex): pass that when the mesh is at hand.
  std::optional<double> torque_scale;
  EpsilonMethod method = EpsilonMethod::Hull;
};

struct QualityResult {
  // Distance from the origin to the nearest GWS facet if the origin is strictly inside the
  // GWS (by more than 1e-12 times the largest wrench coordinate), else 0, never negative.
  // Dimensionless with lambda = 1/r (L1 cone: normal force 1).
  double epsilon = 0;
  // Volume of the GWS hull (6-D); 0 when the hull is flat or rank < 6, NaN when not computed.
  double volume = 0;
  bool force_closure = false;
  int num_wrenches = 0;
};

// Throws std::invalid_argument naming the field (mu, cone_edges 3..1024, torsional_friction,
// center, torque_scale).
void check(const QualityOptions& options);

// The m edge wrenches of each contact, rows i*m .. i*m+m-1 for contact i (also for mu = 0,
// where the m rows coincide); with torsional_friction t > 0, then two more per contact, rows
// N*m + 2i and N*m + 2i + 1: the normal force with the moment +-t n about the normal,
// [n; lambda ((p - c) x n +- t n)]. points, normals: (N, 3); normals point into the object and are
// normalised here. Edge j: f = n + mu (cos t_j a + sin t_j b), t_j = 2 pi j / m, with the
// tangent frame a = n x e_x / |n x e_x| (n x e_z when n is within 1e-6 of +-e_x), b = n x a.
// Throws std::invalid_argument on non-finite input, shape mismatch, zero normals, mu < 0,
// cone_edges < 3 or torque_scale <= 0.
Wrenches contact_wrenches(const Points& points, const Points& normals,
                          const QualityOptions& options = {});

// Epsilon, volume and force closure of raw wrenches (K, 6). Fewer than 7 wrenches, rank < 6
// (sigma_6 / sigma_1 < 1e-9) or a flat hull: epsilon 0, volume 0, not force closure.
// Throws std::invalid_argument on non-finite input. Thread-safe.
QualityResult epsilon_from_wrenches(const Wrenches& wrenches,
                                    EpsilonMethod method = EpsilonMethod::Hull);

// contact_wrenches followed by epsilon_from_wrenches.
QualityResult grasp_quality(const Points& points, const Points& normals,
                            const QualityOptions& options = {});

}  // namespace matgrasp
