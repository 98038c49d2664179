// SPDX-License-Identifier: MIT
// `gouge fit DIR` on a sweep of velocity steps: the scaling laws of Hatano (2009) — D_c ∝ V2^a, tau ∝ P^b,
// tau ∝ H^h, tau = c (H/d) sqrt(m/(P d)) (eq. 6) — and the steady law mu_ss(I) (eq. 14) fitted from DIR/sweep.csv
// (with each case's fit.json for provenance and `gouge dem run` directories for more steady points) into the
// record of params.json, and that file written.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gouge/analysis/fit_outcomes.hpp"
#include "gouge/io/fit_inputs.hpp"

namespace gouge::io {

// Where tau and D_c come from: the columns of sweep.csv for each relaxation that is fitted.
struct TauSource {
  std::string name, dc, tau, meaning;
  [[nodiscard]] std::vector<std::string> columns() const { return {dc, dc + "_err", tau, tau + "_err"}; }
};
// mu_peak, mu_slow, H, mu (the order of params.json's by_source).
[[nodiscard]] const std::vector<TauSource>& tau_sources();

// Refuses (InputError) a table that lacks a column every fit needs, or one the source needs, naming the sources
// the table serves.
void require_source_columns(const SweepTable& table, const TauSource& source, const std::filesystem::path& file);

struct SweepFitRequest {
  std::filesystem::path dir;        // holding sweep.csv and cases/
  std::string tau = "mu_slow";      // the source of the top-level a, b, h, c (a TauSource name)
  std::string errors = "auto";      // fit, jackknife or auto (the jackknife when every case has it)
  std::vector<std::string> steady;  // `gouge dem run` directories: a steady point each
};

// params.json's record (every source's scaling under by_source, the chosen one at the top level, the mu_ss(I)
// points and both forms of the steady law, the flags, the provenance of every case) and its flags. InputError for
// an unknown --tau or --errors, a missing or malformed file, or a table without the columns the source needs.
struct SweepFit {
  nlohmann::json params;
  std::vector<analysis::FitFlag> flags;
};
[[nodiscard]] SweepFit fit_sweep_dir(const SweepFitRequest& request);

// The line `gouge fit` prints: c, a, b, h, mu0, s, phi ("n/a" where null), the source and the file.
[[nodiscard]] std::string sweep_fit_summary(const nlohmann::json& params, const std::filesystem::path& out);

// Writes params (indented by 2) to out atomically; any failure is an OutputError "cannot write 'OUT': why" with the
// OS's reason (errno of the call that failed, where the writer's message does not give it).
void write_params(const std::filesystem::path& out, const nlohmann::json& params);

}  // namespace gouge::io
