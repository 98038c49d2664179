// SPDX-License-Identifier: MIT
// A sweep: a grid of scene keys whose Cartesian product gives the cases of a velocity-step study, each case
// the base scene with the sweep's fixed keys and its own values, run by a pool across cases with resume.
// Values are kept as the text a scene parser reads (TOML), so that a case is exactly its KEY=VALUE overrides.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace gouge::experiments {

// One varied key and its values.
struct SweepAxis {
  std::string key;
  std::vector<std::string> values;
};

// The fixed keys (KEY, VALUE) and the axes, slowest-varying first.
struct SweepGrid {
  std::vector<std::pair<std::string, std::string>> fixed;
  std::vector<SweepAxis> axes;
};

// Throws dem::InvalidParameter (scope "sweep") when the grid has no axis, an axis has no value, a key is an
// axis twice, or a key is both fixed and varied: field() is "grid.KEY" (or "grid"), value() the axis's values.
void validate(const SweepGrid& grid);

// The axes named in order first (in that order), the others after them as given. Throws dem::InvalidParameter
// (field "order") for a name that is not an axis or is listed twice.
[[nodiscard]] std::vector<SweepAxis> order_axes(std::vector<SweepAxis> axes, const std::vector<std::string>& order);

struct SweepCase {
  std::size_t index = 0;  // in the grid's order: the last axis varies fastest
  std::string id;         // "c0003_V2=0.01_P=0.02": the index and the values, safe as a folder name
  std::vector<std::pair<std::string, std::string>> values;  // (key, value) per axis, in the axes' order
};

// Every case of the grid (validated first).
[[nodiscard]] std::vector<SweepCase> expand(const SweepGrid& grid);

// The scene overrides of one case: the fixed keys, then the case's values, each "KEY=VALUE".
[[nodiscard]] std::vector<std::string> case_overrides(const SweepGrid& grid, const SweepCase& c);

// The cases of shard i of n (index % n == i; 0 <= i < n, else dem::InvalidParameter naming "shard").
[[nodiscard]] std::vector<SweepCase> shard(const std::vector<SweepCase>& cases, int i, int n);

// Counts of a sweep while it runs: done (finished earlier or now), of total; running; failed.
struct SweepProgress {
  std::size_t done = 0, total = 0, running = 0, failed = 0;
};

// How the pool runs cases. Every callback is called under the pool's lock (one at a time) except run, which is
// called from the pool's threads at once for up to `jobs` cases.
struct SweepRunner {
  std::function<bool(const SweepCase&)> finished;      // its result exists (resume); asked again before each start,
                                                       // since another shard may have finished it meanwhile
  std::function<int(const SweepCase&)> run;            // runs the case to its end: its status, 0 for success
  std::function<bool(int status)> fatal;               // a failure that stops the sweep (say, bad input)
  std::function<void()> stop;                          // called once after a fatal failure: end the running cases
  std::function<void(const SweepProgress&)> progress;  // at the start and after each case
};

struct SweepOutcome {
  std::size_t skipped = 0;   // finished before the sweep started
  std::size_t finished = 0;  // ended during the sweep (including failures, and cases another process finished)
  std::vector<std::pair<SweepCase, int>> failed;  // with their status, in the order they ended
  bool stopped = false;                           // a fatal failure stopped the sweep
  SweepCase fatal_case;                           // the first fatal case and its status, if stopped
  int fatal_status = 0;
};

// Runs the cases not yet finished, up to jobs (>= 1) at once, each started in the cases' order. An exception
// from a callback (the runner failing, not a case) stops the sweep like a fatal failure and is rethrown once
// the running cases have ended.
[[nodiscard]] SweepOutcome run_cases(const std::vector<SweepCase>& cases, int jobs, const SweepRunner& runner);

}  // namespace gouge::experiments
