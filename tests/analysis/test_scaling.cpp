// SPDX-License-Identifier: MIT
// The joint power law recovers known exponents with calibrated errors and refuses what it cannot
// identify; compare_hypotheses tells time-controlled, slip-controlled and mixed synthetic data apart
// and says so when it cannot; the cluster jackknife of a scaling fit works through scaling_jackknife.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include "gouge/analysis/scaling.hpp"

using namespace gouge::analysis;

namespace {

// 4 V2 x 3 P x 2 H cases in DEM units; D = model(V2, P, H) with relative error rel (D_err = rel * truth).
template <class Model>
std::vector<ScalingPoint> cases(const Model& model, double rel, std::mt19937_64& rng) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<ScalingPoint> pts;
  int id = 0;
  for (double V2 : {0.01, 0.02, 0.05, 0.1})
    for (double P : {0.001, 0.004, 0.016})
      for (double H : {20.0, 40.0}) {
        const double truth = model(V2, P, H);
        pts.push_back({V2, P, H, truth * (1.0 + rel * gauss(rng)), rel * truth, {id++}});
      }
  return pts;
}

const auto power_law = [](double V2, double P, double H) { return 0.8 * V2 * std::pow(P, -0.5) * H; };
const auto time_controlled = [](double V2, double P, double H) { return 0.5 * V2 * H / std::sqrt(P); };
const auto slip_controlled = [](double, double, double H) { return 0.2 * H; };
const auto both = [](double V2, double P, double H) { return 0.1 * H + 0.25 * V2 * H / std::sqrt(P); };

}  // namespace

TEST_CASE("joint power law: exact data give the exponents exactly", "[analysis][scaling]") {
  std::mt19937_64 rng(1);
  const auto pts = cases(power_law, 0.0, rng);
  std::vector<ScalingPoint> weighted = pts;
  for (auto& p : weighted) p.D_err = 0.05 * p.D;
  const JointPowerLawFit f = fit_joint_power_law(weighted);
  REQUIRE(f.a);
  REQUIRE(f.b);
  REQUIRE(f.h);
  CHECK(f.a->value == Approx(1.0).epsilon(1e-10));
  CHECK(f.b->value == Approx(-0.5).epsilon(1e-10));
  CHECK(f.h->value == Approx(1.0).epsilon(1e-10));
  CHECK(f.C == Approx(0.8).epsilon(1e-9));
  CHECK(f.chi2 == Approx(0.0).margin(1e-16));
  CHECK(f.dof == 20);
  CHECK(f.parameters == std::vector<std::string>{"ln_C", "a", "b", "h"});
  CHECK(f.covariance.size() == 16);
  CHECK(f.notes.empty());
}

TEST_CASE("joint power law: errors from the covariance are the spread over 200 noisy sets", "[analysis][scaling]") {
  std::mt19937_64 rng(42);
  const int trials = 200;
  int cover[3] = {0, 0, 0};
  double sum[3] = {0, 0, 0}, sum2[3] = {0, 0, 0}, err[3] = {0, 0, 0};
  const double truth[3] = {1.0, -0.5, 1.0};
  for (int t = 0; t < trials; ++t) {
    const JointPowerLawFit f = fit_joint_power_law(cases(power_law, 0.05, rng));
    const Estimate e[3] = {*f.a, *f.b, *f.h};
    for (int k = 0; k < 3; ++k) {
      if (std::abs(e[k].value - truth[k]) < e[k].err) ++cover[k];
      sum[k] += e[k].value, sum2[k] += e[k].value * e[k].value, err[k] += e[k].err / trials;
    }
  }
  for (int k = 0; k < 3; ++k) {
    const double mean = sum[k] / trials, sd = std::sqrt((sum2[k] - trials * mean * mean) / (trials - 1));
    INFO("exponent " << k << ": mean " << mean << ", spread " << sd << ", reported " << err[k] << " (ratio " << err[k] / sd
                     << "), coverage " << cover[k] / double(trials));
    CHECK(std::abs(mean - truth[k]) < 4.0 * sd / std::sqrt(trials));
    CHECK(err[k] == Approx(sd).epsilon(0.25));
    CHECK(cover[k] / double(trials) == Approx(0.683).margin(0.09));
  }
}

TEST_CASE("joint power law: an exponent whose variable never changes is reported as not identifiable",
          "[analysis][scaling]") {
  std::mt19937_64 rng(3);
  std::vector<ScalingPoint> pts;
  for (auto p : cases(power_law, 0.0, rng))
    if (p.P == 0.004) pts.push_back(p), pts.back().D_err = 0.05 * p.D;
  const JointPowerLawFit f = fit_joint_power_law(pts);
  CHECK_FALSE(f.b);
  REQUIRE(f.a);
  REQUIRE(f.h);
  CHECK(f.a->value == Approx(1.0).epsilon(1e-10));
  CHECK(f.h->value == Approx(1.0).epsilon(1e-10));
  CHECK(f.C == Approx(0.8 / std::sqrt(0.004)).epsilon(1e-9));  // P^b absorbed into C
  CHECK(f.parameters == std::vector<std::string>{"ln_C", "a", "h"});
  REQUIRE(f.notes.size() == 1);
  CHECK(f.notes[0].find("b not identifiable") != std::string::npos);
}

TEST_CASE("joint power law: variables changed together, too few points or bad values are refused", "[analysis][scaling]") {
  std::vector<ScalingPoint> pts;
  for (double V2 : {0.01, 0.02, 0.05, 0.1})
    for (double H : {20.0, 40.0}) pts.push_back({V2, 10.0 * V2, H, V2 * H, 0.05 * V2 * H, {}});
  CHECK_THROWS_WITH(fit_joint_power_law(pts), Catch::Contains("not independent"));
  const std::vector<ScalingPoint> few(pts.begin(), pts.begin() + 2);
  CHECK_THROWS_AS(fit_joint_power_law(few), FitError);
  pts[3].D_err = 0.0;
  CHECK_THROWS_WITH(fit_joint_power_law(pts), Catch::Contains("point 3 has D_err = 0"));
}

TEST_CASE("hypotheses: exact data are fitted exactly by their own model", "[analysis][scaling]") {
  std::mt19937_64 rng(4);
  auto pts = cases(both, 0.0, rng);
  for (auto& p : pts) p.D_err = 0.05 * p.D;
  const HypothesisFit m = fit_mixed(pts);
  CHECK(m.values[0].value == Approx(0.1).epsilon(1e-10));   // k
  CHECK(m.values[1].value == Approx(0.25).epsilon(1e-10));  // c
  CHECK(m.dof == 22);
  CHECK(m.p_value == Approx(1.0));
  CHECK(time_controlled_slip({0.02, 0.004, 40.0, 0, 0, {}}) == Approx(0.02 * 40.0 / std::sqrt(0.004)));
}

namespace {
struct VerdictCount {
  int right = 0;
  int trials = 0;
};
template <class Model>
VerdictCount verdicts(const Model& model, Verdict expected, std::uint64_t seed, int trials,
                      const std::function<void(const HypothesisComparison&)>& each) {
  std::mt19937_64 rng(seed);
  VerdictCount v;
  v.trials = trials;
  for (int t = 0; t < trials; ++t) {
    const HypothesisComparison c = compare_hypotheses(cases(model, 0.05, rng));
    if (c.verdict == expected) ++v.right;
    if (t == 0) each(c);
  }
  return v;
}
}  // namespace

TEST_CASE("compare_hypotheses: one-term data accept their own hypothesis and reject the other", "[analysis][scaling]") {
  // Time-controlled data (c = 0.5) accept A and reject B; slip-controlled data (k = 0.2) the reverse.
  // A right model is rejected at alpha = 1 %, and mixed preferred over it at 1 %: >= 95 of 100 right.
  const bool time = GENERATE(true, false);
  const Verdict expected = time ? Verdict::time_controlled : Verdict::slip_controlled;
  const auto check_first = [&](const HypothesisComparison& c) {
    INFO(c.explanation);
    const HypothesisFit& own = time ? c.A : c.B;
    const HypothesisFit& other = time ? c.B : c.A;
    CHECK_FALSE(own.rejected);
    CHECK(other.rejected);
    CHECK(std::abs(own.values[0].value - (time ? 0.5 : 0.2)) < 3.0 * own.values[0].err);
    CHECK(c.explanation.rfind(std::string(verdict_name(expected)), 0) == 0);
  };
  const auto v = time ? verdicts(time_controlled, expected, 11, 100, check_first)
                      : verdicts(slip_controlled, expected, 12, 100, check_first);
  INFO(v.right << " of " << v.trials << " verdicts " << verdict_name(expected));
  CHECK(v.right >= 95);
}

TEST_CASE("compare_hypotheses: data with both terms prefer mixed", "[analysis][scaling]") {
  const auto v = verdicts(both, Verdict::mixed, 13, 100, [](const HypothesisComparison& c) {
    INFO(c.explanation);
    CHECK(c.A.rejected);
    CHECK(c.B.rejected);
    CHECK_FALSE(c.mixed.rejected);
    CHECK(c.p_F_vs_A < 0.01);
    CHECK(c.p_F_vs_B < 0.01);
    CHECK(std::abs(c.mixed.values[0].value - 0.1) < 3.0 * c.mixed.values[0].err);
    CHECK(std::abs(c.mixed.values[1].value - 0.25) < 3.0 * c.mixed.values[1].err);
  });
  INFO(v.right << " of " << v.trials << " verdicts mixed");
  CHECK(v.right >= 95);
}

TEST_CASE("compare_hypotheses: errors too large to tell A from B say so", "[analysis][scaling]") {
  std::mt19937_64 rng(14);
  auto pts = cases(slip_controlled, 0.0, rng);
  for (auto& p : pts) p.D_err = 2.0 * p.D;  // D known only to a factor of a few
  const HypothesisComparison c = compare_hypotheses(pts);
  INFO(c.explanation);
  CHECK(c.verdict == Verdict::indistinguishable);
  CHECK(c.explanation.find("cannot tell them apart") != std::string::npos);
  // All points at one V2 / sqrt(P): A and B are the same model.
  std::vector<ScalingPoint> same;
  for (double H : {20.0, 40.0, 80.0}) same.push_back({0.02, 0.004, H, 0.2 * H, 0.01 * H, {}});
  CHECK_THROWS_WITH(compare_hypotheses(same), Catch::Contains("same model"));
}

TEST_CASE("compare_hypotheses: every hypothesis rejected is the verdict none", "[analysis][scaling]") {
  std::mt19937_64 rng(15);
  // D ∝ V2^0.5: neither linear in V2 H / sqrt(P) nor independent of V2, nor a sum of the two.
  const auto other = [](double V2, double P, double H) { return 5.0 * std::sqrt(V2) * H * std::pow(P, 0.2); };
  const HypothesisComparison c = compare_hypotheses(cases(other, 0.02, rng));
  INFO(c.explanation);
  CHECK(c.verdict == Verdict::none);
  CHECK(verdict_name(c.verdict) == "none");
}

TEST_CASE("scaling_jackknife: layers left out one at a time, points refitted or dropped", "[analysis][scaling]") {
  // Six cases, each measured on four layers of its own (cluster ids 4 i .. 4 i + 3): D is the mean over
  // its layers, each layer's D = truth (1 + 0.1 g). The jackknife error of c (hypothesis A) against
  // the covariance error of the fit (the weights D_err = truth 0.1 / 2 are exact here), over 100 sets.
  std::mt19937_64 rng(16);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const int trials = 100, layers = 4;
  double ratio = 0.0;
  for (int t = 0; t < trials; ++t) {
    std::vector<ScalingPoint> pts;
    std::vector<std::vector<double>> per_layer;
    int id = 0;
    for (double V2 : {0.01, 0.03, 0.1})
      for (double P : {0.002, 0.008}) {
        const double truth = time_controlled(V2, P, 30.0);
        std::vector<double> d;
        ScalingPoint p{V2, P, 30.0, 0.0, 0.1 * truth / std::sqrt(layers), {}};
        for (int l = 0; l < layers; ++l) d.push_back(truth * (1.0 + 0.1 * gauss(rng))), p.clusters.push_back(id++);
        for (double v : d) p.D += v / layers;
        pts.push_back(p);
        per_layer.push_back(d);
      }
    int refits = 0;
    const PointRefit refit = [&](std::size_t i, int left_out) -> std::optional<ScalingPoint> {
      ++refits;
      ScalingPoint p = pts[i];
      p.D = 0.0;
      for (int l = 0; l < layers; ++l)
        if (p.clusters[static_cast<std::size_t>(l)] != left_out)
          p.D += per_layer[i][static_cast<std::size_t>(l)] / (layers - 1);
      p.D_err *= std::sqrt(layers / (layers - 1.0));
      return p;
    };
    const PointsEstimator c_of = [](std::span<const ScalingPoint> p) {
      return std::vector<double>{fit_time_controlled(p).values[0].value};
    };
    const JackknifeResult jk = scaling_jackknife(pts, refit, c_of);
    CHECK(jk.clusters == 24);
    CHECK(refits == 24);  // each deletion refits only the one point measured on that layer
    REQUIRE(jk.error[0]);
    ratio += *jk.error[0] / fit_time_controlled(pts).values[0].err / trials;
  }
  INFO("mean jackknife / covariance error " << ratio);
  CHECK(ratio == Approx(1.0).epsilon(0.15));

  // A point measured on one layer alone is dropped when that layer is left out.
  std::vector<ScalingPoint> pts{
      {0.01, 0.002, 30, 3.0, 0.1, {0, 1}}, {0.03, 0.002, 30, 9.0, 0.3, {2}}, {0.1, 0.008, 30, 17.0, 0.5, {3, 4}}};
  const auto rest = without_cluster(pts, 2, [](std::size_t, int) -> std::optional<ScalingPoint> { return std::nullopt; });
  CHECK(rest.size() == 2);
  CHECK(cluster_ids(pts) == std::vector<int>{0, 1, 2, 3, 4});
}
