#include "../bindings.hpp"
#include "matgrasp/geometry/mesh.hpp"
#include "matgrasp/geometry/mesh_queries.hpp"
#include "matgrasp/geometry/sampling.hpp"

using namespace matgrasp;

void expose_mesh(py::module_& m) {
  py::class_<MeshReport>(m, "MeshReport", "Validation report of a triangle mesh.")
      .def_readonly("num_vertices", &MeshReport::num_vertices)
      .def_readonly("num_faces", &MeshReport::num_faces)
      .def_readonly("boundary_edges", &MeshReport::boundary_edges)
      .def_readonly("non_manifold_edges", &MeshReport::non_manifold_edges)
      .def_readonly("misoriented_edges", &MeshReport::misoriented_edges)
      .def_readonly("components", &MeshReport::components)
      .def_readonly("closed", &MeshReport::closed)
      .def_readonly("manifold", &MeshReport::manifold)
      .def_readonly("oriented", &MeshReport::oriented)
      .def_readonly("outward", &MeshReport::outward)
      .def_readonly("bbox_min", &MeshReport::bbox_min, "(3,) metres")
      .def_readonly("bbox_max", &MeshReport::bbox_max, "(3,) metres")
      .def_property_readonly("diagonal", &MeshReport::diagonal, "bounding-box diagonal, metres")
      .def_property_readonly("extent", [](const MeshReport& r) { return (r.bbox_max - r.bbox_min).maxCoeff(); },
                             "largest bounding-box extent, metres")
      .def_readonly("volume", &MeshReport::volume, "signed volume, m^3")
      .def_readonly("area", &MeshReport::area, "surface area, m^2")
      .def_readonly("merged_vertices", &MeshReport::merged_vertices)
      .def_readonly("removed_degenerate_faces", &MeshReport::removed_degenerate_faces)
      .def_readonly("flipped_faces", &MeshReport::flipped_faces)
      .def_readonly("split_vertices", &MeshReport::split_vertices,
                    "vertex copies made to undo pinches of a weld (closed meshes exported as STL)")
      .def_readonly("repair_reason", &MeshReport::repair_reason,
                    "what made the surface no solid ('' when nothing needed repair)")
      .def_readonly("repair_method", &MeshReport::repair_method, "'' (none), 'hole_filling', 'alpha_wrap' or 'hole_filling+alpha_wrap' (a patch crossed the surface)")
      .def_readonly("filled_holes", &MeshReport::filled_holes)
      .def_readonly("repair_distance", &MeshReport::repair_distance,
                    "how far the repaired surface strays from the loaded one (one-sided Hausdorff), metres")
      .def_readonly("wrap_alpha", &MeshReport::wrap_alpha, "alpha of the alpha wrap, metres (0: not wrapped)")
      .def_readonly("wrap_offset", &MeshReport::wrap_offset, "offset of the alpha wrap, metres")
      .def("__repr__", [](const MeshReport& r) {
        const Vec3 e = r.bbox_max - r.bbox_min;
        return "<MeshReport " + std::to_string(r.num_vertices) + " vertices, " + std::to_string(r.num_faces) +
               " faces, " + (r.closed ? "closed" : "open") + ", " + bind::fixed(100 * e.x(), 1) + " x " +
               bind::fixed(100 * e.y(), 1) + " x " + bind::fixed(100 * e.z(), 1) + " cm, volume " +
               bind::fixed(r.volume * 1e6, 1) + " cm^3" +
               (r.repair_method.empty() ? std::string()
                                        : ", repaired by " + r.repair_method + " (" + r.repair_reason + "; strays " +
                                              bind::fixed(1000 * r.repair_distance, 2) + " mm)") +
               ">";
      });

  py::class_<TriangleMesh>(m, "TriangleMesh", "A triangle mesh in metres, faces counter-clockwise from outside.")
      .def(py::init<>())
      .def_readwrite("vertices", &TriangleMesh::vertices, "(V, 3) float64 vertex positions, metres")
      .def_readwrite("faces", &TriangleMesh::faces, "(F, 3) int32 vertex indices")
      .def_readwrite("source", &TriangleMesh::source, "the file (or what the arrays were), for messages")
      .def_readonly("report", &TriangleMesh::report,
                    "MeshReport of what loading found and repaired; None for a mesh built field by field")
      .def("__repr__", [](const TriangleMesh& t) {
        std::string size;
        if (t.vertices.rows()) {
          const Vec3 e = (t.vertices.colwise().maxCoeff() - t.vertices.colwise().minCoeff()).transpose();
          size = ", " + bind::fixed(100 * e.x(), 1) + " x " + bind::fixed(100 * e.y(), 1) + " x " +
                 bind::fixed(100 * e.z(), 1) + " cm";
        }
        return "<TriangleMesh " + t.source + ": " + std::to_string(t.vertices.rows()) + " vertices, " +
               std::to_string(t.faces.rows()) + " faces" + size + ">";
      });

  py::enum_<MeshRepair>(m, "MeshRepair", "What load_mesh does with a surface that is not a closed solid.")
      .value("off", MeshRepair::off)
      .value("auto", MeshRepair::automatic)
      .value("fill_holes", MeshRepair::fill_holes)
      .value("alpha_wrap", MeshRepair::alpha_wrap);

  py::class_<MeshOptions>(m, "MeshOptions")
      .def(py::init<>())
      .def_readwrite("scale", &MeshOptions::scale, "multiplies every coordinate (0.001 for millimetres)")
      .def_readwrite("target_size", &MeshOptions::target_size, "if > 0, largest extent after scaling, metres")
      .def_readwrite("merge_tolerance", &MeshOptions::merge_tolerance, "vertex merge distance / bbox diagonal")
      .def_readwrite("allow_open", &MeshOptions::allow_open, "accept meshes with boundary edges")
      .def_readwrite("fix_orientation", &MeshOptions::fix_orientation, "orient faces consistently and outward")
      .def_readwrite("repair", &MeshOptions::repair, "what to do with a surface that is not a solid")
      .def_readwrite("wrap_alpha", &MeshOptions::wrap_alpha, "alpha wrapping's alpha / bbox diagonal")
      .def_readwrite("wrap_offset", &MeshOptions::wrap_offset, "alpha wrapping's offset / bbox diagonal");

  m.def("_load_mesh_file", &load_mesh, py::arg("path"), py::arg("options"), py::call_guard<py::gil_scoped_release>());
  m.def("_make_mesh", &make_mesh, py::arg("vertices"), py::arg("faces"), py::arg("options"),
        py::arg("what") = "mesh arrays", py::call_guard<py::gil_scoped_release>());
  m.def("_validate_mesh", &validate_mesh, py::arg("mesh"));

  py::class_<SurfaceSamples>(m, "SurfaceSamples", "Points on a mesh surface with their outward normals.")
      .def_readonly("points", &SurfaceSamples::points, "(N, 3) float64, metres")
      .def_readonly("normals", &SurfaceSamples::normals, "(N, 3) float64 unit outward normals")
      .def_readonly("face_ids", &SurfaceSamples::face_ids, "(N,) int32 face of each sample")
      .def("__len__", [](const SurfaceSamples& s) { return s.points.rows(); })
      .def("__repr__", [](const SurfaceSamples& s) {
        return "<SurfaceSamples " + std::to_string(s.points.rows()) + " points>";
      });
  py::class_<SamplingOptions>(m, "SamplingOptions")
      .def(py::init<>())
      .def_readwrite("seed", &SamplingOptions::seed)
      .def_readwrite("smooth", &SamplingOptions::smooth, "sample the Phong surface the mesh tessellates")
      .def_readwrite("crease_angle", &SamplingOptions::crease_angle, "radians; sharper edges stay sharp")
      .def_readwrite("phong_alpha", &SamplingOptions::phong_alpha);
  m.def("_check", py::overload_cast<const SamplingOptions&>(&check), py::arg("options"));
  m.def("_sample_surface", &sample_surface, py::arg("mesh"), py::arg("count"), py::arg("options"),
        py::call_guard<py::gil_scoped_release>());
  m.attr("MAX_SAMPLES") = kMaxSamples;

  m.def("_points_inside", &points_inside, py::arg("mesh"), py::arg("points"),
        py::call_guard<py::gil_scoped_release>());
  m.def("_closest_points", [](const TriangleMesh& mesh, const Points& p) {
          Vector d;
          Points c;
          IndexVector f;
          {
            py::gil_scoped_release release;
            closest_points(mesh, p, d, c, f);
          }
          return py::make_tuple(d, c, f);
        }, py::arg("mesh"), py::arg("points"));
}
