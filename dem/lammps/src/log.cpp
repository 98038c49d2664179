// SPDX-License-Identifier: MIT
// log.lammps (see log.hpp).
#include "gouge/lammps/log.hpp"

#include <regex>
#include <sstream>

namespace gouge::lammps {

double Log::total_seconds() const {
  double s = 0.0;
  for (const ThermoRun& r : runs)
    if (r.finished) s += r.loop_seconds;
  return s;
}

std::int64_t Log::total_steps() const {
  std::int64_t s = 0;
  for (const ThermoRun& r : runs)
    if (r.finished) s += r.steps;
  return s;
}

const ThermoRun* Log::last_finished() const {
  for (auto it = runs.rbegin(); it != runs.rend(); ++it)
    if (it->finished) return &*it;
  return nullptr;
}

namespace {
std::vector<std::string> words(const std::string& line) {
  std::istringstream ls(line);
  std::vector<std::string> w;
  for (std::string t; ls >> t;) w.push_back(t);
  return w;
}
}  // namespace

Log read_log(std::istream& in) {
  Log log;
  const std::regex version_re(R"(^LAMMPS \((.*)\))");
  const std::regex loop_re(R"(^Loop time of ([0-9.eE+-]+) on ([0-9]+) procs for ([0-9]+) steps(?: with ([0-9]+) atoms)?)");
  std::smatch m;
  std::string line;
  bool in_block = false;
  while (std::getline(in, line)) {
    if (log.version.empty() && std::regex_search(line, m, version_re)) {
      log.version = m[1];
      continue;
    }
    if (std::regex_search(line, m, loop_re)) {
      if (!in_block) log.runs.emplace_back();  // a run whose thermo header was not seen
      ThermoRun& r = log.runs.back();
      r.finished = true;
      r.loop_seconds = std::stod(m[1]);
      r.procs = std::stoi(m[2]);
      r.steps = std::stoll(m[3]);
      r.atoms = m[4].matched ? std::stoll(m[4]) : 0;
      in_block = false;
      continue;
    }
    const std::vector<std::string> w = words(line);
    if (w.empty()) continue;
    if (!in_block) {
      if (w[0] == "Step") {
        log.runs.emplace_back().columns = w;
        in_block = true;
      }
      continue;
    }
    if (w.size() != log.runs.back().columns.size()) continue;
    std::vector<double> row;
    row.reserve(w.size());
    try {
      for (const std::string& t : w) {
        std::size_t used = 0;
        row.push_back(std::stod(t, &used));
        if (used != t.size()) throw std::invalid_argument(t);
      }
    } catch (const std::exception&) {
      continue;  // not a thermo row (a warning line of the same word count)
    }
    log.runs.back().rows.push_back(std::move(row));
  }
  return log;
}

}  // namespace gouge::lammps
