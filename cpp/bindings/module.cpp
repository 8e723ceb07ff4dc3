#include "bindings.hpp"
#include "matgrasp/types.hpp"

PYBIND11_MODULE(_core, m) {
  m.doc() = "matgrasp C++ core: meshes, medial axis, grasp candidates and tests";
  // Bad input to any C++ stage surfaces as matgrasp.MeshError, a ValueError.
  py::register_exception<matgrasp::MeshError>(m, "MeshError", PyExc_ValueError);
  bind_mesh(m);
  bind_medial_axis(m);
  bind_sphere_grid(m);
  bind_candidates(m);
  bind_hand(m);
  bind_grasp_quality(m);
  bind_grasp_test(m);
}
