// SPDX-License-Identifier: MIT
// The steady law mu_ss(I) and the steady points of velocity steps.
#include "gouge/analysis/steady_law.hpp"

#include <cmath>

#include "gouge/analysis/sweep.hpp"

namespace gouge::analysis {

std::vector<StepSteadyPoint> step_steady_points(std::span<const StepSteadyStates> steps) {
  std::vector<StepSteadyPoint> points;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const StepSteadyStates& s = steps[k];
    if (std::isfinite(s.I2) && s.I2 > 0) points.push_back({k, StepSegment::after, {s.I2, s.mu2, s.mu2_err}});
    if (std::isfinite(s.I1) && s.I1 > 0) points.push_back({k, StepSegment::before, {s.I1, s.mu_before, s.mu_before_err}});
  }
  return points;
}

SteadyLawFit fit_steady_law(std::span<const SteadyPoint> points) {
  std::vector<double> I, mu, s;
  for (const SteadyPoint& p : points) {
    I.push_back(p.I);
    mu.push_back(p.mu);
    s.push_back(p.mu_err);
  }
  SteadyLawFit out;
  out.points = points.size();
  out.weighted = usable_errors(s);
  const std::span<const double> w = out.weighted ? std::span<const double>(s) : std::span<const double>{};
  try {
    const OffsetPowerFit& f = out.power.emplace(fit_offset_power(I, mu, w));
    out.well_determined = std::abs(f.mu0_err) < std::abs(f.mu0) && std::abs(f.s_err) < std::abs(f.s) &&
                          std::abs(f.phi_err) < std::abs(f.phi);
  } catch (const FitError& e) {
    out.power.reset();
    out.power_error = e.what();
  }
  try {
    out.midi = fit_midi(I, mu, w);
  } catch (const FitError& e) {
    out.midi_error = e.what();
  }
  return out;
}

}  // namespace gouge::analysis
