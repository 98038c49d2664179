// SPDX-License-Identifier: MIT
// fit_modes recovers one- and two-mode relaxations with error bars equal to the spread of repeated
// fits, flags records that cannot measure their scale, and leaves clean long records alone;
// half_relaxation_slip gives D ln 2 for an exponential.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "gouge/analysis/relaxation.hpp"

using namespace gouge::analysis;

namespace {

struct Curve {
  std::vector<double> x, y, sigma;
};

// y = y_inf + sum A_i exp(-x / D_i) + white noise of standard deviation `noise` on the grid xs.
Curve make_curve(const std::vector<double>& xs, double y_inf, const std::vector<std::pair<double, double>>& modes,
                 double noise, std::mt19937_64& rng) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  Curve c;
  for (double x : xs) {
    double y = y_inf;
    for (const auto& [A, D] : modes) y += A * std::exp(-x / D);
    c.x.push_back(x);
    c.y.push_back(y + noise * gauss(rng));
    c.sigma.push_back(noise > 0.0 ? noise : 1e-6);
  }
  return c;
}

std::vector<double> uniform(double x_max, int n) {
  std::vector<double> xs;
  for (int i = 0; i < n; ++i) xs.push_back(x_max * i / (n - 1));
  return xs;
}

// The grid a velocity step records on: log-spaced from 0.005 d, plus uniform.
std::vector<double> step_grid(double x_max) {
  std::vector<double> xs;
  for (int j = 0; j < 30; ++j) xs.push_back(0.005 * std::pow(x_max / 0.005, j / 29.0));
  for (int k = 1; k <= 90; ++k) xs.push_back(x_max * (k - 0.5) / 90);
  std::sort(xs.begin(), xs.end());
  return xs;
}

struct Spread {
  double mean = 0.0, sd = 0.0;
};
Spread spread(const std::vector<double>& v) {
  Spread s;
  for (double e : v) s.mean += e / static_cast<double>(v.size());
  for (double e : v) s.sd += (e - s.mean) * (e - s.mean) / static_cast<double>(v.size() - 1);
  s.sd = std::sqrt(s.sd);
  return s;
}

}  // namespace

TEST_CASE("fit_modes: a noiseless exponential is recovered and raises no flag", "[analysis][relaxation]") {
  std::mt19937_64 rng(1);
  const Curve c = make_curve(uniform(20.0, 101), 0.5, {{-0.1, 2.0}}, 0.0, rng);
  const ModeFit f = fit_modes(c.x, c.y, c.sigma, 1);
  REQUIRE(f.modes.size() == 1);
  CHECK(f.modes[0].D == Approx(2.0).epsilon(1e-8));
  CHECK(f.modes[0].A == Approx(-0.1).epsilon(1e-8));
  CHECK(f.y_inf == Approx(0.5).epsilon(1e-10));
  CHECK(f.y0 == Approx(0.4).epsilon(1e-9));
  CHECK(f.window == Approx(20.0));
  CHECK(f.points == 101);
  CHECK(f.dof == 98);
  REQUIRE(f.refits.size() == 3);  // 1/2, 3/4 and the full window
  CHECK(f.refits[0].ok);
  CHECK(f.refits[0].modes[0].D == Approx(2.0).epsilon(1e-6));
  INFO(describe(f));
  CHECK(usable(f));
  CHECK(describe(f).empty());
}

TEST_CASE("fit_modes: one mode, the error bar is the spread over 200 noisy fits", "[analysis][relaxation]") {
  // A record of 10 D, 100 points, noise 5 % of the amplitude per point.
  std::mt19937_64 rng(2024);
  const double D = 2.0;
  const int trials = 200;
  std::vector<double> fitted, errors;
  int usable_fits = 0, within_4 = 0;
  for (int t = 0; t < trials; ++t) {
    const Curve c = make_curve(uniform(20.0, 100), 0.5, {{-0.1, D}}, 0.005, rng);
    const ModeFit f = fit_modes(c.x, c.y, c.sigma, 1);
    fitted.push_back(f.modes[0].D);
    errors.push_back(f.modes[0].D_err);
    if (std::abs(f.modes[0].D - D) < 4.0 * f.modes[0].D_err) ++within_4;
    if (usable(f)) ++usable_fits;
  }
  const Spread s = spread(fitted), e = spread(errors);
  INFO("D mean " << s.mean << " spread " << s.sd << ", mean reported error " << e.mean << " (ratio " << e.mean / s.sd
                 << "), usable " << usable_fits << "/" << trials);
  CHECK(std::abs(s.mean - D) < 4.0 * s.sd / std::sqrt(trials));  // unbiased within 4 standard errors of the mean
  CHECK(e.mean == Approx(s.sd).epsilon(0.25));                   // reported error = spread within 25 %
  CHECK(within_4 == trials);                                     // every fit within 4 of its stated errors
  CHECK(usable_fits >= 0.95 * trials);                           // a clean long record is not flagged
}

TEST_CASE("fit_modes: two modes (H rising in two stages), both error bars are the spreads", "[analysis][relaxation]") {
  // y = 1 - 0.6 exp(-x / 0.3) - 0.4 exp(-x / 3) on the step grid to 15 d (5 D_slow), noise 0.5 % of the change.
  std::mt19937_64 rng(77);
  const int trials = 200;
  std::vector<double> fast, fast_err, slow, slow_err;
  int usable_fits = 0, within_4 = 0;
  ModeFitOptions o;
  o.monotone = true;
  for (int t = 0; t < trials; ++t) {
    const Curve c = make_curve(step_grid(15.0), 1.0, {{-0.6, 0.3}, {-0.4, 3.0}}, 0.005, rng);
    const ModeFit f = fit_modes(c.x, c.y, c.sigma, 2, o);
    REQUIRE(f.modes.size() == 2);
    fast.push_back(f.modes[0].D), fast_err.push_back(f.modes[0].D_err);
    slow.push_back(f.modes[1].D), slow_err.push_back(f.modes[1].D_err);
    if (std::abs(f.modes[0].D - 0.3) < 4.0 * f.modes[0].D_err && std::abs(f.modes[1].D - 3.0) < 4.0 * f.modes[1].D_err)
      ++within_4;
    CHECK_FALSE(f.flags.has(Flag::wrong_sign));
    if (usable(f)) ++usable_fits;
  }
  const Spread sf = spread(fast), ef = spread(fast_err), ss = spread(slow), es = spread(slow_err);
  INFO("fast " << sf.mean << " +- " << sf.sd << " (reported " << ef.mean << ", ratio " << ef.mean / sf.sd << "); slow "
               << ss.mean << " +- " << ss.sd << " (reported " << es.mean << ", ratio " << es.mean / ss.sd << "); usable "
               << usable_fits);
  CHECK(std::abs(sf.mean - 0.3) < 4.0 * sf.sd / std::sqrt(trials));
  CHECK(std::abs(ss.mean - 3.0) < 4.0 * ss.sd / std::sqrt(trials));
  CHECK(ef.mean == Approx(sf.sd).epsilon(0.25));
  CHECK(es.mean == Approx(ss.sd).epsilon(0.25));
  CHECK(within_4 == trials);
  CHECK(usable_fits >= 0.95 * trials);
}

TEST_CASE("fit_modes: a record one scale long is window-limited", "[analysis][relaxation]") {
  std::mt19937_64 rng(5);
  const Curve c = make_curve(uniform(2.0, 100), 0.5, {{-0.1, 2.0}}, 1e-4, rng);
  const ModeFit f = fit_modes(c.x, c.y, c.sigma, 1);
  INFO(describe(f));
  CHECK(f.flags.has(Flag::window_limited));
  CHECK_FALSE(usable(f));
  CHECK(describe(f).find("exceeds 0.3333 of the window 2") != std::string::npos);
}

TEST_CASE("fit_modes: a scale that moves with the window is window-limited by the refits alone", "[analysis][relaxation]") {
  // Two stages fitted as one: the single scale grows with the record. The scale-against-window limit is
  // lifted so that only the stability check can flag it.
  std::mt19937_64 rng(6);
  const Curve c = make_curve(uniform(40.0, 200), 1.0, {{-0.7, 0.5}, {-0.3, 10.0}}, 0.002, rng);
  ModeFitOptions o;
  o.max_window_fraction = 10.0;
  const ModeFit f = fit_modes(c.x, c.y, c.sigma, 1, o);
  INFO(describe(f));
  CHECK(f.flags.has(Flag::window_limited));
  CHECK(describe(f).find("on the first 50 % of the window") != std::string::npos);
  CHECK(f.flags.has(Flag::bad_chi2));  // and one exponential does not describe it
  // Two modes describe it, stably, with the default limits (D_slow is a quarter of the window).
  const ModeFit two = fit_modes(c.x, c.y, c.sigma, 2);
  INFO(describe(two));
  CHECK(usable(two));
  CHECK(std::abs(two.modes[1].D - 10.0) < 4.0 * two.modes[1].D_err);
}

TEST_CASE("fit_modes: scales outside the searchable range sit at a bound and are flagged", "[analysis][relaxation]") {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> gauss(0.0, 1e-4);
  // A straight line is an exponential of infinite scale: the fit runs to the upper bound.
  std::vector<double> x = uniform(10.0, 100), y, sigma(x.size(), 1e-4);
  for (double v : x) y.push_back(0.3 + 0.01 * v + gauss(rng));
  const ModeFit up = fit_modes(x, y, sigma, 1);
  INFO(describe(up));
  CHECK(up.flags.has(Flag::at_bound));
  CHECK(up.modes[0].D == Approx(up.D_upper).epsilon(0.01));
  // A caller's bound works the same way: a 2 d relaxation searched only up to 1 d.
  const Curve c = make_curve(uniform(20.0, 100), 0.5, {{-0.1, 2.0}}, 1e-4, rng);
  ModeFitOptions o;
  o.D_max = 1.0;
  const ModeFit capped = fit_modes(c.x, c.y, c.sigma, 1, o);
  INFO(describe(capped));
  CHECK(capped.D_upper == 1.0);
  CHECK(capped.flags.has(Flag::at_bound));
}

TEST_CASE("fit_modes: non-stationary is the caller's flag and makes the fit unusable", "[analysis][relaxation]") {
  std::mt19937_64 rng(8);
  const Curve c = make_curve(uniform(20.0, 100), 0.5, {{-0.1, 2.0}}, 0.002, rng);
  ModeFit f = fit_modes(c.x, c.y, c.sigma, 1);
  REQUIRE(usable(f));
  mark_non_stationary(f.flags, "mu drifts by 3.1 sigma over the wait");
  CHECK_FALSE(usable(f));
  CHECK(f.flags.has(Flag::non_stationary));
  CHECK(flag_names(f.flags) == std::vector<std::string>{"non_stationary"});
  CHECK(describe(f) == "non_stationary: mu drifts by 3.1 sigma over the wait");
}

TEST_CASE("fit_modes: modes of opposite direction in a monotone relaxation are wrong_sign", "[analysis][relaxation]") {
  std::mt19937_64 rng(9);
  // Starts at 0.7, rises past 1 and comes back: the slow mode runs against the total change +0.3.
  const Curve c = make_curve(step_grid(25.0), 1.0, {{-0.5, 0.5}, {0.2, 5.0}}, 0.002, rng);
  ModeFitOptions o;
  o.monotone = true;
  const ModeFit f = fit_modes(c.x, c.y, c.sigma, 2, o);
  INFO(describe(f));
  CHECK(f.flags.has(Flag::wrong_sign));
  CHECK(describe(f).find("slow mode") != std::string::npos);
  o.monotone = false;  // mu after a step is not monotone: then the same fit is fine
  const ModeFit g = fit_modes(c.x, c.y, c.sigma, 2, o);
  INFO(describe(g));
  CHECK_FALSE(g.flags.has(Flag::wrong_sign));
  CHECK(usable(g));
}

TEST_CASE("fit_modes: an amplitude in the noise or a second mode the data do not hold is unresolved",
          "[analysis][relaxation]") {
  std::mt19937_64 rng(10);
  const Curve faint = make_curve(uniform(20.0, 100), 0.5, {{0.001, 2.0}}, 0.01, rng);
  const ModeFit f = fit_modes(faint.x, faint.y, faint.sigma, 1);
  INFO(describe(f));
  CHECK(f.flags.has(Flag::unresolved));
  const Curve one = make_curve(step_grid(20.0), 0.5, {{-0.1, 2.0}}, 0.002, rng);
  const ModeFit two = fit_modes(one.x, one.y, one.sigma, 2);
  INFO(describe(two));
  CHECK(two.flags.has(Flag::unresolved));
}

TEST_CASE("fit_modes: a fit range skips the fast transient", "[analysis][relaxation]") {
  std::mt19937_64 rng(11);
  const Curve c = make_curve(step_grid(20.0), 0.4, {{0.3, 0.1}, {-0.06, 2.0}}, 0.001, rng);
  ModeFitOptions o;
  o.x_min = 10 * 0.1;  // past ten fast scales
  const ModeFit f = fit_modes(c.x, c.y, c.sigma, 1, o);
  INFO(describe(f));
  CHECK(f.x_lo >= 1.0);
  CHECK(f.points == static_cast<int>(std::count_if(c.x.begin(), c.x.end(), [](double x) { return x >= 1.0; })));
  CHECK(std::abs(f.modes[0].D - 2.0) < 4.0 * f.modes[0].D_err);
  CHECK(usable(f));
  // Over the whole record one mode does not describe the curve.
  CHECK_FALSE(usable(fit_modes(c.x, c.y, c.sigma, 1)));
}

TEST_CASE("fit_modes: an unweighted fit estimates the noise and does not judge chi2", "[analysis][relaxation]") {
  std::mt19937_64 rng(12);
  const Curve c = make_curve(uniform(20.0, 200), 0.5, {{-0.1, 2.0}}, 0.004, rng);
  const ModeFit w = fit_modes(c.x, c.y, c.sigma, 1);
  const ModeFit u = fit_modes(c.x, c.y, {}, 1);
  CHECK_FALSE(u.weighted);
  CHECK(u.p_value == 1.0);
  CHECK(u.modes[0].D == Approx(w.modes[0].D).epsilon(1e-8));
  CHECK(u.modes[0].D_err == Approx(w.modes[0].D_err).epsilon(0.2));
  CHECK(usable(u));
}

TEST_CASE("fit_modes: bad options and data are refused with the name of what is wrong", "[analysis][relaxation]") {
  std::vector<double> x = uniform(10.0, 20), y(20, 1.0), s(20, 0.1);
  for (std::size_t i = 0; i < x.size(); ++i) y[i] = std::exp(-x[i]);
  ModeFitOptions o;
  CHECK_THROWS_WITH(fit_modes(x, y, s, 3, o), Catch::Contains("modes must be 1 or 2"));
  o.window_fractions = {1.5};
  CHECK_THROWS_WITH(fit_modes(x, y, s, 1, o), Catch::Contains("window_fractions"));
  o = {};
  o.x_min = 9.8;  // two points left
  CHECK_THROWS_AS(fit_modes(x, y, s, 1, o), FitError);
  std::vector<double> short_y(5, 1.0);
  CHECK_THROWS_AS(fit_modes(x, short_y, s, 1), FitError);
}

TEST_CASE("half_relaxation_slip: an exponential's x_half is D ln 2", "[analysis][relaxation]") {
  std::mt19937_64 rng(13);
  const double D = 1.7;
  const Curve c = make_curve(uniform(20 * D, 20001), 0.8, {{-0.3, D}}, 0.0, rng);
  HalfRelaxationOptions o;
  o.y0 = 0.5;
  const HalfRelaxation h = half_relaxation_slip(c.x, c.y, c.sigma, o);
  CHECK(h.x_half == Approx(D * std::log(2.0)).epsilon(1e-6));
  CHECK(h.y_end == Approx(0.8).epsilon(1e-7));  // the mean of the last 20 % is 0.3 e^-16 / 4 short of y_inf
  CHECK_FALSE(h.flags.any());
  // The start level from the first three samples (0, 0.0017, 0.0034 d) is 0.1 % of the change late.
  const HalfRelaxation d = half_relaxation_slip(c.x, c.y, c.sigma);
  CHECK(d.x_half == Approx(D * std::log(2.0)).epsilon(2e-3));
  // On the log-and-uniform grid of a step, with noise, it agrees within its stated error.
  const Curve n = make_curve(step_grid(20 * D), 0.8, {{-0.3, D}}, 0.003, rng);
  const HalfRelaxation g = half_relaxation_slip(n.x, n.y, n.sigma, o);
  INFO(describe(g.flags));
  CHECK(std::abs(g.x_half - D * std::log(2.0)) < 3.0 * g.x_half_err);
  CHECK_FALSE(g.flags.any());
}

TEST_CASE("half_relaxation_slip: a record too short for its change is window-limited", "[analysis][relaxation]") {
  std::mt19937_64 rng(14);
  const Curve c = make_curve(uniform(1.5 * 2.0, 200), 0.8, {{-0.3, 2.0}}, 0.001, rng);
  const HalfRelaxation h = half_relaxation_slip(c.x, c.y, c.sigma);
  INFO(describe(h.flags));
  CHECK(h.flags.has(Flag::window_limited));
  CHECK(describe(h.flags).find("still drifts") != std::string::npos);
  CHECK(describe(h.flags).find("beyond") != std::string::npos);
  // A start level given below a curve that starts already past half way: x_half is below the grid.
  HalfRelaxationOptions o;
  o.y0 = 0.0;
  const HalfRelaxation early = half_relaxation_slip(c.x, c.y, c.sigma, o);
  CHECK(early.x_half == c.x[0]);
  CHECK(early.flags.has(Flag::unresolved));
  std::vector<double> flat(c.x.size(), 0.8);
  CHECK_THROWS_AS(half_relaxation_slip(c.x, flat, {}), FitError);
}
