#include "bindings.hpp"
#include "matgrasp/core/types.hpp"

PYBIND11_MODULE(_core, m) {
  m.doc() = "matgrasp C++ core: meshes, medial axis, grasp candidates, trials and the planner";
  // Bad input to any C++ stage surfaces as matgrasp.MeshError, a ValueError.
  py::register_exception<matgrasp::MeshError>(m, "MeshError", PyExc_ValueError);
  expose_mesh(m);
  expose_prepared_object(m);
  expose_sphere_grid(m);
  expose_medial_axis(m);
  expose_symmetry(m);
  expose_hand(m);
  expose_folded_map(m);
  expose_serial_ik(m);
  expose_contour_refine(m);
  expose_silhouette_coverage(m);
  expose_candidates(m);
  expose_quality(m);
  expose_trial(m);
  expose_planner(m);
}
