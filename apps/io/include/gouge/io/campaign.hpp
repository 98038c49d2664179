// SPDX-License-Identifier: MIT
// The files of a velocity-step campaign (`gouge dem campaign`, `gouge fit DIR`): the campaign TOML (base scene,
// overrides, protocol, groups) read into the runner's specs, one JSON record per finished layer written and read
// back, and the layers of a campaign directory gathered for the analysis.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gouge/experiments/campaign.hpp"
#include "gouge/experiments/campaign_runner.hpp"
#include "gouge/experiments/layer_steps.hpp"

namespace gouge::io {

// One group of a campaign: its name and records beside what the runner needs (scene, protocol, layers, seed).
struct CampaignGroup {
  std::string name;
  experiments::LayerGroupSpec spec;
  nlohmann::json scene_record;  // the resolved scene (every engine key, scene_json)
  nlohmann::json protocol_record;
};

// The key reference of a campaign file (`gouge dem campaign --help`).
[[nodiscard]] std::string campaign_help();

// Reads a campaign file: every group's scene (read_dem_scene of the base scene with the overrides) and protocol
// (experiments::validate'd). InputError names the campaign key, the value and what is allowed.
[[nodiscard]] std::vector<CampaignGroup> read_campaign(const std::filesystem::path& file);

// The protocol's record (every key).
[[nodiscard]] nlohmann::json protocol_json(const experiments::LayerProtocol& p);

// A finished layer's record (format "gouge-layer-steps-1", with the group's scene and protocol records, the
// version and the wall time) and its file DIR/GROUP/layer_SEED.json.
[[nodiscard]] nlohmann::json layer_json(const CampaignGroup& g, const experiments::LayerRecord& r, double seconds);
[[nodiscard]] std::filesystem::path layer_path(const std::filesystem::path& out, const CampaignGroup& g, std::uint64_t seed);
// Whether a finished layer file exists at path for g; refuses (InputError) one made with another scene or protocol.
[[nodiscard]] bool layer_done(const std::filesystem::path& path, const CampaignGroup& g);
// The checkpoint of a layer in progress, DIR/GROUP/layer_SEED.resume beside its record to be: written atomically at
// every point run_layer can resume from and removed once the layer's record is written. One JSON line (format
// "gouge-layer-checkpoint-1": the record so far as layer_json with the wall time so far, the protocol's position,
// the engine state's size), then the engine's binary checkpoint (dem::Simulation::save, with its own CRC-32).
[[nodiscard]] std::filesystem::path checkpoint_path(const std::filesystem::path& out, const CampaignGroup& g,
                                                    std::uint64_t seed);
void write_layer_checkpoint(const std::filesystem::path& path, const CampaignGroup& g,
                            const experiments::LayerCheckpoint& checkpoint, double seconds);
// A checkpoint read back for the layer of g and seed (its seconds: the wall time spent on the layer before it).
// InputError naming the file when it is damaged (truncated, not the format, an engine state of another size than
// the header's or that dem::Simulation::load refuses), was made with another scene or protocol, or does not fit the protocol
// (experiments::check_resumable): the message says to delete it, which runs that layer from its start.
[[nodiscard]] experiments::LayerCheckpoint read_layer_checkpoint(const std::filesystem::path& path, const CampaignGroup& g,
                                                                 std::uint64_t seed);

// A layer record read back; throws on missing keys or columns of different lengths.
[[nodiscard]] experiments::LayerRecord layer_from_json(const nlohmann::json& j);

// A layer file's scene record as the present reader writes it: records made before contact.sliding_rule existed
// ran the paper's rule, the only one there was.
[[nodiscard]] nlohmann::json normalized_scene(nlohmann::json scene);

// Whether dir holds a campaign (DIR/campaign.json).
[[nodiscard]] bool is_campaign_dir(const std::string& dir);

// A JSON file; InputError if it cannot be read or is not JSON.
[[nodiscard]] nlohmann::json read_json_file(const std::filesystem::path& p);

// The finished layers of the campaign in dir, per group (DIR/campaign.json's groups; layers not run yet are
// skipped); provenance gets each group's layer files with their revision and wall time. InputError for a layer made
// with another scene or protocol, an unreadable record, or a campaign without any finished layer.
[[nodiscard]] std::vector<experiments::LayerGroup> read_campaign_layers(const std::filesystem::path& dir,
                                                                        nlohmann::json& provenance);

}  // namespace gouge::io
