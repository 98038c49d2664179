// SPDX-License-Identifier: MIT
// A TOML value as the user wrote it, for messages (internal to gouge::io: toml11 never appears in a public header).
#pragma once

#include <sstream>
#include <string>

#include <toml.hpp>

namespace gouge::io::detail {

inline std::string toml_text(const toml::value& v) {
  std::ostringstream os;
  os << v;
  std::string s = os.str();
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

}  // namespace gouge::io::detail
