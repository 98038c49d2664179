// SPDX-License-Identifier: MIT
// Scans: a Solver that keeps its integrator gives every solve the answer of a fresh one (same method and
// tolerances), in any order, for every method and law; the grid; the result table.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "helpers.hpp"

using namespace gouge::slider;
namespace fr = gouge::friction;

TEST_CASE("scan: a reused integrator gives the fresh solve's answer, every method", "[slider][scan]") {
  const Method m = GENERATE(Method::analytic, Method::cvode_bdf, Method::cvode_adams, Method::gsl_rk8pd, Method::gsl_rkf45,
                            Method::gsl_msbdf);
  INFO("method " << name(m));
  Tolerances t;
  Solver solver(m, t);
  // Large C, small C, back: the reinitialisation must forget the previous block's step size and history.
  for (double C : {1.0, 1e4, 1e-2, 1e8, 1.0, 0.3}) {
    INFO("C = " << C);
    const SpringBlock<fr::Constant> b{C, 0.6, 1.0, fr::Constant{0.4}};
    const Result fresh = solve(b, m, t);
    const Result reused = solver.solve(b);
    CHECK(reused.slip == fresh.slip);
    CHECK(reused.stop_time == fresh.stop_time);
    CHECK(reused.v_max == fresh.v_max);
    CHECK(reused.steps == fresh.steps);
    CHECK(reused.rhs_evals == fresh.rhs_evals);
  }
}

TEST_CASE("scan: the run-time law, every steady and evolution law through one solver", "[slider][scan]") {
  Solver solver(Method::cvode_bdf, Tolerances{});
  for (const fr::AnySteady& steady : {fr::AnySteady{fr::Constant{0.4}}, fr::AnySteady{fr::Power{0.3, 0.2, 0.3}}})
    for (const fr::AnyEvolution& evo : {fr::AnyEvolution{fr::LengthFree{1.0}}, fr::AnyEvolution{fr::SlipControlled{0.1}},
                                        fr::AnyEvolution{fr::Mixed{0.1, 1.0}}}) {
      const fr::AnyLaw law{steady, evo};
      const double v_init = std::holds_alternative<fr::LengthFree>(evo) ? 0.0 : 1e-3;
      const Result reused = solver.solve(law, 0.6, 1.0, v_init);
      const Result fresh = fr::visit(
          [&](const auto& s, const auto& e) {
            return solve(SpringBlock<std::decay_t<decltype(s)>, std::decay_t<decltype(e)>>{e, 0.6, 1.0, s, v_init},
                         Method::cvode_bdf, Tolerances{});
          },
          law);
      CHECK(reused.slip == fresh.slip);
      CHECK(reused.steps == fresh.steps);
    }
}

TEST_CASE("scan: the grid is every combination, the last axis fastest; failures are rows", "[slider][scan]") {
  const auto pts = grid({{"slider.C", {0.1, 1.0, 10.0}}, {"slider.mu_s", {0.5, 0.6}}});
  REQUIRE(pts.size() == 6);
  CHECK(pts[0] == std::vector<double>{0.1, 0.5});
  CHECK(pts[1] == std::vector<double>{0.1, 0.6});
  CHECK(pts[5] == std::vector<double>{10.0, 0.6});
  CHECK_THROWS_AS(grid({{"slider.C", {}}}), InvalidParameter);
  Tolerances t;
  t.max_steps = 50;
  Solver solver(Method::gsl_rk8pd, t);
  const ScanResult r = scan(grid({{"slider.C", {1.0, 1e-6}}}), solver, [](const std::vector<double>& p) {
    return SpringBlock<fr::Constant>{p[0], 0.6, 1.0, fr::Constant{0.4}};
  });
  REQUIRE(r.rows.size() == 2);
  CHECK(r.rows[0].failure.empty());
  CHECK(r.rows[0].result.slip > 0.0);
  CHECK(r.rows[1].failure.find("max_steps") != std::string::npos);  // stiff for an explicit method
  CHECK(r.solves_per_second() > 0.0);
  for (const auto& f : result_fields) CHECK(std::isfinite(f.value(r.rows[0].result)));
  CHECK(result_fields[1].name == "slip");
  CHECK(result_fields[1].value(r.rows[0].result) == r.rows[0].result.slip);
}
