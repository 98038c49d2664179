// SPDX-License-Identifier: MIT
// A velocity-step run (`gouge dem step`): the realization loop with its seed rule, resumable from a state a
// caller checkpoints, and the per-run numbers of its summary (errors of the pre-step means, the wait's drift,
// the inertial numbers, which fits are resolved).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "gouge/dem/errors.hpp"
#include "gouge/dem/scene.hpp"
#include "gouge/dem/simulation.hpp"
#include "gouge/experiments/velocity_step.hpp"

namespace gouge::experiments {

// The seed of the layer that realization r (from 0) runs on: the scene's seed, plus r with
// options.independent_seeds (every realization a fresh layer); without it every realization is a further
// step on the one layer prepared from the scene's seed.
[[nodiscard]] std::uint64_t realization_seed(std::uint64_t scene_seed, const StepOptions& options, int r);

// A run in progress, which is what a checkpoint of it holds: the completed realizations, the layer at V1
// ready for the next one (empty before the first preparation and, with independent seeds, between
// realizations), and the run's tau_guess (fixed by the first preparation, so that every realization has the
// same sample grid; 0 until then).
struct StepRunState {
  std::vector<StepRecord> records;
  std::optional<dem::Simulation> layer;
  double tau_guess = 0.0;
};

enum class StepPhase { preparing, recording };
[[nodiscard]] const char* phase_name(StepPhase phase);  // "preparation", "recording"

struct StepRunEvents {
  std::function<void(StepPhase, const StepRunState&)> progress;  // before each preparation and each record
  std::function<void(const StepRunState&)> checkpoint;           // after each preparation and each realization
};

// The engine failed during a run: where (realization from 1, phase) and why (the engine's message). The
// state passed to run_realizations still holds what was completed before the failure.
class StepRunFailure : public dem::PhysicsFailure {
 public:
  StepRunFailure(int realization, StepPhase phase, const std::string& why);
  [[nodiscard]] int realization() const noexcept { return realization_; }
  [[nodiscard]] StepPhase phase() const noexcept { return phase_; }
  [[nodiscard]] const std::string& why() const noexcept { return why_; }

 private:
  int realization_;
  StepPhase phase_;
  std::string why_;
};

// Runs realizations until state.records holds options.realizations of them, from wherever state stands (a
// new run is a default state): prepares a layer when there is none (prepare_steady on the scene with
// realization_seed), records a step on it (record_step), and with independent seeds drops the layer after
// each record. Throws dem::InvalidParameter for bad options and StepRunFailure when the engine fails.
void run_realizations(const dem::Scene& scene, const StepOptions& options, StepRunState& state,
                      const StepRunEvents& events = {});

// A relaxation fit is resolved when its D_c lies inside the recorded slip (x_end) and is known to better than
// 100 %: otherwise the data show a trend or noise, not an exponential.
[[nodiscard]] bool resolved(const analysis::RelaxationFit& fit, double x_end);

// The two-relaxation fit's scales, each resolved when inside the record, its error below 100 % and its
// amplitude distinct from zero by 2 sigma.
[[nodiscard]] bool fast_resolved(const analysis::TwoRelaxationFit& fit, double x_end);
[[nodiscard]] bool slow_resolved(const analysis::TwoRelaxationFit& fit, double x_end);

// A mean and its standard error over realizations.
struct MeanError {
  double mean = 0.0, err = 0.0;
};

// The numbers of a run's summary besides the fits themselves.
struct StepSummary {
  double mu_before_err = 0.0, H_before_err = 0.0;  // standard errors over realizations (0 for one)
  // Stationarity of the wait at V1: per realization the mean of the last quarter of the wait trace minus that
  // of the third quarter (the second half is what mu_before averages); mean and standard error over
  // realizations. A drift within its error says the layer had reached its V1 state before the switch.
  MeanError mu_wait_drift, H_wait_drift;
  double wait_slip = 0.0;     // the slip of the wait at V1 [d]
  double I1 = 0.0, I2 = 0.0;  // inertial numbers before (H_before) and after (H2 of the fit) the switch
  bool mu_resolved = false, H_resolved = false, mu_peak_resolved = false;
  bool mu_bottom_resolved = false, v_mean_resolved = false;  // with the momentum balance
};

[[nodiscard]] StepSummary summarize_step(const std::vector<StepRecord>& records, const StepCurve& curve, const StepFit& fit,
                                         const StepOptions& options, const dem::Scene& scene);

// A finished run's analysis of its averaged curve (curve = average(records, options.profile_bins)): the fits
// (fit_step), the summary's numbers (summarize_step) and the errors over realizations (jackknife_step), with the
// run's tau_guess. Throws analysis::FitError when the fit of the curve fails.
struct StepAnalysis {
  StepFit fit;
  StepSummary summary;
  StepJackknife jackknife;
};
[[nodiscard]] StepAnalysis analyse_step(const std::vector<StepRecord>& records, const StepCurve& curve,
                                        const StepOptions& options, const dem::Scene& scene, double tau_guess);

}  // namespace gouge::experiments
