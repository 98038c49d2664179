// SPDX-License-Identifier: MIT
// The imposed slip-rate step V1 -> V2 (no spring): mu(t) of a law of mu (length-free, slip-controlled, mixed,
// towards a steady law at I = kappa V) or of rate-and-state (aging, slip), from the steady state at V1,
// integrated by the one RK4 of gouge (rk4.hpp). The relaxation slip it predicts: tau V2 (length-free, eq. 3),
// D_c (slip-controlled, aging, slip), D_c + tau V2 (mixed).
#pragma once

#include <cmath>
#include <variant>
#include <vector>

#include "gouge/friction/evolution.hpp"
#include "gouge/friction/rate_state.hpp"
#include "gouge/friction/steady.hpp"
#include "gouge/slider/rk4.hpp"

namespace gouge::slider {

struct RelaxationCurve {
  std::vector<double> slip, t, mu;  // slip = V2 t since the step
};

namespace detail {
// Fixed-step RK4 on one scalar state y from the step on: the curve spans 12 T (T the ODE's own time scale at
// V2, the inverse of its linearized rate), `samples` points with 50 RK4 substeps each; mu_of(y) is the friction.
template <class F, class Mu>
RelaxationCurve rk4_curve(F f, double y, double T, double V2, int samples, Mu mu_of) {
  RelaxationCurve c;
  const int sub = 50;
  const double dt = 12.0 * T / (samples - 1) / sub;
  for (int k = 0; k < samples; ++k) {
    if (k > 0)
      for (int j = 0; j < sub; ++j) y = rk4_step(f, y, dt);
    const double t = 12.0 * T * k / (samples - 1);
    c.t.push_back(t);
    c.slip.push_back(V2 * t);
    c.mu.push_back(mu_of(y));
  }
  return c;
}
}  // namespace detail

// A law of mu relaxing towards steady(kappa V): T = relaxation_slip(V2) / V2. samples >= 2, V1, V2 > 0.
template <friction::SteadyLaw Law, friction::EvolutionLaw Evo>
RelaxationCurve relaxation_curve(const Law& steady, double kappa, const Evo& evo, double V1, double V2, int samples) {
  const double mu_ss2 = steady.mu_ss(kappa * V2);
  auto f = [&](double m) { return evo.rate(m, mu_ss2, V2); };
  return detail::rk4_curve(f, steady.mu_ss(kappa * V1), evo.relaxation_slip(V2) / V2, V2, samples,
                           [](double m) { return m; });
}

// Rate-and-state: the state integrated as ln theta (positive by construction, smooth in time), T = D_c / V2,
// mu the regularized form.
template <friction::StateEvolution E>
RelaxationCurve relaxation_curve(const friction::RateStateParams& p, const E& evo, double V1, double V2, int samples) {
  auto f = [&](double l) {
    const double th = std::exp(l);
    return evo.rate(V2, th, p) / th;
  };
  return detail::rk4_curve(f, std::log(p.theta_ss(V1)), p.D_c / V2, V2, samples,
                           [&](double l) { return p.mu(V2, std::exp(l)); });
}

}  // namespace gouge::slider
