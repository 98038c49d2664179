// SPDX-License-Identifier: MIT
// Shared by the slider bindings (slider.cpp, scan.cpp, quasi_static.cpp): method names, the Result as a dict,
// the tolerances' record, and the binders of the scan and the quasi-static slider (called by bind_slider).
#pragma once

#include <string>
#include <vector>

#include "bindings.hpp"
#include "gouge/slider/solve.hpp"

namespace gouge::python {

// The names solve() takes, in gouge::slider::all_methods' order.
std::vector<std::string> method_names();
// The method called text; raises InvalidParameter (field solver.method) otherwise.
slider::Method parse_method(const std::string& text);
// Every field of the Result under the names of `gouge slider`'s summary.json.
py::dict result_dict(const slider::Result& r);
// rtol, atol and max_steps (the tolerances every mode of `gouge slider` records).
void add_solver(py::dict& d, const slider::Tolerances& tol);
// add_solver's, max_time, jacobian_I_eps and the slider's units, as summary.json has them.
void add_tolerances(py::dict& d, const slider::Tolerances& tol);

// What solve() and solve_quasi_static() return (the Python class Solution, bound in slider.cpp).
struct Solution {
  py::dict summary;
  py::dict trajectory;
};

void bind_scan(py::module_& m);
void bind_quasi_static(py::module_& m);

}  // namespace gouge::python
