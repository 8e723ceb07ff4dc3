// The contacts of a closed hand: nearest object points of touching shapes (optionally patches
// over touching box faces), with the object's inward normals, clustered.
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "grasp/trial_scene.hpp"

namespace matgrasp::detail {

namespace {

// p on face f's triangle, within 1e-9 m (plane distance and barycentric margin).
bool on_face(const PreparedObject& object, std::int32_t f, const Vec3& p) {
  const TriangleMesh& mesh = object.mesh();
  const Vec3 a = mesh.vertices.row(mesh.faces(f, 0)), b = mesh.vertices.row(mesh.faces(f, 1)),
             c = mesh.vertices.row(mesh.faces(f, 2));
  const Vec3 n = object.face_normals().row(f);
  if (std::abs(n.dot(p - a)) > 1e-9) return false;
  // Signed distances of p to the three edges, inside positive.
  const Vec3 corners[3] = {a, b, c};
  for (int k = 0; k < 3; ++k) {
    const Vec3 e = corners[(k + 1) % 3] - corners[k];
    if (n.cross(e).normalized().dot(p - corners[k]) < -1e-9) return false;
  }
  return true;
}

// Minus the normal of the face the contact lies on. On an edge or vertex the closest face
// is arbitrary (a jaw flush with a cube face whose nearest point falls on the cube's rim
// would get the rim's neighbour face), so among the faces around the closest face that
// contain the point, take the one facing the hand: its outward normal best aligned with the
// object-to-hand separation (when the gap is wide enough to define it).
Vec3 inward_normal(const PreparedObject& object, const ClosestPoint& cp, const Vec3& to_hand) {
  std::int32_t best = cp.face;
  const double gap = to_hand.norm();
  if (gap > 1e-7) {
    const Vec3 s = to_hand / gap;
    double best_dot = object.face_normals().row(best).dot(s);
    for (int k = 0; k < 3; ++k)
      for (std::int32_t f : object.vertex_faces()[object.mesh().faces(cp.face, k)]) {
        if (f == best || !on_face(object, f, cp.point)) continue;
        const double d = object.face_normals().row(f).dot(s);
        if (d > best_dot) best_dot = d, best = f;
      }
  }
  return -object.face_normals().row(best).transpose();
}

// Points of a g x g grid of cell centres over the flat face of a convex hull (vertices V,
// outward triangles F, shape frame) whose outward normal is nearest `towards` (unit, shape
// frame): the face's coplanar vertices, their 2D convex hull, the grid over its least-area
// bounding rectangle (so a box hull's face gets the box face's own grid), the centres inside
// the polygon. A mesh jaw pad (an STL box, a Franka-style fingertip) then gets the patch a
// primitive box gets; a curved fingertip's best face is small and its points merge into one
// contact when clustered.
std::vector<Vec3> hull_face_grid(const Points& V, const Faces& F, const Vec3& towards, int g) {
  std::vector<Vec3> out;
  if (V.rows() < 3 || F.rows() < 1) return out;
  int best = -1;
  Vec3 nf = Vec3::Zero();
  double best_dot = -2;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Vec3 a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    const Vec3 n = (b - a).cross(c - a);
    if (n.norm() < 1e-15) continue;
    const double d = n.normalized().dot(towards);
    if (d > best_dot) best_dot = d, best = static_cast<int>(f), nf = n.normalized();
  }
  if (best < 0) return out;
  const Vec3 origin = V.row(F(best, 0));
  // In-plane axes and the coplanar vertices (10 um: hull vertices of a flat pad read from a
  // float STL lie that close to its plane).
  const Vec3 ax = std::abs(nf.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 e1 = nf.cross(ax).normalized(), e2 = nf.cross(e1);
  std::vector<Eigen::Vector2d> pts;
  for (Eigen::Index i = 0; i < V.rows(); ++i) {
    const Vec3 r = V.row(i).transpose() - origin;
    if (std::abs(r.dot(nf)) < 1e-5) pts.emplace_back(r.dot(e1), r.dot(e2));
  }
  if (pts.size() < 3) return out;
  // 2D convex hull (monotone chain), counter-clockwise.
  std::sort(pts.begin(), pts.end(), [](const auto& p, const auto& q) { return p.x() < q.x() || (p.x() == q.x() && p.y() < q.y()); });
  auto cross2 = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::vector<Eigen::Vector2d> hull(2 * pts.size());
  size_t k = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross2(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  for (size_t i = pts.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross2(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  hull.resize(k - 1);
  if (hull.size() < 3) return out;
  // The least-area bounding rectangle has a side along a hull edge.
  double best_area = std::numeric_limits<double>::infinity();
  Eigen::Vector2d u_best, lo_best, hi_best;
  for (size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d edge = hull[(i + 1) % hull.size()] - hull[i];
    if (edge.norm() < 1e-12) continue;
    const Eigen::Vector2d u = edge.normalized(), v(-u.y(), u.x());
    Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for (const auto& p : hull) {
      const Eigen::Vector2d c(p.dot(u), p.dot(v));
      lo = lo.cwiseMin(c);
      hi = hi.cwiseMax(c);
    }
    const double area = (hi - lo).prod();
    if (area < best_area) best_area = area, u_best = u, lo_best = lo, hi_best = hi;
  }
  if (!std::isfinite(best_area)) return out;
  const Eigen::Vector2d v_best(-u_best.y(), u_best.x());
  for (int i = 0; i < g; ++i)
    for (int j = 0; j < g; ++j) {
      const double a = lo_best.x() + (hi_best.x() - lo_best.x()) * (2.0 * i + 1) / (2.0 * g);
      const double b = lo_best.y() + (hi_best.y() - lo_best.y()) * (2.0 * j + 1) / (2.0 * g);
      const Eigen::Vector2d p = a * u_best + b * v_best;
      bool inside = true;  // strictly inside the counter-clockwise polygon
      for (size_t e = 0; e < hull.size() && inside; ++e) inside = cross2(hull[e], hull[(e + 1) % hull.size()], p) > 0;
      if (inside) out.push_back(origin + p.x() * e1 + p.y() * e2);
    }
  return out;
}

}  // namespace

// One contact per shape within contact_distance: the nearest object point, with the inward
// normal of the object face it lies on. With patch_grid, a touching box also samples a grid
// over its face toward the object, so a flat jaw on a flat face gives a contact patch (which
// resists torsion) instead of one point. Then clustered.
void collect_contacts(const TrialScene& scene, const LinkPoses& links, const Eigen::Isometry3d& pose,
                      TrialWorkspace& w, Points& points, Points& normals) {
  fcl::AABBd box = w.object->getAABB();
  const fcl::Vector3d pad = fcl::Vector3d::Constant(scene.options.contact_distance);
  box = fcl::AABBd(box.min_ - pad, box.max_ + pad);
  std::vector<Vec3> ps, ns, first;
  std::vector<int> counts;
  auto add = [&](const Vec3& p, const Vec3& n) {
    for (size_t i = 0; i < ps.size(); ++i)
      if ((ps[i] / counts[i] - p).norm() < scene.options.cluster_radius) {
        ps[i] += p;
        ns[i] += n;
        ++counts[i];
        return;
      }
    ps.push_back(p);
    ns.push_back(n);
    first.push_back(n);
    counts.push_back(1);
  };
  const auto& cs = scene.hand.collision_shapes();
  for (size_t s = 0; s < scene.setup.shapes.size(); ++s) {
    Eigen::Isometry3d t;
    if (!scene.place_near(static_cast<int>(s), links, pose, box, w, t)) continue;
    if (fcl::CollisionObjectd* grown = w.grown[s].get()) {
      // nothing of the object within contact_distance of the shape (a shape wholly inside
      // the object has its distance to the surface, and that is more than contact_distance)
      grown->setTransform(t);
      grown->computeAABB();
      fcl::CollisionRequestd near_req;
      fcl::CollisionResultd near_out;
      if (fcl::collide(w.object_obb.get(), grown, near_req, near_out) == 0) continue;
    }
    fcl::CollisionObjectd& obj = *w.hand[s];
    fcl::DistanceRequestd req(true);  // nearest points
    fcl::DistanceResultd out;
    // Only a distance under contact_distance matters: starting from it, FCL's traversal
    // prunes every part of the object's tree farther away (it keeps a triangle only if nearer
    // than the best so far), instead of finding the nearest triangle of the whole object.
    out.min_distance = scene.options.contact_distance;
    fcl::distance(w.object.get(), &obj, req, out);
    if (!(out.min_distance < scene.options.contact_distance)) continue;
    const Vec3 p = out.nearest_points[0];  // o1 is the object, at the identity
    const ClosestPoint cp = scene.object.queries().closest(p);
    // The separation direction only helps when both nearest points are consistent with the
    // reported distance (they are world-frame points here).
    Vec3 to_hand = out.nearest_points[1] - out.nearest_points[0];
    if (std::abs(to_hand.norm() - out.min_distance) > 1e-6) to_hand.setZero();
    const Vec3 n = inward_normal(scene.object, cp, to_hand);
    add(cp.point, n);
    if (scene.patch_grid < 1) continue;
    if (cs[s].type == ShapeType::Mesh) {
      for (const Vec3& local : hull_face_grid(cs[s].vertices, cs[s].faces, t.linear().transpose() * n, scene.patch_grid)) {
        const Vec3 q = t * local;
        const ClosestPoint c = scene.object.queries().closest(q, cp.point, cp.face);
        if (!(c.distance < scene.options.contact_distance) || scene.object.queries().inside(q)) continue;
        add(c.point, inward_normal(scene.object, c, q - c.point));
      }
      continue;
    }
    if (cs[s].type != ShapeType::Box) continue;
    // The box face whose outward normal is closest to the object's inward normal faces it.
    int axis = 0;
    double sign = 1, best = -2;
    for (int a = 0; a < 3; ++a)
      for (double sg : {-1.0, 1.0}) {
        const double d = sg * t.linear().col(a).dot(n);
        if (d > best) best = d, axis = a, sign = sg;
      }
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    const Vec3 half = 0.5 * cs[s].size;
    const int g = scene.patch_grid;
    for (int i = 0; i < g; ++i)
      for (int j = 0; j < g; ++j) {
        Vec3 local = Vec3::Zero();
        local[axis] = sign * half[axis];
        local[u] = half[u] * ((2.0 * i + 1) / g - 1);  // cell centres, inset from the rim
        local[v] = half[v] * ((2.0 * j + 1) / g - 1);
        const Vec3 q = t * local;
        const ClosestPoint c = scene.object.queries().closest(q, cp.point, cp.face);
        if (!(c.distance < scene.options.contact_distance) || scene.object.queries().inside(q)) continue;
        add(c.point, inward_normal(scene.object, c, q - c.point));
      }
  }
  points.resize(ps.size(), 3);
  normals.resize(ps.size(), 3);
  for (size_t i = 0; i < ps.size(); ++i) {
    points.row(i) = (ps[i] / counts[i]).transpose();
    // Opposite normals cancelling in a cluster: keep the first one's direction.
    const Vec3 n = ns[i].norm() < 1e-9 ? first[i] : ns[i];
    normals.row(i) = n.normalized().transpose();
  }
}

}  // namespace matgrasp::detail
