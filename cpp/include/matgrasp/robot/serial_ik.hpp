// Inverse kinematics of a serial chain of revolute joints: the step of matgrasp.robot.ik.solve_ik
// (Levenberg-Marquardt with Sugihara's damping, a joint-limit active set, random restarts; the
// module docstring there has the method and its sources), with the forward kinematics and the
// Jacobian written out for a chain read from the robot's Pinocchio model (KinematicChain.serial_path).
//
// Why in C++: grasp selection's IK is most of its time, and most of that is grasps that fail
// after every restart (cProfile of select_for_execution on the bundled bottle: 4.9 s of 8.2 s in
// 1,109 solves, 37,491 steps at ~85 us each, nearly all of it Python and numpy overhead around
// Pinocchio's calls on a 10-joint chain). Here a step costs about a microsecond.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <functional>
#include <string>
#include <vector>

namespace matgrasp {

struct SerialChain {
  // per joint, root to tip: its placement in the parent joint's frame, its unit axis in its
  // own frame, and its index in q
  std::vector<Eigen::Isometry3d> placements;
  std::vector<Eigen::Vector3d> axes;
  std::vector<int> q_index;
  Eigen::Isometry3d tip = Eigen::Isometry3d::Identity();  // the frame in the last joint's frame
  Eigen::VectorXd lower, upper;                            // joint limits (rad), one per q

  // Throws std::invalid_argument when the sizes disagree, an axis is not a unit vector, a
  // q index is out of range or a limit is not finite or lower > upper.
  void validate() const;
  int num_dofs() const { return static_cast<int>(lower.size()); }

  // The frame's pose for joint values q; with J non-null also the 6 x dofs Jacobian (linear
  // rows first, world axes at the frame's origin: Pinocchio's LOCAL_WORLD_ALIGNED).
  Eigen::Isometry3d fk(const Eigen::VectorXd& q, Eigen::Matrix<double, 6, Eigen::Dynamic>* J = nullptr) const;
};

enum class IKClock { thread_cpu, monotonic };

struct SerialIKOptions {
  double position_tolerance = 1e-5, orientation_tolerance = 1e-5;
  double timeout = 0.005;  // s, measured by `clock`
  int max_restarts = 1000;
  int iterations_per_start = 40;
  double damping = 1e-6, error_damping = 0.1;
  IKClock clock = IKClock::thread_cpu;
};

struct SerialIKResult {
  bool success = false;
  Eigen::VectorXd q;
  double position_error = 0, orientation_error = 0;
  int iterations = 0, restarts = 0;
  double seconds = 0;
  std::string reason;  // "" on success, "collision" or "not_converged"
};

// Solve the chain's frame to `target` from q0 (clipped to the limits), then from restarts,
// until the tolerances are met (and in_collision, where given, says no), max_restarts
// restarts are spent or the budget is. next_starts() gives the restarts' joint values, a
// (k >= 1, dofs) block at a time, asked for only when a restart needs one (from Python one
// call per block: a call per restart cost more than the solve). The same loop, tests and step
// as the Python solve_ik, so given the same starts the two agree up to rounding.
SerialIKResult solve_serial_ik(const SerialChain& chain, const Eigen::Isometry3d& target, const Eigen::VectorXd& q0,
                               const SerialIKOptions& options,
                               const std::function<Eigen::MatrixXd()>& next_starts,
                               const std::function<bool(const Eigen::VectorXd&)>& in_collision = {});

// The rotation vector of R (the inverse of Rodrigues' formula), accurate near 0 and pi.
Eigen::Vector3d log3(const Eigen::Matrix3d& R);

}  // namespace matgrasp
