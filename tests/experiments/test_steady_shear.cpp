// SPDX-License-Identifier: MIT
// Steady-shear averages: hand-sized series, the batch-means error, the inertial number of friction/granular.hpp,
// and the streaming form against the finished-series form.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include "gouge/analysis/fits.hpp"
#include "gouge/dem/errors.hpp"
#include "gouge/experiments/steady_shear.hpp"
#include "gouge/friction/granular.hpp"

using namespace gouge;
using namespace gouge::experiments;

TEST_CASE("steady shear: samples past the transient only, population std, no error below 20 samples", "[experiments]") {
  const std::vector<ShearSample> s = {{0.0, 9.0, 9.0, 9.0},
                                      {0.05, 9.0, 9.0, 9.0},  // transient
                                      {0.1, 0.3, 3.0, 4.0},
                                      {0.2, 0.5, 3.2, 4.0},
                                      {0.3, 0.4, 3.1, 4.0}};
  SteadyShearOptions o;
  o.transient_strain = 0.1;
  const ShearLoading load{-1e-3, 1e-3, 1.0};  // the sign of V does not enter I
  const SteadyShear r = steady_shear(s, load, o);
  CHECK(r.samples == 3);
  CHECK(r.mu.mean == Approx(0.4).epsilon(1e-15));
  CHECK(r.mu.std == Approx(std::sqrt(0.02 / 3.0)).epsilon(1e-14));
  CHECK(r.H.mean == Approx(3.1).epsilon(1e-15));
  CHECK(r.contacts_per_particle.mean == 4.0);
  CHECK_FALSE(r.mu.err.has_value());
  // I = (V/H) sqrt(m/(P d)) (Hatano 2009), with d = 1: the friction module's formula.
  CHECK(r.inertial_number == friction::inertial_number(1e-3, r.H.mean, 1.0, 1.0, 1e-3));
  CHECK(r.inertial_number == Approx(1e-3 / 3.1 * std::sqrt(1.0 / 1e-3)).epsilon(1e-15));
}

TEST_CASE("steady shear: errors from batch means, and NaN when nothing is steady", "[experiments]") {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g(0.0, 0.02);
  std::vector<ShearSample> s;
  std::vector<double> mu;
  double ar = 0.0;  // correlated noise: the batch error exceeds std / sqrt(n)
  for (int k = 0; k < 400; ++k) {
    ar = 0.9 * ar + g(rng);
    s.push_back({0.01 * k, 0.35 + ar, 3.0 + 0.1 * ar, 4.0});
    mu.push_back(0.35 + ar);
  }
  const SteadyShear r = steady_shear(s, {1e-3, 1e-3, 1.0});
  REQUIRE(r.mu.err.has_value());
  CHECK(*r.mu.err == analysis::batch_mean(mu, 10).std_error);
  CHECK(*r.mu.err > 2.0 * r.mu.std / std::sqrt(400.0));

  SteadyShearOptions late;
  late.transient_strain = 100.0;
  const SteadyShear none = steady_shear(s, {1e-3, 1e-3, 1.0}, late);
  CHECK(none.samples == 0);
  CHECK(std::isnan(none.mu.mean));
  CHECK(std::isnan(none.mu.std));
  CHECK(std::isnan(none.inertial_number));
  CHECK_FALSE(none.mu.err.has_value());
  CHECK_THROWS_AS(steady_shear(s, {1e-3, 0.0, 1.0}), dem::InvalidParameter);
  SteadyShearOptions bad;
  bad.batches = 1;
  CHECK_THROWS_WITH(steady_shear(s, {1e-3, 1e-3, 1.0}, bad), Catch::Contains("batches"));
}

TEST_CASE("the streaming average equals the finished series' and continues from its state", "[experiments]") {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  std::vector<ShearSample> s;
  for (int k = 0; k < 100; ++k) s.push_back({0.002 * k, 0.36 + u(rng), 3.0 + u(rng), 4.0 + u(rng)});
  const ShearLoading load{1e-3, 1e-3, 1.0};
  SteadyShearOptions o;
  o.transient_strain = 0.05;
  const SteadyShear want = steady_shear(s, load, o);

  SteadyShearAverage first(0.05, 3.0);
  for (int k = 0; k < 60; ++k) first.add(s[static_cast<std::size_t>(k)]);
  SteadyShearAverage rest(0.05, 3.0, first.state());  // as after a checkpoint
  for (int k = 60; k < 100; ++k) rest.add(s[static_cast<std::size_t>(k)]);
  const SteadyShear got = rest.result(load);
  CHECK(got.samples == want.samples);
  CHECK(got.mu.mean == Approx(want.mu.mean).epsilon(1e-14));
  CHECK(got.mu.std == Approx(want.mu.std).epsilon(1e-12));
  CHECK(got.H.mean == Approx(want.H.mean).epsilon(1e-14));
  CHECK(got.contacts_per_particle.mean == Approx(want.contacts_per_particle.mean).epsilon(1e-14));
  CHECK(got.inertial_number == Approx(want.inertial_number).epsilon(1e-14));
  CHECK_FALSE(got.mu.err.has_value());
  CHECK_THROWS_AS(SteadyShearAverage(0.0, 0.0), dem::InvalidParameter);
}
