// SPDX-License-Identifier: MIT
// `gouge fit DIR` on a velocity-step campaign directory (apps/gouge/fit_campaign.cpp).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace gouge::cli {

// A layer file's scene record as the present reader writes it: records made before contact.sliding_rule existed
// ran the paper's rule, the only one there was.
[[nodiscard]] nlohmann::json normalized_scene(nlohmann::json scene);

// Whether DIR holds a campaign (`gouge dem campaign`: DIR/campaign.json).
[[nodiscard]] bool is_campaign_dir(const std::string& dir);

// Fits the campaign in DIR and writes DIR/analysis.json, DIR/cases.csv, DIR/scaling.csv and the parameter file
// (out, default DIR/params.json). Throws InputError for unreadable or inconsistent files.
void run_fit_campaign(const std::string& dir, const std::string& out);

}  // namespace gouge::cli
