// SPDX-License-Identifier: MIT
// `gouge dem run` output writers (see dem_output.hpp).
#include "dem_output.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <span>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "output.hpp"

namespace gouge::cli {

std::string fmt(double v) {
  if (std::isnan(v)) return "nan";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// ------------------------------------------------------------------------------------ AppendFile ----
AppendFile::AppendFile(const std::filesystem::path& path, std::uint64_t keep_bytes) : path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT, 0644);
  if (fd_ < 0) throw std::runtime_error("cannot write '" + path.string() + "': " + std::strerror(errno));
  if (::ftruncate(fd_, static_cast<off_t>(keep_bytes)) != 0 ||
      ::lseek(fd_, static_cast<off_t>(keep_bytes), SEEK_SET) < 0)
    throw std::runtime_error("cannot truncate '" + path.string() + "': " + std::strerror(errno));
  written_ = keep_bytes;
}

AppendFile::AppendFile(AppendFile&& o) noexcept
    : fd_(o.fd_), path_(std::move(o.path_)), buffer_(std::move(o.buffer_)), written_(o.written_) {
  o.fd_ = -1;
}

AppendFile& AppendFile::operator=(AppendFile&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) {
      try {
        flush();
      } catch (...) {  // a destructor-like path must not throw; the run reports write errors elsewhere
      }
      ::close(fd_);
    }
    fd_ = o.fd_;
    path_ = std::move(o.path_);
    buffer_ = std::move(o.buffer_);
    written_ = o.written_;
    o.fd_ = -1;
  }
  return *this;
}

AppendFile::~AppendFile() {
  if (fd_ < 0) return;
  try {
    flush();
  } catch (...) {  // nothing to do in a destructor; a failed run already reports its cause
  }
  ::close(fd_);
}

void AppendFile::write(const std::string& text) {
  buffer_ += text;
  if (buffer_.size() > (1u << 16)) flush();
}

void AppendFile::flush() {
  std::size_t done = 0;
  while (done < buffer_.size()) {
    const ssize_t n = ::write(fd_, buffer_.data() + done, buffer_.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error("writing '" + path_.string() + "' failed: " + std::strerror(errno));
    }
    done += static_cast<std::size_t>(n);
  }
  written_ += buffer_.size();
  buffer_.clear();
}

void AppendFile::sync() {
  flush();
  if (::fsync(fd_) != 0) throw std::runtime_error("cannot sync '" + path_.string() + "': " + std::strerror(errno));
}

// ---------------------------------------------------------------------------------- RunningStats ----
void RunningStats::add(double x) {
  ++n;
  const double d = x - mean;
  mean += d / static_cast<double>(n);
  m2 += d * (x - mean);
}

double RunningStats::stddev() const { return n < 2 ? 0.0 : std::sqrt(m2 / static_cast<double>(n)); }

nlohmann::json RunningStats::to_json() const { return {{"n", n}, {"mean", mean}, {"m2", m2}}; }

RunningStats RunningStats::from_json(const nlohmann::json& j) {
  RunningStats s;
  s.n = j.at("n").get<std::int64_t>();
  s.mean = j.at("mean").get<double>();
  s.m2 = j.at("m2").get<double>();
  return s;
}

// ------------------------------------------------------------------------------------ series rows ----
std::string series_header() { return "t,slip,V,mu,H,strain,step,contacts_per_particle,kinetic_energy\n"; }

std::string series_row(const dem::Simulation& sim, double t, std::int64_t step, double H0) {
  std::string r;
  r.reserve(200);
  const double slip = sim.slip();
  r += fmt(t) + ',' + fmt(slip) + ',' + fmt(sim.wall_velocity()) + ',' + fmt(sim.mu()) + ',' + fmt(sim.thickness()) +
       ',' + fmt(slip / H0) + ',' + std::to_string(step) + ',' + fmt(sim.contacts_per_particle()) + ',' +
       fmt(sim.kinetic_energy()) + '\n';
  return r;
}

// ----------------------------------------------------------------------------------- profile rows ----
std::string profile_header() { return "t,slip,z,vx,n\n"; }

std::string profile_rows(const dem::Simulation& sim, double t, std::int64_t bins) {
  const auto nb = static_cast<std::size_t>(bins);
  const double H = sim.thickness();
  const double z0 = sim.bottom_wall_z() + 0.5;  // inner surface of the bottom wall grains (diameter d)
  const double width = H / static_cast<double>(nb);
  std::vector<double> sum(nb, 0.0);
  std::vector<std::int64_t> count(nb, 0);
  const auto x = sim.positions();
  const auto v = sim.velocities();
  for (std::size_t p = 0; p < sim.grains(); ++p) {
    const double u = (x[p].z() - z0) / width;
    // Grains poking past a wall surface (overlap, rattlers) are counted in the edge bin.
    const auto b = static_cast<std::size_t>(std::clamp(std::floor(u), 0.0, static_cast<double>(nb - 1)));
    sum[b] += v[p].x();
    ++count[b];
  }
  std::string out;
  const std::string head = fmt(t) + ',' + fmt(sim.slip()) + ',';
  for (std::size_t b = 0; b < nb; ++b) {
    const double vx = count[b] > 0 ? sum[b] / static_cast<double>(count[b]) : std::nan("");
    out += head + fmt((static_cast<double>(b) + 0.5) * width) + ',' + fmt(vx) + ',' + std::to_string(count[b]) + '\n';
  }
  return out;
}

// -------------------------------------------------------------------------------------- snapshots ----
namespace {
// The particles both snapshot formats write (grains, then bottom and top wall grains when asked), and the
// kind of each: 0 grain, 1 bottom wall, 2 top wall.
struct SnapshotView {
  SnapshotView(const dem::Simulation& sim, bool walls)
      : n(walls ? sim.grains() + sim.wall_grains() : sim.grains()), x(sim.positions()), v(sim.velocities()),
        w(sim.angular_velocities()), r(sim.radii()), grains_(sim.grains()),
        bottom_end_(sim.grains() + sim.bottom_wall_grains()) {}
  [[nodiscard]] int kind(std::size_t p) const noexcept { return p < grains_ ? 0 : p < bottom_end_ ? 1 : 2; }
  std::size_t n;
  std::span<const Eigen::Vector3d> x, v, w;
  std::span<const double> r;

 private:
  std::size_t grains_, bottom_end_;
};
}  // namespace

void write_vtk_snapshot(const std::filesystem::path& path, const dem::Simulation& sim, double t, bool walls) {
  const SnapshotView s(sim, walls);
  const std::size_t n = s.n;
  const auto &x = s.x, &v = s.v, &w = s.w;
  const auto& r = s.r;
  std::ostringstream os;
  os.precision(9);
  os << "# vtk DataFile Version 3.0\n"
     << "gouge dem snapshot t=" << fmt(t) << " slip=" << fmt(sim.slip()) << " H=" << fmt(sim.thickness())
     << " L=" << fmt(sim.scene().L) << "\nASCII\nDATASET POLYDATA\nPOINTS " << n << " double\n";
  for (std::size_t p = 0; p < n; ++p) os << x[p].x() << ' ' << x[p].y() << ' ' << x[p].z() << '\n';
  os << "VERTICES " << n << ' ' << 2 * n << '\n';
  for (std::size_t p = 0; p < n; ++p) os << "1 " << p << '\n';
  os << "POINT_DATA " << n << "\nSCALARS radius double 1\nLOOKUP_TABLE default\n";
  for (std::size_t p = 0; p < n; ++p) os << r[p] << '\n';
  os << "SCALARS type int 1\nLOOKUP_TABLE default\n";
  for (std::size_t p = 0; p < n; ++p) os << s.kind(p) << '\n';
  os << "VECTORS velocity double\n";
  for (std::size_t p = 0; p < n; ++p) os << v[p].x() << ' ' << v[p].y() << ' ' << v[p].z() << '\n';
  os << "VECTORS angular_velocity double\n";
  for (std::size_t p = 0; p < n; ++p) os << w[p].x() << ' ' << w[p].y() << ' ' << w[p].z() << '\n';
  atomic_write(path, os.str());
}

void write_xyz_snapshot(const std::filesystem::path& path, const dem::Simulation& sim, double t, bool walls) {
  const SnapshotView s(sim, walls);
  const std::size_t n = s.n;
  const auto &x = s.x, &v = s.v, &w = s.w;
  const auto& r = s.r;
  const double L = sim.scene().L;
  const double Lz = sim.top_wall_z() + 1.0;  // the cell spans the walls: a visual box, not periodic in z
  std::ostringstream os;
  os.precision(9);
  os << n << "\nLattice=\"" << L << " 0 0 0 " << L << " 0 0 0 " << Lz << "\" pbc=\"T T F\" "
     << "Properties=species:S:1:pos:R:3:velo:R:3:omega:R:3:radius:R:1 Time=" << fmt(t) << " slip=" << fmt(sim.slip())
     << " H=" << fmt(sim.thickness()) << "\n";
  for (std::size_t p = 0; p < n; ++p)
    os << "GBT"[s.kind(p)] << ' ' << x[p].x() << ' ' << x[p].y() << ' '
       << x[p].z() << ' ' << v[p].x() << ' ' << v[p].y() << ' ' << v[p].z() << ' ' << w[p].x() << ' ' << w[p].y()
       << ' ' << w[p].z() << ' ' << r[p] << '\n';
  atomic_write(path, os.str());
}

// --------------------------------------------------------------------------------------- progress ----
Progress::Progress(std::int64_t total_steps, std::int64_t first_step) : total_(total_steps), first_(first_step) {
  enabled_ = progress_on_terminal();
  start_ = last_ = std::chrono::steady_clock::now();
}

void Progress::update(const dem::Simulation& sim, std::int64_t step, double H0, bool force) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (!force && now - last_ < std::chrono::milliseconds(250)) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = elapsed > 0 ? static_cast<double>(step - first_) / elapsed : 0.0;
  const double eta = rate > 0 ? static_cast<double>(total_ - step) / rate : 0.0;
  char line[256];
  std::snprintf(line, sizeof line, "\r step %lld/%lld  slip %.4g  strain %.3g  mu %.4f  H %.3f  rate %.0f steps/s  ETA %.0f s   ",
                static_cast<long long>(step), static_cast<long long>(total_), sim.slip(), sim.slip() / H0, sim.mu(),
                sim.thickness(), rate, eta);
  std::cerr << line << std::flush;
  printed_ = true;
}

void Progress::finish() {
  if (enabled_ && printed_) std::cerr << "\n";
  printed_ = false;
}

}  // namespace gouge::cli
