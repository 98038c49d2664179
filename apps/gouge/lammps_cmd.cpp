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
#include <gouge/dem/steps.hpp>
#include <gouge/experiments/velocity_step.hpp>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "config.hpp"
#include "dem_output.hpp"
#include "dem_scene.hpp"
#include "dem_step_options.hpp"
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

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

// ----------------------------------------------------------------------------------------- export ----
std::string deck_header(const char* what) {
  std::ostringstream d;
  d << "# LAMMPS input deck written by `gouge dem export-lammps` (gouge " << gouge::version << ", git "
    << gouge::git_revision << ").\n"
    << "# " << what << "\n"
    << "# Units: LAMMPS lj = gouge's d = k = m = 1. Any variable below can be overridden: lmp -var NAME VALUE.\n"
    << "#\n"
    << "# Contact law: hooke normal (kn = k) with `damping velocity` (F_damp = -zeta v_n, a constant coefficient,\n"
    << "# as in gouge), normal force clamped at >= 0 (limit_damping); tangential linear_history (k_t, no tangential\n"
    << "# damping, Coulomb mu_e). Difference from gouge: at the Coulomb limit LAMMPS truncates the spring along its\n"
    << "# own direction, gouge puts the force opposite the slip velocity (docs/lammps.md). The tangential history\n"
    << "# of the prepared contacts is not carried over (a data file has no place for it): D = 0 at the start.\n"
    << "# Top wall: fix setforce zeroes the x, y force of the top grains (they keep vx = V, vy = 0 from the data\n"
    << "# file) and fix aveforce gives each the same z force (F_z - P L^2)/ntop; with equal masses M/ntop the wall\n"
    << "# moves rigidly with M Z'' = F_z - P L^2. Bottom-wall grains are not integrated (they stay at rest).\n\n";
  return d.str();
}

// The model's parameters as deck variables.
std::string model_variables(const dem::Scene& s, const json& e) {
  std::ostringstream d;
  d << "variable        data index " << data_name << "\n"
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
    << "   # H = <z of top grains> + hoff (gouge's H)\n\n";
  return d.str();
}

// The system: box, the prepared packing, the contact law.
std::string system_text() {
  std::ostringstream d;
  d << "units           lj\n"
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
       "limit_damping\n";
  return d.str();
}

// Neighbour lists, integration, the walls and the sampled quantities; slip is counted from v_x0.
std::string walls_text() {
  std::ostringstream d;
  d << "neighbor        ${skin} bin\n"
    << "neigh_modify    delay 0 every 1 check yes exclude type 2 2 exclude type 3 3 exclude type 2 3\n"
    << "timestep        ${dt}\n\n"
    << "fix             integrate_grains grains nve/sphere\n"
    << "fix             integrate_top top nve\n"
    << "variable        fext equal -${P}*${L}*${L}/${ntop}\n"
    << "fix             wallxy top setforce 0.0 0.0 NULL\n"
    << "fix             wallz top aveforce NULL NULL v_fext\n\n"
    << "variable        t equal time\n"
    << "variable        slip equal xcm(top,x)-v_x0\n"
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
    << "thermo_style    custom step time v_mu v_H v_cpa cpu\n"
    << "thermo          ${thermo_every}\n"
    << "thermo_modify   norm no flush yes\n";
  return d.str();
}

std::string deck_text(const dem::Scene& s, const json& e) {
  std::ostringstream d;
  d << deck_header("Shears the packing gouge prepared (data.gouge: type 1 gouge grains, 2 bottom wall, 3 top wall,\n"
                   "# velocities included) with gouge's contact model; writes series.lammps (one row per sample),\n"
                   "# read back by `gouge dem import-lammps DIR`.")
    << "variable        steps index " << e.at("shear_steps").get<std::int64_t>() << "            # shear steps\n"
    << "variable        sample index " << e.at("sample_every").get<std::int64_t>() << "           # sample every\n"
    << model_variables(s, e) << system_text() << "\n"
    << "variable        x0 equal $(xcm(top,x):%.17g)\n"
    << walls_text() << "\n"
    << "# Samples, gouge's series.csv columns: t slip V mu H strain contacts_per_particle kinetic_energy\n"
    << "fix             series all ave/time ${sample} 1 ${sample} v_t v_slip v_V v_mu v_H v_strain v_cpa v_ke file "
    << lammps_series_name << " format \" %.17g\"\n\n"
    << "run             ${steps}\n";
  return d.str();
}

// The velocity step (gouge dem step's protocol with step.branch = false, docs/velocity-step.md): shear at
// V_prepare, then at V1; then per realization a wait at V1 and a record after the switch to V2, each phase
// written every step (step slip mu H) to wait_R.lammps and record_R.lammps, and the switch back to V1.
std::string step_deck_text(const dem::Scene& s, const json& e) {
  const json& st = e.at("step");
  std::ostringstream d;
  d << deck_header("A velocity step on the packing gouge prepared (data.gouge: type 1 gouge grains, 2 bottom wall,\n"
                   "# 3 top wall): gouge dem step's protocol; writes wait_R.lammps and record_R.lammps (R = 1 .. the\n"
                   "# realizations; one row per step), read back by `gouge dem import-lammps DIR`.")
    << "variable        Vprep index " << num(st.at("V_prepare").get<double>()) << "\n"
    << "variable        V1 index " << num(st.at("V1").get<double>()) << "\n"
    << "variable        V2 index " << num(st.at("V2").get<double>()) << "\n"
    << "variable        prep_steps index " << st.at("prepare_steps").get<std::int64_t>()
    << "     # at V_prepare: prepare_strain H0 / V_prepare\n"
    << "variable        settle_steps index " << st.at("settle_steps").get<std::int64_t>()
    << "   # then at V1: max(wait_tau tau_guess, settle_slip / V1)\n"
    << "variable        wait_steps index " << st.at("wait_steps").get<std::int64_t>()
    << "     # at V1 before each switch (recorded)\n"
    << "variable        record_steps index " << st.at("record_steps").get<std::int64_t>()
    << "   # at V2 after each switch (recorded)\n"
    << "variable        realizations index " << st.at("realizations").get<std::int64_t>() << "\n"
    << model_variables(s, e) << system_text() << "\n"
    << "variable        x0 equal 0.0\n"
    << walls_text() << "\n"
    << "# 1. Preparation: shear at V_prepare, then at V1.\n"
    << "velocity        top set ${Vprep} 0.0 NULL units box\n"
    << "run             ${prep_steps}\n"
    << "velocity        top set ${V1} 0.0 NULL units box\n"
    << "run             ${settle_steps}\n\n"
    << "# 2. Realizations, successive steps on the one layer: wait at V1, switch to V2 and record, back to V1.\n"
    << "variable        r loop ${realizations}\n"
    << "label           realization\n"
    << "variable        x0 equal $(xcm(top,x):%.17g)\n"
    << "fix             phase all ave/time 1 1 1 v_slip v_mu v_H file wait_${r}.lammps format \" %.17g\"\n"
    << "run             ${wait_steps}\n"
    << "unfix           phase\n"
    << "velocity        top set ${V2} 0.0 NULL units box\n"
    << "variable        x0 equal $(xcm(top,x):%.17g)\n"
    << "fix             phase all ave/time 1 1 1 v_slip v_mu v_H file record_${r}.lammps format \" %.17g\"\n"
    << "run             ${record_steps}\n"
    << "unfix           phase\n"
    << "velocity        top set ${V1} 0.0 NULL units box\n"
    << "next            r\n"
    << "jump            SELF realization\n"
    << "print           \"gouge: velocity step complete\"\n";
  return d.str();
}

// What to run after LAMMPS: the import, and for a velocity step the refit that averages and fits.
std::string then_text(const json& e, const std::string& dir) {
  if (e.value("kind", "shear") == "velocity-step")
    return "gouge dem import-lammps " + dir + " && gouge dem step --refit " + dir + "   # records.json -> step.csv, fit.json";
  return "gouge dem import-lammps " + dir + "   # series.csv (t,slip,V,mu,H,...), summary.json";
}

std::string run_sh_text(const json& e, int np) {
  std::ostringstream r;
  r << "#!/bin/sh\n"
    << "# Run the exported scene in LAMMPS: NP MPI ranks (default " << np << "), LMP the executable (default lmp).\n"
    << "# Then: " << then_text(e, "\"$(dirname \"$0\")\"") << "\n"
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
    << "    mpirun -np " << np << " lmp -in " << deck_name << " -log log.lammps -screen none\n\n"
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
bool is_step_scene(const Config& cfg, const std::vector<std::string>& overrides) {
  for (const char* key : {"V1", "V2", "V_prepare", "prepare_strain", "wait_tau", "tau_coefficient", "record_tau", "samples",
                          "settle_slip", "branch", "ramp_tau", "wait_slip", "before_samples", "log_samples", "first_slip",
                          "realizations", "independent_seeds", "profile_bins", "momentum_balance"})
    if (cfg.has(std::string("step.") + key)) return true;
  return std::any_of(overrides.begin(), overrides.end(), [](const std::string& kv) { return kv.rfind("step.", 0) == 0; });
}

using dem::steps_for;  // the one time-to-steps rule (gouge/dem/steps.hpp)

// The parts of gouge dem step's protocol a LAMMPS deck does not do are refused, each by its key.
void check_exportable(const experiments::StepOptions& st) {
  // A branch needs a copy of the layer with its contact history. LAMMPS's copy is a restart file, and
  // LAMMPS 29 Sep 2021 (Debian 12) does not restore the granular history from it: measured on the tiny
  // scene, mu at the first step after read_restart is 0.292 against 0.334 continuing without it (docs/lammps.md).
  if (st.branch)
    throw InputError("key 'step.branch' = true is not exported to LAMMPS: allowed false (a branch needs a copy of "
                     "the layer with its contact history, which LAMMPS's write_restart/read_restart does not keep; the "
                     "deck runs the realizations as successive steps on one layer: --set step.branch=false)");
  if (st.ramp_tau != 0.0)
    throw InputError("key 'step.ramp_tau' = " + num(st.ramp_tau) +
                     " is not exported to LAMMPS: allowed 0 (the deck switches the wall velocity at once)");
  if (st.independent_seeds)
    throw InputError("key 'step.independent_seeds' = true is not exported to LAMMPS: allowed false (the deck shears "
                     "one prepared layer; export one scene per seed instead)");
}

void run_export(const ExportOptions& o) {
  std::optional<fs::path> file;
  if (!o.scene.empty()) file = o.scene;
  Config cfg = Config::load(file, o.overrides);
  const bool step = is_step_scene(cfg, o.overrides);
  std::optional<experiments::StepOptions> st;
  if (step) {
    st = read_step_options(cfg);
    try {
      experiments::validate(*st);
    } catch (const dem::InvalidParameter& e) {
      throw InputError(e.what());
    }
  }
  DemRunSpec spec = read_dem_scene(cfg, !step, o.overrides);  // a step scene has no [run] or [output]
  if (st) check_exportable(*st);
  const fs::path dir = o.out;
  if (fs::exists(dir) && !fs::is_directory(dir))
    throw InputError("--out '" + dir.string() + "' exists and is not a directory");
  if (fs::exists(dir / export_name) && !o.overwrite)
    throw InputError("output directory '" + dir.string() + "' already holds an export: pass --overwrite or choose another --out");
  if (o.np < 1) throw InputError("--np = " + std::to_string(o.np) + " is out of range: allowed >= 1");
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

  json e;
  e["format"] = "gouge-lammps-export-1";
  e["kind"] = step ? "velocity-step" : "shear";
  e["gouge_version"] = gouge::version;
  e["git_revision"] = gouge::git_revision;
  e["scene_file"] = o.scene;
  e["overrides"] = o.overrides;
  e["parameters"] = cfg.used();
  e["resolved"] = step ? json{{"scene", scene_json(spec.scene)}} : spec_json(spec);
  e["grains"] = ng;
  e["bottom_wall_grains"] = nb;
  e["top_wall_grains"] = nw - nb;
  e["wall_grains"] = nw;
  e["prepared_settled"] = settled;
  e["prepare_steps"] = sim.steps();
  e["H0"] = H0;
  e["H_offset"] = H0 - z_top_mean;
  e["mu0"] = sim.mu();
  e["dt"] = spec.scene.dt;
  e["P"] = spec.scene.P;
  e["V"] = spec.scene.V;
  e["m"] = spec.scene.m;
  e["L"] = spec.scene.L;
  std::int64_t total_steps = 0;
  if (st) {
    // gouge dem step sizes the run with tau_guess from the thickness after its preparation shear; the deck
    // is written before that shear, so tau_guess comes from H0 (the thickness after compression).
    const double tau = experiments::tau_guess(sim, *st), dt = spec.scene.dt;
    const std::int64_t wait = experiments::wait_steps(*st, tau, dt);
    std::int64_t record = 0;
    for (std::int64_t l : experiments::sample_steps(*st, tau, dt)) record += l;
    const std::int64_t prep = steps_for(st->prepare_strain * H0 / st->V_prepare, dt);
    const std::int64_t settle = steps_for(std::max(st->wait_tau * tau, st->settle_slip / st->V1), dt);
    e["step"] = {{"V1", st->V1},           {"V2", st->V2},           {"V_prepare", st->V_prepare},
                 {"branch", false},        {"tau_guess", tau},       {"prepare_steps", prep},
                 {"settle_steps", settle}, {"wait_steps", wait},     {"record_steps", record},
                 {"realizations", st->realizations}};
    total_steps = prep + settle + st->realizations * (wait + record);
    e["thermo_every"] = std::max<std::int64_t>(100, total_steps / 200);
  } else {
    const std::int64_t steps = shear_steps(spec, H0);
    total_steps = steps;
    e["shear_steps"] = steps;
    e["sample_every"] = spec.sample_every;
    e["thermo_every"] = std::max<std::int64_t>(spec.sample_every, steps / 100 / spec.sample_every * spec.sample_every);
    e["transient_strain"] = spec.transient_strain;
    e["series_columns"] = std::vector<std::string>(std::begin(series_columns), std::end(series_columns));
  }
  e["lammps_command"] = "mpirun -np " + std::to_string(o.np) + " lmp -in " + deck_name + " -log log.lammps -screen none";

  OutputSet out(dir);
  if (st) {
    out.open(deck_name) << step_deck_text(spec.scene, e);
    // `gouge dem step --refit` reads the scene from here after the import.
    if (file) out.open("scene.toml") << read_all(*file);
  } else {
    out.open(deck_name) << deck_text(spec.scene, e);
  }
  dem::write_lammps_data(out.open(data_name), sim,
                         "gouge dem export-lammps: prepared packing; types 1 gouge grain, 2 bottom wall, 3 top wall");
  out.open("run.sh") << run_sh_text(e, o.np);
  out.open("README") << readme_text(e, o.np);
  out.write_json(export_name, e);  // commit() renames them all into place together
  std::error_code ec;
  for (const char* stale : {"series.csv", "summary.json", "log.lammps", lammps_series_name, "records.json", "request.json",
                            "fit.json", "step.csv", "wait.csv"})
    fs::remove(dir / stale, ec);
  for (int r = 1; fs::exists(dir / ("wait_" + std::to_string(r) + ".lammps")); ++r)
    for (const char* phase : {"wait_", "record_"}) fs::remove(dir / (phase + std::to_string(r) + ".lammps"), ec);
  out.commit();
  fs::permissions(dir / "run.sh", fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                  fs::perm_options::add, ec);
  std::cout << "gouge dem export-lammps: " << ng << " grains + " << nw << " wall grains, H0 = " << H0 << ", "
            << total_steps << (step ? " steps (velocity step, " + std::to_string(st->realizations) + " realizations)"
                                    : std::string(" shear steps"))
            << " -> " << dir.string() << "\n  run: (cd " << dir.string() << " && " << e["lammps_command"].get<std::string>()
            << ")\n  then: " << then_text(e, dir.string()) << "\n";
}

// ----------------------------------------------------------------------------------------- import ----
struct LammpsLog {
  std::string version;        // "7 Jan 2022"
  double loop_seconds = NAN;  // "Loop time of X on N procs for S steps with A atoms"
  int procs = 0;
  std::int64_t loop_steps = 0;
  double total_seconds = 0.0;  // every run of the deck (a velocity step has many)
  std::int64_t total_steps = 0;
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
      log.total_seconds += log.loop_seconds;
      log.total_steps += log.loop_steps;
    }
  }
  return log;
}

// A table LAMMPS's fix ave/time writes: "step v1 .. vn" per line, '#' comment lines. A value that is not a
// number reads as NaN (LAMMPS writes "nan" or "inf" when a run blows up); the callers refuse those. When a
// second run appended to the file (the step goes back), only the last run's rows are kept.
struct LammpsTable {
  std::vector<std::int64_t> step;
  std::vector<std::vector<double>> rows;
};

LammpsTable read_lammps_table(const fs::path& path, std::size_t ncol, const std::string& columns) {
  LammpsTable t;
  std::ifstream in(path);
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
      throw InputError("'" + path.string() + "' line " + std::to_string(line_no) + " has " + std::to_string(v.size()) +
                       " values after the step; allowed: " + std::to_string(ncol) + " (" + columns + ")");
    if (!t.step.empty() && step <= t.step.back()) {  // a second run appended to the file: keep the last
      t.rows.clear();
      t.step.clear();
    }
    t.step.push_back(step);
    t.rows.push_back(std::move(v));
  }
  return t;
}

// The first non-finite value of a table: the run blew up.
void refuse_non_finite(const LammpsTable& t, const fs::path& path) {
  for (std::size_t r = 0; r < t.rows.size(); ++r)
    for (double v : t.rows[r])
      if (!std::isfinite(v))
        throw RunFailure("the LAMMPS series has a non-finite value at step " + std::to_string(t.step[r]) + " ('" +
                         path.string() + "'): the run blew up");
}

// One phase of a realization as the step deck writes it: "step slip mu H" per row, the first row at the
// phase's start (fix ave/time writes the setup step), then one per step.
experiments::StepSeries read_phase(const fs::path& path, std::int64_t steps) {
  if (!fs::exists(path))
    throw InputError("'" + path.string() + "' does not exist: the LAMMPS run did not finish (see log.lammps)");
  const LammpsTable t = read_lammps_table(path, 3, "slip mu H");
  refuse_non_finite(t, path);
  const auto want = static_cast<std::size_t>(steps) + 1;
  if (t.step.size() != want)
    throw InputError("'" + path.string() + "' has " + std::to_string(t.step.size()) + " rows; export.json expects " +
                     std::to_string(want) + " (the start and " + std::to_string(steps) +
                     " steps): the LAMMPS run did not finish, or the deck's step counts were overridden");
  experiments::StepSeries s;
  for (std::size_t i = 0; i < t.step.size(); ++i) {
    if (t.step[i] != t.step[0] + static_cast<std::int64_t>(i))
      throw InputError("'" + path.string() + "': row " + std::to_string(i + 1) + " is step " + std::to_string(t.step[i]) +
                       ", allowed " + std::to_string(t.step[0] + static_cast<std::int64_t>(i)) + " (one row per step)");
    s.slip.push_back(t.rows[i][0]);
    s.mu.push_back(t.rows[i][1]);
    s.H.push_back(t.rows[i][2]);
  }
  return s;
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
  Config cfg = Config::load(scene_file, overrides);
  const experiments::StepOptions options = read_step_options(cfg);
  const DemRunSpec spec = read_dem_scene(cfg, false, overrides);
  const double tau = st.at("tau_guess").get<double>(), dt = spec.scene.dt;
  std::int64_t record_steps = 0;
  for (std::int64_t l : experiments::sample_steps(options, tau, dt)) record_steps += l;
  const std::int64_t wait_steps = experiments::wait_steps(options, tau, dt);
  if (wait_steps != st.at("wait_steps").get<std::int64_t>() || record_steps != st.at("record_steps").get<std::int64_t>() ||
      options.realizations != st.at("realizations").get<int>())
    throw InputError("'" + (dir / "scene.toml").string() + "' with the export's overrides gives " +
                     std::to_string(options.realizations) + " realizations of " + std::to_string(wait_steps) + " + " +
                     std::to_string(record_steps) + " steps; export.json has " + st.at("realizations").dump() + " of " +
                     st.at("wait_steps").dump() + " + " + st.at("record_steps").dump() +
                     " (the scene was edited after the export): restore it or export again");

  std::vector<experiments::StepRecord> records;
  for (int r = 1; r <= options.realizations; ++r) {
    const auto wait = read_phase(dir / ("wait_" + std::to_string(r) + ".lammps"), wait_steps);
    const auto after = read_phase(dir / ("record_" + std::to_string(r) + ".lammps"), record_steps);
    records.push_back(experiments::record_from_steps(options, tau, dt, wait, after));
  }
  const LammpsLog log = read_log(dir / "log.lammps");

  // records.json as gouge dem step writes it (records, tau_guess, wall_seconds), plus where it came from.
  json rj{{"records", json::array()},
          {"tau_guess", tau},
          {"wall_seconds", log.total_seconds},
          {"engine", "lammps"},
          {"lammps_version", log.version},
          {"mpi_ranks", log.procs},
          {"lammps_steps", log.total_steps},
          {"export_git_revision", e.at("git_revision")},
          {"import_git_revision", gouge::git_revision},
          {"H0", e.at("H0")},
          {"prepared_settled", e.at("prepared_settled")}};
  for (const auto& rec : records)
    rj["records"].push_back({{"x", rec.x},
                             {"mu", rec.mu},
                             {"H", rec.H},
                             {"mu_before", rec.mu_before},
                             {"H_before", rec.H_before},
                             {"profile", rec.profile},
                             {"wait_x", rec.wait_x},
                             {"wait_mu", rec.wait_mu},
                             {"wait_H", rec.wait_H}});
  // The refit reads the scene and these overrides again; no velocity profiles were recorded.
  std::vector<std::string> refit_overrides = overrides;
  if (options.profile_bins > 0) refit_overrides.push_back("step.profile_bins=0");

  OutputSet out(out_dir);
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
  if (e.value("kind", "shear") == "velocity-step") return run_import_step(dir, out_dir, e);
  const fs::path series_path = dir / lammps_series_name;
  if (!fs::exists(series_path))
    throw InputError("'" + series_path.string() + "' does not exist: run the deck first (" + (dir / "run.sh").string() + ")");

  const std::size_t ncol = std::size(series_columns);
  const auto steps = e.at("shear_steps").get<std::int64_t>();
  const double H0 = e.at("H0").get<double>();
  const double transient = e.at("transient_strain").get<double>();
  const LammpsTable table =
      read_lammps_table(series_path, ncol, "t slip V mu H strain contacts_per_particle kinetic_energy");
  const std::vector<std::vector<double>>& rows = table.rows;
  const std::vector<std::int64_t>& row_steps = table.step;
  // fix ave/time writes on multiples of sample_every only, so the last row is at the last such step (gouge dem
  // run also writes the step N itself; up to sample_every - 1 steps of the end are not sampled here).
  const auto every = e.at("sample_every").get<std::int64_t>();
  const std::int64_t last_sample = steps / every * every;
  if (rows.empty() || row_steps.back() < last_sample)
    throw InputError("'" + series_path.string() + "' ends at step " +
                     std::to_string(row_steps.empty() ? 0 : row_steps.back()) + "; export.json expects samples up to step " +
                     std::to_string(last_sample) + " of shear_steps = " + std::to_string(steps) +
                     " (the LAMMPS run did not finish: see " + (dir / "log.lammps").string() + ")");
  refuse_non_finite(table, series_path);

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
      "and records mu and H every step. Contact-model differences: docs/lammps.md.");
  add_scene_options(*ex, eo->scene, eo->overrides,
                    "scene file (TOML): a `gouge dem run` scene ([run] sets the shear length and sampling; profile "
                    "and snapshots are not exported) or a `gouge dem step` scene ([step] keys)");
  ex->add_option("--out", eo->out, "output directory")->required();
  ex->add_option("--threads", eo->threads, "OpenMP threads for gouge's preparation")->check(CLI::PositiveNumber);
  ex->add_option("--np", eo->np, "MPI ranks written into run.sh and README")->capture_default_str();
  ex->add_flag("--overwrite", eo->overwrite, "replace an export already in --out");
  ex->callback([eo] { with_dem_errors("lammps", [&] { run_export(*eo); }); });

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
  im->callback([io] { with_dem_errors("lammps", [&] { run_import(*io); }); });
}

}  // namespace gouge::cli
