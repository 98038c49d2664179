// SPDX-License-Identifier: MIT
// Velocity step: ensemble averaging and fitting on synthetic records; a tiny real step on the DEM.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

#include "gouge/dem/errors.hpp"
#include "gouge/experiments/velocity_step.hpp"
#include "tiny_layer.hpp"

using namespace gouge;
using namespace gouge::experiments;

TEST_CASE("step options are validated with the field named", "[experiments]") {
  StepOptions o;
  o.V2 = o.V1;
  const auto field_of = [](const StepOptions& bad) -> dem::InvalidParameter {
    try {
      validate(bad);
    } catch (const dem::InvalidParameter& e) {
      return e;
    }
    return dem::InvalidParameter("accepted");
  };
  CHECK(field_of(o).field() == "V2");
  CHECK(field_of(o).allowed() == "!= V1");
  o = StepOptions{};
  o.samples = 3;
  CHECK(field_of(o).field() == "samples");
  CHECK(field_of(o).value() == "3");
  CHECK(field_of(o).allowed() == ">= 10");
  o = StepOptions{};
  o.realizations = 0;
  CHECK_THROWS_AS(validate(o), dem::InvalidParameter);
}

TEST_CASE("ensemble of synthetic steps: average, standard error, and the fitted tau", "[experiments]") {
  // Records of mu(x) = 0.5 + 0.1 exp(-x / D_c) + noise, H(x) = 12 - 0.2 exp(-x / D_c) + noise.
  const double V2 = 3e-3, tau = 400.0, D_c = tau * V2, noise_mu = 0.02, noise_H = 0.01;
  test::Normal g(2024);
  std::vector<StepRecord> records(16);
  for (auto& r : records) {
    for (int k = 0; k < 100; ++k) {
      const double x = (k + 0.5) * 6 * D_c / 100;
      r.x.push_back(x);
      r.mu.push_back(0.5 + 0.1 * std::exp(-x / D_c) + noise_mu * g());
      r.H.push_back(12.0 - 0.2 * std::exp(-x / D_c) + noise_H * g());
    }
    r.mu_before = 0.45;
    r.H_before = 11.8;
  }
  const StepCurve c = average(records, 0);
  REQUIRE(c.realizations == 16);
  REQUIRE(c.x.size() == 100);
  // The standard error of the mean of 16 realizations is noise / 4 (to sampling accuracy).
  double mean_err = 0.0;
  for (double e : c.mu_err) mean_err += e / 100;
  CHECK(mean_err == Approx(noise_mu / 4).epsilon(0.1));
  CHECK(c.mu_before == Approx(0.45));
  const StepFit f = fit_step(c, V2, tau);
  CHECK(std::abs(f.tau_mu - tau) < 4 * f.tau_mu_err);
  CHECK(std::abs(f.tau_H - tau) < 4 * f.tau_H_err);
  CHECK(f.tau_mu_err < 0.25 * tau);
  CHECK(f.mu.y_inf == Approx(0.5).margin(4 * f.mu.y_inf_err));
  CHECK(f.H.y_inf == Approx(12.0).margin(4 * f.H.y_inf_err));
  // Independent noise per sample is what the fit's weights assume: the jackknife over the 16 realizations
  // then agrees with the fit's own errors (to its sampling accuracy, ~1/sqrt(2 (n - 1)) = 18 %).
  const StepJackknife jk = jackknife_step(records, V2, tau);
  REQUIRE(jk.realizations == 16);
  REQUIRE(jk.Dc_mu_err);
  REQUIRE(jk.Dc_H_err);
  INFO("jackknife " << *jk.Dc_mu_err << ", " << *jk.Dc_H_err << "; fit " << f.mu.D_c_err << ", " << f.H.D_c_err);
  CHECK(*jk.Dc_mu_err / f.mu.D_c_err > 0.5);
  CHECK(*jk.Dc_mu_err / f.mu.D_c_err < 1.6);
  CHECK(*jk.Dc_H_err / f.H.D_c_err > 0.5);
  CHECK(*jk.Dc_H_err / f.H.D_c_err < 1.6);
  CHECK_FALSE(jk.Dc_mu_bottom_err);  // the momentum balance was not recorded
}

TEST_CASE("jackknife over realizations: the error includes the spread between realizations", "[experiments]") {
  // Every realization relaxes over its own D_i = D (1 + 0.2 g), with per-sample noise 1e-4: the fit's
  // per-sample weights see only that noise, so its error is far too small; the error of the ensemble's D_c
  // is the standard error of the D_i, sd(D_i)/sqrt(n) (the ensemble fit responds to each D_i with weight
  // ~1/n, up to terms of second order in the spread).
  const std::size_t n = 12;
  const double D = 1.0;
  test::Normal g(77);
  std::vector<StepRecord> records(n);
  std::vector<double> Ds;
  for (auto& r : records) {
    const double Di = D * (1.0 + 0.2 * g());
    Ds.push_back(Di);
    r.mu_before = 0.3;
    r.H_before = 11.9;
    for (int k = 0; k < 120; ++k) {
      const double x = (k + 0.5) * 8 * D / 120;
      r.x.push_back(x);
      r.mu.push_back(0.4 + 0.2 * std::exp(-x / Di) + 1e-4 * g());
      r.H.push_back(12.0 - 0.1 * std::exp(-x / Di) + 1e-4 * g());
    }
  }
  double mean = 0.0, ss = 0.0;
  for (double d : Ds) mean += d / static_cast<double>(n);
  for (double d : Ds) ss += (d - mean) * (d - mean);
  const double expected = std::sqrt(ss / static_cast<double>(n - 1) / static_cast<double>(n));
  const StepFit f = fit_step(average(records, 0), 1.0, 1.0);
  const StepJackknife jk = jackknife_step(records, 1.0, 1.0);
  REQUIRE(jk.Dc_mu_err);
  REQUIRE(jk.Dc_H_err);
  INFO("sd(D_i)/sqrt(n) " << expected << "; jackknife " << *jk.Dc_mu_err << ", " << *jk.Dc_H_err << "; fit " << f.mu.D_c_err
                          << ", " << f.H.D_c_err);
  CHECK(*jk.Dc_mu_err == Approx(expected).epsilon(0.2));
  CHECK(*jk.Dc_H_err == Approx(expected).epsilon(0.2));
  CHECK(*jk.Dc_mu_err > 5 * f.mu.D_c_err);
  CHECK(*jk.Dc_H_err > 5 * f.H.D_c_err);
  // The ensemble's D_c is within a few of these errors of the mean D_i.
  CHECK(std::abs(f.mu.D_c - mean) < 3 * *jk.Dc_mu_err);
  // Fewer than three realizations: no jackknife.
  records.resize(2);
  CHECK_FALSE(jackknife_step(records, 1.0, 1.0).Dc_mu_err);
}

TEST_CASE("per-realization offsets common to a record do not enter the ensemble error", "[experiments]") {
  // Every realization has its own thickness offset (here +-0.5 d, far above the 0.01 d noise); its
  // pre-step mean carries the same offset, so referencing removes it.
  test::Normal g(5);
  std::vector<StepRecord> records(10);
  for (auto& r : records) {
    const double offset = 0.5 * g();
    r.H_before = 12.0 + offset;
    r.mu_before = 0.4;
    for (int k = 0; k < 50; ++k) {
      r.x.push_back(0.1 * (k + 0.5));
      r.H.push_back(12.0 + offset + 0.1 * (1 - std::exp(-r.x.back())) + 0.01 * g());
      r.mu.push_back(0.45 + 0.01 * g());
    }
  }
  const StepCurve c = average(records, 0);
  for (double e : c.H_err) CHECK(e < 0.01);  // 0.01 / sqrt(10) expected; an offset would give ~0.16
  const StepFit f = fit_step(c, 1.0, 1.0);
  CHECK(f.H.D_c == Approx(1.0).margin(4 * f.H.D_c_err));
  CHECK(f.H.y_inf - f.H.y0 == Approx(0.1).margin(4 * (f.H.y_inf_err + f.H.y0_err)));
}

TEST_CASE("a tiny real velocity step records a uniform slip grid and finite curves", "[experiments][dem]") {
  const dem::Scene scene = test::tiny_scene();
  StepOptions o = test::tiny_step();
  o.realizations = 1;
  o.profile_bins = 4;
  dem::Simulation sim = prepare_steady(scene, o);
  CHECK(sim.wall_velocity() == o.V1);
  const StepRecord r = record_step(sim, o, tau_guess(sim, o));
  REQUIRE(r.x.size() == 10);
  REQUIRE(r.wait_x.size() == static_cast<std::size_t>(o.before_samples));
  for (double m : r.wait_mu) CHECK(std::isfinite(m));
  REQUIRE(r.profile.size() == 10);
  const double dx = r.x[1] - r.x[0];
  for (std::size_t k = 1; k < r.x.size(); ++k) CHECK(r.x[k] - r.x[k - 1] == Approx(dx).epsilon(1e-6));
  CHECK(r.x[0] == Approx(dx / 2).epsilon(1e-6));
  for (double m : r.mu) CHECK(std::isfinite(m));
  for (double h : r.H) CHECK(h > 1.0);
  CHECK(sim.wall_velocity() == o.V1);  // back at V1, ready for the next realization
  // The grains near the moving wall move faster than those near the fixed one.
  CHECK(r.profile.back().back() > r.profile.back().front());
}

TEST_CASE("the wait at V1 is the longer of wait_tau taus and wait_slip of slip", "[experiments]") {
  StepOptions o;
  o.V1 = 1e-4;
  o.wait_tau = 2.0;
  o.wait_slip = 0.0;
  CHECK(wait_steps(o, 100.0, 0.05) == 4000);
  o.wait_slip = 0.5;  // 0.5 / 1e-4 = 5000 time units > 200
  CHECK(wait_steps(o, 100.0, 0.05) == 100000);
}

TEST_CASE("sample grid: uniform, or uniform plus log-spaced edges from first_slip", "[experiments]") {
  StepOptions o;
  o.V2 = 1e-2;
  o.record_tau = 5.0;
  o.samples = 20;  // record slip = 5 * 100 * 1e-2 = 5 d = 10000 steps of 5e-4 d
  std::vector<std::int64_t> u = sample_steps(o, 100.0, 0.05);
  REQUIRE(u.size() == 20);
  for (auto n : u) CHECK(n == 500);
  o.log_samples = 30;
  o.first_slip = 0.005;  // 10 steps
  std::vector<std::int64_t> g = sample_steps(o, 100.0, 0.05);
  std::int64_t total = 0;
  for (auto n : g) {
    CHECK(n >= 1);
    total += n;
  }
  CHECK(total == 10000);  // the same record, cut finer
  CHECK(g.front() == 10);
  CHECK(g.size() > 30);
  CHECK(g.size() < 51);
  // Widths grow from the first (log part), and never exceed the uniform width.
  for (auto n : g) CHECK(n <= 500);
}

TEST_CASE("branch: the step runs on a copy and the layer stays on its V1 run", "[experiments][dem]") {
  const dem::Scene scene = test::tiny_scene();
  StepOptions o = test::tiny_step();
  o.branch = true;
  dem::Simulation sim = prepare_steady(scene, o);
  const double tau = tau_guess(sim, o);
  const double slip0 = sim.slip();
  const StepRecord r = record_step(sim, o, tau);
  REQUIRE(r.x.size() == 10);
  CHECK(sim.wall_velocity() == o.V1);
  // Only the wait moved the layer: slip = V1 * wait; the record (slip ~ tau V2) happened on the copy.
  CHECK(sim.slip() - slip0 == Approx(o.V1 * static_cast<double>(wait_steps(o, tau, scene.dt)) * scene.dt).epsilon(1e-9));
  CHECK(r.x.back() > 5 * (sim.slip() - slip0));
}

TEST_CASE("mu from the peak: the elastic rise after the switch is left out of the relaxation fit", "[experiments]") {
  // mu rises linearly from 0.40 to 0.60 over x < 0.02, then relaxes to 0.45 with D_c = 0.3 (noise 0.01).
  const double D_c = 0.3, x_rise = 0.02;
  test::Normal g(11);
  std::vector<StepRecord> records(12);
  std::vector<double> xs;
  for (int j = 0; j < 20; ++j) xs.push_back(0.002 * std::pow(3.0 / 0.002, j / 19.0));
  for (int k = 1; k <= 60; ++k) xs.push_back(3.0 * (k - 0.5) / 60);
  std::sort(xs.begin(), xs.end());
  for (auto& r : records) {
    for (double x : xs) {
      const double m = x < x_rise ? 0.40 + 0.20 * x / x_rise : 0.45 + 0.15 * std::exp(-(x - x_rise) / D_c);
      r.x.push_back(x);
      r.mu.push_back(m + 0.01 * g());
      r.H.push_back(6.0 + 0.05 * (1 - std::exp(-x / 1.0)) + 0.005 * g());
    }
    r.mu_before = 0.40;
    r.H_before = 6.0;
  }
  const StepCurve c = average(records, 0);
  const StepFit f = fit_step(c, 1e-2, 100.0);
  CHECK(f.x_peak == Approx(x_rise).margin(0.01));
  CHECK(std::abs(f.mu_peak.D_c - D_c) < 3 * f.mu_peak.D_c_err);
  CHECK(f.mu_peak.D_c_err < 0.15 * D_c);
  CHECK(f.tau_mu_peak == Approx(f.mu_peak.D_c / 1e-2));
}

TEST_CASE("momentum balance: top- and bottom-wall tractions differ by the layer's acceleration", "[experiments][dem]") {
  // The walls are the only external forces on the gouge grains, so over each velocity-Verlet step
  // N m (<v_x>(t + dt) - <v_x>(t)) = (dt / 2) P L^2 [(mu - mu_bottom)(t) + (mu - mu_bottom)(t + dt)].
  const dem::Scene scene = test::tiny_scene();
  StepOptions o;
  o.V1 = 1e-3;
  o.V_prepare = 1e-3;
  o.prepare_strain = 0.1;
  o.wait_tau = 0.2;
  dem::Simulation sim = prepare_steady(scene, o);
  const double PL2 = scene.P * scene.L * scene.L, N = static_cast<double>(sim.grains());
  // The top wall alone: the sum of the forces on its grains is wall_force_x().
  double f_top = 0.0;
  for (std::size_t p = sim.grains() + sim.bottom_wall_grains(); p < sim.grains() + sim.wall_grains(); ++p)
    f_top += sim.forces()[p].x();
  CHECK(f_top == Approx(sim.wall_force_x()).epsilon(1e-9));
  sim.set_wall_velocity(3e-2);  // a step: the layer accelerates
  const double v0 = mean_grain_velocity_x(sim);
  double impulse = 0.0, g_prev = (sim.mu() - bottom_wall_mu(sim)) * PL2, scale = 0.0;
  for (int k = 0; k < 400; ++k) {
    sim.step(1);
    const double g = (sim.mu() - bottom_wall_mu(sim)) * PL2;
    impulse += 0.5 * scene.dt * (g_prev + g);
    scale += 0.5 * scene.dt * (std::abs(g_prev) + std::abs(g));
    g_prev = g;
  }
  const double dp = N * scene.m * (mean_grain_velocity_x(sim) - v0);
  CHECK(dp > 0.0);
  CHECK(impulse == Approx(dp).margin(1e-9 * scale));
  // Sheared, the layer drags the bottom wall along +x.
  CHECK(bottom_wall_mu(sim) > 0.0);
}

TEST_CASE("step.momentum_balance: mu_bottom and v_mean only when asked, mu and H unchanged", "[experiments][dem]") {
  const dem::Scene scene = test::tiny_scene();
  StepOptions o = test::tiny_step();
  o.realizations = 1;
  dem::Simulation layer = prepare_steady(scene, o);
  const double tau = tau_guess(layer, o);
  std::stringstream state(std::ios::in | std::ios::out | std::ios::binary);
  layer.save(state);
  dem::Simulation copy = dem::Simulation::load(state);  // the engine's checkpoint continues bit-identically
  const StepRecord off = record_step(layer, o, tau);    // the default: not recorded
  CHECK(off.mu_bottom.empty());
  CHECK(off.v_mean.empty());
  CHECK(off.mu_bottom_before == 0.0);
  CHECK(average({off}, 0).mu_bottom.empty());
  o.momentum_balance = true;
  const StepRecord on = record_step(copy, o, tau);
  REQUIRE(on.mu_bottom.size() == on.x.size());
  REQUIRE(on.v_mean.size() == on.x.size());
  CHECK(on.v_mean_before > 0.0);
  // Observing does not change the run: the same mu and H, bit for bit.
  CHECK(on.mu == off.mu);
  CHECK(on.H == off.H);
  CHECK(on.mu_before == off.mu_before);
}

TEST_CASE("the momentum-balance curves: averaged and fitted when every record has them", "[experiments]") {
  // mu_bottom(x) = 0.40 - 0.05 exp(-x / 2) (rises, as the layer's friction may), v_mean(x) = 0.5 - 0.4
  // exp(-x / 0.8); each record offset by its own pre-step mean, which referencing removes.
  test::Normal g(11);
  std::vector<StepRecord> records(12);
  for (auto& r : records) {
    const double offset = 0.03 * g();
    r.mu_before = 0.35;
    r.H_before = 12.0;
    r.mu_bottom_before = 0.35 + offset;
    r.v_mean_before = 0.5;
    for (int k = 0; k < 80; ++k) {
      const double x = 0.1 * (k + 0.5);
      r.x.push_back(x);
      r.mu.push_back(0.4 + 0.3 * std::exp(-x / 0.3) + 0.01 * g());
      r.H.push_back(12.0 + 0.1 * (1 - std::exp(-x / 2)) + 0.005 * g());
      r.mu_bottom.push_back(0.40 + offset - 0.05 * std::exp(-x / 2) + 0.01 * g());
      r.v_mean.push_back(0.5 - 0.4 * std::exp(-x / 0.8) + 0.01 * g());
    }
  }
  const StepCurve c = average(records, 0);
  REQUIRE(c.mu_bottom.size() == 80);
  CHECK(c.mu_bottom_before == Approx(0.35).margin(0.03));
  for (double e : c.mu_bottom_err) CHECK(e < 0.01);  // 0.01 / sqrt(12): the offset is referenced away
  const StepFit f = fit_step(c, 1.0, 1.0);
  REQUIRE(f.has_momentum);
  CHECK(f.mu_bottom.D_c == Approx(2.0).margin(4 * f.mu_bottom.D_c_err));
  INFO("v_mean D_c " << f.v_mean.D_c << " +- " << f.v_mean.D_c_err << " chi2 " << f.v_mean.quality.chi2);
  CHECK(f.v_mean.D_c == Approx(0.8).margin(4 * f.v_mean.D_c_err));
  CHECK(f.v_mean.y_inf == Approx(0.5).margin(4 * f.v_mean.y_inf_err));
  // One record without them (an older run, an import): no momentum curves, the rest unchanged.
  records.back().mu_bottom.clear();
  records.back().v_mean.clear();
  const StepCurve c2 = average(records, 0);
  CHECK(c2.mu_bottom.empty());
  CHECK_FALSE(fit_step(c2, 1.0, 1.0).has_momentum);
}
