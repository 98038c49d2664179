// SPDX-License-Identifier: MIT
// The fitters recover known parameters from noisy synthetic data, with error bars that are right.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "gouge/analysis/fits.hpp"

using namespace gouge::analysis;

namespace {
struct Synthetic {
  std::vector<double> x, y, sigma;
};
Synthetic relaxation_data(std::mt19937_64& rng, double mu1, double mu2, double D_c, double noise, int n, double x_max) {
  std::normal_distribution<double> gauss(0.0, noise);
  Synthetic s;
  for (int i = 0; i < n; ++i) {
    const double x = x_max * i / (n - 1);
    s.x.push_back(x);
    s.y.push_back(mu2 + (mu1 - mu2) * std::exp(-x / D_c) + gauss(rng));
    s.sigma.push_back(noise);
  }
  return s;
}
}  // namespace

TEST_CASE("relaxation fit recovers D_c from a noiseless exponential", "[analysis]") {
  std::vector<double> x, y;
  for (int i = 0; i < 50; ++i) {
    x.push_back(0.2 * i);
    y.push_back(0.42 + (0.55 - 0.42) * std::exp(-x.back() / 1.7));
  }
  const auto f = fit_relaxation(x, y);
  CHECK(f.D_c == Approx(1.7).epsilon(1e-8));
  CHECK(f.y0 == Approx(0.55).epsilon(1e-9));
  CHECK(f.y_inf == Approx(0.42).epsilon(1e-9));
  CHECK(f.quality.r_squared == Approx(1.0).margin(1e-12));
}

TEST_CASE("relaxation fit error bar is the true spread of D_c over noisy realizations", "[analysis]") {
  std::mt19937_64 rng(12345);
  const double D_c = 2.0, noise = 0.01;
  const int trials = 300;
  std::vector<double> fitted, errors;
  int within_1sigma = 0;
  double chi2_per_dof = 0.0;
  for (int t = 0; t < trials; ++t) {
    const auto s = relaxation_data(rng, 0.6, 0.45, D_c, noise, 80, 12.0);
    const auto f = fit_relaxation(s.x, s.y, s.sigma);
    fitted.push_back(f.D_c);
    errors.push_back(f.D_c_err);
    if (std::abs(f.D_c - D_c) < f.D_c_err) ++within_1sigma;
    chi2_per_dof += f.quality.chi2 / f.quality.dof / trials;
  }
  double mean = 0.0, var = 0.0, mean_err = 0.0;
  for (double v : fitted) mean += v / trials;
  for (double v : fitted) var += (v - mean) * (v - mean) / (trials - 1);
  for (double e : errors) mean_err += e / trials;
  const double spread = std::sqrt(var);
  // Unbiased to within the statistical error of the mean of 300 fits (4 standard errors).
  CHECK(std::abs(mean - D_c) < 4 * spread / std::sqrt(trials));
  // The reported error matches the observed spread (the spread's own relative error is ~4% here).
  CHECK(mean_err == Approx(spread).epsilon(0.15));
  // Coverage of the 1-sigma interval: 68.3%, binomial standard error 2.7% for 300 trials.
  CHECK(within_1sigma / double(trials) == Approx(0.683).margin(0.08));
  CHECK(chi2_per_dof == Approx(1.0).epsilon(0.05));
}

TEST_CASE("unweighted relaxation fit estimates the noise from the residuals", "[analysis]") {
  std::mt19937_64 rng(7);
  const auto s = relaxation_data(rng, 1.0, 0.0, 3.0, 0.02, 200, 20.0);
  const auto weighted = fit_relaxation(s.x, s.y, s.sigma);
  const auto unweighted = fit_relaxation(s.x, s.y);
  CHECK(unweighted.D_c == Approx(weighted.D_c).epsilon(1e-8));
  CHECK(unweighted.D_c_err == Approx(weighted.D_c_err).epsilon(0.2));
}

TEST_CASE("relaxation fit refuses data it cannot fit", "[analysis]") {
  std::vector<double> x{0, 1}, y{1, 0};
  CHECK_THROWS_AS(fit_relaxation(x, y), FitError);
  std::vector<double> x3{0, 1, 2, 3}, y3{1, 0.5, 0.25}, s{1, 1, 1, 1};
  CHECK_THROWS_AS(fit_relaxation(x3, y3), FitError);
  std::vector<double> y4{1, 0.5, 0.25, 0.1}, bad{1, 0, 1, 1};
  CHECK_THROWS_AS(fit_relaxation(x3, y4, bad), FitError);
}

TEST_CASE("power-law fit recovers the exponent with a calibrated error", "[analysis]") {
  std::mt19937_64 rng(99);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const double A = 0.8, a = 1.0, rel = 0.05;
  int within = 0;
  const int trials = 200;
  for (int t = 0; t < trials; ++t) {
    std::vector<double> x, y, s;
    for (double v = 1e-4; v < 2e-2; v *= 1.5) {
      const double truth = A * std::pow(v, a);
      x.push_back(v);
      y.push_back(truth * (1.0 + rel * gauss(rng)));
      s.push_back(rel * truth);
    }
    const auto f = fit_power_law(x, y, s);
    if (std::abs(f.a - a) < f.a_err) ++within;
  }
  CHECK(within / double(trials) == Approx(0.683).margin(0.1));
  std::vector<double> x{1, 2, 4, 8}, y{3, 3 / std::sqrt(2.0), 1.5, 3 / std::sqrt(8.0)};
  const auto exact = fit_power_law(x, y);
  CHECK(exact.a == Approx(-0.5).epsilon(1e-12));
  CHECK(exact.A == Approx(3.0).epsilon(1e-12));
}

TEST_CASE("proportional fit gives the coefficient c of tau = c H sqrt(m/(P d))", "[analysis]") {
  std::vector<double> x{10, 20, 40, 80}, y{10.5, 21, 42, 84};
  const auto f = fit_proportional(x, y);
  CHECK(f.A == Approx(1.05).epsilon(1e-12));
  CHECK(f.A_err == Approx(0.0).margin(1e-12));
}

TEST_CASE("offset power law and MiDi fits recover their parameters", "[analysis]") {
  std::vector<double> I, mu, mu_midi;
  for (double v = 1e-5; v < 0.5; v *= 1.4) {
    I.push_back(v);
    mu.push_back(0.3 + 0.2 * std::pow(v, 0.3));
    mu_midi.push_back(0.38 + (0.64 - 0.38) / (1.0 + 0.279 / v));
  }
  const auto p = fit_offset_power(I, mu);
  CHECK(p.mu0 == Approx(0.3).epsilon(1e-7));
  CHECK(p.s == Approx(0.2).epsilon(1e-7));
  CHECK(p.phi == Approx(0.3).epsilon(1e-7));
  const auto m = fit_midi(I, mu_midi);
  CHECK(m.mu_1 == Approx(0.38).epsilon(1e-7));
  CHECK(m.mu_2 == Approx(0.64).epsilon(1e-6));
  CHECK(m.I0 == Approx(0.279).epsilon(1e-6));
}

TEST_CASE("batch means give the standard error of a white-noise mean", "[analysis]") {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> gauss(0.5, 0.1);
  std::vector<double> series(20000);
  for (auto& v : series) v = gauss(rng);
  const auto m = batch_mean(series, 20);
  CHECK(m.std_dev == Approx(0.1).epsilon(0.03));
  CHECK(m.std_error == Approx(0.1 / std::sqrt(20000.0)).epsilon(0.4));
  CHECK(std::abs(m.mean - 0.5) < 4 * m.std_error);
}

namespace {
// A step-like grid: log-spaced from 0.005 to X, plus uniform; y = y_inf + A_f e^(-x/D_f) + A_s e^(-x/D_s).
Synthetic two_relaxation_data(std::mt19937_64& rng, double noise) {
  std::normal_distribution<double> gauss(0.0, noise);
  Synthetic s;
  const double X = 8.0;
  std::vector<double> xs;
  for (int j = 0; j < 30; ++j) xs.push_back(0.005 * std::pow(X / 0.005, j / 29.0));
  for (int k = 1; k <= 60; ++k) xs.push_back(X * (k - 0.5) / 60);
  std::sort(xs.begin(), xs.end());
  for (double x : xs) {
    s.x.push_back(x);
    s.y.push_back(0.40 + 0.30 * std::exp(-x / 0.1) - 0.06 * std::exp(-x / 1.5) + gauss(rng));
    s.sigma.push_back(noise);
  }
  return s;
}
}  // namespace

TEST_CASE("two-relaxation fit recovers both scales from noiseless data", "[analysis]") {
  std::mt19937_64 rng(1);
  const auto s = two_relaxation_data(rng, 0.0);
  std::vector<double> sigma(s.x.size(), 1e-3);
  const auto f = fit_two_relaxations(s.x, s.y, sigma);
  CHECK(f.D_fast == Approx(0.1).epsilon(1e-5));
  CHECK(f.D_slow == Approx(1.5).epsilon(1e-5));
  CHECK(f.A_fast == Approx(0.30).epsilon(1e-5));
  CHECK(f.A_slow == Approx(-0.06).epsilon(1e-4));
  CHECK(f.y_inf == Approx(0.40).epsilon(1e-6));
}

TEST_CASE("two-relaxation fit: the slow scale's error bar is its true spread", "[analysis]") {
  std::mt19937_64 rng(99);
  const int trials = 200;
  const double noise = 0.01;
  std::vector<double> slow, slow_err, fast, fast_err;
  int within = 0, within_fast = 0;
  for (int t = 0; t < trials; ++t) {
    const auto s = two_relaxation_data(rng, noise);
    const auto f = fit_two_relaxations(s.x, s.y, s.sigma);
    slow.push_back(f.D_slow), slow_err.push_back(f.D_slow_err);
    fast.push_back(f.D_fast), fast_err.push_back(f.D_fast_err);
    if (std::abs(f.D_slow - 1.5) < f.D_slow_err) ++within;
    if (std::abs(f.D_fast - 0.1) < f.D_fast_err) ++within_fast;
  }
  auto spread = [](const std::vector<double>& v) {
    double m = 0, s2 = 0;
    for (double e : v) m += e / v.size();
    for (double e : v) s2 += (e - m) * (e - m) / (v.size() - 1);
    return std::pair{m, std::sqrt(s2)};
  };
  const auto [m_slow, s_slow] = spread(slow);
  const auto [m_err, s_err] = spread(slow_err);
  (void)s_err;
  CHECK(std::abs(m_slow - 1.5) < 4 * s_slow / std::sqrt(trials));  // unbiased
  CHECK(m_err == Approx(s_slow).epsilon(0.2));                     // error bar = spread
  CHECK(within / double(trials) == Approx(0.683).margin(0.09));    // 1-sigma coverage
  CHECK(within_fast / double(trials) == Approx(0.683).margin(0.09));
}
