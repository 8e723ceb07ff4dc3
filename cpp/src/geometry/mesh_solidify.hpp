// Private helper: turning a surface that is not a clean solid (open, non-manifold,
// self-intersecting: what scanners make) into a closed, oriented 2-manifold with CGAL, and
// measuring how far that moved it.
#pragma once

#include "matgrasp/geometry/mesh.hpp"

namespace matgrasp::detail {

// Whether two faces of a closed mesh intersect other than along shared edges or vertices
// (overlapping components, folded scans). CGAL's Polygon Mesh Processing.
bool self_intersects(const TriangleMesh& mesh);

// Closes every hole of an open, edge-manifold mesh with CGAL's triangulate_and_refine_hole
// (vertices where holes touch are split first; fragments under 1 % of the faces dropped).
// Returns false (out untouched) when the mesh is no polygon mesh even then (non-manifold
// edges) or the filled surface is not closed; `intersecting` says whether a patch crosses the
// surface (a non-planar hole around a thin part), which an alpha wrap then mends.
bool fill_holes(const TriangleMesh& mesh, TriangleMesh& out, int& holes_filled, bool& intersecting);

// CGAL's alpha wrapping (Portaneri et al., SIGGRAPH 2022) of the triangle soup: a watertight,
// orientable 2-manifold at about `offset` outside the input that does not enter cavities
// narrower than `alpha` (both metres), with outward faces.
TriangleMesh alpha_wrap(const TriangleMesh& soup, double alpha, double offset);

// How far the repaired surface strays from the input one (metres): the one-sided Hausdorff
// distance from `repaired` to `input`, over every vertex and `samples` seeded area-uniform
// points of `repaired`. (The other side is no measure of a repair: an overlapping part's
// hidden faces lie deep inside the solid, far from any repaired surface.)
double distance_from(const TriangleMesh& repaired, const TriangleMesh& input, int samples = 20000);

}  // namespace matgrasp::detail
