// SPDX-License-Identifier: MIT
// The state of a Simulation as a LAMMPS data file (atom_style sphere), so that LAMMPS can continue it, and
// the reader of that file.
#pragma once

#include <cstdint>
#include <istream>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "gouge/dem/simulation.hpp"

namespace gouge::lammps {

/// Writes sim's grains and wall grains as a LAMMPS data file for `atom_style sphere` to out: atom types
/// 1 gouge grain, 2 bottom-wall grain, 3 top-wall grain; "id type diameter density x y z" in the Atoms
/// section and "id vx vy vz wx wy wz" in the Velocities section, every number with 17 significant digits
/// (reads back as the same double). The box is [0, L) in x and y (periodic in LAMMPS) and spans the
/// grains in z with 1 d to spare on either side. Masses, through the per-atom density: gouge grains m
/// (both sizes), bottom-wall grains m (LAMMPS never integrates them), top-wall grains M / n_top each, so
/// that a `fix aveforce` (the same z force on every top grain) moves the top wall rigidly under
/// M Z'' = F_z - P L^2. title is the data file's first line (a comment; no newline in it).
void write_data(std::ostream& out, const dem::Simulation& sim, std::string_view title);

/// A data file as write_data writes it.
struct DataFile {
  struct Atom {
    std::int64_t id = 0;
    int type = 0;           // 1 gouge grain, 2 bottom wall, 3 top wall
    double diameter = 0.0;  // [d]
    double density = 0.0;   // mass / (pi/6 diameter^3) [m/d^3]
    Eigen::Vector3d x = Eigen::Vector3d::Zero(), v = Eigen::Vector3d::Zero(), w = Eigen::Vector3d::Zero();
  };
  std::string title;
  int atom_types = 0;
  double xlo = 0.0, xhi = 0.0, ylo = 0.0, yhi = 0.0, zlo = 0.0, zhi = 0.0;
  std::vector<Atom> atoms;  // in the order of the Atoms section, velocities filled from Velocities
};

/// Reads the header counts, the box, `Atoms # sphere` and `Velocities`. Throws DataFileError (with the
/// line) for a malformed line, an atom count that differs from the header's, or a velocity for an
/// unknown id.
[[nodiscard]] DataFile read_data(std::istream& in);

}  // namespace gouge::lammps
