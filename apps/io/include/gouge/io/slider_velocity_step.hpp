// SPDX-License-Identifier: MIT
// The scene of `gouge slider velocity-step` (friction.* and step.* keys to gouge::slider's StepLaw and StepSweep)
// and its outputs: velocity_step.csv, relaxation.csv and velocity_step.json.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "gouge/analysis/fits.hpp"
#include "gouge/io/config.hpp"
#include "gouge/io/errors.hpp"
#include "gouge/slider/velocity_step.hpp"

namespace gouge::io {

// The key table of `gouge slider velocity-step --help`.
[[nodiscard]] std::string velocity_step_keys_help();

// The laws (friction.evolution, or every evolution law with compare) and the sweep, every key checked with its
// range (the laws' by gouge::slider's validate_law) and unknown keys refused: InputError naming key and value.
struct VelocityStepScene {
  std::vector<slider::StepLaw> laws;
  slider::StepSweep sweep;
};
[[nodiscard]] VelocityStepScene read_velocity_step_scene(Config& cfg, bool compare);

// One step of the sweep with the exponential fitted to its mu(slip).
struct VelocityStepRow {
  std::string law;
  slider::StepPoint point;
  analysis::RelaxationFit fit;
};

// DIR/velocity_step.csv (evolution,V1,V2,D_fit,D_fit_err,D_expected,D_fit_over_expected,r_squared),
// DIR/relaxation.csv (evolution,V2,slip,t,mu; every 4th sample) and DIR/velocity_step.json (every key used,
// compare, version and git revision), as one OutputSet.
void write_velocity_step(const std::filesystem::path& dir, const std::vector<VelocityStepRow>& rows, const Config& cfg,
                         bool compare);

}  // namespace gouge::io
