// SPDX-License-Identifier: MIT
// A scene as a LAMMPS deck directory (see lammps_export.hpp). gouge prepares the scene itself (experiments::prepare,
// the same insertion, walls and compression as `gouge dem run`) and writes the prepared packing as a LAMMPS data
// file, so both engines shear the same initial state and H means the same thing.
#include "gouge/io/lammps_export.hpp"

#include <algorithm>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "gouge/dem/errors.hpp"
#include "gouge/dem/simulation.hpp"
#include "gouge/experiments/prepare.hpp"
#include "gouge/io/config.hpp"
#include "gouge/io/dem_scene.hpp"
#include "gouge/io/output.hpp"
#include "gouge/lammps/lammps.hpp"
#include "gouge/lammps/readme.hpp"
#include "gouge_version.hpp"

namespace gouge::io {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string writer() {
  return std::string("`gouge dem export-lammps` (gouge ") + gouge::version + ", git " + gouge::git_revision + ")";
}

// A velocity-step scene has a [step] section; the deck then runs gouge dem step's protocol.
bool is_step_scene(const Config& cfg, const std::vector<std::string>& overrides) {
  for (const char* key : {"V1", "V2", "V_prepare", "prepare_strain", "wait_tau", "tau_coefficient", "record_tau", "samples",
                          "settle_slip", "branch", "ramp_tau", "wait_slip", "before_samples", "log_samples", "first_slip",
                          "realizations", "independent_seeds", "profile_bins", "momentum_balance"})
    if (cfg.has(std::string("step.") + key)) return true;
  return std::any_of(overrides.begin(), overrides.end(), [](const std::string& kv) { return kv.rfind("step.", 0) == 0; });
}

// A scene with every check a deck needs passed: its keys, its contact model, the options a deck runs.
struct Plan {
  Config cfg;
  std::optional<experiments::StepOptions> step;
  DemRunSpec spec;
};

Plan plan(const LammpsExportRequest& r, const LammpsNotes& notes) {
  std::optional<fs::path> file;
  if (!r.scene.empty()) file = r.scene;
  Plan p{Config::load(file, r.overrides), std::nullopt, {}};
  const bool step = is_step_scene(p.cfg, r.overrides);
  if (step) {
    p.step = read_step_options(p.cfg);
    try {
      experiments::validate(*p.step);
    } catch (const dem::InvalidParameter& e) {
      throw with_context("", e);
    }
  }
  p.spec = read_dem_scene(p.cfg, !step, r.overrides);  // a step scene has no [run] or [output]
  if (p.step) try {
      lammps::check_exportable(*p.step);
    } catch (const lammps::UnsupportedOption& e) {
      throw InputError("key 'step." + e.field + "' = " + e.value + " is not exported to LAMMPS: allowed " + e.allowed +
                           " (" + e.reason + ")",
                       "step." + e.field, e.value, e.allowed);
    }
  if (fs::exists(r.out) && !fs::is_directory(r.out))
    throw InputError("--out '" + r.out.string() + "' exists and is not a directory");
  if (fs::exists(r.out / lammps_export_file_name) && !r.overwrite)
    throw InputError("output directory '" + r.out.string() +
                     "' already holds an export: pass --overwrite or choose another --out");
  if (r.np < 1) throw InputError("--np = " + std::to_string(r.np) + " is out of range: allowed >= 1");
  try {
    lammps::check_exportable(p.spec.scene);  // a deck of the scene's own contact model, or none
  } catch (const lammps::UnsupportedModel& e) {
    throw InputError("key 'contact." + e.field + "' = " + e.value + " is not exported to LAMMPS: allowed " + e.allowed +
                         " (" + e.reason + "): --set contact." + e.field + "=" + e.allowed +
                         " runs the same rule in both engines",
                     "contact." + e.field, e.value, e.allowed);
  }
  if (!notes) return p;
  if (!step && (p.spec.profile || p.spec.snapshots))
    notes(std::string("note: output.profile and output.snapshots are not exported (the deck writes the series only; "
                      "add a LAMMPS dump to ") +
          lammps::deck_file_name + " for snapshots)");
  if (p.step && p.step->profile_bins > 0)
    notes(
        "note: step.profile_bins is not exported (the deck records mu and H only); the imported run has no velocity "
        "profiles");
  if (p.step && p.step->momentum_balance)
    notes(
        "note: step.momentum_balance is not exported (the deck records mu and H only); the imported run has no "
        "mu_bottom or v_mean");
  return p;
}

}  // namespace

std::string lammps_then_text(bool step, const std::string& dir) {
  if (step)
    return "gouge dem import-lammps " + dir + " && gouge dem step --refit " + dir +
           "   # records.json -> step.csv, fit.json";
  return "gouge dem import-lammps " + dir + "   # series.csv (t,slip,V,mu,H,...), summary.json";
}

LammpsExport export_lammps(const LammpsExportRequest& r, const LammpsNotes& notes) {
  const Plan p = plan(r, notes);
  const dem::Scene& scene = p.spec.scene;
  const bool step = p.step.has_value();
  dem::Simulation sim = [&] {
    try {
      return dem::Simulation(scene);
    } catch (const dem::InvalidParameter& e) {
      throw with_context("the scene cannot be built: ", e);
    }
  }();
  bool settled = false;
  try {
    settled = experiments::prepare(sim).settled;
  } catch (const dem::PhysicsFailure& e) {
    throw dem::PhysicsFailure(std::string("DEM preparation blew up: ") + e.what());
  }
  std::ostringstream max_time;
  max_time << scene.prepare_max_time;
  if (!settled && notes)
    notes("warning: preparation did not meet the settle criteria within preparation.max_time = " + max_time.str() +
          "; exporting anyway (export.json records prepared_settled = false)");

  const lammps::Layer layer = lammps::layer_of(sim);
  LammpsExport x{layer.grains, layer.bottom_wall_grains + layer.top_wall_grains, layer.H0, 0, 0, lammps::run_command(r.np)};
  json e;
  e["format"] = "gouge-lammps-export-1";
  e["kind"] = step ? "velocity-step" : "shear";
  e["gouge_version"] = gouge::version;
  e["git_revision"] = gouge::git_revision;
  e["scene_file"] = r.scene;
  e["overrides"] = r.overrides;
  e["parameters"] = p.cfg.used();
  e["resolved"] = step ? json{{"scene", scene_json(scene)}} : spec_json(p.spec);
  e["grains"] = layer.grains;
  e["bottom_wall_grains"] = layer.bottom_wall_grains;
  e["top_wall_grains"] = layer.top_wall_grains;
  e["wall_grains"] = x.wall_grains;
  e["prepared_settled"] = settled;
  e["prepare_steps"] = sim.steps();
  e["H0"] = layer.H0;
  e["H_offset"] = layer.H_offset;
  e["mu0"] = sim.mu();
  e["dt"] = scene.dt;
  e["P"] = scene.P;
  e["V"] = scene.V;
  e["m"] = scene.m;
  e["L"] = scene.L;
  const lammps::ReadmeInfo readme{writer(), settled, r.np, lammps_then_text(step, "."), lammps_export_file_name};
  std::string deck, text;
  if (step) {
    const lammps::StepRun run = lammps::step_run(sim, *p.step);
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
    x.total_steps = s.total_steps();
    x.realizations = s.realizations;
    e["thermo_every"] = run.thermo_every;
    deck = lammps::step_deck(layer, run, {writer(), "`gouge dem import-lammps DIR`"});
    text = lammps::step_readme(layer, run, readme);
  } else {
    const lammps::ShearRun run = lammps::shear_run(shear_steps(p.spec, layer.H0), p.spec.sample_every);
    x.total_steps = run.steps;
    e["shear_steps"] = run.steps;
    e["sample_every"] = run.sample_every;
    e["thermo_every"] = run.thermo_every;
    e["transient_strain"] = p.spec.transient_strain;
    e["series_columns"] = std::vector<std::string>(lammps::series_columns.begin(), lammps::series_columns.end());
    deck = lammps::shear_deck(layer, run, {writer(), "`gouge dem import-lammps DIR`"});
    text = lammps::shear_readme(layer, run, readme);
  }
  e["lammps_command"] = x.lammps_command;

  const fs::path& dir = r.out;
  OutputSet out(dir);
  out.open(lammps::deck_file_name) << deck;
  if (step && !r.scene.empty()) out.open("scene.toml") << read_file(r.scene);  // `gouge dem step --refit` reads it
  lammps::write_data(out.open(lammps::data_file_name), sim,
                     "gouge dem export-lammps: prepared packing; types 1 gouge grain, 2 bottom wall, 3 top wall");
  out.open("run.sh") << lammps::run_script(r.np, lammps_then_text(step, "\"$(dirname \"$0\")\""));
  out.open("README") << text;
  out.write_json(lammps_export_file_name, e);  // commit() renames them all into place together
  std::error_code ec;
  for (const char* stale : {"series.csv", "summary.json", lammps::log_file_name, lammps::series_file_name, "records.json",
                            "request.json", "fit.json", "step.csv", "wait.csv"})
    fs::remove(dir / stale, ec);
  for (int k = 1; fs::exists(dir / lammps::wait_file_name(k)); ++k)
    for (const std::string& phase : {lammps::wait_file_name(k), lammps::record_file_name(k)}) fs::remove(dir / phase, ec);
  out.commit();
  fs::permissions(dir / "run.sh", fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                  fs::perm_options::add, ec);
  return x;
}

}  // namespace gouge::io
