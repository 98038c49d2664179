// SPDX-License-Identifier: MIT
// `gouge dem campaign`: velocity steps on independent layers (gouge::experiments::run_layers), planned against
// the layer files already in the output directory and committed one file per finished layer
// (gouge::io campaign_run.hpp); here: the options, the progress lines and the summary.
#include <chrono>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <gouge/io/campaign_run.hpp>

#include "commands.hpp"
#include "errors.hpp"

namespace gouge::cli {

namespace {

struct CampaignCliOptions {
  std::string campaign, out;
  int jobs = 1;
  std::optional<int> layers;        // at most this many layers per group in this run (the rest stay to do)
  std::vector<std::string> groups;  // only these groups
};

void run_campaign(const CampaignCliOptions& o) {
  namespace fs = std::filesystem;
  const fs::path out = o.out.empty() ? fs::path("out") / fs::path(o.campaign).stem() : fs::path(o.out);
  const io::CampaignRun run = io::plan_campaign(o.campaign, out, o.groups, o.layers);
  const experiments::LayerPlan& plan = run.plan;
  const bool show = progress_on_terminal();
  std::map<int, std::string> running;  // worker -> its line
  std::size_t finished = 0;
  const auto start = std::chrono::steady_clock::now();
  double last = -1.0;
  auto print = [&] {  // called under the runner's lock
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!show || t - last < 1.0) return;
    last = t;
    std::cerr << "\r\033[K[gouge dem campaign] layers " << plan.done + finished << "/" << plan.done + plan.todo.size()
              << " done, " << static_cast<long>(t) << " s";
    for (const auto& [w, s] : running) std::cerr << " | " << s;
    std::cerr << std::flush;
  };
  experiments::LayerRunEvents events;
  events.progress = [&](const experiments::LayerJob& job, int worker, const experiments::LayerProgress& p) {
    std::ostringstream s;
    s << io::layer_tag(run, job) << " " << p.phase;
    if (p.planned > 0)
      s << " " << static_cast<int>(100.0 * static_cast<double>(p.done) / static_cast<double>(p.planned)) << "%";
    running[worker] = s.str();
    print();
  };
  events.completed = [&](const experiments::LayerJob& job, int worker, const experiments::LayerRecord& r, double seconds) {
    running.erase(worker);
    io::write_layer(run, job, r, seconds);
    ++finished;
    if (!show)
      std::cerr << "[gouge dem campaign] " << io::layer_tag(run, job) << " done in " << static_cast<long>(seconds) << " s"
                << (r.gate.passed ? "" : " (stationarity gate not passed: flagged)") << "\n";
    print();
  };
  events.resume = [&](const experiments::LayerJob& job) { return io::resume_point(run, job); };
  events.checkpoint = [&](const experiments::LayerJob& job, const experiments::LayerCheckpoint& c, double seconds) {
    io::write_checkpoint(run, job, c, seconds);
  };
  for (const auto& [tag, c] : run.resume)
    std::cerr << "[gouge dem campaign] " << tag << " resumes from its checkpoint (" << c.progress.phase << ", "
              << static_cast<long>(c.seconds) << " s of work kept)\n";
  const experiments::LayerRunOutcome result = experiments::run_layers(run.specs, plan.todo, o.jobs, events);
  if (show) std::cerr << "\n";
  if (!result.failures.empty())
    throw RunFailure("campaign layer " + io::layer_tag(run, result.failures.front().first) + ": " +
                     result.failures.front().second + " (finished layers are kept in " + out.string() + ")");
  std::cout << "campaign: " << result.finished << " layers run, " << plan.done << " already done, "
            << io::layers_remaining(run) << " still to run -> " << out.string() << "\n";
}

}  // namespace

void add_dem_campaign_command(CLI::App& dem) {
  auto opts = std::make_shared<CampaignCliOptions>();
  CLI::App* cmd = dem.add_subcommand("campaign", "Velocity steps on independent layers, resumable: one file per layer");
  cmd->add_option("campaign", opts->campaign, "Campaign TOML")->required();
  cmd->add_option("--out", opts->out, "Output directory (default out/CAMPAIGN)");
  cmd->add_option("--jobs", opts->jobs, "Layers run at once (one thread each)")->check(CLI::Range(1, 64));
  cmd->add_option("--layers", opts->layers, "Run at most the first N layers of each group now (a chunk; rerun for more)")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--group", opts->groups, "Run only this group (repeatable)");
  cmd->footer(io::campaign_help());
  cmd->callback([opts] { with_errors("campaign", [&] { run_campaign(*opts); }); });
}

}  // namespace gouge::cli
