// SPDX-License-Identifier: MIT
// DEM scenes: TOML keys -> dem::Scene + run/output options (`gouge dem run`) and the [step] keys of a velocity
// step (`gouge dem step`, `sweep`, `export-lammps`), checked before any output exists.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gouge/dem/errors.hpp"
#include "gouge/dem/scene.hpp"
#include "gouge/experiments/velocity_step.hpp"
#include "gouge/io/config.hpp"
#include "gouge/io/errors.hpp"

namespace gouge::io {

// How long the shear phase lasts: exactly one of [run] strain, slip, steps.
enum class RunLength { strain, slip, steps };

// Everything a `gouge dem run` needs besides the engine scene. Step counts are shear steps (after
// the preparation), counted from the start of shear.
struct DemRunSpec {
  dem::Scene scene;
  RunLength length_kind = RunLength::steps;
  double length = 0.0;              // strain (slip/H0), slip [d] or steps, per length_kind
  std::int64_t sample_every = 100;  // series row every this many shear steps
  double transient_strain = 0.0;    // steady-state averages use samples with slip/H0 >= this
  bool series = true;
  bool profile = false;
  std::int64_t profile_bins = 10;
  std::int64_t profile_every = 0;  // shear steps; 0 until resolved (= sample_every)
  bool snapshots = false;
  std::int64_t snapshot_every = 0;  // shear steps; 0 until resolved (= 10·sample_every)
  bool snapshot_walls = true;
  std::string snapshot_format = "vtk";  // "vtk" (legacy VTK) or "xyz" (extended XYZ)
};

// Reads every key (types, ranges), applies dem::validate (mapped to key names) and rejects unknown
// keys. Throws InputError with one message; touches no file besides the scene.
// with_run = false reads the engine keys only ([run] and [output] are then unknown keys), for
// commands that drive the shear themselves (gouge dem step).
// overrides are the --set KEY=VALUE texts: an overridden run length (run.strain|slip|steps) or sampling
// key (run.sample_every|sample_interval) supersedes the scene file's alternative instead of clashing.
DemRunSpec read_dem_scene(Config& cfg, bool with_run = true, const std::vector<std::string>& overrides = {});

// Shear steps of the run given the thickness H0 at the start of shear (used only for a strain length).
std::int64_t shear_steps(const DemRunSpec& spec, double H0);

// The full resolved scene as JSON (every engine field).
nlohmann::json scene_json(const dem::Scene& scene);
nlohmann::json spec_json(const DemRunSpec& spec);

// The key reference printed by `gouge dem run --help`.
std::string dem_keys_help();

// What a DEM scene key means, with its unit in brackets ([d], [k/d], [sqrt(m/k)]), for `gouge show`; "" for a
// key without a note.
std::string dem_key_note(const std::string& key);

// A parameter error of the engine as the scene key's: from its fields, the engine's field named as its scene key;
// an error without field data (not one field's range) as the engine words it.
[[nodiscard]] InputError scene_error(const dem::InvalidParameter& e);

// The key reference of the [step] keys (`gouge dem step --help`).
[[nodiscard]] std::string step_keys_help();

// Reads every step.* key with its type and range checked, then experiments::validate (its field named as the
// key, step.FIELD); throws InputError.
[[nodiscard]] experiments::StepOptions read_step_options(Config& cfg);

// A step scene resolved: the scene file (if any) with the overrides, its [step] keys and its engine keys, every
// key checked and unknown keys refused (InputError, one message). Touches no file besides the scene.
struct ResolvedStep {
  Config cfg;
  experiments::StepOptions options;
  DemRunSpec spec;
};
[[nodiscard]] ResolvedStep resolve_step_scene(const std::optional<std::filesystem::path>& scene,
                                              const std::vector<std::string>& overrides);

}  // namespace gouge::io
