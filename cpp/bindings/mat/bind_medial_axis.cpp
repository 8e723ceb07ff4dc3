#include "../bindings.hpp"
#include "matgrasp/mat/medial_axis.hpp"

using namespace matgrasp;

void expose_medial_axis(py::module_& m) {
  py::class_<MedialAxisOptions>(m, "MedialAxisOptions")
      .def(py::init<>())
      .def_readwrite("samples", &MedialAxisOptions::samples, "surface samples, 8 .. MAX_SAMPLES")
      .def_readwrite("sampling", &MedialAxisOptions::sampling, "SamplingOptions: seed, smooth, crease_angle")
      .def_readwrite("touch_tolerance", &MedialAxisOptions::touch_tolerance)
      .def_readwrite("protrusion_tolerance", &MedialAxisOptions::protrusion_tolerance)
      .def_readwrite("tangency_tolerance", &MedialAxisOptions::tangency_tolerance, "radians")
      .def_readwrite("thin_radius", &MedialAxisOptions::thin_radius, "sample spacings")
      .def_readwrite("check_all", &MedialAxisOptions::check_all)
      .def_readwrite("pole_candidates", &MedialAxisOptions::pole_candidates)
      .def_readwrite("exact_fallback", &MedialAxisOptions::exact_fallback)
      .def_readwrite("threads", &MedialAxisOptions::threads);
  m.def("_check", py::overload_cast<const MedialAxisOptions&>(&check), py::arg("options"));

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
      .def_readonly("seconds_filter", &MedialAxisStats::seconds_filter)
      .def("__repr__", [](const MedialAxisStats& s) {
        return "<MedialAxisStats " + std::to_string(s.samples) + " samples, " + std::to_string(s.poles) +
               " poles judged, " + std::to_string(s.rejected_outside + s.rejected_protruding) + " rejected, " +
               std::to_string(s.exact_fallbacks) + " exact fallbacks>";
      });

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
      .def("touching_points", [](const MedialAxis& ma, Eigen::Index i) {
             if (i < 0 || i >= ma.size())
               throw py::index_error("touching_points: sphere " + std::to_string(i) + " of " + std::to_string(ma.size()));
             const auto a = ma.touching_offsets[i], b = ma.touching_offsets[i + 1];
             Points p(b - a, 3);
             for (auto k = a; k < b; ++k) p.row(k - a) = ma.samples.points.row(ma.touching_indices[k]);
             return p;
           }, py::arg("i"), "(k, 3) surface samples touching sphere i, metres")
      .def("__len__", &MedialAxis::size)
      .def("__repr__", [](const MedialAxis& ma) {
        const std::string r = ma.size() ? ", radii " + bind::fixed(1000 * ma.radii.minCoeff(), 1) + " .. " +
                                              bind::fixed(1000 * ma.radii.maxCoeff(), 1) + " mm"
                                        : "";
        return "<MedialAxis " + std::to_string(ma.size()) + " spheres from " + std::to_string(ma.stats.samples) +
               " samples" + r + ">";
      });

  m.def("_medial_axis", py::overload_cast<const PreparedObject&, const MedialAxisOptions&>(&medial_axis),
        py::arg("object"), py::arg("options"), py::call_guard<py::gil_scoped_release>());
}
