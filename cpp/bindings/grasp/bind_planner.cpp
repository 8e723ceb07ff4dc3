#include "../bindings.hpp"
#include "matgrasp/grasp/planner.hpp"

using namespace matgrasp;

void expose_planner(py::module_& m) {
  py::class_<PlannerOptions>(m, "PlannerOptions")
      .def(py::init<>())
      .def_readwrite("medial_axis", &PlannerOptions::medial_axis)
      .def_readwrite("candidates", &PlannerOptions::candidates)
      .def_readwrite("trial", &PlannerOptions::trial)
      .def_readwrite("min_extent", &PlannerOptions::min_extent, "metres; smaller objects are refused (0 = off)")
      .def_readwrite("max_extent", &PlannerOptions::max_extent, "metres; larger objects are refused (0 = off)")
      .def_readwrite("threads", &PlannerOptions::threads);
  m.def("_check", py::overload_cast<const PlannerOptions&>(&check), py::arg("options"));

  py::class_<PlanTimings>(m, "PlanTimings")
      .def_readonly("medial_axis", &PlanTimings::medial_axis, "seconds")
      .def_readonly("candidates", &PlanTimings::candidates, "seconds")
      .def_readonly("trials", &PlanTimings::trials, "seconds");
  py::class_<Plan>(m, "Plan", "Every stage's result of one planning run.")
      .def_readonly("medial_axis", &Plan::medial_axis)
      .def_readonly("symmetry", &Plan::symmetry)
      .def_readonly("candidates", &Plan::candidates)
      .def_readonly("trials", &Plan::trials)
      .def_readonly("seconds", &Plan::seconds)
      .def("__repr__", [](const Plan& p) {
        return "<Plan " + std::to_string(p.medial_axis.size()) + " spheres, " + std::to_string(p.candidates.size()) +
               " candidates tried>";
      });
  m.def("_plan_grasps", &plan_grasps, py::arg("object"), py::arg("hand"), py::arg("options"),
        py::arg("medial_axis") = py::none(), py::call_guard<py::gil_scoped_release>());
  m.def("_scale_problem", &scale_problem, py::arg("report"), py::arg("options"),
        "'' when the object's largest extent suits the planner's bounds, else why not");
}
