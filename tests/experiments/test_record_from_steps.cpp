// SPDX-License-Identifier: MIT
// record_from_steps (the velocity step of another engine, e.g. LAMMPS, binned as gouge bins its own):
// on the per-step values of the same DEM run it gives record_step's record exactly.
#include <catch2/catch.hpp>

#include <sstream>

#include "gouge/dem/errors.hpp"
#include "gouge/experiments/velocity_step.hpp"
#include "tiny_layer.hpp"

using namespace gouge;
using namespace gouge::experiments;

namespace {

// The state now and after each of `steps` steps at velocity V, the slip counted from now.
StepSeries run_phase(dem::Simulation& sim, double V, std::int64_t steps) {
  sim.set_wall_velocity(V);
  const double x0 = sim.slip();
  StepSeries s{{0.0}, {sim.mu()}, {sim.thickness()}};
  for (std::int64_t n = 0; n < steps; ++n) {
    sim.step(1);
    s.slip.push_back(sim.slip() - x0);
    s.mu.push_back(sim.mu());
    s.H.push_back(sim.thickness());
  }
  return s;
}

}  // namespace

TEST_CASE("record_from_steps on the per-step values of a run is record_step's record", "[experiments][dem]") {
  const dem::Scene scene = test::tiny_scene();
  StepOptions o = test::tiny_step();
  o.before_samples = 7;  // does not divide the wait: bins of unequal length
  o.log_samples = 8;
  o.first_slip = 0.002;
  o.branch = true;
  dem::Simulation layer = prepare_steady(scene, o);
  const double tau = tau_guess(layer, o);
  std::stringstream state(std::ios::in | std::ios::out | std::ios::binary);
  layer.save(state);
  dem::Simulation twin = dem::Simulation::load(state);  // continues bit-identically

  const StepRecord want = record_step(layer, o, tau);
  const StepSeries wait = run_phase(twin, o.V1, wait_steps(o, tau, scene.dt));
  std::int64_t after_steps = 0;
  for (std::int64_t l : sample_steps(o, tau, scene.dt)) after_steps += l;
  const StepSeries after = run_phase(twin, o.V2, after_steps);
  const StepRecord got = record_from_steps(o, tau, scene.dt, wait, after);

  REQUIRE(got.x.size() == want.x.size());
  // The slip midpoints round differently (record_step subtracts the start slip once per midpoint, the
  // series once per value): equal to a few ulps. Everything averaged is bit-identical.
  for (std::size_t k = 0; k < got.x.size(); ++k) CHECK(got.x[k] == Approx(want.x[k]).epsilon(1e-12));
  CHECK(got.mu == want.mu);
  CHECK(got.H == want.H);
  REQUIRE(got.wait_x.size() == want.wait_x.size());
  for (std::size_t k = 0; k < got.wait_x.size(); ++k) CHECK(got.wait_x[k] == Approx(want.wait_x[k]).epsilon(1e-12));
  CHECK(got.wait_mu == want.wait_mu);
  CHECK(got.wait_H == want.wait_H);
  CHECK(got.mu_before == want.mu_before);
  CHECK(got.H_before == want.H_before);
  CHECK(got.profile.empty());

  SECTION("a series of the wrong length is refused, the phase named") {
    StepSeries short_after = after;
    short_after.mu.pop_back();
    CHECK_THROWS_WITH(record_from_steps(o, tau, scene.dt, wait, short_after),
                      Catch::Contains("record after the switch") && Catch::Contains("allowed"));
    StepSeries short_wait = wait;
    short_wait.slip.pop_back();
    CHECK_THROWS_AS(record_from_steps(o, tau, scene.dt, short_wait, after), dem::InvalidParameter);
  }
}
