// SPDX-License-Identifier: MIT
// Bad parameters throw InvalidParameter naming field, value and range; solver failures throw
// SolverFailure with the time reached and the backend's message.
#include <catch2/catch.hpp>

#include <limits>
#include <string>

#include "helpers.hpp"

using namespace gouge::slider;
using gouge::friction::Constant;
using gouge::friction::Power;

namespace {
template <class F>
std::string field_of(F&& f) {
  try {
    f();
  } catch (const InvalidParameter& e) {
    return e.field();
  }
  return "(nothing thrown)";
}
const SpringBlock<Power> good{1.0, 0.6, 1.0, Power{0.3, 0.2, 0.3}};
}  // namespace

TEST_CASE("out-of-range block parameters", "[slider][errors]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double C : {0.0, -1.0, nan}) {
    auto b = good;
    b.evolution.tau = C;
    CHECK(field_of([&] { (void)solve(b, Method::cvode_bdf, Tolerances{}); }) == "slider.C");
  }
  for (double phi : {0.0, -0.3}) {
    auto b = good;
    b.law.phi = phi;
    CHECK(field_of([&] { (void)solve(b, Method::cvode_bdf, Tolerances{}); }) == "friction.phi");
  }
  auto b = good;
  b.mu_s = -0.1;
  CHECK(field_of([&] { (void)solve(b, Method::cvode_bdf, Tolerances{}); }) == "slider.mu_s");
  b = good;
  b.kappa = 0.0;
  CHECK(field_of([&] { (void)solve(b, Method::cvode_bdf, Tolerances{}); }) == "friction.kappa");
  SpringBlock<Constant> c{1.0, 0.6, 1.0, Constant{-0.1}};
  CHECK(field_of([&] { (void)solve(c, Method::analytic, Tolerances{}); }) == "friction.mu_d");
}

TEST_CASE("out-of-range tolerances", "[slider][errors]") {
  for (double v : {0.0, -1e-8}) {
    Tolerances t;
    t.rtol = v;
    CHECK(field_of([&] { (void)solve(good, Method::cvode_bdf, t); }) == "solver.rtol");
    t = Tolerances{};
    t.atol = v;
    CHECK(field_of([&] { (void)solve(good, Method::gsl_rk8pd, t); }) == "solver.atol");
  }
  Tolerances t;
  t.max_steps = 0;
  CHECK(field_of([&] { (void)solve(good, Method::cvode_bdf, t); }) == "solver.max_steps");
}

TEST_CASE("a method that cannot do the law", "[slider][errors]") {
  STATIC_REQUIRE(!supports<Power>(Method::analytic));
  STATIC_REQUIRE(supports<Constant>(Method::analytic));
  try {
    (void)solve(good, Method::analytic, Tolerances{});
    FAIL("no throw");
  } catch (const InvalidParameter& e) {
    CHECK(e.field() == "solver.method");
    CHECK(std::string(e.what()).find("constant") != std::string::npos);
  }
}

TEST_CASE("too few samples", "[slider][errors]") {
  CHECK(field_of([&] {
          (void)solve(
              good, Method::cvode_bdf, Tolerances{}, [](const Sample&) {}, 1);
        }) == "output.samples");
}

TEST_CASE("step budget exhausted: SolverFailure with the time reached and the backend's message", "[slider][errors]") {
  const Method m = GENERATE(from_range(slider_test::numerical_methods()));
  INFO("method " << name(m));
  Tolerances t;
  t.max_steps = 5;
  try {
    (void)solve(good, m, t);
    FAIL("no throw");
  } catch (const SolverFailure& e) {
    CHECK(e.method() == name(m));
    CHECK(e.t_reached() > 0.0);
    CHECK(e.t_reached() < 1.0);
    CHECK(!e.backend_message().empty());
  }
}

TEST_CASE("no stop by max_time: SolverFailure", "[slider][errors]") {
  const Method m = GENERATE(from_range(slider_test::numerical_methods()));
  INFO("method " << name(m));
  Tolerances t;
  t.max_time = 1.0;
  try {
    (void)solve(good, m, t);
    FAIL("no throw");
  } catch (const SolverFailure& e) {
    CHECK(e.t_reached() == Approx(1.0));
    CHECK(std::string(e.what()).find("max_time") != std::string::npos);
  }
}

TEST_CASE("method names round-trip", "[slider][errors]") {
  for (Method m : all_methods) CHECK(parse_method(name(m)) == m);
  CHECK(!parse_method("euler"));
}
