#include "bindings.hpp"
#include "matgrasp/grasp_test.hpp"

using namespace matgrasp;

void bind_grasp_test(py::module_& m) {
  py::enum_<GraspStatus>(m, "GraspStatus")
      .value("force_closure", GraspStatus::force_closure)
      .value("not_force_closure", GraspStatus::not_force_closure)
      .value("no_contact", GraspStatus::no_contact)
      .value("collision_after_retract", GraspStatus::collision_after_retract);

  py::class_<GraspTestOptions>(m, "GraspTestOptions")
      .def(py::init<>())
      .def_readwrite("mu", &GraspTestOptions::mu)
      .def_readwrite("cone_edges", &GraspTestOptions::cone_edges)
      .def_readwrite("retract_step", &GraspTestOptions::retract_step, "metres")
      .def_readwrite("max_retract", &GraspTestOptions::max_retract, "metres")
      .def_readwrite("gap_tolerance", &GraspTestOptions::gap_tolerance, "metres")
      .def_readwrite("contact_distance", &GraspTestOptions::contact_distance, "metres")
      .def_readwrite("cluster_radius", &GraspTestOptions::cluster_radius, "metres")
      .def_readwrite("patch_grid", &GraspTestOptions::patch_grid, "0 = point contacts; n = n x n grid per touching box face")
      .def_readwrite("self_collision", &GraspTestOptions::self_collision, "closing DoFs also stop at hand-hand contact")
      .def_readwrite("method", &GraspTestOptions::method)
      .def_readwrite("threads", &GraspTestOptions::threads);

  py::class_<GraspResult>(m, "GraspResult", "One tested candidate.")
      .def_readonly("pose", &GraspResult::pose, "(4, 4) hand base in the object frame")
      .def_readonly("dofs", &GraspResult::dofs, "(D,) closed DoF values")
      .def_readonly("contacts", &GraspResult::contacts, "(C, 3) object-side contact points")
      .def_readonly("normals", &GraspResult::normals, "(C, 3) unit inward normals")
      .def_readonly("epsilon", &GraspResult::epsilon)
      .def_readonly("volume", &GraspResult::volume)
      .def_readonly("retract", &GraspResult::retract, "metres backed out along -approach")
      .def_readonly("status", &GraspResult::status)
      .def_readonly("candidate", &GraspResult::candidate)
      .def_property_readonly("status_name", [](const GraspResult& r) { return std::string(to_string(r.status)); });

  m.def(
      "_test_grasps",
      [](const TriangleMesh& mesh, const HandModel& hand, const Points& targets, const Points& approaches,
         const Points& orientations, const GraspTestOptions& options) {
        Candidates c;
        c.targets = targets;
        c.approaches = approaches;
        c.orientations = orientations;
        return test_grasps(mesh, hand, c, options);
      },
      py::arg("mesh"), py::arg("hand"), py::arg("targets"), py::arg("approaches"), py::arg("orientations"),
      py::arg("options"), "list of GraspResult, one per candidate (M, 3) rows",
      py::call_guard<py::gil_scoped_release>());
}
