// SPDX-License-Identifier: MIT
// The files of the gouge::io tests: a file's text, and a fresh scratch directory under the system's temporary one.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace gouge::io::test {

inline std::string text_of(const std::filesystem::path& p) {
  std::ifstream is(p);
  std::ostringstream os;
  os << is.rdbuf();
  return os.str();
}

// DIR = TMP/gouge_test_io_NAME, removed with what it holds (not created).
inline std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("gouge_test_io_" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

}  // namespace gouge::io::test
