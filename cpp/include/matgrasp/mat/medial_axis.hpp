// The medial axis transform of a solid: inscribed spheres of maximal radius, each with the
// surface samples it touches and its object angle (paper Sec. II-D).
#pragma once

#include <vector>

#include "matgrasp/geometry/prepared_object.hpp"
#include "matgrasp/geometry/sampling.hpp"

namespace matgrasp {

struct MedialAxisOptions {
  // Surface samples the MAT is computed from (area-uniform; seed, smooth surface: sampling).
  int samples = 20000;  // 8 .. kMaxSamples
  SamplingOptions sampling;
  // A sample counts as touching a sphere of radius r if it lies within r (1 + tau) of the
  // centre (the "medialness" tolerance of Amenta et al.'s poles; docs/medial-axis.md).
  double touch_tolerance = 0.02;
  // Poles whose ball pokes out of the mesh by more than this fraction of the bounding-box
  // diagonal are dropped (the sliver guard).
  double protrusion_tolerance = 1e-3;
  // The exact protrusion check (an AABB closest-point query, slow at the centres of round
  // shapes) runs on poles where a touching sample's normal deviates from the radial direction
  // by more than this angle (radians): slivers, balls past sharp edges or through thin walls.
  double tangency_tolerance = 0.2617993877991494;  // 15 deg
  // ... and on balls with radius below this many sample spacings sqrt(area / samples).
  double thin_radius = 4.0;
  // Run the exact check on every pole (slow on round shapes; for validation).
  bool check_all = false;
  // A sample whose farthest pole is rejected falls back to its next farthest incident
  // circumcentre, up to this many (1..4); 1 is the plain inner pole.
  int pole_candidates = 3;
  // Samples left without a pole then get the largest ball tangent to the exact mesh there.
  bool exact_fallback = true;
  // Worker threads for the pole filter; 0 = all cores. Results do not depend on it.
  int threads = 0;
};

struct MedialAxisStats {
  int samples = 0;
  int poles = 0;                 // distinct candidate poles judged
  int rejected_outside = 0;      // centre outside the object
  int rejected_protruding = 0;   // ball pokes out by more than the tolerance
  int protrusion_checked = 0;    // poles that got the exact check
  int exact_fallbacks = 0;       // balls fitted to the exact mesh for samples without a pole
  double seconds_sampling = 0, seconds_delaunay = 0, seconds_poles = 0, seconds_filter = 0;
};

struct MedialAxis {
  Points centers;       // (N, 3) metres
  Vector radii;         // (N,) metres
  // (N,) radians: the largest angle between the directions from the centre to two touching
  // points (paper Sec. II-D); each direction is the sample's surface normal where the ball is
  // tangent there (the exact foot direction), else the centre-to-sample vector.
  Vector object_angles;
  // Touching samples of sphere i: touching_indices[touching_offsets[i] .. touching_offsets[i+1]).
  IndexVector touching_offsets;  // (N + 1,)
  IndexVector touching_indices;  // into samples
  SurfaceSamples samples;
  double diagonal = 0;  // of the mesh's bounding box
  MedialAxisStats stats;

  Eigen::Index size() const { return radii.size(); }
};

// Throws std::invalid_argument naming the field and its limits.
void check(const MedialAxisOptions& options);

// Voronoi poles of dense surface samples on a CGAL Delaunay triangulation (Amenta et al.'s
// PowerCrust poles; the paper used Tight Cocone, close to it). The shrinking-ball method was
// measured 50-100x slower on round shapes (docs/medial-axis.md) and is not offered.
MedialAxis medial_axis(const PreparedObject& object, const MedialAxisOptions& options = {});
// The same for a bare mesh (prepares it first; it must be closed).
MedialAxis medial_axis(const TriangleMesh& mesh, const MedialAxisOptions& options = {});

// The largest angle between two of the given unit vectors (radians; 0 for fewer than two).
// A sphere's object angle is this over the directions from its centre to its foot points.
double largest_angle(const std::vector<Vec3>& directions);

}  // namespace matgrasp
