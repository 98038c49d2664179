// SPDX-License-Identifier: MIT
// `gouge dem run` writers (see dem_output.hpp).
#include "commands.hpp"
#include "dem_output.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <optional>
#include <stdexcept>


#include "errors.hpp"
#include <gouge/io/output.hpp>

namespace gouge::cli {

namespace fs = std::filesystem;

std::string fmt(double v) { return experiments::shortest_text(v); }

std::ofstream open_appended(const fs::path& path, const experiments::AppendedOutput* resumed) {
  if (resumed != nullptr) {
    std::optional<std::ifstream> in;
    if (fs::is_regular_file(path)) in.emplace(path, std::ios::binary);
    try {
      experiments::verify_output(in ? &*in : nullptr, *resumed, path.string());
    } catch (const experiments::OutputMismatch& e) {
      throw InputError(std::string("--resume refused: ") + e.what());
    }
    std::error_code ec;
    fs::resize_file(path, resumed->bytes, ec);  // drops what was written after the checkpoint
    if (ec) throw RunFailure("cannot truncate '" + path.string() + "': " + ec.message());
  }
  std::ofstream out(path, std::ios::binary | (resumed != nullptr ? std::ios::app : std::ios::trunc));
  if (!out) throw RunFailure("cannot write '" + path.string() + "': " + std::strerror(errno));
  return out;
}

void sync_file(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0 || ::fsync(fd) != 0) {
    const std::string why = std::strerror(errno);
    if (fd >= 0) ::close(fd);
    throw RunFailure("cannot sync '" + path.string() + "': " + why);
  }
  ::close(fd);
}

Progress::Progress() : enabled_(progress_on_terminal()) { start_ = last_ = std::chrono::steady_clock::now(); }

void Progress::show(const char* line, bool force) {
  const auto now = std::chrono::steady_clock::now();
  if (!force && printed_ && now - last_ < std::chrono::milliseconds(250)) return;  // the first line at once
  last_ = now;
  std::cerr << '\r' << line << "   " << std::flush;
  printed_ = true;
}

void Progress::prepare(const experiments::PrepareStatus& s) {
  if (!enabled_) return;
  char line[256];
  std::snprintf(line, sizeof line, " preparing: t %.0f/%.0f  F_z/(P L^2) %.4f  KE/P %.2g  settled windows %lld/%lld",
                s.time, s.max_time, s.pressure_ratio, s.kinetic_energy, static_cast<long long>(s.good_windows),
                static_cast<long long>(s.needed_windows + 1));
  show(line, false);
}

void Progress::shear(const dem::Simulation& sim, std::int64_t step, const experiments::ShearRunState& state) {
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
                static_cast<long long>(step), static_cast<long long>(total), sim.slip(), sim.slip() / state.H0,
                sim.mu(), sim.thickness(), rate, eta);
  show(line, step == total);
}

void Progress::finish() {
  if (enabled_ && printed_) std::cerr << "\n";
  printed_ = false;
}

}  // namespace gouge::cli
