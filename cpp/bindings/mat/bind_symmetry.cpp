#include "../bindings.hpp"
#include "matgrasp/mat/symmetry.hpp"

using namespace matgrasp;

void expose_symmetry(py::module_& m) {
  py::enum_<SymmetryClass>(m, "SymmetryClass", "Class of a medial sphere's neighbourhood (paper Sec. II-D).")
      .value("filtered", SymmetryClass::filtered, "did not pass the sphere filters")
      .value("too_few", SymmetryClass::too_few, "fewer than min_neighbours filtered spheres within r_N")
      .value("axis", SymmetryClass::axis, "rho_N <= axis_threshold: a local symmetry axis")
      .value("plane_rim", SymmetryClass::plane_rim, "between the thresholds: the rim of a symmetry plane")
      .value("plane_inside", SymmetryClass::plane_inside, "rho_N > plane_threshold: inside a plane, no candidate")
      .value("point", SymmetryClass::point,
             "the neighbourhood spreads less than point_spread r_N: the medial axis is a point, the object a ball "
             "there; approached from every side (beyond the paper)");

  py::class_<SphereFilterOptions>(m, "SphereFilterOptions")
      .def(py::init<>())
      .def_readwrite("min_object_angle", &SphereFilterOptions::min_object_angle, "radians")
      .def_readwrite("k", &SphereFilterOptions::k, "k in r >= k r_max")
      .def_readwrite("max_diameter", &SphereFilterOptions::max_diameter, "metres, 0 = off");
  py::class_<LocalSymmetryOptions>(m, "LocalSymmetryOptions")
      .def(py::init<>())
      .def_readwrite("filter", &LocalSymmetryOptions::filter)
      .def_readwrite("r_n", &LocalSymmetryOptions::r_n, "neighbourhood radius, metres")
      .def_readwrite("axis_threshold", &LocalSymmetryOptions::axis_threshold)
      .def_readwrite("plane_threshold", &LocalSymmetryOptions::plane_threshold)
      .def_readwrite("point_spread", &LocalSymmetryOptions::point_spread,
                     "a neighbourhood spreading less than this fraction of r_N is a point (a ball); 0 = off")
      .def_readwrite("min_neighbours", &LocalSymmetryOptions::min_neighbours)
      .def_readwrite("threads", &LocalSymmetryOptions::threads);
  m.def("_check", py::overload_cast<const SphereFilterOptions&>(&check), py::arg("options"));
  m.def("_check", py::overload_cast<const LocalSymmetryOptions&>(&check), py::arg("options"));

  py::class_<LocalSymmetry>(m, "LocalSymmetry", "Per-sphere local symmetry of a medial axis.")
      .def_readonly("options", &LocalSymmetry::options, "the LocalSymmetryOptions it was computed with")
      .def_property_readonly("r_n", [](const LocalSymmetry& s) { return s.options.r_n; }, "metres")
      .def_property_readonly("k", [](const LocalSymmetry& s) { return s.options.filter.k; })
      .def_readonly("passed", &LocalSymmetry::passed, "(N,) bool: passed the sphere filters")
      .def_readonly("class_codes", &LocalSymmetry::classes, "(N,) int8 SymmetryClass values")
      .def_property_readonly("classes", [](const LocalSymmetry& s) {
             return bind::names_of(s.classes, [](std::int8_t c) { return to_string(static_cast<SymmetryClass>(c)); });
           }, "(N,) class names (SymmetryClass)")
      .def_readonly("rho", &LocalSymmetry::rho, "(N,) lambda2 / lambda1, NaN where not computed")
      .def_readonly("e1", &LocalSymmetry::e1, "(N, 3) first principal direction")
      .def_readonly("e2", &LocalSymmetry::e2, "(N, 3) second principal direction")
      .def_readonly("e3", &LocalSymmetry::e3, "(N, 3) third principal direction")
      .def_readonly("centroids", &LocalSymmetry::centroids, "(N, 3) neighbourhood centres of gravity, metres")
      .def_readonly("neighbours", &LocalSymmetry::neighbours, "(N,) filtered spheres within r_N")
      .def_readonly("r_max", &LocalSymmetry::r_max, "largest sphere radius, metres")
      .def("__len__", [](const LocalSymmetry& s) { return s.classes.size(); })
      .def("__repr__", [](const LocalSymmetry& s) {
        int count[5] = {0, 0, 0, 0, 0};
        for (Eigen::Index i = 0; i < s.classes.size(); ++i) ++count[s.classes[i]];
        return "<LocalSymmetry " + std::to_string(s.classes.size()) + " spheres (r_N " +
               bind::fixed(s.options.r_n, 3) + " m, k " + bind::fixed(s.options.filter.k, 2) +
               "): " + std::to_string(count[2]) + " axis, " + std::to_string(count[3]) + " plane rim, " +
               std::to_string(count[4]) + " plane inside, " + std::to_string(count[1]) + " too few, " +
               std::to_string(count[0]) + " filtered>";
      });
  m.def("_local_symmetry", &local_symmetry, py::arg("medial_axis"), py::arg("options"),
        py::call_guard<py::gil_scoped_release>());
}
