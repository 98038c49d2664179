// SPDX-License-Identifier: MIT
// `gouge dem run`: scene -> experiments::prepare -> experiments::run_shear -> series/profile/snapshots/summary;
// atomic checkpoints and --resume (checked against what the checkpoint recorded) that reproduces the
// uninterrupted series byte for byte.
#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <gouge/dem/errors.hpp>
#include <gouge/dem/simulation.hpp>
#include <gouge/experiments/prepare.hpp>
#include <gouge/experiments/shear_output.hpp>
#include <gouge/experiments/shear_run.hpp>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include <gouge/io/config.hpp>
#include "dem_output.hpp"
#include <gouge/io/dem_scene.hpp>
#include "errors.hpp"
#include "gouge_version.hpp"
#include <gouge/io/output.hpp>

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

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

experiments::ShearRunOptions run_options(const io::DemRunSpec& spec, std::int64_t checkpoint_every) {
  experiments::ShearRunOptions o;
  o.sample_every = spec.sample_every;
  o.transient_strain = spec.transient_strain;
  o.series = spec.series;
  o.profile_bins = static_cast<int>(spec.profile_bins);
  o.profile_every = spec.profile ? spec.profile_every : 0;
  o.snapshot_every = spec.snapshots ? spec.snapshot_every : 0;
  o.snapshot_walls = spec.snapshot_walls;
  o.checkpoint_every = checkpoint_every;
  return o;
}

// summary.json: the run's numbers, its provenance and every parameter.
void write_summary(const fs::path& dir, const io::DemRunSpec& spec, const io::Config& cfg, const nlohmann::json& info,
                   const dem::Simulation& sim, const experiments::ShearRunState& state,
                   const experiments::SteadyShear& steady) {
  const dem::Scene& sc = spec.scene;
  const double wall = state.wall_seconds;
  const auto steps = sim.steps();
  const double grains = static_cast<double>(sim.grains());
  const double all = grains + static_cast<double>(sim.wall_grains());
  auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  nlohmann::json j;
  j["complete"] = true;
  j["gouge_version"] = gouge::version;
  j["git_revision"] = gouge::git_revision;
  j["particles"] = sim.grains();
  j["wall_particles"] = sim.wall_grains();
  j["steps"] = steps;
  j["prepare_steps"] = state.prepare_steps;
  j["shear_steps"] = steps - state.shear_start_step;
  j["dt"] = sc.dt;
  j["wall_seconds"] = wall;
  j["prepare_seconds"] = state.prepare_seconds;
  j["particle_steps_per_second"] = num(grains * static_cast<double>(steps) / wall);
  j["particle_steps_per_second_with_walls"] = num(all * static_cast<double>(steps) / wall);
  const double shear_wall = wall - state.prepare_seconds;
  j["shear_seconds"] = shear_wall;
  j["shear_particle_steps_per_second"] = num(grains * static_cast<double>(steps - state.shear_start_step) / shear_wall);
  j["contacts_per_particle"] = num(steady.contacts_per_particle.mean);
  j["mu_mean"] = num(steady.mu.mean);
  j["mu_std"] = num(steady.mu.std);
  j["H_mean"] = num(steady.H.mean);
  j["H_std"] = num(steady.H.std);
  j["H0"] = state.H0;
  // I = V/H sqrt(m/(P d)) with d = 1 (Hatano 2009; GDR MiDi 2004), from the steady-state mean thickness.
  j["inertial_number"] = num(steady.inertial_number);
  j["steady_samples"] = steady.samples;
  j["transient_strain"] = spec.transient_strain;
  j["slip"] = sim.slip();
  j["strain"] = std::abs(sim.slip()) / state.H0;
  j["prepared_settled"] = state.settled;
  j["seed"] = sc.seed;
  j["threads"] = info.value("threads", 1);
  j["resumes"] = state.resumes;
  j["neighbour_rebuilds"] = sim.neighbour_rebuilds();
  j["snapshots"] = state.snapshots;
  j["scene_file"] = info.value("scene_file", "");
  j["overrides"] = info.value("overrides", nlohmann::json::array());
  j["parameters"] = cfg.used();
  j["resolved"] = io::spec_json(spec);
  io::atomic_write(dir / "summary.json", j.dump(2) + "\n");
}

// The shear of a prepared (or resumed) layer in DIR, then summary.json and the one-line result.
void shear(const fs::path& dir, const io::DemRunSpec& spec, const io::Config& cfg, const nlohmann::json& info,
           std::int64_t checkpoint_every, dem::Simulation& sim, experiments::ShearRunState& state, bool resumed) {
  const experiments::ShearRunOptions options = run_options(spec, checkpoint_every);
  std::ofstream series, profile;
  const fs::path series_path = dir / "series.csv", profile_path = dir / "profile.csv";
  if (spec.series) series = open_appended(series_path, resumed ? &state.series : nullptr);
  if (options.profile_every > 0) profile = open_appended(profile_path, resumed ? &state.profile : nullptr);
  if (options.snapshot_every > 0) fs::create_directories(dir / "snapshots");
  Progress progress;
  experiments::ShearRunSinks sinks;
  sinks.series = &series;
  sinks.profile = &profile;
  sinks.snapshot = [&](const experiments::Snapshot& snap, std::int64_t index) {
    const bool xyz = spec.snapshot_format == "xyz";
    char name[48];
    std::snprintf(name, sizeof name, "snap_%06lld.%s", static_cast<long long>(index), xyz ? "xyz" : "vtk");
    std::ostringstream os;
    if (xyz) experiments::write_xyz(os, snap); else experiments::write_vtk(os, snap);
    io::atomic_write(dir / "snapshots" / name, os.str());
  };
  sinks.checkpoint = [&](const std::string& bytes) {
    if (spec.series) sync_file(series_path);
    if (options.profile_every > 0) sync_file(profile_path);
    io::atomic_write(dir / "checkpoint.bin", bytes);
  };
  if (progress.enabled())
    sinks.progress = [&](const dem::Simulation& s, std::int64_t step, const experiments::ShearRunState& st) {
      progress.shear(s, step, st);
    };
  try {
    experiments::run_shear(sim, state, options, sinks);
  } catch (const experiments::ShearFailure& e) {
    progress.finish();
    throw RunFailure(std::string("DEM run blew up ") + e.what() + ". Outputs so far are in '" + dir.string() +
                     "' (no summary.json: the run is not complete)");
  }
  progress.finish();
  if (spec.series) sync_file(series_path);
  if (options.profile_every > 0) sync_file(profile_path);
  const experiments::SteadyShear steady = experiments::steady_result(state, options, spec.scene);
  if (steady.mu.n == 0)
    std::cerr << "gouge dem run: warning: no sample reached run.transient_strain = " << spec.transient_strain
              << " (final strain " << std::abs(sim.slip()) / state.H0
              << "); the steady-state averages in summary.json are null\n";
  write_summary(dir, spec, cfg, info, sim, state, steady);
  std::error_code ec;
  fs::remove(dir / "checkpoint.bin", ec);            // the run is complete; summary.json says so
  fs::remove(dir / ".checkpoint.bin.partial", ec);  // left by a kill during a checkpoint write
  auto g4 = [](double v) {  // four significant digits: a line to read (summary.json has every digit)
    char b[32];
    std::snprintf(b, sizeof b, "%.4g", v);
    return std::string(b);
  };
  std::cout << "gouge dem run: " << sim.grains() << " grains, " << state.total_shear_steps << " shear steps to strain "
            << g4(std::abs(sim.slip()) / state.H0) << ": mu = " << g4(steady.mu.mean) << " +- " << g4(steady.mu.std)
            << ", H = " << g4(steady.H.mean) << ", I = " << g4(steady.inertial_number) << " (" << steady.samples
            << " steady samples) -> " << (dir / "summary.json").string() << "\n";
}

// Fresh start: prepare (compress to P), then shear.
void start(const fs::path& dir, const io::DemRunSpec& spec, const io::Config& cfg, const nlohmann::json& info,
           std::int64_t checkpoint_every, dem::Simulation sim) {
  Progress note;
  if (note.enabled())
    std::cerr << "gouge dem run: preparing " << sim.grains() << " grains (compressing to P = " << spec.scene.P
              << ")...\n";
  const auto t0 = std::chrono::steady_clock::now();
  experiments::Preparation prep;
  try {
    prep = experiments::prepare(sim, [&](const experiments::PrepareStatus& s) { note.prepare(s); });
  } catch (const dem::PhysicsFailure& e) {
    note.finish();
    throw RunFailure(std::string("DEM run blew up during preparation: ") + e.what());
  }
  note.finish();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!prep.settled)
    std::cerr << "gouge dem run: warning: preparation did not meet the settle criteria within preparation.max_time = "
              << spec.scene.prepare_max_time << "; shearing anyway (summary.json records prepared_settled = false)\n";
  experiments::ShearRunState state =
      experiments::start_state(sim, prep, seconds, io::shear_steps(spec, sim.thickness()));
  shear(dir, spec, cfg, info, checkpoint_every, sim, state, false);
}

dem::Simulation build(const io::DemRunSpec& spec) {
  try {
    return dem::Simulation(spec.scene);
  } catch (const dem::InvalidParameter& e) {
    throw InputError(std::string("the scene cannot be built: ") + e.what());
  }
}

}  // namespace

int select_dem_threads(std::optional<int> requested) {
  int threads = 1;
  if (requested) threads = *requested;
  else if (const char* env = std::getenv("OMP_NUM_THREADS"); env != nullptr && *env != '\0') threads = omp_get_max_threads();
  omp_set_num_threads(threads);
  return threads;
}

namespace {

void set_threads(int threads) {
  select_dem_threads(threads > 0 ? std::optional<int>(threads) : std::nullopt);
}

void run_fresh(const DemRunOptions& o) {
  std::optional<fs::path> file;
  if (!o.scene.empty()) file = o.scene;
  io::Config cfg = io::Config::load(file, o.overrides);
  io::DemRunSpec spec = io::read_dem_scene(cfg, true, o.overrides);
  const fs::path dir = o.out;
  if (fs::exists(dir / "run.json") && !o.overwrite)
    throw InputError("output directory '" + dir.string() +
                     "' already holds a dem run: continue it with --resume, pass --overwrite, or choose another --out");
  if (fs::exists(dir) && !fs::is_directory(dir))
    throw InputError("--out '" + dir.string() + "' exists and is not a directory");
  set_threads(o.threads.value_or(0));
  dem::Simulation sim = build(spec);  // grain insertion can still refuse the scene: before any output

  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError("cannot create output directory '" + dir.string() + "': " + ec.message());
  for (const char* stale : {"summary.json", "checkpoint.bin", "series.csv", "profile.csv"}) fs::remove(dir / stale, ec);
  fs::remove_all(dir / "snapshots", ec);

  nlohmann::json info;
  info["scene_file"] = o.scene;
  info["overrides"] = o.overrides;
  info["threads"] = omp_get_max_threads();
  info["checkpoint_every"] = o.checkpoint_every.value_or(0);
  info["gouge_version"] = gouge::version;
  info["git_revision"] = gouge::git_revision;
  info["has_scene_text"] = file.has_value();
  try {
    if (file) io::atomic_write(dir / "scene.toml", read_text(*file));
    io::atomic_write(dir / "run.json", info.dump(2) + "\n");
  } catch (const std::filesystem::filesystem_error& e) {
    throw InputError("cannot write into output directory '" + dir.string() + "': " + e.what());
  }
  start(dir, spec, cfg, info, o.checkpoint_every.value_or(0), std::move(sim));
}

void run_resume(const DemRunOptions& o) {
  if (!o.scene.empty() || !o.overrides.empty())
    throw InputError("--resume DIR takes the scene and overrides saved in DIR; do not give SCENE.toml or --set");
  const fs::path dir = o.resume;
  if (!fs::exists(dir / "run.json"))
    throw InputError("--resume '" + dir.string() + "': no run.json there, so it is not a gouge dem run directory");
  if (fs::exists(dir / "summary.json"))
    throw InputError("--resume '" + dir.string() + "': the run is already complete (summary.json exists)");
  nlohmann::json info;
  try {
    info = nlohmann::json::parse(read_text(dir / "run.json"));
  } catch (const nlohmann::json::exception& e) {
    throw InputError("--resume '" + dir.string() + "': run.json is not valid JSON: " + e.what());
  }
  std::optional<fs::path> file;
  if (info.value("has_scene_text", false)) file = dir / "scene.toml";
  const auto overrides = info.value("overrides", std::vector<std::string>{});
  io::Config cfg = io::Config::load(file, overrides);
  io::DemRunSpec spec = io::read_dem_scene(cfg, true, overrides);
  const int threads = o.threads.value_or(info.value("threads", 0));
  set_threads(threads);
  info["threads"] = omp_get_max_threads();
  const std::int64_t every = o.checkpoint_every.value_or(info.value("checkpoint_every", std::int64_t{0}));
  if (!fs::exists(dir / "checkpoint.bin")) {
    // Killed before the first checkpoint: start again from the beginning in the same directory.
    std::cerr << "gouge dem run: no checkpoint in '" << dir.string() << "'; restarting the run from the beginning\n";
    start(dir, spec, cfg, info, every, build(spec));
    return;
  }
  const fs::path ck_file = dir / "checkpoint.bin";
  std::istringstream in(read_text(ck_file), std::ios::binary);
  std::optional<experiments::ShearCheckpoint> ck;
  try {
    ck.emplace(experiments::read_checkpoint(in));
  } catch (const dem::CheckpointError& e) {
    throw InputError("--resume refused: '" + ck_file.string() + "' cannot be used: " + e.what());
  }
  if (io::scene_json(ck->sim.scene()) != io::scene_json(spec.scene))
    throw InputError("--resume '" + dir.string() + "': the scene in scene.toml + run.json differs from the checkpoint's "
                     "(edited since the run started?); restore it or start a new run");
  ++ck->state.resumes;
  shear(dir, spec, cfg, info, every, ck->sim, ck->state, true);
}

}  // namespace

void add_dem_command(CLI::App& app) {
  auto* dem = app.add_subcommand("dem", "DEM of a sheared granular layer under constant pressure (Hatano 2009)");
  dem->require_subcommand(1);
  auto opts = std::make_shared<DemRunOptions>();
  auto* run = dem->add_subcommand(
      "run",
      "Prepare a layer (compress to P), shear it at V, write series.csv, summary.json and the outputs the scene asks "
      "for. The presence of DIR/summary.json means the run is complete.");
  add_scene_options(*run, opts->scene, opts->overrides, "scene file (TOML); see the keys below");
  run->add_option("--out", opts->out, "output directory")->capture_default_str();
  run->add_option("--threads", opts->threads, "OpenMP threads (default: OMP_NUM_THREADS, else 1; see docs/bench-dem.md)")
      ->transform(thread_count());
  run->add_option("--checkpoint-every", opts->checkpoint_every,
                  "write DIR/checkpoint.bin atomically every N shear steps (and after the preparation)")
      ->check(at_least(1));
  run->add_option("--resume", opts->resume,
                  "continue the unfinished run in DIR from its last checkpoint (same scene, same thread count "
                  "unless --threads); the series equals an uninterrupted run's");
  run->add_flag("--overwrite", opts->overwrite, "start afresh in a --out that already holds a run");
  run->footer(io::dem_keys_help());
  run->callback([opts] {
    with_errors("dem run", [&] {
      if (!opts->resume.empty())
        run_resume(*opts);
      else
        run_fresh(*opts);
    });
  });
}

}  // namespace gouge::cli
