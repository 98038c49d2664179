// SPDX-License-Identifier: MIT
// The records of a `dem step` run made with step.branch (time origins on one continuous run at V1, each
// switched to V2 on a copy of the layer) as a LayerGroup, so that the campaign analysis (mode fits, window
// checks, A against B) can be run on them. Each time origin becomes a pseudo-layer: these are NOT independent
// (they sit 0.5 d of slip apart on one layer, whose H decorrelates over ~1 d), so every error over them
// understates the scatter between independent layers; the caller must say so wherever the numbers appear.
#pragma once

#include <string>
#include <vector>

#include "gouge/dem/scene.hpp"
#include "gouge/experiments/campaign.hpp"
#include "gouge/experiments/velocity_step.hpp"

namespace gouge::experiments {

struct BranchRun {
  std::string name;
  dem::Scene scene;                 // the run's scene (P, L, target H, m)
  StepOptions options;              // V1, V2 of the run (branch must be true)
  std::vector<StepRecord> records;  // in the order of the time origins
};

struct OriginGateOptions {
  double window_slip = 2.0;  // the stationarity test over this slip before each origin [d] (less for the first
                             // origins: whatever the waits before it cover)
  double sigma = 2.0;
};

// One pseudo-layer per record (seed = origin index + 1), with:
//  - v1: the waits at V1 of records 0..k one after the other (each wait ends where its step switches; with
//    branch the layer stays at V1, so consecutive waits are one continuous trace); mu = the top wall's mu;
//  - one origin: slip = end of that trace, H_before and mu_before of the record, and the stationarity test
//    stationarity_correlated over min(window_slip, slip) before it, which is also the pseudo-layer's gate;
//  - one branch at options.V2: the record after the switch, t = x / V2, mu = mu_top = the record's mu (the top
//    wall: such records have no bottom-wall traction, so mu_bottom is NaN), v = the mean over the profile's
//    bins of v_x / V2 (NaN where no profile was recorded; bins are equal in z, so this weights the layer's
//    slices equally, not its grains).
// Throws dem::InvalidParameter when options.branch is false, the records are empty, or a record's arrays
// disagree in length.
[[nodiscard]] LayerGroup origins_as_layers(const BranchRun& run, const OriginGateOptions& gate = {});

}  // namespace gouge::experiments
