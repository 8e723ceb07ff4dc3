#include "../bindings.hpp"
#include "matgrasp/geometry/sphere_grid.hpp"

using namespace matgrasp;

void expose_sphere_grid(py::module_& m) {
  py::class_<SphereGrid>(m, "SphereGrid", "Uniform 3D grid over points for radius queries.")
      .def(py::init<const Points&, double>(), py::arg("points"), py::arg("cell_size"),
           "points: (N, 3) float64 metres; cell_size: metres, about the typical query radius")
      .def("within", py::overload_cast<const Vec3&, double>(&SphereGrid::within, py::const_),
           py::arg("point"), py::arg("radius"), "sorted indices of points within radius of point")
      .def("nearest", &SphereGrid::nearest, py::arg("point"), py::arg("max_radius"),
           "index of the nearest point within max_radius, or -1")
      .def_property_readonly("cell_size", &SphereGrid::cell_size)
      .def_property_readonly("occupied_cells", &SphereGrid::occupied_cells)
      .def("__len__", &SphereGrid::size)
      .def("__repr__", [](const SphereGrid& g) {
        return "<SphereGrid " + std::to_string(g.size()) + " points, " + std::to_string(g.occupied_cells()) +
               " cells of " + bind::fixed(1000 * g.cell_size(), 1) + " mm>";
      });
}
