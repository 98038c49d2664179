// SPDX-License-Identifier: MIT
// The text of a shear run's outputs: the series and velocity-profile CSV rows, and particle snapshots as legacy
// VTK or extended XYZ. Written to strings and streams; opening files is the caller's.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>

#include "gouge/dem/simulation.hpp"
#include "gouge/experiments/observers.hpp"

namespace gouge::experiments {

/// The shortest decimal that reads back to the same double ("nan" for NaN).
[[nodiscard]] std::string shortest_text(double v);

/// Series CSV: "t,slip,V,mu,H,strain,step,contacts_per_particle,kinetic_energy" (t and step from the start of
/// shear, strain = slip / H0).
[[nodiscard]] std::string series_header();
[[nodiscard]] std::string series_row(const dem::Simulation& sim, double t, std::int64_t step, double H0);

/// Velocity-profile CSV "t,slip,z,vx,n": one row per bin of velocity_profile (z above the bottom wall's inner
/// surface, vx the mean x velocity, nan in an empty bin, n the grains).
[[nodiscard]] std::string profile_header();
[[nodiscard]] std::string profile_rows(const VelocityProfile& profile, double t, double slip);

/// Legacy VTK POLYDATA: points with radius, type (0 gouge, 1 bottom wall, 2 top wall), velocity and
/// angular_velocity point data.
void write_vtk(std::ostream& out, const Snapshot& snap);
/// Extended XYZ (OVITO's native particle format; ASE): Lattice = the box (z edge = top wall plane + 1 d),
/// Properties species (G gouge, B bottom wall, T top wall), pos, velo, omega, radius.
void write_xyz(std::ostream& out, const Snapshot& snap);

}  // namespace gouge::experiments
