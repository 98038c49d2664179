// SPDX-License-Identifier: MIT
// The group-by-group scaling of a sweep: weighted means and the PDG scale factor on hand-sized numbers, the
// exponents of synthetic power laws recovered group by group, and a sweep built on eq. 6 (tau = c H / sqrt(P),
// D_c = tau V2) giving a = 1, b = -1/2, h = 1 and its c.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include "gouge/analysis/sweep.hpp"

using namespace gouge::analysis;

TEST_CASE("weighted mean: inverse-variance weights, the plain mean without errors", "[analysis][sweep]") {
  const std::vector<Estimate> two{{1.0, 1.0}, {3.0, 1.0}};
  const Estimate m = weighted_mean(two);
  CHECK(m.value == Approx(2.0));
  CHECK(m.err == Approx(1.0 / std::sqrt(2.0)));
  // A ten times smaller error is a hundred times the weight.
  const std::vector<Estimate> skewed{{1.0, 0.1}, {3.0, 1.0}};
  CHECK(weighted_mean(skewed).value == Approx((100.0 * 1.0 + 3.0) / 101.0));
  // Estimates without a usable error take no weight beside those with one...
  const std::vector<Estimate> mixed{{1.0, 0.5}, {7.0, NAN}, {5.0, 0.0}};
  CHECK(weighted_mean(mixed).value == Approx(1.0));
  CHECK(weighted_mean(mixed).err == Approx(0.5));
  // ...and when none has one, the plain mean with no error.
  const std::vector<Estimate> none{{1.0, NAN}, {2.0, 0.0}, {6.0, NAN}};
  CHECK(weighted_mean(none).value == Approx(3.0));
  CHECK(std::isnan(weighted_mean(none).err));
  CHECK_THROWS_AS(weighted_mean(std::vector<Estimate>{}), FitError);
  CHECK(scatter_chi2(two, 2.0) == Approx(2.0));
  CHECK(scatter_chi2(mixed, 0.0) == Approx(4.0));  // only the one with err > 0
}

TEST_CASE("PDG scale factor: sqrt(chi2/dof) above 1, else 1, undefined without dof", "[analysis][sweep]") {
  CHECK(scale_factor(8.0, 2.0) == Approx(2.0));
  CHECK(scale_factor(1.0, 2.0) == 1.0);
  CHECK(std::isnan(scale_factor(3.0, 0.0)));
  CHECK(usable_errors(std::vector<double>{0.1, 2.0}));
  CHECK_FALSE(usable_errors(std::vector<double>{0.1, 0.0}));
  CHECK_FALSE(usable_errors(std::vector<double>{0.1, NAN}));
}

TEST_CASE("group exponents: each group's power law, combined; groups without two x skipped", "[analysis][sweep]") {
  std::vector<GroupPoint> pts;
  for (double x : {1.0, 2.0, 4.0, 8.0}) {
    pts.push_back({1.0, 0.0, x, 2.0 * std::pow(x, 0.5), 0.01 * 2.0 * std::pow(x, 0.5)});
    pts.push_back({2.0, 0.0, x, 3.0 * std::pow(x, 0.7), 0.02 * 3.0 * std::pow(x, 0.7)});
  }
  pts.push_back({3.0, 0.0, 5.0, 1.0, 0.1});    // one x only: no group
  pts.push_back({1.0, 0.0, 16.0, -1.0, 0.1});  // y <= 0: left out of its group
  const ExponentFit e = fit_group_exponent(pts);
  REQUIRE(e.groups.size() == 2);
  REQUIRE(e.groups[0].fit);
  REQUIRE(e.groups[1].fit);
  CHECK(e.groups[0].key1 == 1.0);
  CHECK(e.groups[0].points == 4);
  CHECK(e.groups[0].fit->a == Approx(0.5).epsilon(1e-9));
  CHECK(e.groups[1].fit->a == Approx(0.7).epsilon(1e-9));
  CHECK(e.groups[0].fit->A == Approx(2.0).epsilon(1e-9));
  REQUIRE(e.value);
  // The relative errors differ by two: the first group weighs four times the second.
  const double w0 = 1.0 / std::pow(e.groups[0].exponent_err, 2), w1 = 1.0 / std::pow(e.groups[1].exponent_err, 2);
  CHECK(w0 / w1 == Approx(4.0).epsilon(1e-6));
  CHECK(e.value->value == Approx((0.5 * w0 + 0.7 * w1) / (w0 + w1)));
  CHECK(e.value->err == Approx(1.0 / std::sqrt(w0 + w1)));
  // Exact data disagree between groups far beyond their errors: the scale factor says so.
  const Estimate ests[] = {{0.5, e.groups[0].exponent_err}, {0.7, e.groups[1].exponent_err}};
  CHECK(e.scale == Approx(std::sqrt(scatter_chi2(ests, e.value->value))));
  CHECK(e.scale > 10.0);
  CHECK(e.measured());
  CHECK_FALSE(e.failed());
}

TEST_CASE("group exponents: an unweighted pair has no error; no group, no exponent", "[analysis][sweep]") {
  const std::vector<GroupPoint> pair{{1.0, 0.0, 1.0, 1.0, NAN}, {1.0, 0.0, 4.0, 2.0, NAN}};
  const ExponentFit e = fit_group_exponent(pair);
  REQUIRE(e.groups.size() == 1);
  CHECK(e.groups[0].fit->a == Approx(0.5));
  CHECK(std::isnan(e.groups[0].exponent_err));
  REQUIRE(e.value);
  CHECK(e.value->value == Approx(0.5));
  CHECK(std::isnan(e.value->err));
  CHECK(std::isnan(e.scale));  // one group: no scatter to scale by
  const std::vector<GroupPoint> one_x{{1.0, 0.0, 2.0, 1.0, 0.1}, {1.0, 0.0, 2.0, 1.1, 0.1}};
  const ExponentFit none = fit_group_exponent(one_x);
  CHECK_FALSE(none.measured());
  CHECK_FALSE(none.value);
}

namespace {
// A sweep on eq. 6: tau = c H / sqrt(P), D_c = tau V2, with relative errors rel on D_c and tau and noise of
// that size (noise = 0: exact).
std::vector<SweepCase> eq6_sweep(double c, double rel, double noise, std::mt19937_64& rng) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<SweepCase> cases;
  for (double H : {6.0, 12.0, 24.0})
    for (double P : {1e-3, 1e-2})
      for (double V2 : {3e-3, 1e-2, 3e-2}) {
        const double truth = c * H / std::sqrt(P), tau = truth * (1.0 + noise * gauss(rng));
        const Relaxation r{tau * V2, rel * truth * V2, tau, rel * truth};  // errors of the truth, as measured
        cases.push_back({V2, P, H, H * 1.01, 0.01, r});
      }
  return cases;
}
}  // namespace

TEST_CASE("sweep scaling: a sweep on eq. 6 gives a = 1, b = -1/2, h = 1 and its c", "[analysis][sweep]") {
  std::mt19937_64 rng(7);
  const std::vector<SweepCase> cases = eq6_sweep(0.3, 0.05, 0.0, rng);
  const SweepScaling f = fit_sweep_scaling(cases);
  REQUIRE(f.a.value);
  REQUIRE(f.b.value);
  REQUIRE(f.h.value);
  REQUIRE(f.c.fit);
  CHECK(f.a.groups.size() == 6);  // (P, H) groups, three V2 each
  CHECK(f.b.groups.size() == 3);  // H groups, two P each
  CHECK(f.h.groups.size() == 2);  // P groups, three H each
  CHECK(f.a.value->value == Approx(1.0).epsilon(1e-9));
  CHECK(f.b.value->value == Approx(-0.5).epsilon(1e-9));
  CHECK(f.h.value->value == Approx(1.0).epsilon(1e-9));
  // H2 = 1.01 H_target: c of tau = c H2 / sqrt(P) is c / 1.01.
  CHECK(f.c.fit->A == Approx(0.3 / 1.01).epsilon(1e-9));
  CHECK(f.c.weighted);
  CHECK(f.c.points == 18);
  CHECK(f.c.scale == 1.0);  // exact data: chi2 = 0
  const std::vector<SweepState> states = sweep_states(cases);
  REQUIRE(states.size() == 6);
  CHECK(states[0].P == 1e-3);
  CHECK(states[0].H_target == 6.0);
  CHECK(states[0].tau.value == Approx(0.3 * 6.0 / std::sqrt(1e-3)));
  CHECK(states[0].H2.value == Approx(6.06));
  CHECK(states[0].H2.err == Approx(0.01 / std::sqrt(3.0)));
}

TEST_CASE("sweep scaling: noisy cases give errors that cover the truth and chi2/dof near 1", "[analysis][sweep]") {
  std::mt19937_64 rng(11);
  int covered = 0, a_covered = 0;
  double chi2_dof = 0.0;
  const int trials = 200;
  for (int t = 0; t < trials; ++t) {
    const SweepScaling f = fit_sweep_scaling(eq6_sweep(0.3, 0.05, 0.05, rng));
    REQUIRE(f.c.fit);
    REQUIRE(f.a.value);
    if (std::abs(f.c.fit->A - 0.3 / 1.01) < f.c.fit->A_err) ++covered;
    if (std::abs(f.a.value->value - 1.0) < f.a.value->err) ++a_covered;
    chi2_dof += f.c.fit->quality.chi2 / f.c.fit->quality.dof / trials;
  }
  // One standard error covers 68 % of the trials (binomial spread at 200 trials: +- 3.3 %), and the errors
  // describe the scatter: chi2/dof of c's fit near 1 (its spread over 200 trials of 17 dof: +- 0.025).
  CHECK(covered > 0.58 * trials);
  CHECK(covered < 0.78 * trials);
  CHECK(a_covered > 0.58 * trials);
  CHECK(a_covered < 0.78 * trials);
  CHECK(chi2_dof == Approx(1.0).margin(0.1));
}

TEST_CASE("sweep scaling: cases without the relaxation leave it unmeasured", "[analysis][sweep]") {
  std::mt19937_64 rng(3);
  std::vector<SweepCase> cases = eq6_sweep(0.3, 0.05, 0.0, rng);
  for (SweepCase& c : cases) c.relaxation = {};
  const SweepScaling f = fit_sweep_scaling(cases);
  CHECK_FALSE(f.a.measured());
  CHECK_FALSE(f.b.measured());
  CHECK_FALSE(f.c.fit);
  CHECK_FALSE(f.c.error.empty());
  CHECK(f.c.points == 0);
}

TEST_CASE("with_slip_error: tau's error follows D_c's through tau = D_c / V2", "[analysis][sweep]") {
  const Relaxation r = with_slip_error({0.2, 0.01, 20.0, 1.0}, 0.01, 0.04);
  CHECK(r.D_c == 0.2);
  CHECK(r.D_c_err == 0.04);
  CHECK(r.tau == 20.0);
  CHECK(r.tau_err == Approx(4.0));
}
