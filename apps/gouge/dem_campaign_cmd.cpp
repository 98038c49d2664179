// SPDX-License-Identifier: MIT
// `gouge dem campaign`: velocity steps on independent layers (gouge::experiments::run_layer), groups of
// layers run by the experiments' worker pool (campaign_runner.hpp), one JSON file per finished layer;
// rerunning resumes from those files.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <gouge/dem/errors.hpp>
#include <gouge/experiments/campaign_runner.hpp>
#include <gouge/experiments/layer_steps.hpp>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include <gouge/io/config.hpp>
#include <gouge/io/campaign.hpp>
#include <gouge/io/dem_scene.hpp>
#include "errors.hpp"
#include "gouge_version.hpp"
#include <gouge/io/output.hpp>

namespace gouge::cli {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct CampaignCliOptions {
  std::string campaign;
  std::string out;
  int jobs = 1;
  std::optional<int> layers;   // at most this many layers per group in this run (the rest stay to do)
  std::vector<std::string> groups;  // only these groups
};

void run_campaign(const CampaignCliOptions& o) {
  const std::vector<io::CampaignGroup> groups = io::read_campaign(o.campaign);
  for (const auto& name : o.groups) {
    bool found = false;
    for (const auto& g : groups) found = found || g.name == name;
    if (!found) throw InputError("--group '" + name + "' is not a group of " + o.campaign);
  }
  const fs::path out = o.out.empty() ? fs::path("out") / fs::path(o.campaign).stem() : fs::path(o.out);
  std::vector<experiments::LayerGroupSpec> specs;
  std::vector<bool> selected;
  for (const auto& g : groups) {
    specs.push_back(g.spec);
    if (!o.groups.empty()) selected.push_back(std::find(o.groups.begin(), o.groups.end(), g.name) != o.groups.end());
  }
  const experiments::LayerPlan plan = experiments::plan_layers(specs, selected, o.layers, [&](std::size_t g, std::uint64_t seed) {
    return io::layer_done(io::layer_path(out, groups[g], seed), groups[g]);
  });
  io::make_output_dir(out);
  json record = json::array();
  for (const auto& g : groups)
    record.push_back(json{{"name", g.name}, {"layers", g.spec.layers}, {"first_seed", g.spec.first_seed},
                          {"scene", g.scene_record}, {"protocol", g.protocol_record}});
  io::atomic_write(out / "campaign.json",
               json{{"campaign", o.campaign}, {"git_revision", gouge::git_revision}, {"groups", record}}.dump(2) + "\n");

  const bool show = progress_on_terminal();
  std::map<int, std::string> running;  // worker -> its line
  std::size_t finished = 0;
  const auto start = std::chrono::steady_clock::now();
  double last = -1.0;
  auto print = [&](bool force) {  // called under the runner's lock
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!force && (!show || t - last < 1.0)) return;
    last = t;
    std::ostringstream line;
    line << "[gouge dem campaign] layers " << plan.done + finished << "/" << plan.done + plan.todo.size() << " done, "
         << static_cast<long>(t) << " s";
    for (const auto& [w, s] : running) line << " | " << s;
    if (show)
      std::cerr << "\r\033[K" << line.str() << std::flush;
    else
      std::cerr << line.str() << "\n";
  };
  const auto tag = [&](const experiments::LayerJob& job) { return groups[job.group].name + "/" + std::to_string(job.seed); };
  experiments::LayerRunEvents events;
  events.progress = [&](const experiments::LayerJob& job, int worker, const experiments::LayerProgress& p) {
    std::ostringstream s;
    s << tag(job) << " " << p.phase;
    if (p.planned > 0) s << " " << static_cast<int>(100.0 * static_cast<double>(p.done) / static_cast<double>(p.planned)) << "%";
    running[worker] = s.str();
    print(false);
  };
  events.completed = [&](const experiments::LayerJob& job, int worker, const experiments::LayerRecord& r, double seconds) {
    running.erase(worker);
    const fs::path path = io::layer_path(out, groups[job.group], job.seed);
    fs::create_directories(path.parent_path());
    io::atomic_write(path, io::layer_json(groups[job.group], r, seconds).dump() + "\n");
    ++finished;
    if (!show) std::cerr << "[gouge dem campaign] " << tag(job) << " done in " << static_cast<long>(seconds) << " s"
                         << (r.gate.passed ? "" : " (stationarity gate not passed: flagged)") << "\n";
    print(false);
  };
  const experiments::LayerRunOutcome result = experiments::run_layers(specs, plan.todo, o.jobs, events);
  if (show) std::cerr << "\n";
  if (!result.failures.empty())
    throw RunFailure("campaign layer " + tag(result.failures.front().first) + ": " + result.failures.front().second +
                     " (finished layers are kept in " + out.string() + ")");
  std::size_t remaining = 0;
  for (const auto& g : groups)
    for (int k = 0; k < g.spec.layers; ++k)
      if (!fs::exists(io::layer_path(out, g, g.spec.first_seed + static_cast<std::uint64_t>(k)))) ++remaining;
  std::cout << "campaign: " << result.finished << " layers run, " << plan.done << " already done, " << remaining
            << " still to run -> " << out.string() << "\n";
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
  cmd->callback([opts] {
    with_errors("campaign", [&] { run_campaign(*opts); });
  });
}

}  // namespace gouge::cli
