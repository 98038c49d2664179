// SPDX-License-Identifier: MIT
// The progress of a DEM run as one updating line on a terminal (the compression, then the shear with its rate and
// ETA), at most 4 times a second, written to the stream the caller gives.
#pragma once

#include <chrono>
#include <cstdint>
#include <ostream>

#include "gouge/dem/simulation.hpp"
#include "gouge/experiments/prepare.hpp"
#include "gouge/experiments/shear_run.hpp"

namespace gouge::io {

class RunProgress {
 public:
  // Disabled (enabled = false): every call does nothing. The line is rewritten after '\r'; finish() ends it.
  RunProgress(bool enabled, std::ostream& out);
  void prepare(const experiments::PrepareStatus& s);
  void shear(const dem::Simulation& sim, std::int64_t step, const experiments::ShearRunState& state);
  void finish();
  [[nodiscard]] bool enabled() const { return enabled_; }

 private:
  void show(const char* line, bool force);
  bool enabled_ = false;
  std::ostream* out_;
  bool printed_ = false;
  std::int64_t first_step_ = -1;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace gouge::io
