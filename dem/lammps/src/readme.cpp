// SPDX-License-Identifier: MIT
// The README of a deck directory (see readme.hpp).
#include "gouge/lammps/readme.hpp"

#include <sstream>

#include "gouge/experiments/shear_output.hpp"

namespace gouge::lammps {

namespace {

const auto number = experiments::shortest_text;

// The text shared by both kinds; `what` describes the run after the preparation.
std::string readme(const Layer& layer, const std::string& what, bool step, const ReadmeInfo& info) {
  std::ostringstream r;
  r << "LAMMPS deck for a gouge scene, written by " << info.writer << ".\n\n"
    << "Scene: " << layer.grains << " gouge grains + " << layer.bottom_wall_grains + layer.top_wall_grains
    << " wall grains, prepared by gouge to H0 = " << number(layer.H0) << " (settled: " << (info.settled ? "yes" : "no")
    << "), " << what << ".\n\n"
    << "Run (from this directory):\n\n"
    << "    " << run_command(info.np) << "\n\n"
    << "or ./run.sh (NP=8 LMP=/path/to/lmp ./run.sh). Override a deck variable with -var"
    << (step ? " (the step counts must then match " + info.manifest + ", which import-lammps checks).\n"
             : std::string(", e.g. -var steps 1000.\n"))
    << "Then read the result back:\n\n"
    << "    " << info.then << "\n\n"
    << "Files: " << deck_file_name << " (the deck), " << data_file_name << " (prepared packing), " << info.manifest
    << " (scene, counts, provenance; import-lammps reads it), run.sh.\n"
    << "Contact-model differences from gouge's engine: docs/lammps.md.\n";
  return r.str();
}

}  // namespace

std::string shear_readme(const Layer& layer, const ShearRun& run, const ReadmeInfo& info) {
  return readme(layer,
                std::to_string(run.steps) + " shear steps, a sample every " + std::to_string(run.sample_every) + " steps",
                false, info);
}

std::string step_readme(const Layer& layer, const StepRun& run, const ReadmeInfo& info) {
  return readme(layer,
                "a velocity step V1 = " + number(run.V1) + " -> V2 = " + number(run.V2) + ", " +
                    std::to_string(run.schedule.realizations) + " realizations (successive steps on one layer)",
                true, info);
}

}  // namespace gouge::lammps
