#include "geometry/mesh_topology.hpp"

#include <algorithm>
#include <numeric>

namespace matgrasp::detail {

std::vector<EdgeUse> sorted_edge_uses(const Faces& faces) {
  std::vector<EdgeUse> uses;
  uses.reserve(static_cast<size_t>(faces.rows()) * 3);
  for (Eigen::Index f = 0; f < faces.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const auto a = static_cast<std::uint32_t>(faces(f, k));
      const auto b = static_cast<std::uint32_t>(faces(f, (k + 1) % 3));
      const std::uint32_t lo = std::min(a, b), hi = std::max(a, b);
      uses.push_back({(std::uint64_t(lo) << 32) | hi, static_cast<std::int32_t>(f), a < b});
    }
  }
  std::sort(uses.begin(), uses.end(), [](const EdgeUse& x, const EdgeUse& y) {
    return x.key != y.key ? x.key < y.key : x.face < y.face;
  });
  return uses;
}

namespace {
int find_root(std::vector<int>& parent, int x) {
  while (parent[x] != x) {
    parent[x] = parent[parent[x]];
    x = parent[x];
  }
  return x;
}
}  // namespace

int face_components(const Faces& faces, const std::vector<EdgeUse>& edges,
                    std::vector<int>& component) {
  const int n = static_cast<int>(faces.rows());
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  for (size_t i = 0; i < edges.size();) {
    size_t j = i;
    while (j < edges.size() && edges[j].key == edges[i].key) ++j;
    for (size_t k = i + 1; k < j; ++k) {
      const int a = find_root(parent, edges[i].face), b = find_root(parent, edges[k].face);
      if (a != b) parent[a] = b;
    }
    i = j;
  }
  component.assign(n, -1);
  std::vector<int> id_of_root(n, -1);
  int count = 0;
  for (int f = 0; f < n; ++f) {
    const int r = find_root(parent, f);
    if (id_of_root[r] < 0) id_of_root[r] = count++;
    component[f] = id_of_root[r];
  }
  return count;
}

}  // namespace matgrasp::detail
