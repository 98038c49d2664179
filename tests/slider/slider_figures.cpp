// SPDX-License-Identifier: MIT
// Prints the figures quoted in docs/slider.md: (1) every numerical method against the closed form for
// C in {1e-4, 1e-2, 1, 1e2, 1e4} at rtol = 1e-8, atol = 1e-12; (2) the Fig. 4 case; (3) the effect of
// the Jacobian's I_eps on steps and accuracy for the power law. Usage: slider_figures [errors|fig4|ieps]...
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "gouge/slider/slider.hpp"
#include "helpers.hpp"

using namespace gouge::slider;
using gouge::friction::Constant;
using gouge::friction::Power;

namespace {

void errors() {
  std::printf("# mu_s = 0.6, mu_d = 0.3, rtol = 1e-8, atol = 1e-12; errors against the closed form on 2001 samples\n");
  std::printf("%-12s %8s %12s %12s %12s %12s %12s %8s %9s\n", "method", "C", "stop", "|d stop|", "max|dx|", "max|dv|",
              "max|dmu|", "steps", "rhs");
  Tolerances tol;
  tol.rtol = 1e-8;
  tol.atol = 1e-12;
  for (double C : {1e-4, 1e-2, 1.0, 1e2, 1e4}) {
    const SpringBlock<Constant> b{C, 0.6, 1.0, Constant{0.3}};
    const Result ra = solve(b, Method::analytic, tol);
    for (Method m : slider_test::numerical_methods()) {
      slider_test::ClosedFormError e;
      const Result r = slider_test::solve_against_closed_form(b, m, tol, 2001, e);
      std::printf("%-12s %8.0e %12.9f %12.3e %12.3e %12.3e %12.3e %8ld %9ld\n", std::string(name(m)).c_str(), C,
                  ra.stop_time, std::abs(r.stop_time - ra.stop_time), e.x, e.v, e.mu, r.steps, r.rhs_evals);
    }
  }
}

SpringBlock<Power> fig4_block() { return {1.0, 0.6, 1.0, Power{0.3, 0.2, 0.3}}; }

void fig4() {
  std::printf("# Fig. 4: C = 1, mu_s = 0.6, kappa = 1, mu0 = 0.3, s = 0.2, phi = 0.3\n");
  std::printf("%-12s %8s %18s %18s %18s %18s %8s %9s\n", "method", "rtol", "stop_time", "slip", "v_max", "mu_min", "steps",
              "rhs");
  for (double rtol : {1e-6, 1e-8, 1e-10}) {
    for (Method m : all_methods) {
      if (m == Method::analytic) continue;
      Tolerances tol;
      tol.rtol = rtol;
      tol.atol = rtol * 1e-4;
      const Result r = solve(fig4_block(), m, tol);
      std::printf("%-12s %8.0e %18.12f %18.12f %18.12f %18.12f %8ld %9ld\n", std::string(name(m)).c_str(), rtol, r.stop_time,
                  r.slip, r.v_max, r.mu_min, r.steps, r.rhs_evals);
    }
  }
}

void ieps() {
  std::printf(
      "# Jacobian I_eps study, Fig. 4 case, cvode-bdf and gsl-msbdf at rtol = 1e-8, atol = 1e-12;\n"
      "# reference: cvode-bdf at rtol = 1e-12, atol = 1e-16, I_eps = 1e-6 (default)\n");
  Tolerances ref_tol;
  ref_tol.rtol = 1e-12;
  ref_tol.atol = 1e-16;
  std::printf("%-12s %6s %8s %12s %12s %12s %8s %8s %8s %9s %8s\n", "method", "C", "I_eps", "|d stop|", "|d slip|",
              "|d v_max|", "steps", "fails", "newton", "rhs", "jac");
  for (double C : {1.0, 1e-2}) {
    auto blk = fig4_block();
    blk.evolution.tau = C;
    const Result ref = solve(blk, Method::cvode_bdf, ref_tol);
    for (Method m : {Method::cvode_bdf, Method::gsl_msbdf}) {
      for (double e : {0.0, 1e-12, 1e-9, 1e-6, 1e-3, 1e-1}) {
        Tolerances tol;
        tol.jacobian_I_eps = e;
        try {
          const Result r = solve(blk, m, tol);
          std::printf("%-12s %6.0e %8.0e %12.3e %12.3e %12.3e %8ld %8ld %8ld %9ld %8ld\n", std::string(name(m)).c_str(), C,
                      e, std::abs(r.stop_time - ref.stop_time), std::abs(r.slip - ref.slip), std::abs(r.v_max - ref.v_max),
                      r.steps, r.failed_steps, r.newton_iters, r.rhs_evals, r.jac_evals);
        } catch (const SolverFailure& f) {
          std::printf("%-12s %8.0e failed: %s\n", std::string(name(m)).c_str(), e, f.what());
        }
      }
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> what(argv + 1, argv + argc);
  if (what.empty()) what = {"errors", "fig4", "ieps"};
  for (const auto& w : what) {
    if (w == "errors") errors();
    if (w == "fig4") fig4();
    if (w == "ieps") ieps();
  }
}
