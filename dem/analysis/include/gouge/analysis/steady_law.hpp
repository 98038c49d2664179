// SPDX-License-Identifier: MIT
// The steady-state friction mu_ss(I) from measured steady points: the power law mu_ss = mu0 + s I^phi
// (Hatano 2009 eq. 14) with a verdict on whether its three parameters are determined, and the GDR MiDi form
// for comparison; and the steady points a sweep of velocity steps carries (before and after each step).
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "gouge/analysis/fits.hpp"

namespace gouge::analysis {

/// A steady state: the inertial number I = V/H sqrt(m/(P d)), mu there and its standard error.
struct SteadyPoint {
  double I = 0.0, mu = 0.0, mu_err = 0.0;
};

/// The steady segments of one velocity step: before it at V1 (I1, mu_before) and after it at V2 (I2, mu2);
/// NaN or I <= 0 where not measured.
struct StepSteadyStates {
  double I1 = 0.0, mu_before = 0.0, mu_before_err = 0.0;
  double I2 = 0.0, mu2 = 0.0, mu2_err = 0.0;
};
/// Which segment a point of step_steady_points came from.
enum class StepSegment { after, before };
struct StepSteadyPoint {
  std::size_t step = 0;  // index into the steps given
  StepSegment segment = StepSegment::after;
  SteadyPoint point;
};
/// The measured steady points of the steps, in order: each step's after-point, then its before-point.
[[nodiscard]] std::vector<StepSteadyPoint> step_steady_points(std::span<const StepSteadyStates> steps);

/// Points either form needs: three parameters and one degree of freedom.
inline constexpr std::size_t steady_law_min_points = 4;

/// Both forms fitted to the same points.
struct SteadyLawFit {
  std::size_t points = 0;
  /// Enough points to fit (steady_law_min_points); with fewer, neither form is fitted and the errors say why.
  [[nodiscard]] bool measured() const noexcept { return points >= steady_law_min_points; }
  bool weighted = false;                // every mu_err is usable (finite, > 0); otherwise both fits are unweighted
  std::optional<OffsetPowerFit> power;  // mu0 + s I^phi; empty when the fit failed (power_error says why)
  std::string power_error;
  /// Every parameter of the power law known to better than 100 %: with few distinct I, mu0, s and phi trade
  /// off (phi -> 0 with s -> infinity is a logarithm) and the fit is degenerate.
  bool well_determined = false;
  std::optional<MidiFit> midi;  // mu_1 + (mu_2 - mu_1) / (1 + I0 / I)
  std::string midi_error;
};
[[nodiscard]] SteadyLawFit fit_steady_law(std::span<const SteadyPoint> points);

}  // namespace gouge::analysis
