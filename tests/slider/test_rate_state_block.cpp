// SPDX-License-Identifier: MIT
// The spring-block on the aging and slip laws: every method against an independent tight solve, the energy
// balance, the start and the no-slip outcomes, bad parameters.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "helpers.hpp"

using namespace gouge::slider;
namespace fr = gouge::friction;

namespace {
Tolerances tol(double rtol, double atol) {
  Tolerances t;
  t.rtol = rtol;
  t.atol = atol;
  t.max_steps = 100000;
  return t;
}
template <class E>
void check_methods() {
  const RateStateBlock<E> b{};  // a = 0.01, b = 0.015, D_c = 1e-3, V* = 1, mu* = 0.6, mu_s = 0.7, v_init = 1e-3
  REQUIRE(b.slips());
  CHECK(b.friction(b.ode_start().data()) == Approx(b.mu_s).epsilon(1e-12));
  const Result ref = solve(b, Method::gsl_rk8pd, tol(1e-12, 1e-16));
  const Result confirm = solve(b, Method::cvode_bdf, tol(1e-11, 1e-15));
  CHECK(std::abs(ref.slip - confirm.slip) < 1e-8);
  CHECK(std::abs(ref.stop_time - confirm.stop_time) < 1e-7);
  CHECK(ref.slip > 0.1);
  CHECK(ref.mu_stop < b.mu_s);
  for (Method m : slider_test::numerical_methods()) {
    INFO(E::name << ", method " << name(m));
    const Tolerances t = tol(1e-8, 1e-12);
    const Result r = solve(b, m, t);
    CHECK(r.status == Status::stopped);
    CHECK(std::abs(r.slip - ref.slip) <= slider_test::bound(t, b.mu_s));
    CHECK(std::abs(r.v_max - ref.v_max) <= slider_test::bound(t, b.mu_s));
    // Energy: the kinetic energy is v_init^2/2 at both ends, so the work equals the spring energy released.
    CHECK(std::abs(r.work - r.energy_released) <= slider_test::bound(t, b.mu_s));
  }
}
}  // namespace

TEST_CASE("rate-and-state block, aging law: methods agree, energy balances", "[slider][rate-state]") {
  check_methods<fr::Aging>();
}
TEST_CASE("rate-and-state block, slip law: methods agree, energy balances", "[slider][rate-state]") {
  check_methods<fr::Slip>();
}

TEST_CASE("rate-and-state block: no slip at or below steady state, or without evolution", "[slider][rate-state]") {
  RateStateBlock<fr::Aging> b{};
  b.mu_s = b.p.mu(b.v_init, b.p.theta_ss(b.v_init));  // exactly steady at the creep speed
  const Result r = solve(b, Method::cvode_bdf, Tolerances{});
  CHECK(r.status == Status::no_slip);
  CHECK(r.slip == 0.0);
  CHECK(r.mu_stop == b.mu_s);
  b.mu_s = 0.7;
  b.p.b = 0.0;
  CHECK(solve(b, Method::gsl_rk8pd, Tolerances{}).status == Status::no_slip);
}

TEST_CASE("rate-and-state block: analytic refused, bad parameters named", "[slider][rate-state]") {
  RateStateBlock<fr::Slip> b{};
  CHECK_THROWS_AS(solve(b, Method::analytic, Tolerances{}), InvalidParameter);
  b.p.D_c = 0.0;
  try {
    (void)solve(b, Method::cvode_bdf, Tolerances{});
    FAIL("no throw");
  } catch (const InvalidParameter& e) {
    CHECK(e.field() == "friction.D_c");
  }
  b = RateStateBlock<fr::Slip>{};
  b.v_init = -1.0;
  try {
    (void)solve(b, Method::cvode_bdf, Tolerances{});
    FAIL("no throw");
  } catch (const InvalidParameter& e) {
    CHECK(e.field() == "slider.v_init");
  }
}

TEST_CASE("rate-and-state block: mu_min is the minimum of mu over the slip, not the value at the stop",
          "[slider][rate-state]") {
  // Aging law with a short D_c and a slow creep speed: theta heals during the deceleration faster than the
  // direct effect a ln v falls, so mu turns up before v reaches v_init: an interior minimum.
  RateStateBlock<fr::Aging> b{};
  b.p.D_c = 1e-5;
  b.v_init = 1e-4;
  REQUIRE(b.slips());
  const Tolerances t = tol(1e-10, 1e-14);
  const Result ref = solve(b, Method::gsl_rk8pd, t);
  // The minimum over a dense sample of the same method (the sample's minimum is >= the true one, and within
  // mu'' h^2 / 8 ~ 1e-12 of it on this grid).
  std::vector<double> grid;
  for (int k = 0; k <= 20000; ++k) grid.push_back(ref.stop_time * k / 20000.0);
  double sampled = 1e300;
  sample_at(b, Method::gsl_rk8pd, t, grid, [&](const Sample& s) { sampled = std::min(sampled, s.mu); });
  CHECK(ref.mu_min < ref.mu_stop - 1e-3);
  CHECK(ref.t_mu_min > 0.0);
  CHECK(ref.t_mu_min < ref.stop_time);
  CHECK(std::abs(ref.mu_min - sampled) <= 1e-9);
  for (Method m : slider_test::numerical_methods()) {
    INFO("method " << name(m));
    const Result r = solve(b, m, t);
    CHECK(std::abs(r.mu_min - ref.mu_min) <= 1e-8);
    CHECK(std::abs(r.t_mu_min - ref.t_mu_min) <= 1e-3);
  }
}
