// SPDX-License-Identifier: MIT
// `gouge dem export-lammps` / `gouge dem import-lammps`: hand a scene to LAMMPS (MPI domain decomposition,
// for layers too large for one machine) and read its output back into gouge's series.csv + summary.json.
//
// Export: gouge prepares the scene itself (Simulation::prepare, the same insertion, walls and compression
// as `gouge dem run`) and writes the prepared packing as a LAMMPS data file, so both engines shear the
// same initial state and H means the same thing. The deck is bench/dem_vs_lammps/in.shear's contact
// model (pair granular: hooke k, zeta with `damping velocity limit_damping`, tangential linear_history
// k_t, no tangential damping, mu_e), the rough walls as grains of types 2 and 3, and the top wall as a
// rigid group: x velocity V, y fixed, M Z'' = F_z - P L^2 through fix setforce + fix aveforce.
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <gouge/analysis/fits.hpp>
#include <gouge/dem/errors.hpp>
#include <gouge/dem/lammps_data.hpp>
#include <gouge/dem/simulation.hpp>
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
using nlohmann::json;

constexpr const char* deck_name = "in.gouge";
constexpr const char* data_name = "data.gouge";
constexpr const char* lammps_series_name = "series.lammps";
constexpr const char* export_name = "export.json";
// The quantities the deck samples, in series.csv order after LAMMPS's own first column (the step).
constexpr const char* series_columns[] = {"t", "slip", "V", "mu", "H", "strain", "contacts_per_particle",
                                          "kinetic_energy"};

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

// Shortest text that reads back as the same double (LAMMPS reads it with strtod).
std::string num(double v) { return fmt(v); }

// ----------------------------------------------------------------------------------------- export ----
std::string deck_text(const dem::Scene& s, const json& e) {
  std::ostringstream d;
  d << "# LAMMPS input deck written by `gouge dem export-lammps` (gouge " << gouge::version << ", git "
    << gouge::git_revision << ").\n"
    << "# Shears the packing gouge prepared (" << data_name
    << ": type 1 gouge grains, 2 bottom wall, 3 top wall, velocities included)\n"
    << "# with gouge's contact model; writes " << lammps_series_name
    << " (one row per sample), read back by `gouge dem import-lammps DIR`.\n"
    << "# Units: LAMMPS lj = gouge's d = k = m = 1. Any variable below can be overridden: lmp -var NAME VALUE.\n"
    << "#\n"
    << "# Contact law: hooke normal (kn = k) with `damping velocity` (F_damp = -zeta v_n, a constant coefficient,\n"
    << "# as in gouge), normal force clamped at >= 0 (limit_damping); tangential linear_history (k_t, no tangential\n"
    << "# damping, Coulomb mu_e). Difference from gouge: at the Coulomb limit LAMMPS truncates the spring along its\n"
    << "# own direction, gouge puts the force opposite the slip velocity (docs/lammps.md). The tangential history\n"
    << "# of the prepared contacts is not carried over (a data file has no place for it): D = 0 at the start.\n"
    << "# Top wall: fix setforce zeroes the x, y force of the top grains (they keep vx = V, vy = 0 from the data\n"
    << "# file) and fix aveforce gives each the same z force (F_z - P L^2)/ntop; with equal masses M/ntop the wall\n"
    << "# moves rigidly with M Z'' = F_z - P L^2. Bottom-wall grains are not integrated (they stay at rest).\n\n"
    << "variable        data index " << data_name << "\n"
    << "variable        steps index " << e.at("shear_steps").get<std::int64_t>() << "            # shear steps\n"
    << "variable        sample index " << e.at("sample_every").get<std::int64_t>() << "           # sample every\n"
    << "variable        thermo_every index " << e.at("thermo_every").get<std::int64_t>() << "\n"
    << "variable        dt index " << num(s.dt) << "\n"
    << "variable        skin index " << num(s.skin) << "\n"
    << "variable        k index " << num(s.k) << "\n"
    << "variable        kt index " << num(s.k_t) << "\n"
    << "variable        mue index " << num(s.mu_e) << "\n"
    << "variable        zeta index " << num(s.zeta) << "\n"
    << "variable        P index " << num(s.P) << "\n"
    << "variable        L index " << num(s.L) << "\n"
    << "variable        ntop index " << e.at("top_wall_grains").get<std::int64_t>() << "\n"
    << "variable        H0 index " << num(e.at("H0").get<double>()) << "               # thickness at the start of shear\n"
    << "variable        hoff index " << num(e.at("H_offset").get<double>())
    << "   # H = <z of top grains> + hoff (gouge's H)\n\n"
    << "units           lj\n"
    << "atom_style      sphere\n"
    << "dimension       3\n"
    << "boundary        p p m\n"
    << "processors      * * 1           # a layer: decompose in x and y only\n"
    << "comm_modify     vel yes\n"
    << "read_data       ${data}\n\n"
    << "group           grains type 1\n"
    << "group           bottom type 2\n"
    << "group           top type 3\n\n"
    << "pair_style      granular\n"
    << "pair_coeff      * * hooke ${k} ${zeta} tangential linear_history ${kt} 0.0 ${mue} damping velocity "
       "limit_damping\n"
    << "neighbor        ${skin} bin\n"
    << "neigh_modify    delay 0 every 1 check yes exclude type 2 2 exclude type 3 3 exclude type 2 3\n"
    << "timestep        ${dt}\n\n"
    << "fix             integrate_grains grains nve/sphere\n"
    << "fix             integrate_top top nve\n"
    << "variable        fext equal -${P}*${L}*${L}/${ntop}\n"
    << "fix             wallxy top setforce 0.0 0.0 NULL\n"
    << "fix             wallz top aveforce NULL NULL v_fext\n\n"
    << "# Samples, gouge's series.csv columns: t slip V mu H strain contacts_per_particle kinetic_energy\n"
    << "variable        x0 equal $(xcm(top,x):%.17g)\n"
    << "variable        t equal time\n"
    << "variable        slip equal xcm(top,x)-${x0}\n"
    << "variable        V equal vcm(top,x)\n"
    << "variable        mu equal -f_wallxy[1]/(${P}*${L}*${L})\n"
    << "variable        H equal xcm(top,z)+${hoff}\n"
    << "variable        strain equal v_slip/${H0}\n"
    << "compute         contacts grains contact/atom\n"
    << "compute         ncontacts grains reduce sum c_contacts\n"
    << "variable        cpa equal c_ncontacts/count(grains)\n"
    << "compute         ke grains ke\n"
    << "compute         erot grains erotate/sphere\n"
    << "variable        ke equal c_ke+c_erot\n"
    << "fix             series all ave/time ${sample} 1 ${sample} v_t v_slip v_V v_mu v_H v_strain v_cpa v_ke file "
    << lammps_series_name << " format \" %.17g\"\n"
    << "thermo_style    custom step time v_mu v_H v_cpa cpu\n"
    << "thermo          ${thermo_every}\n"
    << "thermo_modify   norm no flush yes\n\n"
    << "run             ${steps}\n";
  return d.str();
}

std::string run_sh_text(int np) {
  std::ostringstream r;
  r << "#!/bin/sh\n"
    << "# Run the exported scene in LAMMPS: NP MPI ranks (default " << np << "), LMP the executable (default lmp).\n"
    << "# Then: gouge dem import-lammps \"$(dirname \"$0\")\"  -> series.csv, summary.json\n"
    << "set -e\n"
    << "cd \"$(dirname \"$0\")\"\n"
    << "NP=${NP:-" << np << "}\n"
    << "LMP=${LMP:-lmp}\n"
    << "if [ \"$NP\" -gt 1 ]; then\n"
    << "  exec mpirun -np \"$NP\" \"$LMP\" -in " << deck_name << " -log log.lammps -screen none \"$@\"\n"
    << "else\n"
    << "  exec \"$LMP\" -in " << deck_name << " -log log.lammps -screen none \"$@\"\n"
    << "fi\n";
  return r.str();
}

std::string readme_text(const json& e, int np) {
  std::ostringstream r;
  r << "LAMMPS deck for a gouge scene, written by `gouge dem export-lammps` (gouge " << gouge::version << ", git "
    << gouge::git_revision << ").\n\n"
    << "Scene: " << e.at("grains").get<std::int64_t>() << " gouge grains + " << e.at("wall_grains").get<std::int64_t>()
    << " wall grains, prepared by gouge to H0 = " << num(e.at("H0").get<double>()) << " (settled: "
    << (e.at("prepared_settled").get<bool>() ? "yes" : "no") << "), " << e.at("shear_steps").get<std::int64_t>()
    << " shear steps, a sample every " << e.at("sample_every").get<std::int64_t>() << " steps.\n\n"
    << "Run (from this directory):\n\n"
    << "    mpirun -np " << np << " lmp -in " << deck_name << " -log log.lammps -screen none\n\n"
    << "or ./run.sh (NP=8 LMP=/path/to/lmp ./run.sh). Override a deck variable with -var, e.g. -var steps 1000.\n"
    << "Then read the result back:\n\n"
    << "    gouge dem import-lammps .        # series.csv (t,slip,V,mu,H,...), summary.json\n\n"
    << "Files: " << deck_name << " (the deck), " << data_name << " (prepared packing), " << export_name
    << " (scene, counts, provenance; import-lammps reads it), run.sh.\n"
    << "Contact-model differences from gouge's engine: docs/lammps.md.\n";
  return r.str();
}

void run_export(const ExportOptions& o) {
  std::optional<fs::path> file;
  if (!o.scene.empty()) file = o.scene;
  Config cfg = Config::load(file, o.overrides);
  DemRunSpec spec = read_dem_scene(cfg, true, o.overrides);
  const fs::path dir = o.out;
  if (fs::exists(dir) && !fs::is_directory(dir))
    throw InputError("--out '" + dir.string() + "' exists and is not a directory");
  if (fs::exists(dir / export_name) && !o.overwrite)
    throw InputError("output directory '" + dir.string() + "' already holds an export: pass --overwrite or choose another --out");
  if (o.np < 1) throw InputError("--np = " + std::to_string(o.np) + " is out of range: allowed >= 1");
  if (spec.profile || spec.snapshots)
    std::cerr << "gouge dem export-lammps: note: output.profile and output.snapshots are not exported (the deck writes "
                 "the series only; add a LAMMPS dump to "
              << deck_name << " for snapshots)\n";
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
    settled = sim.prepare();
  } catch (const dem::PhysicsFailure& e) {
    throw RunFailure(std::string("DEM preparation blew up: ") + e.what());
  }
  if (!settled)
    std::cerr << "gouge dem export-lammps: warning: preparation did not meet the settle criteria within "
                 "preparation.max_time = "
              << spec.scene.prepare_max_time << "; exporting anyway (export.json records prepared_settled = false)\n";

  const std::size_t ng = sim.grains(), nb = sim.bottom_wall_grains(), nw = sim.wall_grains();
  const auto x = sim.positions();
  double z_top_mean = 0.0;
  for (std::size_t p = ng + nb; p < ng + nw; ++p) z_top_mean += x[p].z();
  z_top_mean /= static_cast<double>(nw - nb);
  const double H0 = sim.thickness();
  const std::int64_t steps = shear_steps(spec, H0);

  json e;
  e["format"] = "gouge-lammps-export-1";
  e["gouge_version"] = gouge::version;
  e["git_revision"] = gouge::git_revision;
  e["scene_file"] = o.scene;
  e["overrides"] = o.overrides;
  e["parameters"] = cfg.used();
  e["resolved"] = spec_json(spec);
  e["grains"] = ng;
  e["bottom_wall_grains"] = nb;
  e["top_wall_grains"] = nw - nb;
  e["wall_grains"] = nw;
  e["prepared_settled"] = settled;
  e["prepare_steps"] = sim.steps();
  e["H0"] = H0;
  e["H_offset"] = H0 - z_top_mean;
  e["mu0"] = sim.mu();
  e["shear_steps"] = steps;
  e["sample_every"] = spec.sample_every;
  e["thermo_every"] = std::max<std::int64_t>(spec.sample_every, steps / 100 / spec.sample_every * spec.sample_every);
  e["transient_strain"] = spec.transient_strain;
  e["dt"] = spec.scene.dt;
  e["P"] = spec.scene.P;
  e["V"] = spec.scene.V;
  e["m"] = spec.scene.m;
  e["L"] = spec.scene.L;
  e["series_columns"] = std::vector<std::string>(std::begin(series_columns), std::end(series_columns));
  e["lammps_command"] = "mpirun -np " + std::to_string(o.np) + " lmp -in " + deck_name + " -log log.lammps -screen none";

  OutputSet out(dir);
  out.open(deck_name) << deck_text(spec.scene, e);
  dem::write_lammps_data(out.open(data_name), sim,
                         "gouge dem export-lammps: prepared packing; types 1 gouge grain, 2 bottom wall, 3 top wall");
  out.open("run.sh") << run_sh_text(o.np);
  out.open("README") << readme_text(e, o.np);
  out.write_json(export_name, e);  // commit() renames all five into place together
  std::error_code ec;
  for (const char* stale : {"series.csv", "summary.json", "log.lammps", lammps_series_name}) fs::remove(dir / stale, ec);
  out.commit();
  fs::permissions(dir / "run.sh", fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                  fs::perm_options::add, ec);
  std::cout << "gouge dem export-lammps: " << ng << " grains + " << nw << " wall grains, H0 = " << H0 << ", " << steps
            << " shear steps -> " << dir.string() << "\n  run: (cd " << dir.string() << " && " << e["lammps_command"].get<std::string>()
            << ")\n  then: gouge dem import-lammps " << dir.string() << "\n";
}

// ----------------------------------------------------------------------------------------- import ----
std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

struct LammpsLog {
  std::string version;        // "7 Jan 2022"
  double loop_seconds = NAN;  // "Loop time of X on N procs for S steps with A atoms"
  int procs = 0;
  std::int64_t loop_steps = 0;
};

LammpsLog read_log(const fs::path& p) {
  LammpsLog log;
  std::ifstream in(p);
  std::string line;
  const std::regex version_re(R"(^LAMMPS \((.*)\))");
  const std::regex loop_re(R"(^Loop time of ([0-9.eE+-]+) on ([0-9]+) procs for ([0-9]+) steps)");
  std::smatch m;
  while (std::getline(in, line)) {
    if (log.version.empty() && std::regex_search(line, m, version_re)) log.version = m[1];
    if (std::regex_search(line, m, loop_re)) {  // the last run of the deck is the shear
      log.loop_seconds = std::stod(m[1]);
      log.procs = std::stoi(m[2]);
      log.loop_steps = std::stoll(m[3]);
    }
  }
  return log;
}

void run_import(const ImportOptions& o) {
  const fs::path dir = o.dir;
  const fs::path out_dir = o.out.empty() ? dir : fs::path(o.out);
  if (!fs::is_directory(dir)) throw InputError("import-lammps DIR = '" + dir.string() + "' is not a directory");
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
  const fs::path series_path = dir / lammps_series_name;
  if (!fs::exists(series_path))
    throw InputError("'" + series_path.string() + "' does not exist: run the deck first (" + (dir / "run.sh").string() + ")");

  const std::size_t ncol = std::size(series_columns);
  const auto steps = e.at("shear_steps").get<std::int64_t>();
  const double H0 = e.at("H0").get<double>();
  const double transient = e.at("transient_strain").get<double>();
  std::vector<std::vector<double>> rows;
  std::vector<std::int64_t> row_steps;
  {
    std::ifstream in(series_path);
    std::string line;
    std::size_t line_no = 0;
    while (std::getline(in, line)) {
      ++line_no;
      if (line.empty() || line[0] == '#') continue;
      std::istringstream ls(line);
      std::int64_t step = 0;
      std::vector<double> v;
      std::string tok;
      ls >> step;
      while (ls >> tok) {
        try {
          v.push_back(std::stod(tok));
        } catch (const std::exception&) {
          v.push_back(NAN);
        }
      }
      if (!ls.eof() || v.size() != ncol)
        throw InputError("'" + series_path.string() + "' line " + std::to_string(line_no) + " has " +
                         std::to_string(v.size()) + " values after the step; allowed: " + std::to_string(ncol) +
                         " (t slip V mu H strain contacts_per_particle kinetic_energy)");
      if (!row_steps.empty() && step <= row_steps.back()) {  // a second run appended to the file: keep the last
        rows.clear();
        row_steps.clear();
      }
      row_steps.push_back(step);
      rows.push_back(std::move(v));
    }
  }
  // fix ave/time writes on multiples of sample_every only, so the last row is at the last such step (gouge dem
  // run also writes the step N itself; up to sample_every - 1 steps of the end are not sampled here).
  const auto every = e.at("sample_every").get<std::int64_t>();
  const std::int64_t last_sample = steps / every * every;
  if (rows.empty() || row_steps.back() < last_sample)
    throw InputError("'" + series_path.string() + "' ends at step " +
                     std::to_string(row_steps.empty() ? 0 : row_steps.back()) + "; export.json expects samples up to step " +
                     std::to_string(last_sample) + " of shear_steps = " + std::to_string(steps) +
                     " (the LAMMPS run did not finish: see " + (dir / "log.lammps").string() + ")");
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (double v : rows[r])
      if (!std::isfinite(v))
        throw RunFailure("the LAMMPS series has a non-finite value at step " + std::to_string(row_steps[r]) +
                         " ('" + series_path.string() + "'): the run blew up");

  std::vector<double> mu, H, cpa;
  for (const auto& r : rows)
    if (r[5] >= transient) {
      mu.push_back(r[3]);
      H.push_back(r[4]);
      cpa.push_back(r[6]);
    }
  const LammpsLog log = read_log(dir / "log.lammps");
  auto stats = [](const std::vector<double>& s) {
    json j = {{"mean", nullptr}, {"std", nullptr}, {"err", nullptr}};
    if (s.empty()) return j;
    double m = 0.0;
    for (double v : s) m += v;
    m /= static_cast<double>(s.size());
    double q = 0.0;
    for (double v : s) q += (v - m) * (v - m);
    j["mean"] = m;
    j["std"] = std::sqrt(q / static_cast<double>(s.size()));
    if (s.size() >= 20) j["err"] = analysis::batch_mean(s, 10).std_error;  // 10 batch means: correlated samples
    return j;
  };
  const json smu = stats(mu), sH = stats(H), scpa = stats(cpa);
  const double P = e.at("P").get<double>(), V = e.at("V").get<double>(), m = e.at("m").get<double>();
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
  s["shear_steps"] = steps;
  s["dt"] = e.at("dt");
  s["mpi_ranks"] = log.procs;
  s["shear_seconds"] = std::isfinite(log.loop_seconds) ? json(log.loop_seconds) : json(nullptr);
  s["shear_particle_steps_per_second"] = std::isfinite(log.loop_seconds) && log.loop_seconds > 0
                                             ? json(static_cast<double>(grains) * static_cast<double>(steps) / log.loop_seconds)
                                             : json(nullptr);
  s["contacts_per_particle"] = scpa["mean"];
  s["mu_mean"] = smu["mean"];
  s["mu_std"] = smu["std"];
  s["mu_err"] = smu["err"];
  s["H_mean"] = sH["mean"];
  s["H_std"] = sH["std"];
  s["H_err"] = sH["err"];
  s["H0"] = H0;
  // I = V/H sqrt(m/(P d)) with d = 1, from the steady-state mean thickness (as `gouge dem run`).
  s["inertial_number"] = sH["mean"].is_null() ? json(nullptr) : json(std::abs(V) / sH["mean"].get<double>() * std::sqrt(m / P));
  s["steady_samples"] = mu.size();
  s["transient_strain"] = transient;
  s["slip"] = rows.back()[1];
  s["strain"] = rows.back()[5];
  s["prepared_settled"] = e.at("prepared_settled");
  s["scene_file"] = e.at("scene_file");
  s["overrides"] = e.at("overrides");
  s["parameters"] = e.at("parameters");
  s["resolved"] = e.at("resolved");
  if (smu["mean"].is_null())
    std::cerr << "gouge dem import-lammps: warning: no sample reached run.transient_strain = " << transient
              << "; the steady-state averages in summary.json are null\n";

  OutputSet out(out_dir);
  auto& csv = out.open("series.csv");
  csv << series_header();
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const auto& v = rows[r];
    csv << fmt(v[0]) << ',' << fmt(v[1]) << ',' << fmt(v[2]) << ',' << fmt(v[3]) << ',' << fmt(v[4]) << ','
        << fmt(v[5]) << ',' << row_steps[r] << ',' << fmt(v[6]) << ',' << fmt(v[7]) << '\n';
  }
  out.write_json("summary.json", s);
  out.commit();
  std::cout << "gouge dem import-lammps: " << rows.size() << " samples -> " << (out_dir / "series.csv").string()
            << "; mu_mean = " << smu["mean"].dump() << ", H_mean = " << sH["mean"].dump() << "\n";
}

template <class F>
void guarded(F&& f) {
  try {
    f();
  } catch (const InputError&) {
    throw;
  } catch (const RunFailure&) {
    throw;
  } catch (const dem::PhysicsFailure& e) {
    throw RunFailure(e.what());
  } catch (const dem::InvalidParameter& e) {
    throw InputError(e.what());
  } catch (const std::exception& e) {
    throw RunFailure(std::string("lammps: ") + e.what());
  }
}

}  // namespace

void add_dem_lammps_commands(CLI::App& dem) {
  auto eo = std::make_shared<ExportOptions>();
  auto* ex = dem.add_subcommand(
      "export-lammps",
      "Prepare a scene with gouge (compress to P) and write a LAMMPS deck for its shear phase: DIR/in.gouge, "
      "DIR/data.gouge (the prepared packing), DIR/run.sh and DIR/README (the mpirun line), DIR/export.json. "
      "For layers too large for one machine: LAMMPS decomposes the domain over MPI ranks. Contact-model "
      "differences: docs/lammps.md.");
  ex->add_option("scene", eo->scene, "scene file (TOML), the keys of `gouge dem run --help` ([run] sets the shear "
                                     "length and sampling; profile and snapshots are not exported)");
  ex->add_option("--set", eo->overrides, "override a scene key, KEY=VALUE (repeatable)")->allow_extra_args(false);
  ex->add_option("--out", eo->out, "output directory")->required();
  ex->add_option("--threads", eo->threads, "OpenMP threads for gouge's preparation")->check(CLI::PositiveNumber);
  ex->add_option("--np", eo->np, "MPI ranks written into run.sh and README")->capture_default_str();
  ex->add_flag("--overwrite", eo->overwrite, "replace an export already in --out");
  ex->callback([eo] { guarded([&] { run_export(*eo); }); });

  auto io = std::make_shared<ImportOptions>();
  auto* im = dem.add_subcommand(
      "import-lammps",
      "Read the output of an exported deck (DIR/series.lammps, DIR/log.lammps, DIR/export.json) into gouge's "
      "series.csv layout (t,slip,V,mu,H,strain,step,contacts_per_particle,kinetic_energy) and a summary.json "
      "(mu_mean, H_mean with std and batch-means errors after run.transient_strain).");
  im->add_option("dir", io->dir, "directory written by export-lammps, after the LAMMPS run")->required();
  im->add_option("--out", io->out, "where series.csv and summary.json go (default: DIR)");
  im->callback([io] { guarded([&] { run_import(*io); }); });
}

}  // namespace gouge::cli
