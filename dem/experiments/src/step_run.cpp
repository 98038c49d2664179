// SPDX-License-Identifier: MIT
// The realization loop of a velocity-step run and the numbers of its summary (see step_run.hpp).
#include "gouge/experiments/step_run.hpp"

#include <algorithm>
#include <cmath>

#include "gouge/friction/granular.hpp"

namespace gouge::experiments {

std::uint64_t realization_seed(std::uint64_t scene_seed, const StepOptions& o, int r) {
  return o.independent_seeds ? scene_seed + static_cast<std::uint64_t>(r) : scene_seed;
}

const char* phase_name(StepPhase phase) { return phase == StepPhase::preparing ? "preparation" : "recording"; }

StepRunFailure::StepRunFailure(int realization, StepPhase phase, const std::string& why)
    : dem::PhysicsFailure("velocity step, realization " + std::to_string(realization) + ", " + phase_name(phase) + ": " +
                          why),
      realization_(realization), phase_(phase), why_(why) {}

void run_realizations(const dem::Scene& scene, const StepOptions& o, StepRunState& state, const StepRunEvents& events) {
  validate(o);
  while (static_cast<int>(state.records.size()) < o.realizations) {
    const int r = static_cast<int>(state.records.size());
    StepPhase phase = StepPhase::preparing;
    try {
      if (!state.layer) {
        if (events.progress) events.progress(phase, state);
        dem::Scene layer_scene = scene;
        layer_scene.seed = realization_seed(scene.seed, o, r);
        state.layer.emplace(prepare_steady(layer_scene, o));
        if (state.tau_guess == 0.0) state.tau_guess = tau_guess(*state.layer, o);
        if (events.checkpoint) events.checkpoint(state);
      }
      phase = StepPhase::recording;
      if (events.progress) events.progress(phase, state);
      StepRecord rec = record_step(*state.layer, o, state.tau_guess);
      state.records.push_back(std::move(rec));
    } catch (const StepRunFailure&) {
      throw;
    } catch (const dem::PhysicsFailure& e) {
      // The layer that failed is not a state to continue from: state keeps the completed realizations.
      state.layer.reset();
      throw StepRunFailure(r + 1, phase, e.what());
    }
    if (o.independent_seeds) state.layer.reset();
    if (events.checkpoint) events.checkpoint(state);
  }
}

bool resolved(const analysis::RelaxationFit& f, double x_end) { return f.D_c < x_end && f.D_c_err < f.D_c; }

namespace {
bool scale_resolved(double D, double D_err, double A, double A_err, double x_end) {
  return D < x_end && D_err < D && std::abs(A) > 2 * A_err;
}

// Standard error over realizations of a per-realization scalar (0 for one realization).
double before_err(const std::vector<StepRecord>& records, double StepRecord::*field) {
  const double n = static_cast<double>(records.size());
  if (records.size() < 2) return 0.0;
  double mean = 0.0, var = 0.0;
  for (const auto& r : records) mean += r.*field / n;
  for (const auto& r : records) var += (r.*field - mean) * (r.*field - mean) / (n - 1.0);
  return std::sqrt(var / n);
}

MeanError wait_drift(const std::vector<StepRecord>& records, std::vector<double> StepRecord::*field) {
  std::vector<double> d;
  for (const auto& r : records) {
    const auto& w = r.*field;
    const std::size_t n = w.size(), a = n / 2, b = (3 * n) / 4;
    if (n < 4 || b <= a || n <= b) continue;
    double q3 = 0.0, q4 = 0.0;
    for (std::size_t k = a; k < b; ++k) q3 += w[k] / static_cast<double>(b - a);
    for (std::size_t k = b; k < n; ++k) q4 += w[k] / static_cast<double>(n - b);
    d.push_back(q4 - q3);
  }
  if (d.empty()) return {};
  const double n = static_cast<double>(d.size());
  double mean = 0.0, var = 0.0;
  for (double v : d) mean += v / n;
  for (double v : d) var += (v - mean) * (v - mean) / std::max(1.0, n - 1.0);
  return {mean, d.size() > 1 ? std::sqrt(var / n) : 0.0};
}
}  // namespace

bool fast_resolved(const analysis::TwoRelaxationFit& t, double x_end) {
  return scale_resolved(t.D_fast, t.D_fast_err, t.A_fast, t.A_fast_err, x_end);
}
bool slow_resolved(const analysis::TwoRelaxationFit& t, double x_end) {
  return scale_resolved(t.D_slow, t.D_slow_err, t.A_slow, t.A_slow_err, x_end);
}

StepSummary summarize_step(const std::vector<StepRecord>& records, const StepCurve& curve, const StepFit& fit,
                           const StepOptions& o, const dem::Scene& scene) {
  StepSummary s;
  s.mu_before_err = before_err(records, &StepRecord::mu_before);
  s.H_before_err = before_err(records, &StepRecord::H_before);
  s.mu_wait_drift = wait_drift(records, &StepRecord::wait_mu);
  s.H_wait_drift = wait_drift(records, &StepRecord::wait_H);
  s.wait_slip = o.V1 * static_cast<double>(wait_steps(o, fit.tau_guess, scene.dt)) * scene.dt;
  // DEM units: the grain diameter d = 1.
  s.I1 = friction::inertial_number(o.V1, curve.H_before, 1.0, scene.m, scene.P);
  s.I2 = friction::inertial_number(o.V2, fit.H.y_inf, 1.0, scene.m, scene.P);
  if (!curve.x.empty()) {
    const double x_end = curve.x.back();
    s.mu_resolved = resolved(fit.mu, x_end);
    s.H_resolved = resolved(fit.H, x_end);
    s.mu_peak_resolved = resolved(fit.mu_peak, x_end);
    s.mu_bottom_resolved = fit.has_momentum && resolved(fit.mu_bottom, x_end);
    s.v_mean_resolved = fit.has_momentum && resolved(fit.v_mean, x_end);
  }
  return s;
}

StepAnalysis analyse_step(const std::vector<StepRecord>& records, const StepCurve& curve, const StepOptions& options,
                          const dem::Scene& scene, double tau_guess) {
  StepAnalysis a;
  a.fit = fit_step(curve, options.V2, tau_guess);
  a.summary = summarize_step(records, curve, a.fit, options, scene);
  a.jackknife = jackknife_step(records, options.V2, tau_guess);
  return a;
}

}  // namespace gouge::experiments
