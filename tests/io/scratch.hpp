// SPDX-License-Identifier: MIT
// A fresh scratch directory for a gouge::io test: TMPDIR/gouge_test_io_NAME, emptied and created.
#pragma once

#include <filesystem>
#include <string>

namespace gouge::io::test {

inline std::filesystem::path scratch_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("gouge_test_io_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace gouge::io::test
