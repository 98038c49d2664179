// SPDX-License-Identifier: MIT
// `gouge fit DIR` on a velocity-step campaign directory (apps/gouge/fit_campaign.cpp).
#pragma once

#include <string>

namespace gouge::cli {

// Fits the campaign in DIR and writes analysis.json, cases.csv, scaling.csv into tables (default DIR) and the
// parameter file (out, default DIR/params.json). Throws InputError for unreadable or inconsistent files.
void run_fit_campaign(const std::string& dir, const std::string& out, const std::string& tables);

// The campaign analysis on a `gouge dem sweep` directory of branched velocity steps, each case's time origins as
// pseudo-layers (correlated: the errors understate; params.json says so): writes out/{analysis.json, cases.csv,
// scaling.csv, params.json}. Throws InputError for a directory that is not such a sweep or unreadable records.
void run_fit_origins(const std::string& sweep_dir, const std::string& out);

}  // namespace gouge::cli
