// SPDX-License-Identifier: MIT
// API example (b): the closed-form solution and CVODE on one case, and their difference.
//
// Problem: the spring-block on the length-free law with a rate-independent mu_ss = mu_d (Hatano 2009,
// eqs. 11-12), in s = Omega t:
//     mu(s) = (mu_s - mu_d) e^{-s/C} + mu_d,
//     x(s)  = -(mu_s - mu_d)/(1 + C^2) [C sin s + cos s + C^2 e^{-s/C}] - mu_d,
// with C = 0.5, mu_s = 0.6, mu_d = 0.3. The block stops at the first s > 0 with x'(s) = 0.
// Both methods go through the same call, gouge::slider::solve(block, method, tolerances[, observer, samples]).
//
// Check: at rtol = 1e-10 the CVODE (BDF) stop time, slip and final mu agree with the closed form to 1e-7,
// and on 50 samples along the slip x and mu differ by less than 1e-7.
// Expected output:
//     analytic : stop s = 3.605570446806, slip = 0.568283843813, mu_stop = 0.300221494301
//     cvode-bdf: stop s = 3.605570446770, slip = 0.568283843361, mu_stop = 0.300221494327 (304 steps)
//     difference: stop 3.54e-11, slip 4.52e-10, mu_stop 2.59e-11, max |x| 4.52e-10 and |mu| 2.11e-10 on 50 samples
//     analytic_vs_cvode: ok
// (the differences' last digits vary with the platform; each must stay below 1e-7).
// Arguments: none (--quick is accepted and changes nothing).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <gouge/slider/slider.hpp>

int main() {
  namespace gs = gouge::slider;
  // [snippet:both]
  const gs::SpringBlock<gouge::friction::Constant> block{/*C=*/0.5, /*mu_s=*/0.6, /*kappa=*/1.0, {/*mu_d=*/0.3}};
  gs::Tolerances tol;
  tol.rtol = 1e-10;
  tol.atol = 1e-13;
  std::vector<gs::Sample> a, c;
  const gs::Result ra = gs::solve(
      block, gs::Method::analytic, tol, [&](const gs::Sample& s) { a.push_back(s); }, 50);
  const gs::Result rc = gs::solve(
      block, gs::Method::cvode_bdf, tol, [&](const gs::Sample& s) { c.push_back(s); }, 50);
  // [/snippet:both]
  std::printf("analytic : stop s = %.12f, slip = %.12f, mu_stop = %.12f\n", ra.stop_time, ra.slip, ra.mu_stop);
  std::printf("cvode-bdf: stop s = %.12f, slip = %.12f, mu_stop = %.12f (%ld steps)\n", rc.stop_time, rc.slip, rc.mu_stop,
              rc.steps);
  // The two sample grids differ slightly (each is uniform up to its own stop time): compare at CVODE's times
  // against the closed form evaluated there.
  double dx = 0.0, dmu = 0.0;
  const double C = block.evolution.tau, ms = block.mu_s, md = block.law.mu_d;
  for (const auto& s : c) {
    const double mu = (ms - md) * std::exp(-s.t / C) + md;
    const double x = -(ms - md) / (1 + C * C) * (C * std::sin(s.t) + std::cos(s.t) + C * C * std::exp(-s.t / C)) - md;
    dx = std::max(dx, std::abs(s.x - x));
    dmu = std::max(dmu, std::abs(s.mu - mu));
  }
  const double dstop = std::abs(ra.stop_time - rc.stop_time), dslip = std::abs(ra.slip - rc.slip);
  std::printf("difference: stop %.2e, slip %.2e, mu_stop %.2e, max |x| %.2e and |mu| %.2e on %zu samples\n", dstop, dslip,
              std::abs(ra.mu_stop - rc.mu_stop), dx, dmu, c.size());
  const bool ok = a.size() == 50 && c.size() == 50 && dstop < 1e-7 && dslip < 1e-7 &&
                  std::abs(ra.mu_stop - rc.mu_stop) < 1e-7 && dx < 1e-7 && dmu < 1e-7 && ra.stop_time > 0;
  std::printf(ok ? "analytic_vs_cvode: ok\n" : "analytic_vs_cvode: WRONG ANSWER\n");
  return ok ? 0 : 1;
}
