// SPDX-License-Identifier: MIT
// Stiff and extreme cases. Each either solves to its tolerance (against the closed form or an independent
// method) or ends with a SolverFailure within a bounded number of steps: never a hang, a NaN, or a silently
// wrong answer. The step budget here is 20000 so that every failure comes quickly.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "gouge/slider/rk4.hpp"
#include "helpers.hpp"

using namespace gouge::slider;
using gouge::friction::Constant;
using gouge::friction::Power;

namespace {

Tolerances quick(double rtol = 1e-8, double atol = 1e-12) {
  Tolerances t;
  t.rtol = rtol;
  t.atol = atol;
  t.max_steps = 20000;
  t.max_time = 100.0;
  return t;
}

bool finite(const Result& r) {
  for (double v : {r.stop_time, r.slip, r.v_max, r.mu_min, r.x_stop, r.mu_stop, r.work})
    if (!std::isfinite(v)) return false;
  return true;
}

// Outcome of one solve: solved (checked by the caller) or a clear failure.
struct Outcome {
  bool solved = false;
  Result r;
  std::string failure;
};

template <class Block>
Outcome attempt(const Block& b, Method m, const Tolerances& t) {
  Outcome o;
  try {
    o.r = solve(b, m, t);
    o.solved = true;
  } catch (const SolverFailure& e) {
    o.failure = e.what();
    CHECK(!e.backend_message().empty());
    CHECK(std::isfinite(e.t_reached()));
    CHECK(e.t_reached() <= t.max_time * (1 + 1e-12));
  }
  return o;
}

}  // namespace

TEST_CASE("C from 1e-8 to 1e8: the closed form to tolerance, or a clear failure", "[slider][extreme]") {
  const double C = GENERATE(1e-8, 1e-6, 1e-4, 1.0, 1e4, 1e6, 1e8);
  const SpringBlock<Constant> b{C, 0.6, 1.0, Constant{0.3}};
  const Result a = solve(b, Method::analytic, Tolerances{});
  REQUIRE(finite(a));
  const double vdot_stop = std::abs(a.x_stop + a.mu_stop);  // |v'| at the stop: the stop time's condition
  for (Method m : slider_test::numerical_methods()) {
    INFO("C = " << C << ", method " << name(m));
    const Tolerances t = quick();
    const Outcome o = attempt(b, m, t);
    if (o.solved) {
      REQUIRE(finite(o.r));
      CHECK(std::abs(o.r.slip - a.slip) <= slider_test::bound(t, b.mu_s));
      CHECK(std::abs(o.r.stop_time - a.stop_time) <= slider_test::bound(t, b.mu_s) / vdot_stop);
    } else {
      INFO(o.failure);
      CHECK(o.failure.find("failed at s =") != std::string::npos);
    }
  }
  // What must happen, by regime (docs/slider.md, "Which method where"):
  if (C <= 1e4) CHECK(attempt(b, Method::cvode_bdf, quick()).solved);  // BDF solves the stiff and the soft end
  if (C <= 1e-6) {                                                     // explicit RK: out of step budget
    const Outcome o = attempt(b, Method::gsl_rk8pd, quick());
    CHECK(!o.solved);
    CHECK(o.failure.find("max_steps") != std::string::npos);
  }
  if (C >= 1e8) CHECK(attempt(b, Method::cvode_bdf, quick()).solved);  // the tolerances act on the slip
}

TEST_CASE("tiny slips: C from 1e-8 to 1e8 at rtol 1e-8 and the default atol match the closed form", "[slider][extreme]") {
  // The slip falls from 2 (mu_s - mu_d) to 2 pi (mu_s - mu_d) / C = 1.3e-8; the tolerances act on the slip
  // (Tolerances), so the bound is relative: K (rtol |slip| + atol min(1, S)), S the slip scale.
  const double C = GENERATE(1e-8, 1e-6, 1e-4, 1e-2, 1.0, 1e2, 1e4, 1e6, 1e8);
  const SpringBlock<Constant> b{C, 0.6, 1.0, Constant{0.4}};
  const Result a = solve(b, Method::analytic, Tolerances{});
  const double S = detail::slip_scale(b);
  CHECK(S <= 2.0 * (b.mu_s - b.law.mu_d));
  CHECK(S >= 0.1 * a.slip);  // S estimates the slip
  Tolerances t;              // rtol 1e-8, atol 1e-12: the defaults
  std::vector<Method> methods{Method::cvode_bdf, Method::cvode_adams, Method::gsl_msbdf};
  if (C >= 1e-4) methods.insert(methods.end(), {Method::gsl_rk8pd, Method::gsl_rkf45});  // explicit: not stiff
  for (Method m : methods) {
    INFO("C = " << C << ", method " << name(m));
    const Result r = solve(b, m, t);
    CHECK(std::abs(r.slip - a.slip) <= slider_test::K * (t.rtol * a.slip + t.atol * S));
    CHECK(std::abs(r.work - r.energy_released) <= slider_test::K * (t.rtol * a.work + t.atol * S));
    CHECK(std::abs(r.v_max - a.v_max) <= slider_test::K * (t.rtol * a.v_max + t.atol * S));
  }
}

TEST_CASE("C = 1e8 with tolerances that resolve the slip: the closed form", "[slider][extreme]") {
  const SpringBlock<Constant> b{1e8, 0.6, 1.0, Constant{0.3}};
  const Result a = solve(b, Method::analytic, Tolerances{});
  const Tolerances t = quick(1e-12, 1e-16);
  const Outcome o = attempt(b, Method::gsl_rkf45, t);
  REQUIRE(o.solved);
  CHECK(std::abs(o.r.slip - a.slip) <= 1e-3 * a.slip);
}

TEST_CASE("phi in {0.05, 0.3, 1}: every method agrees with an independent tight solve", "[slider][extreme]") {
  const double phi = GENERATE(0.05, 0.3, 1.0);
  const SpringBlock<Power> b{1.0, 0.6, 1.0, Power{0.3, 0.2, phi}};
  const Result ref = solve(b, Method::gsl_rk8pd, quick(1e-13, 1e-17));
  const Result confirm = solve(b, Method::cvode_bdf, quick(1e-12, 1e-16));
  CHECK(std::abs(ref.slip - confirm.slip) <= 1e-8);
  for (Method m : slider_test::numerical_methods()) {
    INFO("phi = " << phi << ", method " << name(m));
    const Tolerances t = quick();
    const Outcome o = attempt(b, m, t);
    REQUIRE(o.solved);
    REQUIRE(finite(o.r));
    CHECK(std::abs(o.r.slip - ref.slip) <= slider_test::bound(t, b.mu_s));
    CHECK(std::abs(o.r.stop_time - ref.stop_time) <= slider_test::bound(t, b.mu_s) / std::abs(ref.x_stop + ref.mu_stop));
  }
}

TEST_CASE("kappa from 1e-6 to 1: solved; kappa >= 1e3: overdamped creep, a clear failure", "[slider][extreme]") {
  const double kappa = GENERATE(1e-6, 1e-3, 1.0, 1e3, 1e6);
  const SpringBlock<Power> b{1.0, 0.6, kappa, Power{0.3, 0.2, 0.3}};
  for (Method m : slider_test::numerical_methods()) {
    INFO("kappa = " << kappa << ", method " << name(m));
    const Outcome o = attempt(b, m, quick());
    if (kappa <= 1.0) {
      REQUIRE(o.solved);
      const Result ref = solve(b, Method::gsl_rk8pd, quick(1e-13, 1e-17));
      CHECK(std::abs(o.r.slip - ref.slip) <= slider_test::bound(quick(), b.mu_s));
    } else {
      // mu_ss(kappa v) rises so fast with v that the slip is overdamped: v decays to 0 without crossing it,
      // so the block has not stopped by max_time (or the budget runs out first). Both are SolverFailures.
      CHECK(!o.solved);
      const bool clear = o.failure.find("max_time") != std::string::npos || o.failure.find("max_steps") != std::string::npos;
      CHECK(clear);
    }
  }
}

TEST_CASE("mu_s = mu_d: no net drive, zero slip, returns at once", "[slider][extreme]") {
  const SpringBlock<Constant> b{1.0, 0.3, 1.0, Constant{0.3}};
  for (Method m : all_methods) {
    const Result r = solve(b, m, quick());
    CHECK(r.status == Status::no_slip);
    CHECK(r.slip == 0.0);
    CHECK(r.steps == 0);
    CHECK(r.rhs_evals == 0);
  }
}

TEST_CASE("mu_s <= mu_ss(0): the block never starts, zero slip", "[slider][extreme]") {
  for (double mu_s : {0.0, 0.2, 0.3}) {
    const SpringBlock<Power> b{1.0, mu_s, 1.0, Power{0.3, 0.2, 0.3}};
    for (Method m : slider_test::numerical_methods()) {
      const Result r = solve(b, m, quick());
      CHECK(r.status == Status::no_slip);
      CHECK(r.slip == 0.0);
      CHECK(r.steps == 0);
    }
    CHECK(solve_rk4(b, 0.01, quick()).status == Status::no_slip);
  }
}

TEST_CASE("very large mu_s - mu_d: relative accuracy is kept", "[slider][extreme]") {
  const double mu_s = GENERATE(10.0, 1e3, 1e6);
  const SpringBlock<Constant> b{1.0, mu_s, 1.0, Constant{0.3}};
  const Result a = solve(b, Method::analytic, Tolerances{});
  for (Method m : slider_test::numerical_methods()) {
    INFO("mu_s = " << mu_s << ", method " << name(m));
    const Tolerances t = quick(1e-8, 1e-12 * mu_s);
    const Outcome o = attempt(b, m, t);
    REQUIRE(o.solved);
    CHECK(std::abs(o.r.slip - a.slip) <= slider_test::bound(t, mu_s));
    CHECK(std::abs(o.r.stop_time - a.stop_time) <= 1e-5);
  }
}

TEST_CASE("rk4-fixed: converges on the soft case, diverges clearly above its stability limit", "[slider][extreme][rk4]") {
  const SpringBlock<Constant> soft{1.0, 0.6, 1.0, Constant{0.3}};
  const Result a = solve(soft, Method::analytic, Tolerances{});
  const Result r = solve_rk4(soft, 1e-2, quick());
  CHECK(std::abs(r.stop_time - a.stop_time) < 1e-8);
  CHECK(std::abs(r.slip - a.slip) < 1e-8);
  const SpringBlock<Constant> stiff{1e-4, 0.6, 1.0, Constant{0.3}};
  try {
    (void)solve_rk4(stiff, 0.1, quick());
    FAIL("no throw");
  } catch (const SolverFailure& e) {
    CHECK(std::string(e.what()).find("stability") != std::string::npos);
    CHECK(e.t_reached() < 10.0);
  }
}
