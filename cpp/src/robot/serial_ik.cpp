#include "matgrasp/robot/serial_ik.hpp"

#include <Eigen/LU>

#include <cmath>
#include <ctime>
#include <limits>
#include <stdexcept>

namespace matgrasp {

void SerialChain::validate() const {
  const std::size_t J = placements.size();
  if (axes.size() != J || q_index.size() != J)
    throw std::invalid_argument("SerialChain: placements, axes and q_index must have one entry per joint");
  if (lower.size() != upper.size()) throw std::invalid_argument("SerialChain: lower and upper limits differ in size");
  for (Eigen::Index i = 0; i < lower.size(); ++i)
    if (!std::isfinite(lower[i]) || !std::isfinite(upper[i]) || lower[i] > upper[i])
      throw std::invalid_argument("SerialChain: joint limits must be finite with lower <= upper");
  for (std::size_t j = 0; j < J; ++j) {
    if (!(std::abs(axes[j].norm() - 1.0) < 1e-9)) throw std::invalid_argument("SerialChain: joint axes must be unit vectors");
    if (q_index[j] < 0 || q_index[j] >= lower.size()) throw std::invalid_argument("SerialChain: q index out of range");
    if (!placements[j].matrix().allFinite()) throw std::invalid_argument("SerialChain: placements must be finite");
  }
  if (!tip.matrix().allFinite()) throw std::invalid_argument("SerialChain: tip must be finite");
}

Eigen::Isometry3d SerialChain::fk(const Eigen::VectorXd& q, Eigen::Matrix<double, 6, Eigen::Dynamic>* J) const {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  const std::size_t n = placements.size();
  // world axis and origin of each joint, for the Jacobian
  Eigen::Matrix<double, 3, Eigen::Dynamic> z(3, static_cast<Eigen::Index>(n)), o(3, static_cast<Eigen::Index>(n));
  for (std::size_t j = 0; j < n; ++j) {
    p += R * placements[j].translation();
    R = R * placements[j].linear();
    z.col(static_cast<Eigen::Index>(j)) = R * axes[j];
    o.col(static_cast<Eigen::Index>(j)) = p;
    R = R * Eigen::AngleAxisd(q[q_index[j]], axes[j]).toRotationMatrix();
  }
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R * tip.linear();
  T.translation() = p + R * tip.translation();
  if (J) {
    J->setZero(6, num_dofs());
    for (std::size_t j = 0; j < n; ++j) {
      const Eigen::Index c = q_index[j];
      const Eigen::Vector3d zj = z.col(static_cast<Eigen::Index>(j));
      J->block<3, 1>(0, c) += zj.cross(T.translation() - o.col(static_cast<Eigen::Index>(j)));
      J->block<3, 1>(3, c) += zj;
    }
  }
  return T;
}

Eigen::Vector3d log3(const Eigen::Matrix3d& R) {
  // via the quaternion (Eigen's AngleAxis does: atan2 of the vector part's norm), which keeps
  // the axis near pi where R's antisymmetric part vanishes
  const Eigen::AngleAxisd aa{Eigen::Quaterniond(R)};
  double angle = aa.angle();
  Eigen::Vector3d axis = aa.axis();
  if (angle > M_PI) angle -= 2.0 * M_PI;  // the shorter way round: |angle| <= pi
  return angle * axis;
}

namespace {

double now(IKClock clock) {
  timespec ts{};
  clock_gettime(clock == IKClock::thread_cpu ? CLOCK_THREAD_CPUTIME_ID : CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// One damped step dq = J^T (J J^T + lam I)^-1 e with the joint-limit active set (up to three
// solves: a joint at its limit that the step pushes further is taken out of J), then clipped:
// Python's _limited_step.
Eigen::VectorXd limited_step(const Eigen::VectorXd& q, Eigen::Matrix<double, 6, Eigen::Dynamic> J,
                             const Eigen::Matrix<double, 6, 1>& e, double lam, const Eigen::VectorXd& lo,
                             const Eigen::VectorXd& hi) {
  Eigen::VectorXd qn = q;
  for (int pass = 0; pass < 3; ++pass) {
    Eigen::Matrix<double, 6, 6> A = J * J.transpose();
    A.diagonal().array() += lam;
    qn = q + J.transpose() * A.partialPivLu().solve(e);
    bool blocked = false;
    for (Eigen::Index i = 0; i < q.size(); ++i) {
      if ((qn[i] < lo[i] && q[i] <= lo[i] + 1e-12) || (qn[i] > hi[i] && q[i] >= hi[i] - 1e-12)) {
        J.col(i).setZero();
        blocked = true;
      }
    }
    if (!blocked) break;
  }
  return qn.cwiseMax(lo).cwiseMin(hi);
}

}  // namespace

SerialIKResult solve_serial_ik(const SerialChain& chain, const Eigen::Isometry3d& target, const Eigen::VectorXd& q0,
                               const SerialIKOptions& o, const std::function<Eigen::MatrixXd()>& next_starts,
                               const std::function<bool(const Eigen::VectorXd&)>& in_collision) {
  const Eigen::VectorXd& lo = chain.lower;
  const Eigen::VectorXd& hi = chain.upper;
  if (q0.size() != chain.num_dofs()) throw std::invalid_argument("solve_serial_ik: q0 has the wrong size");
  Eigen::VectorXd q = q0.cwiseMax(lo).cwiseMin(hi);
  const Eigen::Matrix3d Rt = target.linear();
  const Eigen::Vector3d pt = target.translation();
  const double start = now(o.clock), deadline = start + o.timeout;
  SerialIKResult best;
  double best_err = std::numeric_limits<double>::infinity();
  best.q = q;
  best.position_error = best.orientation_error = std::numeric_limits<double>::infinity();
  int iterations = 0, n_restarts = 0;
  std::string reason = "not_converged";
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, chain.num_dofs());
  Eigen::Matrix<double, 6, 1> e;
  Eigen::MatrixXd starts;
  Eigen::Index next = 0;
  for (;;) {
    double prev = std::numeric_limits<double>::infinity();
    for (int step = 0; step < o.iterations_per_start; ++step) {
      const Eigen::Isometry3d T = chain.fk(q, &J);
      e.head<3>() = pt - T.translation();
      e.tail<3>() = log3(Rt * T.linear().transpose());
      const double ep = e.head<3>().norm(), eo = e.tail<3>().norm();
      const double err = 0.5 * e.squaredNorm();
      if (err < best_err) {
        best_err = err;
        best.q = q;
        best.position_error = ep, best.orientation_error = eo;
      }
      if (ep <= o.position_tolerance && eo <= o.orientation_tolerance) {
        if (!in_collision || !in_collision(q)) {
          SerialIKResult ok;
          ok.success = true, ok.q = q, ok.position_error = ep, ok.orientation_error = eo;
          ok.iterations = iterations, ok.restarts = n_restarts, ok.seconds = now(o.clock) - start;
          return ok;
        }
        reason = "collision";  // a solution, but in collision: try other starts
        break;
      }
      if (step > 5 && err > 0.99 * prev) break;  // stalled: no progress worth waiting for
      prev = err;
      q = limited_step(q, J, e, o.error_damping * err + o.damping, lo, hi);
      ++iterations;
      // the thread's CPU clock is a system call (~0.6 us, a third of a step): read it every
      // fourth step, overshooting the budget by at most three steps (a few us)
      if (iterations % 4 == 0 && now(o.clock) >= deadline) break;
    }
    if (n_restarts >= o.max_restarts || now(o.clock) >= deadline) break;
    ++n_restarts;
    if (next == starts.rows()) {
      starts = next_starts();
      next = 0;
      if (starts.rows() < 1 || starts.cols() != chain.num_dofs())
        throw std::invalid_argument("solve_serial_ik: next_starts() must give (k >= 1, dofs) joint values");
    }
    q = starts.row(next++).transpose();
  }
  best.success = false;
  best.iterations = iterations, best.restarts = n_restarts, best.seconds = now(o.clock) - start;
  best.reason = reason;
  return best;
}

}  // namespace matgrasp
