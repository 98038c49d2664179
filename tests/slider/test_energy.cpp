// SPDX-License-Identifier: MIT
// Energy balance over one slip: the spring energy released equals the frictional work int mu v ds.
#include <catch2/catch.hpp>

#include <cmath>

#include "helpers.hpp"

using namespace gouge::slider;
using gouge::friction::Midi;
using gouge::friction::Power;
using slider_test::bound;

TEST_CASE("power law: spring energy released = frictional work, to tolerance", "[slider][energy]") {
  const Method m = GENERATE(from_range(slider_test::numerical_methods()));
  const double C = GENERATE(1e-2, 1.0, 1e2);
  INFO("method " << name(m) << ", C = " << C);
  const SpringBlock<Power> b{C, 0.6, 1.0, Power{0.3, 0.2, 0.3}};
  const Tolerances tol;
  const Result r = solve(b, m, tol);
  REQUIRE(r.status == Status::stopped);
  CHECK(r.work > 0.0);
  // E = (x0^2 - x^2)/2 and w each carry an error of the bound; E's is amplified by |x| <= mu_s.
  CHECK(std::abs(r.energy_released - r.work) <= (1 + b.mu_s) * bound(tol, b.mu_s));
}

TEST_CASE("midi law: energy balance and a slip that stops", "[slider][energy]") {
  const Method m = GENERATE(from_range(slider_test::numerical_methods()));
  INFO("method " << name(m));
  const SpringBlock<Midi> b{1.0, 0.6, 1.0, Midi{0.38, 0.64, 0.279}};
  const Tolerances tol;
  const Result r = solve(b, m, tol);
  REQUIRE(r.status == Status::stopped);
  CHECK(std::abs(r.energy_released - r.work) <= (1 + b.mu_s) * bound(tol, b.mu_s));
}

TEST_CASE("power law below its rest friction does not slip", "[slider][energy]") {
  const SpringBlock<Power> b{1.0, 0.3, 1.0, Power{0.3, 0.2, 0.3}};
  const Result r = solve(b, Method::cvode_bdf, Tolerances{});
  CHECK(r.status == Status::no_slip);
  CHECK(r.slip == 0.0);
}
