// SPDX-License-Identifier: MIT
// The cluster jackknife gives the right error for clustered data (coverage of the truth near 68 %)
// where a per-member error is far too small; failures are counted and reported, not hidden.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "gouge/analysis/jackknife.hpp"
#include "gouge/analysis/relaxation.hpp"

using namespace gouge::analysis;

TEST_CASE("cluster jackknife of a mean is the standard error of the cluster means", "[analysis][jackknife]") {
  const std::vector<double> v{1.0, 2.5, 0.5, 4.0, 3.0, 2.0};
  const auto mean_of = [&](const ClusterSubset& s) {
    double m = 0.0;
    for (int i : s.indices) m += v[static_cast<std::size_t>(i)];
    return std::vector<double>{m / static_cast<double>(s.indices.size())};
  };
  const JackknifeResult jk = cluster_jackknife(static_cast<int>(v.size()), mean_of);
  double m = 0.0, ss = 0.0;
  for (double e : v) m += e / 6.0;
  for (double e : v) ss += (e - m) * (e - m);
  REQUIRE(jk.error[0]);
  CHECK(jk.estimate[0] == Approx(m));
  CHECK(*jk.mean[0] == Approx(m));
  CHECK(*jk.error[0] == Approx(std::sqrt(ss / 5.0 / 6.0)).epsilon(1e-12));
  CHECK(*jk.bias_corrected[0] == Approx(m));  // a linear estimator has no bias
  CHECK(jk.covariance[0] == Approx(*jk.error[0] * *jk.error[0]));
  CHECK(jk.failed == 0);
  CHECK(jk.replicates.size() == 6);
}

namespace {
// n_clusters clusters of `members` members: member = truth + cluster effect (sd 1) + own noise (sd 0.3),
// so members of a cluster are correlated 0.92.
std::vector<std::vector<double>> clustered(std::mt19937_64& rng, int n_clusters, int members, double truth) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<std::vector<double>> c(static_cast<std::size_t>(n_clusters));
  for (auto& cluster : c) {
    const double effect = gauss(rng);
    for (int m = 0; m < members; ++m) cluster.push_back(truth + effect + 0.3 * gauss(rng));
  }
  return c;
}
}  // namespace

TEST_CASE("cluster jackknife covers the truth 68 % of the time where a per-member error does not", "[analysis][jackknife]") {
  std::mt19937_64 rng(314);
  const double truth = 3.0;
  const int trials = 400, n = 20, members = 10;
  int jk_cover = 0, naive_cover = 0;
  for (int t = 0; t < trials; ++t) {
    const auto data = clustered(rng, n, members, truth);
    const auto grand_mean = [&](const ClusterSubset& s) {
      double sum = 0.0;
      int count = 0;
      for (int i : s.indices)
        for (double v : data[static_cast<std::size_t>(i)]) sum += v, ++count;
      return std::vector<double>{sum / count};
    };
    const JackknifeResult jk = cluster_jackknife(n, grand_mean);
    if (std::abs(jk.estimate[0] - truth) < *jk.error[0]) ++jk_cover;
    // Per member: sd of all members / sqrt(number of members), as if they were independent.
    double m = jk.estimate[0], ss = 0.0;
    for (const auto& c : data)
      for (double v : c) ss += (v - m) * (v - m);
    const double naive = std::sqrt(ss / (n * members - 1) / (n * members));
    if (std::abs(m - truth) < naive) ++naive_cover;
  }
  const double jk_rate = jk_cover / double(trials), naive_rate = naive_cover / double(trials);
  INFO("coverage: jackknife " << jk_rate << ", per member " << naive_rate);
  // Student t with 19 dof: P(|t| < 1) = 0.670; binomial standard error over 400 trials 2.4 %.
  CHECK(jk_rate >= 0.60);
  CHECK(jk_rate <= 0.76);
  // The per-member error is sqrt(1.09 / 200) against the true sqrt(1/20 + 0.09/200): ~1/3 of it, coverage ~26 %.
  CHECK(naive_rate < 0.40);
}

namespace {
// A layer's curve: 1 - 0.3 exp(-x / 2) plus a slow wander of its own (three random Fourier modes,
// 0.01 each: correlated along the whole record, as a layer's H wanders), plus a small white noise per
// time origin (member). Members of one layer share the wander.
struct Layers {
  std::vector<double> x;
  std::vector<std::vector<std::vector<double>>> y;  // [layer][member][point]
};
Layers layered_curves(std::mt19937_64& rng, int n_layers, int members) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  Layers L;
  const double X = 12.0;
  for (int i = 0; i < 80; ++i) L.x.push_back(X * i / 79.0);
  for (int l = 0; l < n_layers; ++l) {
    const double g1 = gauss(rng), g2 = gauss(rng), g3 = gauss(rng);
    std::vector<std::vector<double>> layer;
    for (int m = 0; m < members; ++m) {
      std::vector<double> y;
      for (double x : L.x) {
        const double wander = 0.01 * (g1 * std::sin(std::numbers::pi * x / X) + g2 * std::sin(2 * std::numbers::pi * x / X) +
                                      g3 * std::cos(std::numbers::pi * x / X));
        y.push_back(1.0 - 0.3 * std::exp(-x / 2.0) + wander + 0.003 * gauss(rng));
      }
      layer.push_back(std::move(y));
    }
    L.y.push_back(std::move(layer));
  }
  return L;
}
}  // namespace

TEST_CASE("cluster jackknife of a fitted scale: layers as clusters cover the truth, time origins do not",
          "[analysis][jackknife]") {
  std::mt19937_64 rng(2718);
  const int trials = 200, n = 20, members = 4;
  int jk_cover = 0, naive_cover = 0;
  ModeFitOptions o;
  o.window_check = false;  // the estimator fits; the checks are not what is measured here
  for (int t = 0; t < trials; ++t) {
    const Layers L = layered_curves(rng, n, members);
    const std::size_t np = L.x.size();
    // The average over the kept layers' members and its per-point standard error from the member
    // spread (what a fit weighted by the ensemble spread uses).
    const auto average = [&](const ClusterSubset& s, std::vector<double>& y, std::vector<double>& err) {
      y.assign(np, 0.0), err.assign(np, 0.0);
      int count = 0;
      for (int l : s.indices)
        for (const auto& m : L.y[static_cast<std::size_t>(l)]) {
          for (std::size_t i = 0; i < np; ++i) y[i] += m[i];
          ++count;
        }
      for (std::size_t i = 0; i < np; ++i) y[i] /= count;
      for (int l : s.indices)
        for (const auto& m : L.y[static_cast<std::size_t>(l)])
          for (std::size_t i = 0; i < np; ++i) err[i] += (m[i] - y[i]) * (m[i] - y[i]);
      for (std::size_t i = 0; i < np; ++i) err[i] = std::sqrt(err[i] / (count - 1) / count);
    };
    double naive_err = 0.0;
    const auto fitted_D = [&](const ClusterSubset& s) {
      std::vector<double> y, err;
      average(s, y, err);
      const ModeFit f = fit_modes(L.x, y, err, 1, o);
      if (s.left_out < 0) naive_err = f.modes[0].D_err;
      return std::vector<double>{f.modes[0].D};
    };
    const JackknifeResult jk = cluster_jackknife(n, fitted_D);
    REQUIRE(jk.error[0]);
    if (std::abs(jk.estimate[0] - 2.0) < *jk.error[0]) ++jk_cover;
    if (std::abs(jk.estimate[0] - 2.0) < naive_err) ++naive_cover;
  }
  const double jk_rate = jk_cover / double(trials), naive_rate = naive_cover / double(trials);
  INFO("coverage: jackknife over layers " << jk_rate << ", fit weighted by the member spread " << naive_rate);
  // Over 200 trials the binomial standard error is 3.3 %.
  CHECK(jk_rate >= 0.58);
  CHECK(jk_rate <= 0.78);
  CHECK(naive_rate < 0.45);
}

TEST_CASE("cluster jackknife reports failed deletions instead of an error from fewer", "[analysis][jackknife]") {
  const auto est = [](const ClusterSubset& s) {
    if (s.left_out == 3) throw FitError("no fit without cluster 3");
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return std::vector<double>{static_cast<double>(s.indices.size()), s.left_out == 1 ? nan : 2.0 * s.indices.size()};
  };
  const JackknifeResult jk = cluster_jackknife(5, est);
  CHECK(jk.failed == 1);
  CHECK(jk.failed_per_quantity == std::vector<int>{1, 2});
  CHECK_FALSE(jk.error[0]);
  CHECK_FALSE(jk.error[1]);
  CHECK(jk.estimate == std::vector<double>{5.0, 10.0});
  CHECK(std::isnan(jk.covariance[0]));

  // A NaN in one quantity leaves the other's error.
  const auto partial = [](const ClusterSubset& s) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return std::vector<double>{static_cast<double>(s.left_out), s.left_out == 2 ? nan : 1.0};
  };
  const JackknifeResult p = cluster_jackknife(4, partial);
  CHECK(p.failed == 0);
  REQUIRE(p.error[0]);
  CHECK_FALSE(p.error[1]);
  // theta_(i) = i for i = 0..3: mean 1.5, error sqrt(3/4 * 5).
  CHECK(*p.error[0] == Approx(std::sqrt(0.75 * 5.0)));
}

TEST_CASE("cluster jackknife nests and refuses what it cannot do", "[analysis][jackknife]") {
  const std::vector<double> v{1.0, 4.0, 2.0, 8.0, 5.0};
  // The estimator is itself a jackknife error over the kept clusters.
  const auto inner = [&](const ClusterSubset& outer) {
    const auto mean_of = [&](const ClusterSubset& s) {
      double m = 0.0;
      for (int i : s.indices) m += v[static_cast<std::size_t>(outer.indices[static_cast<std::size_t>(i)])];
      return std::vector<double>{m / static_cast<double>(s.indices.size())};
    };
    const JackknifeResult r = cluster_jackknife(static_cast<int>(outer.indices.size()), mean_of);
    return std::vector<double>{r.estimate[0], *r.error[0]};
  };
  const JackknifeResult jk = cluster_jackknife(5, inner);
  CHECK(jk.estimate[0] == Approx(4.0));
  REQUIRE(jk.error[0]);
  REQUIRE(jk.error[1]);
  CHECK(*jk.error[0] == Approx(jk.estimate[1]));  // the outer error of the mean is the inner one at full sample

  CHECK_THROWS_AS(cluster_jackknife(1, inner), FitError);
  const auto changing = [](const ClusterSubset& s) { return std::vector<double>(s.left_out < 0 ? 2 : 1, 0.0); };
  CHECK_THROWS_WITH(cluster_jackknife(3, changing), Catch::Contains("quantities"));
  const auto failing = [](const ClusterSubset&) -> std::vector<double> { throw FitError("never"); };
  CHECK_THROWS_AS(cluster_jackknife(3, failing), FitError);
}
