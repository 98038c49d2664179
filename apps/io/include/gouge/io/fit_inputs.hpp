// SPDX-License-Identifier: MIT
// The files `gouge fit` reads besides a campaign: a sweep table (sweep.csv of `gouge dem sweep`) and the steady
// shear runs of `gouge dem run` (summary.json and series.csv).
#pragma once

#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gouge/analysis/steady_law.hpp"

namespace gouge::io {

// A JSON file; InputError "WHAT: ..." if it cannot be read or is not JSON.
[[nodiscard]] nlohmann::json read_json_for(const std::filesystem::path& file, const std::string& what);

// A steady shear run (`gouge dem run`): mu_ss at I = V/H sqrt(m/(P d)) from summary.json; its error is the
// batch-means standard error (10 batches) of mu over the steady part of series.csv (strain >= transient_strain),
// because successive samples are correlated. provenance: the directory, the point and the run's record.
struct SteadyRun {
  analysis::SteadyPoint point;
  nlohmann::json provenance;
};
[[nodiscard]] SteadyRun read_steady_run(const std::filesystem::path& dir);

// A sweep table: its columns, and per case its id and numbers by column (an empty cell is absent: at() is NaN).
struct SweepRow {
  std::string id;
  std::map<std::string, double> v;
  [[nodiscard]] double at(const std::string& k) const {
    const auto it = v.find(k);
    return it == v.end() ? NAN : it->second;
  }
};
struct SweepTable {
  std::set<std::string> columns;
  std::vector<SweepRow> rows;
};
// InputError if the file is missing, not a sweep table (first column "case") or has a cell that is not a number.
[[nodiscard]] SweepTable read_sweep_table(const std::filesystem::path& file);

}  // namespace gouge::io
