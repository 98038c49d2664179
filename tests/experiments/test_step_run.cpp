// SPDX-License-Identifier: MIT
// The velocity-step run: the seed rule, the realization loop (checkpoints, resume, failures) on a tiny layer,
// and the summary numbers on hand-made records.
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>

#include "gouge/experiments/step_run.hpp"
#include "gouge/friction/granular.hpp"
#include "tiny_layer.hpp"

using namespace gouge;
using namespace gouge::experiments;

TEST_CASE("seed rule: one layer from the scene's seed, or seed + r with independent seeds", "[experiments]") {
  StepOptions o;
  CHECK(realization_seed(17, o, 0) == 17);
  CHECK(realization_seed(17, o, 3) == 17);
  o.independent_seeds = true;
  CHECK(realization_seed(17, o, 0) == 17);
  CHECK(realization_seed(17, o, 3) == 20);
}

namespace {
struct Counted {
  int preparing = 0, recording = 0, checkpoints = 0;
};
StepRunEvents counting(Counted& c) {
  StepRunEvents e;
  e.progress = [&c](StepPhase p, const StepRunState&) { ++(p == StepPhase::preparing ? c.preparing : c.recording); };
  e.checkpoint = [&c](const StepRunState&) { ++c.checkpoints; };
  return e;
}
}  // namespace

TEST_CASE("run_realizations: checkpoints after each preparation and realization; a resumed run is the same run",
          "[experiments][dem]") {
  const dem::Scene scene = test::tiny_scene();
  StepOptions o = test::tiny_step();
  o.realizations = 2;
  StepRunState whole;
  Counted c;
  run_realizations(scene, o, whole, counting(c));
  REQUIRE(whole.records.size() == 2);
  CHECK(c.preparing == 1);  // successive steps on one layer
  CHECK(c.recording == 2);
  CHECK(c.checkpoints == 3);
  CHECK(whole.layer.has_value());
  CHECK(whole.tau_guess > 0.0);

  // Stop after one realization, carry the state through the engine's checkpoint as a caller would, continue.
  StepOptions first = o;
  first.realizations = 1;
  StepRunState part;
  run_realizations(scene, first, part);
  std::stringstream saved(std::ios::in | std::ios::out | std::ios::binary);
  part.layer->save(saved);
  StepRunState resumed;
  resumed.records = part.records;
  resumed.tau_guess = part.tau_guess;
  resumed.layer.emplace(dem::Simulation::load(saved));
  Counted r;
  run_realizations(scene, o, resumed, counting(r));
  CHECK(r.preparing == 0);
  CHECK(r.recording == 1);
  REQUIRE(resumed.records.size() == 2);
  CHECK(resumed.records[1].mu == whole.records[1].mu);  // bit-identical
  CHECK(resumed.records[1].H == whole.records[1].H);
}

TEST_CASE("run_realizations with independent seeds: a fresh layer per realization, none kept between",
          "[experiments][dem]") {
  const dem::Scene scene = test::tiny_scene();
  StepOptions o = test::tiny_step();
  o.realizations = 2;
  o.independent_seeds = true;
  StepRunState s;
  Counted c;
  run_realizations(scene, o, s, counting(c));
  CHECK(c.preparing == 2);
  CHECK(c.checkpoints == 4);
  CHECK_FALSE(s.layer.has_value());
  REQUIRE(s.records.size() == 2);
  CHECK(s.records[0].H_before != s.records[1].H_before);  // different packings
}

TEST_CASE("run_realizations: an engine failure says where, and the state keeps what was completed", "[experiments][dem]") {
  dem::Scene scene = test::tiny_scene();
  scene.P = 1.0;  // overlaps beyond max_overlap during the compression
  StepOptions o = test::tiny_step();
  StepRunState s;
  Counted c;
  try {
    run_realizations(scene, o, s, counting(c));
    FAIL("the compression at P = 1 should fail");
  } catch (const StepRunFailure& e) {
    CHECK(e.realization() == 1);
    CHECK(e.phase() == StepPhase::preparing);
    CHECK_THAT(e.what(), Catch::StartsWith("velocity step, realization 1, preparation: ") && Catch::Contains(e.why()));
  }
  CHECK(s.records.empty());
  CHECK_FALSE(s.layer.has_value());
  CHECK(c.checkpoints == 0);
}

TEST_CASE("resolved: D_c inside the record and known to better than 100 %", "[experiments]") {
  analysis::RelaxationFit f;
  f.D_c = 1.0;
  f.D_c_err = 0.5;
  CHECK(resolved(f, 2.0));
  CHECK_FALSE(resolved(f, 0.9));  // beyond the record
  f.D_c_err = 1.5;
  CHECK_FALSE(resolved(f, 2.0));  // error above 100 %
  analysis::TwoRelaxationFit t;
  t.D_fast = 0.1, t.D_fast_err = 0.01, t.A_fast = 0.05, t.A_fast_err = 0.01;
  t.D_slow = 3.0, t.D_slow_err = 0.5, t.A_slow = 0.05, t.A_slow_err = 0.03;
  CHECK(fast_resolved(t, 2.0));
  CHECK_FALSE(slow_resolved(t, 2.0));  // beyond the record
  CHECK_FALSE(slow_resolved(t, 4.0));  // amplitude within 2 sigma of zero
  t.A_slow_err = 0.02;
  CHECK(slow_resolved(t, 4.0));
}

TEST_CASE("summarize_step: errors over realizations, the wait's drift, the inertial numbers", "[experiments]") {
  // Two records whose wait traces rise linearly, w_k = s k over 8 bins: the last quarter's mean minus the third
  // quarter's is 2 s (bins 6, 7 against 4, 5), so the drifts are 2 and 4, mean 3, standard error 1.
  std::vector<StepRecord> records(2);
  for (int r = 0; r < 2; ++r) {
    const double slope = r + 1.0;
    for (int k = 0; k < 8; ++k) {
      records[r].wait_mu.push_back(slope * k);
      records[r].wait_H.push_back(10.0);
    }
    records[r].mu_before = 0.4 + 0.1 * r;  // mean 0.45, standard error sqrt(0.005 / 2) = 0.05
    records[r].H_before = 10.0;
  }
  StepCurve curve;
  curve.x = {0.5, 1.5, 2.5};
  curve.H_before = 10.0;
  StepFit fit;
  fit.tau_guess = 100.0;
  fit.H.y_inf = 10.5;
  fit.mu.D_c = 1.0, fit.mu.D_c_err = 0.2;
  fit.H.D_c = 5.0, fit.H.D_c_err = 0.2;  // beyond the record
  StepOptions o;
  o.V1 = 1e-4;
  o.V2 = 1e-2;
  o.wait_tau = 2.0;
  dem::Scene scene;
  scene.P = 1e-2;
  scene.m = 1.0;
  scene.dt = 0.1;
  const StepSummary s = summarize_step(records, curve, fit, o, scene);
  CHECK(s.mu_wait_drift.mean == Approx(3.0));
  CHECK(s.mu_wait_drift.err == Approx(1.0));
  CHECK(s.H_wait_drift.mean == Approx(0.0).margin(1e-15));
  CHECK(s.mu_before_err == Approx(0.05));
  CHECK(s.H_before_err == Approx(0.0).margin(1e-15));
  CHECK(s.wait_slip == Approx(o.V1 * o.wait_tau * fit.tau_guess));  // 2 tau of time at V1
  CHECK(s.I1 == friction::inertial_number(o.V1, 10.0, 1.0, 1.0, 1e-2));
  CHECK(s.I2 == Approx(o.V2 / 10.5 * 10.0));  // (V/H) sqrt(m/(P d)), sqrt(1/1e-2) = 10
  CHECK(s.mu_resolved);
  CHECK_FALSE(s.H_resolved);
  CHECK_FALSE(s.mu_bottom_resolved);  // no momentum balance
}

TEST_CASE("analyse_step: the fits, the summary and the jackknife of one call, as each alone", "[experiments]") {
  // Two synthetic realizations of one exponential, mu = 0.6 - 0.1 exp(-x / 0.5), H = 10 + exp(-x / 2), with a
  // small offset each: the fit finds D_c(mu) = 0.5.
  std::vector<StepRecord> records(2);
  for (int r = 0; r < 2; ++r) {
    for (int k = 0; k < 40; ++k) {
      const double x = 0.1 * k;
      records[r].x.push_back(x);
      records[r].mu.push_back(0.6 - 0.1 * std::exp(-x / 0.5) + 1e-3 * (r - 0.5) * std::cos(3.0 * k));
      records[r].H.push_back(10.0 + std::exp(-x / 2.0) + 1e-3 * (r - 0.5) * std::sin(2.0 * k));
    }
    records[r].mu_before = 0.5;
    records[r].H_before = 11.0;
  }
  StepOptions o;
  o.V1 = 1e-4;
  o.V2 = 1e-2;
  dem::Scene scene;
  const StepCurve curve = average(records, 0);
  const StepAnalysis a = analyse_step(records, curve, o, scene, 50.0);
  const StepFit fit = fit_step(curve, o.V2, 50.0);
  CHECK(a.fit.mu.D_c == fit.mu.D_c);
  CHECK(a.fit.mu.D_c == Approx(0.5).epsilon(0.02));
  CHECK(a.summary.I2 == summarize_step(records, curve, fit, o, scene).I2);
  CHECK(a.jackknife.realizations == 2);
  CHECK_FALSE(a.jackknife.Dc_mu_err);  // needs 3 or more
  StepCurve empty;
  CHECK_THROWS_AS(analyse_step({}, empty, o, scene, 50.0), analysis::FitError);
}
