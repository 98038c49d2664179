// SPDX-License-Identifier: MIT
// `gouge dem export-lammps` / `gouge dem import-lammps`: hand a scene to LAMMPS (MPI domain decomposition,
// for layers too large for one machine) and read its output back into gouge's series.csv + summary.json, or
// for a velocity step into gouge dem step's records.json. The deck, the data file, the readers and the
// import are gouge::lammps (dem/lammps); here: the scene's keys, the messages, the files and export.json.
//
// Export: gouge prepares the scene itself (experiments::prepare, the same insertion, walls and compression
// as `gouge dem run`) and writes the prepared packing as a LAMMPS data file, so both engines shear the
// same initial state and H means the same thing.
#include <omp.h>

#include <algorithm>
#include <cmath>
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
#include <gouge/experiments/step_schedule.hpp>
#include <gouge/dem/steps.hpp>
#include <gouge/experiments/velocity_step.hpp>
#include <gouge/lammps/lammps.hpp>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include <gouge/io/config.hpp>
#include "dem_output.hpp"
#include <gouge/io/dem_scene.hpp>
#include "errors.hpp"
#include "gouge_version.hpp"
#include <gouge/io/output.hpp>
#include <gouge/io/step_records.hpp>

namespace gouge::cli {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* deck_name = lammps::deck_file_name;
constexpr const char* data_name = lammps::data_file_name;
constexpr const char* lammps_series_name = lammps::series_file_name;
constexpr const char* export_name = "export.json";

struct ExportOptions {
  std::string scene;
  std::vector<std::string> overrides;
  std::string out;
  std::optional<int> threads;
  int np = 1;
  bool overwrite = false;
};

struct ImportOptions {
  std::string dir;
  std::string out;
};

std::string num(double v) { return fmt(v); }

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

// ----------------------------------------------------------------------------------------- export ----
lammps::DeckOrigin deck_origin() {
  return {std::string("`gouge dem export-lammps` (gouge ") + gouge::version + ", git " + gouge::git_revision + ")",
          "`gouge dem import-lammps DIR`"};
}

// What to run after LAMMPS: the import, and for a velocity step the refit that averages and fits.
std::string then_text(const json& e, const std::string& dir) {
  if (e.value("kind", "shear") == "velocity-step")
    return "gouge dem import-lammps " + dir + " && gouge dem step --refit " + dir + "   # records.json -> step.csv, fit.json";
  return "gouge dem import-lammps " + dir + "   # series.csv (t,slip,V,mu,H,...), summary.json";
}

std::string readme_text(const json& e, int np) {
  const bool step = e.value("kind", "shear") == "velocity-step";
  std::ostringstream r;
  r << "LAMMPS deck for a gouge scene, written by `gouge dem export-lammps` (gouge " << gouge::version << ", git "
    << gouge::git_revision << ").\n\n"
    << "Scene: " << e.at("grains").get<std::int64_t>() << " gouge grains + " << e.at("wall_grains").get<std::int64_t>()
    << " wall grains, prepared by gouge to H0 = " << num(e.at("H0").get<double>()) << " (settled: "
    << (e.at("prepared_settled").get<bool>() ? "yes" : "no") << "), ";
  if (step) {
    const json& st = e.at("step");
    r << "a velocity step V1 = " << num(st.at("V1").get<double>()) << " -> V2 = " << num(st.at("V2").get<double>()) << ", "
      << st.at("realizations").get<std::int64_t>() << " realizations (successive steps on one layer).\n\n";
  } else {
    r << e.at("shear_steps").get<std::int64_t>() << " shear steps, a sample every " << e.at("sample_every").get<std::int64_t>()
      << " steps.\n\n";
  }
  r << "Run (from this directory):\n\n"
    << "    " << lammps::run_command(np) << "\n\n"
    << "or ./run.sh (NP=8 LMP=/path/to/lmp ./run.sh). Override a deck variable with -var"
    << (step ? " (the step counts must then match export.json, which import-lammps checks).\n"
             : ", e.g. -var steps 1000.\n")
    << "Then read the result back:\n\n"
    << "    " << then_text(e, ".") << "\n\n"
    << "Files: " << deck_name << " (the deck), " << data_name << " (prepared packing), " << export_name << " (scene, counts, provenance; import-lammps reads it), run.sh.\n"
    << "Contact-model differences from gouge's engine: docs/lammps.md.\n";
  return r.str();
}

// A velocity-step scene has a [step] section; the deck then runs gouge dem step's protocol.
bool is_step_scene(const io::Config& cfg, const std::vector<std::string>& overrides) {
  for (const char* key : {"V1", "V2", "V_prepare", "prepare_strain", "wait_tau", "tau_coefficient", "record_tau", "samples",
                          "settle_slip", "branch", "ramp_tau", "wait_slip", "before_samples", "log_samples", "first_slip",
                          "realizations", "independent_seeds", "profile_bins", "momentum_balance"})
    if (cfg.has(std::string("step.") + key)) return true;
  return std::any_of(overrides.begin(), overrides.end(), [](const std::string& kv) { return kv.rfind("step.", 0) == 0; });
}

using dem::steps_for;  // the one time-to-steps rule (gouge/dem/steps.hpp)

// The step options a deck cannot run, as the scene's keys.
void check_exportable(const experiments::StepOptions& st) {
  try {
    lammps::check_exportable(st);
  } catch (const lammps::UnsupportedOption& e) {
    throw InputError("key 'step." + e.field + "' = " + e.value + " is not exported to LAMMPS: allowed " + e.allowed + " (" +
                     e.reason + ")");
  }
}

void run_export(const ExportOptions& o) {
  std::optional<fs::path> file;
  if (!o.scene.empty()) file = o.scene;
  io::Config cfg = io::Config::load(file, o.overrides);
  const bool step = is_step_scene(cfg, o.overrides);
  std::optional<experiments::StepOptions> st;
  if (step) {
    st = io::read_step_options(cfg);
    try {
      experiments::validate(*st);
    } catch (const dem::InvalidParameter& e) {
      throw InputError(e.what());
    }
  }
  io::DemRunSpec spec = io::read_dem_scene(cfg, !step, o.overrides);  // a step scene has no [run] or [output]
  if (st) check_exportable(*st);
  const fs::path dir = o.out;
  if (fs::exists(dir) && !fs::is_directory(dir))
    throw InputError("--out '" + dir.string() + "' exists and is not a directory");
  if (fs::exists(dir / export_name) && !o.overwrite)
    throw InputError("output directory '" + dir.string() + "' already holds an export: pass --overwrite or choose another --out");
  if (o.np < 1) throw InputError("--np = " + std::to_string(o.np) + " is out of range: allowed >= 1");
  try {
    lammps::check_exportable(spec.scene);  // a deck of the scene's own contact model, or none
  } catch (const lammps::UnsupportedModel& e) {
    throw InputError("key 'contact." + e.field + "' = " + e.value + " is not exported to LAMMPS: allowed " + e.allowed + " (" +
                     e.reason + "): --set contact." + e.field + "=" + e.allowed + " runs the same rule in both engines");
  }
  if (!step && (spec.profile || spec.snapshots))
    std::cerr << "gouge dem export-lammps: note: output.profile and output.snapshots are not exported (the deck writes "
                 "the series only; add a LAMMPS dump to "
              << deck_name << " for snapshots)\n";
  if (st && st->profile_bins > 0)
    std::cerr << "gouge dem export-lammps: note: step.profile_bins is not exported (the deck records mu and H only); "
                 "the imported run has no velocity profiles\n";
  if (st && st->momentum_balance)
    std::cerr << "gouge dem export-lammps: note: step.momentum_balance is not exported (the deck records mu and H "
                 "only); the imported run has no mu_bottom or v_mean\n";
  if (o.threads && *o.threads > 0) omp_set_num_threads(*o.threads);
  dem::Simulation sim = [&] {
    try {
      return dem::Simulation(spec.scene);
    } catch (const dem::InvalidParameter& e) {
      throw InputError(std::string("the scene cannot be built: ") + e.what());
    }
  }();
  bool settled = false;
  try {
    settled = experiments::prepare(sim).settled;
  } catch (const dem::PhysicsFailure& e) {
    throw RunFailure(std::string("DEM preparation blew up: ") + e.what());
  }
  if (!settled)
    std::cerr << "gouge dem export-lammps: warning: preparation did not meet the settle criteria within "
                 "preparation.max_time = "
              << spec.scene.prepare_max_time << "; exporting anyway (export.json records prepared_settled = false)\n";

  const lammps::Layer layer = lammps::layer_of(sim);
  json e;
  e["format"] = "gouge-lammps-export-1";
  e["kind"] = step ? "velocity-step" : "shear";
  e["gouge_version"] = gouge::version;
  e["git_revision"] = gouge::git_revision;
  e["scene_file"] = o.scene;
  e["overrides"] = o.overrides;
  e["parameters"] = cfg.used();
  e["resolved"] = step ? json{{"scene", io::scene_json(spec.scene)}} : io::spec_json(spec);
  e["grains"] = layer.grains;
  e["bottom_wall_grains"] = layer.bottom_wall_grains;
  e["top_wall_grains"] = layer.top_wall_grains;
  e["wall_grains"] = layer.bottom_wall_grains + layer.top_wall_grains;
  e["prepared_settled"] = settled;
  e["prepare_steps"] = sim.steps();
  e["H0"] = layer.H0;
  e["H_offset"] = layer.H_offset;
  e["mu0"] = sim.mu();
  e["dt"] = spec.scene.dt;
  e["P"] = spec.scene.P;
  e["V"] = spec.scene.V;
  e["m"] = spec.scene.m;
  e["L"] = spec.scene.L;
  std::int64_t total_steps = 0;
  std::string deck;
  if (st) {
    const lammps::StepRun run = lammps::step_run(sim, *st);
    const experiments::StepSchedule& s = run.schedule;
    e["step"] = {{"V1", run.V1},
                 {"V2", run.V2},
                 {"V_prepare", run.V_prepare},
                 {"branch", false},
                 {"tau_guess", s.tau},
                 {"prepare_steps", s.prepare_steps},
                 {"settle_steps", s.settle_steps},
                 {"wait_steps", s.wait_steps},
                 {"record_steps", s.record_steps},
                 {"realizations", s.realizations}};
    total_steps = s.total_steps();
    e["thermo_every"] = run.thermo_every;
    deck = lammps::step_deck(layer, run, deck_origin());
  } else {
    const lammps::ShearRun run = lammps::shear_run(io::shear_steps(spec, layer.H0), spec.sample_every);
    total_steps = run.steps;
    e["shear_steps"] = run.steps;
    e["sample_every"] = run.sample_every;
    e["thermo_every"] = run.thermo_every;
    e["transient_strain"] = spec.transient_strain;
    e["series_columns"] = std::vector<std::string>(lammps::series_columns.begin(), lammps::series_columns.end());
    deck = lammps::shear_deck(layer, run, deck_origin());
  }
  e["lammps_command"] = lammps::run_command(o.np);

  io::OutputSet out(dir);
  out.open(deck_name) << deck;
  if (st && file) out.open("scene.toml") << read_all(*file);  // `gouge dem step --refit` reads it after the import
  lammps::write_data(out.open(data_name), sim,
                     "gouge dem export-lammps: prepared packing; types 1 gouge grain, 2 bottom wall, 3 top wall");
  out.open("run.sh") << lammps::run_script(o.np, then_text(e, "\"$(dirname \"$0\")\""));
  out.open("README") << readme_text(e, o.np);
  out.write_json(export_name, e);  // commit() renames them all into place together
  std::error_code ec;
  for (const char* stale : {"series.csv", "summary.json", lammps::log_file_name, lammps_series_name, "records.json", "request.json",
                            "fit.json", "step.csv", "wait.csv"})
    fs::remove(dir / stale, ec);
  for (int r = 1; fs::exists(dir / lammps::wait_file_name(r)); ++r)
    for (const std::string& phase : {lammps::wait_file_name(r), lammps::record_file_name(r)}) fs::remove(dir / phase, ec);
  out.commit();
  fs::permissions(dir / "run.sh", fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                  fs::perm_options::add, ec);
  std::cout << "gouge dem export-lammps: " << layer.grains << " grains + " << e["wall_grains"].get<std::size_t>()
            << " wall grains, H0 = " << layer.H0 << ", " << total_steps
            << (step ? " steps (velocity step, " + std::to_string(st->realizations) + " realizations)"
                     : std::string(" shear steps"))
            << " -> " << dir.string() << "\n  run: (cd " << dir.string() << " && " << e["lammps_command"].get<std::string>()
            << ")\n  then: " << then_text(e, dir.string()) << "\n";
}

// ----------------------------------------------------------------------------------------- import ----
lammps::Log read_log(const fs::path& p) {
  std::ifstream in(p);
  return lammps::read_log(in);
}

// A table LAMMPS wrote, with the library's errors turned into the command line's, naming the file.
template <class Read>
auto read_lammps_file(const fs::path& path, const std::string& columns, Read&& read) {
  std::ifstream in(path);
  try {
    return read(in);
  } catch (const lammps::TableError& e) {
    throw InputError("'" + path.string() + "' " + e.what() + " (" + columns + ")");
  } catch (const lammps::NonFiniteValue& e) {
    throw RunFailure("the LAMMPS series has a non-finite value at step " + std::to_string(e.step) + " ('" +
                     path.string() + "'): the run blew up");
  }
}

// One phase of a realization as the step deck writes it.
experiments::StepSeries read_phase(const fs::path& path, std::int64_t steps) {
  if (!fs::exists(path))
    throw InputError("'" + path.string() + "' does not exist: the LAMMPS run did not finish (see log.lammps)");
  return read_lammps_file(path, "slip mu H", [&](std::istream& in) {
    try {
      return lammps::read_phase(in, steps);
    } catch (const lammps::IncompleteOutput& e) {
      throw InputError("'" + path.string() + "' has " + std::to_string(e.found) + " rows; export.json expects " +
                       std::to_string(e.expected) + " (the start and " + std::to_string(steps) +
                       " steps): the LAMMPS run did not finish, or the deck's step counts were overridden");
    } catch (const lammps::StepSequenceError& e) {
      throw InputError("'" + path.string() + "': " + e.what());
    }
  });
}

// A velocity step run by LAMMPS: every realization binned as gouge dem step bins its own
// (experiments::record_from_steps), written as gouge dem step's records.json, request.json and scene.toml,
// so that `gouge dem step --refit OUT` averages and fits it (step.csv, wait.csv, fit.json).
void run_import_step(const fs::path& dir, const fs::path& out_dir, const json& e) {
  const json& st = e.at("step");
  // The step options and dt from the scene as the refit will read it (the export's scene file and overrides).
  const auto overrides = e.at("overrides").get<std::vector<std::string>>();
  std::optional<fs::path> scene_file;
  if (fs::exists(dir / "scene.toml")) scene_file = dir / "scene.toml";
  io::Config cfg = io::Config::load(scene_file, overrides);
  const experiments::StepOptions options = io::read_step_options(cfg);
  const io::DemRunSpec spec = io::read_dem_scene(cfg, false, overrides);
  const double tau = st.at("tau_guess").get<double>(), dt = spec.scene.dt;
  const experiments::StepSchedule s = experiments::step_schedule(options, e.at("H0").get<double>(), tau, dt);
  if (s.wait_steps != st.at("wait_steps").get<std::int64_t>() || s.record_steps != st.at("record_steps").get<std::int64_t>() ||
      s.realizations != st.at("realizations").get<int>())
    throw InputError("'" + (dir / "scene.toml").string() + "' with the export's overrides gives " +
                     std::to_string(s.realizations) + " realizations of " + std::to_string(s.wait_steps) + " + " +
                     std::to_string(s.record_steps) + " steps; export.json has " + st.at("realizations").dump() + " of " +
                     st.at("wait_steps").dump() + " + " + st.at("record_steps").dump() +
                     " (the scene was edited after the export): restore it or export again");

  std::vector<experiments::StepRecord> records;
  for (int r = 1; r <= s.realizations; ++r) {
    const auto wait = read_phase(dir / lammps::wait_file_name(r), s.wait_steps);
    const auto after = read_phase(dir / lammps::record_file_name(r), s.record_steps);
    records.push_back(experiments::record_from_steps(options, tau, dt, wait, after));
  }
  const lammps::Log log = read_log(dir / lammps::log_file_name);
  const lammps::ThermoRun* last = log.last_finished();

  // records.json as gouge dem step writes it (records, tau_guess, wall_seconds), plus where it came from.
  json rj{{"records", json::array()},
          {"tau_guess", tau},
          {"wall_seconds", log.total_seconds()},
          {"engine", "lammps"},
          {"lammps_version", log.version},
          {"mpi_ranks", last ? last->procs : 0},
          {"lammps_steps", log.total_steps()},
          {"export_git_revision", e.at("git_revision")},
          {"import_git_revision", gouge::git_revision},
          {"H0", e.at("H0")},
          {"prepared_settled", e.at("prepared_settled")}};
  for (const auto& rec : records) rj["records"].push_back(io::step_record_json(rec));  // no momentum balance here
  // The refit reads the scene and these overrides again; no velocity profiles were recorded.
  std::vector<std::string> refit_overrides = overrides;
  if (options.profile_bins > 0) refit_overrides.push_back("step.profile_bins=0");

  io::OutputSet out(out_dir);
  out.write_json("records.json", rj);
  out.write_json("request.json", json{{"scene", e.at("scene_file")}, {"overrides", refit_overrides}});
  if (scene_file && fs::weakly_canonical(out_dir) != fs::weakly_canonical(dir))
    out.open("scene.toml") << read_all(*scene_file);
  std::error_code ec;
  for (const char* stale : {"fit.json", "step.csv", "wait.csv", "profile.csv", "step.checkpoint"})
    fs::remove(out_dir / stale, ec);  // they belong to another run: the refit writes them afresh
  out.commit();
  std::cout << "gouge dem import-lammps: " << records.size() << " realizations of the velocity step " << num(options.V1)
            << " -> " << num(options.V2) << " -> " << (out_dir / "records.json").string()
            << "\n  then: gouge dem step --refit " << out_dir.string() << "   # step.csv, fit.json\n";
}

json or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

void run_import(const ImportOptions& o) {
  const fs::path dir = o.dir;
  const fs::path out_dir = o.out.empty() ? dir : fs::path(o.out);
  if (!fs::is_directory(dir)) throw InputError("import-lammps DIR = '" + dir.string() + "' is not a directory");
  if (fs::exists(out_dir) && !fs::is_directory(out_dir))
    throw InputError("--out '" + out_dir.string() + "' exists and is not a directory");
  if (!fs::exists(dir / export_name))
    throw InputError("'" + (dir / export_name).string() +
                     "' does not exist: DIR must be a directory written by `gouge dem export-lammps`");
  json e;
  try {
    e = json::parse(read_all(dir / export_name));
  } catch (const json::exception& ex) {
    throw InputError("'" + (dir / export_name).string() + "' is not valid JSON: " + ex.what());
  }
  if (e.value("format", "") != "gouge-lammps-export-1")
    throw InputError("'" + (dir / export_name).string() + "': format = '" + e.value("format", "") +
                     "' is not known; allowed: gouge-lammps-export-1");
  if (e.value("kind", "shear") == "velocity-step") return run_import_step(dir, out_dir, e);
  const fs::path series_path = dir / lammps_series_name;
  if (!fs::exists(series_path))
    throw InputError("'" + series_path.string() + "' does not exist: run the deck first (" + (dir / "run.sh").string() + ")");

  const lammps::ShearRun run{e.at("shear_steps").get<std::int64_t>(), e.at("sample_every").get<std::int64_t>(),
                             e.at("thermo_every").get<std::int64_t>()};
  const double transient = e.at("transient_strain").get<double>();
  const experiments::ShearLoading loading{e.at("V").get<double>(), e.at("P").get<double>(), e.at("m").get<double>()};
  const lammps::ShearImport imp =
      read_lammps_file(series_path, "t slip V mu H strain contacts_per_particle kinetic_energy", [&](std::istream& in) {
        try {
          return lammps::import_shear(in, run, loading, transient);
        } catch (const lammps::IncompleteOutput& x) {
          // fix ave/time writes on multiples of sample_every only, so the last row is at the last such step (gouge
          // dem run also writes the step N itself; up to sample_every - 1 steps of the end are not sampled here).
          throw InputError("'" + series_path.string() + "' ends at step " + std::to_string(x.found) +
                           "; export.json expects samples up to step " + std::to_string(x.expected) +
                           " of shear_steps = " + std::to_string(run.steps) + " (the LAMMPS run did not finish: see " +
                           (dir / lammps::log_file_name).string() + ")");
        }
      });
  const std::vector<std::vector<double>>& rows = imp.series.rows;
  const experiments::SteadyShear& ss = imp.steady;
  const lammps::Log log = read_log(dir / lammps::log_file_name);
  const lammps::ThermoRun* last = log.last_finished();
  const double loop_seconds = last ? last->loop_seconds : NAN;
  const auto grains = e.at("grains").get<std::int64_t>();
  const auto err = [](const std::optional<double>& v) { return v ? json(*v) : json(nullptr); };

  json s;
  s["complete"] = true;
  s["engine"] = "lammps";
  s["lammps_version"] = log.version;
  s["gouge_version"] = gouge::version;
  s["git_revision"] = gouge::git_revision;
  s["export_git_revision"] = e.at("git_revision");
  s["particles"] = grains;
  s["wall_particles"] = e.at("wall_grains");
  s["shear_steps"] = run.steps;
  s["dt"] = e.at("dt");
  s["mpi_ranks"] = last ? last->procs : 0;
  s["shear_seconds"] = or_null(loop_seconds);
  s["shear_particle_steps_per_second"] =
      std::isfinite(loop_seconds) && loop_seconds > 0
          ? json(static_cast<double>(grains) * static_cast<double>(run.steps) / loop_seconds)
          : json(nullptr);
  s["contacts_per_particle"] = or_null(ss.contacts_per_particle.mean);
  s["mu_mean"] = or_null(ss.mu.mean);
  s["mu_std"] = or_null(ss.mu.std);
  s["mu_err"] = err(ss.mu.err);
  s["H_mean"] = or_null(ss.H.mean);
  s["H_std"] = or_null(ss.H.std);
  s["H_err"] = err(ss.H.err);
  s["H0"] = e.at("H0").get<double>();
  s["inertial_number"] = or_null(ss.inertial_number);  // from the steady-state mean thickness (as `gouge dem run`)
  s["steady_samples"] = ss.samples;
  s["transient_strain"] = transient;
  s["slip"] = rows.back()[1];
  s["strain"] = rows.back()[5];
  s["prepared_settled"] = e.at("prepared_settled");
  s["scene_file"] = e.at("scene_file");
  s["overrides"] = e.at("overrides");
  s["parameters"] = e.at("parameters");
  s["resolved"] = e.at("resolved");
  if (ss.samples == 0)
    std::cerr << "gouge dem import-lammps: warning: no sample reached run.transient_strain = " << transient
              << "; the steady-state averages in summary.json are null\n";

  io::OutputSet out(out_dir);
  auto& csv = out.open("series.csv");
  csv << experiments::series_header();
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const auto& v = rows[r];
    csv << fmt(v[0]) << ',' << fmt(v[1]) << ',' << fmt(v[2]) << ',' << fmt(v[3]) << ',' << fmt(v[4]) << ','
        << fmt(v[5]) << ',' << imp.series.step[r] << ',' << fmt(v[6]) << ',' << fmt(v[7]) << '\n';
  }
  out.write_json("summary.json", s);
  out.commit();
  std::cout << "gouge dem import-lammps: " << rows.size() << " samples -> " << (out_dir / "series.csv").string()
            << "; mu_mean = " << s["mu_mean"].dump() << ", H_mean = " << s["H_mean"].dump() << "\n";
}

}  // namespace

void add_dem_lammps_commands(CLI::App& dem) {
  auto eo = std::make_shared<ExportOptions>();
  auto* ex = dem.add_subcommand(
      "export-lammps",
      "Prepare a scene with gouge (compress to P) and write a LAMMPS deck for its shear phase: DIR/in.gouge, "
      "DIR/data.gouge (the prepared packing), DIR/run.sh and DIR/README (the mpirun line), DIR/export.json. "
      "For layers too large for one machine: LAMMPS decomposes the domain over MPI ranks. A velocity-step "
      "scene ([step] keys) gets a deck that runs gouge dem step's protocol as successive steps on one layer "
      "(step.branch, step.ramp_tau and step.independent_seeds are refused; step.profile_bins is not exported) "
      "and records mu and H every step. The deck's contact law is LAMMPS's tangential linear_history: the scene "
      "must set contact.sliding_rule = linear_history (the paper's rule, the default, is refused). Contact-model "
      "differences: docs/lammps.md.");
  add_scene_options(*ex, eo->scene, eo->overrides,
                    "scene file (TOML): a `gouge dem run` scene ([run] sets the shear length and sampling; profile "
                    "and snapshots are not exported) or a `gouge dem step` scene ([step] keys)");
  ex->add_option("--out", eo->out, "output directory")->required();
  ex->add_option("--threads", eo->threads, "OpenMP threads for gouge's preparation")->transform(thread_count());
  ex->add_option("--np", eo->np, "MPI ranks written into run.sh and README")->capture_default_str();
  ex->add_flag("--overwrite", eo->overwrite, "replace an export already in --out");
  ex->callback([eo] { with_errors("lammps", [&] { run_export(*eo); }); });

  auto io = std::make_shared<ImportOptions>();
  auto* im = dem.add_subcommand(
      "import-lammps",
      "Read the output of an exported deck (DIR/series.lammps, DIR/log.lammps, DIR/export.json) into gouge's "
      "series.csv layout (t,slip,V,mu,H,strain,step,contacts_per_particle,kinetic_energy) and a summary.json "
      "(mu_mean, H_mean with std and batch-means errors after run.transient_strain). For a velocity-step "
      "export: DIR/wait_R.lammps and DIR/record_R.lammps, binned as gouge dem step bins its own, into "
      "records.json, request.json and scene.toml (gouge dem step's layout): then `gouge dem step --refit DIR` "
      "writes step.csv, wait.csv and fit.json.");
  im->add_option("dir", io->dir, "directory written by export-lammps, after the LAMMPS run")->required();
  im->add_option("--out", io->out, "where the imported files go (default: DIR)");
  im->callback([io] { with_errors("lammps", [&] { run_import(*io); }); });
}

}  // namespace gouge::cli
