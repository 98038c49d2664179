// SPDX-License-Identifier: MIT
// origins_as_layers: the time origins of a branched `dem step` run as pseudo-layers for the campaign analysis.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "gouge/dem/errors.hpp"
#include "gouge/experiments/branch_origins.hpp"

namespace ge = gouge::experiments;

namespace {

// A branched run: `origins` records with waits of 0.5 d at V1 (20 bins of 0.025 d) and steps to V2 on which
// H rises by 0.1 (1 - exp(-x / D_H)). drift_H: H grows by this much per d of slip at V1 (a layer still
// compacting or dilating); the step starts from the wait's end.
ge::BranchRun synthetic_run(int origins, double drift_H, std::uint64_t seed) {
  constexpr double D_H = 1.2, H0 = 12.0;
  ge::BranchRun run;
  run.name = "synthetic";
  run.scene.P = 1e-3;
  run.scene.H = H0;
  run.options.branch = true;
  run.options.V1 = 3e-4;
  run.options.V2 = 3e-3;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  double slip = 0.0;
  for (int o = 0; o < origins; ++o) {
    ge::StepRecord r;
    double sum_H = 0.0, sum_mu = 0.0;
    for (int i = 0; i < 20; ++i) {
      const double x = 0.0125 + 0.025 * i;
      r.wait_x.push_back(x);
      r.wait_H.push_back(H0 + drift_H * (slip + x) + 0.003 * n01(rng));
      r.wait_mu.push_back(0.35 + 0.004 * n01(rng));
      if (i >= 10) sum_H += r.wait_H.back() / 10.0, sum_mu += r.wait_mu.back() / 10.0;
    }
    slip += 0.5;
    r.H_before = sum_H, r.mu_before = sum_mu;
    for (int i = 0; i < 60; ++i) {
      const double x = 0.05 + 0.1 * i;
      r.x.push_back(x);
      r.H.push_back(r.H_before + 0.1 * (1.0 - std::exp(-x / D_H)) + 0.002 * n01(rng));
      r.mu.push_back(0.36 + 0.04 * std::exp(-x / 0.3) + 0.003 * n01(rng));
      r.profile.push_back({0.1, 0.3, 0.5, 0.7, 0.9});
    }
    run.records.push_back(std::move(r));
  }
  return run;
}

}  // namespace

TEST_CASE("origins_as_layers: one pseudo-layer per origin, the waits one continuous trace", "[branch_origins]") {
  const ge::BranchRun run = synthetic_run(4, 0.0, 1);
  const ge::LayerGroup g = ge::origins_as_layers(run);
  REQUIRE(g.layers.size() == 4);
  CHECK(g.protocol.V2 == std::vector<double>{3e-3});
  for (std::size_t k = 0; k < g.layers.size(); ++k) {
    const ge::LayerRecord& l = g.layers[k];
    CHECK(l.seed == k + 1);
    REQUIRE(l.origins.size() == 1);
    const ge::OriginRecord& o = l.origins[0];
    CHECK(o.slip == Approx(0.5 * static_cast<double>(k + 1)));  // each wait covers 0.5 d and ends at its origin
    CHECK(l.v1.x.size() == 20 * (k + 1));
    CHECK(l.v1.x.back() == Approx(o.slip - 0.0125));
    CHECK(o.H_before == run.records[k].H_before);
    REQUIRE(o.branches.size() == 1);
    const ge::BranchRecord& b = o.branches[0];
    CHECK(b.after.t[3] == Approx(b.after.x[3] / 3e-3));
    CHECK(b.after.v[3] == Approx(0.5));  // the profile's bin mean
    CHECK(std::isnan(b.after.mu_bottom[3]));
    CHECK(b.after.mu_top[3] == b.after.mu[3]);
    CHECK(b.window_slip == Approx(6.0));
  }
  // The campaign's averaging and fits run on them: H's slip-controlled scale comes back.
  ge::CaseAnalysisOptions options;
  options.stationarity.window_slip = 0.0;  // the pseudo-layers' gates decide
  const ge::CaseCurve c = ge::average_case(g, 3e-3, {0, 1, 2, 3}, options.stationarity);
  CHECK(c.layers.size() == 4);
  const ge::CaseAnalysis a = ge::analyse_case(c, options, false);
  REQUIRE(a.H1);
  CHECK(a.H1->modes[0].D == Approx(1.2).epsilon(0.1));
}

TEST_CASE("origins_as_layers: a drifting layer fails its origins' gates", "[branch_origins]") {
  // 0.08 d of H per d of slip: over a 2 d window the drift is 0.16 d, far beyond the 0.003 d noise.
  const ge::LayerGroup drifting = ge::origins_as_layers(synthetic_run(6, 0.08, 2));
  const ge::LayerGroup steady = ge::origins_as_layers(synthetic_run(6, 0.0, 2));
  for (std::size_t k = 0; k < drifting.layers.size(); ++k) {
    INFO("origin " << k);
    CHECK_FALSE(drifting.layers[k].gate.passed);
    CHECK(drifting.layers[k].gate.drift_H > 0.0);
  }
  int passed = 0;
  for (const auto& l : steady.layers) passed += l.gate.passed ? 1 : 0;
  CHECK(passed >= 5);  // at 2 sigma about 1 in 20 white-noise origins fails
  ge::StationarityOptions off;
  off.window_slip = 0.0;
  CHECK_THROWS_AS(ge::average_case(drifting, 3e-3, {0, 1, 2, 3, 4, 5}, off), gouge::analysis::FitError);
}

TEST_CASE("origins_as_layers refuses what it cannot read as a branched run", "[branch_origins]") {
  ge::BranchRun run = synthetic_run(2, 0.0, 3);
  run.options.branch = false;
  CHECK_THROWS_AS(ge::origins_as_layers(run), gouge::dem::InvalidParameter);
  run = synthetic_run(2, 0.0, 3);
  run.records[1].H.pop_back();
  CHECK_THROWS_AS(ge::origins_as_layers(run), gouge::dem::InvalidParameter);
  run.records.clear();
  CHECK_THROWS_AS(ge::origins_as_layers(run), gouge::dem::InvalidParameter);
}
