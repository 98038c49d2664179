// SPDX-License-Identifier: MIT
// What a shear run measures besides the walls, as values and as observers: the layer-resolved velocity
// profile (Hatano 2009 Fig. 1c) and particle snapshots. Computed here; writing them to files is the caller's.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "gouge/dem/simulation.hpp"

namespace gouge::experiments {

/// The mean x velocity of the gouge grains in `bins` equal slices of the current thickness H, counted
/// from the bottom wall's inner surface (bottom_wall_z + d/2, wall grains of diameter d = 1). A grain whose
/// centre lies below the first or above the last slice (an overlap with a wall, a rattler) is counted in
/// that edge bin. An empty bin has vx = NaN: no grain, no velocity measured. (Not 0, which would read as
/// grains at rest and pull an ensemble mean toward rest; a mean over profiles with an empty bin is NaN there.)
struct VelocityProfile {
  double H = 0.0;                   // thickness when measured [d]
  std::vector<double> z;            // bin centres above the bottom wall's inner surface [d]: (b + 1/2) H / bins
  std::vector<double> vx;           // mean v_x of the grains in the bin [d sqrt(k/m)]; NaN if the bin is empty
  std::vector<std::int64_t> count;  // grains in the bin
};

/// The profile of sim now; bins >= 1 (throws dem::InvalidParameter otherwise).
[[nodiscard]] VelocityProfile velocity_profile(const dem::Simulation& sim, int bins);

/// Observer for Simulation::run: every call appends the profile at that moment, with the time since t0
/// and the slip.
class VelocityProfileObserver {
 public:
  struct Sample {
    double t = 0.0, slip = 0.0;  // sim.time() - t0, sim.slip()
    VelocityProfile profile;
  };
  /// bins >= 1; t0 is the time origin of Sample::t (e.g. sim.time() at the start of shear).
  VelocityProfileObserver(int bins, double t0);
  void operator()(const dem::Simulation& sim);
  [[nodiscard]] const std::vector<Sample>& samples() const noexcept { return samples_; }
  /// Hands over the samples taken so far and starts afresh (for a caller that streams them to a file).
  [[nodiscard]] std::vector<Sample> take();

 private:
  int bins_;
  double t0_;
  std::vector<Sample> samples_;
};

/// Which body a particle of a snapshot belongs to.
enum class ParticleKind : std::uint8_t { grain = 0, bottom_wall = 1, top_wall = 2 };

/// A copy of the particles' state: the gouge grains, then (with walls) the bottom-wall and the top-wall
/// grains, in the engine's order.
struct Snapshot {
  double t = 0.0;                        // time given by the caller [sqrt(m/k)]
  double slip = 0.0;                     // top-wall slip since the start of shear [d]
  double H = 0.0;                        // thickness [d]
  double L = 0.0;                        // periodic cell edge in x and y [d]
  double top_wall_z = 0.0;               // centre plane of the top-wall grains [d]
  std::vector<Eigen::Vector3d> x, v, w;  // positions [d], velocities [d sqrt(k/m)], angular velocities [sqrt(k/m)]
  std::vector<double> r;                 // radii [d]
  std::vector<ParticleKind> kind;
};

/// The snapshot of sim now, labelled with time t; walls = false leaves the wall grains out.
[[nodiscard]] Snapshot snapshot(const dem::Simulation& sim, bool walls, double t);

/// Observer for Simulation::run: every call keeps a snapshot (time since t0).
class SnapshotObserver {
 public:
  SnapshotObserver(bool walls, double t0) : walls_(walls), t0_(t0) {}
  void operator()(const dem::Simulation& sim) { snapshots_.push_back(snapshot(sim, walls_, sim.time() - t0_)); }
  [[nodiscard]] const std::vector<Snapshot>& snapshots() const noexcept { return snapshots_; }
  [[nodiscard]] std::vector<Snapshot> take() { return std::exchange(snapshots_, {}); }

 private:
  bool walls_;
  double t0_;
  std::vector<Snapshot> snapshots_;
};

}  // namespace gouge::experiments
