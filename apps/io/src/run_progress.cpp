// SPDX-License-Identifier: MIT
// The progress line of a DEM run (see run_progress.hpp).
#include "gouge/io/run_progress.hpp"

#include <cstdio>

namespace gouge::io {

RunProgress::RunProgress(bool enabled, std::ostream& out) : enabled_(enabled), out_(&out) {
  start_ = last_ = std::chrono::steady_clock::now();
}

void RunProgress::show(const char* line, bool force) {
  const auto now = std::chrono::steady_clock::now();
  if (!force && printed_ && now - last_ < std::chrono::milliseconds(250)) return;  // the first line at once
  last_ = now;
  *out_ << '\r' << line << "   " << std::flush;
  printed_ = true;
}

void RunProgress::prepare(const experiments::PrepareStatus& s) {
  if (!enabled_) return;
  char line[256];
  std::snprintf(line, sizeof line, " preparing: t %.0f/%.0f  F_z/(P L^2) %.4f  KE/P %.2g  settled windows %lld/%lld", s.time,
                s.max_time, s.pressure_ratio, s.kinetic_energy, static_cast<long long>(s.good_windows),
                static_cast<long long>(s.needed_windows + 1));
  show(line, false);
}

void RunProgress::shear(const dem::Simulation& sim, std::int64_t step, const experiments::ShearRunState& state) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (first_step_ < 0) {
    first_step_ = step;
    start_ = now;
  }
  const std::int64_t total = state.total_shear_steps;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = elapsed > 0 ? static_cast<double>(step - first_step_) / elapsed : 0.0;
  const double eta = rate > 0 ? static_cast<double>(total - step) / rate : 0.0;
  char line[256];
  std::snprintf(line, sizeof line, " step %lld/%lld  slip %.4g  strain %.3g  mu %.4f  H %.3f  rate %.0f steps/s  ETA %.0f s",
                static_cast<long long>(step), static_cast<long long>(total), sim.slip(), sim.slip() / state.H0, sim.mu(),
                sim.thickness(), rate, eta);
  show(line, step == total);
}

void RunProgress::finish() {
  if (enabled_ && printed_) *out_ << "\n";
  printed_ = false;
}

}  // namespace gouge::io
