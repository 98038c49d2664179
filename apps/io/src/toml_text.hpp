// SPDX-License-Identifier: MIT
// A TOML value as the user wrote it, for messages (internal to gouge::io: toml11 never appears in a public header).
#pragma once

#include <filesystem>
#include <sstream>
#include <string>

#include <toml.hpp>

#include "gouge/io/errors.hpp"

namespace gouge::io::detail {

inline std::string toml_text(const toml::value& v) {
  std::ostringstream os;
  os << v;
  std::string s = os.str();
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

// A TOML file of the given kind ("campaign", "sweep"); InputError "KIND file 'FILE' does not exist or is not a
// file" or "... is not valid TOML: why".
inline toml::value parse_toml_file(const std::filesystem::path& file, const std::string& kind) {
  if (!std::filesystem::is_regular_file(file))
    throw InputError(kind + " file '" + file.string() + "' does not exist or is not a file");
  try {
    return toml::parse(file.string());
  } catch (const std::exception& e) {
    throw InputError(kind + " file '" + file.string() + "' is not valid TOML: " + e.what());
  }
}

}  // namespace gouge::io::detail
