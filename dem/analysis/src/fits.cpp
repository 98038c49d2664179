// SPDX-License-Identifier: MIT
// Fits on GSL: gsl_multifit_nlinear (trust-region Levenberg-Marquardt) and gsl_fit_wlinear.
#include "gouge/analysis/fits.hpp"

#include "exponentials.hpp"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_fit.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_permutation.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_multifit_nlinear.h>
#include <gsl/gsl_vector.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>

namespace gouge::analysis {

namespace {

double r_squared(std::span<const double> y, const std::vector<double>& model) {
  const double mean = std::accumulate(y.begin(), y.end(), 0.0) / static_cast<double>(y.size());
  double ss_res = 0.0, ss_tot = 0.0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    ss_res += (y[i] - model[i]) * (y[i] - model[i]);
    ss_tot += (y[i] - mean) * (y[i] - mean);
  }
  return ss_tot > 0.0 ? 1.0 - ss_res / ss_tot : 1.0;
}

struct WorkspaceDeleter {
  void operator()(gsl_multifit_nlinear_workspace* w) const { gsl_multifit_nlinear_free(w); }
};
struct MatrixDeleter {
  void operator()(gsl_matrix* m) const { gsl_matrix_free(m); }
};

// A model y = f(x; p) with its gradient df/dp, for P parameters.
template <std::size_t P>
struct Model {
  virtual ~Model() = default;
  virtual double value(double x, const std::array<double, P>& p) const = 0;
  virtual std::array<double, P> gradient(double x, const std::array<double, P>& p) const = 0;
};

template <std::size_t P>
struct Problem {
  std::span<const double> x, y;
  const Model<P>* model;
};

template <std::size_t P>
int residual_f(const gsl_vector* params, void* data, gsl_vector* f) {
  const auto* pr = static_cast<const Problem<P>*>(data);
  std::array<double, P> p;
  for (std::size_t k = 0; k < P; ++k) p[k] = gsl_vector_get(params, k);
  for (std::size_t i = 0; i < pr->x.size(); ++i) {
    const double v = pr->model->value(pr->x[i], p);
    if (!std::isfinite(v)) return GSL_EDOM;
    gsl_vector_set(f, i, v - pr->y[i]);
  }
  return GSL_SUCCESS;
}

template <std::size_t P>
int residual_df(const gsl_vector* params, void* data, gsl_matrix* J) {
  const auto* pr = static_cast<const Problem<P>*>(data);
  std::array<double, P> p;
  for (std::size_t k = 0; k < P; ++k) p[k] = gsl_vector_get(params, k);
  for (std::size_t i = 0; i < pr->x.size(); ++i) {
    const auto g = pr->model->gradient(pr->x[i], p);
    for (std::size_t k = 0; k < P; ++k) {
      if (!std::isfinite(g[k])) return GSL_EDOM;
      gsl_matrix_set(J, i, k, g[k]);
    }
  }
  return GSL_SUCCESS;
}

template <std::size_t P>
struct NonlinearResult {
  std::array<double, P> p{};
  std::array<double, P> err{};
  FitQuality quality;
};

// Weighted nonlinear least squares from p0. Errors: sqrt(diag((J^T W J)^-1)), scaled by chi2/dof
// when no sigmas are given.
template <std::size_t P>
NonlinearResult<P> nonlinear_fit(std::span<const double> x, std::span<const double> y, std::span<const double> sigma,
                                 const Model<P>& model, std::array<double, P> p0, const char* what) {
  const std::size_t n = x.size();
  Problem<P> problem{x, y, &model};
  gsl_multifit_nlinear_fdf fdf{};
  fdf.f = residual_f<P>;
  fdf.df = residual_df<P>;
  fdf.fvv = nullptr;
  fdf.n = n;
  fdf.p = P;
  fdf.params = &problem;
  gsl_multifit_nlinear_parameters params = gsl_multifit_nlinear_default_parameters();
  std::unique_ptr<gsl_multifit_nlinear_workspace, WorkspaceDeleter> w(
      gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &params, n, P));
  if (!w) throw FitError(std::string(what) + ": cannot allocate the GSL workspace");
  gsl_vector_view p_view = gsl_vector_view_array(p0.data(), P);
  std::vector<double> weights(n, 1.0);
  if (!sigma.empty())
    for (std::size_t i = 0; i < n; ++i) weights[i] = 1.0 / (sigma[i] * sigma[i]);
  gsl_vector_view w_view = gsl_vector_view_array(weights.data(), n);

  gsl_error_handler_t* old_handler = gsl_set_error_handler_off();
  int status = gsl_multifit_nlinear_winit(&p_view.vector, &w_view.vector, &fdf, w.get());
  int info = 0;
  if (status == GSL_SUCCESS)
    status = gsl_multifit_nlinear_driver(2000, 1e-12, 1e-12, 1e-12, nullptr, nullptr, &info, w.get());
  gsl_set_error_handler(old_handler);
  if (status != GSL_SUCCESS)
    throw FitError(std::string(what) + ": the nonlinear fit did not converge (" + gsl_strerror(status) + ")");

  NonlinearResult<P> out;
  const gsl_vector* best = gsl_multifit_nlinear_position(w.get());
  for (std::size_t k = 0; k < P; ++k) out.p[k] = gsl_vector_get(best, k);
  const gsl_vector* f = gsl_multifit_nlinear_residual(w.get());  // already weighted: sqrt(w_i) r_i
  double chi2 = 0.0;
  gsl_blas_ddot(f, f, &chi2);
  out.quality.chi2 = chi2;
  out.quality.dof = static_cast<int>(n - P);
  out.quality.iterations = static_cast<int>(gsl_multifit_nlinear_niter(w.get()));
  std::unique_ptr<gsl_matrix, MatrixDeleter> covar(gsl_matrix_alloc(P, P));
  gsl_multifit_nlinear_covar(gsl_multifit_nlinear_jac(w.get()), 0.0, covar.get());
  const double scale = sigma.empty() ? chi2 / out.quality.dof : 1.0;
  for (std::size_t k = 0; k < P; ++k) out.err[k] = std::sqrt(scale * gsl_matrix_get(covar.get(), k, k));
  std::vector<double> fitted(n);
  for (std::size_t i = 0; i < n; ++i) fitted[i] = model.value(x[i], out.p);
  out.quality.r_squared = r_squared(y, fitted);
  return out;
}

struct OffsetPower final : Model<3> {  // p = {mu0, s, phi}
  double value(double I, const std::array<double, 3>& p) const override { return p[0] + p[1] * std::pow(I, p[2]); }
  std::array<double, 3> gradient(double I, const std::array<double, 3>& p) const override {
    const double v = std::pow(I, p[2]);
    return {1.0, v, p[1] * v * std::log(I)};
  }
};

struct MidiModel final : Model<3> {  // p = {mu_1, mu_2, I0}
  double value(double I, const std::array<double, 3>& p) const override { return p[0] + (p[1] - p[0]) * I / (I + p[2]); }
  std::array<double, 3> gradient(double I, const std::array<double, 3>& p) const override {
    const double q = I / (I + p[2]);
    return {1.0 - q, q, -(p[1] - p[0]) * I / ((I + p[2]) * (I + p[2]))};
  }
};

struct TwoExponentials final : Model<5> {  // p = {y_inf, A_fast, D_fast, A_slow, D_slow}
  double value(double x, const std::array<double, 5>& p) const override {
    return p[0] + p[1] * std::exp(-x / p[2]) + p[3] * std::exp(-x / p[4]);
  }
  std::array<double, 5> gradient(double x, const std::array<double, 5>& p) const override {
    const double e1 = std::exp(-x / p[2]), e2 = std::exp(-x / p[4]);
    return {1.0, e1, p[1] * e1 * x / (p[2] * p[2]), e2, p[3] * e2 * x / (p[4] * p[4])};
  }
};

double smallest_spacing(std::span<const double> x) {
  std::vector<double> xs(x.begin(), x.end());
  std::sort(xs.begin(), xs.end());
  double spacing = xs.back() - xs.front();
  for (std::size_t i = 1; i < xs.size(); ++i)
    if (xs[i] > xs[i - 1]) spacing = std::min(spacing, xs[i] - xs[i - 1]);
  return spacing;
}

// LU solve / inverse of a small dense system with GSL's error handler off for the call (a singular
// matrix is a status the caller handles, not an abort). Returns GSL's status.
int lu_solve(gsl_matrix* A, const gsl_vector* b, gsl_vector* x) {
  gsl_permutation* pm = gsl_permutation_alloc(A->size1);
  int sg = 0;
  gsl_error_handler_t* h = gsl_set_error_handler_off();
  int st = gsl_linalg_LU_decomp(A, pm, &sg);
  if (st == GSL_SUCCESS) st = gsl_linalg_LU_solve(A, pm, b, x);
  gsl_set_error_handler(h);
  gsl_permutation_free(pm);
  return st;
}

int lu_invert(gsl_matrix* A, gsl_matrix* inv) {
  gsl_permutation* pm = gsl_permutation_alloc(A->size1);
  int sg = 0;
  gsl_error_handler_t* h = gsl_set_error_handler_off();
  int st = gsl_linalg_LU_decomp(A, pm, &sg);
  if (st == GSL_SUCCESS) st = gsl_linalg_LU_invert(A, pm, inv);
  gsl_set_error_handler(h);
  gsl_permutation_free(pm);
  return st;
}

}  // namespace

namespace detail {

void check_sizes(std::span<const double> x, std::span<const double> y, std::span<const double> sigma, std::size_t p,
                 const char* what) {
  if (x.size() != y.size()) throw FitError(std::string(what) + ": x and y have different lengths");
  if (!sigma.empty() && sigma.size() != y.size()) throw FitError(std::string(what) + ": sigma has the wrong length");
  if (x.size() < p)
    throw FitError(std::string(what) + ": needs at least " + std::to_string(p) + " points, got " + std::to_string(x.size()));
  for (double s : sigma)
    if (!(s > 0.0) || !std::isfinite(s)) throw FitError(std::string(what) + ": every sigma must be positive and finite");
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) throw FitError(std::string(what) + ": data contain NaN or inf");
}

ScaleRange default_scale_range(std::span<const double> x) {
  if (x.empty()) return {};
  const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
  return {0.1 * smallest_spacing(x), 10.0 * (*hi - *lo)};
}

namespace {

// (J^T W J)^-1 of y = p0 + sum_i A_i exp(-x/D_i) at p, scaled by chi2/dof without sigmas; fills fit.cov,
// fit.cov_ok and fit.r_squared (fit.p, fit.chi2, fit.dof set).
void finish(std::span<const double> x, std::span<const double> y, std::span<const double> sigma, ExponentialFit& fit) {
  const std::size_t n = x.size(), P = fit.p.size();
  const auto& p = fit.p;
  std::unique_ptr<gsl_matrix, MatrixDeleter> m(gsl_matrix_alloc(P, P)), inv(gsl_matrix_alloc(P, P));
  gsl_matrix_set_zero(m.get());
  std::vector<double> fitted(n), g(P);
  for (std::size_t i = 0; i < n; ++i) {
    const double w = sigma.empty() ? 1.0 : 1.0 / (sigma[i] * sigma[i]);
    g[0] = 1.0;
    fitted[i] = p[0];
    for (std::size_t k = 1; k + 1 < P; k += 2) {
      const double e = std::exp(-x[i] / p[k + 1]);
      g[k] = e;
      g[k + 1] = p[k] * e * x[i] / (p[k + 1] * p[k + 1]);
      fitted[i] += p[k] * e;
    }
    for (std::size_t r = 0; r < P; ++r)
      for (std::size_t q = 0; q < P; ++q) *gsl_matrix_ptr(m.get(), r, q) += w * g[r] * g[q];
  }
  fit.cov_ok = lu_invert(m.get(), inv.get()) == GSL_SUCCESS;
  const double scale = sigma.empty() ? fit.chi2 / fit.dof : 1.0;
  fit.cov.assign(P * P, 0.0);
  for (std::size_t r = 0; r < P; ++r)
    for (std::size_t q = 0; q < P; ++q) {
      const double v = fit.cov_ok ? scale * gsl_matrix_get(inv.get(), r, q) : NAN;
      fit.cov[r * P + q] = std::isfinite(v) ? v : (r == q ? std::numeric_limits<double>::infinity() : 0.0);
    }
  for (std::size_t k = 0; k < P; ++k)
    if (!(fit.cov[k * P + k] >= 0.0)) fit.cov[k * P + k] = std::numeric_limits<double>::infinity(), fit.cov_ok = false;
  fit.r_squared = r_squared(y, fitted);
}

ExponentialFit fit_one(std::span<const double> x, std::span<const double> y, std::span<const double> sigma,
                       ScaleRange range_D) {
  // Variable projection: for a fixed D_c the model is linear in (y_inf, y0 - y_inf), so the best
  // chi2(D_c) is a closed-form weighted linear fit; scan log D_c over the range and start from the
  // minimum. This finds the global minimum even when the relaxation is much faster or slower than the
  // data's spacing suggests.
  const std::size_t n = x.size();
  std::vector<double> ex(n);  // exp(-x_i / D) of the current D, computed once per profile
  auto profile = [&](double D, double& a, double& b) {
    double sw = 0, se = 0, see = 0, sy = 0, sey = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double w = sigma.empty() ? 1.0 : 1.0 / (sigma[i] * sigma[i]);
      const double e = ex[i] = std::exp(-x[i] / D);
      sw += w, se += w * e, see += w * e * e, sy += w * y[i], sey += w * e * y[i];
    }
    const double det = sw * see - se * se;
    if (!(std::abs(det) > 1e-300)) {
      a = sy / sw, b = 0.0;
    } else {
      a = (see * sy - se * sey) / det;
      b = (sw * sey - se * sy) / det;
    }
    double chi2 = 0.0;  // summed directly: the expanded quadratic form cancels catastrophically
    for (std::size_t i = 0; i < n; ++i) {
      const double w = sigma.empty() ? 1.0 : 1.0 / (sigma[i] * sigma[i]);
      const double r = a + b * ex[i] - y[i];
      chi2 += w * r * r;
    }
    return chi2;
  };
  const double lo = std::log(range_D.lo), hi = std::log(range_D.hi);
  const int grid = 400;
  int best_k = 0;
  double best_chi2 = 1e308;
  for (int k = 0; k <= grid; ++k) {
    double a, b;
    const double c2 = profile(std::exp(lo + (hi - lo) * k / grid), a, b);
    if (c2 < best_chi2) best_chi2 = c2, best_k = k;
  }
  // Golden-section refinement of log D_c between the grid neighbours of the best point. The profiled
  // chi2 is then the exact least-squares optimum: no iteration can run away when the data hold no
  // relaxation (the optimum then sits at a bound and the error bar says so).
  double u0 = lo + (hi - lo) * std::max(0, best_k - 1) / grid, u1 = lo + (hi - lo) * std::min(grid, best_k + 1) / grid;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double a_tmp, b_tmp;
  double c = u1 - g * (u1 - u0), d = u0 + g * (u1 - u0);
  double fc = profile(std::exp(c), a_tmp, b_tmp), fd = profile(std::exp(d), a_tmp, b_tmp);
  for (int it = 0; it < 200 && (u1 - u0) > 1e-12; ++it) {
    if (fc < fd) {
      u1 = d, d = c, fd = fc, c = u1 - g * (u1 - u0), fc = profile(std::exp(c), a_tmp, b_tmp);
    } else {
      u0 = c, c = d, fc = fd, d = u0 + g * (u1 - u0), fd = profile(std::exp(d), a_tmp, b_tmp);
    }
  }
  double D_c = std::exp(0.5 * (u0 + u1));
  double y_inf = 0, amp = 0;
  double chi2 = profile(D_c, y_inf, amp);
  // The golden section locates the minimum of a flat (quadratic) valley only to ~sqrt(machine eps);
  // Gauss-Newton steps on (y_inf, amp, D_c) from there polish it to full precision. A step is kept
  // only if it lowers chi2 and stays inside the scanned interval, so the polish cannot run away.
  auto chi2_at = [&](double yi, double am, double D) {
    double c2 = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double w = sigma.empty() ? 1.0 : 1.0 / (sigma[i] * sigma[i]);
      const double r = yi + am * std::exp(-x[i] / D) - y[i];
      c2 += w * r * r;
    }
    return c2;
  };
  for (int it = 0; it < 30; ++it) {
    double A[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}, gr[3] = {0, 0, 0};
    for (std::size_t i = 0; i < n; ++i) {
      const double w = sigma.empty() ? 1.0 : 1.0 / (sigma[i] * sigma[i]);
      const double e = std::exp(-x[i] / D_c);
      const double J[3] = {1.0, e, amp * e * x[i] / (D_c * D_c)};
      const double r = y_inf + amp * e - y[i];
      for (int a = 0; a < 3; ++a) {
        gr[a] += w * J[a] * r;
        for (int b = 0; b < 3; ++b) A[a][b] += w * J[a] * J[b];
      }
    }
    gsl_matrix_view Av = gsl_matrix_view_array(&A[0][0], 3, 3);
    double delta[3];
    gsl_vector_view gv = gsl_vector_view_array(gr, 3), dv = gsl_vector_view_array(delta, 3);
    const int st = lu_solve(&Av.matrix, &gv.vector, &dv.vector);
    if (st != GSL_SUCCESS || !std::isfinite(delta[0] + delta[1] + delta[2])) break;
    const double yi = y_inf - delta[0], am = amp - delta[1], D = D_c - delta[2];
    if (!(D > std::exp(lo) && D < std::exp(hi))) break;
    const double c2 = chi2_at(yi, am, D);
    if (!(c2 <= chi2)) break;
    const bool small = std::abs(delta[2]) <= 1e-15 * D;
    y_inf = yi, amp = am, D_c = D, chi2 = c2;
    if (small) break;
  }
  ExponentialFit out;
  out.modes = 1;
  out.p = {y_inf, amp, D_c};
  out.chi2 = chi2;
  out.dof = static_cast<int>(n - 3);
  out.range = range_D;
  finish(x, y, sigma, out);
  return out;
}

ExponentialFit fit_two(std::span<const double> x, std::span<const double> y, std::span<const double> sigma,
                       ScaleRange range_D, const char* what) {
  const std::size_t n = x.size();
  const double lo = std::log(range_D.lo), hi = std::log(range_D.hi);
  auto weight = [&](std::size_t i) { return sigma.empty() ? 1.0 : 1.0 / (sigma[i] * sigma[i]); };
  // chi2 profiled over the linear parameters (y_inf, A_fast, A_slow) for fixed scales.
  const int grid = 60;
  // exp(-x_i / D_j) on the grid of scales, computed once: the profile below visits every pair.
  std::vector<double> scale(grid + 1), table((grid + 1) * n);
  for (int j = 0; j <= grid; ++j) {
    scale[j] = std::exp(lo + (hi - lo) * j / grid);
    for (std::size_t i = 0; i < n; ++i) table[j * n + i] = std::exp(-x[i] / scale[j]);
  }
  // chi2 profiled over the linear parameters (y_inf, A_fast, A_slow) for the grid scales j1, j2.
  auto profile = [&](int j1, int j2, std::array<double, 3>& c) {
    const double* e1 = &table[j1 * n];
    const double* e2 = &table[j2 * n];
    double A[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}, b[3] = {0, 0, 0};
    for (std::size_t i = 0; i < n; ++i) {
      const double f[3] = {1.0, e1[i], e2[i]}, w = weight(i);
      for (int r = 0; r < 3; ++r) {
        b[r] += w * f[r] * y[i];
        for (int q = 0; q < 3; ++q) A[r][q] += w * f[r] * f[q];
      }
    }
    gsl_matrix_view Av = gsl_matrix_view_array(&A[0][0], 3, 3);
    gsl_vector_view bv = gsl_vector_view_array(b, 3), cv = gsl_vector_view_array(c.data(), 3);
    const int st = lu_solve(&Av.matrix, &bv.vector, &cv.vector);
    if (st != GSL_SUCCESS || !std::isfinite(c[0] + c[1] + c[2])) return std::numeric_limits<double>::infinity();
    double chi2 = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double r = c[0] + c[1] * e1[i] + c[2] * e2[i] - y[i];
      chi2 += weight(i) * r * r;
    }
    return chi2;
  };
  double best = std::numeric_limits<double>::infinity(), best_D1 = 0, best_D2 = 0;
  std::array<double, 3> best_c{}, c{};
  // D2 at least 1.5 D1: two distinct scales (closer ones are one exponential, and the matrix degenerates).
  for (int i = 0; i <= grid; ++i)
    for (int j = i + 1; j <= grid; ++j) {
      if (scale[j] < 1.5 * scale[i]) continue;
      const double c2 = profile(i, j, c);
      if (c2 < best) best = c2, best_D1 = scale[i], best_D2 = scale[j], best_c = c;
    }
  if (!std::isfinite(best)) throw FitError(std::string(what) + ": no pair of scales fits the data");
  std::array<double, 5> p{best_c[0], best_c[1], best_D1, best_c[2], best_D2};
  double chi2 = best;
  try {  // polish; kept only if it lowers chi2 and the scales stay inside the scanned range
    const auto r = nonlinear_fit<5>(x, y, sigma, TwoExponentials{}, p, what);
    const bool inside = r.p[2] > std::exp(lo) && r.p[4] > std::exp(lo) && r.p[2] < std::exp(hi) && r.p[4] < std::exp(hi);
    if (inside && r.quality.chi2 <= chi2) p = r.p, chi2 = r.quality.chi2;
  } catch (const FitError&) {
    // the grid optimum stands
  }
  if (p[2] > p[4]) std::swap(p[1], p[3]), std::swap(p[2], p[4]);
  ExponentialFit out;
  out.modes = 2;
  out.p.assign(p.begin(), p.end());
  out.chi2 = chi2;
  out.dof = static_cast<int>(n - 5);
  out.range = range_D;
  finish(x, y, sigma, out);
  return out;
}

}  // namespace

ExponentialFit fit_exponentials(std::span<const double> x, std::span<const double> y, std::span<const double> sigma,
                                int modes, ScaleRange range, const char* what) {
  if (x.empty()) throw FitError(std::string(what) + ": no data");
  const auto [xmin_it, xmax_it] = std::minmax_element(x.begin(), x.end());
  if (!(*xmax_it - *xmin_it > 0.0)) throw FitError(std::string(what) + ": all x are equal");
  if (!(range.lo > 0.0) || !(range.hi > range.lo) || !std::isfinite(range.hi))
    throw FitError(std::string(what) + ": the search range of the scales must satisfy 0 < lo < hi, got [" +
                   std::to_string(range.lo) + ", " + std::to_string(range.hi) + "]");
  if (modes == 1) return fit_one(x, y, sigma, range);
  if (modes == 2) return fit_two(x, y, sigma, range, what);
  throw FitError(std::string(what) + ": modes must be 1 or 2, got " + std::to_string(modes));
}

}  // namespace detail

namespace {
double sd(const detail::ExponentialFit& f, std::size_t k) { return std::sqrt(f.cov[k * f.p.size() + k]); }
}  // namespace

TwoRelaxationFit fit_two_relaxations(std::span<const double> x, std::span<const double> y, std::span<const double> sigma) {
  detail::check_sizes(x, y, sigma, 6, "fit_two_relaxations");
  const auto f = detail::fit_exponentials(x, y, sigma, 2, detail::default_scale_range(x), "fit_two_relaxations");
  TwoRelaxationFit out;
  out.y_inf = f.p[0], out.y_inf_err = sd(f, 0);
  out.A_fast = f.p[1], out.A_fast_err = sd(f, 1), out.D_fast = f.p[2], out.D_fast_err = sd(f, 2);
  out.A_slow = f.p[3], out.A_slow_err = sd(f, 3), out.D_slow = f.p[4], out.D_slow_err = sd(f, 4);
  out.quality.chi2 = f.chi2;
  out.quality.dof = f.dof;
  out.quality.r_squared = f.r_squared;
  return out;
}

RelaxationFit fit_relaxation(std::span<const double> x, std::span<const double> y, std::span<const double> sigma) {
  detail::check_sizes(x, y, sigma, 4, "fit_relaxation");
  const auto f = detail::fit_exponentials(x, y, sigma, 1, detail::default_scale_range(x), "fit_relaxation");
  RelaxationFit out;
  out.y_inf = f.p[0], out.y0 = f.p[0] + f.p[1], out.D_c = f.p[2];
  out.y_inf_err = sd(f, 0), out.D_c_err = sd(f, 2);
  // y0 = y_inf + A: var = var(y_inf) + var(A) + 2 cov(y_inf, A).
  const double v0 = f.cov[0] + f.cov[4] + 2.0 * f.cov[1];
  out.y0_err = f.cov_ok && v0 >= 0.0 ? std::sqrt(v0) : std::numeric_limits<double>::infinity();
  out.quality.chi2 = f.chi2;
  out.quality.dof = f.dof;
  out.quality.r_squared = f.r_squared;
  return out;
}

PowerLawFit fit_power_law(std::span<const double> x, std::span<const double> y, std::span<const double> sigma) {
  detail::check_sizes(x, y, sigma, 2, "fit_power_law");
  const std::size_t n = x.size();
  std::vector<double> lx(n), ly(n), w(n, 1.0);
  for (std::size_t i = 0; i < n; ++i) {
    if (!(x[i] > 0.0) || !(y[i] > 0.0)) throw FitError("fit_power_law: x and y must be positive for a log-log fit");
    lx[i] = std::log(x[i]);
    ly[i] = std::log(y[i]);
    if (!sigma.empty()) w[i] = (y[i] * y[i]) / (sigma[i] * sigma[i]);  // sigma of log y = sigma / y
  }
  double c0, c1, cov00, cov01, cov11, chi2;
  gsl_fit_wlinear(lx.data(), 1, w.data(), 1, ly.data(), 1, n, &c0, &c1, &cov00, &cov01, &cov11, &chi2);
  PowerLawFit out;
  out.quality.chi2 = chi2;
  out.quality.dof = static_cast<int>(n - 2);
  const double scale = sigma.empty() ? chi2 / out.quality.dof : 1.0;
  out.a = c1;
  out.a_err = std::sqrt(scale * cov11);
  out.A = std::exp(c0);
  out.A_err = out.A * std::sqrt(scale * cov00);
  std::vector<double> fitted(n);
  for (std::size_t i = 0; i < n; ++i) fitted[i] = c0 + c1 * lx[i];
  out.quality.r_squared = r_squared(ly, fitted);
  return out;
}

ProportionalFit fit_proportional(std::span<const double> x, std::span<const double> y, std::span<const double> sigma) {
  detail::check_sizes(x, y, sigma, 1, "fit_proportional");
  const std::size_t n = x.size();
  std::vector<double> w(n, 1.0);
  if (!sigma.empty())
    for (std::size_t i = 0; i < n; ++i) w[i] = 1.0 / (sigma[i] * sigma[i]);
  double c1, cov11, sumsq;
  gsl_fit_wmul(x.data(), 1, w.data(), 1, y.data(), 1, n, &c1, &cov11, &sumsq);
  ProportionalFit out;
  out.A = c1;
  out.quality.chi2 = sumsq;
  out.quality.dof = static_cast<int>(n - 1);
  out.A_err = std::sqrt((sigma.empty() ? sumsq / out.quality.dof : 1.0) * cov11);
  std::vector<double> fitted(n);
  for (std::size_t i = 0; i < n; ++i) fitted[i] = c1 * x[i];
  out.quality.r_squared = r_squared(y, fitted);
  return out;
}

OffsetPowerFit fit_offset_power(std::span<const double> I, std::span<const double> mu, std::span<const double> sigma) {
  detail::check_sizes(I, mu, sigma, 4, "fit_offset_power");
  for (double v : I)
    if (!(v > 0.0)) throw FitError("fit_offset_power: every inertial number must be positive");
  // Start from phi = 0.3 (Hatano 2007) and a straight line in I^0.3.
  std::vector<double> ip(I.size());
  for (std::size_t i = 0; i < I.size(); ++i) ip[i] = std::pow(I[i], 0.3);
  double c0, c1, cov00, cov01, cov11, sumsq;
  gsl_fit_linear(ip.data(), 1, mu.data(), 1, I.size(), &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
  const auto r = nonlinear_fit<3>(I, mu, sigma, OffsetPower{}, {c0, c1, 0.3}, "fit_offset_power");
  return {r.p[0], r.err[0], r.p[1], r.err[1], r.p[2], r.err[2], r.quality};
}

MidiFit fit_midi(std::span<const double> I, std::span<const double> mu, std::span<const double> sigma) {
  detail::check_sizes(I, mu, sigma, 4, "fit_midi");
  const auto [lo, hi] = std::minmax_element(mu.begin(), mu.end());
  const auto [ilo, ihi] = std::minmax_element(I.begin(), I.end());
  const double I0 = std::sqrt(std::max(*ilo, 1e-12) * *ihi);
  const auto r = nonlinear_fit<3>(I, mu, sigma, MidiModel{}, {*lo, *hi + 0.1 * (*hi - *lo), I0}, "fit_midi");
  return {r.p[0], r.err[0], r.p[1], r.err[1], r.p[2], r.err[2], r.quality};
}

MeanEstimate batch_mean(std::span<const double> series, int n_batches) {
  if (n_batches < 2) throw FitError("batch_mean: needs at least 2 batches");
  if (series.size() < static_cast<std::size_t>(n_batches))
    throw FitError("batch_mean: fewer samples (" + std::to_string(series.size()) + ") than batches");
  const std::size_t per = series.size() / static_cast<std::size_t>(n_batches);
  MeanEstimate out;
  out.batches = n_batches;
  std::vector<double> means(static_cast<std::size_t>(n_batches));
  for (int b = 0; b < n_batches; ++b) {
    const auto first = series.begin() + static_cast<std::ptrdiff_t>(b * per);
    means[static_cast<std::size_t>(b)] = std::accumulate(first, first + static_cast<std::ptrdiff_t>(per), 0.0) /
                                         static_cast<double>(per);
  }
  const double n = static_cast<double>(series.size());
  out.mean = std::accumulate(series.begin(), series.end(), 0.0) / n;
  double var = 0.0;
  for (double v : series) var += (v - out.mean) * (v - out.mean);
  out.std_dev = std::sqrt(var / (n - 1.0));
  const double bm = std::accumulate(means.begin(), means.end(), 0.0) / n_batches;
  double bvar = 0.0;
  for (double m : means) bvar += (m - bm) * (m - bm);
  out.std_error = std::sqrt(bvar / (n_batches - 1.0) / n_batches);
  return out;
}

}  // namespace gouge::analysis
