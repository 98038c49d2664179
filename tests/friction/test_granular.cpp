// SPDX-License-Identifier: MIT
// Granular scales: tau(P, H), the inertial number, and the slider's C and kappa.
#include <catch2/catch.hpp>

#include <cmath>

#include "gouge/friction/granular.hpp"

using namespace gouge::friction;

TEST_CASE("relaxation time scales as H and P^(-1/2)", "[friction]") {
  const double tau = relaxation_time(1.0, 12.0, 1.0, 1.0, 1e-3);
  CHECK(tau == Approx(12.0 / std::sqrt(1e-3)));
  CHECK(relaxation_time(1.0, 24.0, 1.0, 1.0, 1e-3) == Approx(2 * tau));
  CHECK(relaxation_time(1.0, 12.0, 1.0, 1.0, 4e-3) == Approx(tau / 2));
  CHECK(relaxation_time(1.3, 12.0, 1.0, 1.0, 1e-3) == Approx(1.3 * tau));
}

TEST_CASE("the paper's seismogenic example gives tau of order 1e-4 s", "[friction]") {
  // P = 100 MPa, d = 10 um, H = 1 cm, quartz grains (2650 kg/m^3): m = rho pi d^3 / 6.
  const double d = 10e-6, m = 2650.0 * M_PI * d * d * d / 6.0;
  const double tau = relaxation_time(1.0, 1e-2, d, m, 100e6);
  CHECK(tau == Approx(3.724e-5).epsilon(1e-3));
  CHECK(tau > 1e-5);
  CHECK(tau < 1e-3);
}

TEST_CASE("inertial number and D_c = c I H^2 / d are consistent", "[friction]") {
  const double V = 3e-3, H = 12.0, P = 1e-3;
  const double I = inertial_number(V, H, 1.0, 1.0, P);
  CHECK(I == Approx(V / H / std::sqrt(P)));
  // Paper eq. 7: D_c = tau V = c I H^2 / d.
  CHECK(relaxation_time(1.0, H, 1.0, 1.0, P) * V == Approx(I * H * H));
}

TEST_CASE("slider numbers from a physical block", "[friction]") {
  const double M = 2.0, Omega = 10.0, N = 50.0, tau = 0.05, m = 1e-6, d = 1e-3;
  const auto s = slider_numbers(M, Omega, N, tau, m, d);
  CHECK(s.C == Approx(0.5));
  CHECK(s.kappa == Approx(std::sqrt(N * m / d) / (M * Omega)));
  CHECK(s.length_unit == Approx(N / (M * Omega * Omega)));
  // kappa x' is the inertial number of the block's velocity V = x' N / (M Omega).
  const double xdot = 0.7, V = xdot * s.length_unit * Omega;
  CHECK(s.kappa * xdot == Approx(V * std::sqrt(m / (N * d))));
}
