// Triangle meshes of known objects: import, repair, validation, surface sampling.
#pragma once

#include <optional>
#include <string>

#include "matgrasp/types.hpp"

namespace matgrasp {

struct TriangleMesh {
  Points vertices;  // (V, 3) metres
  Faces faces;      // (F, 3) vertex indices, counter-clockwise seen from outside
};

struct MeshOptions {
  // Multiplies every coordinate (e.g. 0.001 for a file in millimetres). Applied before
  // target_size. Never guessed: 1.0 means "the file is in metres".
  double scale = 1.0;
  // If > 0, rescale uniformly so the largest bounding-box extent equals this (metres).
  double target_size = 0.0;
  // Vertices closer than this fraction of the bounding-box diagonal are merged.
  double merge_tolerance = 1e-9;
  // A mesh with boundary edges is refused unless this is set (the MAT assumes a solid).
  bool allow_open = false;
  // Flip components whose signed volume is negative (inward-facing scans).
  bool fix_orientation = true;
};

struct MeshReport {
  int num_vertices = 0;
  int num_faces = 0;
  int boundary_edges = 0;       // edges used by one face
  int non_manifold_edges = 0;   // edges used by three or more faces
  int misoriented_edges = 0;    // interior edges whose two faces run the same way
  int components = 0;           // edge-connected face components
  bool closed = false;          // boundary_edges == 0 && non_manifold_edges == 0
  bool manifold = false;        // non_manifold_edges == 0
  bool oriented = false;        // misoriented_edges == 0
  bool outward = false;         // signed volume > 0
  Vec3 bbox_min = Vec3::Zero();
  Vec3 bbox_max = Vec3::Zero();
  double volume = 0.0;          // signed, m^3
  double area = 0.0;            // m^2
  // What repair did on load (zero for a report of an unrepaired mesh).
  int merged_vertices = 0;
  int removed_degenerate_faces = 0;
  int flipped_faces = 0;

  double diagonal() const { return (bbox_max - bbox_min).norm(); }
};

struct LoadedMesh {
  TriangleMesh mesh;
  MeshReport report;
};

// Reads any format assimp knows (OBJ, STL, PLY, OFF, glTF/GLB, COLLADA, ...), repairs it
// (merge duplicates, drop degenerate faces, orient outward) and validates it.
// Throws MeshError naming the file and the problem.
LoadedMesh load_mesh(const std::string& path, const MeshOptions& options = {});

// The same repair and validation for in-memory arrays. `what` names the source in errors.
LoadedMesh make_mesh(const Points& vertices, const Eigen::Matrix<std::int64_t, Eigen::Dynamic, 3, Eigen::RowMajor>& faces,
                     const MeshOptions& options = {}, const std::string& what = "mesh");

// Reports on a mesh as it is, changing nothing.
MeshReport validate_mesh(const TriangleMesh& mesh);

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
  // (reference/medial-axis-facts.md). Edges sharper than crease_angle stay sharp.
  bool smooth = false;
  double crease_angle = 0.5235987755982988;  // 30 deg
  double phong_alpha = 0.75;
};

// More samples than this are refused rather than risking the process on memory: the medial
// axis needs about 0.5 GB per million (reference/medial-axis-facts.md), so 20 million is ~10 GB.
constexpr int kMaxSamples = 20'000'000;

// Area-uniform random points on the surface; same mesh + options -> same samples, bit for bit.
SurfaceSamples sample_surface(const TriangleMesh& mesh, int count, const SamplingOptions& options = {});

// Per face corner (F, 3 rows of 3): angle-weighted normals of the faces around each corner's
// vertex that meet this face at less than crease_angle. Row 3f + k is corner k of face f.
Points corner_normals(const TriangleMesh& mesh, double crease_angle);

// Per-face unit normals (F, 3) and areas (F,).
Points face_normals(const TriangleMesh& mesh);
Vector face_areas(const TriangleMesh& mesh);

}  // namespace matgrasp
