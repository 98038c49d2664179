// SPDX-License-Identifier: MIT
// Classical rate-and-state friction beside the length-free law: the Dieterich (aging) and Ruina (slip)
// evolution laws of the state theta, with a fixed length D_c. Laws hold parameters only; theta lives in the
// caller's state vector.
#pragma once

#include <array>
#include <cmath>
#include <concepts>
#include <optional>
#include <string_view>
#include <variant>

namespace gouge::friction {

// Parameters of mu(V, theta) = mu* + a ln(V / V*) + b ln(V* theta / D_c) (Dieterich 1979, Ruina 1983).
// V is the slip rate and D_c a length in the caller's units; theta is a time, theta_ss(V) = D_c / V.
// The classical form needs V > 0. mu() is the regularized form (Rice & Ben-Zion 1996; Lapusta et al. 2000)
//   mu = a asinh( V / (2 V*) exp(psi / a) ),   psi = mu* + b ln(V* theta / D_c),
// which is odd in V, finite at V = 0 (mu = 0: no rate, no resistance beyond what the state holds) and
// equal to the classical form to relative order exp(-2 mu/a) (about 1e-52 for mu = 0.6, a = 0.01).
struct RateStateParams {
  double a = 0.01;       // direct effect [-], > 0
  double b = 0.015;      // evolution effect [-], >= 0
  double D_c = 1e-5;     // characteristic slip distance [length], > 0
  double V_star = 1e-6;  // reference slip rate [length / time], > 0
  double mu_star = 0.6;  // friction at steady sliding at V* [-]

  [[nodiscard]] double psi(double theta) const { return mu_star + b * std::log(V_star * theta / D_c); }
  // Classical form (V > 0, theta > 0).
  [[nodiscard]] double mu_classic(double V, double theta) const {
    return mu_star + a * std::log(V / V_star) + b * std::log(V_star * theta / D_c);
  }
  // Regularized form, defined for every V (and theta > 0).
  [[nodiscard]] double mu(double V, double theta) const {
    return a * std::asinh(V / (2.0 * V_star) * std::exp(psi(theta) / a));
  }
  // Steady state: theta_ss = D_c / V, mu_ss = mu* + (a - b) ln(V / V*) (classical form).
  [[nodiscard]] double theta_ss(double V) const { return D_c / V; }
  [[nodiscard]] double mu_ss(double V) const { return mu_star + (a - b) * std::log(V / V_star); }
};

// An evolution law of the state: dtheta/dt = rate(V, theta, params), defined for V >= 0, theta > 0.
template <class E>
concept StateEvolution = std::copyable<E> && requires(const E& e, double V, double theta, const RateStateParams& p) {
  { E::name } -> std::convertible_to<std::string_view>;
  { e.rate(V, theta, p) } -> std::convertible_to<double>;
};

// Dieterich's aging law: dtheta/dt = 1 - V theta / D_c (theta grows as t at rest: healing).
struct Aging {
  static constexpr std::string_view name = "aging";
  [[nodiscard]] double rate(double V, double theta, const RateStateParams& p) const { return 1.0 - V * theta / p.D_c; }
};

// Ruina's slip law: dtheta/dt = -(V theta / D_c) ln(V theta / D_c) (no evolution at rest). In slip
// distance delta at constant V, ln theta relaxes exactly exponentially over D_c.
struct Slip {
  static constexpr std::string_view name = "slip";
  [[nodiscard]] double rate(double V, double theta, const RateStateParams& p) const {
    const double q = V * theta / p.D_c;
    return q > 0.0 ? -q * std::log(q) : 0.0;
  }
};

static_assert(StateEvolution<Aging> && StateEvolution<Slip>);

// The run-time choice of a state evolution law, by name ("aging", "slip").
using AnyStateEvolution = std::variant<Aging, Slip>;
[[nodiscard]] inline std::optional<AnyStateEvolution> make_state_evolution(std::string_view name) {
  if (name == Aging::name) return Aging{};
  if (name == Slip::name) return Slip{};
  return std::nullopt;
}

// The two forms of the friction law mu(V, psi), psi = mu* + sum_i b_i ln(V* theta_i / D_c,i) the state's part:
//   logarithmic  mu = psi + a ln(V / V*)                   (Dieterich 1979, Ruina 1983; as rsfmodel and
//                                                           RSFit3000 write it; needs V > 0)
//   regularized  mu = a asinh(V / (2 V*) exp(psi / a))      (Rice & Ben-Zion 1996; RateStateParams::mu)
// They agree to relative order exp(-2 mu / a). slip_rate() inverts either for V at given mu and psi.
enum class RateStateForm { logarithmic, regularized };
inline constexpr std::array<std::string_view, 2> rate_state_form_names{"logarithmic", "regularized"};

// V with mu(V, psi) = mu: V* exp((mu - psi)/a), or 2 V* exp(-psi/a) sinh(mu/a) written as
// V* (exp((mu - psi)/a) - exp((-mu - psi)/a)) so that neither factor overflows on its own.
[[nodiscard]] inline double slip_rate(RateStateForm form, double a, double V_star, double mu, double psi) {
  const double forward = std::exp((mu - psi) / a);
  return form == RateStateForm::logarithmic ? V_star * forward : V_star * (forward - std::exp((-mu - psi) / a));
}

}  // namespace gouge::friction
