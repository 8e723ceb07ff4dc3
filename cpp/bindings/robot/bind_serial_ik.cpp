#include <pybind11/functional.h>

#include <optional>

#include "../bindings.hpp"
#include "matgrasp/robot/serial_ik.hpp"

using namespace matgrasp;

namespace {

Eigen::Isometry3d isometry(const Eigen::Matrix4d& M, const char* name) {
  if (!M.allFinite() || (M.block<3, 3>(0, 0) * M.block<3, 3>(0, 0).transpose() - Eigen::Matrix3d::Identity())
                                .cwiseAbs().maxCoeff() > 1e-6)
    throw std::invalid_argument(std::string(name) + ": expected a finite rigid (4, 4) transform");
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = M.block<3, 3>(0, 0);
  T.translation() = M.block<3, 1>(0, 3);
  return T;
}

IKClock clock_named(const std::string& name) {
  if (name == "thread_cpu") return IKClock::thread_cpu;
  if (name == "monotonic") return IKClock::monotonic;
  throw std::invalid_argument("clock: expected 'thread_cpu' or 'monotonic', got '" + name + "'");
}

}  // namespace

void expose_serial_ik(py::module_& m) {
  py::class_<SerialChain>(m, "_SerialChain",
                          "A chain of revolute joints for the native IK (matgrasp.robot.ik.solve_ik builds one "
                          "from KinematicChain.serial_path; serial_ik.hpp)")
      .def(py::init([](py::array_t<double, py::array::c_style | py::array::forcecast> placements,
                       py::array_t<double, py::array::c_style | py::array::forcecast> axes,
                       const std::vector<int>& q_index, const Eigen::Matrix4d& tip, const Eigen::VectorXd& lower,
                       const Eigen::VectorXd& upper) {
             if (placements.ndim() != 3 || placements.shape(1) != 4 || placements.shape(2) != 4)
               throw std::invalid_argument("placements: expected (J, 4, 4)");
             if (axes.ndim() != 2 || axes.shape(1) != 3 || axes.shape(0) != placements.shape(0))
               throw std::invalid_argument("axes: expected (J, 3), one per placement");
             SerialChain c;
             const double* P = placements.data();
             const double* A = axes.data();
             for (py::ssize_t j = 0; j < placements.shape(0); ++j) {
               Eigen::Matrix4d M = Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(P + 16 * j);
               c.placements.push_back(isometry(M, "placements"));
               c.axes.emplace_back(A[3 * j], A[3 * j + 1], A[3 * j + 2]);
             }
             c.q_index = q_index;
             c.tip = isometry(tip, "tip");
             c.lower = lower, c.upper = upper;
             c.validate();
             return c;
           }),
           py::arg("placements"), py::arg("axes"), py::arg("q_index"), py::arg("tip"), py::arg("lower"),
           py::arg("upper"))
      .def_property_readonly("num_dofs", &SerialChain::num_dofs)
      .def(
          "fk",
          [](const SerialChain& c, const Eigen::VectorXd& q) {
            if (q.size() != c.num_dofs()) throw std::invalid_argument("q: expected one value per dof");
            Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, c.num_dofs());
            const Eigen::Isometry3d T = c.fk(q, &J);
            return py::make_tuple(Eigen::Matrix4d(T.matrix()), Eigen::MatrixXd(J));
          },
          py::arg("q"), "(pose (4, 4), Jacobian (6, dofs): linear rows first, world axes at the frame)")
      .def(
          "solve",
          [](const SerialChain& c, const Eigen::Matrix4d& target, const Eigen::VectorXd& q0, double position_tolerance,
             double orientation_tolerance, double timeout, int max_restarts, int iterations_per_start,
             double damping, double error_damping, const std::string& clock,
             const std::function<Eigen::MatrixXd()>& next_starts,
             const std::optional<std::function<bool(const Eigen::VectorXd&)>>& in_collision) {
            SerialIKOptions o;
            o.position_tolerance = position_tolerance, o.orientation_tolerance = orientation_tolerance;
            o.timeout = timeout, o.max_restarts = max_restarts, o.iterations_per_start = iterations_per_start;
            o.damping = damping, o.error_damping = error_damping, o.clock = clock_named(clock);
            // the GIL stays held: both callbacks are Python
            const SerialIKResult r = solve_serial_ik(c, isometry(target, "target"), q0, o, next_starts,
                                                      in_collision.value_or(std::function<bool(const Eigen::VectorXd&)>{}));
            return py::make_tuple(r.success, r.q, r.position_error, r.orientation_error, r.iterations, r.restarts,
                                  r.seconds, r.reason);
          },
          py::arg("target"), py::arg("q0"), py::arg("position_tolerance"), py::arg("orientation_tolerance"),
          py::arg("timeout"), py::arg("max_restarts"), py::arg("iterations_per_start"), py::arg("damping"),
          py::arg("error_damping"), py::arg("clock"), py::arg("next_starts"), py::arg("in_collision") = py::none(),
          "(success, q, position_error, orientation_error, iterations, restarts, seconds, reason): "
          "solve_ik's loop (serial_ik.hpp); next_starts() gives restarts' joints, (k, dofs) at a time; in_collision(q) "
          "may reject a solution");
}
