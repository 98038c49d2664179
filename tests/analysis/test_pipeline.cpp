// SPDX-License-Identifier: MIT
// The pipeline as docs/analysis.md shows it: per case, D from the layers' average curve with a
// layer jackknife error; across cases, the verdict and the layer jackknife of c. Synthetic H(x) curves
// of a time-controlled relaxation (D = 0.5 V2 H / sqrt(P)), eight layers per case.
#include <catch2/catch.hpp>

#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include "gouge/analysis/jackknife.hpp"
#include "gouge/analysis/relaxation.hpp"
#include "gouge/analysis/scaling.hpp"

using namespace gouge::analysis;

namespace {

struct Case {
  double V2 = 0.0, P = 0.0, H = 0.0;
  std::vector<double> x;
  std::vector<std::vector<double>> y;  // [layer][point]
  std::vector<int> layer_ids;          // one id per layer, distinct over all cases
  [[nodiscard]] int layers() const { return static_cast<int>(y.size()); }
};

// Each layer: H(x) = H + 0.5 (1 - exp(-x / D_layer)), D_layer = D (1 + 0.05 g), white noise 0.01 per point;
// the record is 6 D long.
std::vector<Case> make_cases(std::mt19937_64& rng) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<Case> cases;
  int id = 0;
  for (double V2 : {0.01, 0.03, 0.1})
    for (double P : {0.002, 0.008}) {
      Case c{V2, P, 30.0, {}, {}, {}};
      const double D = 0.5 * V2 * c.H / std::sqrt(P);
      for (int i = 0; i < 100; ++i) c.x.push_back(6.0 * D * i / 99.0);
      for (int l = 0; l < 8; ++l) {
        const double D_layer = D * (1.0 + 0.05 * gauss(rng));
        std::vector<double> y;
        for (double x : c.x) y.push_back(c.H + 0.5 * (1.0 - std::exp(-x / D_layer)) + 0.01 * gauss(rng));
        c.y.push_back(std::move(y));
        c.layer_ids.push_back(id++);
      }
      cases.push_back(std::move(c));
    }
  return cases;
}

struct Mean {
  std::vector<double> y, err;
};
// The average over the given layers and its standard error per point.
Mean mean_over(const std::vector<std::vector<double>>& y, const std::vector<int>& layers) {
  const std::size_t np = y.front().size();
  const double n = static_cast<double>(layers.size());
  Mean m{std::vector<double>(np, 0.0), std::vector<double>(np, 0.0)};
  for (int l : layers)
    for (std::size_t i = 0; i < np; ++i) m.y[i] += y[static_cast<std::size_t>(l)][i] / n;
  for (int l : layers)
    for (std::size_t i = 0; i < np; ++i) {
      const double d = y[static_cast<std::size_t>(l)][i] - m.y[i];
      m.err[i] += d * d / (n - 1.0) / n;
    }
  for (double& e : m.err) e = std::sqrt(e);
  return m;
}

}  // namespace

TEST_CASE("pipeline: per-case fits with layer errors, then the hypotheses and the error of c", "[analysis][pipeline]") {
  std::mt19937_64 rng(20);
  const std::vector<Case> cases = make_cases(rng);
  // [snippet:pipeline]
  // One case: D from the average over the kept layers.
  const auto fit_case = [](const Case& c, const std::vector<int>& layers) {
    const Mean m = mean_over(c.y, layers);  // the average curve and its standard error per point
    ModeFitOptions o;
    o.monotone = true;
    return fit_modes(c.x, m.y, m.err, 1, o);
  };
  // Per case: D and its error over layers (a cluster jackknife whose estimator fits).
  std::vector<ScalingPoint> points;
  for (const Case& c : cases) {
    std::vector<int> all(static_cast<std::size_t>(c.layers()));
    std::iota(all.begin(), all.end(), 0);
    const ModeFit full = fit_case(c, all);
    REQUIRE(usable(full));  // or record describe(full) and leave the case out
    const JackknifeResult jk = cluster_jackknife(
        c.layers(), [&](const ClusterSubset& s) { return std::vector<double>{fit_case(c, s.indices).modes[0].D}; });
    points.push_back({c.V2, c.P, c.H, jk.estimate[0], jk.error[0].value(), c.layer_ids});
  }

  // Across cases: the verdict, and the error of c over layers (a deletion refits only the case
  // measured on that layer).
  const HypothesisComparison verdict = compare_hypotheses(points);
  const PointRefit refit = [&](std::size_t i, int layer) -> std::optional<ScalingPoint> {
    const Case& c = cases[i];
    std::vector<int> kept;
    for (int l = 0; l < c.layers(); ++l)
      if (c.layer_ids[static_cast<std::size_t>(l)] != layer) kept.push_back(l);
    ScalingPoint p = points[i];
    p.D = fit_case(c, kept).modes[0].D;
    return p;
  };
  const JackknifeResult c_err = scaling_jackknife(points, refit, [](std::span<const ScalingPoint> p) {
    return std::vector<double>{fit_time_controlled(p).values[0].value};
  });
  // [/snippet:pipeline]
  INFO(verdict.explanation);
  CHECK(verdict.verdict == Verdict::time_controlled);
  REQUIRE(c_err.error[0]);
  INFO("c = " << c_err.estimate[0] << " +- " << *c_err.error[0] << " (jackknife), +- " << verdict.A.values[0].err
              << " (fit)");
  CHECK(std::abs(c_err.estimate[0] - 0.5) < 3.0 * *c_err.error[0]);
  CHECK(c_err.clusters == 48);
}
