// SPDX-License-Identifier: MIT
// The closed form (eqs. 11-12): it solves the ODE, starts right, and has the C -> 0 and C -> infinity limits.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

#include "gouge/slider/slider.hpp"

using namespace gouge::slider;
using gouge::friction::Constant;

namespace {
SpringBlock<Constant> block(double C) { return {C, 0.6, 1.0, Constant{0.3}}; }
}  // namespace

TEST_CASE("closed form satisfies x'' = -x - mu, mu' = -(mu - mu_d)/C and the initial conditions", "[slider][analytic]") {
  for (double C : {1e-2, 1.0, 1e2}) {
    const auto b = block(C);
    const State y0 = detail::analytic_state(b, 0.0);
    CHECK(y0[ix] == Approx(-0.6).margin(1e-15));
    CHECK(y0[iv] == Approx(0.0).margin(1e-15));
    CHECK(y0[imu] == Approx(0.6).margin(1e-15));
    for (double s : {0.3, 1.0, 2.5}) {
      const double h = 1e-4;
      const State ym = detail::analytic_state(b, s - h), y = detail::analytic_state(b, s),
                  yp = detail::analytic_state(b, s + h);
      // Central differences: O(h^2) = 1e-8 truncation, scaled by the derivatives' size (~1/C^2 for mu).
      const double scale = 1.0 + 1.0 / (C * C);
      CHECK((yp[ix] - ym[ix]) / (2 * h) == Approx(y[iv]).margin(1e-7 * scale));
      CHECK((yp[iv] - ym[iv]) / (2 * h) == Approx(-y[ix] - y[imu]).margin(1e-7 * scale));
      CHECK((yp[imu] - ym[imu]) / (2 * h) == Approx(-(y[imu] - 0.3) / C).margin(1e-7 * scale));
    }
  }
}

TEST_CASE("analytic stop: v = 0 there, v > 0 before it", "[slider][analytic]") {
  for (double C : {1e-4, 1e-2, 1.0, 1e2, 1e4}) {
    const auto b = block(C);
    const Result r = solve(b, Method::analytic, Tolerances{});
    REQUIRE(r.status == Status::stopped);
    CHECK(r.stop_time > 0.0);
    CHECK(r.stop_time < 2 * std::numbers::pi);
    // v at the computed stop is zero to round-off of v's own size (v_max).
    CHECK(std::abs(detail::analytic_state(b, r.stop_time)[iv]) <= 1e-13 * r.v_max);
    for (int k = 1; k < 1000; ++k) CHECK(detail::analytic_state(b, r.stop_time * k / 1000.0)[iv] > 0.0);
    CHECK(r.t_v_max > 0.0);
    CHECK(r.t_v_max < r.stop_time);
    CHECK(r.mu_min == r.mu_stop);
  }
}

TEST_CASE("C -> 0: stop at s = pi with slip 2 (mu_s - mu_d)", "[slider][analytic][limits]") {
  // Expansion of v = 0 near pi: stop = pi + C + O(C^2), slip = 2A (1 + O(C^2)).
  for (double C : {1e-4, 1e-6}) {
    const Result r = solve(block(C), Method::analytic, Tolerances{});
    CHECK(std::abs(r.stop_time - (std::numbers::pi + C)) <= 10 * C * C);
    CHECK(r.slip == Approx(2 * 0.3).epsilon(10 * C * C + 1e-14));
    CHECK(r.v_max == Approx(0.3).epsilon(10 * C));
  }
}

TEST_CASE("C -> infinity: mu stays at mu_s, stop approaches 2 pi, slip vanishes like 2 pi A / C",
          "[slider][analytic][limits]") {
  for (double C : {1e4, 1e6}) {
    const Result r = solve(block(C), Method::analytic, Tolerances{});
    // Root of (1 - cos s) - (s - sin s)/C near 2 pi: s = 2 pi - sqrt(4 pi / C) (leading order).
    CHECK(r.stop_time == Approx(2 * std::numbers::pi - std::sqrt(4 * std::numbers::pi / C)).epsilon(0.1 / std::sqrt(C)));
    CHECK(r.slip == Approx(2 * std::numbers::pi * 0.3 / C).epsilon(0.05));
  }
}

TEST_CASE("no slip when mu_s <= mu_d: returns at once", "[slider][analytic]") {
  for (Method m : all_methods) {
    SpringBlock<Constant> b{1.0, 0.3, 1.0, Constant{0.3}};
    const Result r = solve(b, m, Tolerances{});
    CHECK(r.status == Status::no_slip);
    CHECK(r.slip == 0.0);
    CHECK(r.stop_time == 0.0);
  }
}
