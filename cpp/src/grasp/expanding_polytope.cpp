#include "grasp/expanding_polytope.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

namespace matgrasp::detail {
namespace {

constexpr int D = 6;
using Vec6 = Eigen::Matrix<double, D, 1>;

// A facet of the inner polytope: a 5-simplex, outward unit normal n, plane n.x = b.
// neighbor[k] is the facet across the ridge opposite vertex[k].
struct Facet {
  std::array<int, D> vertex;
  std::array<int, D> neighbor;
  Vec6 n;
  double b;
  bool alive;
  std::uint32_t mark;  // visibility stamp of the current iteration
};

// A ridge of a new facet that still needs its partner: the four ridge vertices other than the
// new apex identify it (the apex is in all of them).
struct OpenRidge {
  std::uint64_t key;  // the four sorted vertex ids, 16 bits each
  int facet;
  int slot;
};

// Sorting network for four ids (five compare-exchanges).
inline void sort4(std::array<int, 4>& a) {
  auto cx = [&](int i, int j) {
    if (a[j] < a[i]) std::swap(a[i], a[j]);
  };
  cx(0, 1), cx(2, 3), cx(0, 2), cx(1, 3), cx(1, 2);
}

class Polytope {
 public:
  Polytope(const Wrenches& w, double tolerance) : w_(w), tol_(tolerance) {}

  ExpandResult run() {
    ExpandResult out;
    // Ridge keys pack vertex ids into 16 bits each.
    if (w_.rows() > 65535) return out;
    facets_.reserve(std::min<size_t>(64 * static_cast<size_t>(w_.rows()), 8192));
    if (!initial_simplex()) {
      out.status = ExpandStatus::Flat;
      return out;
    }
    Eigen::VectorXd support(w_.rows());
    // Every iteration adds one point that is not yet in the polytope, so K iterations bound
    // the loop; more would mean the bookkeeping broke.
    for (Eigen::Index iter = 0; iter <= w_.rows(); ++iter) {
      int nearest = pop_nearest();
      if (nearest < 0) break;
      const Facet& f = facets_[nearest];
      support.noalias() = w_ * f.n;
      Eigen::Index apex;
      double h = support.maxCoeff(&apex);
      out.iterations = static_cast<int>(iter) + 1;
      // No point beyond the nearest facet: its plane supports the whole set, so the set's
      // boundary is no farther from the origin than f, and no nearer, as the polytope is inside.
      if (h <= f.b + tol_) {
        out.status = ExpandStatus::Ok;
        out.min_distance = f.b;
        out.facets = static_cast<int>(facets_.size());
        return out;
      }
      if (!add_point(nearest, static_cast<int>(apex))) break;
    }
    out.status = ExpandStatus::Unstable;
    out.facets = static_cast<int>(facets_.size());
    return out;
  }

 private:
  Eigen::Map<const Vec6> point(int i) const { return Eigen::Map<const Vec6>(w_.data() + D * i); }

  // Seven points spanning R^6 as widely as greedy choice allows: each next point is the one
  // farthest from the affine hull of those chosen. A wide start keeps its facets well shaped.
  bool initial_simplex() {
    const int K = static_cast<int>(w_.rows());
    Eigen::Index first;
    w_.rowwise().squaredNorm().maxCoeff(&first);
    std::array<int, D + 1> chosen;
    chosen[0] = static_cast<int>(first);
    Eigen::Matrix<double, D, D> basis;
    double diameter = 0;
    for (int k = 1; k <= D; ++k) {
      double best = -1;
      int best_i = -1;
      for (int i = 0; i < K; ++i) {
        Vec6 r = point(i) - point(chosen[0]);
        for (int j = 0; j < k - 1; ++j) r -= basis.col(j).dot(r) * basis.col(j);
        double d = r.norm();
        if (d > best) best = d, best_i = i;
      }
      if (k == 1) diameter = best;
      // Flat (also what qhull calls singular input): no interior, epsilon 0.
      if (best <= 1e-9 * diameter || best <= 0) return false;
      Vec6 r = point(best_i) - point(chosen[0]);
      for (int j = 0; j < k - 1; ++j) r -= basis.col(j).dot(r) * basis.col(j);
      basis.col(k - 1) = r.normalized();
      chosen[k] = best_i;
    }
    interior_.setZero();
    for (int i : chosen) interior_ += point(i);
    interior_ /= D + 1;

    // Facet s of the simplex leaves out chosen[s]; across its ridge opposite chosen[t] lies
    // the facet that leaves out chosen[t].
    for (int s = 0; s <= D; ++s) {
      Facet f;
      int slot = 0;
      for (int t = 0; t <= D; ++t) {
        if (t == s) continue;
        f.vertex[slot] = chosen[t];
        f.neighbor[slot] = t;
        ++slot;
      }
      if (!plane(f, -1)) return false;
      push(std::move(f));
    }
    return true;
  }

  // Removes from v its components along the first `count` orthonormal q; returns |v| after.
  static double orthogonalise(Vec6& v, const std::array<Vec6, D - 1>& q, int count) {
    for (int j = 0; j < count; ++j) v -= q[j].dot(v) * q[j];
    return v.norm();
  }

  // Plane through the facet's vertices, oriented away from the interior point. The normal is
  // the unit vector orthogonal to the five edges, by Gram-Schmidt with reorthogonalisation
  // ("twice is enough": as accurate as Householder QR, and cheap at this fixed size). Each
  // edge's height over the span of the earlier ones is a diagonal of R: a facet whose edges nearly lose rank
  // has a badly determined normal, and the distance it reports would be off by roundoff /
  // height, so it is refused (the caller falls back to qhull). apex_slot, if >= 0, is the new
  // point's slot: its edge goes last so its height is measured against the whole ridge.
  bool plane(Facet& f, int apex_slot) {
    int base_slot = apex_slot == 0 ? 1 : 0;
    const Vec6 base = point(f.vertex[base_slot]);
    std::array<Vec6, D - 1> q;
    int c = 0;
    double longest = 0, lowest = std::numeric_limits<double>::infinity();
    auto add_edge = [&](int slot) {
      Vec6 v = point(f.vertex[slot]) - base;
      longest = std::max(longest, v.cwiseAbs().maxCoeff());
      const double length = v.norm();
      double h = orthogonalise(v, q, c);
      // A second pass only where the first cancelled much (Kahan-Parlett); otherwise the
      // first is already orthogonal to working precision.
      if (h < 0.5 * length) h = orthogonalise(v, q, c);
      lowest = std::min(lowest, h);
      q[c++] = v / h;
    };
    for (int k = 0; k < D; ++k)
      if (k != base_slot && k != apex_slot) add_edge(k);
    if (apex_slot >= 0) add_edge(apex_slot);
    if (!(lowest > thin_ * longest)) return false;
    // Project the coordinate axis least inside the edges' span: its residual has squared
    // length 1 - sum_j q_j[k]^2 >= 1/6, so the normalisation is safe.
    Vec6 inside_span = Vec6::Zero();
    for (int j = 0; j < D - 1; ++j) inside_span += q[j].cwiseAbs2();
    Eigen::Index axis;
    inside_span.minCoeff(&axis);
    Vec6 n = Vec6::Unit(axis);
    if (orthogonalise(n, q, D - 1) < 0.5) orthogonalise(n, q, D - 1);
    n.normalize();
    double b = n.dot(base);
    double inside = b - n.dot(interior_);
    if (std::abs(inside) <= tol_) return false;
    if (inside < 0) n = -n, b = -b;
    f.n = n;
    f.b = b;
    f.alive = true;
    f.mark = 0;
    return true;
  }

  void push(Facet&& f) {
    heap_.emplace(f.b, static_cast<int>(facets_.size()));
    facets_.push_back(std::move(f));
  }

  int pop_nearest() {
    while (!heap_.empty()) {
      int id = heap_.top().second;
      heap_.pop();
      if (facets_[id].alive) return id;
    }
    return -1;
  }

  // Beneath-beyond step: remove the facets that see the point, cone the horizon to it.
  bool add_point(int start, int p) {
    ++stamp_;
    const std::uint32_t visible = 2 * stamp_, hidden = 2 * stamp_ + 1;
    Eigen::Map<const Vec6> q = point(p);
    visible_.clear();
    horizon_.clear();
    visible_.push_back(start);
    facets_[start].mark = visible;
    // The facets a point outside a convex polytope sees form a connected patch, so a search
    // over neighbours from one seen facet finds them all.
    for (size_t i = 0; i < visible_.size(); ++i) {
      int fid = visible_[i];
      for (int k = 0; k < D; ++k) {
        int g = facets_[fid].neighbor[k];
        Facet& fg = facets_[g];
        if (fg.mark == visible) continue;
        if (fg.mark != hidden) {
          if (fg.n.dot(q) - fg.b > tol_) {
            fg.mark = visible;
            visible_.push_back(g);
            continue;
          }
          fg.mark = hidden;
        }
        horizon_.emplace_back(fid, k);
      }
    }

    open_.clear();
    for (auto [fid, k] : horizon_) {
      Facet nf;
      nf.vertex = facets_[fid].vertex;
      nf.vertex[k] = p;
      int g = facets_[fid].neighbor[k];
      nf.neighbor.fill(-1);
      nf.neighbor[k] = g;
      if (!plane(nf, k)) return false;
      int id = static_cast<int>(facets_.size());
      auto& gn = facets_[g].neighbor;
      auto it = std::find(gn.begin(), gn.end(), fid);
      if (it == gn.end()) return false;
      *it = id;
      for (int j = 0; j < D; ++j) {
        if (j == k) continue;
        std::array<int, 4> ids;
        int c = 0;
        for (int t = 0; t < D; ++t)
          if (t != j && t != k) ids[c++] = nf.vertex[t];
        sort4(ids);
        OpenRidge r;
        r.key = 0;
        for (int id4 : ids) r.key = r.key << 16 | static_cast<std::uint64_t>(id4);
        r.facet = id;
        r.slot = j;
        open_.push_back(r);
      }
      push(std::move(nf));
    }
    for (int fid : visible_) facets_[fid].alive = false;

    // Each ridge of the new cone is shared by exactly two new facets; anything else means the
    // horizon was not a closed sphere (roundoff near coplanar facets). Matched through a small
    // open-addressing table: linear in the cone's size.
    size_t capacity = 16;
    while (capacity < 2 * open_.size()) capacity *= 2;
    table_.assign(capacity, -1);
    paired_.assign(open_.size(), 0);
    const int shift = 64 - __builtin_ctzll(capacity);
    for (size_t i = 0; i < open_.size(); ++i) {
      const OpenRidge& r = open_[i];
      size_t h = (r.key * 0x9E3779B97F4A7C15ull) >> shift;
      while (table_[h] >= 0 && open_[table_[h]].key != r.key) h = (h + 1) & (capacity - 1);
      if (table_[h] < 0) {
        table_[h] = static_cast<int>(i);
        continue;
      }
      const int j = table_[h];
      if (paired_[j]) return false;  // a third facet on one ridge
      paired_[j] = paired_[i] = 1;
      facets_[r.facet].neighbor[r.slot] = open_[j].facet;
      facets_[open_[j].facet].neighbor[open_[j].slot] = r.facet;
    }
    for (char p : paired_)
      if (!p) return false;
    return true;
  }

  const Wrenches& w_;
  const double tol_;
  // Smallest accepted R diagonal relative to the largest edge coordinate: roundoff 1e-16
  // over a height of 1e-6 tilts a plane by 1e-10.
  const double thin_ = 1e-6;
  Vec6 interior_;
  std::vector<Facet> facets_;
  std::priority_queue<std::pair<double, int>, std::vector<std::pair<double, int>>,
                      std::greater<std::pair<double, int>>>
      heap_;
  std::uint32_t stamp_ = 0;
  std::vector<int> visible_;
  std::vector<std::pair<int, int>> horizon_;
  std::vector<OpenRidge> open_;
  std::vector<int> table_;
  std::vector<char> paired_;
};

}  // namespace

ExpandResult expanding_min_distance(const Wrenches& points, double tolerance) {
  return Polytope(points, tolerance).run();
}

}  // namespace matgrasp::detail
