// SPDX-License-Identifier: MIT
// Joint power-law scaling, the time- and slip-controlled hypotheses and their comparison, on GSL.
#include "gouge/analysis/scaling.hpp"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_multifit.h>
#include <gsl/gsl_vector.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <set>

#include "gouge/analysis/fits.hpp"
#include "exponentials.hpp"

namespace gouge::analysis {

namespace {

using detail::num;

void validate(std::span<const ScalingPoint> points, std::size_t min_points, const char* what) {
  if (points.size() < min_points)
    throw FitError(std::string(what) + ": needs at least " + std::to_string(min_points) + " points, got " +
                   std::to_string(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) {
    const ScalingPoint& p = points[i];
    const auto bad = [&](const char* field, double v) {
      if (!(v > 0.0) || !std::isfinite(v))
        throw FitError(std::string(what) + ": point " + std::to_string(i) + " has " + field + " = " + num(v) +
                       "; it must be positive and finite");
    };
    bad("V2", p.V2), bad("P", p.P), bad("H", p.H), bad("D", p.D), bad("D_err", p.D_err);
  }
}

struct MatrixFree {
  void operator()(gsl_matrix* m) const { gsl_matrix_free(m); }
};
struct VectorFree {
  void operator()(gsl_vector* v) const { gsl_vector_free(v); }
};
struct WorkspaceFree {
  void operator()(gsl_multifit_linear_workspace* w) const { gsl_multifit_linear_free(w); }
};

struct LinearResult {
  std::vector<double> c, cov;  // coefficients and their covariance (row-major)
  double chi2 = 0.0;
  int dof = 0;
};

// Weighted linear least squares y ~ X c (X is n x p, row-major; weights w = 1/sigma^2). Each column
// is scaled to unit weighted norm before a truncated SVD (singular values below 1e-10 of the largest
// dropped), so that a rank below p means the columns are collinear, whatever their units; throws
// FitError then, naming `what` and `columns`.
LinearResult weighted_linear(const std::vector<double>& X, const std::vector<double>& y, const std::vector<double>& w,
                             std::size_t p, const char* what, const std::string& columns) {
  const std::size_t n = y.size();
  std::unique_ptr<gsl_matrix, MatrixFree> Xm(gsl_matrix_alloc(n, p)), cov(gsl_matrix_alloc(p, p));
  std::unique_ptr<gsl_vector, VectorFree> wv(gsl_vector_alloc(n)), yv(gsl_vector_alloc(n)), cv(gsl_vector_alloc(p));
  std::vector<double> scale(p, 0.0);
  for (std::size_t j = 0; j < p; ++j) {
    for (std::size_t i = 0; i < n; ++i) scale[j] += w[i] * X[i * p + j] * X[i * p + j];
    scale[j] = scale[j] > 0.0 ? std::sqrt(scale[j]) : 1.0;
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < p; ++j) gsl_matrix_set(Xm.get(), i, j, X[i * p + j] / scale[j]);
    gsl_vector_set(wv.get(), i, w[i]);
    gsl_vector_set(yv.get(), i, y[i]);
  }
  std::unique_ptr<gsl_multifit_linear_workspace, WorkspaceFree> work(gsl_multifit_linear_alloc(n, p));
  double chi2 = 0.0;
  std::size_t rank = 0;
  gsl_error_handler_t* old = gsl_set_error_handler_off();
  const int st = gsl_multifit_wlinear_tsvd(Xm.get(), wv.get(), yv.get(), 1e-10, cv.get(), cov.get(), &chi2, &rank,
                                           work.get());
  gsl_set_error_handler(old);
  if (st != GSL_SUCCESS) throw FitError(std::string(what) + ": the linear fit failed (" + gsl_strerror(st) + ")");
  if (rank < p)
    throw FitError(std::string(what) + ": the design is degenerate (rank " + std::to_string(rank) + " of " +
                   std::to_string(p) + "): " + columns + " are not independent over these points");
  LinearResult r;
  r.c.resize(p);
  r.cov.resize(p * p);
  for (std::size_t j = 0; j < p; ++j) r.c[j] = gsl_vector_get(cv.get(), j) / scale[j];
  for (std::size_t j = 0; j < p; ++j)
    for (std::size_t k = 0; k < p; ++k) r.cov[j * p + k] = gsl_matrix_get(cov.get(), j, k) / (scale[j] * scale[k]);
  r.chi2 = chi2;
  r.dof = static_cast<int>(n) - static_cast<int>(p);
  return r;
}

double chi2_q(double chi2, int dof) { return dof > 0 ? gsl_cdf_chisq_Q(chi2, dof) : 1.0; }

HypothesisFit linear_hypothesis(std::span<const ScalingPoint> points, double alpha, const char* name, const char* formula,
                                const std::vector<std::string>& parameters,
                                const std::function<std::vector<double>(const ScalingPoint&)>& regressors,
                                const char* what) {
  const std::size_t p = parameters.size();
  validate(points, p + 1, what);
  if (!(alpha > 0.0 && alpha < 1.0)) throw FitError(std::string(what) + ": alpha must lie in (0, 1), got " + num(alpha));
  const std::size_t n = points.size();
  std::vector<double> X(n * p), y(n), w(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto f = regressors(points[i]);
    std::copy(f.begin(), f.end(), X.begin() + static_cast<std::ptrdiff_t>(i * p));
    y[i] = points[i].D;
    w[i] = 1.0 / (points[i].D_err * points[i].D_err);
  }
  std::string cols;
  for (const auto& s : parameters) cols += (cols.empty() ? "the regressors of " : " and ") + s;
  const LinearResult r = weighted_linear(X, y, w, p, what, cols);
  HypothesisFit h;
  h.name = name;
  h.formula = formula;
  h.parameters = parameters;
  for (std::size_t j = 0; j < p; ++j) h.values.push_back({r.c[j], std::sqrt(r.cov[j * p + j])});
  h.covariance = r.cov;
  h.chi2 = r.chi2;
  h.dof = r.dof;
  h.chi2_dof = r.chi2 / r.dof;
  h.p_value = chi2_q(r.chi2, r.dof);
  h.aic = r.chi2 + 2.0 * static_cast<double>(p);
  h.rejected = h.p_value < alpha;
  return h;
}

std::string describe_fit(const HypothesisFit& h) {
  std::string s = h.name + " (" + h.formula + "): ";
  for (std::size_t j = 0; j < h.parameters.size(); ++j)
    s += h.parameters[j] + " = " + num(h.values[j].value) + " +- " + num(h.values[j].err) + ", ";
  return s + "chi2 = " + num(h.chi2) + " for " + std::to_string(h.dof) + " dof, p = " + num(h.p_value) +
         (h.rejected ? " (rejected)" : " (acceptable)");
}

}  // namespace

JointPowerLawFit fit_joint_power_law(std::span<const ScalingPoint> points) {
  const char* what = "fit_joint_power_law";
  validate(points, 2, what);
  const std::size_t n = points.size();
  const char* names[3] = {"a", "b", "h"};
  const char* vars[3] = {"V2", "P", "H"};
  auto var = [&](std::size_t i, int k) { return k == 0 ? points[i].V2 : k == 1 ? points[i].P : points[i].H; };
  JointPowerLawFit out;
  std::vector<int> used;
  for (int k = 0; k < 3; ++k) {
    double lo = std::log(var(0, k)), hi = lo;
    for (std::size_t i = 1; i < n; ++i) lo = std::min(lo, std::log(var(i, k))), hi = std::max(hi, std::log(var(i, k)));
    if (hi - lo > 1e-12)
      used.push_back(k);
    else
      out.notes.push_back(std::string(names[k]) + " not identifiable: " + vars[k] + " = " + num(var(0, k)) +
                          " at every point (its factor is absorbed into C)");
  }
  const std::size_t p = used.size() + 1;
  if (n < p + 1)
    throw FitError(std::string(what) + ": " + std::to_string(p) + " parameters need at least " + std::to_string(p + 1) +
                   " points, got " + std::to_string(n));
  std::vector<double> X(n * p), y(n), w(n);
  for (std::size_t i = 0; i < n; ++i) {
    X[i * p] = 1.0;
    for (std::size_t j = 0; j < used.size(); ++j) X[i * p + j + 1] = std::log(var(i, used[j]));
    y[i] = std::log(points[i].D);
    const double rel = points[i].D_err / points[i].D;
    w[i] = 1.0 / (rel * rel);
  }
  std::string cols = "ln 1";
  for (int k : used) cols += std::string(", ln ") + vars[k];
  const LinearResult r = weighted_linear(X, y, w, p, what, cols + " (variables changed together)");
  out.parameters.push_back("ln_C");
  for (int k : used) out.parameters.emplace_back(names[k]);
  out.covariance = r.cov;
  out.C = std::exp(r.c[0]);
  out.C_err = out.C * std::sqrt(r.cov[0]);
  for (std::size_t j = 0; j < used.size(); ++j) {
    const Estimate e{r.c[j + 1], std::sqrt(r.cov[(j + 1) * p + j + 1])};
    (used[j] == 0 ? out.a : used[j] == 1 ? out.b : out.h) = e;
  }
  out.chi2 = r.chi2;
  out.dof = r.dof;
  out.chi2_dof = r.chi2 / r.dof;
  out.p_value = chi2_q(r.chi2, r.dof);
  out.points = static_cast<int>(n);
  return out;
}

double time_controlled_slip(const ScalingPoint& p) { return p.V2 * p.H / std::sqrt(p.P); }

HypothesisFit fit_time_controlled(std::span<const ScalingPoint> points, double alpha) {
  return linear_hypothesis(
      points, alpha, "A", "D = c V2 H / sqrt(P)", {"c"},
      [](const ScalingPoint& p) { return std::vector<double>{time_controlled_slip(p)}; }, "fit_time_controlled");
}

HypothesisFit fit_slip_controlled(std::span<const ScalingPoint> points, double alpha) {
  return linear_hypothesis(
      points, alpha, "B", "D = k H", {"k"}, [](const ScalingPoint& p) { return std::vector<double>{p.H}; },
      "fit_slip_controlled");
}

HypothesisFit fit_mixed(std::span<const ScalingPoint> points, double alpha) {
  const char* what = "fit_mixed";
  validate(points, 3, what);
  const double r0 = points[0].V2 / std::sqrt(points[0].P);
  bool varies = false;
  for (const auto& p : points) varies = varies || std::abs(p.V2 / std::sqrt(p.P) / r0 - 1.0) > 1e-12;
  if (!varies)
    throw FitError(std::string(what) + ": V2 / sqrt(P) = " + num(r0) +
                   " at every point, so A (D = c V2 H / sqrt(P)) and B (D = k H) are the same model up to the "
                   "constant; vary V2 or P");
  return linear_hypothesis(
      points, alpha, "mixed", "D = k H + c V2 H / sqrt(P)", {"k", "c"},
      [](const ScalingPoint& p) {
        return std::vector<double>{p.H, time_controlled_slip(p)};
      },
      what);
}

std::string_view verdict_name(Verdict v) {
  switch (v) {
    case Verdict::time_controlled: return "time_controlled";
    case Verdict::slip_controlled: return "slip_controlled";
    case Verdict::mixed: return "mixed";
    case Verdict::indistinguishable: return "indistinguishable";
    case Verdict::none: return "none";
  }
  return "unknown";
}

HypothesisComparison compare_hypotheses(std::span<const ScalingPoint> points, const CompareOptions& options) {
  HypothesisComparison c;
  c.alpha = options.alpha;
  c.A = fit_time_controlled(points, options.alpha);
  c.B = fit_slip_controlled(points, options.alpha);
  c.mixed = fit_mixed(points, options.alpha);
  // F-test of nested linear models: one extra parameter, dof_mixed left.
  const auto f_test = [&](const HypothesisFit& one, double& F, double& p) {
    const double per_dof = c.mixed.chi2 / c.mixed.dof;
    F = per_dof > 0.0 ? std::max(0.0, one.chi2 - c.mixed.chi2) / per_dof : 0.0;
    p = gsl_cdf_fdist_Q(F, 1.0, c.mixed.dof);
  };
  f_test(c.A, c.F_vs_A, c.p_F_vs_A);
  f_test(c.B, c.F_vs_B, c.p_F_vs_B);
  const bool improves_A = c.p_F_vs_A < c.alpha, improves_B = c.p_F_vs_B < c.alpha;
  const bool A_ok = !c.A.rejected, B_ok = !c.B.rejected, mixed_ok = !c.mixed.rejected;
  if (A_ok && B_ok)
    c.verdict = Verdict::indistinguishable;
  else if (A_ok)
    c.verdict = improves_A && mixed_ok ? Verdict::mixed : Verdict::time_controlled;
  else if (B_ok)
    c.verdict = improves_B && mixed_ok ? Verdict::mixed : Verdict::slip_controlled;
  else
    c.verdict = mixed_ok ? Verdict::mixed : Verdict::none;

  std::string e = std::string(verdict_name(c.verdict)) + " at alpha = " + num(c.alpha) + ". " + describe_fit(c.A) + "; " +
                  describe_fit(c.B) + "; " + describe_fit(c.mixed) + ". F-test mixed vs A: F = " + num(c.F_vs_A) +
                  ", p = " + num(c.p_F_vs_A) + (improves_A ? " (the slip term helps)" : "") +
                  "; mixed vs B: F = " + num(c.F_vs_B) + ", p = " + num(c.p_F_vs_B) +
                  (improves_B ? " (the time term helps)" : "") + ".";
  if (c.verdict == Verdict::indistinguishable)
    e += " Both one-term hypotheses describe the data: it cannot tell them apart.";
  if (c.verdict == Verdict::mixed)
    for (std::size_t j = 0; j < 2; ++j)
      if (c.mixed.values[j].value < 0.0)
        e += " Note: " + c.mixed.parameters[j] + " < 0 in the mixed fit, which no physical term allows.";
  c.explanation = e;
  return c;
}

std::vector<int> cluster_ids(std::span<const ScalingPoint> points) {
  std::set<int> ids;
  for (const auto& p : points) ids.insert(p.clusters.begin(), p.clusters.end());
  return {ids.begin(), ids.end()};
}

std::vector<ScalingPoint> without_cluster(std::span<const ScalingPoint> points, int cluster, const PointRefit& refit) {
  std::vector<ScalingPoint> out;
  out.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& ids = points[i].clusters;
    if (std::find(ids.begin(), ids.end(), cluster) == ids.end()) {
      out.push_back(points[i]);
    } else if (auto p = refit(i, cluster)) {
      out.push_back(std::move(*p));
    }
  }
  return out;
}

JackknifeResult scaling_jackknife(std::span<const ScalingPoint> points, const PointRefit& refit,
                                  const PointsEstimator& estimator) {
  const std::vector<int> ids = cluster_ids(points);
  return cluster_jackknife(static_cast<int>(ids.size()), [&](const ClusterSubset& s) {
    if (s.left_out < 0) return estimator(points);
    const auto rest = without_cluster(points, ids[static_cast<std::size_t>(s.left_out)], refit);
    return estimator(rest);
  });
}

}  // namespace gouge::analysis
