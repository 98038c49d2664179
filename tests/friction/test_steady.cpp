// SPDX-License-Identifier: MIT
// Every steady-state law: slope against finite differences, the rest extension, known values.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "gouge/friction/evolution.hpp"
#include "gouge/friction/steady.hpp"

using namespace gouge::friction;

namespace {
template <class L>
L sample_law();
template <>
Constant sample_law<Constant>() {
  return {0.45};
}
template <>
Power sample_law<Power>() {
  return {0.3, 0.2, 0.3};
}
template <>
Midi sample_law<Midi>() {
  return {0.38, 0.64, 0.279};
}
}  // namespace

TEMPLATE_TEST_CASE("steady law slope matches a central difference", "[friction]", Constant, Power, Midi) {
  const TestType law = sample_law<TestType>();
  for (double I : {1e-6, 1e-4, 1e-2, 0.1, 1.0, 10.0}) {
    const double h = 1e-5 * I;
    const double fd = (law.mu_ss(I + h) - law.mu_ss(I - h)) / (2 * h);
    CHECK(law.dmu_ss_dI(I) == Approx(fd).epsilon(1e-6).margin(1e-12));
  }
}

TEMPLATE_TEST_CASE("steady law is finite, continuous at rest and flat below I = 0", "[friction]", Constant, Power, Midi) {
  const TestType law = sample_law<TestType>();
  const double rest = law.mu_ss(0.0);
  for (double I : {-1.0, -1e-300, -0.0, 0.0}) {
    CHECK(std::isfinite(law.mu_ss(I)));
    CHECK(law.mu_ss(I) == rest);
    CHECK(law.dmu_ss_dI(I) == 0.0);
  }
  // Continuity from above: mu_ss(I) -> mu_ss(0) as I -> 0+.
  CHECK(law.mu_ss(1e-30) == Approx(rest).margin(1e-8));
  CHECK(std::isfinite(law.dmu_ss_dI(std::numeric_limits<double>::denorm_min())));
}

TEMPLATE_TEST_CASE("steady law is non-decreasing in I", "[friction]", Constant, Power, Midi) {
  const TestType law = sample_law<TestType>();
  double prev = law.mu_ss(0.0);
  for (double I = 1e-8; I < 1e3; I *= 1.7) {
    const double mu = law.mu_ss(I);
    CHECK(mu >= prev);
    prev = mu;
  }
}

TEST_CASE("known values of each law", "[friction]") {
  CHECK(Constant{0.4}.mu_ss(3.0) == 0.4);
  const Power p{0.3, 0.2, 0.3};
  CHECK(p.mu_ss(1.0) == Approx(0.5).epsilon(1e-15));
  CHECK(p.mu_ss(1e-3) == Approx(0.3 + 0.2 * std::pow(1e-3, 0.3)).epsilon(1e-15));
  CHECK(p.mu_ss(1e-3) == Approx(0.3 + 0.2 * 0.125892541179417).epsilon(1e-12));
  const Midi m{0.38, 0.64, 0.279};
  CHECK(m.mu_ss(0.279) == Approx(0.51).epsilon(1e-15));  // halfway at I = I0
  CHECK(m.mu_ss(1e12) == Approx(0.64).epsilon(1e-9));
}

TEST_CASE("length-free law relaxes towards mu_ss at rate 1/tau (not tau)", "[friction]") {
  const LengthFree law{2.0};
  CHECK(law.rate(0.7, 0.5) == Approx(-0.1));
  CHECK(law.rate(0.3, 0.5) == Approx(0.1));
  CHECK(law.rate(0.5, 0.5) == 0.0);
  // Exact solution mu(t) = mu_ss + (mu0 - mu_ss) exp(-t / tau) (paper eq. 12): integrate with RK4.
  double mu = 0.9, t = 0.0;
  const double dt = 1e-3, mu_ss = 0.4;
  while (t < 3.0 - 1e-12) {
    const double k1 = law.rate(mu, mu_ss), k2 = law.rate(mu + 0.5 * dt * k1, mu_ss);
    const double k3 = law.rate(mu + 0.5 * dt * k2, mu_ss), k4 = law.rate(mu + dt * k3, mu_ss);
    mu += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    t += dt;
  }
  CHECK(mu == Approx(mu_ss + 0.5 * std::exp(-3.0 / 2.0)).epsilon(1e-10));
  CHECK(law.drate_dmu() == -0.5);
  CHECK(law.drate_dmu_ss() == 0.5);
}
