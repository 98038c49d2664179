// SPDX-License-Identifier: MIT
// Evolution laws of the transient friction coefficient mu towards mu_ss: the length-free law of Hatano (2009),
// the slip-controlled law and the mixed law that contains both.
#pragma once

#include <array>
#include <cmath>
#include <concepts>
#include <string_view>

#include "gouge/friction/parameters.hpp"

namespace gouge::friction {

// An evolution law relaxes mu towards mu_ss at a rate that may depend on the slip rate v:
//   dmu/dt = rate(mu, mu_ss, v) = -g(|v|) (mu - mu_ss),   g >= 0 the inverse relaxation time.
// The laws hold no state (mu lives in the caller's state vector) and take the slip rate v in the caller's
// units of length / time; only |v| enters (the law is even in v: relaxation does not care about the slip's
// direction). For the Jacobian every law gives the partial derivatives of rate in mu, mu_ss and v; the
// derivative in v of a law that depends on |v| is taken one-sided from v >= 0 at v = 0 (a slip starts and
// ends at v = 0 from above). parameters() lists the fields with their physical dimension, so that a reader
// of scenes or a writer of summaries handles every law alike (parameters.hpp).
template <class E>
concept EvolutionLaw = std::copyable<E> && requires(const E& law, double mu, double mu_ss, double v) {
  { E::name } -> std::convertible_to<std::string_view>;
  { law.rate(mu, mu_ss, v) } -> std::convertible_to<double>;
  { law.drate_dmu(v) } -> std::convertible_to<double>;
  { law.drate_dmu_ss(v) } -> std::convertible_to<double>;
  { law.drate_dv(mu, mu_ss, v) } -> std::convertible_to<double>;
  { law.relaxation_slip(v) } -> std::convertible_to<double>;
};

// Length-free evolution law (Hatano 2009, eq. 8, corrected):
//   dmu/dt = -(mu - mu_ss) / tau,   tau = c (H/d) sqrt(m/(P d)) (eq. 6).
// The paper prints dmu/dt = -tau (mu - mu_ss). That is a typo: tau is a time, so only 1/tau gives a rate,
// and the paper's own solution (eq. 12, mu = (mu_s - mu_d) exp(-t/tau) + mu_d) solves the 1/tau form.
// The relaxation does not depend on v, so the slip over which mu relaxes is D = tau |v| (eq. 3: D_c = tau V2).
// Valid for tau > 0; mu relaxes at rest too (v = 0).
struct LengthFree {
  static constexpr std::string_view name = "length-free";
  double tau = 1.0;  // relaxation time [time units of the caller], > 0

  [[nodiscard]] constexpr double rate(double mu, double mu_ss, double /*v*/) const { return -(mu - mu_ss) / tau; }
  [[nodiscard]] constexpr double drate_dmu(double /*v*/) const { return -1.0 / tau; }
  [[nodiscard]] constexpr double drate_dmu_ss(double /*v*/) const { return 1.0 / tau; }
  [[nodiscard]] constexpr double drate_dv(double /*mu*/, double /*mu_ss*/, double /*v*/) const { return 0.0; }
  // The slip over which mu relaxes by a factor e at slip rate v: tau |v|.
  [[nodiscard]] double relaxation_slip(double v) const { return tau * std::abs(v); }
  // The same law without a slip rate (it does not use one).
  [[nodiscard]] constexpr double rate(double mu, double mu_ss) const { return -(mu - mu_ss) / tau; }
  [[nodiscard]] constexpr double drate_dmu() const { return -1.0 / tau; }
  [[nodiscard]] constexpr double drate_dmu_ss() const { return 1.0 / tau; }

  static constexpr auto parameters() {
    return std::array{Parameter<LengthFree>{"tau", &LengthFree::tau, Dimension::time, "relaxation time, > 0"}};
  }
};

// Slip-controlled evolution law: mu relaxes over a fixed slip D_c, whatever the slip rate,
//   dmu/dt = -(|v| / D_c) (mu - mu_ss).
// The classical picture (Dieterich, Ruina) applied to mu directly; from the DEM, D_c = k H (a fixed fraction
// of the layer thickness). Valid for D_c > 0. At rest (v = 0) mu does not evolve: a layer that does not slip
// keeps its friction. drate_dv at v = 0 is the one-sided derivative from v > 0, -(mu - mu_ss) / D_c.
struct SlipControlled {
  static constexpr std::string_view name = "slip-controlled";
  double D_c = 1.0;  // relaxation slip [length units of the caller], > 0

  [[nodiscard]] double rate(double mu, double mu_ss, double v) const { return -(std::abs(v) / D_c) * (mu - mu_ss); }
  [[nodiscard]] double drate_dmu(double v) const { return -std::abs(v) / D_c; }
  [[nodiscard]] double drate_dmu_ss(double v) const { return std::abs(v) / D_c; }
  [[nodiscard]] double drate_dv(double mu, double mu_ss, double v) const {
    return -(v < 0.0 ? -1.0 : 1.0) * (mu - mu_ss) / D_c;
  }
  [[nodiscard]] double relaxation_slip(double /*v*/) const { return D_c; }

  static constexpr auto parameters() {
    return std::array{Parameter<SlipControlled>{"D_c", &SlipControlled::D_c, Dimension::length, "relaxation slip, > 0"}};
  }
};

// Mixed evolution law: the relaxation slip is a fixed length plus the length-free part,
//   D(v) = D_c + |v| tau,   dmu/dt = -(|v| / (D_c + |v| tau)) (mu - mu_ss).
// It is the length-free law (eq. 8) for D_c = 0 and the slip-controlled law for tau = 0; in between it is
// slip-controlled at slow slip (|v| tau << D_c) and length-free at fast slip. Valid for D_c >= 0, tau >= 0,
// D_c + tau > 0.
// At v = 0 with D_c > 0 mu does not evolve (as for the slip-controlled law). For D_c = 0 the inverse time
// |v| / (|v| tau) is 0/0 at v = 0; it is taken as its limit 1/tau for every v, so that D_c = 0 is exactly the
// length-free law, at rest included (mu relaxes at rest), and the rhs never divides by zero.
struct Mixed {
  static constexpr std::string_view name = "mixed";
  double D_c = 1.0;  // slip part of the relaxation slip [length units of the caller], >= 0
  double tau = 1.0;  // time part: relaxation time at fast slip [time units of the caller], >= 0

  // g(|v|) = |v| / (D_c + |v| tau), and 1/tau for D_c = 0.
  [[nodiscard]] double inverse_time(double v) const {
    const double a = std::abs(v);
    return D_c == 0.0 ? 1.0 / tau : a / (D_c + a * tau);
  }
  // dg/d|v| = D_c / (D_c + |v| tau)^2 (0 for D_c = 0).
  [[nodiscard]] double dinverse_time(double v) const {
    const double den = D_c + std::abs(v) * tau;
    return D_c == 0.0 ? 0.0 : D_c / (den * den);
  }
  [[nodiscard]] double rate(double mu, double mu_ss, double v) const { return -inverse_time(v) * (mu - mu_ss); }
  [[nodiscard]] double drate_dmu(double v) const { return -inverse_time(v); }
  [[nodiscard]] double drate_dmu_ss(double v) const { return inverse_time(v); }
  [[nodiscard]] double drate_dv(double mu, double mu_ss, double v) const {
    return -(v < 0.0 ? -1.0 : 1.0) * dinverse_time(v) * (mu - mu_ss);
  }
  [[nodiscard]] double relaxation_slip(double v) const { return D_c + std::abs(v) * tau; }

  static constexpr auto parameters() {
    return std::array{Parameter<Mixed>{"D_c", &Mixed::D_c, Dimension::length, "slip part of the relaxation slip, >= 0"},
                      Parameter<Mixed>{"tau", &Mixed::tau, Dimension::time, "relaxation time at fast slip, >= 0"}};
  }
};

static_assert(EvolutionLaw<LengthFree> && EvolutionLaw<SlipControlled> && EvolutionLaw<Mixed>);

}  // namespace gouge::friction
