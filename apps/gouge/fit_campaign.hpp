// SPDX-License-Identifier: MIT
// `gouge fit DIR` on a velocity-step campaign directory (apps/gouge/fit_campaign.cpp).
#pragma once

#include <string>

namespace gouge::cli {

// Fits the campaign in DIR and writes DIR/analysis.json, DIR/cases.csv, DIR/scaling.csv and the parameter file
// (out, default DIR/params.json). Throws InputError for unreadable or inconsistent files.
void run_fit_campaign(const std::string& dir, const std::string& out);

}  // namespace gouge::cli
