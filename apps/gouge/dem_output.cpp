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

// ------------------------------------------------------------------------------ steady averages ----
nlohmann::json to_json(const experiments::RunningMean& m) { return {{"n", m.n}, {"mean", m.mean}, {"m2", m.m2}}; }

experiments::RunningMean running_mean_from_json(const nlohmann::json& j) {
  experiments::RunningMean m;
  m.n = j.at("n").get<std::int64_t>();
  m.mean = j.at("mean").get<double>();
  m.m2 = j.at("m2").get<double>();
  return m;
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

std::string profile_rows(const experiments::VelocityProfile& p, double t, double slip) {
  std::string out;
  const std::string head = fmt(t) + ',' + fmt(slip) + ',';
  for (std::size_t b = 0; b < p.vx.size(); ++b)
    out += head + fmt(p.z[b]) + ',' + fmt(p.vx[b]) + ',' + std::to_string(p.count[b]) + '\n';
  return out;
}

// -------------------------------------------------------------------------------------- snapshots ----
void write_vtk_snapshot(const std::filesystem::path& path, const experiments::Snapshot& s) {
  const std::size_t n = s.x.size();
  const auto &x = s.x, &v = s.v, &w = s.w;
  std::ostringstream os;
  os.precision(9);
  os << "# vtk DataFile Version 3.0\n"
     << "gouge dem snapshot t=" << fmt(s.t) << " slip=" << fmt(s.slip) << " H=" << fmt(s.H) << " L=" << fmt(s.L)
     << "\nASCII\nDATASET POLYDATA\nPOINTS " << n << " double\n";
  for (std::size_t p = 0; p < n; ++p) os << x[p].x() << ' ' << x[p].y() << ' ' << x[p].z() << '\n';
  os << "VERTICES " << n << ' ' << 2 * n << '\n';
  for (std::size_t p = 0; p < n; ++p) os << "1 " << p << '\n';
  os << "POINT_DATA " << n << "\nSCALARS radius double 1\nLOOKUP_TABLE default\n";
  for (std::size_t p = 0; p < n; ++p) os << s.r[p] << '\n';
  os << "SCALARS type int 1\nLOOKUP_TABLE default\n";
  for (std::size_t p = 0; p < n; ++p) os << static_cast<int>(s.kind[p]) << '\n';
  os << "VECTORS velocity double\n";
  for (std::size_t p = 0; p < n; ++p) os << v[p].x() << ' ' << v[p].y() << ' ' << v[p].z() << '\n';
  os << "VECTORS angular_velocity double\n";
  for (std::size_t p = 0; p < n; ++p) os << w[p].x() << ' ' << w[p].y() << ' ' << w[p].z() << '\n';
  atomic_write(path, os.str());
}

void write_xyz_snapshot(const std::filesystem::path& path, const experiments::Snapshot& s) {
  const std::size_t n = s.x.size();
  const auto &x = s.x, &v = s.v, &w = s.w;
  const double L = s.L;
  const double Lz = s.top_wall_z + 1.0;  // the cell spans the walls: a visual box, not periodic in z
  std::ostringstream os;
  os.precision(9);
  os << n << "\nLattice=\"" << L << " 0 0 0 " << L << " 0 0 0 " << Lz << "\" pbc=\"T T F\" "
     << "Properties=species:S:1:pos:R:3:velo:R:3:omega:R:3:radius:R:1 Time=" << fmt(s.t) << " slip=" << fmt(s.slip)
     << " H=" << fmt(s.H) << "\n";
  for (std::size_t p = 0; p < n; ++p)
    os << "GBT"[static_cast<int>(s.kind[p])] << ' ' << x[p].x() << ' ' << x[p].y() << ' ' << x[p].z() << ' ' << v[p].x()
       << ' ' << v[p].y() << ' ' << v[p].z() << ' ' << w[p].x() << ' ' << w[p].y() << ' ' << w[p].z() << ' ' << s.r[p]
       << '\n';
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
