// SPDX-License-Identifier: MIT
// The plan, record and layer files of a campaign run (campaign_run.hpp).
#include "gouge/io/campaign_run.hpp"

#include <algorithm>

#include <nlohmann/json.hpp>

#include "gouge/io/errors.hpp"
#include "gouge/io/output.hpp"
#include "gouge_version.hpp"

namespace gouge::io {

namespace fs = std::filesystem;
using nlohmann::json;

CampaignRun plan_campaign(const std::string& campaign_file, const fs::path& out, const std::vector<std::string>& names,
                          std::optional<int> max_layers) {
  CampaignRun run{read_campaign(campaign_file), {}, {}, out, {}};
  for (const auto& name : names)
    if (std::none_of(run.groups.begin(), run.groups.end(), [&](const CampaignGroup& g) { return g.name == name; }))
      throw InputError("--group '" + name + "' is not a group of " + campaign_file);
  std::vector<bool> selected;
  for (const auto& g : run.groups) {
    run.specs.push_back(g.spec);
    if (!names.empty()) selected.push_back(std::find(names.begin(), names.end(), g.name) != names.end());
  }
  run.plan = experiments::plan_layers(run.specs, selected, max_layers, [&](std::size_t g, std::uint64_t seed) {
    return layer_done(layer_path(out, run.groups[g], seed), run.groups[g]);
  });
  for (const auto& job : run.plan.todo) {
    const CampaignGroup& g = run.groups[job.group];
    if (const fs::path c = checkpoint_path(out, g, job.seed); fs::exists(c))
      run.resume.emplace(layer_tag(run, job), read_layer_checkpoint(c, g, job.seed));
  }
  for (const auto& g : run.groups)  // a checkpoint beside a finished layer is left from a run killed in between
    for (int k = 0; k < g.spec.layers; ++k) {
      const std::uint64_t seed = g.spec.first_seed + static_cast<std::uint64_t>(k);
      if (fs::exists(layer_path(out, g, seed))) fs::remove(checkpoint_path(out, g, seed));
    }
  make_output_dir(out);
  json record = json::array();
  for (const auto& g : run.groups)
    record.push_back(json{{"name", g.name},
                          {"layers", g.spec.layers},
                          {"first_seed", g.spec.first_seed},
                          {"scene", g.scene_record},
                          {"protocol", g.protocol_record}});
  atomic_write(out / "campaign.json",
               json{{"campaign", campaign_file}, {"git_revision", gouge::git_revision}, {"groups", record}}.dump(2) + "\n");
  return run;
}

std::string layer_tag(const CampaignRun& run, const experiments::LayerJob& job) {
  return run.groups[job.group].name + "/" + std::to_string(job.seed);
}

void write_layer(const CampaignRun& run, const experiments::LayerJob& job, const experiments::LayerRecord& record,
                 double seconds) {
  const fs::path path = layer_path(run.out, run.groups[job.group], job.seed);
  fs::create_directories(path.parent_path());
  atomic_write(path, layer_json(run.groups[job.group], record, seconds).dump() + "\n");
  fs::remove(checkpoint_path(run.out, run.groups[job.group], job.seed));
}

const experiments::LayerCheckpoint* resume_point(const CampaignRun& run, const experiments::LayerJob& job) {
  const auto it = run.resume.find(layer_tag(run, job));
  return it == run.resume.end() ? nullptr : &it->second;
}

void write_checkpoint(const CampaignRun& run, const experiments::LayerJob& job,
                      const experiments::LayerCheckpoint& checkpoint, double seconds) {
  write_layer_checkpoint(checkpoint_path(run.out, run.groups[job.group], job.seed), run.groups[job.group], checkpoint,
                         seconds);
}

std::size_t layers_remaining(const CampaignRun& run) {
  std::size_t remaining = 0;
  for (const auto& g : run.groups)
    for (int k = 0; k < g.spec.layers; ++k)
      if (!fs::exists(layer_path(run.out, g, g.spec.first_seed + static_cast<std::uint64_t>(k)))) ++remaining;
  return remaining;
}

}  // namespace gouge::io
