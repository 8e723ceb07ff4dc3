// Area-uniform surface samples of a mesh (the input of the medial axis).
#pragma once

#include "matgrasp/geometry/mesh.hpp"

namespace matgrasp {

struct SurfaceSamples {
  Points points;       // (N, 3)
  Points normals;      // (N, 3) unit outward face normals
  IndexVector face_ids;  // (N,)
};

struct SamplingOptions {
  std::uint64_t seed = 0;
  // Treat the mesh as a tessellation of a smooth surface: lift each sample onto the Phong
  // patch of its triangle (Boubekeur & Alexa 2008) with interpolated normals. Without it the
  // samples resolve the facets and every mesh edge grows its own medial sheet
  // (docs/medial-axis.md). Edges sharper than crease_angle stay sharp.
  bool smooth = false;
  double crease_angle = 0.5235987755982988;  // 30 deg
  double phong_alpha = 0.75;
};

// More samples than this are refused rather than risking the process on memory: the medial
// axis needs about 0.5 GB per million (docs/medial-axis.md), so 20 million is ~10 GB.
constexpr int kMaxSamples = 20'000'000;

// Area-uniform random points on the surface; same mesh + options -> same samples, bit for bit.
SurfaceSamples sample_surface(const TriangleMesh& mesh, int count, const SamplingOptions& options = {});

// Per face corner (F, 3 rows of 3): angle-weighted normals of the faces around each corner's
// vertex that meet this face at less than crease_angle. Row 3f + k is corner k of face f.
Points corner_normals(const TriangleMesh& mesh, double crease_angle);

// Throws std::invalid_argument naming the field (crease_angle, phong_alpha).
void check(const SamplingOptions& options);

}  // namespace matgrasp
