// SPDX-License-Identifier: MIT
// Steady-state friction laws mu_ss(I) of a sheared granular layer, as small value types.
#pragma once

#include <array>
#include <cmath>
#include <concepts>
#include <string_view>

#include "gouge/friction/parameters.hpp"

namespace gouge::friction {

// A steady-state law maps the inertial number I >= 0 to the steady friction coefficient mu_ss(I)
// and its slope dmu_ss/dI. Laws are defined physically for I >= 0. For I < 0 (which a solver may
// visit in a trial step at the very end of a slip, never in the physical solution) every law
// returns its rest value mu_ss(0) with slope 0: the layer at rest. This is a defined extension of
// the law, not a clip of the ODE state, and it keeps every right-hand side free of NaN.
//
// Adding a law means writing one such type (name, parameters(), mu_ss, dmu_ss_dI) and adding it to
// AnySteady (any_law.hpp); scenes and summaries reach it through its parameter table.
template <class L>
concept SteadyLaw = std::copyable<L> && requires(const L& law, double I) {
  { L::name } -> std::convertible_to<std::string_view>;
  { law.mu_ss(I) } -> std::convertible_to<double>;
  { law.dmu_ss_dI(I) } -> std::convertible_to<double>;
};

// Rate-independent dynamic friction: mu_ss = mu_d (Hatano 2009, the case solved by eqs. 11-12).
struct Constant {
  static constexpr std::string_view name = "constant";
  double mu_d = 0.3;  // dynamic friction coefficient [-]

  [[nodiscard]] constexpr double mu_ss(double /*I*/) const { return mu_d; }
  [[nodiscard]] constexpr double dmu_ss_dI(double /*I*/) const { return 0.0; }

  static constexpr auto parameters() {
    return std::array{Parameter<Constant>{"mu_d", &Constant::mu_d, Dimension::none, "mu_ss = mu_d, >= 0"}};
  }
};

// Power law mu_ss = mu0 + s * I^phi (Hatano 2009 eq. 14; Hatano 2007 found phi ~ 0.3, s ~ 0.1).
// For 0 < phi < 1 the slope s*phi*I^(phi-1) diverges as I -> 0+: it is returned exactly for I > 0
// (finite for every representable I > 0) and is 0 on the rest extension I <= 0. Solvers that need
// a bounded Jacobian must bound it themselves (see slider/ and docs/theory.md).
struct Power {
  static constexpr std::string_view name = "power";
  double mu0 = 0.3;  // friction at vanishing inertial number [-]
  double s = 0.2;    // prefactor [-]
  double phi = 0.3;  // exponent [-], > 0

  [[nodiscard]] double mu_ss(double I) const { return I > 0.0 ? mu0 + s * std::pow(I, phi) : mu0; }
  [[nodiscard]] double dmu_ss_dI(double I) const { return I > 0.0 ? s * phi * std::pow(I, phi - 1.0) : 0.0; }

  static constexpr auto parameters() {
    return std::array{Parameter<Power>{"mu0", &Power::mu0, Dimension::none, "mu_ss at I -> 0, >= 0"},
                      Parameter<Power>{"s", &Power::s, Dimension::none, "prefactor of I^phi, >= 0"},
                      Parameter<Power>{"phi", &Power::phi, Dimension::none, "exponent, > 0"}};
  }
};

// GDR MiDi (2004) / Jop, Forterre & Pouliquen (2006) mu(I) law:
// mu_ss = mu_1 + (mu_2 - mu_1) / (1 + I0 / I), written as mu_1 + (mu_2 - mu_1) I / (I + I0) so
// that I = 0 gives mu_1 without a division by zero. (Jop et al. call mu_1 "mu_s"; it is renamed
// here so as not to be confused with the slider's static friction.)
struct Midi {
  static constexpr std::string_view name = "midi";
  double mu_1 = 0.38;  // friction at I -> 0 [-]
  double mu_2 = 0.64;  // friction at I -> infinity [-]
  double I0 = 0.279;   // crossover inertial number [-], > 0

  [[nodiscard]] double mu_ss(double I) const { return I > 0.0 ? mu_1 + (mu_2 - mu_1) * I / (I + I0) : mu_1; }
  [[nodiscard]] double dmu_ss_dI(double I) const { return I > 0.0 ? (mu_2 - mu_1) * I0 / ((I + I0) * (I + I0)) : 0.0; }

  static constexpr auto parameters() {
    return std::array{Parameter<Midi>{"mu_1", &Midi::mu_1, Dimension::none, "mu_ss at I -> 0, >= 0"},
                      Parameter<Midi>{"mu_2", &Midi::mu_2, Dimension::none, "mu_ss at I -> infinity, >= mu_1"},
                      Parameter<Midi>{"I0", &Midi::I0, Dimension::none, "crossover inertial number, > 0"}};
  }
};

static_assert(SteadyLaw<Constant> && SteadyLaw<Power> && SteadyLaw<Midi>);

}  // namespace gouge::friction
