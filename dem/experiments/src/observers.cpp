// SPDX-License-Identifier: MIT
// The velocity profile and snapshots of a shear run (see observers.hpp).
#include "gouge/experiments/observers.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "gouge/dem/errors.hpp"

namespace gouge::experiments {

VelocityProfile velocity_profile(const dem::Simulation& sim, int bins) {
  if (bins < 1) throw dem::InvalidParameter("bins", bins, ">= 1", "velocity_profile");
  const auto nb = static_cast<std::size_t>(bins);
  VelocityProfile p;
  p.H = sim.thickness();
  const double z0 = sim.bottom_wall_z() + 0.5;  // inner surface of the bottom wall grains (diameter d)
  const double width = p.H / static_cast<double>(nb);
  std::vector<double> sum(nb, 0.0);
  p.count.assign(nb, 0);
  const auto x = sim.positions();
  const auto v = sim.velocities();
  for (std::size_t i = 0; i < sim.grains(); ++i) {
    const double u = (x[i].z() - z0) / width;
    // Grains poking past a wall surface (overlap, rattlers) are counted in the edge bin.
    const auto b = static_cast<std::size_t>(std::clamp(std::floor(u), 0.0, static_cast<double>(nb - 1)));
    sum[b] += v[i].x();
    ++p.count[b];
  }
  p.z.resize(nb);
  p.vx.resize(nb);
  for (std::size_t b = 0; b < nb; ++b) {
    p.z[b] = (static_cast<double>(b) + 0.5) * width;
    p.vx[b] = p.count[b] > 0 ? sum[b] / static_cast<double>(p.count[b]) : std::numeric_limits<double>::quiet_NaN();
  }
  return p;
}

VelocityProfileObserver::VelocityProfileObserver(int bins, double t0) : bins_(bins), t0_(t0) {
  if (bins < 1) throw dem::InvalidParameter("bins", bins, ">= 1", "VelocityProfileObserver");
}

void VelocityProfileObserver::operator()(const dem::Simulation& sim) {
  samples_.push_back({sim.time() - t0_, sim.slip(), velocity_profile(sim, bins_)});
}

std::vector<VelocityProfileObserver::Sample> VelocityProfileObserver::take() { return std::exchange(samples_, {}); }

Snapshot snapshot(const dem::Simulation& sim, bool walls, double t) {
  Snapshot s;
  s.t = t;
  s.slip = sim.slip();
  s.H = sim.thickness();
  s.L = sim.scene().L;
  s.top_wall_z = sim.top_wall_z();
  const std::size_t ng = sim.grains(), bottom_end = ng + sim.bottom_wall_grains();
  const std::size_t n = walls ? ng + sim.wall_grains() : ng;
  const auto x = sim.positions(), v = sim.velocities(), w = sim.angular_velocities();
  const auto r = sim.radii();
  s.x.assign(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(n));
  s.v.assign(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(n));
  s.w.assign(w.begin(), w.begin() + static_cast<std::ptrdiff_t>(n));
  s.r.assign(r.begin(), r.begin() + static_cast<std::ptrdiff_t>(n));
  s.kind.resize(n);
  for (std::size_t p = 0; p < n; ++p)
    s.kind[p] = p < ng ? ParticleKind::grain : p < bottom_end ? ParticleKind::bottom_wall : ParticleKind::top_wall;
  return s;
}

}  // namespace gouge::experiments
