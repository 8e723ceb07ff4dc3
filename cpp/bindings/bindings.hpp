// Shared declarations of the binding files: one expose_x per public header, grouped in folders
// that mirror cpp/include/matgrasp.
#pragma once

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <sstream>
#include <string>

namespace py = pybind11;

void expose_mesh(py::module_& m);
void expose_prepared_object(py::module_& m);
void expose_sphere_grid(py::module_& m);
void expose_medial_axis(py::module_& m);
void expose_symmetry(py::module_& m);
void expose_hand(py::module_& m);
void expose_folded_map(py::module_& m);
void expose_serial_ik(py::module_& m);
void expose_contour_refine(py::module_& m);
void expose_silhouette_coverage(py::module_& m);
void expose_candidates(py::module_& m);
void expose_quality(py::module_& m);
void expose_trial(py::module_& m);
void expose_planner(py::module_& m);

namespace bind {

// A numpy array of str from per-element names: the Python side shows names, not codes.
template <class Codes, class Name>
py::object names_of(const Codes& codes, Name name) {
  py::list out;
  for (Eigen::Index i = 0; i < codes.size(); ++i) out.append(py::str(name(codes[i])));
  return py::module_::import("numpy").attr("array")(out, py::arg("dtype") = "U");
}

inline std::string fixed(double v, int digits = 4) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << v;
  return s.str();
}

}  // namespace bind
