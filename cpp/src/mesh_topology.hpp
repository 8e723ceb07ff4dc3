// Private helper: the undirected edges of a triangle mesh, grouped, for validation and repair.
#pragma once

#include <vector>

#include "matgrasp/types.hpp"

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
