// SPDX-License-Identifier: MIT
// The run directory of `gouge dem run`: the request (run.json with the scene's copy, scene.toml), the checks of a
// new run and of a resume, the run's checkpoint read back, the snapshots and summary.json.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gouge/dem/simulation.hpp"
#include "gouge/experiments/shear_run.hpp"
#include "gouge/experiments/steady_shear.hpp"
#include "gouge/io/config.hpp"
#include "gouge/io/dem_scene.hpp"

namespace gouge::io {

// The run options of a scene's [run] and [output] keys; a checkpoint every checkpoint_every shear steps (0: none).
[[nodiscard]] experiments::ShearRunOptions shear_run_options(const DemRunSpec& spec, std::int64_t checkpoint_every);

// run.json of a new run: the scene file as given, the overrides, the threads, the checkpoint interval, whether the
// scene's text is kept (scene.toml), the version and the git revision.
[[nodiscard]] nlohmann::json shear_run_info(const std::string& scene, const std::vector<std::string>& overrides, int threads,
                                            std::int64_t checkpoint_every, bool has_scene_text);
// Before a new run in DIR (nothing is written): InputError if DIR holds a run (run.json) and overwrite is false, or
// is not a directory.
void check_shear_out(const std::filesystem::path& dir, bool overwrite);
// A new run in DIR: creates it, removes a former run's outputs and writes scene.toml (the scene file's text, if
// any) and run.json. InputError if DIR cannot be created or written.
void start_shear_dir(const std::filesystem::path& dir, const std::optional<std::filesystem::path>& scene_file,
                     const nlohmann::json& info);

// A run to continue (--resume DIR): run.json, and the scene file and overrides it recorded. InputError if DIR is not
// a run directory, the run is complete (summary.json) or run.json is not JSON.
struct ShearRunRequest {
  nlohmann::json info;
  std::optional<std::filesystem::path> scene_file;
  std::vector<std::string> overrides;
};
[[nodiscard]] ShearRunRequest read_shear_request(const std::filesystem::path& dir);
// A run directory opened for a new run (in out; refused where one is, unless overwrite) or to continue one (resume,
// which takes the scene and overrides the run recorded: none may be given), its scene read and checked. Nothing is
// written. InputError for every refusal.
struct ShearRunDir {
  std::filesystem::path dir;
  bool resume = false;
  ShearRunRequest request;  // a new run's info is empty until start_shear_dir
  Config cfg;
  DemRunSpec spec;
};
[[nodiscard]] ShearRunDir open_shear_run(const std::string& scene, const std::vector<std::string>& overrides,
                                         const std::string& out, const std::string& resume, bool overwrite);
// The run's checkpoint (DIR/checkpoint.bin), nullopt if there is none yet. InputError if it cannot be used or
// holds another scene than `scene` (edited since the run started).
[[nodiscard]] std::optional<experiments::ShearCheckpoint> read_shear_checkpoint(const std::filesystem::path& dir,
                                                                                const dem::Scene& scene);
// A complete run: its checkpoint (and a checkpoint's partial write) removed; summary.json says it is complete.
void finish_shear_dir(const std::filesystem::path& dir);

// DIR/snapshots/snap_NNNNNN.vtk (or .xyz with output.snapshot_format = "xyz"), written atomically.
void write_snapshot(const std::filesystem::path& dir, const DemRunSpec& spec, const experiments::Snapshot& snap,
                    std::int64_t index);

// summary.json: the run's numbers (steps, timings, throughput, the steady averages and the inertial number, the
// strain), its provenance (info: run.json) and every parameter (cfg) with the resolved scene.
[[nodiscard]] nlohmann::json shear_summary_json(const DemRunSpec& spec, const Config& cfg, const nlohmann::json& info,
                                                const dem::Simulation& sim, const experiments::ShearRunState& state,
                                                const experiments::SteadyShear& steady);

}  // namespace gouge::io
