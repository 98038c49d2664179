// SPDX-License-Identifier: MIT
// The [step] keys of a velocity-step scene (`gouge dem step`; also `gouge dem sweep`, `gouge dem export-lammps`).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <gouge/experiments/velocity_step.hpp>

#include <gouge/io/config.hpp>
#include "dem_scene.hpp"

namespace gouge::cli {

// Reads every step.* key with its type and range checked, then experiments::validate (its field named as the
// key, step.FIELD); throws InputError.
experiments::StepOptions read_step_options(io::Config& cfg);

// A step scene resolved: the scene file (if any) with the overrides, its [step] keys and its engine keys, every
// key checked and unknown keys refused (InputError, one message). Touches no file besides the scene.
struct ResolvedStep {
  io::Config cfg;
  experiments::StepOptions options;
  DemRunSpec spec;
};
ResolvedStep resolve_step_scene(const std::optional<std::filesystem::path>& scene, const std::vector<std::string>& overrides);

}  // namespace gouge::cli
