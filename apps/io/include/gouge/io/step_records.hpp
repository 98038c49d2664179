// SPDX-License-Identifier: MIT
// The JSON of a velocity-step run (`gouge dem step`): one realization's record (records.json), the resumable
// checkpoint (DIR/step.checkpoint), and the fits of fit.json.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "gouge/analysis/fits.hpp"
#include "gouge/dem/simulation.hpp"
#include "gouge/experiments/step_run.hpp"
#include "gouge/experiments/velocity_step.hpp"

namespace gouge::io {

// One realization as JSON and back (an empty velocity-profile bin is NaN in C++, null in JSON). The momentum-
// balance keys are optional: records without them (older runs, imports) read back with them empty.
[[nodiscard]] nlohmann::json step_record_json(const experiments::StepRecord& r);
[[nodiscard]] experiments::StepRecord step_record_from_json(const nlohmann::json& j);

// DIR/step.checkpoint, written atomically: a magic line, the JSON length, the JSON state (records, tau_guess,
// wall_seconds, has_sim), then the engine's own checkpoint of the layer when sim is given.
void save_step_checkpoint(const std::filesystem::path& dir, const nlohmann::json& state, const dem::Simulation* sim);
// The state of an interrupted run from DIR/step.checkpoint and its wall time so far; a file that is not such a
// checkpoint, or is damaged, is refused (InputError naming it and what is wrong).
[[nodiscard]] experiments::StepRunState load_step_checkpoint(const std::filesystem::path& dir, double& seconds);

// One exponential with every parameter (y1, y2 named after the quantity: mu1, mu2 or v1, v2) and whether it is
// resolved.
[[nodiscard]] nlohmann::json relaxation_json(const analysis::RelaxationFit& f, bool resolved, const std::string& name);
// The two-relaxation fit of mu: every parameter, chi2, and whether each scale is resolved; null without a fit.
[[nodiscard]] nlohmann::json two_relaxation_json(const experiments::StepFit& f, const experiments::StepCurve& c);

// A JSON file of a run directory; a file that is not JSON is an InputError naming flag, dir and the file.
[[nodiscard]] nlohmann::json read_run_json(const std::filesystem::path& file, const std::string& flag,
                                           const std::string& dir);

}  // namespace gouge::io
