// SPDX-License-Identifier: MIT
// Where the gouge binary finds the plotting scripts of examples/ (examples/plot_*.py and their plotting.py).
#pragma once

#include <filesystem>
#include <string>
#include <system_error>

#ifndef GOUGE_SOURCE_DIR
#define GOUGE_SOURCE_DIR ""
#endif
#ifndef GOUGE_INSTALL_DATADIR
#define GOUGE_INSTALL_DATADIR "share"
#endif

namespace gouge::cli {

/// The script examples/`name`: beside an installed gouge (PREFIX/bin/gouge finds
/// PREFIX/DATADIR/gouge/examples/`name`, which `cmake --install` writes) if it is there, else in the source tree
/// that this binary was built from (a build-tree binary).
inline std::string example_script(const std::string& name) {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::filesystem::path installed = exe.parent_path().parent_path() / GOUGE_INSTALL_DATADIR / "gouge" / "examples" /
                                            name;
    if (std::filesystem::is_regular_file(installed, ec)) return installed.string();
  }
  return std::string(GOUGE_SOURCE_DIR) + "/examples/" + name;
}

}  // namespace gouge::cli
