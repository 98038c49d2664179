// SPDX-License-Identifier: MIT
// The run directory of `gouge dem step`: its request (request.json, scene.toml), the records of a finished run
// (records.json, read back by --refit), the checkpoint of a run in progress, and the outputs of its analysis
// (step.csv, profile.csv, wait.csv, fit.json).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gouge/dem/scene.hpp"
#include "gouge/experiments/step_run.hpp"
#include "gouge/experiments/velocity_step.hpp"
#include "gouge/io/config.hpp"
#include "gouge/io/dem_scene.hpp"
#include "gouge/io/errors.hpp"
#include "gouge/io/output.hpp"

namespace gouge::io {

// --quick: a small layer and a short protocol that shows a velocity step within minutes on a laptop (L = 6 d,
// H ≈ 6 d, P = 1e-2, tau_guess ~ 60; V1 = 1e-3 -> V2 = 1e-2, 4 realizations), as overrides before the user's --set;
// a --set of one of these keys replaces it (with_preset).
[[nodiscard]] const std::vector<std::string>& quick_step_overrides();

// What a run was asked for: the scene file as given ("" for none), the overrides, and the scene file to read
// (the run directory's copy, DIR/scene.toml, for a run that continues).
struct StepRequest {
  std::string scene;
  std::vector<std::string> overrides;
  std::optional<std::filesystem::path> scene_file;
};
// The request of the run in DIR (--resume or --refit, named by flag): InputError if DIR is not a step run
// directory or its request.json is not readable.
[[nodiscard]] StepRequest read_step_request(const std::filesystem::path& dir, const std::string& flag);
// A new run in DIR: refused (InputError) if DIR already holds one (fit.json or step.checkpoint); creates DIR,
// copies the scene file to DIR/scene.toml and writes DIR/request.json.
void start_step_dir(const std::filesystem::path& dir, const StepRequest& request);

// records.json: the realizations, the run's tau_guess and its wall time [s], beside the keys of extra (e.g. an
// import's engine).
[[nodiscard]] nlohmann::json step_records_json(const experiments::StepRunState& state, double wall_seconds,
                                               const nlohmann::json& extra = nlohmann::json::object());
// The records of the finished run in DIR for --refit: InputError if records.json is missing, not readable or
// holds another number of realizations than the scene's. extra holds its other keys.
struct StepRecords {
  experiments::StepRunState state;
  double wall_seconds = 0.0;
  nlohmann::json extra = nlohmann::json::object();
};
[[nodiscard]] StepRecords read_step_records(const std::filesystem::path& dir, int realizations);

// A run directory opened for a new run (in out: the scene file and the overrides, with --quick's keys before them
// but for those the overrides set), to continue (resume: its request and its checkpoint, if one was written) or to
// fit again (refit: its request and records): the directory, the request, the resolved scene and what was recorded
// so far (nothing for a new run). InputError for every refusal (resume and refit together, a directory that is not
// a step run, a new run where one is, a scene key out of range).
struct StepRunDir {
  std::filesystem::path dir;
  StepRequest request;
  ResolvedStep step;
  StepRecords run;
};
[[nodiscard]] StepRunDir open_step_run(const std::string& scene, const std::vector<std::string>& overrides,
                                       const std::string& out, const std::string& resume, const std::string& refit,
                                       bool quick);

// DIR/step.checkpoint of a run in progress (save_step_checkpoint of the records, the wall time and the layer).
void save_step_checkpoint(const std::filesystem::path& dir, const experiments::StepRunState& state, double wall_seconds);
// What a failed run leaves in DIR: its checkpoint and how to continue from it, or that nothing is kept.
[[nodiscard]] std::string step_checkpoint_note(const std::filesystem::path& dir, std::size_t completed, int realizations);

// step.csv (x,mu,mu_err,H,H_err and, with the momentum balance, mu_bottom,mu_bottom_err,v_mean,v_mean_err),
// wait.csv (x,mu,mu_err,H,H_err of the wait at V1) and, with profile_bins > 0, profile.csv (x,z,vx_over_V2).
void write_step_curves(OutputSet& out, const experiments::StepCurve& curve, int profile_bins);

// What fit.json records of the run besides its numbers.
struct StepProvenance {
  double wall_seconds = 0.0;  // the DEM run's cost (kept by a refit)
  int threads = 1;
  const Config* cfg = nullptr;  // every key used
  std::string scene_file;
  std::vector<std::string> overrides;
  std::string run_revision;  // the git revision that ran the DEM
  nlohmann::json engine;     // who ran the DEM (null: gouge itself)
};
// The revision that ran the DEM of the run in DIR: fit.json's run_git_revision (or git_revision), else this
// build's.
[[nodiscard]] std::string step_run_revision(const std::filesystem::path& dir, const std::string& flag);

// fit.json: the fits with their errors and quality, the pre-step means, the wait's drift, the inertial numbers,
// the momentum balance when measured, the jackknife errors and the provenance.
[[nodiscard]] nlohmann::json step_fit_json(const experiments::StepCurve& curve, const experiments::StepAnalysis& a,
                                           const experiments::StepOptions& options, const dem::Scene& scene,
                                           const StepProvenance& from);

}  // namespace gouge::io
