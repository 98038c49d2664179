// SPDX-License-Identifier: MIT
// API example (e): fit a velocity step, mu(x) = mu2 + (mu1 - mu2) exp(-x / D_c) (Hatano 2009 eqs. 1-2), and
// read off tau = D_c / V2 (eq. 3).
//
// Data: synthetic, from the length-free law itself (gouge::friction::LengthFree, dmu/dt = -(mu - mu_ss)/tau)
// integrated by classical RK4 after a step of the wall velocity to V2 = 3e-3 at t = 0, with tau = 40 and the
// steady value mu_ss going from mu1 = 0.30 to mu2 = 0.33 (a rate-strengthening step), sampled at 120 slips
// x = V2 t up to 6 tau V2, plus Gaussian noise of standard deviation 0.002 (seeded std::mt19937_64, so the
// output is reproducible). This is the shape a DEM velocity step gives (docs/velocity-step.md).
// gouge::analysis::fit_relaxation(x, y, sigma) returns the three parameters with standard errors and chi2.
//
// Check: the fitted D_c is within 4 standard errors of tau V2 = 0.12, mu2 within 4 errors of 0.33, and
// chi2/dof is in [0.5, 1.6] (the error bars given match the noise).
// Expected output:
//     D_c = 0.11740 +- 0.00661 (true 0.12000), tau = D_c/V2 = 39.13 +- 2.20 (true 40), mu2 = 0.32999 +- 0.00030
//     chi2/dof = 1.238 (117 dof)
//     fit_step: ok
// Arguments: none (--quick is accepted and changes nothing).
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <gouge/analysis/fits.hpp>
#include <gouge/friction/evolution.hpp>

int main() {
  const double V2 = 3e-3, tau = 40.0, mu1 = 0.30, mu2 = 0.33, noise = 0.002;
  const gouge::friction::LengthFree law{tau};
  // RK4 on dmu/dt = law.rate(mu, mu2), 20 substeps per sample.
  const int samples = 120;
  const double t_end = 6.0 * tau, dt_sample = t_end / (samples - 1), h = dt_sample / 20;
  std::vector<double> x, mu, sigma;
  std::mt19937_64 rng(42);
  std::normal_distribution<double> gauss(0.0, noise);
  double m = mu1;
  for (int k = 0; k < samples; ++k) {
    if (k > 0)
      for (int j = 0; j < 20; ++j) {
        const double k1 = law.rate(m, mu2), k2 = law.rate(m + 0.5 * h * k1, mu2);
        const double k3 = law.rate(m + 0.5 * h * k2, mu2), k4 = law.rate(m + h * k3, mu2);
        m += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
      }
    x.push_back(V2 * dt_sample * k);
    mu.push_back(m + gauss(rng));
    sigma.push_back(noise);
  }
  // [snippet:fit]
  const gouge::analysis::RelaxationFit f = gouge::analysis::fit_relaxation(x, mu, sigma);
  const double tau_fit = f.D_c / V2, tau_err = f.D_c_err / V2;
  std::printf("D_c = %.5f +- %.5f (true %.5f), tau = D_c/V2 = %.2f +- %.2f (true %.0f), mu2 = %.5f +- %.5f\n", f.D_c,
              f.D_c_err, tau * V2, tau_fit, tau_err, tau, f.y_inf, f.y_inf_err);
  // [/snippet:fit]
  const double chi2_dof = f.quality.chi2 / f.quality.dof;
  std::printf("chi2/dof = %.3f (%d dof)\n", chi2_dof, f.quality.dof);
  const bool ok = std::abs(f.D_c - tau * V2) < 4 * f.D_c_err && std::abs(f.y_inf - mu2) < 4 * f.y_inf_err &&
                  chi2_dof > 0.5 && chi2_dof < 1.6 && f.D_c_err > 0;
  std::printf(ok ? "fit_step: ok\n" : "fit_step: WRONG ANSWER\n");
  return ok ? 0 : 1;
}
