// Repair and validation of triangle meshes given as arrays.
#include <algorithm>
#include <cmath>
#include <deque>
#include <sstream>
#include <unordered_map>

#include "matgrasp/geometry/mesh.hpp"
#include "geometry/mesh_solidify.hpp"
#include "geometry/mesh_topology.hpp"

namespace matgrasp {

Points face_normals(const TriangleMesh& mesh) {
  Points n(mesh.faces.rows(), 3);
  for (Eigen::Index f = 0; f < mesh.faces.rows(); ++f) {
    const Vec3 a = mesh.vertices.row(mesh.faces(f, 0));
    const Vec3 b = mesh.vertices.row(mesh.faces(f, 1));
    const Vec3 c = mesh.vertices.row(mesh.faces(f, 2));
    const Vec3 cr = (b - a).cross(c - a);
    const double len = cr.norm();
    n.row(f) = len > 0 ? Vec3(cr / len) : Vec3::Zero();
  }
  return n;
}

Vector face_areas(const TriangleMesh& mesh) {
  Vector area(mesh.faces.rows());
  for (Eigen::Index f = 0; f < mesh.faces.rows(); ++f) {
    const Vec3 a = mesh.vertices.row(mesh.faces(f, 0));
    const Vec3 b = mesh.vertices.row(mesh.faces(f, 1));
    const Vec3 c = mesh.vertices.row(mesh.faces(f, 2));
    area[f] = 0.5 * (b - a).cross(c - a).norm();
  }
  return area;
}

namespace {

// Signed volume of the faces with the given component id (divergence theorem).
double signed_volume(const TriangleMesh& mesh, const std::vector<int>* component, int which) {
  double v = 0;
  for (Eigen::Index f = 0; f < mesh.faces.rows(); ++f) {
    if (component && (*component)[f] != which) continue;
    const Vec3 a = mesh.vertices.row(mesh.faces(f, 0));
    const Vec3 b = mesh.vertices.row(mesh.faces(f, 1));
    const Vec3 c = mesh.vertices.row(mesh.faces(f, 2));
    v += a.dot(b.cross(c));
  }
  return v / 6.0;
}

void flip_face(Faces& faces, Eigen::Index f) { std::swap(faces(f, 1), faces(f, 2)); }

// Makes the faces of every component agree with their neighbours across manifold edges
// (breadth-first from the component's first face).
void make_orientation_consistent(Faces& faces) {
  const auto edges = detail::sorted_edge_uses(faces);
  const int n = static_cast<int>(faces.rows());
  // Adjacency through edges used by exactly two faces; `same` = both run the same way.
  struct Link { int other; bool same; };
  std::vector<std::vector<Link>> links(n);
  for (size_t i = 0; i + 1 < edges.size();) {
    size_t j = i;
    while (j < edges.size() && edges[j].key == edges[i].key) ++j;
    if (j - i == 2) {
      const bool same = edges[i].forward == edges[i + 1].forward;
      links[edges[i].face].push_back({edges[i + 1].face, same});
      links[edges[i + 1].face].push_back({edges[i].face, same});
    }
    i = j;
  }
  std::vector<signed char> flip(n, -1);
  std::deque<int> queue;
  for (int seed = 0; seed < n; ++seed) {
    if (flip[seed] >= 0) continue;
    flip[seed] = 0;
    queue.push_back(seed);
    while (!queue.empty()) {
      const int f = queue.front();
      queue.pop_front();
      for (const Link& l : links[f]) {
        if (flip[l.other] >= 0) continue;  // a non-orientable loop stays as it is
        flip[l.other] = static_cast<signed char>(flip[f] ^ (l.same ? 1 : 0));
        queue.push_back(l.other);
      }
    }
  }
  for (int f = 0; f < n; ++f)
    if (flip[f] == 1) flip_face(faces, f);
}

// Builds m from the raw arrays, dropping faces that repeat a vertex and unreferenced vertices.
// With `weld`, vertices within merge_tolerance * diagonal become one and zero-area faces go.
void index_faces(const Points& v, const LongFaces& faces, bool weld, double diag, const MeshOptions& options,
                 TriangleMesh& m, MeshReport& report) {
  const Eigen::Index nv = v.rows();
  std::vector<std::int32_t> remap(nv);
  std::vector<Vec3> kept;
  kept.reserve(nv);
  if (weld) {
    const Vec3 lo = v.colwise().minCoeff().transpose();
    const double cell = std::max(options.merge_tolerance, 1e-15) * diag;
    std::unordered_map<std::uint64_t, std::int32_t> cell_to_new;
    cell_to_new.reserve(static_cast<size_t>(nv) * 2);
    for (Eigen::Index i = 0; i < nv; ++i) {
      const Vec3 p = v.row(i).transpose();
      const Vec3 q = ((p - lo) / cell).array().round();
      const std::uint64_t key = (std::uint64_t(q.x()) * 73856093ULL) ^ (std::uint64_t(q.y()) * 19349663ULL << 21) ^
                                (std::uint64_t(q.z()) * 83492791ULL << 42);
      auto [it, inserted] = cell_to_new.try_emplace(key, static_cast<std::int32_t>(kept.size()));
      // A hash collision between distinct cells must not merge far-apart vertices.
      if (inserted || (kept[it->second] - p).norm() > 2 * cell) {
        remap[i] = static_cast<std::int32_t>(kept.size());
        kept.push_back(p);
      } else {
        remap[i] = it->second;
      }
    }
  } else {
    for (Eigen::Index i = 0; i < nv; ++i) {
      remap[i] = static_cast<std::int32_t>(i);
      kept.push_back(v.row(i).transpose());
    }
  }
  const double min_double_area = 1e-14 * diag * diag;
  std::vector<Eigen::Vector3i> good;
  good.reserve(faces.rows());
  for (Eigen::Index f = 0; f < faces.rows(); ++f) {
    const Eigen::Vector3i t(remap[faces(f, 0)], remap[faces(f, 1)], remap[faces(f, 2)]);
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
    if (weld && (kept[t[1]] - kept[t[0]]).cross(kept[t[2]] - kept[t[0]]).norm() <= min_double_area) continue;
    good.push_back(t);
  }
  std::vector<std::int32_t> compact(kept.size(), -1);
  std::int32_t next = 0;
  for (const auto& t : good)
    for (int k = 0; k < 3; ++k)
      if (compact[t[k]] < 0) compact[t[k]] = next++;
  m.vertices.resize(next, 3);
  for (size_t i = 0; i < kept.size(); ++i)
    if (compact[i] >= 0) m.vertices.row(compact[i]) = kept[i].transpose();
  m.faces.resize(static_cast<Eigen::Index>(good.size()), 3);
  for (size_t f = 0; f < good.size(); ++f)
    for (int k = 0; k < 3; ++k) m.faces(f, k) = compact[good[f][k]];
  report.merged_vertices = static_cast<int>(nv - static_cast<Eigen::Index>(kept.size()));
  report.removed_degenerate_faces = static_cast<int>(faces.rows() - static_cast<Eigen::Index>(good.size()));
}

std::string plural(int n, const char* what) {
  return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
}

// Makes a closed solid of a surface that is not one (MeshOptions::repair), in place; the
// report becomes the repaired mesh's, with what was wrong, what was done and how far it moved.
// Throws MeshError when no solid comes out (a flat sheet, a single triangle).
void solidify(TriangleMesh& m, MeshReport& report, const MeshOptions& o, const std::string& what) {
  std::string reason;
  if (report.boundary_edges) reason = plural(report.boundary_edges, "boundary edge");
  if (report.non_manifold_edges)
    reason += (reason.empty() ? "" : ", ") + plural(report.non_manifold_edges, "non-manifold edge");
  if (reason.empty() && detail::self_intersects(m)) reason = "faces crossing each other (self-intersecting or overlapping parts)";
  if (reason.empty() && o.repair != MeshRepair::alpha_wrap) return;
  if (reason.empty()) reason = "nothing (alpha wrap asked for)";

  const double diag = report.diagonal();
  const double offset = o.wrap_offset * diag;
  TriangleMesh solid;
  MeshReport r;
  int holes = 0;
  const bool fillable = o.repair != MeshRepair::alpha_wrap && report.non_manifold_edges == 0 &&
                        report.boundary_edges > 0;
  bool patch_crosses = false;
  if (fillable && detail::fill_holes(m, solid, holes, patch_crosses) && !patch_crosses) {
    r = validate_mesh(solid);
    r.repair_method = "hole_filling";
    r.filled_holes = holes;
  } else if (fillable && patch_crosses && o.repair == MeshRepair::automatic) {
    // Closed but a patch crosses the surface: wrapping the filled surface (no hole left for
    // the wrap to enter) mends the crossing at the default alpha.
    solid = detail::alpha_wrap(solid, o.wrap_alpha * diag, offset);
    r = validate_mesh(solid);
    r.repair_method = "hole_filling+alpha_wrap";
    r.filled_holes = holes;
    r.wrap_alpha = o.wrap_alpha * diag;
    r.wrap_offset = offset;
  } else if (o.repair == MeshRepair::fill_holes) {
    throw MeshError(what + ": hole filling cannot make a solid of it (" + reason +
                    "); repair='auto' alpha wraps such meshes");
  } else {
    // A wrap narrower than a hole goes in through it and wraps the inside too: a hollow shell
    // about two offsets thick (measured: the bundled clown with three holes of 8 % of its
    // size kept 4 % of its volume at alpha = diagonal / 60). Such a shell is thinner than a
    // solid can be, and encloses far less than the surface's own signed volume (close to the
    // solid's when the holes are small): then alpha grows 4x, up to kWrapTries times.
    constexpr int kWrapTries = 3;
    const double loaded_volume = std::abs(report.volume);
    double alpha = o.wrap_alpha * diag;
    for (int attempt = 1;; ++attempt) {
      solid = detail::alpha_wrap(m, alpha, offset);
      r = validate_mesh(solid);
      const double thickness = r.area > 0 ? 3 * std::abs(r.volume) / r.area : 0.0;
      const bool hollow = thickness < 4 * offset || std::abs(r.volume) < 0.5 * loaded_volume;
      if (!hollow || attempt == kWrapTries || alpha * 4 > diag) break;
      alpha *= 4;
    }
    r.repair_method = "alpha_wrap";
    r.wrap_alpha = alpha;
    r.wrap_offset = offset;
  }
  if (r.volume < 0) {
    for (Eigen::Index f = 0; f < solid.faces.rows(); ++f) flip_face(solid.faces, f);
    r.volume = -r.volume;
    r.outward = true;
  }
  // A flat sheet or a lone triangle wraps into a shell about 2 offsets thick, 3 V / A = 3
  // offsets; any solid a hand can grasp is far thicker (a 1 mm card of 8 cm: 3 V / A = 1.5 mm
  // against 4 offsets = 0.2 mm).
  const double thickness = r.area > 0 ? 3 * r.volume / r.area : 0.0;
  if (!r.closed || r.num_faces == 0 || thickness < 4 * offset) {
    std::ostringstream s;
    s << what << ": cannot be made a solid (" << reason << "): it is a flat sheet or a single surface, "
      << "enclosing nothing (" << r.repair_method << " gives a shell " << 1000 * thickness
      << " mm thick); the medial axis needs a closed solid";
    throw MeshError(s.str());
  }
  r.repair_reason = reason;
  r.repair_distance = detail::distance_from(solid, m);
  r.merged_vertices = report.merged_vertices;
  r.removed_degenerate_faces = report.removed_degenerate_faces;
  r.flipped_faces = report.flipped_faces;
  r.split_vertices = report.split_vertices;
  m.vertices = std::move(solid.vertices);
  m.faces = std::move(solid.faces);
  report = r;
}

}  // namespace

MeshReport validate_mesh(const TriangleMesh& mesh) {
  MeshReport r;
  r.num_vertices = static_cast<int>(mesh.vertices.rows());
  r.num_faces = static_cast<int>(mesh.faces.rows());
  if (r.num_vertices > 0) {
    r.bbox_min = mesh.vertices.colwise().minCoeff().transpose();
    r.bbox_max = mesh.vertices.colwise().maxCoeff().transpose();
  }
  if (r.num_faces == 0) return r;
  const auto edges = detail::sorted_edge_uses(mesh.faces);
  for (size_t i = 0; i < edges.size();) {
    size_t j = i;
    while (j < edges.size() && edges[j].key == edges[i].key) ++j;
    const size_t uses = j - i;
    if (uses == 1) ++r.boundary_edges;
    else if (uses > 2) ++r.non_manifold_edges;
    else if (edges[i].forward == edges[i + 1].forward) ++r.misoriented_edges;
    i = j;
  }
  std::vector<int> component;
  r.components = detail::face_components(mesh.faces, edges, component);
  r.manifold = r.non_manifold_edges == 0;
  r.closed = r.boundary_edges == 0 && r.manifold;
  r.oriented = r.misoriented_edges == 0;
  r.volume = signed_volume(mesh, nullptr, 0);
  r.outward = r.volume > 0;
  r.area = face_areas(mesh).sum();
  return r;
}

TriangleMesh make_mesh(const Points& vertices, const LongFaces& faces, const MeshOptions& options,
                       const std::string& what) {
  auto fail = [&](const std::string& msg) { throw MeshError(what + ": " + msg); };
  if (vertices.rows() == 0) fail("empty mesh: no vertices");
  if (faces.rows() == 0) fail("empty mesh: no faces");
  if (!vertices.allFinite()) {
    Eigen::Index bad = 0;
    while (vertices.row(bad).allFinite()) ++bad;
    fail("vertex " + std::to_string(bad) + " is not finite (a NaN or infinite coordinate)");
  }
  const std::int64_t nv = vertices.rows();
  for (Eigen::Index f = 0; f < faces.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      if (faces(f, k) < 0 || faces(f, k) >= nv) {
        std::ostringstream s;
        s << "face " << f << " has vertex index " << faces(f, k) << ", expected 0.." << nv - 1
          << " (arrays count from 0)";
        fail(s.str());
      }
  if (!(options.scale > 0) || !std::isfinite(options.scale)) fail("scale must be a positive number");
  if (!(options.wrap_alpha > 0 && options.wrap_alpha <= 1))
    fail("wrap_alpha must lie in (0, 1] (a fraction of the bounding-box diagonal)");
  if (!(options.wrap_offset > 0 && options.wrap_offset <= options.wrap_alpha))
    fail("wrap_offset must lie in (0, wrap_alpha] (a fraction of the bounding-box diagonal)");
  if (options.target_size < 0 || !std::isfinite(options.target_size))
    fail("target_size must be >= 0 (0 keeps the size)");

  TriangleMesh m;
  m.source = what;
  MeshReport report;
  Points v = vertices * options.scale;
  Vec3 lo = v.colwise().minCoeff().transpose(), hi = v.colwise().maxCoeff().transpose();
  if (options.target_size > 0) {
    const double extent = (hi - lo).maxCoeff();
    if (!(extent > 0)) fail("all vertices coincide; cannot scale to a target size");
    v *= options.target_size / extent;
    lo *= options.target_size / extent;
    hi *= options.target_size / extent;
  }
  const double diag = (hi - lo).norm();
  if (!(diag > 0)) fail("all vertices coincide (zero-size bounding box)");

  // A mesh that is already closed as indexed keeps its topology: merging its coincident
  // vertices (scans have a few) would pinch it into non-manifold edges. Soups (STL) and
  // meshes with cracks are welded.
  index_faces(v, faces, false, diag, options, m, report);
  if (!validate_mesh(m).closed) index_faces(v, faces, true, diag, options, m, report);
  if (m.faces.rows() == 0) fail("every face is degenerate (zero area)");
  // The weld may have pinched touching surfaces (coincident but distinct vertices of a closed
  // scan written as STL) into non-manifold edges: split them where that closes the surface.
  // First drop zero-volume fins (back-to-back faces), then split pinched vertices; each is
  // kept only if the surface ends up closed.
  if (validate_mesh(m).non_manifold_edges > 0) {
    TriangleMesh repaired;
    repaired.vertices = m.vertices;
    repaired.faces = m.faces;
    const int fins = detail::remove_back_to_back_faces(repaired.faces);
    const int added = validate_mesh(repaired).non_manifold_edges > 0
                          ? detail::split_pinched_vertices(repaired.vertices, repaired.faces)
                          : 0;
    if ((fins > 0 || added > 0) && validate_mesh(repaired).closed) {
      m.vertices = std::move(repaired.vertices);
      m.faces = std::move(repaired.faces);
      report.split_vertices = added;
      report.removed_degenerate_faces += fins;
    }
  }

  if (options.fix_orientation) {
    const Faces before = m.faces;
    make_orientation_consistent(m.faces);
    std::vector<int> component;
    const auto edges = detail::sorted_edge_uses(m.faces);
    const int nc = detail::face_components(m.faces, edges, component);
    for (int c = 0; c < nc; ++c) {
      if (signed_volume(m, &component, c) >= 0) continue;
      for (Eigen::Index f = 0; f < m.faces.rows(); ++f)
        if (component[f] == c) flip_face(m.faces, f);
    }
    for (Eigen::Index f = 0; f < m.faces.rows(); ++f)
      report.flipped_faces += before.row(f) != m.faces.row(f);
  }

  MeshReport checked = validate_mesh(m);
  checked.merged_vertices = report.merged_vertices;
  checked.removed_degenerate_faces = report.removed_degenerate_faces;
  checked.flipped_faces = report.flipped_faces;
  checked.split_vertices = report.split_vertices;
  if (options.repair != MeshRepair::off && !options.allow_open) solidify(m, checked, options, what);

  if (!checked.closed && !options.allow_open) {
    std::ostringstream s;
    s << "mesh is not closed: " << checked.boundary_edges << " boundary edge(s) and "
      << checked.non_manifold_edges
      << " non-manifold edge(s); a solid is needed for the medial axis (repair='auto', the default, "
         "makes one; allow_open=True, or --allow-open on the command line, loads it as it is, at your own risk)";
    fail(s.str());
  }
  if (checked.closed && std::abs(checked.volume) <= 1e-12 * diag * diag * diag)
    fail("mesh encloses zero volume (flat or self-cancelling surface)");
  m.report = checked;
  return m;
}

}  // namespace matgrasp
