// SPDX-License-Identifier: MIT
// The extension module gouge._gouge: one submodule per library (the package gouge/ re-exports them).
#include <string>

#include "bindings.hpp"
#include "gouge_version.hpp"

namespace gouge::python {
void bind_params(py::module_& m);  // python/src/params.cpp
}  // namespace gouge::python

PYBIND11_MODULE(_gouge, m) {
  namespace gp = gouge::python;
  m.doc() = "gouge: friction of granular fault gouge (Hatano 2009) -- the C++ libraries behind the package gouge";
  m.attr("__version__") = std::string(gouge::version);
  m.attr("git_revision") = std::string(gouge::git_revision);
  gp::bind_errors(m);
  gp::bind_params(m);
  // Each submodule is re-exported by the package module of the same name (python/gouge/*.py); naming it so gives
  // its classes the names users import them by (gouge.slider.SpringBlock), in signatures and for pickle.
  auto named = [&m](const char* name, const char* doc) {
    auto sub = m.def_submodule(name, doc);
    sub.attr("__name__") = std::string("gouge.") + name;
    return sub;
  };
  auto friction = named("friction", "Friction laws of gouge::friction, evaluated on numpy arrays.");
  gp::bind_friction(friction);
  auto slider = named("slider", "The spring-block of gouge::slider: one slip, every method, the closed form.");
  gp::bind_slider(slider);
  auto analysis = named("analysis", "The fits of gouge::analysis on numpy arrays.");
  gp::bind_analysis(analysis);
  auto dem = named("dem", "A small DEM shear cell (gouge::dem::Simulation) for exploring.");
  gp::bind_dem(dem);
}
