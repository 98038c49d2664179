// SPDX-License-Identifier: MIT
// Across cases: how a relaxation slip D scales with the step's V2, the pressure P and the layer
// thickness H, and whether it is time-controlled (hypothesis A, Hatano 2009 eqs. 3 and 6-7:
// D = c V2 tau with tau = c (H/d) sqrt(m/(P d)), i.e. D = c V2 H / sqrt(P) in DEM units d = m = k = 1)
// or slip-controlled (B: D = k H, independent of V2 and P), or a sum of both. Pure functions on a
// list of points; the cluster jackknife of any of them is scaling_jackknife.
#pragma once

#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "gouge/analysis/jackknife.hpp"

namespace gouge::analysis {

// One case: the step's parameters and the relaxation slip measured on it. DEM units (d = m = k = 1).
struct ScalingPoint {
  double V2 = 0.0;              // wall velocity after the step (d sqrt(k/m))
  double P = 0.0;               // normal pressure (k/d in 2D: force per unit length)
  double H = 0.0;               // layer thickness (d)
  double D = 0.0, D_err = 0.0;  // relaxation slip scale and its standard error (d), D_err > 0
  std::vector<int> clusters;    // ids of the independent layers D was measured on
};

struct Estimate {
  double value = 0.0, err = 0.0;
};

// D = C V2^a P^b H^h, fitted as ln D = ln C + a ln V2 + b ln P + h ln H by weighted linear least squares
// with weights (D / D_err)^2 (the variance of ln D is (D_err / D)^2). Errors from the covariance
// (X^T W X)^-1, not rescaled by chi2/dof (the p-value says whether the errors describe the scatter).
// A variable that takes one value over all points (relative spread below 1e-12) leaves its exponent
// not identifiable: that exponent is reported empty and is not fitted (its factor is absorbed into C,
// which is then the prefactor at that value), and a note says so. Variables that vary together
// (collinear logs, e.g. V2 and P changed in proportion) cannot be separated: FitError.
struct JointPowerLawFit {
  double C = 0.0, C_err = 0.0;          // C_err = C * err(ln C)
  std::optional<Estimate> a, b, h;      // exponents of V2, P, H; empty: not identifiable
  std::vector<std::string> parameters;  // "ln_C" then the identified of "a", "b", "h", the covariance's order
  std::vector<double> covariance;       // row-major
  double chi2 = 0.0;
  int dof = 0;
  double chi2_dof = 0.0;
  double p_value = 1.0;  // P(chi2' > chi2 | dof)
  int points = 0;
  std::vector<std::string> notes;  // the exponents not identified and why
};
// Throws FitError for non-positive or non-finite V2, P, H, D, D_err, fewer points than parameters + 1,
// or collinear variables.
[[nodiscard]] JointPowerLawFit fit_joint_power_law(std::span<const ScalingPoint> points);

// A hypothesis D = sum_j theta_j f_j(V2, P, H), linear in its parameters, fitted to D by weighted least
// squares (weights 1/D_err^2).
struct HypothesisFit {
  std::string name;                     // "A", "B", "mixed"
  std::string formula;                  // e.g. "D = c V2 H / sqrt(P)"
  std::vector<std::string> parameters;  // "c", "k"
  std::vector<Estimate> values;         // in the order of parameters
  std::vector<double> covariance;       // row-major, (X^T W X)^-1
  double chi2 = 0.0;
  int dof = 0;
  double chi2_dof = 0.0;
  double p_value = 1.0;   // P(chi2' > chi2 | dof): the probability of a chi2 this large if the model is right
  double aic = 0.0;       // chi2 + 2 * parameters (for reference; the verdict uses p-values and F-tests)
  bool rejected = false;  // p_value < alpha
};

// The regressor of hypothesis A: V2 (H/d) sqrt(m/(P d)) with m = d = 1, i.e. V2 H / sqrt(P), so that
// D = c * time_controlled_slip(point) (eq. 7 with tau from eq. 6).
[[nodiscard]] double time_controlled_slip(const ScalingPoint& p);

// A: D = c V2 H / sqrt(P) (one parameter c). B: D = k H (one parameter k). mixed: D = k H + c V2 H / sqrt(P).
// alpha: the p-value below which a hypothesis is rejected. Throws FitError for invalid points, too few
// points (2 for A and B, 3 for mixed) or, for mixed, V2 / sqrt(P) equal at every point (A and B are
// then the same model up to the constant).
[[nodiscard]] HypothesisFit fit_time_controlled(std::span<const ScalingPoint> points, double alpha = 0.01);
[[nodiscard]] HypothesisFit fit_slip_controlled(std::span<const ScalingPoint> points, double alpha = 0.01);
[[nodiscard]] HypothesisFit fit_mixed(std::span<const ScalingPoint> points, double alpha = 0.01);

enum class Verdict {
  time_controlled,    // A acceptable, B rejected, and the slip term does not improve A significantly
  slip_controlled,    // B acceptable, A rejected, and the time term does not improve B significantly
  mixed,              // both terms needed: mixed acceptable and significantly better than each one-term model it beats
  indistinguishable,  // A and B both acceptable: the data cannot tell them apart
  none,               // every hypothesis rejected: none describes the data within their errors
};
[[nodiscard]] std::string_view verdict_name(Verdict v);

struct CompareOptions {
  double alpha = 0.01;  // significance level of every test (chi2 goodness of fit and F-tests)
};

// The rule (docs/analysis.md):
//   rejected(X)  = p_value(chi2_X, dof_X) < alpha, for X in {A, B, mixed};
//   F_X = (chi2_X - chi2_mixed) / (chi2_mixed / dof_mixed), X in {A, B}, with p_F = Q_F(F_X; 1, dof_mixed):
//   the mixed model improves on X when p_F < alpha.
//   1. A and B both not rejected                     -> indistinguishable;
//   2. A not rejected, B rejected: mixed improves on A (and is not rejected) -> mixed, else time_controlled;
//   3. B not rejected, A rejected: mixed improves on B (and is not rejected) -> mixed, else slip_controlled;
//   4. A and B rejected: mixed not rejected           -> mixed, else none.
struct HypothesisComparison {
  HypothesisFit A, B, mixed;
  double F_vs_A = 0.0, p_F_vs_A = 1.0;  // mixed against A (does the slip term k H help?)
  double F_vs_B = 0.0, p_F_vs_B = 1.0;  // mixed against B (does the time term help?)
  double alpha = 0.01;
  Verdict verdict = Verdict::none;
  std::string explanation;  // the tests and numbers that gave the verdict
};
[[nodiscard]] HypothesisComparison compare_hypotheses(std::span<const ScalingPoint> points,
                                                      const CompareOptions& options = {});

// The sorted, distinct cluster ids the points depend on.
[[nodiscard]] std::vector<int> cluster_ids(std::span<const ScalingPoint> points);

// The point `index` re-measured without cluster `left_out` (called only for points that depend on it);
// std::nullopt drops the point from that deletion (e.g. it was measured on that cluster alone). A
// FitError fails the deletion.
using PointRefit = std::function<std::optional<ScalingPoint>(std::size_t index, int left_out)>;

// The points without cluster `cluster`: those not depending on it unchanged, the others refitted.
[[nodiscard]] std::vector<ScalingPoint> without_cluster(std::span<const ScalingPoint> points, int cluster,
                                                        const PointRefit& refit);

// Cluster jackknife over cluster_ids(points): the quantities estimator(points) against
// estimator(without_cluster(points, id, refit)) for each id. E.g. estimator = the exponents of
// fit_joint_power_law, or c of fit_time_controlled.
using PointsEstimator = std::function<std::vector<double>(std::span<const ScalingPoint>)>;
[[nodiscard]] JackknifeResult scaling_jackknife(std::span<const ScalingPoint> points, const PointRefit& refit,
                                                const PointsEstimator& estimator);

}  // namespace gouge::analysis
