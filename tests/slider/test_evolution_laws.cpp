// SPDX-License-Identifier: MIT
// The spring-block on every evolution law (one typed body over the laws): every numerical method against a
// tight reference and the energy balance; the closed forms where they exist (the length-free limit of the
// mixed law against eqs. 11-12; the slip-controlled law with a constant mu_d, whose slip solves an energy
// equation in closed form); the start rule and the driven block.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "gouge/slider/rk4.hpp"
#include "helpers.hpp"

using namespace gouge::slider;
using gouge::friction::Constant;
using gouge::friction::LengthFree;
using gouge::friction::Mixed;
using gouge::friction::Power;
using gouge::friction::SlipControlled;
using slider_test::bound;

namespace {
// Each law with a start that slips: the length-free law from rest, the others from a small start speed, with
// D_c below mu_s - mu_ss (so that the spring is softer than the critical stiffness and the block accelerates).
template <class E>
SpringBlock<Power, E> sample_block();
template <>
SpringBlock<Power, LengthFree> sample_block<LengthFree>() {
  return {LengthFree{1.0}, 0.6, 1.0, Power{0.3, 0.2, 0.3}, 0.0};
}
template <>
SpringBlock<Power, SlipControlled> sample_block<SlipControlled>() {
  return {SlipControlled{0.05}, 0.6, 1.0, Power{0.3, 0.2, 0.3}, 1e-3};
}
template <>
SpringBlock<Power, Mixed> sample_block<Mixed>() {
  return {Mixed{0.05, 1.0}, 0.6, 1.0, Power{0.3, 0.2, 0.3}, 1e-3};
}

Tolerances tolerances(double rtol) {
  Tolerances t;
  t.rtol = rtol;
  t.atol = 1e-4 * rtol;
  return t;
}

// The slip of the slip-controlled block on a constant mu_d, in closed form. In the slip delta = x - x0 (v > 0),
// dmu/d(delta) = -(mu - mu_d) / D_c gives mu = mu_d + A e^{-delta/D_c} (A = mu_s - mu_d), and
// d(v^2/2)/d(delta) = -x - mu gives v^2/2 = v_init^2/2 + A delta - delta^2/2 - A D_c (1 - e^{-delta/D_c}).
// The stop is its first zero after the start: bracketed on a fine scan, refined by bisection.
double slip_controlled_slip(double mu_s, double mu_d, double D_c, double v_init) {
  const double A = mu_s - mu_d;
  auto e = [&](double d) { return 0.5 * v_init * v_init + A * d - 0.5 * d * d - A * D_c * (-std::expm1(-d / D_c)); };
  double a = 0.0, b = 0.0;
  for (int k = 1; k <= 200000; ++k) {
    b = 4.0 * A * k / 200000.0;
    if (e(b) <= 0.0) break;
    a = b;
  }
  for (int it = 0; it < 200; ++it) {
    const double m = 0.5 * (a + b);
    (e(m) > 0.0 ? a : b) = m;
  }
  return 0.5 * (a + b);
}
}  // namespace

#define EVOLUTION_LAWS LengthFree, SlipControlled, Mixed

TEMPLATE_TEST_CASE("every method on every evolution law agrees with a tight reference", "[slider][evolution]",
                   EVOLUTION_LAWS) {
  const auto b = sample_block<TestType>();
  REQUIRE(b.slips());
  Tolerances tight;
  tight.rtol = 1e-12;
  tight.atol = 1e-16;
  const Result ref = solve(b, Method::gsl_rk8pd, tight);
  REQUIRE(ref.status == Status::stopped);
  REQUIRE(ref.slip > 0.1);
  const Method m = GENERATE(from_range(slider_test::numerical_methods()));
  const double rtol = GENERATE(1e-6, 1e-8);
  INFO("law " << TestType::name << ", method " << name(m) << ", rtol " << rtol);
  const Tolerances tol = tolerances(rtol);
  const Result r = solve(b, m, tol);
  REQUIRE(r.status == Status::stopped);
  CHECK(std::abs(r.slip - ref.slip) <= bound(tol, ref.slip));
  CHECK(std::abs(r.stop_time - ref.stop_time) <= bound(tol, ref.stop_time));
  CHECK(std::abs(r.mu_stop - ref.mu_stop) <= bound(tol, 1.0));
  // Energy: the spring's release plus the start's kinetic energy is the frictional work (v = 0 at the stop).
  CHECK(std::abs(r.work - (r.energy_released + 0.5 * b.v_init * b.v_init)) <= bound(tol, r.work));
  // The trajectory samples follow the same law: mu stays between mu_ss's and mu_s while v > 0.
  std::vector<Sample> s;
  (void)solve(
      b, m, tol, [&](const Sample& p) { s.push_back(p); }, 201);
  REQUIRE(s.size() == 201);
  for (const auto& p : s) {
    CHECK(p.mu <= b.mu_s + bound(tol, 1.0));
    CHECK(p.mu >= b.law.mu0 - bound(tol, 1.0));
  }
  CHECK(s.back().t == r.stop_time);
}

TEMPLATE_TEST_CASE("fixed-step RK4 converges to the same slip on every evolution law", "[slider][evolution]",
                   EVOLUTION_LAWS) {
  const auto b = sample_block<TestType>();
  Tolerances tight;
  tight.rtol = 1e-12;
  tight.atol = 1e-16;
  const Result ref = solve(b, Method::gsl_rk8pd, tight);
  const Result coarse = solve_rk4(b, 1e-2, Tolerances{});
  const Result fine = solve_rk4(b, 1e-3, Tolerances{});
  INFO("law " << TestType::name << ": rk4 h = 1e-2 off by " << coarse.slip - ref.slip << ", h = 1e-3 by "
              << fine.slip - ref.slip);
  CHECK(std::abs(fine.slip - ref.slip) < 1e-6);
  CHECK(std::abs(fine.slip - ref.slip) < std::abs(coarse.slip - ref.slip) + 1e-12);
}

TEST_CASE("the mixed law with D_c = 0 is the closed form of eqs. 11-12", "[slider][evolution]") {
  const Method m = GENERATE(from_range(slider_test::numerical_methods()));
  const double C = GENERATE(1e-2, 1.0, 1e2);
  INFO("method " << name(m) << ", C = " << C);
  const SpringBlock<Constant> closed{C, 0.6, 1.0, Constant{0.3}};
  const SpringBlock<Constant, Mixed> mixed{Mixed{0.0, C}, 0.6, 1.0, Constant{0.3}, 0.0};
  REQUIRE(mixed.slips());  // D_c = 0 relaxes at rest: it starts from rest like the length-free law
  const Tolerances tol = tolerances(1e-9);
  const Result exact = solve(closed, Method::analytic, tol);
  const Result r = solve(mixed, m, tol);
  CHECK(std::abs(r.slip - exact.slip) <= bound(tol, exact.slip));
  CHECK(std::abs(r.stop_time - exact.stop_time) <= bound(tol, exact.stop_time));
}

TEST_CASE("the slip-controlled law on a constant mu_d matches its closed-form slip", "[slider][evolution]") {
  const Method m = GENERATE(from_range(slider_test::numerical_methods()));
  const double D_c = GENERATE(0.01, 0.1, 0.25);
  const double v_init = GENERATE(1e-4, 1e-2);
  INFO("method " << name(m) << ", D_c = " << D_c << ", v_init = " << v_init);
  const SpringBlock<Constant, SlipControlled> b{SlipControlled{D_c}, 0.6, 1.0, Constant{0.3}, v_init};
  const Tolerances tol = tolerances(1e-9);
  const Result r = solve(b, m, tol);
  REQUIRE(r.status == Status::stopped);
  const double slip = slip_controlled_slip(0.6, 0.3, D_c, v_init);
  CHECK(std::abs(r.slip - slip) <= bound(tol, slip));
  CHECK(std::abs(r.mu_stop - (0.3 + 0.3 * std::exp(-slip / D_c))) <= bound(tol, 1.0));
  // A mixed law with tau = 0 is the same block.
  const SpringBlock<Constant, Mixed> same{Mixed{D_c, 0.0}, 0.6, 1.0, Constant{0.3}, v_init};
  CHECK(std::abs(solve(same, m, tol).slip - slip) <= bound(tol, slip));
}

TEST_CASE("a law that does not evolve at rest needs a start speed; the closed form is refused", "[slider][evolution]") {
  auto field_of = [](auto&& f) -> std::string {
    try {
      f();
    } catch (const InvalidParameter& e) {
      return e.field();
    }
    return "";
  };
  const SpringBlock<Power, SlipControlled> rest{SlipControlled{0.05}, 0.6, 1.0, Power{}, 0.0};
  CHECK(field_of([&] { (void)solve(rest, Method::cvode_bdf, Tolerances{}); }) == "slider.v_init");
  const SpringBlock<Power, Mixed> mixed_rest{Mixed{0.05, 1.0}, 0.6, 1.0, Power{}, 0.0};
  CHECK(field_of([&] { (void)solve(mixed_rest, Method::cvode_bdf, Tolerances{}); }) == "slider.v_init");
  const SpringBlock<Constant, SlipControlled> sc{SlipControlled{0.05}, 0.6, 1.0, Constant{0.3}, 1e-3};
  CHECK(field_of([&] { (void)solve(sc, Method::analytic, Tolerances{}); }) == "solver.method");
  const SpringBlock<Constant> moving{LengthFree{1.0}, 0.6, 1.0, Constant{0.3}, 1e-3};
  CHECK(field_of([&] { (void)solve(moving, Method::analytic, Tolerances{}); }) == "solver.method");
  CHECK(field_of([&] {
          (void)solve(SpringBlock<Power, SlipControlled>{SlipControlled{0.0}, 0.6, 1.0, Power{}, 1e-3}, Method::cvode_bdf,
                      Tolerances{});
        }) == "friction.D_c");
  CHECK(field_of([&] {
          (void)solve(SpringBlock<Power, Mixed>{Mixed{0.0, 0.0}, 0.6, 1.0, Power{}, 1e-3}, Method::cvode_bdf, Tolerances{});
        }) == "slider.C");
  // Above the critical stiffness (D_c > mu_s - mu_d) the started block decelerates at once and stops after a
  // slip of the order of v_init: stable sliding, not an instability.
  const SpringBlock<Constant, SlipControlled> stiff{SlipControlled{1.0}, 0.6, 1.0, Constant{0.3}, 1e-3};
  const Result r = solve(stiff, Method::cvode_bdf, Tolerances{});
  CHECK(r.status == Status::stopped);
  CHECK(r.slip < 1e-2);
  CHECK(r.slip == Approx(slip_controlled_slip(0.6, 0.3, 1.0, 1e-3)).epsilon(1e-6));
}

TEMPLATE_TEST_CASE("the driven block starts from rest on every evolution law", "[slider][evolution]", EVOLUTION_LAWS) {
  auto b = sample_block<TestType>();
  b.v_init = 0.0;
  const DrivenBlock<Power, TestType> d{b, 0.01};
  REQUIRE(d.slips());
  const Method m = GENERATE(Method::cvode_bdf, Method::gsl_rk8pd);
  const Result r = solve(d, m, tolerances(1e-9));
  INFO("law " << TestType::name << ", method " << name(m));
  CHECK(r.status == Status::stopped);
  CHECK(r.slip > 0.1);
  CHECK(r.x_stop > -b.mu_s);  // the spring was unloaded by the slip
}
