// Closing the fingers: every DoF in turn, a coarse step then bisection to first touch.
#include <algorithm>
#include <cmath>
#include <vector>

#include <fcl/narrowphase/collision.h>

#include "grasp/trial_scene.hpp"

namespace matgrasp::detail {

namespace {

// Whether a shape DoF k moves touches another shape of the hand (with self_collision).
bool self_blocked(const TrialScene& scene, int k, const LinkPoses& links, TrialWorkspace& w) {
  if (!scene.options.self_collision) return false;
  // Relative poses only: the hand frame will do.
  std::vector<char> placed(scene.setup.shapes.size(), 0);
  auto place = [&](int s) {
    if (placed[s]) return;
    w.hand[s]->setTransform(links[scene.setup.shapes[s].link] * scene.setup.shapes[s].local);
    w.hand[s]->computeAABB();
    placed[s] = 1;
  };
  for (const auto& [a, b] : scene.setup.dof_pairs[k]) {
    place(a);
    place(b);
    if (!w.hand[a]->getAABB().overlap(w.hand[b]->getAABB())) continue;
    fcl::CollisionRequestd req;
    fcl::CollisionResultd out;
    if (fcl::collide(w.hand[a].get(), w.hand[b].get(), req, out) > 0) return true;
  }
  return false;
}

// Whether closing DoF k is blocked at these link poses: one of its shapes touches the object
// (or crosses the support, with_support) or (self_collision) another shape of the hand.
bool blocked(const TrialScene& scene, int k, const LinkPoses& links, const Eigen::Isometry3d& pose,
             TrialWorkspace& w, bool with_support) {
  const auto& ids = scene.setup.dof_shapes[k];
  if (with_support ? scene.collides(ids, links, pose, w) : scene.collides_object(ids, links, pose, w)) return true;
  return self_blocked(scene, k, links, w);
}

// Whether shape s crosses the support plane.
bool crosses(const TrialScene& scene, int s, const LinkPoses& links, const Eigen::Isometry3d& pose) {
  return scene.support_clearance({s}, links, pose) < 0;
}

}  // namespace

bool curl_off_support(const TrialScene& scene, Vector& q, const Eigen::Isometry3d& pose, TrialWorkspace& w) {
  const HandCollision& setup = scene.setup;
  const int nd = static_cast<int>(q.size());
  std::vector<bool> spent(nd, false);
  for (int k = 0; k < nd; ++k)
    spent[k] = setup.closed[k] == q[k] || setup.dof_shapes[k].empty() || !(setup.lever[k] > 0);
  LinkPoses links = scene.hand.link_poses(q);
  for (;;) {
    int shape = -1;
    for (int s : setup.all_shapes)
      if (crosses(scene, s, links, pose)) {
        shape = s;
        break;
      }
    if (shape < 0) return true;
    // The most distal DoF still free that moves this shape.
    int k = -1;
    for (int j = 0; j < nd; ++j) {
      if (spent[j]) continue;
      const auto& ids = setup.dof_shapes[j];
      if (std::find(ids.begin(), ids.end(), shape) == ids.end()) continue;
      if (k < 0 || ids.size() < setup.dof_shapes[k].size()) k = j;
    }
    if (k < 0) return false;
    const double target = setup.closed[k];
    const double step = scene.options.retract_step / setup.lever[k];
    const double dir = target > q[k] ? 1.0 : -1.0;
    while (true) {
      Vector trial = q;
      trial[k] = dir > 0 ? std::min(target, q[k] + step) : std::max(target, q[k] - step);
      const LinkPoses moved = scene.hand.link_poses(trial);
      if (scene.collides_object(setup.dof_shapes[k], moved, pose, w)) {
        spent[k] = true;  // it would touch the object: it stays where it was
        break;
      }
      q = trial;
      links = moved;
      if (!crosses(scene, shape, links, pose)) break;
      if (q[k] == target) {
        spent[k] = true;
        break;
      }
    }
  }
}

// Every DoF steps from open toward closed in turn (interleaved, one step each per round) and
// stops, bisected to gap_tolerance, when a shape it moves touches the object (or another
// link, with self_collision). DoFs are
// independent: a finger whose proximal link is blocked keeps closing its distal joint.
void close_fingers(const TrialScene& scene, Vector& q, const Eigen::Isometry3d& pose, TrialWorkspace& w,
                   bool with_support, double* lowest, bool* support_stopped) {
  auto track = [&] {
    if (lowest) *lowest = std::min(*lowest, scene.support_clearance(scene.setup.all_shapes, scene.hand.link_poses(q), pose));
  };
  track();
  const int nd = static_cast<int>(q.size());
  std::vector<bool> active(nd);
  for (int k = 0; k < nd; ++k)
    active[k] = scene.setup.closed[k] != q[k] && !scene.setup.dof_shapes[k].empty() && scene.setup.lever[k] > 0;
  bool any = true;
  while (any) {
    any = false;
    for (int k = 0; k < nd; ++k) {
      if (!active[k]) continue;
      const double target = scene.setup.closed[k];
      const double step = scene.options.retract_step / scene.setup.lever[k];
      const double dir = target > q[k] ? 1.0 : -1.0;
      const double next = dir > 0 ? std::min(target, q[k] + step) : std::max(target, q[k] - step);
      Vector trial = q;
      trial[k] = next;
      if (blocked(scene, k, scene.hand.link_poses(trial), pose, w, with_support)) {
        double lo = q[k], hi = next;  // lo free, hi collides
        while (std::abs(hi - lo) * scene.setup.lever[k] > scene.options.gap_tolerance) {
          trial[k] = 0.5 * (lo + hi);
          (blocked(scene, k, scene.hand.link_poses(trial), pose, w, with_support) ? hi : lo) = trial[k];
        }
        q[k] = lo;
        active[k] = false;
        if (support_stopped && with_support) {
          trial[k] = hi;
          if (scene.support_clearance(scene.setup.dof_shapes[k], scene.hand.link_poses(trial), pose) < 0)
            *support_stopped = true;
        }
      } else {
        q[k] = next;
        active[k] = next != target;
      }
      track();
      any = any || active[k];
    }
  }
}

void centre_on_object(const TrialScene& scene, Vector& q, Eigen::Isometry3d& pose, TrialWorkspace& w) {
  const HandCollision& setup = scene.setup;
  const double tol = scene.options.gap_tolerance;
  for (int k = 0; k < static_cast<int>(q.size()); ++k) {
    if (!scene.closes_jaws[k] || q[k] == setup.closed[k]) continue;
    const double target = setup.closed[k];
    const double step = scene.options.retract_step / setup.lever[k];
    const double dir = target > q[k] ? 1.0 : -1.0;
    auto toward = [&](double from) { return dir > 0 ? std::min(target, from + step) : std::max(target, from - step); };
    auto posture = [&](double v) {
      Vector t = q;
      t[k] = v;
      return t;
    };
    // The jaw that stopped the DoF: a shape of it that one more step drives into the object.
    const LinkPoses ahead = scene.hand.link_poses(posture(toward(q[k])));
    int anchor = -1;
    for (int s : setup.dof_shapes[k])
      if (scene.collides_object({s}, ahead, pose, w)) {
        anchor = s;
        break;
      }
    if (anchor < 0) continue;  // stopped by its limit, the support or the hand itself
    const HandFclShape& jaw = setup.shapes[anchor];
    const Vec3 start = scene.hand.link_poses(q)[jaw.link] * jaw.local * jaw.inner;
    // The hand at DoF value v, moved (in its own frame) so the anchor jaw stays put.
    auto centred = [&](double v, LinkPoses& links) {
      links = scene.hand.link_poses(posture(v));
      Eigen::Isometry3d t = pose;
      t.translate(start - links[jaw.link] * jaw.local * jaw.inner);
      return t;
    };
    auto blocked_at = [&](double v) {
      LinkPoses links;
      const Eigen::Isometry3d t = centred(v, links);
      return scene.collides(setup.all_shapes, links, t, w) || self_blocked(scene, k, links, w);
    };
    double lo = q[k], hi = q[k];
    bool hit = false;
    while (lo != target) {
      hi = toward(lo);
      if (blocked_at(hi)) {
        hit = true;
        break;
      }
      lo = hi;
    }
    if (!hit) continue;  // the other jaw closed on nothing: the object is not between the jaws
    while (std::abs(hi - lo) * setup.lever[k] > tol) {
      const double mid = 0.5 * (lo + hi);
      (blocked_at(mid) ? hi : lo) = mid;
    }
    LinkPoses links;
    pose = centred(lo, links);
    q[k] = lo;
  }
}

}  // namespace matgrasp::detail
