// SPDX-License-Identifier: MIT
// `gouge dem run`: scene -> prepare -> shear with observers -> series/profile/snapshots/summary;
// atomic checkpoints and --resume that reproduces the uninterrupted series byte for byte.
#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <numeric>
#include <cstdlib>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <gouge/dem/errors.hpp>
#include <gouge/dem/simulation.hpp>
#include <gouge/experiments/observers.hpp>
#include <gouge/experiments/steady_shear.hpp>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "config.hpp"
#include "dem_output.hpp"
#include "dem_scene.hpp"
#include "errors.hpp"
#include "gouge_version.hpp"
#include "output.hpp"

namespace gouge::cli {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr char checkpoint_magic[] = "GOUGE-DEM-RUN-CKPT-1\n";

struct DemRunOptions {
  std::string scene;
  std::vector<std::string> overrides;
  std::string out = "out/dem";
  std::optional<int> threads;
  std::optional<std::int64_t> checkpoint_every;
  std::string resume;
  bool overwrite = false;
};

// What the command line needs, besides the engine, to continue a run: saved in every checkpoint.
struct RunState {
  std::int64_t shear_start_step = 0;  // engine step count at the start of shear
  std::int64_t total_shear_steps = 0;
  std::int64_t done = -1;             // last shear step whose outputs are written (-1: none yet)
  double H0 = 0.0;                    // thickness at the start of shear
  std::uint64_t series_bytes = 0, profile_bytes = 0;
  std::int64_t snapshots = 0;
  experiments::SteadyShearAverage::State steady;  // mu, H, contacts per grain after the transient
  double wall_seconds = 0.0;          // of the sessions before this one, up to their last checkpoint
  double prepare_seconds = 0.0;
  std::int64_t prepare_steps = 0;
  bool settled = false;
  std::int64_t resumes = 0;

  [[nodiscard]] nlohmann::json to_json() const {
    return {{"shear_start_step", shear_start_step}, {"total_shear_steps", total_shear_steps},
            {"done", done},                         {"H0", H0},
            {"series_bytes", series_bytes},         {"profile_bytes", profile_bytes},
            {"snapshots", snapshots},               {"mu", cli::to_json(steady.mu)},
            {"H", cli::to_json(steady.H)},          {"contacts", cli::to_json(steady.contacts_per_particle)},
            {"wall_seconds", wall_seconds},         {"prepare_seconds", prepare_seconds},
            {"prepare_steps", prepare_steps},       {"settled", settled},
            {"resumes", resumes}};
  }
  static RunState from_json(const nlohmann::json& j) {
    RunState s;
    s.shear_start_step = j.at("shear_start_step").get<std::int64_t>();
    s.total_shear_steps = j.at("total_shear_steps").get<std::int64_t>();
    s.done = j.at("done").get<std::int64_t>();
    s.H0 = j.at("H0").get<double>();
    s.series_bytes = j.at("series_bytes").get<std::uint64_t>();
    s.profile_bytes = j.at("profile_bytes").get<std::uint64_t>();
    s.snapshots = j.at("snapshots").get<std::int64_t>();
    s.steady.mu = running_mean_from_json(j.at("mu"));
    s.steady.H = running_mean_from_json(j.at("H"));
    s.steady.contacts_per_particle = running_mean_from_json(j.at("contacts"));
    s.wall_seconds = j.at("wall_seconds").get<double>();
    s.prepare_seconds = j.at("prepare_seconds").get<double>();
    s.prepare_steps = j.at("prepare_steps").get<std::int64_t>();
    s.settled = j.at("settled").get<bool>();
    s.resumes = j.at("resumes").get<std::int64_t>();
    return s;
  }
};

// One checkpoint file: magic, JSON length (decimal line), JSON run state, engine checkpoint.
void save_checkpoint(const fs::path& path, const RunState& state, const dem::Simulation& sim) {
  std::ostringstream os(std::ios::binary);
  const std::string json = state.to_json().dump();
  os << checkpoint_magic << json.size() << '\n' << json;
  sim.save(os);
  atomic_write(path, os.str());
}

std::pair<RunState, dem::Simulation> load_checkpoint(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot read checkpoint '" + path.string() + "'");
  const std::size_t magic_len = std::strlen(checkpoint_magic);
  std::string magic(magic_len, '\0');
  in.read(magic.data(), static_cast<std::streamsize>(magic_len));
  if (!in || magic != checkpoint_magic)
    throw InputError("'" + path.string() + "' is not a gouge dem run checkpoint (bad magic)");
  std::size_t len = 0;
  in >> len;
  in.get();
  if (!in || len > (1u << 24)) throw InputError("checkpoint '" + path.string() + "' is corrupt (state length)");
  std::string json(len, '\0');
  in.read(json.data(), static_cast<std::streamsize>(len));
  try {
    RunState state = RunState::from_json(nlohmann::json::parse(json));
    dem::Simulation sim = dem::Simulation::load(in);
    return {std::move(state), std::move(sim)};
  } catch (const dem::CheckpointError& e) {
    throw InputError("checkpoint '" + path.string() + "' cannot be loaded: " + e.what());
  } catch (const nlohmann::json::exception& e) {
    throw InputError("checkpoint '" + path.string() + "' is corrupt (state): " + e.what());
  }
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

// A run in one output directory: files, observers, state; the shear loop.
class DemRun {
 public:
  DemRun(fs::path dir, DemRunSpec spec, Config cfg, nlohmann::json run_info, std::int64_t checkpoint_every)
      : dir_(std::move(dir)), spec_(std::move(spec)), cfg_(std::move(cfg)), info_(std::move(run_info)),
        checkpoint_every_(checkpoint_every), session_start_(Clock::now()) {}

  // Fresh start: prepare (compress to P), then open the outputs.
  void start(dem::Simulation sim) {
    Progress note(0, 0);
    if (note.enabled())
      std::cerr << "gouge dem run: preparing " << sim.grains() << " grains (compressing to P = " << spec_.scene.P
                << ")...\n";
    const auto t0 = Clock::now();
    try {
      state_.settled = sim.prepare();
    } catch (const dem::PhysicsFailure& e) {
      throw RunFailure(std::string("DEM run blew up during preparation: ") + e.what());
    }
    state_.prepare_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    if (!state_.settled)
      std::cerr << "gouge dem run: warning: preparation did not meet the settle criteria within preparation.max_time = "
                << spec_.scene.prepare_max_time << "; shearing anyway (summary.json records prepared_settled = false)\n";
    state_.prepare_steps = sim.steps();
    state_.shear_start_step = sim.steps();
    state_.H0 = sim.thickness();
    state_.total_shear_steps = shear_steps(spec_, state_.H0);
    open_outputs(true);
    shear(std::move(sim));
  }

  // Continue from a checkpoint.
  void resume(RunState state, dem::Simulation sim) {
    state_ = std::move(state);
    ++state_.resumes;
    open_outputs(false);
    shear(std::move(sim));
  }

 private:
  void open_outputs(bool fresh) {
    steady_.emplace(spec_.transient_strain, state_.H0, state_.steady);
    if (spec_.series) {
      series_ = AppendFile(dir_ / "series.csv", fresh ? 0 : state_.series_bytes);
      if (fresh) series_.write(series_header());
    }
    if (spec_.profile) {
      profile_ = AppendFile(dir_ / "profile.csv", fresh ? 0 : state_.profile_bytes);
      if (fresh) profile_.write(profile_header());
    }
    if (spec_.snapshots) fs::create_directories(dir_ / "snapshots");
  }

  [[nodiscard]] double strain(const dem::Simulation& sim) const { return std::abs(sim.slip()) / state_.H0; }

  // Outputs due at shear step s (already taken).
  void observe(const dem::Simulation& sim, std::int64_t s) {
    const std::int64_t N = state_.total_shear_steps;
    const double t = static_cast<double>(s) * spec_.scene.dt;
    if (s % spec_.sample_every == 0 || s == N) {
      if (spec_.series) series_.write(series_row(sim, t, s, state_.H0));
      (*steady_)(sim);
    }
    if (spec_.profile && s % spec_.profile_every == 0)
      profile_.write(profile_rows(experiments::velocity_profile(sim, static_cast<int>(spec_.profile_bins)), t, sim.slip()));
    if (spec_.snapshots && s % spec_.snapshot_every == 0) {
      char name[48];
      const bool xyz = spec_.snapshot_format == "xyz";
      std::snprintf(name, sizeof name, "snap_%06lld.%s", static_cast<long long>(state_.snapshots), xyz ? "xyz" : "vtk");
      const experiments::Snapshot snap = experiments::snapshot(sim, spec_.snapshot_walls, t);
      if (xyz)
        write_xyz_snapshot(dir_ / "snapshots" / name, snap);
      else
        write_vtk_snapshot(dir_ / "snapshots" / name, snap);
      ++state_.snapshots;
    }
    state_.done = s;
  }

  void checkpoint(const dem::Simulation& sim) {
    if (series_.is_open()) series_.sync();
    if (profile_.is_open()) profile_.sync();
    RunState saved = state_;
    saved.steady = steady_->state();
    saved.series_bytes = series_.is_open() ? series_.bytes() : 0;
    saved.profile_bytes = profile_.is_open() ? profile_.bytes() : 0;
    saved.wall_seconds = state_.wall_seconds + std::chrono::duration<double>(Clock::now() - session_start_).count();
    save_checkpoint(dir_ / "checkpoint.bin", saved, sim);
  }

  void shear(dem::Simulation sim) {
    const std::int64_t N = state_.total_shear_steps;
    Progress progress(N, state_.done < 0 ? 0 : state_.done);
    auto next_multiple = [](std::int64_t s, std::int64_t every) { return (s / every + 1) * every; };
    try {
      if (state_.done < 0) {
        observe(sim, 0);
        if (checkpoint_every_ > 0) checkpoint(sim);
      }
      // Shear step `next` done: the outputs due there, the checkpoint, the progress line.
      auto reached = [&](const dem::Simulation& s, std::int64_t next) {
        const bool due = next % spec_.sample_every == 0 || next == N ||
                         (spec_.profile && next % spec_.profile_every == 0) ||
                         (spec_.snapshots && next % spec_.snapshot_every == 0);
        if (due) observe(s, next);
        state_.done = next;
        if (checkpoint_every_ > 0 && next % checkpoint_every_ == 0 && next < N) checkpoint(s);
        progress.update(s, next, state_.H0);
      };
      // Every interval at which something may be due divides `every`; the progress line comes every 200 steps at
      // most. Stepping in pieces does not change the trajectory.
      std::int64_t every = spec_.sample_every;
      if (spec_.profile) every = std::gcd(every, spec_.profile_every);
      if (spec_.snapshots) every = std::gcd(every, spec_.snapshot_every);
      if (checkpoint_every_ > 0) every = std::gcd(every, checkpoint_every_);
      if (progress.enabled()) every = std::gcd(every, std::int64_t{200});
      if (state_.done % every != 0 && state_.done < N) {  // a resumed run saved at another interval
        const std::int64_t next = std::min(N, next_multiple(state_.done, every));
        sim.step(next - state_.done);
        reached(sim, next);
      }
      // The rest in one call, whose threads stay together: `reached` runs between two of its steps.
      if (state_.done < N)
        sim.run(N - state_.done, [&](const dem::Simulation& s) { reached(s, s.steps() - state_.shear_start_step); },
                every);
    } catch (const dem::PhysicsFailure& e) {
      progress.finish();
      if (series_.is_open()) series_.flush();
      if (profile_.is_open()) profile_.flush();
      std::ostringstream os;
      os << "DEM run blew up during shear (shear step " << sim.steps() - state_.shear_start_step << " of " << N
         << ", slip " << sim.slip() << "): " << e.what() << ". Outputs so far are in '" << dir_.string()
         << "' (no summary.json: the run is not complete)";
      throw RunFailure(os.str());
    }
    progress.update(sim, N, state_.H0, true);
    progress.finish();
    if (series_.is_open()) series_.sync();
    if (profile_.is_open()) profile_.sync();
    state_.steady = steady_->state();
    if (state_.steady.mu.n == 0)
      std::cerr << "gouge dem run: warning: no sample reached run.transient_strain = " << spec_.transient_strain
                << " (final strain " << strain(sim) << "); the steady-state averages in summary.json are null\n";
    write_summary(sim);
    std::error_code ec;
    fs::remove(dir_ / "checkpoint.bin", ec);  // the run is complete; summary.json says so
    fs::remove(dir_ / ".checkpoint.bin.partial", ec);  // left by a kill during a checkpoint write
  }

  void write_summary(const dem::Simulation& sim) {
    const dem::Scene& sc = spec_.scene;
    const double wall = state_.wall_seconds + std::chrono::duration<double>(Clock::now() - session_start_).count();
    const auto steps = sim.steps();
    const double grains = static_cast<double>(sim.grains());
    const double all = grains + static_cast<double>(sim.wall_grains());
    const experiments::SteadyShear steady = steady_->result({sc.V, sc.P, sc.m});
    auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
    nlohmann::json j;
    j["complete"] = true;
    j["gouge_version"] = gouge::version;
    j["git_revision"] = gouge::git_revision;
    j["particles"] = sim.grains();
    j["wall_particles"] = sim.wall_grains();
    j["steps"] = steps;
    j["prepare_steps"] = state_.prepare_steps;
    j["shear_steps"] = steps - state_.shear_start_step;
    j["dt"] = sc.dt;
    j["wall_seconds"] = wall;
    j["prepare_seconds"] = state_.prepare_seconds;
    j["particle_steps_per_second"] = num(grains * static_cast<double>(steps) / wall);
    j["particle_steps_per_second_with_walls"] = num(all * static_cast<double>(steps) / wall);
    const double shear_wall = wall - state_.prepare_seconds;
    j["shear_seconds"] = shear_wall;
    j["shear_particle_steps_per_second"] =
        num(grains * static_cast<double>(steps - state_.shear_start_step) / shear_wall);
    j["contacts_per_particle"] = num(steady.contacts_per_particle.mean);
    j["mu_mean"] = num(steady.mu.mean);
    j["mu_std"] = num(steady.mu.std);
    j["H_mean"] = num(steady.H.mean);
    j["H_std"] = num(steady.H.std);
    j["H0"] = state_.H0;
    // I = V/H sqrt(m/(P d)) with d = 1 (Hatano 2009; GDR MiDi 2004), from the steady-state mean thickness.
    j["inertial_number"] = num(steady.inertial_number);
    j["steady_samples"] = steady.samples;
    j["transient_strain"] = spec_.transient_strain;
    j["slip"] = sim.slip();
    j["strain"] = std::abs(sim.slip()) / state_.H0;
    j["prepared_settled"] = state_.settled;
    j["seed"] = sc.seed;
    j["threads"] = info_.value("threads", 1);
    j["resumes"] = state_.resumes;
    j["neighbour_rebuilds"] = sim.neighbour_rebuilds();
    j["snapshots"] = state_.snapshots;
    j["scene_file"] = info_.value("scene_file", "");
    j["overrides"] = info_.value("overrides", nlohmann::json::array());
    j["parameters"] = cfg_.used();
    j["resolved"] = spec_json(spec_);
    atomic_write(dir_ / "summary.json", j.dump(2) + "\n");
    auto shown = [&](const char* k) { return j[k].is_number() ? shortest(j[k].get<double>()) : std::string("n/a"); };
    std::cout << "dem run: mu_mean = " << shown("mu_mean") << ", H_mean = " << shown("H_mean") << ", strain "
              << shown("strain") << " -> " << dir_.string() << "\n";
  }

  fs::path dir_;
  DemRunSpec spec_;
  Config cfg_;
  nlohmann::json info_;
  std::int64_t checkpoint_every_;
  Clock::time_point session_start_;
  RunState state_;
  AppendFile series_, profile_;
  std::optional<experiments::SteadyShearAverage> steady_;  // from state_.steady once H0 is known
};

dem::Simulation build(const DemRunSpec& spec) {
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
  Config cfg = Config::load(file, o.overrides);
  DemRunSpec spec = read_dem_scene(cfg, true, o.overrides);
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
    if (file) atomic_write(dir / "scene.toml", read_text(*file));
    atomic_write(dir / "run.json", info.dump(2) + "\n");
  } catch (const std::filesystem::filesystem_error& e) {
    throw InputError("cannot write into output directory '" + dir.string() + "': " + e.what());
  }
  DemRun run(dir, std::move(spec), std::move(cfg), info, o.checkpoint_every.value_or(0));
  run.start(std::move(sim));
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
  Config cfg = Config::load(file, overrides);
  DemRunSpec spec = read_dem_scene(cfg, true, overrides);
  const int threads = o.threads.value_or(info.value("threads", 0));
  set_threads(threads);
  info["threads"] = omp_get_max_threads();
  const std::int64_t every = o.checkpoint_every.value_or(info.value("checkpoint_every", std::int64_t{0}));
  if (!fs::exists(dir / "checkpoint.bin")) {
    // Killed before the first checkpoint: start again from the beginning in the same directory.
    std::cerr << "gouge dem run: no checkpoint in '" << dir.string() << "'; restarting the run from the beginning\n";
    dem::Simulation sim = build(spec);
    DemRun run(dir, std::move(spec), std::move(cfg), info, every);
    run.start(std::move(sim));
    return;
  }
  auto [state, sim] = load_checkpoint(dir / "checkpoint.bin");
  if (scene_json(sim.scene()) != scene_json(spec.scene))
    throw InputError("--resume '" + dir.string() + "': the scene in scene.toml + run.json differs from the checkpoint's "
                     "(edited since the run started?); restore it or start a new run");
  DemRun run(dir, std::move(spec), std::move(cfg), info, every);
  run.resume(std::move(state), std::move(sim));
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
  run->footer(dem_keys_help());
  run->callback([opts] {
    with_dem_errors("dem run", [&] {
      if (!opts->resume.empty())
        run_resume(*opts);
      else
        run_fresh(*opts);
    });
  });
}

}  // namespace gouge::cli
