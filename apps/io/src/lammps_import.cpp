// SPDX-License-Identifier: MIT
// LAMMPS's output of an exported deck read back into gouge's files (see lammps_export.hpp).
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "gouge/dem/errors.hpp"
#include "gouge/experiments/shear_output.hpp"
#include "gouge/experiments/step_schedule.hpp"
#include "gouge/io/config.hpp"
#include "gouge/io/dem_scene.hpp"
#include "gouge/io/lammps_export.hpp"
#include "gouge/io/output.hpp"
#include "gouge/io/step_records.hpp"
#include "gouge/lammps/lammps.hpp"
#include "gouge_version.hpp"

namespace gouge::io {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

lammps::Log read_log(const fs::path& p) {
  std::ifstream in(p);
  return lammps::read_log(in);
}

json or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
json or_null(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

// A table LAMMPS wrote, with the library's errors naming the file.
template <class Read>
auto read_lammps_file(const fs::path& path, const std::string& columns, Read&& read) {
  std::ifstream in(path);
  try {
    return read(in);
  } catch (const lammps::TableError& e) {
    throw InputError("'" + path.string() + "' " + e.what() + " (" + columns + ")");
  } catch (const lammps::NonFiniteValue& e) {
    throw dem::PhysicsFailure("the LAMMPS series has a non-finite value at step " + std::to_string(e.step) + " ('" +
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
LammpsImport import_step(const fs::path& dir, const fs::path& out_dir, const json& e) {
  const json& st = e.at("step");
  // The step options and dt from the scene as the refit will read it (the export's scene file and overrides).
  const auto overrides = e.at("overrides").get<std::vector<std::string>>();
  std::optional<fs::path> scene_file;
  if (fs::exists(dir / "scene.toml")) scene_file = dir / "scene.toml";
  Config cfg = Config::load(scene_file, overrides);
  const experiments::StepOptions options = read_step_options(cfg);
  const DemRunSpec spec = read_dem_scene(cfg, false, overrides);
  const double tau = st.at("tau_guess").get<double>(), dt = spec.scene.dt;
  const experiments::StepSchedule s = experiments::step_schedule(options, e.at("H0").get<double>(), tau, dt);
  if (s.wait_steps != st.at("wait_steps").get<std::int64_t>() ||
      s.record_steps != st.at("record_steps").get<std::int64_t>() || s.realizations != st.at("realizations").get<int>())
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
  for (const auto& rec : records) rj["records"].push_back(step_record_json(rec));  // no momentum balance here
  // The refit reads the scene and these overrides again; no velocity profiles were recorded.
  std::vector<std::string> refit_overrides = overrides;
  if (options.profile_bins > 0) refit_overrides.push_back("step.profile_bins=0");

  OutputSet out(out_dir);
  out.write_json("records.json", rj);
  out.write_json("request.json", json{{"scene", e.at("scene_file")}, {"overrides", refit_overrides}});
  if (scene_file && fs::weakly_canonical(out_dir) != fs::weakly_canonical(dir))
    out.open("scene.toml") << read_file(*scene_file);
  std::error_code ec;
  for (const char* stale : {"fit.json", "step.csv", "wait.csv", "profile.csv", "step.checkpoint"})
    fs::remove(out_dir / stale, ec);  // they belong to another run: the refit writes them afresh
  out.commit();
  return {true, records.size(), options.V1, options.V2, "", "", out_dir};
}

// The summary.json of an imported shear, beside what gouge dem run's has: the engine and its version.
json shear_summary(const json& e, const lammps::ShearRun& run, const lammps::ShearImport& imp, const lammps::Log& log) {
  const experiments::SteadyShear& ss = imp.steady;
  const std::vector<std::vector<double>>& rows = imp.series.rows;
  const lammps::ThermoRun* last = log.last_finished();
  const double loop_seconds = last ? last->loop_seconds : NAN;
  const auto grains = e.at("grains").get<std::int64_t>();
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
  s["shear_particle_steps_per_second"] = std::isfinite(loop_seconds) && loop_seconds > 0
                                             ? json(static_cast<double>(grains) * static_cast<double>(run.steps) /
                                                    loop_seconds)
                                             : json(nullptr);
  s["contacts_per_particle"] = or_null(ss.contacts_per_particle.mean);
  s["mu_mean"] = or_null(ss.mu.mean);
  s["mu_std"] = or_null(ss.mu.std);
  s["mu_err"] = or_null(ss.mu.err);
  s["H_mean"] = or_null(ss.H.mean);
  s["H_std"] = or_null(ss.H.std);
  s["H_err"] = or_null(ss.H.err);
  s["H0"] = e.at("H0").get<double>();
  s["inertial_number"] = or_null(ss.inertial_number);  // from the steady-state mean thickness (as `gouge dem run`)
  s["steady_samples"] = ss.samples;
  s["transient_strain"] = e.at("transient_strain").get<double>();
  s["slip"] = rows.back()[1];
  s["strain"] = rows.back()[5];
  s["prepared_settled"] = e.at("prepared_settled");
  s["scene_file"] = e.at("scene_file");
  s["overrides"] = e.at("overrides");
  s["parameters"] = e.at("parameters");
  s["resolved"] = e.at("resolved");
  return s;
}

}  // namespace

LammpsImport import_lammps(const fs::path& dir, const fs::path& out, const LammpsNotes& notes) {
  const fs::path out_dir = out.empty() ? dir : out;
  const fs::path manifest = dir / lammps_export_file_name;
  if (!fs::is_directory(dir)) throw InputError("import-lammps DIR = '" + dir.string() + "' is not a directory");
  if (fs::exists(out_dir) && !fs::is_directory(out_dir))
    throw InputError("--out '" + out_dir.string() + "' exists and is not a directory");
  if (!fs::exists(manifest))
    throw InputError("'" + manifest.string() +
                     "' does not exist: DIR must be a directory written by `gouge dem export-lammps`");
  json e;
  try {
    e = json::parse(read_file(manifest));
  } catch (const json::exception& ex) {
    throw InputError("'" + manifest.string() + "' is not valid JSON: " + ex.what());
  }
  if (e.value("format", "") != "gouge-lammps-export-1")
    throw InputError("'" + manifest.string() + "': format = '" + e.value("format", "") +
                     "' is not known; allowed: gouge-lammps-export-1");
  if (e.value("kind", "shear") == "velocity-step") return import_step(dir, out_dir, e);
  const fs::path series_path = dir / lammps::series_file_name;
  if (!fs::exists(series_path))
    throw InputError("'" + series_path.string() + "' does not exist: run the deck first (" + (dir / "run.sh").string() +
                     ")");

  const lammps::ShearRun run{e.at("shear_steps").get<std::int64_t>(), e.at("sample_every").get<std::int64_t>(),
                             e.at("thermo_every").get<std::int64_t>()};
  const double transient = e.at("transient_strain").get<double>();
  const experiments::ShearLoading loading{e.at("V").get<double>(), e.at("P").get<double>(), e.at("m").get<double>()};
  const lammps::ShearImport imp = read_lammps_file(
      series_path, "t slip V mu H strain contacts_per_particle kinetic_energy", [&](std::istream& in) {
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
  const json s = shear_summary(e, run, imp, read_log(dir / lammps::log_file_name));
  if (imp.steady.samples == 0 && notes) {
    std::ostringstream t;
    t << transient;
    notes("warning: no sample reached run.transient_strain = " + t.str() +
          "; the steady-state averages in summary.json are null");
  }

  OutputSet files(out_dir);
  auto& csv = files.open("series.csv");
  csv << experiments::series_header();
  const auto& rows = imp.series.rows;
  const auto num = experiments::shortest_text;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const auto& v = rows[r];
    csv << num(v[0]) << ',' << num(v[1]) << ',' << num(v[2]) << ',' << num(v[3]) << ',' << num(v[4]) << ',' << num(v[5])
        << ',' << imp.series.step[r] << ',' << num(v[6]) << ',' << num(v[7]) << '\n';
  }
  files.write_json("summary.json", s);
  files.commit();
  return {false, rows.size(), 0.0, 0.0, s["mu_mean"].dump(), s["H_mean"].dump(), out_dir};
}

}  // namespace gouge::io
