// SPDX-License-Identifier: MIT
// What the fits of a sweep or a campaign conclude, as data: the flags of fits that ran but did not resolve, the
// steady power law mu_ss = mu0 + s I^phi (eq. 14) with its failure kept as a reason, and the relaxation law a
// hypothesis comparison supports (time-controlled, eq. 6; slip-controlled; or the two-term law).
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "gouge/analysis/fits.hpp"
#include "gouge/analysis/jackknife.hpp"
#include "gouge/analysis/scaling.hpp"
#include "gouge/analysis/steady_law.hpp"
#include "gouge/analysis/sweep.hpp"

namespace gouge::analysis {

/// A fit that ran but did not resolve: which (a, b, h, c, mu_ss), the problem ("failed", "unresolved",
/// "degenerate") and a sentence saying why.
struct FitFlag {
  std::string fit, problem, detail;
};

/// The flags of one relaxation source's scaling (source names it in the detail, "--tau SOURCE: ..."): every
/// group fit of a, b or h that failed, and c unresolved although some case measured tau.
[[nodiscard]] std::vector<FitFlag> scaling_flags(const SweepScaling& f, std::string_view source);

/// The flag of the steady law, if any: "degenerate" when the power law fitted but a parameter is not known to
/// better than 100 %, "unresolved" when enough points were there and the fit failed.
[[nodiscard]] std::optional<FitFlag> steady_law_flag(const SteadyLawFit& f);

/// The power law mu_ss = mu0 + s I^phi weighted by every mu_err, or why not: fewer than steady_law_min_points
/// points ("fewer than 4 points"), or the FitError's message.
struct SteadyPowerOutcome {
  std::optional<OffsetPowerFit> fit;
  std::string error;
};
[[nodiscard]] SteadyPowerOutcome fit_steady_power(std::span<const SteadyPoint> points);

/// The relaxation law of a measure's hypothesis comparison. verdict time_controlled -> model "time-controlled"
/// with c from A; slip_controlled -> "slip-controlled" with k from B; any other verdict -> "mixed",
/// D = k H + c V2 H sqrt(m/(P d)) with both from the two-term fit. A coefficient's error is the jackknife's
/// (hypotheses_jackknife of c_A, k_B, k_mixed, c_mixed) where it has one, else the fit's. Without a
/// comparison the model is empty and why says so.
struct RelaxationLaw {
  std::string verdict;  // verdict_name; empty without a comparison
  std::string model;    // empty: undetermined
  std::optional<Estimate> c, k;
  std::string why;
};
[[nodiscard]] RelaxationLaw relaxation_law(const std::optional<HypothesisComparison>& comparison,
                                           const std::optional<JackknifeResult>& jackknife, std::string_view measure);

}  // namespace gouge::analysis
