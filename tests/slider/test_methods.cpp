// SPDX-License-Identifier: MIT
// Every numerical method against the closed form, C from 1e-4 to 1e4: whole trajectory and stop time,
// to the accuracy the tolerances promise; and the sampling contract.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "helpers.hpp"

using namespace gouge::slider;
using gouge::friction::Constant;
using gouge::friction::Power;
using slider_test::bound;

TEST_CASE("every method matches the closed form along the trajectory and at the stop", "[slider][methods]") {
  const Method m = GENERATE(from_range(slider_test::numerical_methods()));
  const double C = GENERATE(1e-4, 1e-2, 1.0, 1e2, 1e4);
  const double rtol = GENERATE(1e-6, 1e-8);
  INFO("method " << name(m) << ", C = " << C << ", rtol = " << rtol);
  const SpringBlock<Constant> b{C, 0.6, 1.0, Constant{0.3}};
  Tolerances tol;
  tol.rtol = rtol;
  tol.atol = rtol * 1e-4;
  const Result exact = solve(b, Method::analytic, tol);
  slider_test::ClosedFormError e;
  const Result r = slider_test::solve_against_closed_form(b, m, tol, 501, e);
  REQUIRE(r.status == Status::stopped);
  CHECK(e.samples == 501);
  // One error scale for x and v: the oscillator rotates errors between them (v' = -x - mu), so the
  // global error of v is of the size of x's, mu_s, even when v itself is much smaller (large C).
  CHECK(e.x <= bound(tol, b.mu_s));
  CHECK(e.v <= bound(tol, b.mu_s));
  CHECK(e.mu <= bound(tol, b.mu_s));
  // The stop is a root of v: an error dv in v moves it by dv / |v'(stop)|.
  const double a_stop = std::abs(-exact.x_stop - exact.mu_stop);
  CHECK(std::abs(r.stop_time - exact.stop_time) <= bound(tol, b.mu_s) / a_stop);
  CHECK(std::abs(r.slip - exact.slip) <= bound(tol, b.mu_s));
  CHECK(std::abs(r.v_max - exact.v_max) <= bound(tol, b.mu_s));
  CHECK(std::abs(r.mu_stop - exact.mu_stop) <= bound(tol, b.mu_s));
}

TEST_CASE("tightening rtol tightens the stop time (the check can fail)", "[slider][methods]") {
  const Method m = GENERATE(from_range(slider_test::numerical_methods()));
  INFO("method " << name(m));
  const SpringBlock<Constant> b{1.0, 0.6, 1.0, Constant{0.3}};
  const Result exact = solve(b, Method::analytic, Tolerances{});
  Tolerances loose, tight;
  loose.rtol = 1e-4;
  loose.atol = 1e-8;
  tight.rtol = 1e-10;
  tight.atol = 1e-14;
  const double e_loose = std::abs(solve(b, m, loose).stop_time - exact.stop_time);
  const double e_tight = std::abs(solve(b, m, tight).stop_time - exact.stop_time);
  CHECK(e_tight < e_loose);
  CHECK(e_tight <= 1e-6);
}

TEST_CASE("samples: uniform grid from 0 to the stop, v > 0 inside, the last one the stop", "[slider][methods]") {
  const Method m = GENERATE(from_range(slider_test::numerical_methods()));
  INFO("method " << name(m));
  const SpringBlock<Power> b{1.0, 0.6, 1.0, Power{0.3, 0.2, 0.3}};
  std::vector<Sample> s;
  const Result r = solve(
      b, m, Tolerances{}, [&](const Sample& x) { s.push_back(x); }, 101);
  REQUIRE(s.size() == 101);
  CHECK(s.front().t == 0.0);
  CHECK(s.front().x == -0.6);
  CHECK(s.back().t == r.stop_time);
  CHECK(s.back().v == 0.0);
  for (std::size_t k = 1; k + 1 < s.size(); ++k) {
    CHECK(s[k].t == Approx(r.stop_time * static_cast<double>(k) / 100.0).epsilon(1e-14));
    CHECK(s[k].v > 0.0);
    CHECK(s[k].mu_ss == Approx(b.law.mu_ss(b.kappa * s[k].v)).epsilon(1e-15));
    CHECK(s[k].v <= r.v_max * (1 + 1e-6));
  }
  CHECK(r.stop_time > 0.5);  // the start (v = 0 at s = 0) is not the stop
}

TEST_CASE("all methods agree on the Fig. 4 power-law case", "[slider][methods][fig4]") {
  const SpringBlock<Power> b{1.0, 0.6, 1.0, Power{0.3, 0.2, 0.3}};
  Tolerances ref_tol;
  ref_tol.rtol = 1e-12;
  ref_tol.atol = 1e-16;
  const Result ref = solve(b, Method::gsl_rk8pd, ref_tol);
  const Method m = GENERATE(from_range(slider_test::numerical_methods()));
  INFO("method " << name(m));
  Tolerances tol;  // rtol 1e-8, atol 1e-12
  const Result r = solve(b, m, tol);
  const double a_stop = std::abs(-ref.x_stop - ref.mu_stop);
  CHECK(std::abs(r.stop_time - ref.stop_time) <= bound(tol, b.mu_s) / a_stop);
  CHECK(std::abs(r.slip - ref.slip) <= bound(tol, b.mu_s));
  CHECK(std::abs(r.v_max - ref.v_max) <= bound(tol, b.mu_s));
  CHECK(std::abs(r.mu_min - ref.mu_min) <= bound(tol, b.mu_s));
  CHECK(r.mu_min <= r.mu_stop);
}
