// SPDX-License-Identifier: MIT
// The tiny layer of the experiments tests (L = 4, H = 3, P = 1e-2: tau_guess ~ 30) and a short step on it.
#pragma once

#include "gouge/dem/scene.hpp"
#include "gouge/experiments/velocity_step.hpp"

namespace gouge::experiments::test {

inline dem::Scene tiny_scene() {
  dem::Scene scene;
  scene.L = 4.0;
  scene.H = 3.0;
  scene.P = 1e-2;
  scene.prepare_max_time = 600.0;
  scene.settle_time = 10.0;
  return scene;
}

// V1 = 1e-3 -> V2 = 1e-2 after a short preparation at 1e-2; a wait of tau/2, a record of one tau in 10 samples.
inline StepOptions tiny_step() {
  StepOptions o;
  o.V1 = 1e-3;
  o.V2 = 1e-2;
  o.V_prepare = 1e-2;
  o.prepare_strain = 0.2;
  o.wait_tau = 0.5;
  o.record_tau = 1.0;
  o.samples = 10;
  return o;
}

}  // namespace gouge::experiments::test
