// The grasp test: per candidate place, retract, close, collect contacts, rate.
#include "matgrasp/grasp_test.hpp"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "hand_fcl.hpp"
#include "matgrasp/mesh_queries.hpp"
#include "parallel.hpp"

namespace matgrasp {

const char* to_string(GraspStatus s) {
  switch (s) {
    case GraspStatus::force_closure: return "force_closure";
    case GraspStatus::not_force_closure: return "not_force_closure";
    case GraspStatus::no_contact: return "no_contact";
    case GraspStatus::collision_after_retract: return "collision_after_retract";
  }
  return "unknown";
}

namespace {

void check_options(const GraspTestOptions& o) {
  auto bad = [](const std::string& what) { throw std::invalid_argument("test_grasps: " + what); };
  auto finite = [](double v) { return std::isfinite(v); };
  if (!finite(o.mu) || o.mu < 0) bad("mu must be finite and >= 0, got " + std::to_string(o.mu));
  if (o.cone_edges < 3) bad("cone_edges must be >= 3, got " + std::to_string(o.cone_edges));
  if (!finite(o.retract_step) || o.retract_step <= 0) bad("retract_step must be > 0");
  if (!finite(o.max_retract) || o.max_retract < 0) bad("max_retract must be >= 0");
  // The retract and every finger's closing walk in steps of retract_step: bound their number
  // so a tiny step is an error, not a hang.
  if (std::max(o.max_retract, 0.3) / o.retract_step > 1e5)
    bad("retract_step is too small: more than 100,000 steps to cover max_retract (or 0.3 m of finger travel)");
  if (o.cone_edges > 64) bad("cone_edges must be <= 64, got " + std::to_string(o.cone_edges));
  if (!finite(o.gap_tolerance) || o.gap_tolerance <= 0) bad("gap_tolerance must be > 0");
  if (!finite(o.contact_distance) || o.contact_distance <= o.gap_tolerance)
    bad("contact_distance must exceed gap_tolerance (a touching finger ends up to gap_tolerance away)");
  if (!finite(o.cluster_radius) || o.cluster_radius < 0) bad("cluster_radius must be >= 0");
  if (o.threads < 0) bad("threads must be >= 0");
  if (o.patch_grid < 0 || o.patch_grid > 32) bad("patch_grid must be in 0..32, got " + std::to_string(o.patch_grid));
}

void check_candidates(const Candidates& c) {
  const Eigen::Index m = c.targets.rows();
  if (c.approaches.rows() != m || c.orientations.rows() != m)
    throw std::invalid_argument("test_grasps: candidates have " + std::to_string(m) + " targets, " +
                                std::to_string(c.approaches.rows()) + " approaches and " +
                                std::to_string(c.orientations.rows()) + " orientations");
  for (Eigen::Index i = 0; i < m; ++i) {
    const Vec3 t = c.targets.row(i), a = c.approaches.row(i), o = c.orientations.row(i);
    const std::string at = "test_grasps: candidate " + std::to_string(i) + ": ";
    if (!t.allFinite() || !a.allFinite() || !o.allFinite())
      throw std::invalid_argument(at + "non-finite target, approach or orientation");
    if (a.norm() < 1e-9 || o.norm() < 1e-9) throw std::invalid_argument(at + "zero approach or orientation");
    if ((o.normalized() - o.normalized().dot(a.normalized()) * a.normalized()).norm() < 1e-6)
      throw std::invalid_argument(at + "orientation is parallel to the approach");
  }
}

// Volume centroid of a closed mesh: signed tetrahedra against the origin.
Vec3 volume_centroid(const TriangleMesh& mesh) {
  Vec3 sum = Vec3::Zero();
  double vol = 0;
  for (Eigen::Index f = 0; f < mesh.faces.rows(); ++f) {
    const Vec3 a = mesh.vertices.row(mesh.faces(f, 0)), b = mesh.vertices.row(mesh.faces(f, 1)),
               c = mesh.vertices.row(mesh.faces(f, 2));
    const double v = a.dot(b.cross(c)) / 6.0;
    vol += v;
    sum += v * (a + b + c) / 4.0;
  }
  if (!(std::abs(vol) > 0)) throw MeshError("test_grasps: the mesh encloses no volume");
  return sum / vol;
}

double half_diagonal(const CollisionShape& s) {
  switch (s.type) {
    case ShapeType::Box: return 0.5 * s.size.norm();
    case ShapeType::Cylinder: return std::hypot(s.size.x(), 0.5 * s.size.y());
    case ShapeType::Sphere: return s.size.x();
  }
  return 0;
}

// What the hand's structure implies, computed once and shared by all threads.
struct HandSetup {
  std::vector<HandFclShape> shapes;
  std::vector<std::vector<int>> dof_shapes;  // per DoF, the shapes on links it moves
  std::vector<int> all_shapes;
  Vector open, closed;
  // Per DoF an upper bound on how far (metres) any point of its shapes moves per unit of the
  // DoF: turns the metric step and tolerance into DoF steps.
  Vector lever;
  // Per DoF the shape pairs (a moved by it) whose collision blocks it: not on the same or on
  // adjacent links (they overlap at joints by design), and not already touching at the open
  // preshape.
  std::vector<std::vector<std::pair<int, int>>> dof_pairs;
  Eigen::Isometry3d gcp_in_hand;
};

HandSetup setup_hand(const HandModel& hand) {
  HandSetup h;
  h.shapes = make_fcl_shapes(hand);
  h.open = hand.open_preshape();
  h.closed = hand.closed_preshape();
  const int nd = hand.num_dofs(), nl = hand.num_links();
  const auto& links = hand.links();
  const auto& joints = hand.joints();
  // ancestors[l]: the movable joints between the base and link l (parents precede children).
  std::vector<std::vector<int>> ancestors(nl);
  for (int l = 0; l < nl; ++l) {
    const int j = links[l].parent_joint;
    if (j < 0) continue;
    ancestors[l] = ancestors[joints[j].parent_link];
    if (joints[j].dof >= 0) ancestors[l].push_back(j);
  }
  const std::vector<Eigen::Isometry3d> poses = hand.link_poses(h.open);
  h.dof_shapes.assign(nd, {});
  h.lever = Vector::Zero(nd);
  std::vector<double> reach(joints.size(), 0.0);  // per joint: farthest shape point from its axis origin
  const auto& cs = hand.collision_shapes();
  for (int s = 0; s < static_cast<int>(cs.size()); ++s) {
    h.all_shapes.push_back(s);
    const Vec3 centre = (poses[cs[s].link] * cs[s].local).translation();
    for (int j : ancestors[cs[s].link]) {
      const int d = joints[j].dof;
      if (h.dof_shapes[d].empty() || h.dof_shapes[d].back() != s) h.dof_shapes[d].push_back(s);
      const double r = joints[j].type == JointType::Prismatic
                           ? 1.0
                           : (centre - poses[joints[j].child_link].translation()).norm() + half_diagonal(cs[s]);
      reach[j] = std::max(reach[j], r);
    }
  }
  for (size_t j = 0; j < joints.size(); ++j)
    if (joints[j].dof >= 0) h.lever[joints[j].dof] += std::abs(joints[j].multiplier) * reach[j];
  h.gcp_in_hand = poses[hand.gcp_link()];

  const int ns = static_cast<int>(cs.size());
  auto objects = make_fcl_objects(h.shapes);
  place_fcl_objects(h.shapes, poses, Eigen::Isometry3d::Identity(), objects);
  auto parent_of = [&](int l) { return links[l].parent_joint < 0 ? -1 : joints[links[l].parent_joint].parent_link; };
  std::vector<std::vector<bool>> allowed(ns, std::vector<bool>(ns, false));
  for (int a = 0; a < ns; ++a)
    for (int b = a + 1; b < ns; ++b) {
      const int la = cs[a].link, lb = cs[b].link;
      if (la == lb || parent_of(la) == lb || parent_of(lb) == la) continue;
      fcl::CollisionRequestd req;
      fcl::CollisionResultd out;
      if (fcl::collide(objects[a].get(), objects[b].get(), req, out) > 0) continue;
      allowed[a][b] = allowed[b][a] = true;
    }
  h.dof_pairs.assign(nd, {});
  for (int d = 0; d < nd; ++d) {
    std::vector<bool> moved(ns, false);
    for (int s : h.dof_shapes[d]) moved[s] = true;
    for (int a : h.dof_shapes[d])
      for (int b = 0; b < ns; ++b)
        if (allowed[a][b] && (!moved[b] || a < b)) h.dof_pairs[d].emplace_back(a, b);
  }
  return h;
}

// One thread's FCL objects and scratch; the geometries underneath are shared.
struct Workspace {
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> hand;
  std::unique_ptr<fcl::CollisionObjectd> object;
};

class Tester {
 public:
  Tester(const TriangleMesh& mesh, const HandModel& hand, const GraspTestOptions& o)
      : mesh_(mesh), hand_(hand), o_(o), queries_(mesh), setup_(setup_hand(hand)) {
    std::vector<fcl::Vector3d> v(mesh.vertices.rows());
    for (Eigen::Index i = 0; i < mesh.vertices.rows(); ++i) v[i] = mesh.vertices.row(i).transpose();
    std::vector<fcl::Triangle> t(mesh.faces.rows());
    for (Eigen::Index f = 0; f < mesh.faces.rows(); ++f)
      t[f] = fcl::Triangle(mesh.faces(f, 0), mesh.faces(f, 1), mesh.faces(f, 2));
    auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
    bvh->beginModel(static_cast<int>(t.size()), static_cast<int>(v.size()));
    bvh->addSubModel(v, t);
    bvh->endModel();
    bvh->computeLocalAABB();
    object_geometry_ = bvh;
    face_normals_ = face_normals(mesh);
    vertex_faces_.assign(mesh.vertices.rows(), {});
    for (Eigen::Index f = 0; f < mesh.faces.rows(); ++f)
      for (int k = 0; k < 3; ++k) vertex_faces_[mesh.faces(f, k)].push_back(static_cast<std::int32_t>(f));
    center_ = volume_centroid(mesh);
    double r = 0;
    for (Eigen::Index i = 0; i < mesh.vertices.rows(); ++i)
      r = std::max(r, (mesh.vertices.row(i).transpose() - center_).norm());
    torque_scale_ = 1.0 / r;
  }

  Workspace workspace() const {
    Workspace w;
    w.hand = make_fcl_objects(setup_.shapes);
    w.object = std::make_unique<fcl::CollisionObjectd>(object_geometry_);
    w.object->computeAABB();
    return w;
  }

  GraspResult run(const Candidates& c, int index, Workspace& w) const {
    GraspResult res;
    res.candidate = index;
    const Vec3 a = c.approaches.row(index).transpose().normalized();
    const Vec3 o = c.orientations.row(index).transpose();
    const Vec3 y = (o - o.dot(a) * a).normalized();
    Eigen::Isometry3d gcp = Eigen::Isometry3d::Identity();
    gcp.linear().col(0) = y.cross(a);
    gcp.linear().col(1) = y;
    gcp.linear().col(2) = a;
    gcp.translation() = c.targets.row(index).transpose();
    const Eigen::Isometry3d start = gcp * setup_.gcp_in_hand.inverse();
    auto retracted = [&](double d) {
      Eigen::Isometry3d t = start;
      t.translation() -= d * a;
      return t;
    };

    Vector q = setup_.open;
    std::vector<Eigen::Isometry3d> links = hand_.link_poses(q);
    // Retract: coarse steps out of the object, then bisect back to the first touch.
    double d = 0, prev = 0;  // prev: the last distance found colliding
    bool failed = false;
    while (collides(setup_.all_shapes, links, retracted(d), w)) {
      if (d >= o_.max_retract) {
        failed = true;
        break;
      }
      prev = d;
      d = std::min(d + o_.retract_step, o_.max_retract);
    }
    if (!failed && d > 0) {
      double lo = prev, hi = d;  // lo collides, hi is free
      while (hi - lo > o_.gap_tolerance) {
        const double mid = 0.5 * (lo + hi);
        (collides(setup_.all_shapes, links, retracted(mid), w) ? lo : hi) = mid;
      }
      d = hi;
    }
    const Eigen::Isometry3d pose = retracted(d);
    res.pose = pose.matrix();
    res.retract = d;
    res.dofs = q;
    res.epsilon = 0;
    res.volume = 0;
    if (failed) {
      res.status = GraspStatus::collision_after_retract;
      return res;
    }

    close(q, pose, w);
    res.dofs = q;
    links = hand_.link_poses(q);
    contacts(links, pose, w, res.contacts, res.normals);
    if (res.contacts.rows() < 2) {
      res.status = GraspStatus::no_contact;
      return res;
    }
    QualityOptions qo;
    qo.mu = o_.mu;
    qo.cone_edges = o_.cone_edges;
    qo.center = center_;
    qo.torque_scale = torque_scale_;
    qo.method = o_.method;
    const QualityResult qr = grasp_quality(res.contacts, res.normals, qo);
    res.epsilon = qr.epsilon;
    res.volume = qr.volume;
    res.status = qr.epsilon > 0 ? GraspStatus::force_closure : GraspStatus::not_force_closure;
    return res;
  }

 private:
  // Any of the given shapes intersecting the object, or (FCL's blind spot) with its centre
  // inside it.
  bool collides(const std::vector<int>& ids, const std::vector<Eigen::Isometry3d>& links,
                const Eigen::Isometry3d& pose, Workspace& w) const {
    const fcl::AABBd& box = w.object->getAABB();
    for (int s : ids) {
      Eigen::Isometry3d t;
      if (!place_near(s, links, pose, box, w, t)) continue;
      fcl::CollisionRequestd req;
      fcl::CollisionResultd out;
      if (fcl::collide(w.object.get(), w.hand[s].get(), req, out) > 0) return true;
      if (queries_.inside(t.translation())) return true;
    }
    return false;
  }

  // Moves shape s to its pose in the object frame (returned in t) and says whether its
  // bounding box meets `box`: the cheap test before any FCL query.
  bool place_near(int s, const std::vector<Eigen::Isometry3d>& links, const Eigen::Isometry3d& pose,
                  const fcl::AABBd& box, Workspace& w, Eigen::Isometry3d& t) const {
    const HandFclShape& sh = setup_.shapes[s];
    fcl::CollisionObjectd& obj = *w.hand[s];
    t = pose * links[sh.link] * sh.local;
    obj.setTransform(t);
    obj.computeAABB();
    return obj.getAABB().overlap(box);
  }

  // Whether closing DoF k is blocked at these link poses: one of its shapes touches the object
  // or (self_collision) another shape of the hand.
  bool blocked(int k, const std::vector<Eigen::Isometry3d>& links, const Eigen::Isometry3d& pose,
               Workspace& w) const {
    if (collides(setup_.dof_shapes[k], links, pose, w)) return true;
    if (!o_.self_collision) return false;
    // Relative poses only: the hand frame will do.
    std::vector<char> placed(setup_.shapes.size(), 0);
    auto place = [&](int s) {
      if (placed[s]) return;
      w.hand[s]->setTransform(links[setup_.shapes[s].link] * setup_.shapes[s].local);
      w.hand[s]->computeAABB();
      placed[s] = 1;
    };
    for (const auto& [a, b] : setup_.dof_pairs[k]) {
      place(a);
      place(b);
      if (!w.hand[a]->getAABB().overlap(w.hand[b]->getAABB())) continue;
      fcl::CollisionRequestd req;
      fcl::CollisionResultd out;
      if (fcl::collide(w.hand[a].get(), w.hand[b].get(), req, out) > 0) return true;
    }
    return false;
  }

  // Every DoF steps from open toward closed in turn (interleaved, one step each per round) and
  // stops, bisected to gap_tolerance, when a shape it moves touches the object (or another
  // link, with self_collision). DoFs are
  // independent: a finger whose proximal link is blocked keeps closing its distal joint.
  void close(Vector& q, const Eigen::Isometry3d& pose, Workspace& w) const {
    const int nd = static_cast<int>(q.size());
    std::vector<bool> active(nd);
    for (int k = 0; k < nd; ++k)
      active[k] = setup_.closed[k] != q[k] && !setup_.dof_shapes[k].empty() && setup_.lever[k] > 0;
    bool any = true;
    while (any) {
      any = false;
      for (int k = 0; k < nd; ++k) {
        if (!active[k]) continue;
        const double target = setup_.closed[k];
        const double step = o_.retract_step / setup_.lever[k];
        const double dir = target > q[k] ? 1.0 : -1.0;
        const double next = dir > 0 ? std::min(target, q[k] + step) : std::max(target, q[k] - step);
        Vector trial = q;
        trial[k] = next;
        if (blocked(k, hand_.link_poses(trial), pose, w)) {
          double lo = q[k], hi = next;  // lo free, hi collides
          while (std::abs(hi - lo) * setup_.lever[k] > o_.gap_tolerance) {
            trial[k] = 0.5 * (lo + hi);
            (blocked(k, hand_.link_poses(trial), pose, w) ? hi : lo) = trial[k];
          }
          q[k] = lo;
          active[k] = false;
        } else {
          q[k] = next;
          active[k] = next != target;
        }
        any = any || active[k];
      }
    }
  }

  // One contact per shape within contact_distance: the nearest object point, with the inward
  // normal of the object face it lies on. With patch_grid, a touching box also samples a grid
  // over its face toward the object, so a flat jaw on a flat face gives a contact patch (which
  // resists torsion) instead of one point. Then clustered.
  void contacts(const std::vector<Eigen::Isometry3d>& links, const Eigen::Isometry3d& pose,
                Workspace& w, Points& points, Points& normals) const {
    fcl::AABBd box = w.object->getAABB();
    const fcl::Vector3d pad = fcl::Vector3d::Constant(o_.contact_distance);
    box = fcl::AABBd(box.min_ - pad, box.max_ + pad);
    std::vector<Vec3> ps, ns, first;
    std::vector<int> counts;
    auto add = [&](const Vec3& p, const Vec3& n) {
      for (size_t i = 0; i < ps.size(); ++i)
        if ((ps[i] / counts[i] - p).norm() < o_.cluster_radius) {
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
    const auto& cs = hand_.collision_shapes();
    for (size_t s = 0; s < setup_.shapes.size(); ++s) {
      Eigen::Isometry3d t;
      if (!place_near(static_cast<int>(s), links, pose, box, w, t)) continue;
      fcl::CollisionObjectd& obj = *w.hand[s];
      fcl::DistanceRequestd req(true);  // nearest points
      fcl::DistanceResultd out;
      fcl::distance(w.object.get(), &obj, req, out);
      if (!(out.min_distance < o_.contact_distance)) continue;
      const Vec3 p = out.nearest_points[0];  // o1 is the object, at the identity
      const ClosestPoint cp = queries_.closest(p);
      // The separation direction only helps when both nearest points are consistent with the
      // reported distance (they are world-frame points here).
      Vec3 to_hand = out.nearest_points[1] - out.nearest_points[0];
      if (std::abs(to_hand.norm() - out.min_distance) > 1e-6) to_hand.setZero();
      const Vec3 n = inward_normal(cp, to_hand);
      add(cp.point, n);
      if (o_.patch_grid < 1 || cs[s].type != ShapeType::Box) continue;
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
      const int g = o_.patch_grid;
      for (int i = 0; i < g; ++i)
        for (int j = 0; j < g; ++j) {
          Vec3 local = Vec3::Zero();
          local[axis] = sign * half[axis];
          local[u] = half[u] * ((2.0 * i + 1) / g - 1);  // cell centres, inset from the rim
          local[v] = half[v] * ((2.0 * j + 1) / g - 1);
          const Vec3 q = t * local;
          const ClosestPoint c = queries_.closest(q, cp.point, cp.face);
          if (!(c.distance < o_.contact_distance) || queries_.inside(q)) continue;
          add(c.point, inward_normal(c, q - c.point));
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

  // Minus the normal of the face the contact lies on. On an edge or vertex the closest face
  // is arbitrary (a jaw flush with a cube face whose nearest point falls on the cube's rim
  // would get the rim's neighbour face), so among the faces around the closest face that
  // contain the point, take the one facing the hand: its outward normal best aligned with the
  // object-to-hand separation (when the gap is wide enough to define it).
  Vec3 inward_normal(const ClosestPoint& cp, const Vec3& to_hand) const {
    std::int32_t best = cp.face;
    const double gap = to_hand.norm();
    if (gap > 1e-7) {
      const Vec3 s = to_hand / gap;
      double best_dot = face_normals_.row(best).dot(s);
      for (int k = 0; k < 3; ++k)
        for (std::int32_t f : vertex_faces_[mesh_.faces(cp.face, k)]) {
          if (f == best || !on_face(f, cp.point)) continue;
          const double d = face_normals_.row(f).dot(s);
          if (d > best_dot) best_dot = d, best = f;
        }
    }
    return -face_normals_.row(best).transpose();
  }

  // p on face f's triangle, within 1e-9 m (plane distance and barycentric margin).
  bool on_face(std::int32_t f, const Vec3& p) const {
    const Vec3 a = mesh_.vertices.row(mesh_.faces(f, 0)), b = mesh_.vertices.row(mesh_.faces(f, 1)),
               c = mesh_.vertices.row(mesh_.faces(f, 2));
    const Vec3 n = face_normals_.row(f);
    if (std::abs(n.dot(p - a)) > 1e-9) return false;
    // Signed distances of p to the three edges, inside positive.
    const Vec3 corners[3] = {a, b, c};
    for (int k = 0; k < 3; ++k) {
      const Vec3 e = corners[(k + 1) % 3] - corners[k];
      if (n.cross(e).normalized().dot(p - corners[k]) < -1e-9) return false;
    }
    return true;
  }

  const TriangleMesh& mesh_;
  const HandModel& hand_;
  GraspTestOptions o_;
  MeshQueries queries_;
  HandSetup setup_;
  std::shared_ptr<fcl::CollisionGeometryd> object_geometry_;
  Points face_normals_;
  std::vector<std::vector<std::int32_t>> vertex_faces_;  // faces around each vertex
  Vec3 center_;
  double torque_scale_ = 1.0;
};

}  // namespace

std::vector<GraspResult> test_grasps(const TriangleMesh& mesh, const HandModel& hand,
                                     const Candidates& candidates, const GraspTestOptions& options) {
  check_options(options);
  check_candidates(candidates);
  if (mesh.faces.rows() < 4) throw MeshError("test_grasps: the mesh has fewer than 4 faces");
  // The inside test (and so the containment guard) is only meaningful for a closed solid.
  const MeshReport report = validate_mesh(mesh);
  if (!report.closed)
    throw MeshError("test_grasps: the object mesh must be closed and manifold (" +
                    std::to_string(report.boundary_edges) + " boundary, " +
                    std::to_string(report.non_manifold_edges) + " non-manifold edges)");
  const Tester tester(mesh, hand, options);  // MeshQueries refuses open meshes
  const size_t m = static_cast<size_t>(candidates.size());
  std::vector<GraspResult> out(m);
  // Each candidate is independent and written to its own slot: identical to a serial run.
  detail::parallel_chunks(
      m, options.threads,
      [&](size_t begin, size_t end) {
        Workspace w = tester.workspace();
        for (size_t i = begin; i < end; ++i) out[i] = tester.run(candidates, static_cast<int>(i), w);
      },
      1);
  return out;
}

}  // namespace matgrasp
