// SPDX-License-Identifier: MIT
// `gouge dem step`: the velocity-step experiment (Hatano 2009 Fig. 1) with ensemble average and fits
// (gouge::experiments::run_realizations, analyse_step); checkpointed after the preparation and after every
// realization, resumable with --resume DIR; the run directory is gouge::io's (step_run_outputs).
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <gouge/analysis/fits.hpp>
#include <gouge/experiments/step_run.hpp>
#include <gouge/io/dem_scene.hpp>
#include <gouge/io/step_run_outputs.hpp>

#include "commands.hpp"
#include "errors.hpp"
#include "gouge_version.hpp"

namespace gouge::cli {

namespace {

namespace fs = std::filesystem;

struct StepCliOptions {
  std::string scene;
  std::vector<std::string> overrides;
  std::string out = "out/step";
  std::optional<int> threads;
  std::string resume;
  std::string refit;
  bool quick = false;
};

void run_step(const StepCliOptions& cli) {
  io::StepRunDir r = io::open_step_run(cli.scene, cli.overrides, cli.out, cli.resume, cli.refit, cli.quick);
  const int threads = select_dem_threads(cli.threads);
  const auto start = std::chrono::steady_clock::now();
  const fs::path& dir = r.dir;
  const experiments::StepOptions& options = r.step.options;
  io::StepRecords& run = r.run;  // a refit: the recorded realizations of a finished run, averaged and fitted again
  auto elapsed = [&] {
    return run.wall_seconds + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  const bool show = progress_on_terminal();
  experiments::StepRunEvents events;
  events.checkpoint = [&](const experiments::StepRunState& s) { io::save_step_checkpoint(dir, s, elapsed()); };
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
    experiments::run_realizations(r.step.spec.scene, options, run.state, events);
  } catch (const experiments::StepRunFailure& e) {
    if (show) std::cerr << "\n";
    throw RunFailure(std::string(e.what()) + " (" +
                     io::step_checkpoint_note(dir, run.state.records.size(), options.realizations) + ")");
  }
  if (show) std::cerr << "\r\033[K";

  const experiments::StepCurve curve = experiments::average(run.state.records, options.profile_bins);
  io::OutputSet out(dir);
  io::write_step_curves(out, curve, options.profile_bins);
  // The raw realizations: `gouge dem step --refit DIR` fits them again (and leaves them, and the run's cost, as they are).
  if (cli.refit.empty()) out.write_json("records.json", io::step_records_json(run.state, elapsed(), run.extra));
  experiments::StepAnalysis a;
  try {
    a = experiments::analyse_step(run.state.records, curve, options, r.step.spec.scene, run.state.tau_guess);
  } catch (const analysis::FitError& e) {
    out.commit();  // the averaged curves are complete data; only the fit failed
    throw RunFailure(std::string("velocity step fit: ") + e.what() + " (step.csv is written; fit.json is not)");
  }
  const io::StepProvenance from{cli.refit.empty() ? elapsed() : run.wall_seconds,
                                threads,
                                &r.step.cfg,
                                r.request.scene,
                                r.request.overrides,
                                cli.refit.empty() ? gouge::git_revision : io::step_run_revision(dir, "--refit"),
                                run.extra.value("engine", nlohmann::json())};
  out.write_json("fit.json", io::step_fit_json(curve, a, options, r.step.spec.scene, from));
  out.commit();
  std::error_code ec;
  fs::remove(dir / "step.checkpoint", ec);
  const experiments::StepFit& fit = a.fit;
  std::cout << "velocity step " << options.V1 << " -> " << options.V2 << ": D_c(mu) = " << fit.mu.D_c << " +- "
            << fit.mu.D_c_err << ", D_c(H) = " << fit.H.D_c << " +- " << fit.H.D_c_err << ", tau = " << fit.tau_mu << " +- "
            << fit.tau_mu_err << " (" << curve.realizations << " realizations) -> " << (dir / "fit.json").string() << "\n";
  if (a.jackknife.Dc_mu_err && a.jackknife.Dc_H_err)
    std::cout << "  errors over realizations (jackknife): D_c(mu) +- " << *a.jackknife.Dc_mu_err << ", D_c(H) +- "
              << *a.jackknife.Dc_H_err << "\n";
}

}  // namespace

void add_dem_step_command(CLI::App& dem) {
  auto opts = std::make_shared<StepCliOptions>();
  CLI::App* cmd = dem.add_subcommand("step", "Velocity step V1 -> V2: mu(x) and H(x) after the switch, averaged and fitted");
  cmd->add_option("scene", opts->scene, "Scene TOML (dem run keys plus [step] keys)");
  cmd->add_option("--set", opts->overrides, "Override a scene key: KEY=VALUE (repeatable)");
  cmd->add_option("--out", opts->out, "Output directory (default out/step)");
  cmd->add_option("--threads", opts->threads, "OpenMP threads (default: OMP_NUM_THREADS, else 1; see docs/bench-dem.md)")
      ->transform(thread_count());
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
