// Private helper: the undirected edges of a triangle mesh, grouped, for validation and repair.
#pragma once

#include <vector>

#include "matgrasp/core/types.hpp"

namespace matgrasp::detail {

struct EdgeUse {
  std::uint64_t key;  // (min vertex << 32) | max vertex
  std::int32_t face;
  bool forward;  // the face runs min -> max
};

// One entry per face edge, sorted by key so uses of one edge are adjacent.
std::vector<EdgeUse> sorted_edge_uses(const Faces& faces);

// Edge-connected components of faces through edges used by exactly two faces.
// Returns the component id of every face and the number of components.
int face_components(const Faces& faces, const std::vector<EdgeUse>& edges,
                    std::vector<int>& component);

}  // namespace matgrasp::detail

namespace matgrasp::detail {

// A weld (STL has no shared indices) pinches surfaces that touch at a point or along an edge
// into non-manifold edges. This undoes it: around each edge used by 4, 6, ... faces the faces
// are paired by angle so that each pair bounds one solid wedge (interior on the faces' inner
// side), and every vertex whose faces then form several separate fans gets one copy per fan.
// Returns the number of vertices added (0: nothing pinched). The caller keeps the result only
// if it is a closed 2-manifold.
int split_pinched_vertices(Points& vertices, Faces& faces);

// Removes pairs of faces on the same three vertices running opposite ways: a zero-volume fin
// (left when a weld merges the ends of a closed scan's zero-length edge). Returns the number
// of faces removed.
int remove_back_to_back_faces(Faces& faces);

}  // namespace matgrasp::detail
