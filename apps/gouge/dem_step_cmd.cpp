// SPDX-License-Identifier: MIT
// `gouge dem step`: the velocity-step experiment (Hatano 2009 Fig. 1) with ensemble average and fits;
// checkpointed after the preparation and after every realization, resumable with --resume DIR.
#include <omp.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>
#include <gouge/analysis/fits.hpp>
#include <gouge/dem/errors.hpp>
#include <gouge/dem/simulation.hpp>
#include <gouge/experiments/step_run.hpp>
#include <gouge/experiments/velocity_step.hpp>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include <gouge/io/config.hpp>
#include <gouge/io/dem_scene.hpp>
#include "errors.hpp"
#include "gouge_version.hpp"
#include <gouge/io/output.hpp>
#include <gouge/io/step_records.hpp>

namespace gouge::cli {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct StepCliOptions {
  std::string scene;
  std::vector<std::string> overrides;
  std::string out = "out/step";
  std::optional<int> threads;
  std::string resume;
  std::string refit;
  bool quick = false;
};

// --quick: a small layer and a short protocol that shows a velocity step within minutes on a laptop
// (L = 6 d, H ≈ 6 d, P = 1e-2, tau_guess ~ 60; V1 = 1e-3 -> V2 = 1e-2, 4 realizations). These keys
// take precedence over a scene file's; --set takes precedence over them.
const std::vector<std::string> quick_overrides{
    "geometry.L=6",        "geometry.H=6",        "loading.P=1e-2",      "preparation.max_time=3000",
    "step.V1=1e-3",        "step.V2=1e-2",        "step.V_prepare=1e-2", "step.prepare_strain=0.3",
    "step.wait_tau=4",     "step.wait_slip=0.3",  "step.record_tau=6",   "step.samples=40",
    "step.log_samples=20", "step.realizations=4", "step.profile_bins=6"};

// Where a failed run stands: what of it is kept (the checkpoint, if one was written) or that nothing is.
std::string kept(const fs::path& dir, std::size_t completed, int realizations) {
  if (!fs::exists(dir / "step.checkpoint")) return "nothing is kept: no realization was completed";
  std::ostringstream os;
  os << (dir / "step.checkpoint").string() << " keeps ";
  if (completed == 0)
    os << "the prepared layer, no realization was completed";
  else
    os << "the " << completed << " of " << realizations << " realizations completed";
  os << "; `gouge dem step --resume " << dir.string() << "` continues from it";
  return os.str();
}

void run_step(const StepCliOptions& cli) {
  fs::path dir = cli.out;
  std::vector<std::string> overrides = cli.overrides;
  std::optional<fs::path> scene_file;
  json request;
  const std::string& again = !cli.refit.empty() ? cli.refit : cli.resume;  // an existing run directory
  const std::string flag = cli.refit.empty() ? "--resume" : "--refit";
  if (!cli.resume.empty() && !cli.refit.empty()) throw InputError("--resume and --refit exclude each other");
  if (!again.empty()) {
    dir = again;
    if (!fs::exists(dir / "request.json"))
      throw InputError(flag + " '" + dir.string() + "': no request.json in it (not a gouge dem step directory)");
    request = io::read_run_json(dir / "request.json", flag, dir.string());
    try {
      overrides = request.at("overrides").get<std::vector<std::string>>();
    } catch (const json::exception& e) {
      throw InputError(flag + " '" + dir.string() + "': request.json lacks its overrides (" + e.what() + ")");
    }
    scene_file = dir / "scene.toml";
    if (!fs::exists(*scene_file)) scene_file.reset();
  } else if (!cli.scene.empty()) {
    scene_file = cli.scene;
  }
  if (cli.quick && again.empty()) overrides.insert(overrides.begin(), quick_overrides.begin(), quick_overrides.end());
  io::ResolvedStep step = io::resolve_step_scene(scene_file, overrides);
  const experiments::StepOptions& options = step.options;
  const dem::Scene& scene = step.spec.scene;
  const int threads = select_dem_threads(cli.threads);

  if (again.empty()) {
    if (fs::exists(dir / "fit.json") || fs::exists(dir / "step.checkpoint"))
      throw InputError("--out '" + dir.string() + "' already holds a step run (fit.json or step.checkpoint): use --resume " +
                       dir.string() + " or another --out");
    io::make_output_dir(dir);
    if (scene_file) fs::copy_file(*scene_file, dir / "scene.toml", fs::copy_options::overwrite_existing);
    io::atomic_write(dir / "request.json", json{{"scene", cli.scene}, {"overrides", overrides}}.dump(2) + "\n");
  }

  const auto start = std::chrono::steady_clock::now();
  experiments::StepRunState state;
  double seconds_before = 0.0;
  json records_extra = json::object();  // a refit keeps records.json's other keys (e.g. an import's engine)
  if (!cli.refit.empty()) {  // the recorded realizations of a finished run: average and fit again
    if (!fs::exists(dir / "records.json"))
      throw InputError("--refit '" + dir.string() + "': no records.json in it (a run finished by this version writes it)");
    const json j = io::read_run_json(dir / "records.json", flag, dir.string());
    try {
      for (const auto& r : j.at("records")) state.records.push_back(io::step_record_from_json(r));
      state.tau_guess = j.at("tau_guess").get<double>();
    } catch (const json::exception& e) {
      throw InputError("--refit '" + dir.string() + "': records.json lacks what a record holds (" + e.what() + ")");
    }
    seconds_before = j.value("wall_seconds", 0.0);
    records_extra = j;
    for (const char* own : {"records", "tau_guess", "wall_seconds"}) records_extra.erase(own);
    if (static_cast<int>(state.records.size()) != options.realizations)
      throw InputError("--refit '" + dir.string() + "': records.json holds " + std::to_string(state.records.size()) +
                       " realizations, the scene asks for " + std::to_string(options.realizations));
  } else if (!cli.resume.empty() && fs::exists(dir / "step.checkpoint")) {
    state = io::load_step_checkpoint(dir, seconds_before);
  }
  auto elapsed = [&] { return seconds_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  const bool show = progress_on_terminal();
  experiments::StepRunEvents events;
  events.checkpoint = [&](const experiments::StepRunState& s) {
    json j{{"records", json::array()}, {"wall_seconds", elapsed()}, {"tau_guess", s.tau_guess}, {"has_sim", s.layer.has_value()}};
    for (const auto& r : s.records) j["records"].push_back(io::step_record_json(r));
    io::save_step_checkpoint(dir, j, s.layer ? &*s.layer : nullptr);
  };
  if (show)
    events.progress = [&](experiments::StepPhase phase, const experiments::StepRunState& s) {
      const double t = elapsed();
      const int done = static_cast<int>(s.records.size());
      std::cerr << "\r\033[K[gouge dem step] " << (phase == experiments::StepPhase::preparing ? "preparing" : "recording")
                << "  realizations " << done << "/" << options.realizations << "  elapsed " << static_cast<long>(t) << " s";
      if (done > 0) std::cerr << "  ETA " << static_cast<long>(t / done * (options.realizations - done)) << " s";
      std::cerr << std::flush;
    };
  try {
    experiments::run_realizations(scene, options, state, events);
  } catch (const experiments::StepRunFailure& e) {
    if (show) std::cerr << "\n";
    throw RunFailure(std::string(e.what()) + " (" + kept(dir, state.records.size(), options.realizations) + ")");
  }
  if (show) std::cerr << "\r\033[K";
  const std::vector<experiments::StepRecord>& records = state.records;
  const double tau_guess = state.tau_guess;

  const experiments::StepCurve curve = experiments::average(records, options.profile_bins);
  io::OutputSet out(dir);
  auto& csv = out.open("step.csv");
  const bool momentum = !curve.mu_bottom.empty();  // extra columns only when measured
  csv << "x,mu,mu_err,H,H_err" << (momentum ? ",mu_bottom,mu_bottom_err,v_mean,v_mean_err" : "") << "\n";
  for (std::size_t k = 0; k < curve.x.size(); ++k) {
    csv << curve.x[k] << ',' << curve.mu[k] << ',' << curve.mu_err[k] << ',' << curve.H[k] << ',' << curve.H_err[k];
    if (momentum)
      csv << ',' << curve.mu_bottom[k] << ',' << curve.mu_bottom_err[k] << ',' << curve.v_mean[k] << ',' << curve.v_mean_err[k];
    csv << '\n';
  }
  if (options.profile_bins > 0) {
    auto& prof = out.open("profile.csv");
    prof << "x,z,vx_over_V2\n";
    for (std::size_t k = 0; k < curve.profile.size(); ++k)
      for (std::size_t b = 0; b < curve.profile_z.size(); ++b)
        prof << curve.x[k] << ',' << curve.profile_z[b] << ',' << curve.profile[k][b] << '\n';
  }
  if (cli.refit.empty()) {  // a refit leaves the records (and their wall_seconds, the run's cost) as they are
    json rj = records_extra;
    rj["records"] = json::array();
    rj["tau_guess"] = tau_guess;
    rj["wall_seconds"] = elapsed();
    for (const auto& r : records) rj["records"].push_back(io::step_record_json(r));
    out.write_json("records.json", rj);  // the raw realizations: `gouge dem step --refit DIR` fits them again
  }
  auto& wait_csv = out.open("wait.csv");
  wait_csv << "x,mu,mu_err,H,H_err\n";
  for (std::size_t k = 0; k < curve.wait_x.size(); ++k)
    wait_csv << curve.wait_x[k] << ',' << curve.wait_mu[k] << ',' << curve.wait_mu_err[k] << ',' << curve.wait_H[k] << ','
             << curve.wait_H_err[k] << '\n';
  experiments::StepFit fit;
  try {
    fit = experiments::fit_step(curve, options.V2, tau_guess);
  } catch (const analysis::FitError& e) {
    out.commit();  // the averaged curves are complete data; only the fit failed
    throw RunFailure(std::string("velocity step fit: ") + e.what() + " (step.csv is written; fit.json is not)");
  }
  const experiments::StepSummary sum = experiments::summarize_step(records, curve, fit, options, scene);
  // The revision that ran the DEM (a refit keeps it; git_revision is the one that fitted).
  std::string run_revision = gouge::git_revision;
  if (!cli.refit.empty() && fs::exists(dir / "fit.json")) {
    const json o = io::read_run_json(dir / "fit.json", flag, dir.string());
    run_revision = o.value("run_git_revision", o.value("git_revision", run_revision));
  }
  const auto nullable = [&](bool ok, double v) { return ok ? json(v) : json(nullptr); };
  const bool two = fit.mu_two_ok;
  json j{{"V1", options.V1},
         {"V2", options.V2},
         {"P", scene.P},
         {"H", fit.H.y_inf},
         {"Dc_mu", fit.mu.D_c},
         {"Dc_mu_err", fit.mu.D_c_err},
         {"Dc_H", fit.H.D_c},
         {"Dc_H_err", fit.H.D_c_err},
         {"tau", fit.tau_mu},
         {"tau_err", fit.tau_mu_err},
         {"tau_H", fit.tau_H},
         {"tau_H_err", fit.tau_H_err},
         {"tau_guess", fit.tau_guess},
         {"mu1", fit.mu.y0},
         {"mu1_err", fit.mu.y0_err},
         {"mu2", fit.mu.y_inf},
         {"mu2_err", fit.mu.y_inf_err},
         {"H1", fit.H.y0},
         {"H1_err", fit.H.y0_err},
         {"H2", fit.H.y_inf},
         {"H2_err", fit.H.y_inf_err},
         {"mu_before", curve.mu_before},
         {"mu_before_err", sum.mu_before_err},
         {"H_before_err", sum.H_before_err},
         {"H_before", curve.H_before},
         {"mu_wait_drift", sum.mu_wait_drift.mean},
         {"mu_wait_drift_err", sum.mu_wait_drift.err},
         {"H_wait_drift", sum.H_wait_drift.mean},
         {"H_wait_drift_err", sum.H_wait_drift.err},
         {"wait_slip", sum.wait_slip},
         {"I1", sum.I1},
         {"I2", sum.I2},
         {"realizations", curve.realizations},
         {"fit_mu", {{"chi2", fit.mu.quality.chi2}, {"dof", fit.mu.quality.dof}, {"r_squared", fit.mu.quality.r_squared},
                     {"resolved", sum.mu_resolved}}},
         {"fit_H", {{"chi2", fit.H.quality.chi2}, {"dof", fit.H.quality.dof}, {"r_squared", fit.H.quality.r_squared},
                    {"resolved", sum.H_resolved}}},
         {"x_peak", fit.x_peak},
         {"Dc_mu_peak", fit.mu_peak.D_c},
         {"Dc_mu_peak_err", fit.mu_peak.D_c_err},
         {"tau_peak", fit.tau_mu_peak},
         {"tau_peak_err", fit.tau_mu_peak_err},
         {"mu_peak", fit.mu_peak.y0},
         {"fit_mu_peak", {{"chi2", fit.mu_peak.quality.chi2}, {"dof", fit.mu_peak.quality.dof}, {"r_squared", fit.mu_peak.quality.r_squared},
                          {"mu1", fit.mu_peak.y0}, {"mu2", fit.mu_peak.y_inf}, {"mu2_err", fit.mu_peak.y_inf_err},
                          {"resolved", sum.mu_peak_resolved}}},
         {"fit_mu_two", io::two_relaxation_json(fit, curve)},
         {"Dc_mu_slow", nullable(two, fit.mu_two.D_slow)},
         {"Dc_mu_slow_err", nullable(two, fit.mu_two.D_slow_err)},
         {"Dc_mu_fast", nullable(two, fit.mu_two.D_fast)},
         {"Dc_mu_fast_err", nullable(two, fit.mu_two.D_fast_err)},
         {"tau_slow", nullable(two, fit.tau_mu_slow)},
         {"tau_slow_err", nullable(two, fit.tau_mu_slow_err)},
         {"weighted", curve.realizations > 1},
         {"wall_seconds", cli.refit.empty() ? elapsed() : seconds_before},  // the DEM run's cost, also after a refit
         {"threads", threads},
         {"seed", scene.seed},
         {"scene", io::scene_json(scene)},
         {"parameters", step.cfg.used()},
         {"scene_file", again.empty() ? cli.scene : request.value("scene", std::string())},
         {"overrides", overrides},
         {"gouge_version", gouge::version},
         {"git_revision", gouge::git_revision},
         {"run_git_revision", run_revision}};
  // The momentum balance (step.momentum_balance; on a refit, whenever the records have it): its keys
  // only when measured.
  if (momentum) {
    const bool m = fit.has_momentum;
    const json mb{{"Dc_mu_bottom", nullable(m, fit.mu_bottom.D_c)},
                  {"Dc_mu_bottom_err", nullable(m, fit.mu_bottom.D_c_err)},
                  {"tau_mu_bottom", nullable(m, fit.mu_bottom.D_c / options.V2)},
                  {"tau_mu_bottom_err", nullable(m, fit.mu_bottom.D_c_err / options.V2)},
                  {"mu_bottom_before", curve.mu_bottom_before},
                  {"fit_mu_bottom", m ? io::relaxation_json(fit.mu_bottom, sum.mu_bottom_resolved, "mu") : json(nullptr)},
                  {"Dc_v", nullable(m, fit.v_mean.D_c)},
                  {"Dc_v_err", nullable(m, fit.v_mean.D_c_err)},
                  {"v_mean_before", curve.v_mean_before},
                  {"fit_v_mean", m ? io::relaxation_json(fit.v_mean, sum.v_mean_resolved, "v") : json(nullptr)}};
    j.update(mb);
  }
  // Errors over realizations (delete-one jackknife): they include the correlation along each record and
  // the spread between realizations that the fit's per-sample weights leave out.
  const experiments::StepJackknife jk = experiments::jackknife_step(records, options.V2, tau_guess);
  const auto opt = [](const std::optional<double>& e) { return e ? json(*e) : json(nullptr); };
  j["jackknife"] = {{"realizations", jk.realizations},     {"Dc_mu_err", opt(jk.Dc_mu_err)},
                    {"Dc_H_err", opt(jk.Dc_H_err)},         {"Dc_mu_peak_err", opt(jk.Dc_mu_peak_err)},
                    {"Dc_mu_slow_err", opt(jk.Dc_mu_slow_err)}, {"mu2_err", opt(jk.mu2_err)},
                    {"H2_err", opt(jk.H2_err)}};
  if (momentum) {
    j["jackknife"]["Dc_mu_bottom_err"] = opt(jk.Dc_mu_bottom_err);
    j["jackknife"]["Dc_v_err"] = opt(jk.Dc_v_err);
  }
  if (records_extra.contains("engine")) j["engine"] = records_extra["engine"];  // who ran the DEM (gouge dem import-lammps)
  out.write_json("fit.json", j);
  out.commit();
  std::error_code ec;
  fs::remove(dir / "step.checkpoint", ec);
  std::cout << "velocity step " << options.V1 << " -> " << options.V2 << ": D_c(mu) = " << fit.mu.D_c << " +- " << fit.mu.D_c_err
            << ", D_c(H) = " << fit.H.D_c << " +- " << fit.H.D_c_err << ", tau = " << fit.tau_mu << " +- " << fit.tau_mu_err
            << " (" << curve.realizations << " realizations) -> " << (dir / "fit.json").string() << "\n";
  if (jk.Dc_mu_err && jk.Dc_H_err)
    std::cout << "  errors over realizations (jackknife): D_c(mu) +- " << *jk.Dc_mu_err << ", D_c(H) +- " << *jk.Dc_H_err
              << "\n";
}

}  // namespace

void add_dem_step_command(CLI::App& dem) {
  auto opts = std::make_shared<StepCliOptions>();
  CLI::App* cmd = dem.add_subcommand("step", "Velocity step V1 -> V2: mu(x) and H(x) after the switch, averaged and fitted");
  cmd->add_option("scene", opts->scene, "Scene TOML (dem run keys plus [step] keys)");
  cmd->add_option("--set", opts->overrides, "Override a scene key: KEY=VALUE (repeatable)");
  cmd->add_option("--out", opts->out, "Output directory (default out/step)");
  cmd->add_option("--threads", opts->threads, "OpenMP threads (default: OMP_NUM_THREADS, else 1; see docs/bench-dem.md)")->transform(thread_count());
  cmd->add_option("--resume", opts->resume, "Continue the interrupted run in DIR");
  cmd->add_flag("--quick", opts->quick,
                 "A small layer and short protocol that show a velocity step in minutes (scene optional, "
                 "--set overrides it); default --out out/step_quick");
  cmd->add_option("--refit", opts->refit, "Average and fit the recorded realizations of the finished run in DIR again");
  cmd->footer(io::step_keys_help() + "\n" + io::dem_keys_help());
  cmd->callback([opts, cmd] {
    if (opts->quick && cmd->count("--out") == 0) opts->out = "out/step_quick";
    run_step(*opts);
  });
}

}  // namespace gouge::cli
