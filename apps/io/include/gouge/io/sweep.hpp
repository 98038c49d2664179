// SPDX-License-Identifier: MIT
// A sweep file (`gouge dem sweep`): the base step scene, the grid of scene keys to vary, the fixed keys and the
// axes' order, expanded into cases whose scenes are all checked before anything runs.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "gouge/experiments/sweep.hpp"

namespace gouge::io {

struct Sweep {
  std::filesystem::path scene;  // the base step scene (relative to the sweep file, resolved)
  experiments::SweepGrid grid;
  std::vector<experiments::SweepCase> cases;
};

// The key reference of a sweep file (`gouge dem sweep --help`).
[[nodiscard]] std::string sweep_help();

// Reads the sweep file, expands its grid and resolves every case's scene (resolve_step_scene); InputError names
// the key (and for a case's scene "sweep case ID: " before the scene's message).
[[nodiscard]] Sweep read_sweep(const std::filesystem::path& file);

}  // namespace gouge::io
