// SPDX-License-Identifier: MIT
// Internal: the one- and two-exponential least-squares cores shared by fits.cpp and relaxation.cpp.
#pragma once

#include <cstdio>
#include <string>

#include <span>
#include <vector>

namespace gouge::analysis::detail {

// A number in messages and flag reasons: four significant digits.
inline std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

// Throws FitError (prefixed by `what`) unless x, y (and sigma, if not empty) have equal lengths, at
// least p points, finite values and positive finite sigmas.
void check_sizes(std::span<const double> x, std::span<const double> y, std::span<const double> sigma, std::size_t p,
                 const char* what);

// The search interval of a relaxation scale D (slip units), lo < D < hi.
struct ScaleRange {
  double lo = 0.0, hi = 0.0;
};
// [0.1 * smallest positive spacing of x, 10 * (max x - min x)]: the scales the data can say anything about.
ScaleRange default_scale_range(std::span<const double> x);

// y = p[0] + sum_i p[2i+1] exp(-x / p[2i+2]), i < modes, with the scales ascending.
struct ExponentialFit {
  int modes = 0;
  std::vector<double> p;    // {y_inf, A_1, D_1[, A_2, D_2]}
  std::vector<double> cov;  // (J^T W J)^-1 in the order of p, row-major; scaled by chi2/dof when unweighted
  bool cov_ok = false;      // false: J^T W J is singular (cov holds +inf on the diagonal)
  double chi2 = 0.0;        // weighted sum of squared residuals (plain sum when unweighted)
  int dof = 0;              // points - 2 modes - 1
  double r_squared = 0.0;
  ScaleRange range;  // the interval the scales were searched in
};

// Variable projection over log D on a grid inside `range` (400 points for one mode, 60 x 60 with
// D_2 >= 1.5 D_1 for two), refined (golden section and Gauss-Newton for one mode, Levenberg-Marquardt
// for two), a refinement kept only if it lowers chi2 and stays inside the range. Throws FitError
// (prefixed by `what`) when x has no spread or no pair of scales can be fitted. Inputs are not
// re-checked: call check_sizes first.
ExponentialFit fit_exponentials(std::span<const double> x, std::span<const double> y, std::span<const double> sigma,
                                int modes, ScaleRange range, const char* what);

}  // namespace gouge::analysis::detail
