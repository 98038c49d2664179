// SPDX-License-Identifier: MIT
// Velocity steps on one independent layer: prepared, checked for stationarity at V1, then branched into
// steps V1 -> V2 (several V2, several time origins), each recorded over a window fixed by the physics.
// The unit of a velocity-step campaign: layers are independent (their seeds differ), so errors over
// layers are honest; the time origins on one layer are not independent and are averaged within it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "gouge/dem/scene.hpp"
#include "gouge/dem/simulation.hpp"

namespace gouge::experiments {

// Plain parameters, DEM units (d = k = m = 1: slips in d, velocities in d sqrt(k/m)). validate() checks them.
struct LayerProtocol {
  // Preparation: experiments::prepare (random insertion, compression to P), shear at V_prepare for
  // prepare_strain (slip / H), then at V1 for settle_slip.
  double V_prepare = 3e-3;      // > 0
  double prepare_strain = 1.0;  // >= 0
  double V1 = 1e-4;             // > 0
  double settle_slip = 3.0;     // slip at V1 before the gate [d], > 0

  // Stationarity gate: over the last gate_slip of slip at V1, cut into gate_batches contiguous batches, the
  // drift of H and of mu (the two walls' mean) is the fitted slope of the batch means times gate_slip, its
  // error the slope's standard error from the batch scatter; the layer passes when both |drift| <=
  // gate_sigma * error. A failing layer is sheared extend_slip more and tested again, at most
  // max_extensions times; after that it is recorded with gate.passed = false (flagged, not hidden).
  double gate_slip = 1.0;    // (0, settle_slip]
  int gate_batches = 10;     // >= 4
  double gate_sigma = 2.0;   // > 0
  double extend_slip = 1.0;  // > 0
  int max_extensions = 2;    // >= 0

  // Steps: at each of `origins` time origins on the V1 run (origin_spacing of slip at V1 apart), one copy
  // of the layer per V2 is switched to V2 and recorded; the layer itself stays at V1.
  std::vector<double> V2{1e-3};  // each > 0 and != V1
  int origins = 1;               // >= 1
  double origin_spacing = 1.0;   // [d], > 0
  double before_slip = 0.5;      // the pre-step state: means over the last before_slip at V1 [d], > 0

  // Record window after the switch, the same rule for every case: at least record_slip of slip and at least
  // record_time * H sqrt(m / (P d)) of time (H: the scene's target thickness, so that every layer of a scene
  // has the same sample grid), so that a slip-controlled and a
  // time-controlled relaxation both complete. Samples are means over slip intervals whose edges are the
  // union of log-spaced edges from first_slip (log_per_decade per decade) and uniform_samples uniform ones.
  double record_slip = 8.0;   // [d], > 0
  double record_time = 15.0;  // [H sqrt(m/(P d))], >= 0
  double first_slip = 0.002;  // [d], > 0
  int log_per_decade = 20;    // >= 1
  int uniform_samples = 40;   // >= 1

  double trace_slip = 0.05;  // the run at V1 is kept as means over this slip [d], > 0
};

// Throws dem::InvalidParameter naming the field, its value and the allowed range.
void validate(const LayerProtocol& protocol);

// Means over consecutive intervals of one phase: slip (interval midpoints, from the phase's start), time
// (midpoints, from the phase's start), mu at the top wall (F_x / (P L^2)), mu at the bottom wall (the grains'
// x force on the bottom wall's grains over P L^2), their mean, H, and the grains' mean x velocity over the
// wall velocity of the phase (v).
struct Trace {
  std::vector<double> x, t, mu_top, mu_bottom, mu, H, v;
};

struct GateResult {
  bool passed = false;
  int extensions = 0;                         // how many times the layer was sheared extend_slip more
  double window_slip = 0.0;                   // the slip the drifts were measured over
  double drift_H = 0.0, drift_H_err = 0.0;    // [d] over the window
  double drift_mu = 0.0, drift_mu_err = 0.0;  // over the window
};

// One step: the record after the switch on a copy of the layer.
struct BranchRecord {
  double V2 = 0.0;
  double window_slip = 0.0;  // max(record_slip, record_time H sqrt(m/(P d)) V2)
  Trace after;
};

// A time origin: the pre-step state (means over the last before_slip at V1) and one branch per V2.
struct OriginRecord {
  double slip = 0.0;  // slip at V1 since the settle began, at the switch
  double H_before = 0.0, mu_top_before = 0.0, mu_bottom_before = 0.0, mu_before = 0.0, v_before = 0.0;
  GateResult drift;  // the gate's test over the last gate_slip before this origin
  std::vector<BranchRecord> branches;
};

struct LayerRecord {
  std::uint64_t seed = 0;
  std::size_t grains = 0;
  double H_prepared = 0.0;  // after the compression
  GateResult gate;          // the gate before the first origin
  Trace v1;                 // the whole run at V1 from the start of the settle (trace_slip means)
  std::vector<OriginRecord> origins;
};

// Progress of one layer: the phase and the steps done and planned so far (planned grows while the gate
// extends the settle; the compression's steps are not planned and not counted).
struct LayerProgress {
  std::string phase;  // "prepare", "pre-shear", "settle", "gate", "step", "done"
  std::int64_t done = 0, planned = 0;
};
using LayerObserver = std::function<void(const LayerProgress&)>;

// Window of the record after a switch to V2 for a layer of thickness H at the scene's pressure (scene units).
[[nodiscard]] double record_window_slip(const LayerProtocol& protocol, const dem::Scene& scene, double H, double V2);

// The sample lengths in steps of a record of window_slip at V2: the union of the log-spaced and uniform edges,
// each rounded to a whole step (dem steps of scene.dt), duplicates removed.
[[nodiscard]] std::vector<std::int64_t> record_sample_steps(const LayerProtocol& protocol, double window_slip, double V2,
                                                            double dt);

// The stationarity test of the gate on a trace (its last window_slip of slip).
[[nodiscard]] GateResult stationarity(const Trace& trace, double window_slip, int batches, double sigma);

// The drift over the window_slip before `end` of a trace whose fluctuations are correlated along the slip (a
// wandering shear band: at V1, H decorrelates over ~0.7 d): the mean of the window's second half minus that of its
// first, against the error of those means from the trace's own fluctuations (the residual variance about a
// straight line through the trace up to `end`, and its integrated correlation slip from the lag-1 correlation of an
// AR(1) sequence). passed: both |drift| <= sigma * error. The run's batch-means gate takes its batches for
// independent, which they are not when the correlation slip exceeds a batch.
[[nodiscard]] GateResult stationarity_correlated(const Trace& trace, double end, double window_slip, double sigma);

// Where a layer in progress stands, so that a killed run resumes where it was and records exactly what the
// uninterrupted run records: the engine's checkpoint of the layer (dem::Simulation::save), the record so far and
// the protocol's position. run_layer takes one at the end of the pre-shear, at every time origin (its pre-step
// means taken) and after every branch but the layer's last.
struct LayerCheckpoint {
  enum class Stage { pre_sheared, at_origin };
  Stage stage = Stage::pre_sheared;
  int origin = 0;                               // at_origin: the origin being recorded; it is record.origins.back()
  std::size_t branches = 0;                     // at_origin: its branches recorded so far (record.origins.back().branches)
  double settle_slip = 0.0, settle_time = 0.0;  // at_origin: the layer's slip and time when the settle began
  LayerProgress progress;
  LayerRecord record;
  std::string engine;    // the layer's dem::Simulation::save
  double seconds = 0.0;  // the wall time spent on the layer before this point (the runner's, not run_layer's)
};

// A layer's checkpoints: resume (when set) is where the run starts; save (when set) receives every new one.
struct LayerCheckpoints {
  const LayerCheckpoint* resume = nullptr;
  std::function<void(const LayerCheckpoint&)> save;
};

// Throws dem::CheckpointError unless run_layer can continue the checkpoint under this scene (its seed) and
// protocol (its origins and V2s); the engine state itself is checked when it is loaded.
void check_resumable(const LayerCheckpoint& checkpoint, const dem::Scene& scene, const LayerProtocol& protocol);

// Prepares a new layer from scene (scene.seed), gates it and records every origin and branch; or continues
// one from checkpoints.resume. Throws dem::InvalidParameter for a bad protocol, dem::CheckpointError for a
// checkpoint that is not of this layer and protocol (check_resumable) or whose engine state is damaged, and
// dem::PhysicsFailure when the engine fails.
[[nodiscard]] LayerRecord run_layer(const dem::Scene& scene, const LayerProtocol& protocol,
                                    const LayerObserver& progress = {}, const LayerCheckpoints& checkpoints = {});

}  // namespace gouge::experiments
