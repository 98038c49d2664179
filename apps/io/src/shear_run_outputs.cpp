// SPDX-License-Identifier: MIT
// The run directory of `gouge dem run` (shear_run_outputs.hpp).
#include "gouge/io/shear_run_outputs.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "gouge/dem/errors.hpp"
#include "gouge/experiments/shear_output.hpp"
#include "gouge/io/errors.hpp"
#include "gouge/io/output.hpp"
#include "gouge_version.hpp"

namespace gouge::io {

namespace fs = std::filesystem;
using nlohmann::json;

experiments::ShearRunOptions shear_run_options(const DemRunSpec& spec, std::int64_t checkpoint_every) {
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

json shear_run_info(const std::string& scene, const std::vector<std::string>& overrides, int threads,
                    std::int64_t checkpoint_every, bool has_scene_text) {
  return {{"scene_file", scene},
          {"overrides", overrides},
          {"threads", threads},
          {"checkpoint_every", checkpoint_every},
          {"gouge_version", gouge::version},
          {"git_revision", gouge::git_revision},
          {"has_scene_text", has_scene_text}};
}

void check_shear_out(const fs::path& dir, bool overwrite) {
  if (fs::exists(dir / "run.json") && !overwrite)
    throw InputError("output directory '" + dir.string() +
                     "' already holds a dem run: continue it with --resume, pass --overwrite, or choose another --out");
  if (fs::exists(dir) && !fs::is_directory(dir))
    throw InputError("--out '" + dir.string() + "' exists and is not a directory");
}

void start_shear_dir(const fs::path& dir, const std::optional<fs::path>& scene_file, const json& info) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError("cannot create output directory '" + dir.string() + "': " + ec.message());
  for (const char* stale : {"summary.json", "checkpoint.bin", "series.csv", "profile.csv"}) fs::remove(dir / stale, ec);
  fs::remove_all(dir / "snapshots", ec);
  try {
    if (scene_file) atomic_write(dir / "scene.toml", read_file(*scene_file));
    atomic_write(dir / "run.json", info.dump(2) + "\n");
  } catch (const fs::filesystem_error& e) {
    throw InputError("cannot write into output directory '" + dir.string() + "': " + e.what());
  }
}

ShearRunRequest read_shear_request(const fs::path& dir) {
  const std::string where = "--resume '" + dir.string() + "': ";
  if (!fs::exists(dir / "run.json")) throw InputError(where + "no run.json there, so it is not a gouge dem run directory");
  if (fs::exists(dir / "summary.json")) throw InputError(where + "the run is already complete (summary.json exists)");
  ShearRunRequest r;
  try {
    r.info = json::parse(read_file(dir / "run.json"));
  } catch (const json::exception& e) {
    throw InputError(where + "run.json is not valid JSON: " + e.what());
  }
  if (r.info.value("has_scene_text", false)) r.scene_file = dir / "scene.toml";
  r.overrides = r.info.value("overrides", std::vector<std::string>{});
  return r;
}

ShearRunDir open_shear_run(const std::string& scene, const std::vector<std::string>& overrides, const std::string& out,
                           const std::string& resume, bool overwrite) {
  ShearRunDir r;
  r.resume = !resume.empty();
  if (r.resume && (!scene.empty() || !overrides.empty()))
    throw InputError("--resume DIR takes the scene and overrides saved in DIR; do not give SCENE.toml or --set");
  r.dir = r.resume ? resume : out;
  r.request = {json::object(), std::nullopt, overrides};
  if (r.resume)
    r.request = read_shear_request(r.dir);
  else if (!scene.empty())
    r.request.scene_file = scene;
  r.cfg = Config::load(r.request.scene_file, r.request.overrides);
  r.spec = read_dem_scene(r.cfg, true, r.request.overrides);
  if (!r.resume) check_shear_out(r.dir, overwrite);
  return r;
}

std::optional<experiments::ShearCheckpoint> read_shear_checkpoint(const fs::path& dir, const dem::Scene& scene) {
  const fs::path file = dir / "checkpoint.bin";
  if (!fs::exists(file)) return std::nullopt;
  std::istringstream in(read_file(file), std::ios::binary);
  std::optional<experiments::ShearCheckpoint> ck;
  try {
    ck.emplace(experiments::read_checkpoint(in));
  } catch (const dem::CheckpointError& e) {
    throw InputError("--resume refused: '" + file.string() + "' cannot be used: " + e.what());
  }
  if (scene_json(ck->sim.scene()) != scene_json(scene))
    throw InputError("--resume '" + dir.string() +
                     "': the scene in scene.toml + run.json differs from the checkpoint's "
                     "(edited since the run started?); restore it or start a new run");
  return ck;
}

void finish_shear_dir(const fs::path& dir) {
  std::error_code ec;
  fs::remove(dir / "checkpoint.bin", ec);
  fs::remove(dir / ".checkpoint.bin.partial", ec);  // left by a kill during a checkpoint write
}

void write_snapshot(const fs::path& dir, const DemRunSpec& spec, const experiments::Snapshot& snap, std::int64_t index) {
  const bool xyz = spec.snapshot_format == "xyz";
  char name[48];
  std::snprintf(name, sizeof name, "snap_%06lld.%s", static_cast<long long>(index), xyz ? "xyz" : "vtk");
  std::ostringstream os;
  if (xyz)
    experiments::write_xyz(os, snap);
  else
    experiments::write_vtk(os, snap);
  atomic_write(dir / "snapshots" / name, os.str());
}

json shear_summary_json(const DemRunSpec& spec, const Config& cfg, const json& info, const dem::Simulation& sim,
                        const experiments::ShearRunState& state, const experiments::SteadyShear& steady) {
  const double wall = state.wall_seconds, shear_wall = wall - state.prepare_seconds;
  const auto steps = sim.steps(), shear_steps = steps - state.shear_start_step;
  const double grains = static_cast<double>(sim.grains());
  const double all = grains + static_cast<double>(sim.wall_grains());
  auto num = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
  return {{"complete", true},
          {"gouge_version", gouge::version},
          {"git_revision", gouge::git_revision},
          {"particles", sim.grains()},
          {"wall_particles", sim.wall_grains()},
          {"steps", steps},
          {"prepare_steps", state.prepare_steps},
          {"shear_steps", shear_steps},
          {"dt", spec.scene.dt},
          {"wall_seconds", wall},
          {"prepare_seconds", state.prepare_seconds},
          {"particle_steps_per_second", num(grains * static_cast<double>(steps) / wall)},
          {"particle_steps_per_second_with_walls", num(all * static_cast<double>(steps) / wall)},
          {"shear_seconds", shear_wall},
          {"shear_particle_steps_per_second", num(grains * static_cast<double>(shear_steps) / shear_wall)},
          {"contacts_per_particle", num(steady.contacts_per_particle.mean)},
          {"mu_mean", num(steady.mu.mean)},
          {"mu_std", num(steady.mu.std)},
          {"H_mean", num(steady.H.mean)},
          {"H_std", num(steady.H.std)},
          {"H0", state.H0},
          // I = V/H sqrt(m/(P d)) with d = 1 (Hatano 2009; GDR MiDi 2004), from the steady-state mean thickness.
          {"inertial_number", num(steady.inertial_number)},
          {"steady_samples", steady.samples},
          {"transient_strain", spec.transient_strain},
          {"slip", sim.slip()},
          {"strain", std::abs(sim.slip()) / state.H0},
          {"prepared_settled", state.settled},
          {"seed", spec.scene.seed},
          {"threads", info.value("threads", 1)},
          {"resumes", state.resumes},
          {"neighbour_rebuilds", sim.neighbour_rebuilds()},
          {"snapshots", state.snapshots},
          {"scene_file", info.value("scene_file", "")},
          {"overrides", info.value("overrides", json::array())},
          {"parameters", cfg.used()},
          {"resolved", spec_json(spec)}};
}

}  // namespace gouge::io
