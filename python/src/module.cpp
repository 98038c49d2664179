// SPDX-License-Identifier: MIT
// The extension module gouge._gouge: one submodule per library (the package gouge/ re-exports them).
#include <string>

#include "bindings.hpp"
#include "gouge_version.hpp"

PYBIND11_MODULE(_gouge, m) {
  namespace gp = gouge::python;
  m.doc() = "gouge: friction of granular fault gouge (Hatano 2009) -- the C++ libraries behind the package gouge";
  m.attr("__version__") = std::string(gouge::version);
  m.attr("git_revision") = std::string(gouge::git_revision);
  gp::bind_errors(m);
  auto friction = m.def_submodule("friction", "Friction laws of gouge::friction, evaluated on numpy arrays.");
  gp::bind_friction(friction);
  auto slider = m.def_submodule("slider", "The spring-block of gouge::slider: one slip, every method, the closed form.");
  gp::bind_slider(slider);
  auto analysis = m.def_submodule("analysis", "The fits of gouge::analysis on numpy arrays.");
  gp::bind_analysis(analysis);
  auto dem = m.def_submodule("dem", "A small DEM shear cell (gouge::dem::Simulation) for exploring.");
  gp::bind_dem(dem);
}
