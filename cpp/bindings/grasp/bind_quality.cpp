#include "../bindings.hpp"
#include "matgrasp/grasp/quality.hpp"

using namespace matgrasp;

void expose_quality(py::module_& m) {
  py::enum_<EpsilonMethod>(m, "EpsilonMethod")
      .value("hull", EpsilonMethod::Hull, "full qhull hull: epsilon and volume")
      .value("expanding", EpsilonMethod::Expanding, "expanding polytope: epsilon only, faster");

  py::class_<QualityOptions>(m, "QualityOptions")
      .def(py::init<>())
      .def_readwrite("mu", &QualityOptions::mu, "Coulomb friction coefficient, >= 0")
      .def_readwrite("cone_edges", &QualityOptions::cone_edges, "edges of the linearised cone, >= 3")
      .def_readwrite("torsional_friction", &QualityOptions::torsional_friction,
                     "soft-finger contacts: moment about the normal up to this times the normal force, metres; 0 = point contacts")
      .def_readwrite("center", &QualityOptions::center,
                     "(3,) torque reference point, metres; None = centroid of the contacts")
      .def_readwrite("torque_scale", &QualityOptions::torque_scale,
                     "lambda, 1/metres; None = 1 / largest distance from center to a contact")
      .def_readwrite("method", &QualityOptions::method);
  m.def("_check", py::overload_cast<const QualityOptions&>(&check), py::arg("options"));

  py::class_<QualityResult>(m, "QualityResult", "Epsilon and volume of a grasp wrench space.")
      .def_readonly("epsilon", &QualityResult::epsilon,
                    "distance from the origin to the nearest GWS facet; 0 if not force closure")
      .def_readonly("volume", &QualityResult::volume, "6-D volume of the GWS; NaN if not computed")
      .def_readonly("force_closure", &QualityResult::force_closure)
      .def_readonly("num_wrenches", &QualityResult::num_wrenches)
      .def("__repr__", [](const QualityResult& r) {
        return "<QualityResult epsilon=" + bind::fixed(r.epsilon, 6) + " volume=" + std::to_string(r.volume) +
               " force_closure=" + (r.force_closure ? "True" : "False") +
               " num_wrenches=" + std::to_string(r.num_wrenches) + ">";
      });

  m.def("_contact_wrenches", &contact_wrenches, py::arg("points"), py::arg("normals"),
        py::arg("options"),
        "(N*m, 6) float64 edge wrenches [f; lambda (p - c) x f] of (N, 3) contacts and inward "
        "normals; rows i*m .. i*m+m-1 belong to contact i",
        py::call_guard<py::gil_scoped_release>());
  m.def("_epsilon_from_wrenches", &epsilon_from_wrenches, py::arg("wrenches"), py::arg("method"),
        "QualityResult of (K, 6) float64 wrenches", py::call_guard<py::gil_scoped_release>());
  m.def("_grasp_quality", &grasp_quality, py::arg("points"), py::arg("normals"), py::arg("options"),
        "QualityResult of (N, 3) contact points (metres) and inward normals",
        py::call_guard<py::gil_scoped_release>());
}
