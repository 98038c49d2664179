// SPDX-License-Identifier: MIT
// The flags of the fits, the steady power law with its reason for failing, and the relaxation law a verdict names.
#include "gouge/analysis/fit_outcomes.hpp"

#include <charconv>
#include <cmath>
#include <utility>

namespace gouge::analysis {

namespace {

// The shortest decimal that reads back to v ("nan" for NaN), as every number in gouge's messages.
std::string shortest(double v) {
  if (std::isnan(v)) return "nan";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace

std::vector<FitFlag> scaling_flags(const SweepScaling& f, std::string_view source) {
  std::vector<FitFlag> flags;
  const std::string tau = "--tau " + std::string(source) + ": ";
  for (const auto& [name, e] : {std::pair<const char*, const ExponentFit*>{"a", &f.a}, {"b", &f.b}, {"h", &f.h}})
    for (const GroupExponent& g : e->groups)
      if (!g.fit) flags.push_back({name, "failed", tau + "a group fit failed: " + g.error});
  if (!f.c.fit && f.c.points > 0) flags.push_back({"c", "unresolved", tau + f.c.error});
  return flags;
}

std::optional<FitFlag> steady_law_flag(const SteadyLawFit& f) {
  if (f.power) {
    if (f.well_determined) return std::nullopt;
    const OffsetPowerFit& p = *f.power;
    return FitFlag{"mu_ss", "degenerate",
                   "mu0 = " + shortest(p.mu0) + " +- " + shortest(p.mu0_err) + ", s = " + shortest(p.s) + " +- " +
                       shortest(p.s_err) + ", phi = " + shortest(p.phi) + " +- " + shortest(p.phi_err) +
                       ": a parameter is not known to better than 100 % (too few distinct I)"};
  }
  if (f.measured()) return FitFlag{"mu_ss", "unresolved", f.power_error};
  return std::nullopt;
}

SteadyPowerOutcome fit_steady_power(std::span<const SteadyPoint> points) {
  if (points.size() < steady_law_min_points) return {std::nullopt, "fewer than 4 points"};
  std::vector<double> I, mu, mu_err;
  for (const SteadyPoint& p : points) I.push_back(p.I), mu.push_back(p.mu), mu_err.push_back(p.mu_err);
  try {
    return {fit_offset_power(I, mu, mu_err), ""};
  } catch (const FitError& e) {
    return {std::nullopt, e.what()};
  }
}

RelaxationLaw relaxation_law(const std::optional<HypothesisComparison>& comparison,
                             const std::optional<JackknifeResult>& jackknife, std::string_view measure) {
  RelaxationLaw law;
  if (!comparison) {
    law.why = "too few usable cases of " + std::string(measure) + " to test the hypotheses";
    return law;
  }
  const HypothesisComparison& h = *comparison;
  law.verdict = verdict_name(h.verdict);
  // The jackknife's error of quantity i (c_A, k_B, k_mixed, c_mixed) where it has one, else the fit's.
  const auto with_error = [&](std::size_t i, const Estimate& fit) {
    const bool jk = jackknife && i < jackknife->error.size() && jackknife->error[i];
    return Estimate{fit.value, jk ? *jackknife->error[i] : fit.err};
  };
  if (h.verdict == Verdict::time_controlled) {
    law.model = "time-controlled";
    law.c = with_error(0, h.A.values[0]);
    law.why = "the slip-controlled hypothesis is rejected and the time-controlled one is not: " + h.explanation;
  } else if (h.verdict == Verdict::slip_controlled) {
    law.model = "slip-controlled";
    law.k = with_error(1, h.B.values[0]);
    law.why = "the time-controlled hypothesis is rejected and the slip-controlled one is not: " + h.explanation;
  } else {
    // mixed, indistinguishable or none: the two-term law, which contains both, with both coefficients fitted.
    law.model = "mixed";
    law.k = with_error(2, h.mixed.values[0]);
    law.c = with_error(3, h.mixed.values[1]);
    law.why = "verdict '" + law.verdict +
              "': the two-term law D = k H + c V2 H sqrt(m/(P d)) with both coefficients fitted (" + h.explanation + ")";
  }
  return law;
}

}  // namespace gouge::analysis
