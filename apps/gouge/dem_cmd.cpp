// SPDX-License-Identifier: MIT
// `gouge dem run`: scene -> experiments::prepare_shear -> experiments::run_shear -> series/profile/snapshots/summary
// (the run directory is gouge::io's: shear_run_outputs); atomic checkpoints and --resume (checked against what the
// checkpoint recorded) that reproduces the uninterrupted series byte for byte.
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <gouge/dem/errors.hpp>
#include <gouge/experiments/shear_run.hpp>
#include <gouge/io/output.hpp>
#include <gouge/io/shear_run_outputs.hpp>

#include "commands.hpp"
#include "dem_output.hpp"
#include "errors.hpp"

namespace gouge::cli {

namespace {

namespace fs = std::filesystem;

struct DemRunOptions {
  std::string scene;
  std::vector<std::string> overrides;
  std::string out = "out/dem";
  std::optional<int> threads;
  std::optional<std::int64_t> checkpoint_every;
  std::string resume;
  bool overwrite = false;
};

// The shear of a prepared (or resumed) layer in DIR, then summary.json and the one-line result.
void shear(const io::ShearRunDir& r, std::int64_t checkpoint_every, dem::Simulation& sim, experiments::ShearRunState& state,
           bool resumed) {
  const fs::path& dir = r.dir;
  const io::DemRunSpec& spec = r.spec;
  const experiments::ShearRunOptions options = io::shear_run_options(spec, checkpoint_every);
  std::ofstream series, profile;
  const fs::path series_path = dir / "series.csv", profile_path = dir / "profile.csv";
  if (spec.series) series = open_appended(series_path, resumed ? &state.series : nullptr);
  if (options.profile_every > 0) profile = open_appended(profile_path, resumed ? &state.profile : nullptr);
  if (options.snapshot_every > 0) fs::create_directories(dir / "snapshots");
  const auto sync = [&] {
    if (spec.series) sync_file(series_path);
    if (options.profile_every > 0) sync_file(profile_path);
  };
  Progress progress;
  experiments::ShearRunSinks sinks;
  sinks.series = &series;
  sinks.profile = &profile;
  sinks.snapshot = [&](const experiments::Snapshot& snap, std::int64_t index) {
    io::write_snapshot(dir, spec, snap, index);
  };
  sinks.checkpoint = [&](const std::string& bytes) {
    sync();
    io::atomic_write(dir / "checkpoint.bin", bytes);
  };
  if (progress.enabled())
    sinks.progress = [&](const auto& s, std::int64_t step, const auto& st) { progress.shear(s, step, st); };
  try {
    experiments::run_shear(sim, state, options, sinks);
  } catch (const experiments::ShearFailure& e) {
    progress.finish();
    throw RunFailure(std::string("DEM run blew up ") + e.what() + ". Outputs so far are in '" + dir.string() +
                     "' (no summary.json: the run is not complete)");
  }
  progress.finish();
  sync();
  const experiments::SteadyShear steady = experiments::steady_result(state, options, spec.scene);
  const double strain = std::abs(sim.slip()) / state.H0;
  if (steady.mu.n == 0)
    std::cerr << "gouge dem run: warning: no sample reached run.transient_strain = " << spec.transient_strain
              << " (final strain " << strain << "); the steady-state averages in summary.json are null\n";
  io::atomic_write(dir / "summary.json",
                   io::shear_summary_json(spec, r.cfg, r.request.info, sim, state, steady).dump(2) + "\n");
  io::finish_shear_dir(dir);
  auto g4 = [](double v) {  // four significant digits: a line to read (summary.json has every digit)
    char b[32];
    std::snprintf(b, sizeof b, "%.4g", v);
    return std::string(b);
  };
  std::cout << "gouge dem run: " << sim.grains() << " grains, " << state.total_shear_steps << " shear steps to strain "
            << g4(strain) << ": mu = " << g4(steady.mu.mean) << " +- " << g4(steady.mu.std) << ", H = " << g4(steady.H.mean)
            << ", I = " << g4(steady.inertial_number) << " (" << steady.samples << " steady samples) -> "
            << (dir / "summary.json").string() << "\n";
}

// Fresh start: prepare (compress to P), then shear.
void start(const io::ShearRunDir& r, std::int64_t checkpoint_every, dem::Simulation sim) {
  const io::DemRunSpec& spec = r.spec;
  Progress note;
  if (note.enabled())
    std::cerr << "gouge dem run: preparing " << sim.grains() << " grains (compressing to P = " << spec.scene.P << ")...\n";
  experiments::ShearRunState state;
  try {
    state = experiments::prepare_shear(
        sim, [&](double H0) { return io::shear_steps(spec, H0); },
        [&](const experiments::PrepareStatus& s) { note.prepare(s); });
  } catch (const dem::PhysicsFailure& e) {
    note.finish();
    throw RunFailure(std::string("DEM run blew up during preparation: ") + e.what());
  }
  note.finish();
  if (!state.settled)
    std::cerr << "gouge dem run: warning: preparation did not meet the settle criteria within preparation.max_time = "
              << spec.scene.prepare_max_time << "; shearing anyway (summary.json records prepared_settled = false)\n";
  shear(r, checkpoint_every, sim, state, false);
}

dem::Simulation build(const io::DemRunSpec& spec) {
  try {
    return dem::Simulation(spec.scene);
  } catch (const dem::InvalidParameter& e) {
    throw io::with_context("the scene cannot be built: ", e);
  }
}

void run(const DemRunOptions& o) {
  io::ShearRunDir r = io::open_shear_run(o.scene, o.overrides, o.out, o.resume, o.overwrite);
  const int threads = o.threads.value_or(r.request.info.value("threads", 0));
  select_dem_threads(threads > 0 ? std::optional<int>(threads) : std::nullopt);
  const std::int64_t every = o.checkpoint_every.value_or(r.request.info.value("checkpoint_every", std::int64_t{0}));
  if (!r.resume) {
    dem::Simulation sim = build(r.spec);  // grain insertion can still refuse the scene: before any output
    r.request.info = io::shear_run_info(o.scene, o.overrides, omp_get_max_threads(), every,
                                        r.request.scene_file.has_value());
    io::start_shear_dir(r.dir, r.request.scene_file, r.request.info);
    return start(r, every, std::move(sim));
  }
  r.request.info["threads"] = omp_get_max_threads();
  std::optional<experiments::ShearCheckpoint> ck = io::read_shear_checkpoint(r.dir, r.spec.scene);
  if (!ck) {  // killed before the first checkpoint: start again from the beginning in the same directory
    std::cerr << "gouge dem run: no checkpoint in '" << r.dir.string() << "'; restarting the run from the beginning\n";
    return start(r, every, build(r.spec));
  }
  ++ck->state.resumes;
  shear(r, every, ck->sim, ck->state, true);
}

}  // namespace

int select_dem_threads(std::optional<int> requested) {
  int threads = 1;
  if (requested)
    threads = *requested;
  else if (const char* env = std::getenv("OMP_NUM_THREADS"); env != nullptr && *env != '\0')
    threads = omp_get_max_threads();
  omp_set_num_threads(threads);
  return threads;
}

void add_dem_command(CLI::App& app) {
  auto* dem = app.add_subcommand("dem", "DEM of a sheared granular layer under constant pressure (Hatano 2009)");
  dem->require_subcommand(1);
  auto opts = std::make_shared<DemRunOptions>();
  auto* run_cmd = dem->add_subcommand(
      "run",
      "Prepare a layer (compress to P), shear it at V, write series.csv, summary.json and the outputs the scene asks "
      "for. The presence of DIR/summary.json means the run is complete.");
  add_scene_options(*run_cmd, opts->scene, opts->overrides, "scene file (TOML); see the keys below");
  run_cmd->add_option("--out", opts->out, "output directory")->capture_default_str();
  run_cmd->add_option("--threads", opts->threads, "OpenMP threads (default: OMP_NUM_THREADS, else 1; see docs/bench-dem.md)")
      ->transform(thread_count());
  run_cmd
      ->add_option("--checkpoint-every", opts->checkpoint_every,
                   "write DIR/checkpoint.bin atomically every N shear steps (and after the preparation)")
      ->check(at_least(1));
  run_cmd->add_option("--resume", opts->resume,
                      "continue the unfinished run in DIR from its last checkpoint (same scene, same thread count "
                      "unless --threads); the series equals an uninterrupted run's");
  run_cmd->add_flag("--overwrite", opts->overwrite, "start afresh in a --out that already holds a run");
  run_cmd->footer(io::dem_keys_help());
  run_cmd->callback([opts] { with_errors("dem run", [&] { run(*opts); }); });
}

}  // namespace gouge::cli
