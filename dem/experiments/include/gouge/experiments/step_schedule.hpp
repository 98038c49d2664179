// SPDX-License-Identifier: MIT
// The time steps of a velocity step (docs/velocity-step.md) as numbers fixed in advance, for an engine that
// runs a script rather than a Simulation (a LAMMPS deck): preparation, settling, and per realization the
// wait at V1 and the record at V2.
#pragma once

#include <cstdint>
#include <vector>

#include "gouge/experiments/velocity_step.hpp"

namespace gouge::experiments {

struct StepSchedule {
  double tau = 0.0;                   // the tau_guess the run is sized with [sqrt(m/k)]
  std::int64_t prepare_steps = 0;     // at V_prepare: prepare_strain H0 / V_prepare
  std::int64_t settle_steps = 0;      // then at V1: max(wait_tau tau, settle_slip / V1)
  std::int64_t wait_steps = 0;        // at V1 before each switch: experiments::wait_steps
  std::vector<std::int64_t> samples;  // each sample of the record at V2: experiments::sample_steps
  std::int64_t record_steps = 0;      // their sum
  int realizations = 0;
  [[nodiscard]] std::int64_t total_steps() const noexcept {
    return prepare_steps + settle_steps + realizations * (wait_steps + record_steps);
  }
};

/// The schedule of the velocity step `options` (validated: throws dem::InvalidParameter) on a layer of
/// thickness H0 at the start of its preparation shear, sized with tau (e.g. tau_guess) and time step dt.
/// Its durations are those prepare_steady and record_step run, each rounded to whole steps the same way;
/// wait_steps and samples are wait_steps() and sample_steps() themselves.
[[nodiscard]] StepSchedule step_schedule(const StepOptions& options, double H0, double tau, double dt);

}  // namespace gouge::experiments
