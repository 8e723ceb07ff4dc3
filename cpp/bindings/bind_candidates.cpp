#include "bindings.hpp"
#include "matgrasp/candidates.hpp"

using namespace matgrasp;

void bind_candidates(py::module_& m) {
  py::class_<SphereFilterOptions>(m, "SphereFilterOptions")
      .def(py::init<>())
      .def_readwrite("min_object_angle", &SphereFilterOptions::min_object_angle, "radians")
      .def_readwrite("min_radius_ratio", &SphereFilterOptions::min_radius_ratio, "k in r >= k r_max")
      .def_readwrite("max_diameter", &SphereFilterOptions::max_diameter, "metres, 0 = off");
  py::class_<LocalSymmetryOptions>(m, "LocalSymmetryOptions")
      .def(py::init<>())
      .def_readwrite("filter", &LocalSymmetryOptions::filter)
      .def_readwrite("r_n", &LocalSymmetryOptions::r_n)
      .def_readwrite("axis_threshold", &LocalSymmetryOptions::axis_threshold)
      .def_readwrite("plane_threshold", &LocalSymmetryOptions::plane_threshold)
      .def_readwrite("min_neighbours", &LocalSymmetryOptions::min_neighbours)
      .def_readwrite("threads", &LocalSymmetryOptions::threads);
  py::class_<LocalSymmetry>(m, "LocalSymmetry", "Per-sphere local symmetry of a medial axis.")
      .def_readonly("passed", &LocalSymmetry::passed, "(N,) bool: passed the sphere filters")
      .def_readonly("class_codes", &LocalSymmetry::classes,
                    "(N,) int8: 0 filtered, 1 too few neighbours, 2 axis, 3 plane rim, 4 plane inside")
      .def_readonly("rho", &LocalSymmetry::rho, "(N,) lambda2 / lambda1, NaN where not computed")
      .def_readonly("e1", &LocalSymmetry::e1, "(N, 3) first principal direction")
      .def_readonly("e2", &LocalSymmetry::e2, "(N, 3) second principal direction")
      .def_readonly("e3", &LocalSymmetry::e3, "(N, 3) third principal direction")
      .def_readonly("centroids", &LocalSymmetry::centroids, "(N, 3) neighbourhood centres of gravity, metres")
      .def_readonly("neighbours", &LocalSymmetry::neighbours, "(N,) filtered spheres within r_N")
      .def_readonly("r_max", &LocalSymmetry::r_max, "largest sphere radius, metres")
      .def("__len__", [](const LocalSymmetry& s) { return s.classes.size(); });
  m.def("_local_symmetry", &local_symmetry, py::arg("medial_axis"), py::arg("options"),
        py::call_guard<py::gil_scoped_release>());

  py::class_<CandidateOptions>(m, "CandidateOptions")
      .def(py::init<>())
      .def_readwrite("symmetry", &CandidateOptions::symmetry)
      .def_readwrite("axis_directions", &CandidateOptions::axis_directions)
      .def_readwrite("flipped", &CandidateOptions::flipped)
      .def_readwrite("spread", &CandidateOptions::spread)
      .def_readwrite("max_seeds", &CandidateOptions::max_seeds)
      .def_readwrite("seed", &CandidateOptions::seed);
  py::class_<Candidates>(m, "Candidates", "Candidate grasps: target, approach and hand orientation.")
      .def_readonly("targets", &Candidates::targets, "(M, 3) target points (sphere centres), metres")
      .def_readonly("approaches", &Candidates::approaches, "(M, 3) unit vectors from the hand toward the object")
      .def_readonly("orientations", &Candidates::orientations, "(M, 3) unit vectors: the hand's +y axis")
      .def_readonly("class_codes", &Candidates::classes, "(M,) int8: 2 axis, 3 plane rim")
      .def_readonly("sphere_index", &Candidates::sphere_index, "(M,) seed sphere in the MedialAxis")
      .def_readonly("rho", &Candidates::rho, "(M,) rho_N of the seed sphere")
      .def("__len__", &Candidates::size);
  m.def("_candidate_grasps",
        py::overload_cast<const MedialAxis&, const LocalSymmetry&, const CandidateOptions&>(&candidate_grasps),
        py::arg("medial_axis"), py::arg("symmetry"), py::arg("options"), py::call_guard<py::gil_scoped_release>());
}
