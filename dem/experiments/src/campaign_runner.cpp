// SPDX-License-Identifier: MIT
// The layers of a campaign still to run and the worker pool that runs them (see campaign_runner.hpp).
#include "gouge/experiments/campaign_runner.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>

#include "work_queue.hpp"

namespace gouge::experiments {

LayerPlan plan_layers(const std::vector<LayerGroupSpec>& groups, const std::vector<bool>& selected,
                      std::optional<int> max_layers,
                      const std::function<bool(std::size_t group, std::uint64_t seed)>& finished) {
  LayerPlan plan;
  int most = 0;
  for (const auto& g : groups) most = std::max(most, g.layers);
  for (int k = 0; k < most; ++k)
    for (std::size_t i = 0; i < groups.size(); ++i) {
      const LayerGroupSpec& g = groups[i];
      if (k >= g.layers || (!selected.empty() && !selected[i])) continue;
      const std::uint64_t seed = g.first_seed + static_cast<std::uint64_t>(k);
      if (finished && finished(i, seed)) {
        ++plan.done;
        continue;
      }
      if (max_layers && k >= *max_layers) continue;
      plan.todo.push_back({i, seed});
    }
  return plan;
}

LayerRunOutcome run_layers(const std::vector<LayerGroupSpec>& groups, const std::vector<LayerJob>& jobs, int workers,
                           const LayerRunEvents& events) {
  LayerRunOutcome out;
  std::mutex lock;
  std::atomic<bool> failed{false};
  detail::run_queue(
      jobs.size(), workers,
      [&](std::size_t item, int worker) {
        omp_set_num_threads(1);  // one layer per core: the workers are the parallelism
        const LayerJob& job = jobs[item];
        try {
          dem::Scene scene = groups.at(job.group).scene;
          scene.seed = job.seed;
          const auto t0 = std::chrono::steady_clock::now();
          LayerCheckpoints checkpoints;
          if (events.resume) {
            std::lock_guard<std::mutex> g(lock);
            checkpoints.resume = events.resume(job);
          }
          const double before = checkpoints.resume ? checkpoints.resume->seconds : 0.0;
          auto elapsed = [&] {
            return before + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          };
          if (events.checkpoint)
            checkpoints.save = [&](const LayerCheckpoint& c) {
              std::lock_guard<std::mutex> g(lock);
              events.checkpoint(job, c, elapsed());
            };
          const LayerRecord r = run_layer(
              scene, groups[job.group].protocol,
              [&](const LayerProgress& p) {
                std::lock_guard<std::mutex> g(lock);
                if (events.progress) events.progress(job, worker, p);
              },
              checkpoints);
          const double seconds = elapsed();
          std::lock_guard<std::mutex> g(lock);
          if (events.completed) events.completed(job, worker, r, seconds);
          ++out.finished;
        } catch (const std::exception& e) {
          std::lock_guard<std::mutex> g(lock);
          out.failures.emplace_back(job, e.what());
          failed = true;
        } catch (...) {  // anything else, from the layer or the caller's events: reported, never std::terminate
          std::lock_guard<std::mutex> g(lock);
          out.failures.emplace_back(job, "an exception that is not a std::exception");
          failed = true;
        }
      },
      [&] { return failed.load(); });
  return out;
}

}  // namespace gouge::experiments
