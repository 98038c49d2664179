// SPDX-License-Identifier: MIT
// The [step] keys of a velocity-step scene (`gouge dem step`; also `gouge dem export-lammps`).
#pragma once

#include <gouge/experiments/velocity_step.hpp>

#include "config.hpp"

namespace gouge::cli {

// Reads every step.* key with its type and range checked (apps/gouge/dem_step_cmd.cpp); throws InputError.
experiments::StepOptions read_step_options(Config& cfg);

}  // namespace gouge::cli
