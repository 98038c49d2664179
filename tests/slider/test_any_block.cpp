// SPDX-License-Identifier: MIT
// The blocks of run-time laws (any_block.hpp) solve as the concrete blocks they hold, and a scan over them as
// one solve per block; the velocity-step sweep of a run-time law (velocity_step.hpp).
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "gouge/slider/slider.hpp"
#include "gouge/slider/velocity_step.hpp"

namespace fr = gouge::friction;
namespace sl = gouge::slider;

TEST_CASE("AnyBlock: solve, validate and cycles are those of the concrete SpringBlock", "[slider][any_block]") {
  const sl::AnyBlock any{{fr::Power{0.3, 0.2, 0.3}, fr::LengthFree{1.0}}, 0.6, 1.0, 0.0};
  const sl::SpringBlock<fr::Power, fr::LengthFree> block{fr::LengthFree{1.0}, 0.6, 1.0, fr::Power{0.3, 0.2, 0.3}, 0.0};
  const sl::Tolerances tol;
  const sl::Result a = sl::solve(any, sl::Method::cvode_bdf, tol);
  const sl::Result b = sl::solve(block, sl::Method::cvode_bdf, tol);
  CHECK(a.slip == b.slip);
  CHECK(a.stop_time == b.stop_time);
  std::vector<sl::Sample> trajectory;
  const sl::Result c = sl::solve(any, sl::Method::cvode_bdf, tol, &trajectory, 50);
  CHECK(c.slip == b.slip);
  REQUIRE(trajectory.size() == 50);
  CHECK(trajectory.front().t == 0.0);
  CHECK(trajectory.back().t == Approx(b.stop_time));
  // The closed form needs the constant law: refused without solving, as for the concrete block.
  CHECK_THROWS_AS(sl::validate(any, sl::Method::analytic), sl::InvalidParameter);
  CHECK_NOTHROW(sl::validate(any, sl::Method::gsl_rk8pd));
  sl::AnyBlock bad = any;
  bad.mu_s = -1.0;
  CHECK_THROWS_AS(sl::validate(bad, sl::Method::cvode_bdf), sl::InvalidParameter);
  // Driven cycles: the DrivenBlock's events.
  const sl::CyclesResult cyc = sl::run_cycles(any, 0.01, 3, sl::Method::cvode_bdf, tol, 0);
  const sl::CyclesResult ref = sl::run_cycles(sl::DrivenBlock<fr::Power, fr::LengthFree>{block, 0.01}, 3,
                                              sl::Method::cvode_bdf, tol, 0);
  REQUIRE(cyc.events.size() == 3);
  CHECK(cyc.events[2].t_start == ref.events[2].t_start);
  CHECK(cyc.events[2].slip == ref.events[2].slip);
}

TEST_CASE("AnyRateStateBlock: the evolution law chosen by name solves as RateStateBlock<E>", "[slider][any_block]") {
  const fr::RateStateParams p{0.01, 0.015, 1e-3, 1.0, 0.6};
  for (const char* name : {"aging", "slip"}) {
    const sl::AnyRateStateBlock any{p, 0.7, 1e-3, *fr::make_state_evolution(name)};
    const sl::Result a = sl::solve(any, sl::Method::cvode_bdf, sl::Tolerances{});
    const sl::Result b = std::string(name) == "aging" ? sl::solve(sl::RateStateBlock<fr::Aging>{p, 0.7, 1e-3, {}},
                                                                  sl::Method::cvode_bdf, sl::Tolerances{})
                                                      : sl::solve(sl::RateStateBlock<fr::Slip>{p, 0.7, 1e-3, {}},
                                                                  sl::Method::cvode_bdf, sl::Tolerances{});
    CHECK(a.slip == b.slip);
    CHECK(a.v_max == b.v_max);
  }
}

TEST_CASE("scan over blocks: one row per block, as single solves; a failure is kept in its row", "[slider][scan]") {
  std::vector<std::vector<double>> points{{0.5}, {1.0}, {2.0}};
  std::vector<sl::AnyBlock> blocks;
  for (const auto& p : points) blocks.push_back({{fr::Constant{0.3}, fr::LengthFree{p[0]}}, 0.6, 1.0, 0.0});
  sl::Solver solver(sl::Method::cvode_bdf, sl::Tolerances{});
  const sl::ScanResult r = sl::scan(points, blocks, solver);
  REQUIRE(r.rows.size() == 3);
  for (std::size_t i = 0; i < 3; ++i) {
    CHECK(r.rows[i].point == points[i]);
    CHECK(r.rows[i].failure.empty());
    CHECK(r.rows[i].result.slip ==
          Approx(sl::solve(blocks[i], sl::Method::cvode_bdf, sl::Tolerances{}).slip).epsilon(1e-12));
  }
  sl::Tolerances few;
  few.max_steps = 5;
  sl::Solver starved(sl::Method::cvode_bdf, few);
  const sl::ScanResult f = sl::scan(points, blocks, starved);
  CHECK_FALSE(f.rows[0].failure.empty());
  CHECK(f.rows[0].result.method == "cvode-bdf");
  blocks.pop_back();
  CHECK_THROWS_AS(sl::scan(points, blocks, solver), sl::InvalidParameter);
}

TEST_CASE("velocity_step_sweep: V2 log-spaced, V1 = V2 / ratio, each law's curve and expected slip",
          "[slider][velocity_step]") {
  sl::StepSweep sw;
  sw.ratio = 10.0;
  sw.V2_min = 0.1;
  sw.V2_max = 10.0;
  sw.points = 3;
  sw.samples = 40;
  const sl::StepLaw length_free = sl::MuRelaxation{fr::Power{0.3, 0.2, 0.3}, 1.0, fr::LengthFree{2.0}};
  const auto pts = sl::velocity_step_sweep(length_free, sw);
  REQUIRE(pts.size() == 3);
  CHECK(pts[0].V2 == 0.1);
  CHECK(pts[1].V2 == Approx(1.0));
  CHECK(pts[2].V2 == Approx(10.0));
  CHECK(pts[1].V1 == pts[1].V2 / 10.0);
  CHECK(pts[2].D_expected == Approx(2.0 * 10.0));  // tau V2 (eq. 3)
  const auto ref = sl::relaxation_curve(fr::Power{0.3, 0.2, 0.3}, 1.0, fr::LengthFree{2.0}, pts[1].V1, pts[1].V2, 40);
  CHECK(pts[1].curve.mu == ref.mu);
  CHECK(sl::law_name(length_free) == "length-free");
  const sl::StepLaw aging = sl::RateStateRelaxation{fr::RateStateParams{0.01, 0.015, 0.5, 1.0, 0.6}, fr::Aging{}};
  CHECK(sl::law_name(aging) == "aging");
  CHECK(sl::relaxation_slip(aging, 7.0) == 0.5);  // D_c, whatever V2
  sw.points = 1;
  const auto one = sl::velocity_step_sweep(aging, sw);
  REQUIRE(one.size() == 1);
  CHECK(one[0].V2 == 0.1);
  // After the step mu relaxes from the steady state at V1 towards the one at V2.
  CHECK(one[0].curve.mu.back() == Approx(fr::RateStateParams{0.01, 0.015, 0.5, 1.0, 0.6}.mu_ss(0.1)).epsilon(1e-3));
}
