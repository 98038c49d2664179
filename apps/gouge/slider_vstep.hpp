// SPDX-License-Identifier: MIT
// `gouge slider velocity-step` (apps/gouge/slider_vstep.cpp), registered under `gouge slider`.
#pragma once

#include <CLI/CLI.hpp>

namespace gouge::cli {

CLI::App* add_velocity_step_command(CLI::App& slider);

}  // namespace gouge::cli
