// SPDX-License-Identifier: MIT
// Shared by the slider bindings (slider.cpp, scan.cpp, quasi_static.cpp): method names, the Result as a dict,
// the tolerances' record, and the binders of the scan and the quasi-static slider (called by bind_slider).
#pragma once

#include <cstddef>
#include <initializer_list>
#include <string>
#include <utility>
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

// A table of structs as columns: {name: numpy array of row.*member, ...} in the order of fields.
template <class Row>
py::dict columns_of(const std::vector<Row>& rows, std::initializer_list<std::pair<const char*, double Row::*>> fields) {
  py::dict out;
  std::vector<double> v(rows.size());
  for (const auto& [name, member] : fields) {
    for (std::size_t i = 0; i < rows.size(); ++i) v[i] = rows[i].*member;
    out[name] = to_numpy(v);
  }
  return out;
}

// The __getitem__ of a result class: (obj.*dict)[key], KeyError for a key it does not hold.
template <class T, py::dict T::*dict>
py::object dict_item(const T& obj, const std::string& key) {
  if (!(obj.*dict).contains(key)) throw py::key_error(key);
  return (obj.*dict)[py::str(key)];
}

// What solve() and solve_quasi_static() return (the Python class Solution, bound in slider.cpp).
struct Solution {
  py::dict summary;
  py::dict trajectory;
};

void bind_scan(py::module_& m);
void bind_quasi_static(py::module_& m);

}  // namespace gouge::python
