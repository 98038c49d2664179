// SPDX-License-Identifier: MIT
// Shared by the friction and slider bindings: a law's parameters as a dict and its repr, from its parameter table.
#pragma once

#include <string>
#include <variant>

#include "bindings.hpp"
#include "gouge/friction/any_law.hpp"

namespace gouge::python {

// {"name": ..., <parameter>: value, ...} of a described law.
template <class L>
py::dict law_dict(const L& law) {
  py::dict d;
  d["name"] = std::string(L::name);
  for (const auto& p : L::parameters()) d[py::str(std::string(p.name))] = law.*p.value;
  return d;
}

// The same for the alternative a variant holds.
template <class Variant>
py::dict variant_dict(const Variant& v) {
  return std::visit([](const auto& l) { return law_dict(l); }, v);
}

// "Power(mu0=0.3, s=0.2, phi=0.3)" with the Python class name.
template <class L>
std::string law_repr(const char* class_name, const L& law) {
  std::string out = std::string(class_name) + "(";
  bool first = true;
  for (const auto& p : L::parameters()) {
    out += (first ? "" : ", ") + std::string(p.name) + "=" + shortest(law.*p.value);
    first = false;
  }
  return out + ")";
}

}  // namespace gouge::python
