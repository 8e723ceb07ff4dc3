#include "../bindings.hpp"
#include "matgrasp/grasp/candidates.hpp"

using namespace matgrasp;

void expose_candidates(py::module_& m) {
  py::class_<CandidateOptions>(m, "CandidateOptions")
      .def(py::init<>())
      .def_readwrite("symmetry", &CandidateOptions::symmetry)
      .def_readwrite("axis_directions", &CandidateOptions::axis_directions)
      .def_readwrite("flipped", &CandidateOptions::flipped)
      .def_readwrite("plane_normal_approaches", &CandidateOptions::plane_normal_approaches,
                     "rim spheres also approached along their plane's normals (top grasps of flat objects)")
      .def_readwrite("top_down", &CandidateOptions::top_down,
                     "(3,) the table's up direction in the object frame: every seed also approached straight down "
                     "against it; zero = off")
      .def_readwrite("top_down_rolls", &CandidateOptions::top_down_rolls,
                     "hand orientations of the top-down approaches over a half turn (twins with flipped)")
      .def_readwrite("top_down_tilt", &CandidateOptions::top_down_tilt,
                     "radians, 0 = off: each top-down approach also tilted by +- this about the hand's +y")
      .def_readwrite("spread", &CandidateOptions::spread, "metres, 0 = off")
      .def_readwrite("max_seeds", &CandidateOptions::max_seeds, "0 = all seed spheres")
      .def_readwrite("seed", &CandidateOptions::seed);
  m.def("_check", py::overload_cast<const CandidateOptions&>(&check), py::arg("options"));
  py::class_<Candidates>(m, "Candidates", "Candidate grasps: target, approach and hand orientation.")
      .def_readonly("targets", &Candidates::targets, "(M, 3) target points (sphere centres), metres")
      .def_readonly("approaches", &Candidates::approaches, "(M, 3) unit vectors from the hand toward the object")
      .def_readonly("orientations", &Candidates::orientations, "(M, 3) unit vectors: the hand's +y axis")
      .def_readonly("class_codes", &Candidates::classes, "(M,) int8 SymmetryClass: axis, plane_rim or point")
      .def_property_readonly("classes", [](const Candidates& c) {
             return bind::names_of(c.classes, [](std::int8_t k) { return to_string(static_cast<SymmetryClass>(k)); });
           }, "(M,) class names: axis, plane_rim or point")
      .def_readonly("sphere_index", &Candidates::sphere_index, "(M,) seed sphere in the MedialAxis")
      .def_readonly("rho", &Candidates::rho, "(M,) rho_N of the seed sphere")
      .def_readonly("unthinned", &Candidates::unthinned,
                    "how many candidates every seed sphere would give, before thinning by spread / max_seeds")
      .def("__len__", &Candidates::size)
      .def("__repr__", [](const Candidates& c) {
        Eigen::Index axis = 0;
        for (Eigen::Index i = 0; i < c.size(); ++i) axis += c.classes[i] == static_cast<std::int8_t>(SymmetryClass::axis);
        return "<Candidates " + std::to_string(c.size()) + " (" + std::to_string(axis) + " axis, " +
               std::to_string(c.size() - axis) + " plane rim)>";
      });
  m.def("_candidate_grasps",
        py::overload_cast<const MedialAxis&, const LocalSymmetry&, const CandidateOptions&>(&candidate_grasps),
        py::arg("medial_axis"), py::arg("symmetry"), py::arg("options"), py::call_guard<py::gil_scoped_release>());
}
