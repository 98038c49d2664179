// SPDX-License-Identifier: MIT
// The shared material of the experiments tests: the tiny layer (L = 4, H = 3, P = 1e-2: tau_guess ~ 30), a short
// step and a short layer protocol on it, and the pieces of synthetic layer groups (the group, a layer record that
// passed the gate, seeded standard normal noise).
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "gouge/dem/scene.hpp"
#include "gouge/experiments/campaign.hpp"
#include "gouge/experiments/layer_steps.hpp"
#include "gouge/experiments/velocity_step.hpp"

namespace gouge::experiments::test {

inline dem::Scene tiny_scene() {
  dem::Scene scene;
  scene.L = 4.0, scene.H = 3.0, scene.P = 1e-2;
  scene.prepare_max_time = 600.0, scene.settle_time = 10.0;
  return scene;
}

// V1 = 1e-3 -> V2 = 1e-2 after a short preparation at 1e-2; a wait of tau/2, a record of one tau in 10 samples.
inline StepOptions tiny_step() {
  StepOptions o;
  o.V1 = 1e-3, o.V2 = 1e-2, o.V_prepare = 1e-2, o.prepare_strain = 0.2;
  o.wait_tau = 0.5, o.record_tau = 1.0, o.samples = 10;
  return o;
}

// The same speeds as a layer protocol that runs in about a second on the tiny layer: one step, short gate and
// record, few samples.
inline LayerProtocol tiny_protocol() {
  const StepOptions s = tiny_step();
  LayerProtocol p;
  p.V1 = s.V1, p.V2 = {s.V2}, p.V_prepare = s.V_prepare, p.prepare_strain = 0.1;
  p.settle_slip = p.gate_slip = 0.1, p.gate_batches = 4, p.max_extensions = 0, p.trace_slip = 0.02;
  p.before_slip = p.record_slip = 0.05, p.record_time = 0.0, p.log_per_decade = 2, p.uniform_samples = 3;
  return p;
}

// Standard normal numbers from a seeded generator: the noise of synthetic records.
class Normal {
 public:
  explicit Normal(std::uint64_t seed) : rng_(seed) {}
  double operator()() { return n01_(rng_); }

 private:
  std::mt19937_64 rng_;
  std::normal_distribution<double> n01_{0.0, 1.0};
};

// A synthetic group without layers: its scene's P and H, the protocol's V1 and V2s, samples from 0.002 d on at
// log_per_decade per decade and 40 uniform ones.
inline LayerGroup synthetic_group(const std::string& name, double P, double H, double V1, std::vector<double> V2s,
                                  int log_per_decade) {
  LayerGroup g;
  g.name = name;
  g.scene.P = P, g.scene.H = H;
  g.protocol.V1 = V1, g.protocol.V2 = std::move(V2s);
  g.protocol.first_slip = 0.002, g.protocol.log_per_decade = log_per_decade, g.protocol.uniform_samples = 40;
  return g;
}

// An empty layer record with its seed, that passed the stationarity gate.
inline LayerRecord passed_layer(std::uint64_t seed) {
  LayerRecord r;
  r.seed = seed;
  r.gate.passed = true;
  return r;
}

}  // namespace gouge::experiments::test
