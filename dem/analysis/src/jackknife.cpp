// SPDX-License-Identifier: MIT
// Delete-one-cluster jackknife.
#include "gouge/analysis/jackknife.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "gouge/analysis/fits.hpp"

namespace gouge::analysis {

JackknifeResult cluster_jackknife(int n_clusters, const ClusterEstimator& estimator) {
  if (n_clusters < 2) throw FitError("cluster_jackknife: needs at least 2 clusters, got " + std::to_string(n_clusters));
  if (!estimator) throw FitError("cluster_jackknife: no estimator");
  const auto n = static_cast<std::size_t>(n_clusters);
  ClusterSubset subset;
  subset.keep.assign(n, true);
  for (int c = 0; c < n_clusters; ++c) subset.indices.push_back(c);

  JackknifeResult out;
  out.clusters = n_clusters;
  out.estimate = estimator(subset);  // a FitError here propagates: there is nothing to jackknife
  const std::size_t q = out.estimate.size();
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  out.replicates.assign(n, std::vector<double>(q, nan));
  out.failed_per_quantity.assign(q, 0);

  for (std::size_t i = 0; i < n; ++i) {
    subset.keep.assign(n, true);
    subset.keep[i] = false;
    subset.indices.clear();
    for (std::size_t c = 0; c < n; ++c)
      if (c != i) subset.indices.push_back(static_cast<int>(c));
    subset.left_out = static_cast<int>(i);
    std::vector<double> theta;
    bool ok = true;
    try {
      theta = estimator(subset);
    } catch (const FitError&) {
      ok = false;  // every quantity of this deletion is missing
      ++out.failed;
    }
    if (ok) {
      if (theta.size() != q)
        throw FitError("cluster_jackknife: the estimator returned " + std::to_string(theta.size()) +
                       " quantities without cluster " + std::to_string(i) + ", " + std::to_string(q) + " with all");
      out.replicates[i] = std::move(theta);
    }
    for (std::size_t k = 0; k < q; ++k)
      if (!std::isfinite(out.replicates[i][k])) ++out.failed_per_quantity[k];
  }

  const double nd = static_cast<double>(n);
  out.mean.assign(q, std::nullopt);
  out.error.assign(q, std::nullopt);
  out.bias_corrected.assign(q, std::nullopt);
  std::vector<double> bar(q, nan);
  for (std::size_t k = 0; k < q; ++k) {
    if (out.failed_per_quantity[k] > 0) continue;
    double m = 0.0;
    for (std::size_t i = 0; i < n; ++i) m += out.replicates[i][k] / nd;
    double ss = 0.0;
    for (std::size_t i = 0; i < n; ++i) ss += (out.replicates[i][k] - m) * (out.replicates[i][k] - m);
    bar[k] = m;
    out.mean[k] = m;
    out.error[k] = std::sqrt((nd - 1.0) / nd * ss);
    out.bias_corrected[k] = nd * out.estimate[k] - (nd - 1.0) * m;
  }
  out.covariance.assign(q * q, nan);
  for (std::size_t a = 0; a < q; ++a)
    for (std::size_t b = 0; b < q; ++b) {
      if (out.failed_per_quantity[a] > 0 || out.failed_per_quantity[b] > 0) continue;
      double s = 0.0;
      for (std::size_t i = 0; i < n; ++i) s += (out.replicates[i][a] - bar[a]) * (out.replicates[i][b] - bar[b]);
      out.covariance[a * q + b] = (nd - 1.0) / nd * s;
    }
  return out;
}

}  // namespace gouge::analysis
