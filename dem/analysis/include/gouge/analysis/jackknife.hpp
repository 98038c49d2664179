// SPDX-License-Identifier: MIT
// Delete-one-cluster jackknife: the error of any estimator when the data come in independent clusters
// (layers) whose members (time origins on one layer) are correlated. Each cluster is left out in turn
// and the estimator recomputed from the rest; the spread of those values is the error. It is right
// whatever the correlation inside a cluster, as long as clusters are independent.
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "gouge/analysis/fits.hpp"  // FitError, which estimators throw

namespace gouge::analysis {

// The clusters an estimator may use: keep[c] for each of the n clusters, the same as a list of indices,
// and the cluster left out (-1 for the full sample).
struct ClusterSubset {
  std::vector<bool> keep;
  std::vector<int> indices;  // ascending
  int left_out = -1;
};

// Computes a vector of quantities from a subset of the clusters. It throws FitError when it cannot
// (every quantity of that deletion failed) or returns NaN for a quantity it cannot compute (that
// quantity alone failed). It must return the same number of quantities every time.
using ClusterEstimator = std::function<std::vector<double>(const ClusterSubset&)>;

struct JackknifeResult {
  int clusters = 0;
  std::vector<double> estimate;  // from all clusters
  // Per quantity, over the n deletions theta_(i): the jackknife mean theta_bar, the error
  // sqrt((n - 1)/n * sum_i (theta_(i) - theta_bar)^2), and the bias-corrected n theta - (n - 1) theta_bar.
  // Empty (std::nullopt) when the quantity failed for any deletion: an error from fewer deletions
  // would be silently too small.
  std::vector<std::optional<double>> mean, error, bias_corrected;
  int failed = 0;                               // deletions for which the estimator threw FitError
  std::vector<int> failed_per_quantity;         // deletions (thrown or NaN) per quantity
  std::vector<std::vector<double>> replicates;  // theta_(i) per deletion i (NaN where it failed)
  // Jackknife covariance (n - 1)/n sum_i (theta_(i) - bar)(theta_(i) - bar)^T, row-major; NaN in the
  // rows and columns of quantities that failed.
  std::vector<double> covariance;
};

// Runs the estimator on all n clusters, then on each delete-one subset. Throws FitError when n < 2,
// when the full-sample estimate fails, or when the estimator returns a different number of quantities.
// No state is kept between calls: an estimator may itself fit, or run a jackknife of its own.
[[nodiscard]] JackknifeResult cluster_jackknife(int n_clusters, const ClusterEstimator& estimator);

}  // namespace gouge::analysis
