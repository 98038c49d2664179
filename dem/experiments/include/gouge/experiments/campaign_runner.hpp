// SPDX-License-Identifier: MIT
// Running a velocity-step campaign: groups of independent layers (run_layer), which layers are still to run
// and in what order, and a pool of workers that runs them, one layer per worker and one thread per layer.
// Where the records go (a file per layer) is the caller's: completion and progress are callbacks.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "gouge/dem/scene.hpp"
#include "gouge/experiments/layer_steps.hpp"

namespace gouge::experiments {

// One group of a campaign: layers of one scene and protocol, seeds first_seed, first_seed + 1, ...
struct LayerGroupSpec {
  dem::Scene scene;  // its seed is replaced by each layer's
  LayerProtocol protocol;
  int layers = 1;  // >= 1
  std::uint64_t first_seed = 1;
};

// One layer to run: the group (index into the campaign's groups) and the seed.
struct LayerJob {
  std::size_t group = 0;
  std::uint64_t seed = 0;
};

struct LayerPlan {
  std::vector<LayerJob> todo;  // interleaved across groups: layer k of every group before layer k + 1, so
                               // that a partial run gives every group some layers
  std::size_t done = 0;        // layers of the selected groups found finished (also beyond max_layers)
};

// The layers still to run of the groups with selected[g] (every group when selected is empty): a layer is
// left out when finished(group, seed) says so (it counts as done), and past the first max_layers of its group.
// finished may throw (a record that belongs to another campaign, say); it is asked once per layer.
[[nodiscard]] LayerPlan plan_layers(const std::vector<LayerGroupSpec>& groups, const std::vector<bool>& selected,
                                    std::optional<int> max_layers,
                                    const std::function<bool(std::size_t group, std::uint64_t seed)>& finished);

// The callbacks of a run, each called under the runner's lock (one at a time) from the worker that ran the
// layer. completed stores the record (an exception from it fails that layer like an engine failure). A killed
// run resumes through the other two: resume gives a layer's last checkpoint when there is one (the pointer must
// stay valid until the layer ends), checkpoint stores each new one with the wall time spent on the layer so far
// (seconds counts the time before the resumed checkpoint too, as does completed's).
struct LayerRunEvents {
  std::function<void(const LayerJob&, int worker, const LayerProgress&)> progress;
  std::function<void(const LayerJob&, int worker, const LayerRecord&, double seconds)> completed;
  std::function<const LayerCheckpoint*(const LayerJob&)> resume;
  std::function<void(const LayerJob&, const LayerCheckpoint&, double seconds)> checkpoint;
};

struct LayerRunOutcome {
  std::size_t finished = 0;                                // layers run and completed
  std::vector<std::pair<LayerJob, std::string>> failures;  // the layers that failed and why
};

// Runs the jobs on min(workers, jobs) threads, each layer on one OpenMP thread (the workers are the
// parallelism); seconds is a layer's wall time. After the first failure no further layer starts; the running
// ones finish. Layers are independent, so a record does not depend on the worker or the order.
[[nodiscard]] LayerRunOutcome run_layers(const std::vector<LayerGroupSpec>& groups, const std::vector<LayerJob>& jobs,
                                         int workers, const LayerRunEvents& events = {});

}  // namespace gouge::experiments
