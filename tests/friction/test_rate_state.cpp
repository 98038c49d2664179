// SPDX-License-Identifier: MIT
// Rate-and-state laws: steady state, the regularized form against the classical one, and the evolution laws.
#include <catch2/catch.hpp>

#include <cmath>

#include "gouge/friction/friction.hpp"

using namespace gouge::friction;

TEST_CASE("rate-and-state steady state mu_ss(V) = mu* + (a - b) ln(V / V*)", "[friction][rate-state]") {
  const RateStateParams p{0.01, 0.015, 1e-5, 1e-6, 0.6};
  for (double V : {1e-9, 1e-6, 1e-3, 1.0}) {
    const double th = p.theta_ss(V);
    CHECK(p.mu_classic(V, th) == Approx(p.mu_ss(V)).epsilon(1e-14));
    CHECK(p.mu(V, th) == Approx(p.mu_ss(V)).epsilon(1e-12));  // regularized = classical away from V = 0
    CHECK(Aging{}.rate(V, th, p) == Approx(0.0).margin(1e-14));
    CHECK(Slip{}.rate(V, th, p) == Approx(0.0).margin(1e-14));
  }
}

TEST_CASE("regularized mu is finite and odd at V = 0", "[friction][rate-state]") {
  const RateStateParams p;
  CHECK(p.mu(0.0, 1.0) == 0.0);
  CHECK(p.mu(-1e-6, 1.0) == Approx(-p.mu(1e-6, 1.0)));
  CHECK(std::isfinite(p.mu(1e-300, 1.0)));
}

TEST_CASE("aging heals at rest, the slip law does not", "[friction][rate-state]") {
  const RateStateParams p;
  CHECK(Aging{}.rate(0.0, 5.0, p) == 1.0);
  CHECK(Slip{}.rate(0.0, 5.0, p) == 0.0);
  // Above steady state (theta too large) both laws decrease theta.
  CHECK(Aging{}.rate(1e-6, 100.0, p) < 0.0);
  CHECK(Slip{}.rate(1e-6, 100.0, p) < 0.0);
}

TEST_CASE("slip_rate inverts both forms of mu(V, psi)", "[friction][rate-state]") {
  using namespace gouge::friction;
  const RateStateParams p{0.005, 0.01, 10.0, 1.0, 0.6};
  for (double V : {1e-9, 1e-3, 1.0, 35.0, 1e3}) {
    for (double theta : {0.5, 10.0, 1e4}) {
      const double psi = p.psi(theta);
      CHECK(slip_rate(RateStateForm::logarithmic, p.a, p.V_star, p.mu_classic(V, theta), psi) == Approx(V).epsilon(1e-9));
      CHECK(slip_rate(RateStateForm::regularized, p.a, p.V_star, p.mu(V, theta), psi) == Approx(V).epsilon(1e-9));
    }
  }
  CHECK(slip_rate(RateStateForm::regularized, p.a, p.V_star, 0.0, p.psi(10.0)) == 0.0);  // odd in mu: no friction, no slip
  CHECK(make_state_evolution("aging").has_value());
  CHECK(std::holds_alternative<Slip>(*make_state_evolution("slip")));
  CHECK(!make_state_evolution("length-free").has_value());
}
