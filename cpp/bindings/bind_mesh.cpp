#include "bindings.hpp"
#include "matgrasp/mesh.hpp"
#include "matgrasp/mesh_queries.hpp"

using namespace matgrasp;

void bind_mesh(py::module_& m) {
  py::class_<TriangleMesh>(m, "TriangleMesh", "A triangle mesh in metres, faces counter-clockwise from outside.",
                           py::dynamic_attr())
      .def(py::init<>())
      .def_readwrite("vertices", &TriangleMesh::vertices, "(V, 3) float64 vertex positions, metres")
      .def_readwrite("faces", &TriangleMesh::faces, "(F, 3) int32 vertex indices")
      .def("__repr__", [](const TriangleMesh& t) {
        return "<TriangleMesh " + std::to_string(t.vertices.rows()) + " vertices, " +
               std::to_string(t.faces.rows()) + " faces>";
      });

  py::class_<MeshOptions>(m, "MeshOptions")
      .def(py::init<>())
      .def_readwrite("scale", &MeshOptions::scale, "multiplies every coordinate (0.001 for millimetres)")
      .def_readwrite("target_size", &MeshOptions::target_size, "if > 0, largest extent after scaling, metres")
      .def_readwrite("merge_tolerance", &MeshOptions::merge_tolerance, "vertex merge distance / bbox diagonal")
      .def_readwrite("allow_open", &MeshOptions::allow_open, "accept meshes with boundary edges")
      .def_readwrite("fix_orientation", &MeshOptions::fix_orientation, "orient faces consistently and outward");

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
      .def_readonly("volume", &MeshReport::volume, "signed volume, m^3")
      .def_readonly("area", &MeshReport::area, "surface area, m^2")
      .def_readonly("merged_vertices", &MeshReport::merged_vertices)
      .def_readonly("removed_degenerate_faces", &MeshReport::removed_degenerate_faces)
      .def_readonly("flipped_faces", &MeshReport::flipped_faces);

  m.def("_load_mesh_file", [](const std::string& path, const MeshOptions& o) {
          LoadedMesh l;
          {
            py::gil_scoped_release release;
            l = load_mesh(path, o);
          }
          return py::make_tuple(std::move(l.mesh), l.report);
        }, py::arg("path"), py::arg("options"));
  m.def("_make_mesh",
        [](const Points& v, const Eigen::Matrix<std::int64_t, Eigen::Dynamic, 3, Eigen::RowMajor>& f,
           const MeshOptions& o, const std::string& what) {
          LoadedMesh l = make_mesh(v, f, o, what);
          return py::make_tuple(std::move(l.mesh), l.report);
        }, py::arg("vertices"), py::arg("faces"), py::arg("options"), py::arg("what") = "mesh");
  m.def("_validate_mesh", &validate_mesh, py::arg("mesh"));

  py::class_<SurfaceSamples>(m, "SurfaceSamples", "Points on a mesh surface with their outward normals.")
      .def_readonly("points", &SurfaceSamples::points, "(N, 3) float64, metres")
      .def_readonly("normals", &SurfaceSamples::normals, "(N, 3) float64 unit outward normals")
      .def_readonly("face_ids", &SurfaceSamples::face_ids, "(N,) int32 face of each sample");
  py::class_<SamplingOptions>(m, "SamplingOptions")
      .def(py::init<>())
      .def_readwrite("seed", &SamplingOptions::seed)
      .def_readwrite("smooth", &SamplingOptions::smooth)
      .def_readwrite("crease_angle", &SamplingOptions::crease_angle)
      .def_readwrite("phong_alpha", &SamplingOptions::phong_alpha);
  m.def("_sample_surface", &sample_surface, py::arg("mesh"), py::arg("count"), py::arg("options"),
        py::call_guard<py::gil_scoped_release>());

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
