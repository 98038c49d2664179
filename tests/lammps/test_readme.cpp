// SPDX-License-Identifier: MIT
// The README of a deck directory: the layer's counts and H0 as the numbers they are, the kind of run, the mpirun
// line of run_command, what reads the output back, and the files.
#include <catch2/catch.hpp>

#include "gouge/lammps/readme.hpp"

using namespace gouge;

namespace {

lammps::Layer layer() {
  lammps::Layer l;
  l.grains = 82;
  l.bottom_wall_grains = 16;
  l.top_wall_grains = 17;
  l.H0 = 3.0061;
  return l;
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST_CASE("readme: a shear deck's README", "[lammps]") {
  const lammps::ReadmeInfo info{"the writer", false, 4, "read it back", "manifest.json"};
  const std::string r = lammps::shear_readme(layer(), lammps::shear_run(3000, 100), info);
  CHECK(r.rfind("LAMMPS deck for a gouge scene, written by the writer.\n\n", 0) == 0);
  CHECK(has(r,
            "Scene: 82 gouge grains + 33 wall grains, prepared by gouge to H0 = 3.0061 (settled: no), 3000 shear "
            "steps, a sample every 100 steps.\n"));
  CHECK(has(r, "    " + lammps::run_command(4) + "\n"));
  CHECK(has(r, "-var, e.g. -var steps 1000.\n"));
  CHECK(has(r, "    read it back\n"));
  CHECK(has(r, "Files: in.gouge (the deck), data.gouge (prepared packing), manifest.json (scene, counts"));
}

TEST_CASE("readme: a velocity-step deck's README says the step counts must stay", "[lammps]") {
  lammps::StepRun run;
  run.V1 = 1e-3;
  run.V2 = 1e-2;
  run.schedule.realizations = 3;
  const std::string r = lammps::step_readme(layer(), run, {});
  CHECK(has(r, "written by gouge::lammps.\n"));
  CHECK(
      has(r, "(settled: yes), a velocity step V1 = 0.001 -> V2 = 0.01, 3 realizations (successive steps on one layer).\n"));
  CHECK(has(r, "the step counts must then match export.json, which import-lammps checks"));
  CHECK(has(r, "mpirun -np 1 lmp"));
}
