// The contacts of a closed hand: nearest object points of touching shapes (optionally patches
// over touching box faces), with the object's inward normals, clustered.
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <cmath>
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
    if (scene.options.patch_grid < 1 || cs[s].type != ShapeType::Box) continue;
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
    const int g = scene.options.patch_grid;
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
