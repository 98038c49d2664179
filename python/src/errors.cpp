// SPDX-License-Identifier: MIT
// The C++ errors as Python exceptions carrying the same data: InvalidParameter (field, value, allowed, scope),
// SolverFailure (method, t_reached, backend_message), FitError, PhysicsFailure, CheckpointError; all derive from
// gouge.Error.
#include <exception>
#include <string>

#include "bindings.hpp"
#include "gouge/analysis/fits.hpp"
#include "gouge/dem/errors.hpp"
#include "gouge/slider/errors.hpp"

namespace gouge::python {

namespace {

PyObject* error_type = nullptr;
PyObject* invalid_type = nullptr;
PyObject* solver_type = nullptr;
PyObject* fit_type = nullptr;
PyObject* physics_type = nullptr;
PyObject* checkpoint_type = nullptr;

PyObject* make_type(py::module_& m, const char* name, const char* doc, py::tuple bases) {
  const std::string full = std::string("gouge.") + name;
  PyObject* t = PyErr_NewExceptionWithDoc(full.c_str(), doc, bases.ptr(), nullptr);
  if (!t) throw py::error_already_set();
  m.attr(name) = py::handle(t);
  return t;
}

// Raises an instance of type with message `what` and the given attributes.
void raise(PyObject* type, const char* what, const py::dict& attributes) {
  py::object e = py::reinterpret_borrow<py::object>(type)(what);
  for (auto [k, v] : attributes) e.attr(k) = v;
  PyErr_SetObject(type, e.ptr());
}

}  // namespace

PyObject* fit_error_type() { return fit_type; }

void invalid(const std::string& field, const std::string& value, const std::string& allowed, const std::string& scope) {
  const std::string what = field + " = " + value + " is not allowed: allowed " + allowed;
  raise(
      invalid_type, what.c_str(),
      py::dict(py::arg("field") = field, py::arg("value") = value, py::arg("allowed") = allowed, py::arg("scope") = scope));
  throw py::error_already_set();
}

void bind_errors(py::module_& m) {
  py::handle base_exc(PyExc_Exception), value_exc(PyExc_ValueError), runtime_exc(PyExc_RuntimeError);
  error_type = make_type(m, "Error", "Base class of every error gouge raises.", py::make_tuple(base_exc));
  py::handle err(error_type);
  invalid_type = make_type(m, "InvalidParameter",
                           "A parameter outside its allowed range. Attributes: field (the key, e.g. 'friction.phi' or "
                           "'dt' of a DEM Scene), value (as text), allowed (the allowed range), scope ('slider', "
                           "'params' or the DEM struct, e.g. 'Scene').",
                           py::make_tuple(err, value_exc));
  solver_type = make_type(m, "SolverFailure",
                          "The integrator gave up. Attributes: method, t_reached (the time s = Omega t reached), "
                          "backend_message.",
                          py::make_tuple(err, runtime_exc));
  fit_type = make_type(m, "FitError", "A fit that cannot be done (too few points, no convergence, bad data).",
                       py::make_tuple(err, runtime_exc));
  physics_type = make_type(m, "PhysicsFailure", "A DEM run blew up (NaN, or an overlap beyond Scene.max_overlap).",
                           py::make_tuple(err, runtime_exc));
  checkpoint_type = make_type(m, "CheckpointError", "A DEM checkpoint that cannot be loaded.",
                              py::make_tuple(err, runtime_exc));

  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const slider::InvalidParameter& e) {
      raise(invalid_type, e.what(),
            py::dict(py::arg("field") = e.field(), py::arg("value") = e.value(), py::arg("allowed") = e.allowed(),
                     py::arg("scope") = "slider"));
    } catch (const slider::SolverFailure& e) {
      raise(solver_type, e.what(),
            py::dict(py::arg("method") = e.method(), py::arg("t_reached") = e.t_reached(),
                     py::arg("backend_message") = e.backend_message()));
    } catch (const dem::InvalidParameter& e) {
      raise(invalid_type, e.what(),
            py::dict(py::arg("field") = e.field(), py::arg("value") = e.value(), py::arg("allowed") = e.allowed(),
                     py::arg("scope") = e.scope()));
    } catch (const dem::PhysicsFailure& e) {
      raise(physics_type, e.what(), py::dict());
    } catch (const dem::CheckpointError& e) {
      raise(checkpoint_type, e.what(), py::dict());
    } catch (const analysis::FitError& e) {
      raise(fit_type, e.what(), py::dict());
    }
  });
}

std::span<const double> as_span(const Array& a, const char* field) {
  if (a.ndim() != 1)
    invalid(field, "an array of " + std::to_string(a.ndim()) + " dimensions", "a one-dimensional array", "python");
  return {a.data(), static_cast<std::size_t>(a.shape(0))};
}

py::array_t<double> to_numpy(const std::vector<double>& v) {
  py::array_t<double> out(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), out.mutable_data());
  return out;
}

}  // namespace gouge::python
