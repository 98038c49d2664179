// SPDX-License-Identifier: MIT
// `gouge dem run` writers: the terminal progress lines (preparation and shear), and the files a shear run appends
// to, opened fresh or checked and truncated back for a resume (the text itself is gouge::experiments').
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include <gouge/dem/simulation.hpp>
#include <gouge/experiments/prepare.hpp>
#include <gouge/experiments/shear_output.hpp>
#include <gouge/experiments/shear_run.hpp>

namespace gouge::cli {

// Shortest text that reads back as the same double ("nan" for NaN).
std::string fmt(double v);

// A file a run appends to. Fresh: created empty. Resumed: checked against what the checkpoint recorded
// (experiments::verify_output; a mismatch is an InputError naming the file) and truncated back to it.
std::ofstream open_appended(const std::filesystem::path& path, const experiments::AppendedOutput* resumed);

// fsync of a file written through a stream that has been flushed (before a checkpoint records its length).
void sync_file(const std::filesystem::path& path);

// A single updating line on stderr, only when stderr is a terminal and CI is unset, at most 4 times a second.
class Progress {
 public:
  Progress();
  void prepare(const experiments::PrepareStatus& s);
  void shear(const dem::Simulation& sim, std::int64_t step, const experiments::ShearRunState& state);
  void finish();
  [[nodiscard]] bool enabled() const { return enabled_; }

 private:
  void show(const char* line, bool force);
  bool enabled_ = false;
  bool printed_ = false;
  std::int64_t first_step_ = -1;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace gouge::cli
