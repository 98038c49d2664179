// SPDX-License-Identifier: MIT
// Least-squares fits of the relations measured in Hatano (2009): exponential relaxation after a
// velocity step (eqs. 1-2), power-law scaling (D_c ∝ V^a, tau ∝ P^b, tau ∝ H^h) and the steady law
// mu_ss = mu0 + s I^phi (eq. 14). GSL does the work; nothing of GSL appears here.
#pragma once

#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace gouge::analysis {

// A fit that cannot be done (too few points, non-positive data for a log fit, no convergence).
struct FitError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Common result: parameter values, standard errors, and goodness of fit.
// If sigmas were given, errors come from the covariance (J^T W J)^-1 with W = 1/sigma^2, and
// chi2 / dof near 1 says the model and the error bars agree. Without sigmas, the covariance is
// scaled by chi2 / dof (the residual variance), the usual unweighted estimate.
struct FitQuality {
  double chi2 = 0.0;       // sum of weighted squared residuals
  int dof = 0;             // points minus parameters
  double r_squared = 0.0;  // 1 - SS_res / SS_tot (unweighted)
  int iterations = 0;      // nonlinear fits only
};

// y(x) = y_inf + (y_0 - y_inf) exp(-x / D_c): paper eqs. 1-2 with y_0 = mu_1, y_inf = mu_2.
struct RelaxationFit {
  double y0 = 0.0, y0_err = 0.0;
  double y_inf = 0.0, y_inf_err = 0.0;
  double D_c = 0.0, D_c_err = 0.0;
  FitQuality quality;
};
// sigma: one standard error per point, or empty for an unweighted fit. Starting values are taken
// from the data; D_c must come out positive.
RelaxationFit fit_relaxation(std::span<const double> x, std::span<const double> y, std::span<const double> sigma = {});

// y(x) = y_inf + A_fast exp(-x / D_fast) + A_slow exp(-x / D_slow), D_fast < D_slow: a relaxation with
// two slip scales (after a velocity step mu jumps and drops within a few tenths of d, then relaxes with
// H over the slow D_c). Variable projection: for fixed (D_fast, D_slow) the model is linear in
// (y_inf, A_fast, A_slow); a log-log grid of the two scales from a tenth of the smallest spacing to
// ten times the range finds the global minimum, Levenberg-Marquardt polishes it; errors from
// (J^T W J)^-1 as for fit_relaxation.
struct TwoRelaxationFit {
  double y_inf = 0.0, y_inf_err = 0.0;
  double A_fast = 0.0, A_fast_err = 0.0, D_fast = 0.0, D_fast_err = 0.0;
  double A_slow = 0.0, A_slow_err = 0.0, D_slow = 0.0, D_slow_err = 0.0;
  FitQuality quality;
};
TwoRelaxationFit fit_two_relaxations(std::span<const double> x, std::span<const double> y,
                                     std::span<const double> sigma = {});

// y = A x^a, fitted as a straight line in log-log (weights from relative errors sigma/y).
struct PowerLawFit {
  double A = 0.0, A_err = 0.0;
  double a = 0.0, a_err = 0.0;
  FitQuality quality;
};
PowerLawFit fit_power_law(std::span<const double> x, std::span<const double> y, std::span<const double> sigma = {});

// y = A x^a with the exponent fixed: the weighted least-squares A and its error (e.g. c in
// tau = c (H/d) sqrt(m/(P d)), with x = (H/d) sqrt(m/(P d)) and a = 1).
struct ProportionalFit {
  double A = 0.0, A_err = 0.0;
  FitQuality quality;
};
ProportionalFit fit_proportional(std::span<const double> x, std::span<const double> y, std::span<const double> sigma = {});

// mu_ss(I) = mu0 + s I^phi (paper eq. 14).
struct OffsetPowerFit {
  double mu0 = 0.0, mu0_err = 0.0;
  double s = 0.0, s_err = 0.0;
  double phi = 0.0, phi_err = 0.0;
  FitQuality quality;
};
OffsetPowerFit fit_offset_power(std::span<const double> I, std::span<const double> mu, std::span<const double> sigma = {});

// mu_ss(I) = mu_1 + (mu_2 - mu_1) / (1 + I0 / I) (GDR MiDi 2004; Jop et al. 2006).
struct MidiFit {
  double mu_1 = 0.0, mu_1_err = 0.0;
  double mu_2 = 0.0, mu_2_err = 0.0;
  double I0 = 0.0, I0_err = 0.0;
  FitQuality quality;
};
MidiFit fit_midi(std::span<const double> I, std::span<const double> mu, std::span<const double> sigma = {});

// Mean and its standard error from batch means (n_batches contiguous blocks), for correlated series.
struct MeanEstimate {
  double mean = 0.0;
  double std_error = 0.0;
  double std_dev = 0.0;
  int batches = 0;
};
MeanEstimate batch_mean(std::span<const double> series, int n_batches = 10);

}  // namespace gouge::analysis
