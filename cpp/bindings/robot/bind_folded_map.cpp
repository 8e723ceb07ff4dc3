#include "../bindings.hpp"
#include "matgrasp/robot/folded_map.hpp"

using namespace matgrasp;

void expose_folded_map(py::module_& m) {
  m.def(
      "_folded_map_reachable",
      [](py::array_t<double, py::array::c_style | py::array::forcecast> poses, std::array<double, 2> axis_xy,
         std::array<double, 2> yaw_limits, std::array<double, 2> origin, double position_resolution,
         double orientation_resolution, std::array<std::int64_t, 5> shape,
         py::array_t<std::int32_t, py::array::c_style> table, py::array_t<std::uint64_t, py::array::c_style> sectors,
         bool neighbours) {
        if (poses.ndim() != 3 || poses.shape(1) != 4 || poses.shape(2) != 4)
          throw std::invalid_argument("poses: expected (N, 4, 4)");
        if (table.ndim() != 1 || sectors.ndim() != 1) throw std::invalid_argument("table, sectors: expected 1-D arrays");
        FoldedMapGrid g;
        g.axis_x = axis_xy[0], g.axis_y = axis_xy[1];
        g.yaw_lower = yaw_limits[0], g.yaw_upper = yaw_limits[1];
        g.origin_rho = origin[0], g.origin_z = origin[1];
        g.position_resolution = position_resolution;
        g.orientation_resolution = orientation_resolution;
        std::copy(shape.begin(), shape.end(), g.shape);
        const auto n = static_cast<std::size_t>(poses.shape(0));
        py::array_t<bool> out(static_cast<py::ssize_t>(n));
        const double* p = poses.data();
        const std::int32_t* t = table.data();
        const std::uint64_t* s = sectors.data();
        bool* o = out.mutable_data();
        const std::int64_t table_size = table.shape(0), rows = sectors.shape(0);
        {
          py::gil_scoped_release release;
          folded_map_reachable(g, p, n, t, table_size, s, rows, neighbours, o);
        }
        return out;
      },
      py::arg("poses"), py::arg("axis_xy"), py::arg("yaw_limits"), py::arg("origin"), py::arg("position_resolution"),
      py::arg("orientation_resolution"), py::arg("shape"), py::arg("table"), py::arg("sectors"), py::arg("neighbours"),
      "(N,) bool: FoldedReachabilityMap.is_reachable's lookup (matgrasp.robot.reachability_folded calls it)");
}
