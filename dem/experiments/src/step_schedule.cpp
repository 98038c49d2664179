// SPDX-License-Identifier: MIT
// The velocity step's durations in time steps (see step_schedule.hpp).
#include "gouge/experiments/step_schedule.hpp"

#include <algorithm>
#include <numeric>

#include "gouge/dem/steps.hpp"

namespace gouge::experiments {

StepSchedule step_schedule(const StepOptions& o, double H0, double tau, double dt) {
  validate(o);
  StepSchedule s;
  s.tau = tau;
  s.prepare_steps = dem::steps_for(o.prepare_strain * H0 / o.V_prepare, dt);
  s.settle_steps = dem::steps_for(std::max(o.wait_tau * tau, o.settle_slip / o.V1), dt);
  s.wait_steps = wait_steps(o, tau, dt);
  s.samples = sample_steps(o, tau, dt);
  s.record_steps = std::accumulate(s.samples.begin(), s.samples.end(), std::int64_t{0});
  s.realizations = o.realizations;
  return s;
}

}  // namespace gouge::experiments
