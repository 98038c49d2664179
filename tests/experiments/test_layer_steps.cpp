// SPDX-License-Identifier: MIT
// Velocity steps on independent layers: the sample grid, the stationarity gate (synthetic traces and a real
// layer prepared too briefly), the record's structure, and the campaign analysis end to end on synthetic
// layers whose relaxations are known (time-controlled velocity profile, slip-controlled dilation).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "gouge/dem/errors.hpp"
#include "gouge/experiments/campaign.hpp"
#include "gouge/experiments/layer_steps.hpp"
#include "tiny_layer.hpp"

namespace ge = gouge::experiments;

namespace {

// A trace of n samples trace_slip apart: y = level + slope * x + white noise of the given size.
ge::Trace synthetic_trace(int n, double dx, double H_slope, double mu_slope, double noise, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, noise);
  ge::Trace t;
  for (int k = 0; k < n; ++k) {
    const double x = (k + 0.5) * dx;
    t.x.push_back(x);
    t.t.push_back(x / 1e-4);
    t.H.push_back(12.0 + H_slope * x + g(rng));
    t.mu.push_back(0.35 + mu_slope * x + g(rng));
    t.mu_top.push_back(t.mu.back());
    t.mu_bottom.push_back(t.mu.back());
    t.v.push_back(0.5);
  }
  return t;
}

}  // namespace

TEST_CASE("record_sample_steps: log-spaced from first_slip, uniform to the window, whole steps", "[layer]") {
  ge::LayerProtocol p;
  p.first_slip = 0.002;
  p.log_per_decade = 10;
  p.uniform_samples = 8;
  const double V2 = 1e-3, dt = 0.05, window = 8.0;
  const auto lengths = ge::record_sample_steps(p, window, V2, dt);
  const std::int64_t total = std::accumulate(lengths.begin(), lengths.end(), std::int64_t{0});
  CHECK(total == std::llround(window / (V2 * dt)));
  CHECK(lengths.front() == std::llround(p.first_slip / (V2 * dt)));  // the first edge is first_slip
  for (auto l : lengths) CHECK(l >= 1);
  // No sample is wider than a uniform sample: the uniform edges cap the log spacing.
  for (auto l : lengths) CHECK(l <= total / p.uniform_samples + 1);
  // 3.6 decades of log edges (10 per decade) plus 8 uniform ones, a few shared.
  CHECK(lengths.size() >= 36);
  CHECK(lengths.size() <= 45);
}

TEST_CASE("record_window_slip: the larger of the slip and the time rule", "[layer]") {
  ge::LayerProtocol p;  // 8 d, 15 H sqrt(m/(P d))
  gouge::dem::Scene s;
  s.P = 1e-2;
  CHECK(ge::record_window_slip(p, s, 12.0, 1e-3) == Approx(8.0));   // 15 * 12 * 10 * 1e-3 = 1.8
  CHECK(ge::record_window_slip(p, s, 12.0, 1e-2) == Approx(18.0));  // 15 * 12 * 10 * 1e-2
  s.P = 1e-3;
  CHECK(ge::record_window_slip(p, s, 12.0, 3e-3) == Approx(15.0 * 12.0 * std::sqrt(1e3) * 3e-3));
}

TEST_CASE("stationarity: a flat noisy trace passes, a drifting one is refused", "[layer]") {
  int passed = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed)
    passed += ge::stationarity(synthetic_trace(60, 0.05, 0.0, 0.0, 0.01, seed), 1.5, 10, 2.0).passed ? 1 : 0;
  // Two-sided 2-sigma tests of H and mu on t-distributed slopes (8 dof): ~0.90 pass both.
  CHECK(passed >= 30);
  CHECK(passed <= 40);
  // A compaction of 0.02 d per d of slip (as a layer pre-sheared too fast shows) against noise 0.01.
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const ge::GateResult g = ge::stationarity(synthetic_trace(60, 0.05, -0.02, 0.0, 0.01, seed), 1.5, 10, 2.0);
    CHECK_FALSE(g.passed);
    CHECK(std::abs(g.drift_H + 0.03) < 4.0 * g.drift_H_err);  // slope * window, within its error
  }
  // Too short to tell: not passed.
  CHECK_FALSE(ge::stationarity(synthetic_trace(5, 0.05, 0.0, 0.0, 0.01, 1), 1.5, 10, 2.0).passed);
}

namespace {
// H and mu fluctuating with correlation slip ell (an AR(1) sequence on the trace's samples), plus a drift.
ge::Trace correlated_trace(int n, double dx, double ell, double H_slope, double amplitude, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  const double r = std::exp(-dx / ell), s = amplitude * std::sqrt(1.0 - r * r);
  ge::Trace t;
  double eH = amplitude * g(rng), em = amplitude * g(rng);
  for (int k = 0; k < n; ++k) {
    eH = r * eH + s * g(rng), em = r * em + s * g(rng);
    const double x = (k + 0.5) * dx;
    t.x.push_back(x), t.t.push_back(x), t.v.push_back(0.5);
    t.H.push_back(12.0 + H_slope * x + eH);
    t.mu.push_back(0.35 + em);
    t.mu_top.push_back(t.mu.back()), t.mu_bottom.push_back(t.mu.back());
  }
  return t;
}
}  // namespace

TEST_CASE("stationarity_correlated: correlated fluctuations are not a drift; a drift still is", "[layer]") {
  // Fluctuations of 0.02 correlated over 0.5 d, a trace of 6 d in 0.05 d samples, the test over its last 3 d.
  int hac = 0, batches = 0;
  constexpr int trials = 200;
  for (std::uint64_t seed = 1; seed <= trials; ++seed) {
    const ge::Trace t = correlated_trace(120, 0.05, 0.5, 0.0, 0.02, seed);
    hac += ge::stationarity_correlated(t, t.x.back(), 3.0, 2.0).passed ? 1 : 0;
    batches += ge::stationarity(t, 3.0, 10, 2.0).passed ? 1 : 0;
  }
  // Both H and mu must pass: a well-sized 2-sigma test passes ~0.9 of stationary traces.
  CHECK(hac >= 0.80 * trials);
  CHECK(hac <= 0.98 * trials);
  // The batch test takes its correlated batches for independent and refuses many stationary layers.
  CHECK(batches < hac);
  // A compaction of 0.05 d per d of slip against fluctuations of 0.02: refused.
  int refused = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const ge::Trace t = correlated_trace(120, 0.05, 0.5, -0.05, 0.02, seed);
    refused += ge::stationarity_correlated(t, t.x.back(), 3.0, 2.0).passed ? 0 : 1;
  }
  CHECK(refused >= 18);
}

TEST_CASE("validate(LayerProtocol) names the field", "[layer]") {
  // The field, the value and the allowed range as data (a caller formats them), and in what().
  const auto refused = [](const ge::LayerProtocol& p) {
    try {
      ge::validate(p);
    } catch (const gouge::dem::InvalidParameter& e) {
      CHECK(e.scope() == "LayerProtocol");
      CHECK(std::string(e.what()) ==
            "LayerProtocol." + e.field() + " = " + e.value() + " is invalid; allowed: " + e.allowed());
      return e;
    }
    FAIL("validate accepted the protocol");
    return gouge::dem::InvalidParameter("");
  };
  ge::LayerProtocol p;
  p.V2 = {p.V1};
  const auto v2 = refused(p);
  CHECK(v2.field() == "V2");
  CHECK(v2.value() == "1e-04");  // the shortest text that reads back to V1
  CHECK(v2.allowed().find("!= V1") != std::string::npos);
  p = {};
  p.gate_slip = p.settle_slip + 1.0;
  CHECK(refused(p).field() == "gate_slip");
  p = {};
  p.V2.clear();
  CHECK_THROWS_AS(ge::validate(p), gouge::dem::InvalidParameter);
}

TEST_CASE("run_layer: a real layer sheared straight after the compression is refused by the gate", "[layer][dem]") {
  gouge::dem::Scene scene = ge::test::tiny_scene();
  ge::LayerProtocol p = ge::test::tiny_protocol();
  p.V_prepare = 1e-3;
  p.prepare_strain = 0.0;  // no pre-shear: the compressed packing dilates under shear
  p.settle_slip = p.gate_slip = 0.3, p.gate_batches = 6, p.extend_slip = 0.1;
  p.V2 = {3e-3, 1e-2}, p.origins = 2, p.origin_spacing = 0.1;
  p.before_slip = 0.1, p.record_slip = 0.2, p.log_per_decade = 4, p.uniform_samples = 5;
  std::vector<std::string> phases;
  const ge::LayerRecord r = ge::run_layer(scene, p, [&](const ge::LayerProgress& s) {
    if (phases.empty() || phases.back() != s.phase) phases.push_back(s.phase);
  });
  CHECK_FALSE(r.gate.passed);
  CHECK(std::abs(r.gate.drift_H) > 2.0 * r.gate.drift_H_err);  // H still changes: not stationary
  CHECK(phases.front() == "prepare");
  CHECK(phases.back() == "done");
  REQUIRE(r.origins.size() == 2);
  CHECK(r.origins[1].slip == Approx(r.origins[0].slip + 0.1).margin(1e-6));
  for (const auto& o : r.origins) {
    REQUIRE(o.branches.size() == 2);
    for (const auto& b : o.branches) {
      const auto lengths = ge::record_sample_steps(p, b.window_slip, b.V2, scene.dt);
      REQUIRE(b.after.x.size() == lengths.size());
      CHECK(b.after.x.back() < b.window_slip);
      CHECK(b.after.x.back() > 0.8 * b.window_slip);
      for (std::size_t k = 0; k < b.after.x.size(); ++k) {
        CHECK(b.after.t[k] == Approx(b.after.x[k] / b.V2).epsilon(1e-9));
        CHECK(b.after.mu[k] == Approx(0.5 * (b.after.mu_top[k] + b.after.mu_bottom[k])));
      }
    }
    CHECK(std::isfinite(o.H_before));
    CHECK(o.H_before > 2.0);
  }
}

namespace {

// Whether two layer records are the same to the bit.
bool same_trace(const ge::Trace& a, const ge::Trace& b) {
  return a.x == b.x && a.t == b.t && a.mu_top == b.mu_top && a.mu_bottom == b.mu_bottom && a.mu == b.mu && a.H == b.H &&
         a.v == b.v;
}
bool same_gate(const ge::GateResult& a, const ge::GateResult& b) {
  return a.passed == b.passed && a.extensions == b.extensions && a.window_slip == b.window_slip && a.drift_H == b.drift_H &&
         a.drift_H_err == b.drift_H_err && a.drift_mu == b.drift_mu && a.drift_mu_err == b.drift_mu_err;
}
bool same_record(const ge::LayerRecord& a, const ge::LayerRecord& b) {
  if (a.seed != b.seed || a.grains != b.grains || a.H_prepared != b.H_prepared || !same_gate(a.gate, b.gate) ||
      !same_trace(a.v1, b.v1) || a.origins.size() != b.origins.size())
    return false;
  for (std::size_t o = 0; o < a.origins.size(); ++o) {
    const ge::OriginRecord &x = a.origins[o], &y = b.origins[o];
    if (x.slip != y.slip || x.H_before != y.H_before || x.mu_top_before != y.mu_top_before ||
        x.mu_bottom_before != y.mu_bottom_before || x.mu_before != y.mu_before || x.v_before != y.v_before ||
        !same_gate(x.drift, y.drift) || x.branches.size() != y.branches.size())
      return false;
    for (std::size_t k = 0; k < x.branches.size(); ++k)
      if (x.branches[k].V2 != y.branches[k].V2 || x.branches[k].window_slip != y.branches[k].window_slip ||
          !same_trace(x.branches[k].after, y.branches[k].after))
        return false;
  }
  return true;
}

}  // namespace

TEST_CASE("run_layer: resumed from any of its checkpoints, a layer records what the uninterrupted run records",
          "[layer][dem]") {
  using Stage = ge::LayerCheckpoint::Stage;
  const gouge::dem::Scene scene = ge::test::tiny_scene();
  ge::LayerProtocol p = ge::test::tiny_protocol();
  p.V2 = {3e-3, 1e-2}, p.origins = 2, p.origin_spacing = 0.04;
  std::int64_t planned = 0;
  const ge::LayerRecord plain = ge::run_layer(scene, p, [&](const ge::LayerProgress& s) { planned = s.planned; });
  std::vector<ge::LayerCheckpoint> saved;
  const ge::LayerRecord with = ge::run_layer(scene, p, {},
                                             {nullptr, [&](const ge::LayerCheckpoint& c) { saved.push_back(c); }});
  CHECK(same_record(plain, with));  // taking checkpoints does not perturb the run
  // The end of the pre-shear, origin 0 before and after each branch, origin 1 before its branches and after its
  // first (not after the layer's last branch).
  REQUIRE(saved.size() == 6);
  CHECK(saved[0].stage == Stage::pre_sheared);
  const std::vector<std::pair<int, std::size_t>> where{{0, 0}, {0, 1}, {0, 2}, {1, 0}, {1, 1}};
  for (std::size_t k = 1; k < saved.size(); ++k) {
    CHECK(saved[k].stage == Stage::at_origin);
    CHECK(saved[k].origin == where[k - 1].first);
    CHECK(saved[k].branches == where[k - 1].second);
    CHECK(saved[k].progress.done <= saved[k].progress.planned);
  }
  for (std::size_t k = 0; k < saved.size(); ++k) {
    const ge::LayerCheckpoint& c = saved[k];
    std::int64_t done = 0, planned_resumed = 0;
    std::vector<ge::LayerCheckpoint> again;
    const ge::LayerRecord resumed = ge::run_layer(scene, p,
                                                  [&](const ge::LayerProgress& s) {
                                                    done = s.done;
                                                    planned_resumed = s.planned;
                                                  },
                                                  {&c, [&](const ge::LayerCheckpoint& n) { again.push_back(n); }});
    CHECK(same_record(plain, resumed));
    CHECK(done == planned_resumed);  // the progress continues where it was and ends complete
    CHECK(planned_resumed == planned);
    CHECK(again.size() == saved.size() - k - 1);  // the checkpoints after this one, again
  }

  SECTION("a checkpoint of another layer, or one that does not fit the protocol, is refused") {
    ge::LayerCheckpoint other = saved[2];
    other.record.seed += 1;
    CHECK_THROWS_AS(ge::run_layer(scene, p, {}, {&other, {}}), gouge::dem::CheckpointError);
    ge::LayerCheckpoint short_of_origins = saved[4];
    short_of_origins.record.origins.pop_back();
    CHECK_THROWS_AS(ge::run_layer(scene, p, {}, {&short_of_origins, {}}), gouge::dem::CheckpointError);
    ge::LayerProtocol fewer = p;
    fewer.V2 = {1e-2, 3e-3};
    CHECK_THROWS_AS(ge::run_layer(scene, fewer, {}, {&saved[2], {}}), gouge::dem::CheckpointError);
    ge::LayerCheckpoint cut = saved[1];
    cut.engine.resize(cut.engine.size() / 2);
    CHECK_THROWS_AS(ge::run_layer(scene, p, {}, {&cut, {}}), gouge::dem::CheckpointError);
  }
}

namespace {

// A synthetic campaign: groups at two pressures, three V2 each, `layers` layers with two origins. After the
// switch H rises by dH (1 - exp(-x / (k_H H))) (slip-controlled), v rises from V1/(2 V2) to 0.5 over
// D_v = c_v V2 H / sqrt(P) (time-controlled), mu relaxes from mu_peak to mu_ss over D_v; each layer adds a
// layer-wide offset and white noise per sample.
ge::LayerGroup synthetic_group(const std::string& name, double P, double V1, std::vector<double> V2s, int layers,
                               std::uint64_t seed) {
  constexpr double H = 12.0, k_H = 0.1, c_v = 0.25, dH = 0.1;
  ge::LayerGroup g = ge::test::synthetic_group(name, P, H, V1, V2s, 15);
  ge::test::Normal n01(seed);
  for (int l = 0; l < layers; ++l) {
    ge::LayerRecord r = ge::test::passed_layer(seed + static_cast<std::uint64_t>(l));
    for (int o = 0; o < 2; ++o) {
      ge::OriginRecord org;
      org.H_before = H + 0.05 * n01();
      org.mu_before = org.mu_top_before = org.mu_bottom_before = 0.34 + 0.01 * n01();
      org.v_before = 0.5;
      for (double V2 : V2s) {
        ge::BranchRecord b;
        b.V2 = V2;
        const double Dv = c_v * V2 * H / std::sqrt(P);
        b.window_slip = std::max(8.0, 15.0 * H / std::sqrt(P) * V2);
        const auto lengths = ge::record_sample_steps(g.protocol, b.window_slip, V2, 0.05);
        double edge = 0.0;
        const double offset = 0.005 * n01();
        for (auto len : lengths) {
          const double x = edge + 0.5 * len * V2 * 0.05;
          edge += len * V2 * 0.05;
          b.after.x.push_back(x);
          b.after.t.push_back(x / V2);
          b.after.H.push_back(org.H_before + dH * (1.0 - std::exp(-x / (k_H * H))) + offset + 0.004 * n01());
          const double mu = 0.36 + 0.05 * std::exp(-x / Dv) + 0.004 * n01();
          b.after.mu.push_back(mu);
          b.after.mu_top.push_back(mu);
          b.after.mu_bottom.push_back(mu);
          b.after.v.push_back(0.5 - (0.5 - 0.5 * V1 / V2) * std::exp(-x / Dv) + 0.01 * n01());
        }
        org.branches.push_back(std::move(b));
      }
      r.origins.push_back(std::move(org));
    }
    g.layers.push_back(std::move(r));
  }
  return g;
}

const ge::MeasureScaling& scaling_of(const ge::CampaignAnalysis& a, const std::string& name) {
  for (const auto& s : a.scaling)
    if (s.measure == name) return s;
  throw std::runtime_error("no measure " + name);
}

}  // namespace

TEST_CASE("analyse_campaign tells a slip-controlled H from a time-controlled velocity profile", "[layer][campaign]") {
  const std::vector<ge::LayerGroup> groups{synthetic_group("hi", 1e-2, 1e-4, {1e-3, 3e-3, 1e-2}, 6, 11),
                                           synthetic_group("lo", 1e-3, 3e-5, {3e-4, 1e-3, 3e-3}, 6, 101)};
  ge::CaseAnalysisOptions options;
  options.stationarity.window_slip = 0.0;  // synthetic layers carry no V1 trace: every origin enters
  const ge::CampaignAnalysis a = ge::analyse_campaign(groups, options);
  REQUIRE(a.cases.size() == 6);
  for (const auto& c : a.cases) {
    CHECK(c.curve.layers.size() == 6);
    CHECK(c.curve.origins == 2);
    REQUIRE(c.H1);
    CHECK(c.H1->modes[0].D == Approx(1.2).epsilon(0.25));  // k_H H
  }
  const auto& H1 = scaling_of(a, "H.1");
  REQUIRE(H1.hypotheses);
  CHECK(H1.hypotheses->verdict == gouge::analysis::Verdict::slip_controlled);
  CHECK(H1.hypotheses->B.values[0].value == Approx(0.1).epsilon(0.15));
  const auto& v1 = scaling_of(a, "v.1");
  for (const auto& f : v1.failures) WARN(f);
  for (const auto& e : v1.excluded) WARN(e);
  REQUIRE(v1.hypotheses);
  CHECK(v1.hypotheses->verdict == gouge::analysis::Verdict::time_controlled);
  CHECK(v1.hypotheses->A.values[0].value == Approx(0.25).epsilon(0.15));
  REQUIRE(v1.joint);
  REQUIRE(v1.joint->a);
  CHECK(v1.joint->a->value == Approx(1.0).margin(0.15));
  REQUIRE(v1.joint->b);
  CHECK(v1.joint->b->value == Approx(-0.5).margin(0.15));
  // The jackknife over layers gives every usable point its error.
  for (const auto& p : v1.points) CHECK(p.D_err > 0.0);
}

TEST_CASE("average_case leaves out layers that failed the gate and says why", "[layer][campaign]") {
  ge::LayerGroup g = synthetic_group("g", 1e-2, 1e-4, {1e-3}, 4, 5);
  g.layers[2].gate.passed = false;
  ge::StationarityOptions off;
  off.window_slip = 0.0;  // the run's gate decides
  const ge::CaseCurve c = ge::average_case(g, 1e-3, {0, 1, 2, 3}, off);
  CHECK(c.layers == std::vector<int>{0, 1, 3});
  REQUIRE(c.excluded.size() == 1);
  CHECK_THAT(c.excluded[0], Catch::Contains("stationarity gate not passed"));
  for (auto& l : g.layers) l.gate.passed = false;
  CHECK_THROWS_AS(ge::average_case(g, 1e-3, {0, 1, 2, 3}, off), gouge::analysis::FitError);
}

namespace {

// One group whose mu relaxes by one exponential over the slip D_mu (any V2), from mu_ss + A to mu_ss, plus
// a creep that never levels off, -A_creep ln(1 + x / x_creep) (0 for none), with noise correlated along the slip (AR(1) over
// corr_slip, as the DEM's mu fluctuates) and a per-record offset. H and v are flat.
// `amplitude`, `D_of`: the mode's amplitude and scale per layer (empty: 0.03 and D_mu for every layer).
ge::LayerGroup mu_group(const std::string& name, int layers, std::uint64_t seed, double D_mu, double A_creep, double x_creep,
                        double noise, const std::vector<double>& amplitude = {}, const std::vector<double>& D_of = {}) {
  constexpr double corr_slip = 0.3;
  ge::LayerGroup g = ge::test::synthetic_group(name, 1e-2, 12.0, 1e-4, {1e-3, 3e-3, 1e-2}, 20);
  ge::test::Normal n01(seed);
  for (int l = 0; l < layers; ++l) {
    ge::LayerRecord r = ge::test::passed_layer(seed + static_cast<std::uint64_t>(l));
    ge::OriginRecord org;
    org.H_before = 12.0;
    org.mu_before = org.mu_top_before = org.mu_bottom_before = 0.35 + 0.005 * n01();
    org.v_before = 0.5;
    for (double V2 : g.protocol.V2) {
      ge::BranchRecord b;
      b.V2 = V2;
      b.window_slip = 8.0;
      const auto lengths = ge::record_sample_steps(g.protocol, b.window_slip, V2, 0.05);
      double edge = 0.0, e = n01(), x_prev = 0.0;
      for (auto len : lengths) {
        const double x = edge + 0.5 * len * V2 * 0.05;
        edge += len * V2 * 0.05;
        const double rho = std::exp(-(x - x_prev) / corr_slip);
        e = rho * e + std::sqrt(1.0 - rho * rho) * n01();
        x_prev = x;
        b.after.x.push_back(x);
        b.after.t.push_back(x / V2);
        b.after.H.push_back(12.0);
        const double A = amplitude.empty() ? 0.03 : amplitude[static_cast<std::size_t>(l)];
        const double D = D_of.empty() ? D_mu : D_of[static_cast<std::size_t>(l)];
        const double mu = org.mu_before + A * std::exp(-x / D) - A_creep * std::log1p(x / x_creep) + noise * e;
        b.after.mu.push_back(mu);
        b.after.mu_top.push_back(mu);
        b.after.mu_bottom.push_back(mu);
        b.after.v.push_back(0.5 - 0.45 * std::exp(-x / 0.02));
      }
      org.branches.push_back(std::move(b));
    }
    r.origins.push_back(std::move(org));
    g.layers.push_back(std::move(r));
  }
  return g;
}

// How many of the cases of `trials` synthetic groups flag mu.1 window_limited by a refit (not by the
// 1/3-of-the-window rule), with the jackknife check or with the fits' own errors.
int window_alarms(bool jackknife, int trials, double A_creep, double x_creep, double noise) {
  int alarms = 0;
  for (int t = 0; t < trials; ++t) {
    ge::CaseAnalysisOptions o;
    o.stationarity.window_slip = 0.0;
    o.jackknife_window_check = jackknife;
    const ge::CampaignAnalysis a = ge::analyse_campaign(
        {mu_group("mu", 10, 7919 * static_cast<std::uint64_t>(t) + 3, 1.5, A_creep, x_creep, noise)}, o);
    for (const auto& c : a.cases)
      for (const auto& m : c.measures)
        if (m.name == "mu.1" && m.reasons.find("of the window") != std::string::npos &&
            m.reasons.find("on all of it") != std::string::npos)
          ++alarms;
  }
  return alarms;
}

}  // namespace

// A correct one-mode relaxation must rarely be called window-limited: the jackknife check's false alarms
// stay near what a 2-sigma test on two nested windows gives, while the fits' own errors, blind to the
// correlation of the noise along the slip, cry wolf more often. A creep that never levels off is caught.
TEST_CASE("the window check by the jackknife over layers: few false alarms, a creep caught", "[layer][campaign]") {
  constexpr int trials = 6;  // x 3 cases
  const int jk_false = window_alarms(true, trials, 0.0, 1.0, 0.02);
  const int fit_false = window_alarms(false, trials, 0.0, 1.0, 0.02);
  CHECK(jk_false <= 4);  // of 18
  CHECK(fit_false > jk_false);
  // -0.03 ln(1 + x / 0.5) beside the mode: the one-mode D moves by ~25 % when the window is halved.
  const int jk_true = window_alarms(true, trials, 0.03, 0.5, 0.002);
  CHECK(jk_true >= 15);  // of 18
}

// A relaxation carried by one layer of three, beside a slow drift (D = 1000 d) in the other two: the average is
// resolved, but without that layer the fit runs to its search bound, so the spread of the deletions says
// nothing about D's error. The case must be left out as unstable (no jackknife error), while the same case with
// the mode in every layer keeps its error.
TEST_CASE("analyse_campaign: a case whose layer deletions leave the fit undetermined has no jackknife error",
          "[layer][campaign]") {
  const auto mu1 = [](const ge::CampaignAnalysis& a, double V2, double& jk) -> const ge::Measure& {
    for (std::size_t c = 0; c < a.cases.size(); ++c)
      if (a.cases[c].curve.V2 == V2)
        for (std::size_t m = 0; m < a.cases[c].measures.size(); ++m)
          if (a.cases[c].measures[m].name == "mu.1") {
            jk = a.jackknife_err[c][m];
            return a.cases[c].measures[m];
          }
    FAIL("no mu.1 measure at V2 = " << V2);
    throw;
  };
  double jk = 0.0;
  ge::CaseAnalysisOptions o;
  o.stationarity.window_slip = 0.0;  // the synthetic layers have no trace at V1
  const ge::CampaignAnalysis one = ge::analyse_campaign(
      {mu_group("one", 3, 11, 1.0, 0.0, 1.0, 0.001, {0.06, 0.5, 0.5}, {1.0, 1000.0, 1000.0})}, o);
  const ge::Measure& m1 = mu1(one, 3e-3, jk);
  INFO(m1.reasons);
  CHECK_FALSE(m1.usable);
  CHECK(m1.reasons.find("unstable: the deletion of the layer of seed 11 ") != std::string::npos);
  CHECK(std::isnan(jk));
  const auto& s1 = scaling_of(one, "mu.1");
  CHECK(
      std::none_of(s1.point_cases.begin(), s1.point_cases.end(), [](const std::string& c) { return c == "one V2=0.003"; }));

  const ge::CampaignAnalysis all = ge::analyse_campaign({mu_group("all", 3, 11, 1.0, 0.0, 1.0, 0.001, {0.02, 0.02, 0.02})},
                                                        o);
  const ge::Measure& m3 = mu1(all, 3e-3, jk);
  CHECK(m3.determined);
  CHECK(m3.reasons.find("unstable") == std::string::npos);
  CHECK(std::isfinite(jk));
  CHECK(jk > 0.0);
}
