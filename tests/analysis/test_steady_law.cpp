// SPDX-License-Identifier: MIT
// mu_ss(I): a power law (eq. 14) over a decade range of I is recovered and called well determined; points at
// two values of I cannot fix three parameters and are called degenerate; the steady points of velocity steps
// come out in order, the unmeasured ones left out.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include "gouge/analysis/steady_law.hpp"

using namespace gouge::analysis;

TEST_CASE("steady law: mu0 + s I^phi recovered over four decades of I", "[analysis][steady_law]") {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> gauss(0.0, 1e-3);
  std::vector<SteadyPoint> pts;
  for (double lg = -4.0; lg <= 0.0; lg += 0.25) {
    const double I = std::pow(10.0, lg);
    pts.push_back({I, 0.3 + 0.2 * std::pow(I, 0.35) + gauss(rng), 1e-3});
  }
  const SteadyLawFit f = fit_steady_law(pts);
  CHECK(f.weighted);
  REQUIRE(f.power);
  CHECK(f.well_determined);
  CHECK(f.power->mu0 == Approx(0.3).margin(4 * f.power->mu0_err));
  CHECK(f.power->s == Approx(0.2).margin(4 * f.power->s_err));
  CHECK(f.power->phi == Approx(0.35).margin(4 * f.power->phi_err));
  CHECK(f.power->quality.dof == static_cast<int>(pts.size()) - 3);
  CHECK(f.midi);  // the comparison form fits too
}

TEST_CASE("steady law: two values of I leave the power law degenerate", "[analysis][steady_law]") {
  std::mt19937_64 rng(9);
  std::normal_distribution<double> gauss(0.0, 2e-3);
  std::vector<SteadyPoint> pts;
  for (int k = 0; k < 4; ++k) {
    pts.push_back({5e-5, 0.22 + gauss(rng), 0.01});
    pts.push_back({5e-3, 0.35 + gauss(rng), 0.002});
  }
  const SteadyLawFit f = fit_steady_law(pts);
  CHECK_FALSE(f.well_determined);
}

TEST_CASE("steady law: without errors the fit is unweighted; too few points fail with a reason", "[analysis][steady_law]") {
  std::vector<SteadyPoint> pts;
  for (double I : {1e-4, 1e-3, 1e-2, 1e-1, 0.3}) pts.push_back({I, 0.3 + 0.2 * std::pow(I, 0.35), 0.0});
  const SteadyLawFit f = fit_steady_law(pts);
  CHECK_FALSE(f.weighted);
  REQUIRE(f.power);
  CHECK(f.power->phi == Approx(0.35).epsilon(1e-4));
  const std::vector<SteadyPoint> two{{1e-3, 0.3, 0.01}, {1e-2, 0.35, 0.01}};
  const SteadyLawFit g = fit_steady_law(two);
  CHECK(g.points == 2);
  CHECK_FALSE(g.measured());
  CHECK(f.measured());
  CHECK_FALSE(g.power);
  CHECK_FALSE(g.power_error.empty());
  CHECK_FALSE(g.well_determined);
}

TEST_CASE("step steady points: after then before per step, unmeasured ones left out", "[analysis][steady_law]") {
  const std::vector<StepSteadyStates> steps{
      {1e-4, 0.30, 0.01, 1e-3, 0.35, 0.02},  // both
      {NAN, 0.0, 0.0, 2e-3, 0.36, 0.03},     // after only
      {3e-4, 0.31, 0.04, 0.0, 0.0, 0.0},     // before only
  };
  const std::vector<StepSteadyPoint> p = step_steady_points(steps);
  REQUIRE(p.size() == 4);
  CHECK(p[0].step == 0);
  CHECK(p[0].segment == StepSegment::after);
  CHECK(p[0].point.I == 1e-3);
  CHECK(p[0].point.mu == 0.35);
  CHECK(p[0].point.mu_err == 0.02);
  CHECK(p[1].step == 0);
  CHECK(p[1].segment == StepSegment::before);
  CHECK(p[1].point.mu == 0.30);
  CHECK(p[2].step == 1);
  CHECK(p[2].segment == StepSegment::after);
  CHECK(p[3].step == 2);
  CHECK(p[3].segment == StepSegment::before);
  CHECK(p[3].point.mu_err == 0.04);
}
