// SPDX-License-Identifier: MIT
// The files of a campaign run (`gouge dem campaign`): which layers are still to run given the layer files already
// committed in the output directory (experiments::plan_layers on io::layer_done), the run's record campaign.json,
// and each finished layer's file.
#pragma once

#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "gouge/experiments/campaign_runner.hpp"
#include "gouge/io/campaign.hpp"

namespace gouge::io {

struct CampaignRun {
  std::vector<CampaignGroup> groups;               // every group of the campaign file
  std::vector<experiments::LayerGroupSpec> specs;  // their specs, for experiments::run_layers
  experiments::LayerPlan plan;                     // the layers to run now and those already done
  std::filesystem::path out;
  std::map<std::string, experiments::LayerCheckpoint> resume;  // the layers to run that have a checkpoint, by tag
};

// Reads the campaign file, plans its layers in out (only the groups named in groups when it is not empty, at most
// max_layers per group), reads the checkpoints of the layers to run (read_layer_checkpoint), removes those of
// finished layers, and writes out/campaign.json. InputError for a bad campaign, a group it does not have
// ("--group 'NAME' is not a group of FILE"), a layer file made with another scene or protocol, or a checkpoint
// that cannot be used.
[[nodiscard]] CampaignRun plan_campaign(const std::string& campaign_file, const std::filesystem::path& out,
                                        const std::vector<std::string>& groups, std::optional<int> max_layers);

// A job's name, "GROUP/SEED".
[[nodiscard]] std::string layer_tag(const CampaignRun& run, const experiments::LayerJob& job);

// Commits a finished layer's file (layer_path, layer_json) and removes its checkpoint.
void write_layer(const CampaignRun& run, const experiments::LayerJob& job, const experiments::LayerRecord& record,
                 double seconds);

// The checkpoint a job resumes from (nullptr: it starts afresh), and the store of a new one (checkpoint_path).
[[nodiscard]] const experiments::LayerCheckpoint* resume_point(const CampaignRun& run, const experiments::LayerJob& job);
void write_checkpoint(const CampaignRun& run, const experiments::LayerJob& job,
                      const experiments::LayerCheckpoint& checkpoint, double seconds);

// The layers of every group that have no file yet.
[[nodiscard]] std::size_t layers_remaining(const CampaignRun& run);

}  // namespace gouge::io
