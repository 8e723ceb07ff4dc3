// The grasp trial of one candidate: place the hand, retract it out of the object, close the
// fingers (closing.cpp), collect contacts (contacts.cpp), rate them; and all candidates in
// parallel, each written to its own row (identical to a serial run).
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/parallel.hpp"
#include "grasp/trial_scene.hpp"

namespace matgrasp {

namespace detail {

TrialWorkspace TrialScene::workspace() const {
  TrialWorkspace w;
  w.hand = make_fcl_objects(setup.shapes);
  for (const auto& g : grown) w.grown.push_back(g ? std::make_unique<fcl::CollisionObjectd>(g) : nullptr);
  w.object = std::make_unique<fcl::CollisionObjectd>(object.impl().collision_geometry());
  w.object->computeAABB();
  w.object_obb = std::make_unique<fcl::CollisionObjectd>(object.impl().collision_obb());
  w.object_obb->computeAABB();
  return w;
}

bool TrialScene::place_near(int s, const LinkPoses& links, const Eigen::Isometry3d& pose, const fcl::AABBd& box,
                            TrialWorkspace& w, Eigen::Isometry3d& t) const {
  const HandFclShape& sh = setup.shapes[s];
  fcl::CollisionObjectd& obj = *w.hand[s];
  t = pose * links[sh.link] * sh.local;
  obj.setTransform(t);
  obj.computeAABB();
  return obj.getAABB().overlap(box);
}

// Per DoF whether it closes opposing jaws: it alone moves its shapes (no other DoF moves any
// of them: a gripper's one actuator, not a hand's spread or palm joint), and two of them lie
// on different fingers (neither link above the other in the tree) whose motions, one coarse
// step from open, point against each other and bring them closer. Two fingers a DoF closes
// side by side (ARMAR's ring and little finger) move alike and are not jaws, nor two a DoF
// spreads apart.
std::vector<char> jaw_dofs(const HandModel& hand, const HandCollision& setup, double step) {
  const int nd = static_cast<int>(setup.open.size());
  std::vector<int> parent(hand.links().size(), -1);
  for (const HandJoint& j : hand.joints()) parent[j.child_link] = j.parent_link;
  auto above = [&](int a, int b) {  // a is b or one of its ancestors
    for (int l = b; l >= 0; l = parent[l])
      if (l == a) return true;
    return false;
  };
  std::vector<int> movers(setup.shapes.size(), 0);
  for (const auto& ids : setup.dof_shapes)
    for (int s : ids) ++movers[s];
  std::vector<char> out(nd, 0);
  const LinkPoses open = hand.link_poses(setup.open);
  for (int k = 0; k < nd; ++k) {
    const auto& ids = setup.dof_shapes[k];
    if (ids.size() < 2 || !(setup.lever[k] > 0) || setup.closed[k] == setup.open[k]) continue;
    if (std::any_of(ids.begin(), ids.end(), [&](int s) { return movers[s] > 1; })) continue;
    Vector q = setup.open;
    const double dq = std::min(step / setup.lever[k], std::abs(setup.closed[k] - setup.open[k]));
    q[k] += setup.closed[k] > setup.open[k] ? dq : -dq;
    const LinkPoses moved = hand.link_poses(q);
    std::vector<Vec3> at, velocity;
    for (int s : ids) {
      const HandFclShape& sh = setup.shapes[s];
      at.push_back(open[sh.link] * sh.local * sh.inner);
      velocity.push_back(moved[sh.link] * sh.local * sh.inner - at.back());
    }
    for (size_t a = 0; a < ids.size() && !out[k]; ++a)
      for (size_t b = a + 1; b < ids.size(); ++b) {
        const int la = setup.shapes[ids[a]].link, lb = setup.shapes[ids[b]].link;
        if (above(la, lb) || above(lb, la)) continue;
        const bool against = velocity[a].dot(velocity[b]) < 0;
        const bool approaching = (velocity[a] - velocity[b]).dot(at[a] - at[b]) < 0;  // not a spread apart
        if (against && approaching) {
          out[k] = 1;
          break;
        }
      }
  }
  return out;
}

int patch_grid_for(const std::vector<char>& closes_jaws, const GraspTrialOptions& options) {
  if (options.patch_grid >= 0) return options.patch_grid;
  return std::find(closes_jaws.begin(), closes_jaws.end(), 1) != closes_jaws.end() ? kDefaultPatchGrid : 0;
}

TrialScene make_trial_scene(const PreparedObject& object, const HandModel& hand, const GraspTrialOptions& options) {
  TrialScene scene{object, hand, hand.collision(), options};
  if (!options.support_normal.isZero(0)) {
    scene.has_support = true;
    scene.support_normal = options.support_normal.normalized();
    scene.support_offset = options.support_offset / options.support_normal.norm();
    scene.object_top = (object.mesh().vertices * scene.support_normal).maxCoeff() - scene.support_offset;
  }
  std::vector<char> moved(scene.setup.shapes.size(), 0);
  for (const auto& ids : scene.setup.dof_shapes)
    for (int s : ids) moved[s] = 1;
  for (int s : scene.setup.all_shapes)
    if (!moved[s]) scene.palm_shapes.push_back(s);
  if (scene.palm_shapes.empty()) scene.palm_shapes = scene.setup.all_shapes;
  const double d = options.contact_distance;
  for (const CollisionShape& s : hand.collision_shapes()) {
    std::shared_ptr<fcl::CollisionGeometryd> g;
    switch (s.type) {
      case ShapeType::Box:
        g = std::make_shared<fcl::Boxd>(s.size.x() + 2 * d, s.size.y() + 2 * d, s.size.z() + 2 * d);
        break;
      case ShapeType::Cylinder:
        g = std::make_shared<fcl::Cylinderd>(s.size.x() + d, s.size.y() + 2 * d);
        break;
      case ShapeType::Sphere:
        g = std::make_shared<fcl::Sphered>(s.size.x() + d);
        break;
      case ShapeType::Mesh:
        break;
    }
    if (g) g->computeLocalAABB();
    scene.grown.push_back(std::move(g));
  }
  scene.closes_jaws = jaw_dofs(hand, scene.setup, options.retract_step);
  scene.patch_grid = patch_grid_for(scene.closes_jaws, options);
  return scene;
}

namespace {

// The lowest point of a shape along the unit normal n: its centre's height less its support
// extent (a box's half sizes projected, a cylinder's half length and rim radius, a mesh hull's
// lowest vertex).
double lowest_along(const CollisionShape& shape, const Eigen::Isometry3d& t, const Vec3& n) {
  const Vec3 local_n = t.linear().transpose() * n;
  const double centre = n.dot(t.translation());
  switch (shape.type) {
    case ShapeType::Box:
      return centre - 0.5 * (std::abs(local_n.x()) * shape.size.x() + std::abs(local_n.y()) * shape.size.y() +
                             std::abs(local_n.z()) * shape.size.z());
    case ShapeType::Cylinder: {
      const double c = std::min(1.0, std::abs(local_n.z()));
      return centre - 0.5 * shape.size.y() * c - shape.size.x() * std::sqrt(std::max(0.0, 1.0 - c * c));
    }
    case ShapeType::Sphere:
      return centre - shape.size.x();
    case ShapeType::Mesh:  // the lowest hull vertex (the vertices are in the shape frame)
      return centre + (shape.vertices * local_n).minCoeff();
  }
  return centre;
}

}  // namespace

double TrialScene::support_clearance(const std::vector<int>& ids, const LinkPoses& links,
                                     const Eigen::Isometry3d& pose) const {
  double lowest = std::numeric_limits<double>::infinity();
  if (!has_support) return lowest;
  const auto& prims = hand.collision_shapes();
  for (int s : ids) {
    const HandFclShape& sh = setup.shapes[s];
    const Eigen::Isometry3d t = pose * links[sh.link] * sh.local;
    lowest = std::min(lowest, lowest_along(prims[s], t, support_normal) - support_offset);
  }
  return lowest;
}

bool TrialScene::collides(const std::vector<int>& ids, const LinkPoses& links, const Eigen::Isometry3d& pose,
                          TrialWorkspace& w) const {
  return support_clearance(ids, links, pose) < 0 || collides_object(ids, links, pose, w);
}

bool TrialScene::collides_object(const std::vector<int>& ids, const LinkPoses& links, const Eigen::Isometry3d& pose,
                                 TrialWorkspace& w) const {
  const fcl::AABBd& box = w.object->getAABB();
  for (int s : ids) {
    Eigen::Isometry3d t;
    if (!place_near(s, links, pose, box, w, t)) continue;
    fcl::CollisionRequestd req;
    fcl::CollisionResultd out;
    // (a mesh hull against the OBB tree misses collisions in FCL 0.7: the tri_gripper's
    // STL fingers planned no force-closure grasp of the box; the OBBRSS tree finds them)
    fcl::CollisionObjectd* tree = hand.collision_shapes()[s].type == ShapeType::Mesh ? w.object.get() : w.object_obb.get();
    if (fcl::collide(tree, w.hand[s].get(), req, out) > 0) return true;
    if (object.queries().inside(t * setup.shapes[s].inner)) return true;
  }
  return false;
}

}  // namespace detail

namespace {

struct Trial {
  Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
  Vector dofs, approach_dofs;
  Points contacts, normals;
  double epsilon = 0, volume = 0, retract = 0;
  GraspStatus status = GraspStatus::no_contact;
};

// Closes the fingers from q at pose and rates the grasp: its contacts, quality and status;
// support_stopped, if given: set when the support stopped a finger.
void close_and_rate(const detail::TrialScene& scene, Vector q, const Eigen::Isometry3d& pose,
                    detail::TrialWorkspace& w, Trial& res, bool* support_stopped = nullptr) {
  detail::close_fingers(scene, q, pose, w, true, nullptr, support_stopped);
  Eigen::Isometry3d centred = pose;
  if (scene.options.centre_on_object) detail::centre_on_object(scene, q, centred, w);
  res.pose = centred.matrix();
  res.dofs = q;
  detail::collect_contacts(scene, scene.hand.link_poses(q), centred, w, res.contacts, res.normals);
  if (res.contacts.rows() < 2) {
    res.status = GraspStatus::no_contact;
    return;
  }
  QualityOptions qo = scene.options.quality;
  qo.center = scene.object.centroid();
  qo.torque_scale = 1.0 / scene.object.max_radius();
  const QualityResult qr = grasp_quality(res.contacts, res.normals, qo);
  res.epsilon = qr.epsilon;
  res.volume = qr.volume;
  res.status = qr.epsilon > 0 ? GraspStatus::force_closure : GraspStatus::not_force_closure;
}

// A hand placed just off the table whose fingers sweep down as they close (a four-bar
// gripper's pads, a Barrett finger's tip) is stopped by the table before it touches. Closing
// against the object alone says how far the hand must rise for every posture it passes
// through to clear the table; the hand is lifted that far along the table's normal (at most
// max_lift in all, and only where the hand in posture q stays off the object) and closed
// again from q. A few rounds, since the lifted fingers meet the object elsewhere. False where
// no lift was possible; else `res` holds the grasp closed at the last lift.
bool lift_off_support(const detail::TrialScene& scene, const Vector& q, Eigen::Isometry3d pose, double max_lift,
                      detail::TrialWorkspace& w, Trial& res) {
  constexpr int kRounds = 3;
  const Vec3 n = scene.support_normal;
  const double margin = scene.options.gap_tolerance;
  double lifted = 0;
  bool moved = false;
  for (int round = 0; round < kRounds; ++round) {
    Vector free_close = q;
    double clearance = std::numeric_limits<double>::infinity();
    detail::close_fingers(scene, free_close, pose, w, false, &clearance);
    if (clearance >= 0) break;  // the table no longer stops it
    const double lift = margin - clearance;
    if (lifted + lift > max_lift + 1e-12) break;
    Eigen::Isometry3d up = pose;
    up.translation() += lift * n;
    if (scene.collides_object(scene.setup.all_shapes, scene.hand.link_poses(q), up, w)) break;
    pose = up;
    lifted += lift;
    moved = true;
    close_and_rate(scene, q, pose, w, res);
    if (res.status == GraspStatus::force_closure) break;
  }
  return moved;
}

Trial run_trial(const detail::TrialScene& scene, const Candidates& c, Eigen::Index index, detail::TrialWorkspace& w) {
  const GraspTrialOptions& o = scene.options;
  const HandCollision& setup = scene.setup;
  Trial res;
  const Vec3 a = c.approaches.row(index).transpose().normalized();
  const Vec3 orient = c.orientations.row(index).transpose();
  const Vec3 y = (orient - orient.dot(a) * a).normalized();
  Eigen::Isometry3d gcp = Eigen::Isometry3d::Identity();
  gcp.linear().col(0) = y.cross(a);
  gcp.linear().col(1) = y;
  gcp.linear().col(2) = a;
  gcp.translation() = c.targets.row(index).transpose();
  const Eigen::Isometry3d start = gcp * setup.gcp_in_hand.inverse();
  auto retracted = [&](double d) {
    Eigen::Isometry3d t = start;
    t.translation() -= d * a;
    return t;
  };

  Vector q = setup.open;
  detail::LinkPoses links = scene.hand.link_poses(q);
  // With a support (a table), the hand at retract distance d is also lifted along the table's
  // normal just enough for its palm to clear it by palm_clearance: a side approach to an
  // object lower than the palm is wide becomes a grasp at table height instead of a
  // collision. Fingers that cross the table are curled off it (curl_off_support), as part of
  // the retract's test below.
  const Vec3 n = scene.support_normal;
  const double target_height = scene.has_support ? n.dot(gcp.translation()) - scene.support_offset : 0.0;
  const double max_lift = std::max(0.0, scene.object_top - target_height);
  bool support_blocked = false;
  auto placed = [&](double d) {
    Eigen::Isometry3d t = retracted(d);
    if (!scene.has_support) return t;
    const double lift = std::max(0.0, o.palm_clearance - scene.support_clearance(scene.palm_shapes, links, t));
    if (lift > max_lift + 1e-12) support_blocked = true;
    t.translation() += lift * n;
    return t;
  };
  // A hand cannot come from under the table: approaches pointing up out of it more steeply
  // than kMaxUpApproach are support collisions wherever they start.
  constexpr double kMaxUpApproach = 0.5;  // cos 60 deg
  bool failed = scene.has_support && n.dot(a) > kMaxUpApproach &&
                scene.support_clearance(setup.all_shapes, links, retracted(0)) < scene.object_top;
  support_blocked = failed;
  // Retract: coarse steps out of the object, then bisect back to the first touch. With a
  // support, "out" also means its fingers can be curled off it without touching the object.
  Vector curled = q;
  bool by_support = false;  // the last blocked() was the support's doing
  auto blocked = [&](double d) {
    const Eigen::Isometry3d t = placed(d);
    by_support = false;
    if (scene.collides_object(setup.all_shapes, links, t, w)) return true;
    if (!scene.has_support) return false;
    curled = q;
    by_support = !detail::curl_off_support(scene, curled, t, w);
    return by_support;
  };
  double d = 0, prev = 0;  // prev: the last distance found colliding
  while (!failed && blocked(d)) {
    if (support_blocked || d >= o.max_retract) {
      failed = true;
      support_blocked = support_blocked || by_support;
      break;
    }
    prev = d;
    d = std::min(d + o.retract_step, o.max_retract);
  }
  if (!failed && support_blocked) failed = true;
  if (!failed && d > 0) {
    double lo = prev, hi = d;  // lo collides, hi is free
    while (hi - lo > o.gap_tolerance) {
      const double mid = 0.5 * (lo + hi);
      (blocked(mid) ? lo : hi) = mid;
    }
    d = hi;
  }
  const Eigen::Isometry3d pose = placed(d);
  if (!failed && scene.has_support) {
    blocked(d);  // the curl at the chosen distance
    q = curled;
    links = scene.hand.link_poses(q);
  }
  res.pose = pose.matrix();
  res.retract = d;
  res.dofs = q;
  res.approach_dofs = q;
  if (failed) {
    res.status = support_blocked ? GraspStatus::support_collision : GraspStatus::collision_after_retract;
    return res;
  }

  // Closed where it stands; a grasp that is not force closure because the table stopped a
  // finger is tried again lifted off it (lift_off_support). Also raising the open hand until it
  // clears the table and closing from there added 2 force-closure grasps to ARMAR's 83 on the
  // lying banana at 2.6x the planning time: not kept.
  Trial closed = res;
  bool support_stopped = false;
  close_and_rate(scene, q, pose, w, closed, &support_stopped);
  if (closed.status == GraspStatus::force_closure || !support_stopped || !o.lift_off_support) return closed;
  Trial lifted = res;
  if (lift_off_support(scene, q, pose, o.max_retract, w, lifted) && lifted.status == GraspStatus::force_closure)
    return lifted;
  return closed;
}

// Rows of the per-candidate trials, contacts concatenated in candidate order.
GraspTrials assemble(const std::vector<Trial>& trials, int num_dofs) {
  const Eigen::Index g = static_cast<Eigen::Index>(trials.size());
  GraspTrials out;
  out.poses.resize(g, 16);
  out.joint_values.resize(g, num_dofs);
  out.approach_joint_values.resize(g, num_dofs);
  out.epsilon.resize(g);
  out.volume.resize(g);
  out.retract.resize(g);
  out.status.resize(g);
  out.contact_offsets.resize(g + 1);
  out.contact_offsets[0] = 0;
  for (Eigen::Index i = 0; i < g; ++i)
    out.contact_offsets[i + 1] = out.contact_offsets[i] + trials[i].contacts.rows();
  out.contact_points.resize(out.contact_offsets[g], 3);
  out.contact_normals.resize(out.contact_offsets[g], 3);
  for (Eigen::Index i = 0; i < g; ++i) {
    const Trial& t = trials[i];
    for (int r = 0; r < 4; ++r)
      for (int k = 0; k < 4; ++k) out.poses(i, 4 * r + k) = t.pose(r, k);
    out.joint_values.row(i) = t.dofs.transpose();
    out.approach_joint_values.row(i) = t.approach_dofs.transpose();
    out.epsilon[i] = t.epsilon;
    out.volume[i] = t.volume;
    out.retract[i] = t.retract;
    out.status[i] = static_cast<std::int8_t>(t.status);
    const Eigen::Index at = out.contact_offsets[i], n = t.contacts.rows();
    if (n) {
      out.contact_points.middleRows(at, n) = t.contacts;
      out.contact_normals.middleRows(at, n) = t.normals;
    }
  }
  return out;
}

}  // namespace

int resolved_patch_grid(const HandModel& hand, const GraspTrialOptions& options) {
  check(options);
  return detail::patch_grid_for(detail::jaw_dofs(hand, hand.collision(), options.retract_step), options);
}

GraspTrials try_grasps(const PreparedObject& object, const HandModel& hand, const Candidates& candidates,
                       const GraspTrialOptions& options) {
  check(options);
  detail::check_candidates(candidates);
  const detail::TrialScene scene = detail::make_trial_scene(object, hand, options);
  const size_t m = static_cast<size_t>(candidates.size());
  std::vector<Trial> trials(m);
  detail::parallel_chunks(
      m, options.threads,
      [&](size_t begin, size_t end) {
        detail::TrialWorkspace w = scene.workspace();
        for (size_t i = begin; i < end; ++i) trials[i] = run_trial(scene, candidates, static_cast<Eigen::Index>(i), w);
      },
      1);
  return assemble(trials, hand.num_dofs());
}

}  // namespace matgrasp
