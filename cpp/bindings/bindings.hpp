// Shared declarations of the binding files: one bind_x per public header.
#pragma once

#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

namespace py = pybind11;

void bind_mesh(py::module_& m);
void bind_medial_axis(py::module_& m);
void bind_sphere_grid(py::module_& m);
void bind_hand(py::module_& m);
void bind_candidates(py::module_& m);
void bind_grasp_quality(py::module_& m);
void bind_grasp_test(py::module_& m);
