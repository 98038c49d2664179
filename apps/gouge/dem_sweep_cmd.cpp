// SPDX-License-Identifier: MIT
// `gouge dem sweep`: a grid of velocity steps (gouge::io sweep.hpp), every case checked before anything is
// written, each run as a `gouge dem step` process by the experiments' pool (gouge::io sweep_run.hpp), resumable,
// shardable across a cluster's job array, collected into one table; here: the options, progress and messages.
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <gouge/io/sweep_run.hpp>

#include "commands.hpp"
#include "errors.hpp"

namespace gouge::cli {

namespace {

namespace fs = std::filesystem;

struct SweepCliOptions {
  std::string sweep, out, shard, collect;
  io::SweepProcessOptions run;  // --jobs, --threads; the shard and the executable set from the rest
};

void run_sweep(SweepCliOptions o) {
  if (!o.collect.empty()) {
    const std::size_t n = io::collect_sweep(o.collect);
    std::cout << "collected " << n << " finished cases into " << (fs::path(o.collect) / "sweep.csv").string() << "\n";
    return;
  }
  if (o.sweep.empty()) throw InputError("a sweep file is required (or --collect DIR)");
  if (!o.shard.empty()) std::tie(o.run.shard_i, o.run.shard_n) = io::parse_shard(o.shard);
  const io::Sweep sweep = io::read_sweep(o.sweep);  // every case checked: nothing is written for a bad sweep
  const fs::path out = o.out.empty() ? fs::path("out") / fs::path(o.sweep).stem() : fs::path(o.out);
  o.run.executable = fs::read_symlink("/proc/self/exe");
  o.run.fatal_status = exit_bad_input;  // bad input in one case is the sweep's
  const bool show = progress_on_terminal();
  const auto start = std::chrono::steady_clock::now();
  std::optional<std::size_t> skipped;  // the cases done before this run (the first progress report's count)
  const auto progress = [&](const experiments::SweepProgress& p) {
    if (!skipped) skipped = p.done;
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::size_t finished = p.done - *skipped;
    std::cerr << (show ? "\r\033[K" : "") << "[gouge dem sweep] done " << p.done << "/" << p.total << ", running "
              << p.running << ", failed " << p.failed << ", elapsed " << static_cast<long>(t) << " s";
    if (finished > 0)
      std::cerr << ", ETA " << static_cast<long>(t / static_cast<double>(finished) * static_cast<double>(p.total - p.done))
                << " s";
    std::cerr << (show ? "" : "\n") << std::flush;
  };
  const experiments::SweepOutcome result = io::run_sweep_cases(sweep, o.sweep, out, o.run, progress);
  if (show) std::cerr << "\n";
  const auto log_of = [&](const experiments::SweepCase& c) { return out / "cases" / c.id / "log.txt"; };
  if (result.stopped)
    throw InputError("sweep case " + result.fatal_case.id + ": " + io::last_log_line(log_of(result.fatal_case)));
  if (!result.failed.empty()) {
    std::string list;
    for (const auto& [c, code] : result.failed)
      list += "\n  " + c.id + " (exit " + std::to_string(code) + ", see " + log_of(c).string() + ")";
    throw RunFailure(std::to_string(result.failed.size()) + " sweep case(s) failed; rerun the sweep to retry them:" + list);
  }
  if (o.run.shard_n == 1)
    std::cout << "sweep complete: " << io::collect_sweep(out) << " cases -> " << (out / "sweep.csv").string() << "\n";
  else
    std::cout << "shard " << o.run.shard_i << "/" << o.run.shard_n << " complete; collect with `gouge dem sweep --collect "
              << out.string() << "`\n";
}

}  // namespace

void add_dem_sweep_command(CLI::App& dem) {
  auto opts = std::make_shared<SweepCliOptions>();
  CLI::App* cmd = dem.add_subcommand("sweep", "A grid of velocity steps over V2, P, H and seeds; resumable and shardable");
  cmd->add_option("sweep", opts->sweep, "Sweep TOML");
  cmd->add_option("--out", opts->out, "Output directory (default out/<sweep name>)");
  cmd->add_option("--jobs", opts->run.jobs, "Cases run at once (processes)")->check(CLI::Range(1, 256));
  cmd->add_option("--threads", opts->run.threads, "OpenMP threads per case (default 1)")->transform(thread_count());
  cmd->add_option("--shard", opts->shard, "Run only slice i of n (i/n, 0-based): cases with index % n == i");
  cmd->add_option("--collect", opts->collect, "Gather DIR/cases/*/fit.json into DIR/sweep.csv and exit");
  cmd->footer(io::sweep_help());
  cmd->callback([opts] { run_sweep(*opts); });
}

}  // namespace gouge::cli
