// SPDX-License-Identifier: MIT
// What the fits conclude: the flags of unresolved fits, the steady power law with its reason for failing, and
// the relaxation law a hypothesis comparison names.
#include <catch2/catch.hpp>

#include <cmath>

#include "gouge/analysis/fit_outcomes.hpp"

namespace ga = gouge::analysis;

TEST_CASE("scaling_flags: a failed group fit of an exponent and c unresolved, naming the source", "[fit_outcomes]") {
  ga::SweepScaling f;
  f.a.groups.push_back({1e-3, 6.0, ga::PowerLawFit{}, 0.1, 3, ""});
  f.b.groups.push_back({6.0, 1.0, std::nullopt, ga::not_measured, 2, "fit_power_law: data contain NaN or inf"});
  f.c.points = 4;
  f.c.error = "no case with tau";
  const auto flags = ga::scaling_flags(f, "mu_slow");
  REQUIRE(flags.size() == 2);
  CHECK(flags[0].fit == "b");
  CHECK(flags[0].problem == "failed");
  CHECK(flags[0].detail == "--tau mu_slow: a group fit failed: fit_power_law: data contain NaN or inf");
  CHECK(flags[1].fit == "c");
  CHECK(flags[1].problem == "unresolved");
  CHECK(flags[1].detail == "--tau mu_slow: no case with tau");
  // c without any point is not measured, not flagged.
  f.c.points = 0;
  CHECK(ga::scaling_flags(f, "H").size() == 1);
}

TEST_CASE("steady_law_flag: degenerate with the numbers, unresolved with the reason, else none", "[fit_outcomes]") {
  ga::SteadyLawFit f;
  f.points = 5;
  f.power = ga::OffsetPowerFit{};
  f.power->mu0 = 0.3, f.power->mu0_err = 0.5, f.power->s = 1.0, f.power->s_err = 0.25, f.power->phi = 0.5,
  f.power->phi_err = 0.1;
  f.well_determined = true;
  CHECK_FALSE(ga::steady_law_flag(f));
  f.well_determined = false;
  const auto degenerate = ga::steady_law_flag(f);
  REQUIRE(degenerate);
  CHECK(degenerate->problem == "degenerate");
  CHECK(degenerate->detail ==
        "mu0 = 0.3 +- 0.5, s = 1 +- 0.25, phi = 0.5 +- 0.1: a parameter is not known to better than 100 % (too few distinct "
        "I)");
  f.power.reset();
  f.power_error = "did not converge";
  const auto unresolved = ga::steady_law_flag(f);
  REQUIRE(unresolved);
  CHECK(unresolved->fit == "mu_ss");
  CHECK(unresolved->problem == "unresolved");
  CHECK(unresolved->detail == "did not converge");
  f.points = 3;  // too few points: not measured, not flagged
  CHECK_FALSE(ga::steady_law_flag(f));
}

TEST_CASE("fit_steady_power: the law recovered, fewer than 4 points and a fit error as reasons", "[fit_outcomes]") {
  std::vector<ga::SteadyPoint> points;
  for (double I : {1e-4, 1e-3, 3e-3, 1e-2, 3e-2, 1e-1}) points.push_back({I, 0.35 + 0.8 * std::pow(I, 0.6), 1e-4});
  const ga::SteadyPowerOutcome ok = ga::fit_steady_power(points);
  REQUIRE(ok.fit);
  CHECK(ok.error.empty());
  CHECK(ok.fit->mu0 == Approx(0.35).margin(1e-6));
  CHECK(ok.fit->s == Approx(0.8).epsilon(1e-4));
  CHECK(ok.fit->phi == Approx(0.6).epsilon(1e-4));
  const std::vector<ga::SteadyPoint> three(points.begin(), points.begin() + 3);
  const ga::SteadyPowerOutcome few = ga::fit_steady_power(three);
  CHECK_FALSE(few.fit);
  CHECK(few.error == "fewer than 4 points");
  points[2].mu_err = 0.0;  // every point is weighted by its error: a zero error cannot be
  const ga::SteadyPowerOutcome bad = ga::fit_steady_power(points);
  CHECK_FALSE(bad.fit);
  CHECK(bad.error.find("sigma") != std::string::npos);
}

namespace {
ga::HypothesisComparison comparison(ga::Verdict v) {
  ga::HypothesisComparison h;
  h.A.values = {{0.12, 0.01}};
  h.B.values = {{0.4, 0.02}};
  h.mixed.values = {{0.3, 0.03}, {0.05, 0.005}};
  h.verdict = v;
  h.explanation = "the tests";
  return h;
}
}  // namespace

TEST_CASE("relaxation_law: the verdict's model with the jackknife's errors where it has them", "[fit_outcomes]") {
  const ga::RelaxationLaw none = ga::relaxation_law(std::nullopt, std::nullopt, "mu.1");
  CHECK(none.model.empty());
  CHECK(none.verdict.empty());
  CHECK(none.why == "too few usable cases of mu.1 to test the hypotheses");

  ga::JackknifeResult jk;
  jk.error = {0.02, std::nullopt, 0.04, std::nullopt};
  const ga::RelaxationLaw time = ga::relaxation_law(comparison(ga::Verdict::time_controlled), jk, "mu.1");
  CHECK(time.model == "time-controlled");
  CHECK(time.verdict == "time_controlled");
  REQUIRE(time.c);
  CHECK_FALSE(time.k);
  CHECK(time.c->value == 0.12);
  CHECK(time.c->err == 0.02);  // the jackknife's
  CHECK(time.why == "the slip-controlled hypothesis is rejected and the time-controlled one is not: the tests");

  const ga::RelaxationLaw slip = ga::relaxation_law(comparison(ga::Verdict::slip_controlled), jk, "mu.1");
  CHECK(slip.model == "slip-controlled");
  REQUIRE(slip.k);
  CHECK_FALSE(slip.c);
  CHECK(slip.k->value == 0.4);
  CHECK(slip.k->err == 0.02);  // no jackknife error of k_B: the fit's

  for (const ga::Verdict v : {ga::Verdict::mixed, ga::Verdict::indistinguishable, ga::Verdict::none}) {
    const ga::RelaxationLaw mixed = ga::relaxation_law(comparison(v), std::nullopt, "mu.1");
    CHECK(mixed.model == "mixed");
    REQUIRE(mixed.k);
    REQUIRE(mixed.c);
    CHECK(mixed.k->value == 0.3);
    CHECK(mixed.k->err == 0.03);
    CHECK(mixed.c->value == 0.05);
    CHECK(mixed.c->err == 0.005);
    CHECK(mixed.why.rfind("verdict '" + std::string(ga::verdict_name(v)) + "': the two-term law", 0) == 0);
  }
  const ga::RelaxationLaw mixed_jk = ga::relaxation_law(comparison(ga::Verdict::mixed), jk, "mu.1");
  CHECK(mixed_jk.k->err == 0.04);
  CHECK(mixed_jk.c->err == 0.005);
}
