#include "matgrasp/grasp/candidates.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <random>
#include <sstream>

#include "core/checks.hpp"

namespace matgrasp {

namespace {

// Unit-free directions of the 12 vertices of an icosahedron: the approaches to a point sphere.
constexpr double kPhi = 1.6180339887498949;
const std::array<Vec3, 12> kPointDirections = {
    Vec3(0, 1, kPhi), Vec3(0, -1, kPhi), Vec3(0, 1, -kPhi), Vec3(0, -1, -kPhi),
    Vec3(1, kPhi, 0), Vec3(-1, kPhi, 0), Vec3(1, -kPhi, 0), Vec3(-1, -kPhi, 0),
    Vec3(kPhi, 0, 1), Vec3(-kPhi, 0, 1), Vec3(kPhi, 0, -1), Vec3(-kPhi, 0, -1)};

// Seed spheres (axis, rim or point class), thinned to one per cube of `cell`, ties broken by rank.
std::vector<std::int32_t> thin_out(const MedialAxis& ma, const std::vector<std::int32_t>& seeds,
                                   const std::vector<std::uint64_t>& rank, double cell) {
  if (cell <= 0) return seeds;
  const Vec3 lo = ma.centers.colwise().minCoeff().transpose();
  std::vector<std::pair<std::array<std::int64_t, 3>, size_t>> keyed;
  keyed.reserve(seeds.size());
  for (size_t j = 0; j < seeds.size(); ++j) {
    const Vec3 q = (ma.centers.row(seeds[j]).transpose() - lo) / cell;
    keyed.push_back({{static_cast<std::int64_t>(std::floor(q.x())), static_cast<std::int64_t>(std::floor(q.y())),
                      static_cast<std::int64_t>(std::floor(q.z()))},
                     j});
  }
  std::sort(keyed.begin(), keyed.end(), [&](const auto& a, const auto& b) {
    return a.first != b.first ? a.first < b.first : rank[a.second] < rank[b.second];
  });
  std::vector<std::int32_t> out;
  for (size_t k = 0; k < keyed.size(); ++k)
    if (k == 0 || keyed[k].first != keyed[k - 1].first) out.push_back(seeds[keyed[k].second]);
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

Candidates candidate_grasps(const MedialAxis& ma, const LocalSymmetry& sym, const CandidateOptions& o) {
  check(o);
  if (sym.classes.size() != ma.size())
    throw std::invalid_argument("candidate_grasps: the symmetry belongs to another medial axis (" +
                                std::to_string(sym.classes.size()) + " spheres, this one has " +
                                std::to_string(ma.size()) + ")");
  // A symmetry computed with other parameters would silently give other candidates than asked.
  const LocalSymmetryOptions& a = sym.options;
  const LocalSymmetryOptions& b = o.symmetry;
  if (a.r_n != b.r_n || a.filter.k != b.filter.k ||
      a.filter.min_object_angle != b.filter.min_object_angle || a.filter.max_diameter != b.filter.max_diameter ||
      a.axis_threshold != b.axis_threshold || a.plane_threshold != b.plane_threshold ||
      a.point_spread != b.point_spread || a.min_neighbours != b.min_neighbours) {
    std::ostringstream s;
    s << "candidate_grasps: the symmetry was computed with r_n = " << a.r_n << ", k = " << a.filter.k
      << ", min_object_angle = " << a.filter.min_object_angle << " but the candidates ask for r_n = " << b.r_n
      << ", k = " << b.filter.k << ", min_object_angle = " << b.filter.min_object_angle
      << " (or other thresholds differ): compute the symmetry with the same parameters";
    throw std::invalid_argument(s.str());
  }

  std::vector<std::int32_t> seeds;
  for (Eigen::Index i = 0; i < ma.size(); ++i) {
    const auto c = static_cast<SymmetryClass>(sym.classes[i]);
    if (c == SymmetryClass::axis || c == SymmetryClass::plane_rim || c == SymmetryClass::point)
      seeds.push_back(static_cast<std::int32_t>(i));
  }
  std::vector<std::uint64_t> rank(seeds.size());
  {
    std::mt19937_64 rng(o.seed);
    for (auto& r : rank) r = rng();
  }
  const int twins = o.flipped ? 2 : 1;
  const bool has_top_down = o.top_down.norm() > 0;
  // What the loop below adds per seed, by its class (counted without building them).
  auto per_seed = [&](std::int32_t i) -> Eigen::Index {
    const auto c = static_cast<SymmetryClass>(sym.classes[i]);
    const int n = c == SymmetryClass::axis    ? o.axis_directions
                  : c == SymmetryClass::point ? 2 * static_cast<int>(kPointDirections.size())
                                              : (o.plane_normal_approaches ? 3 : 1);
    const int per_roll = o.top_down_tilt > 0 ? 3 : 1;
    return twins * (n + (has_top_down ? o.top_down_rolls * per_roll : 0));
  };
  Eigen::Index unthinned = 0;
  for (std::int32_t i : seeds) unthinned += per_seed(i);
  {
    // Point seeds approach from every side already: one per cube of r_N (a ball's medial axis
    // is a cluster a fraction of a millimetre wide, whose hundreds of spheres would each give
    // the same 48 trials).
    auto is_point = [&](std::int32_t i) { return static_cast<SymmetryClass>(sym.classes[i]) == SymmetryClass::point; };
    std::vector<std::int32_t> points;
    std::vector<std::uint64_t> point_rank;
    for (size_t j = 0; j < seeds.size(); ++j)
      if (is_point(seeds[j])) points.push_back(seeds[j]), point_rank.push_back(rank[j]);
    if (!points.empty()) {
      const std::vector<std::int32_t> kept = thin_out(ma, points, point_rank, o.symmetry.r_n);  // sorted
      std::vector<std::int32_t> s;
      std::vector<std::uint64_t> r;
      for (size_t j = 0; j < seeds.size(); ++j)
        if (!is_point(seeds[j]) || std::binary_search(kept.begin(), kept.end(), seeds[j]))
          s.push_back(seeds[j]), r.push_back(rank[j]);
      seeds = std::move(s);
      rank = std::move(r);
    }
  }
  seeds = thin_out(ma, seeds, rank, o.spread);
  if (o.max_seeds > 0 && static_cast<int>(seeds.size()) > o.max_seeds) {
    // The smallest cube (growing in 25 % steps from 1/1000 of the extent) that leaves at most
    // max_seeds: as many seeds as allowed, evenly spread.
    const Vec3 ext = ma.centers.colwise().maxCoeff() - ma.centers.colwise().minCoeff();
    double cell = std::max({o.spread, 1e-3 * ext.maxCoeff(), 1e-9});
    std::vector<std::int32_t> thinned = thin_out(ma, seeds, rank, cell);
    while (static_cast<int>(thinned.size()) > o.max_seeds) thinned = thin_out(ma, seeds, rank, cell *= 1.25);
    seeds = thinned;
  }

  std::vector<Vec3> targets, approaches, orientations;
  std::vector<std::int8_t> classes;
  std::vector<std::int32_t> index;
  std::vector<double> rho;
  auto add = [&](std::int32_t i, const Vec3& approach, const Vec3& orientation) {
    for (int t = 0; t < twins; ++t) {
      targets.push_back(ma.centers.row(i).transpose());
      approaches.push_back(approach);
      orientations.push_back(t == 0 ? orientation : Vec3(-orientation));
      classes.push_back(sym.classes[i]);
      index.push_back(i);
      rho.push_back(sym.rho[i]);
    }
  };
  const Vec3 up = has_top_down ? Vec3(o.top_down.normalized()) : Vec3::UnitZ();
  for (std::int32_t i : seeds) {
    const Vec3 e1 = sym.e1.row(i).transpose(), e2 = sym.e2.row(i).transpose();
    if (static_cast<SymmetryClass>(sym.classes[i]) == SymmetryClass::point) {
      // A ball: from every side, toward its centre (the 12 directions of an icosahedron's
      // vertices), at two hand rolls a quarter turn apart.
      for (const Vec3& d : kPointDirections) {
        const Vec3 a = -d.normalized();
        Vec3 y = e1 - e1.dot(a) * a;
        if (y.norm() < 1e-6) y = a.unitOrthogonal();
        y.normalize();
        add(i, a, y);
        add(i, a, a.cross(y));
      }
    } else if (static_cast<SymmetryClass>(sym.classes[i]) == SymmetryClass::axis) {
      // Around the axis: the fingers wrap it, so the hand's finger-spread axis (+y) lies
      // along e1 and the approach runs perpendicular to it.
      const Vec3 u = e2, v = e1.cross(e2).normalized();
      for (int k = 0; k < o.axis_directions; ++k) {
        const double t = 2 * M_PI * k / o.axis_directions;
        add(i, (std::cos(t) * u + std::sin(t) * v).normalized(), e1);
      }
    } else {
      // Plane rim: the hand comes from outside the rim, toward the neighbourhood's centre of
      // gravity, in the plane (along +-e2), fingers spread along the rim (e1).
      const Vec3 inward = sym.centroids.row(i).transpose() - ma.centers.row(i).transpose();
      add(i, inward.dot(e2) >= 0 ? e2 : Vec3(-e2), e1);
      if (o.plane_normal_approaches) {
        const Vec3 normal = e1.cross(e2).normalized();
        add(i, normal, e1);
        add(i, -normal, e1);
      }
    }
    if (has_top_down) {
      // roll 0: the sphere's e1 laid into the table plane (any horizontal line if e1 is vertical)
      Vec3 h = e1 - e1.dot(up) * up;
      if (h.norm() < 1e-6) h = up.unitOrthogonal();
      h.normalize();
      const Vec3 g = up.cross(h);
      for (int k = 0; k < o.top_down_rolls; ++k) {
        const double t = M_PI * k / o.top_down_rolls;
        const Vec3 y = (std::cos(t) * h + std::sin(t) * g).normalized();
        add(i, -up, y);
        if (o.top_down_tilt > 0) {
          const Vec3 side = y.cross(up);  // horizontal, across the hand's +y
          for (double s : {1.0, -1.0})
            add(i, (-std::cos(o.top_down_tilt) * up + s * std::sin(o.top_down_tilt) * side).normalized(), y);
        }
      }
    }
  }
  Candidates out;
  const Eigen::Index m = static_cast<Eigen::Index>(targets.size());
  out.targets.resize(m, 3);
  out.approaches.resize(m, 3);
  out.orientations.resize(m, 3);
  for (Eigen::Index k = 0; k < m; ++k) {
    out.targets.row(k) = targets[k].transpose();
    out.approaches.row(k) = approaches[k].transpose();
    out.orientations.row(k) = orientations[k].transpose();
  }
  out.classes = Eigen::Map<const Eigen::Matrix<std::int8_t, Eigen::Dynamic, 1>>(classes.data(), m);
  out.sphere_index = Eigen::Map<const IndexVector>(index.data(), m);
  out.rho = Eigen::Map<const Vector>(rho.data(), m);
  out.unthinned = unthinned;
  return out;
}

void check(const CandidateOptions& o) {
  using detail::require;
  check(o.symmetry);
  require(o.axis_directions >= 1 && o.axis_directions <= 360, "candidate_grasps", "axis_directions", "be in 1..360",
          o.axis_directions);
  require(o.spread >= 0 && detail::finite(o.spread), "candidate_grasps", "spread", "be a length >= 0 in metres (0 = off)",
          o.spread);
  require(o.max_seeds >= 0, "candidate_grasps", "max_seeds", "be >= 0 (0 = all seed spheres)", o.max_seeds);
  require(o.top_down.allFinite(), "candidate_grasps", "top_down", "be a finite direction (zero = off)",
          o.top_down.norm());
  require(o.top_down_rolls >= 1 && o.top_down_rolls <= 36, "candidate_grasps", "top_down_rolls", "be in 1..36",
          o.top_down_rolls);
  require(o.top_down_tilt >= 0 && o.top_down_tilt <= 1.4, "candidate_grasps", "top_down_tilt",
          "be an angle in [0, 1.4] radians (0 = off)", o.top_down_tilt);
}

Candidates candidate_grasps(const MedialAxis& ma, const CandidateOptions& o) {
  check(o);
  return candidate_grasps(ma, local_symmetry(ma, o.symmetry), o);
}

}  // namespace matgrasp
