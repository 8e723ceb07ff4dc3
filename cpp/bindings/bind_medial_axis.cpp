#include "bindings.hpp"
#include "matgrasp/medial_axis.hpp"

using namespace matgrasp;

void bind_medial_axis(py::module_& m) {
  py::class_<MedialAxisOptions>(m, "MedialAxisOptions")
      .def(py::init<>())
      .def_readwrite("samples", &MedialAxisOptions::samples)
      .def_readwrite("seed", &MedialAxisOptions::seed)
      .def_readwrite("smooth", &MedialAxisOptions::smooth)
      .def_readwrite("crease_angle", &MedialAxisOptions::crease_angle)
      .def_readwrite("touch_tolerance", &MedialAxisOptions::touch_tolerance)
      .def_readwrite("protrusion_tolerance", &MedialAxisOptions::protrusion_tolerance)
      .def_readwrite("tangency_tolerance", &MedialAxisOptions::tangency_tolerance)
      .def_readwrite("thin_radius", &MedialAxisOptions::thin_radius)
      .def_readwrite("check_all", &MedialAxisOptions::check_all)
      .def_readwrite("pole_candidates", &MedialAxisOptions::pole_candidates)
      .def_readwrite("exact_fallback", &MedialAxisOptions::exact_fallback)
      .def_readwrite("threads", &MedialAxisOptions::threads);

  py::class_<MedialAxisStats>(m, "MedialAxisStats")
      .def_readonly("samples", &MedialAxisStats::samples)
      .def_readonly("poles", &MedialAxisStats::poles)
      .def_readonly("rejected_outside", &MedialAxisStats::rejected_outside)
      .def_readonly("rejected_protruding", &MedialAxisStats::rejected_protruding)
      .def_readonly("protrusion_checked", &MedialAxisStats::protrusion_checked)
      .def_readonly("exact_fallbacks", &MedialAxisStats::exact_fallbacks)
      .def_readonly("seconds_sampling", &MedialAxisStats::seconds_sampling)
      .def_readonly("seconds_delaunay", &MedialAxisStats::seconds_delaunay)
      .def_readonly("seconds_poles", &MedialAxisStats::seconds_poles)
      .def_readonly("seconds_filter", &MedialAxisStats::seconds_filter);

  py::class_<MedialAxis>(m, "MedialAxis", "Medial spheres of a solid (paper Sec. II-D).")
      .def_readonly("centers", &MedialAxis::centers, "(N, 3) float64 sphere centres, metres")
      .def_readonly("radii", &MedialAxis::radii, "(N,) float64 radii, metres")
      .def_readonly("object_angles", &MedialAxis::object_angles, "(N,) float64 object angles, radians")
      .def_readonly("touching_offsets", &MedialAxis::touching_offsets,
                    "(N + 1,) int32; sphere i touches samples touching_indices[off[i]:off[i+1]]")
      .def_readonly("touching_indices", &MedialAxis::touching_indices, "int32 indices into samples")
      .def_readonly("samples", &MedialAxis::samples)
      .def_readonly("diagonal", &MedialAxis::diagonal, "bounding-box diagonal of the mesh, metres")
      .def_readonly("stats", &MedialAxis::stats)
      .def("__len__", &MedialAxis::size);

  m.def("_medial_axis", &medial_axis, py::arg("mesh"), py::arg("options"),
        py::call_guard<py::gil_scoped_release>());
}
