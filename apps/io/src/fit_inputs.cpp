// SPDX-License-Identifier: MIT
// The files `gouge fit` reads besides a campaign (see fit_inputs.hpp).
#include "gouge/io/fit_inputs.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "gouge/analysis/fits.hpp"
#include "gouge/io/errors.hpp"

namespace gouge::io {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// A CSV cell as a number; a cell that is not one is bad input naming the file and line.
double cell_number(const std::string& cell, const fs::path& file, std::size_t line) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(cell, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != cell.size())
    throw InputError("'" + file.string() + "' line " + std::to_string(line) + ": '" + cell + "' is not a number");
  return v;
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ls(line);
  for (std::string c; std::getline(ls, c, ',');) cells.push_back(c);
  return cells;
}

}  // namespace

json read_json_for(const fs::path& file, const std::string& what) {
  std::ifstream is(file);
  if (!is) throw InputError(what + ": cannot read '" + file.string() + "'");
  try {
    return json::parse(is);
  } catch (const json::exception& e) {
    throw InputError(what + ": '" + file.string() + "' is not valid JSON: " + e.what());
  }
}

SteadyRun read_steady_run(const fs::path& dir) {
  const std::string what = "--steady '" + dir.string() + "'";
  if (!fs::exists(dir / "summary.json"))
    throw InputError(what + ": no summary.json in it (a finished `gouge dem run` directory)");
  const json j = read_json_for(dir / "summary.json", what);
  SteadyRun run;
  try {
    if (!j.value("complete", false)) throw InputError(what + ": the run is not complete");
    run.point.I = j.at("inertial_number").get<double>();
    run.point.mu = j.at("mu_mean").get<double>();
  } catch (const json::exception& e) {
    throw InputError(what + ": summary.json lacks a number: " + e.what());
  }
  const double transient = j.value("transient_strain", 0.0);
  const fs::path series = dir / "series.csv";
  std::ifstream cs(series);
  if (!cs) throw InputError(what + ": cannot read '" + series.string() + "'");
  std::string line;
  std::getline(cs, line);
  const std::vector<std::string> header = split_csv_line(line);
  const auto col = [&](const char* name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw InputError(what + ": series.csv has no '" + name + "' column");
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t i_mu = col("mu"), i_strain = col("strain");
  std::vector<double> mu;
  for (std::size_t n = 2; std::getline(cs, line); ++n) {
    std::vector<double> v;
    for (const std::string& c : split_csv_line(line)) v.push_back(cell_number(c, series, n));
    if (v.size() > std::max(i_mu, i_strain) && v[i_strain] >= transient) mu.push_back(v[i_mu]);
  }
  try {
    run.point.mu_err = analysis::batch_mean(mu, 10).std_error;
  } catch (const analysis::FitError& e) {
    throw InputError(what + ": " + e.what());
  }
  run.provenance = {{"dir", dir.string()}, {"I", run.point.I}, {"mu", run.point.mu}, {"mu_err", run.point.mu_err}};
  for (const char* k : {"scene_file", "overrides", "seed", "git_revision", "gouge_version", "slip"})
    if (j.contains(k)) run.provenance[k] = j[k];
  return run;
}

SweepTable read_sweep_table(const fs::path& file) {
  if (!fs::exists(file))
    throw InputError("'" + file.string() + "' does not exist: run `gouge dem sweep` (or --collect) first");
  std::ifstream is(file);
  if (!is) throw InputError("cannot read '" + file.string() + "'");
  std::string line;
  std::getline(is, line);
  const std::vector<std::string> header = split_csv_line(line);
  if (header.empty() || header[0] != "case")
    throw InputError("'" + file.string() + "' is not a gouge sweep table (no 'case' column)");
  SweepTable t;
  t.columns.insert(header.begin(), header.end());
  for (std::size_t n = 2; std::getline(is, line); ++n) {
    if (line.empty()) continue;
    SweepRow r;
    const std::vector<std::string> cells = split_csv_line(line);
    for (std::size_t k = 0; k < cells.size(); ++k) {
      if (k == 0)
        r.id = cells[k];
      else if (k < header.size() && !cells[k].empty())
        r.v[header[k]] = cell_number(cells[k], file, n);
    }
    t.rows.push_back(r);
  }
  return t;
}

}  // namespace gouge::io
