// Triangle meshes of known objects: import, repair, validation.
#pragma once

#include <optional>
#include <string>

#include "matgrasp/core/types.hpp"

namespace matgrasp {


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
  int split_vertices = 0;  // copies made to undo pinches of a weld (closed STL exports)
  // Making a solid of it (MeshOptions::repair): what was wrong ("" when nothing needed it),
  // what was done ("" none, "hole_filling", "alpha_wrap", "hole_filling+alpha_wrap": a patch
  // crossed the surface and the filled surface was wrapped), how many holes were closed, and
  // how far the repaired surface strays from the loaded one (metres, one-sided Hausdorff: an
  // alpha wrap's offset and the gaps it bridges; how far hole patches reach from the scan).
  std::string repair_reason;
  std::string repair_method;
  int filled_holes = 0;
  double repair_distance = 0.0;
  double wrap_alpha = 0.0, wrap_offset = 0.0;  // metres, when alpha wrapped

  double diagonal() const { return (bbox_max - bbox_min).norm(); }
};

struct TriangleMesh {
  Points vertices;  // (V, 3) metres
  Faces faces;      // (F, 3) vertex indices, counter-clockwise seen from outside
  std::string source = "mesh";  // the file or what the arrays were, for messages
  // What load_mesh / make_mesh found (and repaired); empty for a mesh built field by field.
  std::optional<MeshReport> report;
};


// What to do with a surface that is not a clean solid (boundary edges, non-manifold edges,
// faces crossing each other), after the merge, pinch and orientation repairs.
enum class MeshRepair : std::int8_t {
  off = 0,         // refuse it (or, with allow_open, load it as it is)
  automatic = 1,   // fill the holes of an open manifold; alpha wrap what that does not close
  fill_holes = 2,  // fill holes only; refuse what that does not close
  alpha_wrap = 3,  // alpha wrap every mesh, even a clean solid (to measure the wrap)
};

struct MeshOptions {
  // Multiplies every coordinate (e.g. 0.001 for a file in millimetres). Applied before
  // target_size. Never guessed: 1.0 means "the file is in metres".
  double scale = 1.0;
  // If > 0, rescale uniformly so the largest bounding-box extent equals this (metres).
  double target_size = 0.0;
  // Vertices closer than this fraction of the bounding-box diagonal are merged.
  double merge_tolerance = 1e-9;
  // Keep an open (or otherwise broken) surface as it is instead of repairing it: the MAT
  // assumes a solid, so this is for inspection (validate_mesh) or at the caller's risk.
  bool allow_open = false;
  // Flip components whose signed volume is negative (inward-facing scans).
  bool fix_orientation = true;
  MeshRepair repair = MeshRepair::automatic;
  // Alpha wrapping's alpha (the narrowest gap it leaves open) and offset (how far outside the
  // input it passes), as fractions of the bounding-box diagonal (docs/mesh-repair.md: the
  // measurements behind them).
  double wrap_alpha = 1.0 / 60;
  double wrap_offset = 1.0 / 2000;
};



// Reads OBJ and OFF (own readers, which keep a closed scan's indexing) and any format assimp
// knows (STL, PLY, glTF/GLB, COLLADA, ...), repairs it (merge duplicates, drop degenerate
// faces, split vertices pinched by a weld, orient outward) and validates it. The result's
// source names the file and its report says what was found and repaired.
// Throws MeshError naming the file and the problem.
TriangleMesh load_mesh(const std::string& path, const MeshOptions& options = {});

// The same repair and validation for in-memory arrays. `what` names the source in errors.
TriangleMesh make_mesh(const Points& vertices, const LongFaces& faces, const MeshOptions& options = {},
                       const std::string& what = "mesh");

// Reports on a mesh as it is, changing nothing.
MeshReport validate_mesh(const TriangleMesh& mesh);

// Per-face unit normals (F, 3) and areas (F,).
Points face_normals(const TriangleMesh& mesh);
Vector face_areas(const TriangleMesh& mesh);

}  // namespace matgrasp
