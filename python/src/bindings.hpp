// SPDX-License-Identifier: MIT
// Shared pieces of the Python module: the submodule binders, the exception types and numpy conversions.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <charconv>
#include <span>
#include <string>
#include <vector>

namespace gouge::python {

namespace py = pybind11;

// A read-only C-contiguous float64 array (any sequence or scalar is converted).
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

void bind_errors(py::module_& m);
void bind_friction(py::module_& m);
void bind_slider(py::module_& m);
void bind_analysis(py::module_& m);
void bind_dem(py::module_& m);

// The Python exception types (created by bind_errors).
PyObject* fit_error_type();

// Raises gouge.InvalidParameter with these data (the message reads like the C++ libraries' own).
[[noreturn]] void invalid(const std::string& field, const std::string& value, const std::string& allowed,
                          const std::string& scope);

// A T with the fields given by keyword (the class's read-write properties); any other name raises
// InvalidParameter. T must be registered with pybind11 already.
template <class T>
T from_kwargs(const py::kwargs& kw, const std::string& scope) {
  T t{};
  py::object self = py::cast(&t, py::return_value_policy::reference);
  const py::object type = py::type::of(self);
  const py::object property = py::module_::import("builtins").attr("property");
  for (auto [k, v] : kw) {
    const std::string key = py::str(k);
    if (!py::isinstance(py::getattr(type, k, py::none()), property))
      invalid(key, std::string(py::repr(v)), "a field of " + scope, scope);
    self.attr(k) = v;
  }
  return t;
}

// The shortest decimal that reads back to v (as Python's repr of a float).
inline std::string shortest(double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

// A 1-D view of a; throws InvalidParameter naming `field` when a is not one-dimensional.
std::span<const double> as_span(const Array& a, const char* field);
// A new 1-D numpy array holding v.
py::array_t<double> to_numpy(const std::vector<double>& v);

}  // namespace gouge::python
