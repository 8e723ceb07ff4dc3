#include "../bindings.hpp"
#include "matgrasp/geometry/prepared_object.hpp"

using namespace matgrasp;

void expose_prepared_object(py::module_& m) {
  py::class_<PreparedObject>(m, "PreparedObject",
                             "A closed mesh prepared once for the medial axis and the grasp trials: inside "
                             "and closest-point queries, collision BVH (built on first use), volume centroid.")
      .def(py::init<TriangleMesh>(), py::arg("mesh"), py::call_guard<py::gil_scoped_release>())
      .def_property_readonly("mesh", &PreparedObject::mesh)
      .def_property_readonly("report", &PreparedObject::report)
      .def_property_readonly("centroid", &PreparedObject::centroid, "(3,) volume centroid, metres")
      .def_property_readonly("max_radius", &PreparedObject::max_radius, "largest centroid-to-vertex distance, metres")
      .def_property_readonly("diagonal", &PreparedObject::diagonal, "bounding-box diagonal, metres")
      .def("__repr__", [](const PreparedObject& o) {
        return "<PreparedObject " + o.mesh().source + ": " + std::to_string(o.mesh().faces.rows()) + " faces, " +
               bind::fixed(100 * o.diagonal(), 1) + " cm diagonal>";
      });
}
