// Closing the fingers: every DoF in turn, a coarse step then bisection to first touch.
#include <cmath>
#include <vector>

#include <fcl/narrowphase/collision.h>

#include "grasp/trial_scene.hpp"

namespace matgrasp::detail {

namespace {

// Whether closing DoF k is blocked at these link poses: one of its shapes touches the object
// or (self_collision) another shape of the hand.
bool blocked(const TrialScene& scene, int k, const LinkPoses& links, const Eigen::Isometry3d& pose,
             TrialWorkspace& w) {
  if (scene.collides(scene.setup.dof_shapes[k], links, pose, w)) return true;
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

}  // namespace

// Every DoF steps from open toward closed in turn (interleaved, one step each per round) and
// stops, bisected to gap_tolerance, when a shape it moves touches the object (or another
// link, with self_collision). DoFs are
// independent: a finger whose proximal link is blocked keeps closing its distal joint.
void close_fingers(const TrialScene& scene, Vector& q, const Eigen::Isometry3d& pose, TrialWorkspace& w) {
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
      if (blocked(scene, k, scene.hand.link_poses(trial), pose, w)) {
        double lo = q[k], hi = next;  // lo free, hi collides
        while (std::abs(hi - lo) * scene.setup.lever[k] > scene.options.gap_tolerance) {
          trial[k] = 0.5 * (lo + hi);
          (blocked(scene, k, scene.hand.link_poses(trial), pose, w) ? hi : lo) = trial[k];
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

}  // namespace matgrasp::detail
