// SPDX-License-Identifier: MIT
// The preparation of a layer (Hatano 2009, "Model"): compression under P with the top wall free in z until the
// packing has settled, then the start of the shear at the scene's V. Drives a dem::Simulation through its public
// API; the settle criteria are the scene's (prepare_max_time, settle_time, settle_pressure_tol,
// settle_kinetic_energy).
#pragma once

#include <cstdint>
#include <functional>

#include "gouge/dem/simulation.hpp"

namespace gouge::experiments {

/// Where a compression stands, after each window of 10 time units.
struct PrepareStatus {
  double time = 0.0;                // compression time so far [sqrt(m/k)]
  double max_time = 0.0;            // Scene::prepare_max_time [sqrt(m/k)]
  double pressure_ratio = 0.0;      // window mean of F_z / (P L^2) [-]; settled needs |ratio - 1| < settle_pressure_tol
  double kinetic_energy = 0.0;      // kinetic energy per grain / (P d^3) [-]; settled needs < settle_kinetic_energy
  std::int64_t good_windows = 0;    // consecutive windows that met both criteria
  std::int64_t needed_windows = 0;  // settled after more than this many
};

/// Called after every window (a terminal progress line, a log); must not step the simulation.
using PrepareProgress = std::function<void(const PrepareStatus&)>;

struct Preparation {
  bool settled = false;    // the criteria held for settle_time before prepare_max_time
  std::int64_t steps = 0;  // time steps the compression took
  double time = 0.0;       // compression time [sqrt(m/k)]
};

/// Compress sim to P: top wall free in z (Simulation::begin_compression: x velocity 0, mass compress_wall_mass,
/// z speed capped at compress_speed_max), in windows of 10 time units, until the window mean of F_z is within
/// settle_pressure_tol of P L^2 and the kinetic energy per grain below settle_kinetic_energy·P for more than
/// settle_time, or prepare_max_time has passed. Then Simulation::begin_shear(scene.V): the wall moves at V and
/// slip() counts from 0. Throws dem::InvalidParameter without walls, dem::PhysicsFailure on a blow-up.
Preparation prepare(dem::Simulation& sim, const PrepareProgress& progress = {});

}  // namespace gouge::experiments
