// SPDX-License-Identifier: MIT
// Each subcommand lives in its own file and registers itself on the top-level CLI11 app.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <gouge/io/slider_scene.hpp>

namespace gouge::cli {

// The options of `gouge slider` (and its scan): the scene's sources and --out.
struct SliderOptions : io::SliderInputs {
  std::string out = "out/slider";
};

// `gouge slider`: apps/gouge/slider_cmd.cpp
void add_slider_command(CLI::App& app);
// `gouge slider scan`: apps/gouge/slider_scan_cmd.cpp (added under the `slider` subcommand)
void add_slider_scan_command(CLI::App& slider);
// `gouge slider velocity-step`: apps/gouge/slider_vstep.cpp (added under the `slider` subcommand)
CLI::App* add_velocity_step_command(CLI::App& slider);
// The options every slider command shares: the scene file (positional, existing), --set and --out (slider_cmd.cpp).
void add_slider_inputs(CLI::App& cmd, SliderOptions& o, const std::string& scene_help, const std::string& set_help,
                       const std::string& out_help);
// `gouge dem run|...`: apps/gouge/dem_cmd.cpp
void add_dem_command(CLI::App& app);
// `gouge dem step`: apps/gouge/dem_step_cmd.cpp (added under the `dem` subcommand)
void add_dem_step_command(CLI::App& dem);
// `gouge dem sweep`: apps/gouge/dem_sweep_cmd.cpp
void add_dem_sweep_command(CLI::App& dem);
// `gouge dem campaign`: apps/gouge/dem_campaign_cmd.cpp
void add_dem_campaign_command(CLI::App& dem);
// `gouge dem export-lammps|import-lammps`: apps/gouge/lammps_cmd.cpp
void add_dem_lammps_commands(CLI::App& dem);
// `gouge bench slider`: apps/gouge/bench_cmd.cpp
void add_bench_command(CLI::App& app);
// `gouge fit`: apps/gouge/fit_cmd.cpp
void add_fit_command(CLI::App& app);
// `gouge show`: apps/gouge/show_cmd.cpp
void add_show_command(CLI::App& app);

// Checks of integer options whose messages print the range as the user writes it ("--threads: 0 is not
// allowed: allowed >= 1"), for ->check().
CLI::Validator at_least(long lo);
// --threads, for ->transform(): an integer >= 1; above the processors this process may run on, the count is
// lowered to theirs with a note on stderr, and the lowered count is what the command uses and records.
CLI::Validator thread_count();
// Shared by the dem subcommands that read a scene (run, export-lammps, show): the positional scene file and the
// repeatable --set KEY=VALUE overrides.
void add_scene_options(CLI::App& cmd, std::string& scene, std::vector<std::string>& overrides,
                       const std::string& scene_help);
// OpenMP threads of one DEM run: --threads when given, else OMP_NUM_THREADS when set, else 1. One thread by
// default because on the 2-core reference host two threads were slower than one for the 2 048-grain bench
// scene (speed-up 0.81 with spinning waits, 0.30 with the passive waits gouge uses; docs/bench-dem.md).
// Sets the OpenMP thread count and returns it.
int select_dem_threads(std::optional<int> requested);
// Whether a progress line belongs on stderr: it is a terminal and CI is unset or empty.
[[nodiscard]] bool progress_on_terminal();

}  // namespace gouge::cli
