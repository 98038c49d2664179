// SPDX-License-Identifier: MIT
// `gouge dem run` files: streamed CSV with resumable byte offsets, the velocity profile and snapshot files
// (measured by gouge::experiments' observers.hpp), the steady averages' checkpoint form, and the terminal
// progress line.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <string>

#include <gouge/dem/simulation.hpp>
#include <gouge/experiments/observers.hpp>
#include <gouge/experiments/steady_shear.hpp>
#include <nlohmann/json.hpp>

namespace gouge::cli {

// Shortest text that reads back as the same double ("nan" for NaN).
std::string fmt(double v);

// An append-only file with its own buffer: bytes() is the logical length (for checkpoints), sync()
// makes everything so far durable. Opening with a length truncates the file back to it (resume).
class AppendFile {
 public:
  AppendFile() = default;
  AppendFile(const std::filesystem::path& path, std::uint64_t keep_bytes);
  AppendFile(const AppendFile&) = delete;
  AppendFile& operator=(const AppendFile&) = delete;
  AppendFile(AppendFile&& other) noexcept;
  AppendFile& operator=(AppendFile&& other) noexcept;
  ~AppendFile();

  [[nodiscard]] bool is_open() const { return fd_ >= 0; }
  void write(const std::string& text);
  void flush();
  void sync();
  [[nodiscard]] std::uint64_t bytes() const { return written_ + buffer_.size(); }

 private:
  int fd_ = -1;
  std::filesystem::path path_;
  std::string buffer_;
  std::uint64_t written_ = 0;
};

// The steady averages' running sums as JSON and back, exactly (checkpoints).
nlohmann::json to_json(const experiments::RunningMean& m);
experiments::RunningMean running_mean_from_json(const nlohmann::json& j);

// Series row: "t,slip,V,mu,H,strain,step,contacts_per_particle,kinetic_energy" (t and step from shear start).
std::string series_header();
std::string series_row(const dem::Simulation& sim, double t, std::int64_t step, double H0);

// Velocity profile rows "t,slip,z,vx,n" of experiments::velocity_profile (z above the bottom wall's inner
// surface, vx the mean x velocity, nan in an empty bin, n the grains).
std::string profile_header();
std::string profile_rows(const experiments::VelocityProfile& profile, double t, double slip);

// Legacy VTK POLYDATA: points with radius, velocity, angular_velocity and type (0 gouge, 1 bottom wall,
// 2 top wall) point data; written atomically.
void write_vtk_snapshot(const std::filesystem::path& path, const experiments::Snapshot& snap);
// Extended XYZ (OVITO's native particle format; ASE): Lattice = the box (z edge = top wall plane + 1 d),
// Properties species (G gouge, B bottom wall, T top wall), pos, velo, omega, radius; written atomically.
void write_xyz_snapshot(const std::filesystem::path& path, const experiments::Snapshot& snap);

// A single updating line on stderr, only when stderr is a terminal and CI is unset, at most 4 times a second.
class Progress {
 public:
  Progress(std::int64_t total_steps, std::int64_t first_step);
  void update(const dem::Simulation& sim, std::int64_t step, double H0, bool force = false);
  void finish();
  [[nodiscard]] bool enabled() const { return enabled_; }

 private:
  bool enabled_ = false;
  bool printed_ = false;
  std::int64_t total_, first_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace gouge::cli
