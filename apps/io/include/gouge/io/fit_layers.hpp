// SPDX-License-Identifier: MIT
// `gouge fit` on velocity steps over layers: a campaign directory (`gouge dem campaign`: independent layers) or a
// sweep of branched velocity steps read with each case's time origins as pseudo-layers. The campaign analysis
// (gouge::experiments::analyse_campaign) written as analysis.json, cases.csv and scaling.csv, and params.json:
// the relaxation law the data support (the verdict of the measure mu.1) and mu_ss(I) (eq. 14).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gouge/experiments/campaign.hpp"

namespace gouge::io {

// The measure whose verdict becomes the slider's relaxation law: mu (the walls' mean) past 2 D_v, one mode.
inline constexpr const char* law_measure = "mu.1";

// What a layer fit records about its input: the command (params.json "source"), the key of the provenance in
// params.json ("campaign" or "origins_as_layers") with its value, and what "mu" is in these records.
struct LayerFitSource {
  std::string source;
  std::string provenance_key;
  nlohmann::json provenance;
  std::string observable;
};

// The four outputs of a layer fit, as text and records.
struct LayerFitTables {
  nlohmann::json analysis;  // analysis.json: per case its curve, fits and measures; per measure the scaling
  std::string cases_csv;    // per case and measure: D with its fit and jackknife errors, usable, reasons
  std::string scaling_csv;  // per measure: the joint power law and the three hypotheses with the verdict
  nlohmann::json params;    // params.json: relaxation (law_measure's verdict), mu0, s, phi, the steady points
};
[[nodiscard]] LayerFitTables layer_fit_tables(const std::vector<experiments::LayerGroup>& groups,
                                              const experiments::CampaignAnalysis& analysis, const LayerFitSource& source);

// Analyses the groups, writes tables_dir/{analysis.json, cases.csv, scaling.csv} and the parameter file out, and
// returns the line saying what was written ("campaign fit: N cases; relaxation (mu.1): MODEL -> OUT (tables: ...)").
[[nodiscard]] std::string write_layer_fit(const std::vector<experiments::LayerGroup>& groups,
                                          const experiments::CaseAnalysisOptions& options, const LayerFitSource& source,
                                          const std::filesystem::path& tables_dir, const std::filesystem::path& out);

// The campaign in dir fitted: tables into tables (empty: dir, created as --tables), params.json into out (empty:
// DIR/params.json). InputError for unreadable or inconsistent layer files. Returns write_layer_fit's line.
[[nodiscard]] std::string fit_campaign_dir(const std::filesystem::path& dir, const std::filesystem::path& out,
                                           const std::filesystem::path& tables);

// The cases of a `gouge dem sweep` directory of branched velocity steps (DIR/cases/*/ with records.json,
// request.json and scene.toml), each as one group whose layers are its time origins
// (experiments::origins_as_layers), sorted by name; cases gets each case's name, overrides, origins and revision.
// InputError for a directory that is not such a sweep or an unreadable record.
[[nodiscard]] std::vector<experiments::LayerGroup> read_origins_layers(const std::filesystem::path& dir,
                                                                       nlohmann::json& cases);

// The origins-as-layers fit of the sweep in dir into out/{analysis.json, cases.csv, scaling.csv, params.json} (the
// provenance says the pseudo-layers are correlated; out is created as --out). InputError for an empty out.
[[nodiscard]] std::string fit_origins_dir(const std::filesystem::path& dir, const std::filesystem::path& out);

}  // namespace gouge::io
