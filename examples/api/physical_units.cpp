// SPDX-License-Identifier: MIT
// API example (c): the relaxation time tau(P, H), the slider's C and kappa, and D_c in physical units.
//
// Equations (Hatano 2009; docs/theory.md):
//     tau   = c (H/d) sqrt(m / (P d))          eq. (6), c = 1.0 +- 0.1 (the paper's DEM)
//     D_c   = tau V                            eq. (3), after a step to V
//     C     = Omega tau,  kappa = sqrt(N m / d) / (M Omega)   (the dimensionless slider)
// m is the mass of one grain, m = rho pi d^3 / 6. SI units throughout.
//
// Cases:
//   seismogenic (the paper, after eq. 13): P = 100 MPa, d = 10 um, H = 1 cm, quartz rho = 2650 kg/m^3;
//     the paper says tau is "of the order of 1e-4 s" and, with a slip lasting seconds (Omega ~ 1/s),
//     C of the order of 1e-4.
//   laboratory: P = 10 MPa, d = 100 um, H = 1 mm (a gouge layer in a rotary shear apparatus).
// Check: round(log10 tau) = -4 and round(log10 C) = -4 for the seismogenic case (tau = 3.7e-5 s, log10 = -4.4); tau scales as P^(-1/2) and
// as H (eqs. 4-5) to rounding; the lab tau is positive and below 1 ms.
// Expected output:
//     seismogenic: m = 1.39e-12 kg, tau = 3.72e-05 s, D_c(V = 1 m/s) = 3.72e-05 m, C = 3.72e-05, kappa = 3.72e-08, length unit = 1 m
//     laboratory:  m = 1.39e-09 kg, tau = 1.18e-05 s, ...
//     physical_units: ok
// Arguments: none (--quick is accepted and changes nothing).
#include <cmath>
#include <cstdio>
#include <numbers>

#include <gouge/friction/granular.hpp>

int main() {
  namespace gf = gouge::friction;
  const double rho = 2650.0;  // quartz [kg/m^3]
  const double c = 1.0;       // the paper's fitted coefficient
  auto grain_mass = [&](double d) { return rho * std::numbers::pi * d * d * d / 6.0; };

  // [snippet:tau]
  const double P = 100e6, d = 10e-6, H = 1e-2;            // Pa, m, m
  const double m = grain_mass(d);                         // kg
  const double tau = gf::relaxation_time(c, H, d, m, P);  // s
  // A fault patch of 1 m^2 carrying N = P * 1 m^2, Omega = 1 rad/s (a slip lasting seconds) and the block
  // mass M = N / (Omega^2 * 1 m) that makes the slider's length unit N/(M Omega^2) one metre.
  const double N = P * 1.0, Omega = 1.0, M = N / (Omega * Omega * 1.0);
  const gf::SliderNumbers sn = gf::slider_numbers(M, Omega, N, tau, m, d);
  // [/snippet:tau]
  std::printf(
      "seismogenic: m = %.3g kg, tau = %.3g s, D_c(V = 1 m/s) = %.3g m, C = %.3g, kappa = %.3g, "
      "length unit N/(M Omega^2) = %.3g m\n",
      m, tau, tau * 1.0, sn.C, sn.kappa, sn.length_unit);

  const double d_lab = 100e-6, P_lab = 10e6, H_lab = 1e-3;
  const double tau_lab = gf::relaxation_time(c, H_lab, d_lab, grain_mass(d_lab), P_lab);
  const double I_lab = gf::inertial_number(/*V=*/1e-3, H_lab, d_lab, grain_mass(d_lab), P_lab);
  std::printf("laboratory:  m = %.3g kg, tau = %.3g s, D_c(V = 1 mm/s) = %.3g m, I(V = 1 mm/s) = %.3g\n", grain_mass(d_lab),
              tau_lab, tau_lab * 1e-3, I_lab);

  const bool order_tau = std::lround(std::log10(tau)) == -4;
  const bool order_C = std::lround(std::log10(sn.C)) == -4;
  const bool scaling = std::abs(gf::relaxation_time(c, H, d, m, 4 * P) / tau - 0.5) < 1e-12 &&
                       std::abs(gf::relaxation_time(c, 3 * H, d, m, P) / tau - 3.0) < 1e-12;
  const bool lab = tau_lab > 0 && tau_lab < 1e-3 && std::abs(sn.length_unit - 1.0) < 1e-12;
  const bool ok = order_tau && order_C && scaling && lab;
  std::printf(ok ? "physical_units: ok\n" : "physical_units: WRONG ANSWER\n");
  return ok ? 0 : 1;
}
