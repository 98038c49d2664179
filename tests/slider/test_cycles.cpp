// SPDX-License-Identifier: MIT
// Driven stick-slip: with a load point at velocity v0 the slip of a constant-mu_d block has the closed form
// u(s) = u_single(s) + v0 (1 - cos s) (block velocity), displacement D(s) = D_single(s) + v0 (s - sin s).
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "helpers.hpp"

using namespace gouge::slider;
using gouge::friction::Constant;
using gouge::friction::Power;

namespace {
struct Closed {
  SpringBlock<Constant> b;
  double v0;
  [[nodiscard]] double u(double s) const { return detail::analytic_state(b, s)[iv] + v0 * (1.0 - std::cos(s)); }
  [[nodiscard]] double D(double s) const { return detail::analytic_state(b, s)[ix] + b.mu_s + v0 * (s - std::sin(s)); }
  [[nodiscard]] double stop() const {  // the first fall of u through 0 after the start
    double a = 0.1;
    while (u(a + 0.01) > 0.0) a += 0.01;
    double c = a + 0.01;
    for (int k = 0; k < 200; ++k) {
      const double m = 0.5 * (a + c);
      (u(m) > 0.0 ? a : c) = m;
    }
    return 0.5 * (a + c);
  }
};
}  // namespace

TEST_CASE("driven slip of a constant mu_d equals the closed form with drive", "[slider][cycles]") {
  const double v0 = GENERATE(1e-3, 1e-2, 0.1);
  const DrivenBlock<Constant> d{{1.0, 0.6, 1.0, Constant{0.3}}, v0};
  const Closed c{d.block, v0};
  Tolerances t;
  t.rtol = 1e-10;
  t.atol = 1e-14;
  for (Method m : slider_test::numerical_methods()) {
    INFO("v0 = " << v0 << ", method " << name(m));
    const Result r = solve(d, m, t);
    const double ts = c.stop();
    CHECK(r.stop_time == Approx(ts).epsilon(1e-6));
    CHECK(r.slip == Approx(c.D(ts)).epsilon(1e-6));
    // The stress drop is the slip less the load point's advance.
    CHECK(r.x_stop - r.x0 == Approx(c.D(ts) - v0 * ts).epsilon(1e-6));
  }
}

TEST_CASE("v0 = 0 gives the single slip exactly", "[slider][cycles]") {
  const DrivenBlock<Power> d{{1.0, 0.6, 1.0, Power{0.3, 0.2, 0.3}}, 0.0};
  const Result a = solve(d, Method::cvode_bdf, Tolerances{});
  const Result b = solve(d.block, Method::cvode_bdf, Tolerances{});
  CHECK(a.stop_time == b.stop_time);
  CHECK(a.slip == b.slip);
}

TEST_CASE("driven block: analytic refused, negative v0 refused", "[slider][cycles]") {
  DrivenBlock<Constant> d{{1.0, 0.6, 1.0, Constant{0.3}}, 0.01};
  CHECK_THROWS_AS(solve(d, Method::analytic, Tolerances{}), InvalidParameter);
  d.v0 = -1.0;
  try {
    (void)solve(d, Method::cvode_bdf, Tolerances{});
    FAIL("no throw");
  } catch (const InvalidParameter& e) {
    CHECK(e.field() == "slider.v0");
  }
}
