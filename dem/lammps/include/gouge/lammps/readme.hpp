// SPDX-License-Identifier: MIT
// The README of a deck directory (deck.hpp, data_file.hpp): what the scene is, how to run the deck on MPI ranks,
// and what reads LAMMPS's output back.
#pragma once

#include <string>

#include "gouge/lammps/deck.hpp"

namespace gouge::lammps {

/// What a README says besides the layer and the run.
struct ReadmeInfo {
  std::string writer = "gouge::lammps";  // "written by <writer>."
  bool settled = true;                   // the preparation met its settle criteria
  int np = 1;                            // the MPI ranks of the mpirun line (run_command)
  std::string then;                      // the command that reads the output back, run in the deck's directory
  std::string manifest = "export.json";  // the file beside the deck that records the scene and the counts
};

/// The README of a shear deck (shear_deck): grains, H0, steps and sampling, the mpirun line, `then`, the files.
[[nodiscard]] std::string shear_readme(const Layer& layer, const ShearRun& run, const ReadmeInfo& info);
/// The README of a velocity-step deck (step_deck): grains, H0, V1 -> V2 and the realizations, the mpirun line
/// (the step counts must not be overridden), `then`, the files.
[[nodiscard]] std::string step_readme(const Layer& layer, const StepRun& run, const ReadmeInfo& info);

}  // namespace gouge::lammps
