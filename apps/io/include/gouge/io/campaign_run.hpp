// SPDX-License-Identifier: MIT
// The files of a campaign run (`gouge dem campaign`): which layers are still to run given the layer files already
// committed in the output directory (experiments::plan_layers on io::layer_done), the run's record campaign.json,
// and each finished layer's file.
#pragma once

#include <cstddef>
#include <filesystem>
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
};

// Reads the campaign file, plans its layers in out (only the groups named in groups when it is not empty, at most
// max_layers per group) and writes out/campaign.json. InputError for a bad campaign, a group it does not have
// ("--group 'NAME' is not a group of FILE") or a layer file made with another scene or protocol.
[[nodiscard]] CampaignRun plan_campaign(const std::string& campaign_file, const std::filesystem::path& out,
                                        const std::vector<std::string>& groups, std::optional<int> max_layers);

// A job's name, "GROUP/SEED".
[[nodiscard]] std::string layer_tag(const CampaignRun& run, const experiments::LayerJob& job);

// Commits a finished layer's file (layer_path, layer_json).
void write_layer(const CampaignRun& run, const experiments::LayerJob& job, const experiments::LayerRecord& record,
                 double seconds);

// The layers of every group that have no file yet.
[[nodiscard]] std::size_t layers_remaining(const CampaignRun& run);

}  // namespace gouge::io
