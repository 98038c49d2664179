// SPDX-License-Identifier: MIT
// The imposed slip-rate step V1 -> V2 (no spring): mu(t) of a law of mu (length-free, slip-controlled, mixed,
// towards a steady law at I = kappa V) or of rate-and-state (aging, slip), from the steady state at V1,
// integrated by the one RK4 of gouge (rk4.hpp). The relaxation slip it predicts: tau V2 (length-free, eq. 3),
// D_c (slip-controlled, aging, slip), D_c + tau V2 (mixed).
#pragma once

#include <cmath>
#include <string_view>
#include <variant>
#include <vector>

#include "gouge/friction/any_law.hpp"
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

// The law of a velocity step chosen at run time: a law of mu (AnyEvolution) relaxing towards the power law at
// I = kappa V, or rate-and-state (aging, slip) with its parameters.
struct MuRelaxation {
  friction::Power steady{0.3, 0.2, 0.3};
  double kappa = 1.0;  // I = kappa V, > 0
  friction::AnyEvolution evolution;
};
struct RateStateRelaxation {
  friction::RateStateParams p{0.01, 0.015, 1.0, 1.0, 0.6};
  friction::AnyStateEvolution evolution;
};
using StepLaw = std::variant<MuRelaxation, RateStateRelaxation>;

// The law's name ("length-free", ..., "aging", "slip").
[[nodiscard]] inline std::string_view law_name(const StepLaw& law) {
  return std::visit([](const auto& l) { return friction::law_name(l.evolution); }, law);
}

// The relaxation slip the law predicts at V2: tau V2 (length-free, eq. 3), D_c (slip-controlled), D_c + tau V2
// (mixed), D_c (aging, slip).
[[nodiscard]] inline double relaxation_slip(const StepLaw& law, double V2) {
  if (const auto* mu = std::get_if<MuRelaxation>(&law))
    return std::visit([&](const auto& e) { return e.relaxation_slip(V2); }, mu->evolution);
  return std::get<RateStateRelaxation>(law).p.D_c;
}

[[nodiscard]] inline RelaxationCurve relaxation_curve(const StepLaw& law, double V1, double V2, int samples) {
  if (const auto* mu = std::get_if<MuRelaxation>(&law))
    return std::visit([&](const auto& e) { return relaxation_curve(mu->steady, mu->kappa, e, V1, V2, samples); },
                      mu->evolution);
  const auto& rs = std::get<RateStateRelaxation>(law);
  return std::visit([&](const auto& e) { return relaxation_curve(rs.p, e, V1, V2, samples); }, rs.evolution);
}

// A sweep of velocity steps: V2 log-spaced over [V2_min, V2_max] (V2_min alone for one point), V1 = V2 / ratio.
struct StepSweep {
  double ratio = 10.0;   // V2 / V1, > 0 and != 1
  double V2_min = 0.01;  // > 0
  double V2_max = 100;   // >= V2_min
  int points = 9;        // >= 1
  int samples = 400;     // points of each relaxation curve, >= 2
};

struct StepPoint {
  double V1 = 0, V2 = 0;
  RelaxationCurve curve;
  double D_expected = 0;  // relaxation_slip(law, V2)
};

// The curve of every step of the sweep, in increasing V2.
[[nodiscard]] inline std::vector<StepPoint> velocity_step_sweep(const StepLaw& law, const StepSweep& sweep) {
  std::vector<StepPoint> out;
  for (int k = 0; k < sweep.points; ++k) {
    const double V2 = sweep.points == 1
                          ? sweep.V2_min
                          : sweep.V2_min * std::pow(sweep.V2_max / sweep.V2_min, double(k) / (sweep.points - 1));
    const double V1 = V2 / sweep.ratio;
    out.push_back({V1, V2, relaxation_curve(law, V1, V2, sweep.samples), relaxation_slip(law, V2)});
  }
  return out;
}

}  // namespace gouge::slider
