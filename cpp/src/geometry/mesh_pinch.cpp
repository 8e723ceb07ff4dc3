// Splitting vertices pinched by a weld: see split_pinched_vertices in mesh_topology.hpp.
#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <vector>

#include "geometry/mesh_topology.hpp"

namespace matgrasp::detail {

namespace {

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void join(int a, int b) { parent[find(a)] = find(b); }
};

int third_vertex(const Faces& faces, int f, std::int32_t a, std::int32_t b) {
  for (int k = 0; k < 3; ++k)
    if (faces(f, k) != a && faces(f, k) != b) return faces(f, k);
  return faces(f, 0);
}

}  // namespace

int split_pinched_vertices(Points& vertices, Faces& faces) {
  const std::vector<EdgeUse> edges = sorted_edge_uses(faces);
  const int nf = static_cast<int>(faces.rows());
  // Face pairs that share an edge as neighbours on one sheet.
  std::vector<std::pair<int, int>> linked;  // (face, face) through the edge below
  std::vector<std::pair<std::int32_t, std::int32_t>> through;
  bool pinched = false;
  for (size_t i = 0; i < edges.size();) {
    size_t j = i;
    while (j < edges.size() && edges[j].key == edges[i].key) ++j;
    const std::int32_t a = static_cast<std::int32_t>(edges[i].key >> 32);
    const std::int32_t b = static_cast<std::int32_t>(edges[i].key & 0xffffffffu);
    const size_t n = j - i;
    if (n == 2) {
      linked.emplace_back(edges[i].face, edges[i + 1].face);
      through.emplace_back(a, b);
    } else if (n > 2 && n % 2 == 0) {
      pinched = true;
      const Vec3 pa = vertices.row(a), pb = vertices.row(b);
      const Vec3 u = (pb - pa).normalized();
      const Vec3 ref = std::abs(u.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
      const Vec3 e1 = u.cross(ref).normalized(), e2 = u.cross(e1);
      struct Around { double angle; int face; bool inner_ccw; };
      std::vector<Around> around;
      for (size_t k = i; k < j; ++k) {
        const int f = edges[k].face;
        const Vec3 w = Vec3(vertices.row(third_vertex(faces, f, a, b))) - pa;
        const Vec3 wp = w - w.dot(u) * u;
        const Vec3 p0 = vertices.row(faces(f, 0)), p1 = vertices.row(faces(f, 1)), p2 = vertices.row(faces(f, 2));
        const Vec3 normal = (p1 - p0).cross(p2 - p0);
        // Sweeping counter-clockwise about u from this face enters its inner side?
        around.push_back({std::atan2(wp.dot(e2), wp.dot(e1)), f, u.cross(wp).dot(normal) < 0});
      }
      // Back-to-back faces (a zero-thickness fin left by two coincident vertices) share an
      // angle: the one closing the wedge before them (inner side clockwise) goes first.
      std::sort(around.begin(), around.end(), [](const Around& x, const Around& y) {
        return x.angle != y.angle ? x.angle < y.angle : (!x.inner_ccw && y.inner_ccw);
      });
      const size_t offset = around[0].inner_ccw ? 0 : 1;
      for (size_t k = 0; k < n; k += 2) {
        linked.emplace_back(around[(k + offset) % n].face, around[(k + offset + 1) % n].face);
        through.emplace_back(a, b);
      }
    }
    i = j;
  }
  if (!pinched) return 0;

  // Corner c = 3 f + k. Corners of one vertex are joined where their faces are linked
  // through an edge at that vertex; each resulting group is one fan.
  UnionFind fans(3 * nf);
  auto corner = [&](int f, std::int32_t v) {
    for (int k = 0; k < 3; ++k)
      if (faces(f, k) == v) return 3 * f + k;
    return -1;
  };
  for (size_t l = 0; l < linked.size(); ++l) {
    const auto [f, g] = linked[l];
    for (std::int32_t v : {through[l].first, through[l].second}) {
      const int cf = corner(f, v), cg = corner(g, v);
      if (cf >= 0 && cg >= 0) fans.join(cf, cg);
    }
  }
  std::vector<int> fan_vertex(3 * nf, -1);     // root corner -> vertex index
  std::vector<char> vertex_used(vertices.rows(), 0);
  std::vector<Vec3> added;
  const int nv = static_cast<int>(vertices.rows());
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int root = fans.find(3 * f + k);
      if (fan_vertex[root] < 0) {
        const std::int32_t v = faces(f, k);
        if (!vertex_used[v]) {
          vertex_used[v] = 1;
          fan_vertex[root] = v;
        } else {
          fan_vertex[root] = nv + static_cast<int>(added.size());
          added.push_back(vertices.row(v).transpose());
        }
      }
      faces(f, k) = fan_vertex[root];
    }
  if (!added.empty()) {
    vertices.conservativeResize(nv + static_cast<Eigen::Index>(added.size()), 3);
    for (size_t i = 0; i < added.size(); ++i) vertices.row(nv + static_cast<Eigen::Index>(i)) = added[i].transpose();
  }
  return static_cast<int>(added.size());
}

int remove_back_to_back_faces(Faces& faces) {
  struct Keyed { std::array<std::int32_t, 3> sorted; int face; bool even; };
  std::vector<Keyed> keys;
  keys.reserve(static_cast<size_t>(faces.rows()));
  for (Eigen::Index f = 0; f < faces.rows(); ++f) {
    std::array<std::int32_t, 3> v{faces(f, 0), faces(f, 1), faces(f, 2)};
    // The parity of the sorting permutation tells the orientation.
    int swaps = 0;
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2 - i; ++j)
        if (v[j] > v[j + 1]) std::swap(v[j], v[j + 1]), ++swaps;
    keys.push_back({v, static_cast<int>(f), swaps % 2 == 0});
  }
  std::sort(keys.begin(), keys.end(), [](const Keyed& a, const Keyed& b) {
    return a.sorted != b.sorted ? a.sorted < b.sorted : a.face < b.face;
  });
  std::vector<char> drop(static_cast<size_t>(faces.rows()), 0);
  for (size_t i = 0; i < keys.size();) {
    size_t j = i;
    while (j < keys.size() && keys[j].sorted == keys[i].sorted) ++j;
    // Pair each face running one way with one running the other way.
    std::vector<int> even, odd;
    for (size_t k = i; k < j; ++k) (keys[k].even ? even : odd).push_back(keys[k].face);
    for (size_t k = 0; k < std::min(even.size(), odd.size()); ++k) drop[even[k]] = drop[odd[k]] = 1;
    i = j;
  }
  int removed = 0;
  Faces kept(faces.rows(), 3);
  for (Eigen::Index f = 0; f < faces.rows(); ++f)
    if (drop[f]) ++removed;
    else kept.row(f - removed) = faces.row(f);
  kept.conservativeResize(faces.rows() - removed, 3);
  faces = std::move(kept);
  return removed;
}

}  // namespace matgrasp::detail
