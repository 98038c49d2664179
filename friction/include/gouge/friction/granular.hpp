// SPDX-License-Identifier: MIT
// Granular scales: the relaxation time tau(P, H), the inertial number, and the slider's C and kappa.
#pragma once

#include <cmath>

namespace gouge::friction {

// Relaxation time of a sheared layer, Hatano 2009 eq. 6: tau = c (H/d) sqrt(m / (P d)).
// SI: H, d [m], m [kg], P [Pa] give tau [s]; the paper found c = 1.0 +- 0.1. In DEM units (d = m = 1)
// pass d = m = 1.
[[nodiscard]] inline double relaxation_time(double c, double H, double d, double m, double P) {
  return c * (H / d) * std::sqrt(m / (P * d));
}

// Inertial number of plane shear at wall velocity V across a layer H (Hatano 2009, after eq. 7):
// I = (V / H) sqrt(m / (P d)).
[[nodiscard]] inline double inertial_number(double V, double H, double d, double m, double P) {
  return (V / H) * std::sqrt(m / (P * d));
}

// The spring-block of Hatano 2009 eq. 9, M X'' = -M Omega^2 (X - X0) - mu N, made dimensionless
// with s = Omega t and x = (X - X0) M Omega^2 / N (eq. 10). The two numbers left are
//   C = Omega tau                             (ratio of the two time constants, after eq. 12)
//   kappa = sqrt(N m / d) / (M Omega)          (I = kappa x', from I = V sqrt(m / (N d)), after eq. 14)
// and the slip length unit N / (M Omega^2). A relaxation slip D_c [m] of the slip-controlled or mixed
// evolution law is D_c / length_unit = D_c M Omega^2 / N in the slider, and a time t [s] is Omega t.
struct SliderNumbers {
  double C;            // [-]
  double kappa;        // [-]
  double length_unit;  // N / (M Omega^2) [m]
  double time_unit;    // 1 / Omega [s]
};

// M [kg] block mass, Omega [rad/s] spring angular frequency sqrt(stiffness / M), N [N] normal load,
// tau [s] relaxation time, m [kg] grain mass, d [m] grain diameter.
[[nodiscard]] inline SliderNumbers slider_numbers(double M, double Omega, double N, double tau, double m, double d) {
  return {Omega * tau, std::sqrt(N * m / d) / (M * Omega), N / (M * Omega * Omega), 1.0 / Omega};
}

}  // namespace gouge::friction
