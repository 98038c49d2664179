// SPDX-License-Identifier: MIT
// The files and processes of a sweep run (`gouge dem sweep`): --shard i/n read, each case run as its own
// `EXE dem step` process in OUT/cases/ID (resumed from its checkpoint where one is there), its output in its
// log.txt, and the finished cases' fit.json gathered into OUT/sweep.csv.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "gouge/experiments/sweep.hpp"
#include "gouge/io/sweep.hpp"

namespace gouge::io {

// "i/n" with 0 <= i < n; InputError naming --shard otherwise.
[[nodiscard]] std::pair<int, int> parse_shard(const std::string& text);

// The columns of sweep.csv after "case": fit.json's numbers, H_target (the scene's geometry.H), then the jackknife
// errors as jk_<name>.
[[nodiscard]] const std::vector<std::string>& sweep_table_columns();
[[nodiscard]] const std::vector<std::string>& sweep_jackknife_columns();

// Writes DIR/sweep.csv from every DIR/cases/*/fit.json, sorted by case (a number absent from fit.json is an empty
// cell); returns the number of cases in it. InputError for a directory without cases/ or a fit.json that is not
// JSON.
std::size_t collect_sweep(const std::filesystem::path& dir);

// The last non-empty line of a case's log, without the command line's "gouge: error: " or "gouge: failure: ".
[[nodiscard]] std::string last_log_line(const std::filesystem::path& log_file);

struct SweepProcessOptions {
  std::filesystem::path executable;  // the gouge executable that runs `dem step`
  int jobs = 1;                      // cases at once
  int threads = 1;                   // --threads of each case
  int shard_i = 0, shard_n = 1;      // the slice of the cases to run
  int fatal_status = 2;              // a case ending with this status stops the sweep (bad input is the sweep's)
};

// Creates OUT/cases, writes OUT/sweep.request.json (sweep_file, the scene, the number of cases) and runs the
// shard's cases not finished yet (OUT/cases/ID/fit.json) through experiments::run_cases, each as a process
// `EXE dem step` with the case's overrides (or --resume DIR where DIR/step.checkpoint and request.json are there)
// and CI=1 in its environment; a fatal status ends the running cases (SIGTERM). progress is called as the
// runner's progress.
[[nodiscard]] experiments::SweepOutcome run_sweep_cases(
    const Sweep& sweep, const std::string& sweep_file, const std::filesystem::path& out, const SweepProcessOptions& options,
    const std::function<void(const experiments::SweepProgress&)>& progress);

}  // namespace gouge::io
