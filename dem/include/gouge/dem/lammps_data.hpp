// SPDX-License-Identifier: MIT
// The state of a Simulation as a LAMMPS data file (atom_style sphere), so that LAMMPS can continue it.
#pragma once

#include <ostream>
#include <string_view>

#include "gouge/dem/simulation.hpp"

namespace gouge::dem {

/// Writes sim's grains and wall grains as a LAMMPS data file for `atom_style sphere` to out: atom types
/// 1 gouge grain, 2 bottom-wall grain, 3 top-wall grain; "id type diameter density x y z" in the Atoms
/// section and "id vx vy vz wx wy wz" in the Velocities section, every number with 17 significant digits
/// (reads back as the same double). The box is [0, L) in x and y (periodic in LAMMPS) and spans the
/// grains in z with 1 d to spare on either side. Masses, through the per-atom density: gouge grains m
/// (both sizes), bottom-wall grains m (LAMMPS never integrates them), top-wall grains M / n_top each, so
/// that a `fix aveforce` (the same z force on every top grain) moves the top wall rigidly under
/// M Z'' = F_z - P L^2. title is the data file's first line (a comment; no newline in it).
void write_lammps_data(std::ostream& out, const Simulation& sim, std::string_view title);

}  // namespace gouge::dem
