// SPDX-License-Identifier: MIT
// The velocity step's schedule in whole steps: what prepare_steady and record_step run.
#include <catch2/catch.hpp>

#include <numeric>

#include "gouge/dem/errors.hpp"
#include "gouge/experiments/prepare.hpp"
#include "gouge/experiments/step_schedule.hpp"
#include "tiny_layer.hpp"

using namespace gouge;
using namespace gouge::experiments;

TEST_CASE("step schedule: the steps prepare_steady runs, and wait_steps and sample_steps themselves", "[experiments][dem]") {
  const dem::Scene scene = test::tiny_scene();
  StepOptions o = test::tiny_step();
  o.settle_slip = 0.4;  // the settle takes the slip, not wait_tau tau
  o.log_samples = 5;
  o.realizations = 2;
  // prepare_steady: prepare(), then V_prepare for prepare_strain H0, then V1 for the settle.
  dem::Simulation twin(scene);
  prepare(twin);
  const std::int64_t prepared = twin.steps();
  const double H0 = twin.thickness();
  const StepSchedule first = step_schedule(o, H0, 1.0, scene.dt);
  twin.set_wall_velocity(o.V_prepare);
  twin.step(first.prepare_steps);
  const double tau = tau_guess(twin, o);  // prepare_steady sizes the settle with tau after the preparation shear
  const StepSchedule s = step_schedule(o, H0, tau, scene.dt);
  CHECK(s.prepare_steps == first.prepare_steps);
  const dem::Simulation steady = prepare_steady(scene, o);
  CHECK(steady.steps() - prepared == s.prepare_steps + s.settle_steps);
  CHECK(s.settle_steps == std::llround(o.settle_slip / o.V1 / scene.dt));

  CHECK(s.wait_steps == wait_steps(o, tau, scene.dt));
  CHECK(s.samples == sample_steps(o, tau, scene.dt));
  CHECK(s.record_steps == std::accumulate(s.samples.begin(), s.samples.end(), std::int64_t{0}));
  CHECK(s.total_steps() == s.prepare_steps + s.settle_steps + 2 * (s.wait_steps + s.record_steps));
  o.samples = 3;
  CHECK_THROWS_AS(step_schedule(o, H0, tau, scene.dt), dem::InvalidParameter);
}
