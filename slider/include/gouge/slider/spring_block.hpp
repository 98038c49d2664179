// SPDX-License-Identifier: MIT
// The dimensionless spring-block (Hatano 2009 eqs. 8-10) on any steady law and any evolution law: size, rhs, Jacobian.
#pragma once

#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <string>

#include "gouge/friction/evolution.hpp"
#include "gouge/friction/steady.hpp"
#include "gouge/slider/errors.hpp"

namespace gouge::slider {

namespace detail {
// The shortest decimal that reads back to the same double (0.3, not 0.29999999999999999).
inline std::string show(double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}
inline void require(bool ok, const char* field, double value, const char* allowed) {
  if (!ok) throw InvalidParameter(field, show(value), allowed);
}
}  // namespace detail

// Parameter checks of the steady laws, with the law's field names. (A NaN fails every check.)
inline void validate_law(const friction::Constant& l) {
  detail::require(l.mu_d >= 0.0 && std::isfinite(l.mu_d), "friction.mu_d", l.mu_d, ">= 0");
}
inline void validate_law(const friction::Power& l) {
  detail::require(l.mu0 >= 0.0 && std::isfinite(l.mu0), "friction.mu0", l.mu0, ">= 0");
  detail::require(l.s >= 0.0 && std::isfinite(l.s), "friction.s", l.s, ">= 0");
  detail::require(l.phi > 0.0 && std::isfinite(l.phi), "friction.phi", l.phi, "> 0");
}
inline void validate_law(const friction::Midi& l) {
  detail::require(l.mu_1 >= 0.0 && std::isfinite(l.mu_1), "friction.mu_1", l.mu_1, ">= 0");
  detail::require(l.mu_2 >= l.mu_1 && std::isfinite(l.mu_2), "friction.mu_2", l.mu_2, ">= friction.mu_1");
  detail::require(l.I0 > 0.0 && std::isfinite(l.I0), "friction.I0", l.I0, "> 0");
}

// Parameter checks of the evolution laws in the slider's units: tau as C = Omega tau (slider.C), D_c in
// N / (M Omega^2) (friction.D_c).
inline void validate_law(const friction::LengthFree& l) {
  detail::require(l.tau > 0.0 && std::isfinite(l.tau), "slider.C", l.tau, "> 0 (finite)");
}
inline void validate_law(const friction::SlipControlled& l) {
  detail::require(l.D_c > 0.0 && std::isfinite(l.D_c), "friction.D_c", l.D_c, "> 0 (finite)");
}
inline void validate_law(const friction::Mixed& l) {
  detail::require(l.D_c >= 0.0 && std::isfinite(l.D_c), "friction.D_c", l.D_c, ">= 0 (finite)");
  detail::require(l.tau >= 0.0 && std::isfinite(l.tau), "slider.C", l.tau, ">= 0 (finite)");
  detail::require(l.D_c + l.tau > 0.0, "slider.C", l.tau, "> 0 when friction.D_c = 0 (D_c and C cannot both be 0)");
}

// State indices. The frictional work w = int mu v ds rides along as a fourth component so that the
// energy balance (x(0)^2 + v(0)^2 - x(s)^2 - v(s)^2)/2 = w(s) can be checked to the solver's tolerance.
//
// Two forms of the state. The physical state y = (x, v, mu, w) is what a Sample and a Result report. The
// solvers integrate the offset state z = y - y0 from the start y0 = initial(): the slip u = x - x0, the speed
// change v - v_init, the friction drop mu - mu_s (for rate-and-state: ln theta itself) and w. The
// tolerances then act on the slip, not on the spring coordinate x ~ -mu_s: a slip of 1e-8 (C = 1e8) is
// resolved to rtol, and v' = -x - mu, a difference of two numbers near mu_s, is written -u - (mu - mu_s),
// which does not cancel. rhs, jacobian, mu_ss and friction take z; physical(z) gives y.
enum Index : std::size_t { ix = 0, iv = 1, imu = 2, iw = 3 };
inline constexpr std::size_t state_size = 4;
using State = std::array<double, state_size>;

namespace detail {
template <class L>
concept Validated = requires(const L& l) {
  validate_law(l);
};
}  // namespace detail

// Hatano 2009 eqs. 9-10 in s = Omega t with the evolution law (eq. 8 for the length-free law, with its 1/tau
// typo corrected, see docs/slider.md):
//   x' = v,   v' = -x - mu,   mu' = rate(mu, mu_ss(I), v),   w' = mu v,   I = kappa v,
//   x(0) = -mu_s, v(0) = v_init, mu(0) = mu_s, w(0) = 0.
// x is the spring extension in units of N / (M Omega^2), so the spring force balances mu_s N at rest, and v
// is in N / (M Omega). The evolution law is given in these units: LengthFree{C} (tau = C / Omega), and a
// relaxation slip D_c [m] enters as D_c M Omega^2 / N (friction/granular.hpp, docs/slider.md).
// For v <= 0 (only ever visited in a trial step at the very end of a slip) the steady law's rest extension
// mu_ss(I <= 0) = mu_ss(0) applies (friction/steady.hpp) and the evolution law takes |v|: the rhs is defined
// everywhere and the state is never clipped.
//
// The start: a law that relaxes at rest (length-free; mixed with D_c = 0) leaves the rest state x = -mu_s,
// v = 0 by itself, through mu' < 0. A law that does not evolve at rest (slip-controlled; mixed with D_c > 0)
// has that state as an equilibrium, so such a block starts from a small speed v_init > 0 (validate() says
// so); the slip ends when v falls through 0. Aggregate order: SpringBlock<Law>{C, mu_s, kappa, law} for the
// length-free law (C initialises LengthFree::tau), SpringBlock<Law, Evo>{evo, mu_s, kappa, law, v_init}.
template <friction::SteadyLaw Law, friction::EvolutionLaw Evo = friction::LengthFree>
struct SpringBlock {
  Evo evolution{};     // in the slider's units (tau as C = Omega tau, D_c in N / (M Omega^2))
  double mu_s = 0.6;   // static friction, the initial mu [-], >= 0
  double kappa = 1.0;  // I = kappa v, kappa = sqrt(N m / d) / (M Omega) [-], > 0
  Law law{};
  double v_init = 0.0;  // speed at the start [N / (M Omega)], >= 0; > 0 for a law that does not evolve at rest

  using law_type = Law;
  using evolution_type = Evo;
  static constexpr std::size_t size = state_size;

  // Whether mu evolves at rest (v = 0): then the block can start from rest.
  [[nodiscard]] bool evolves_at_rest() const { return evolution.drate_dmu(0.0) != 0.0; }

  // The parameters alone (no start condition): shared with the driven block, which starts by its drive.
  void validate_parameters() const {
    detail::require(mu_s >= 0.0 && std::isfinite(mu_s), "slider.mu_s", mu_s, ">= 0 (finite)");
    detail::require(kappa > 0.0 && std::isfinite(kappa), "friction.kappa", kappa, "> 0 (finite)");
    detail::require(v_init >= 0.0 && std::isfinite(v_init), "slider.v_init", v_init, ">= 0 (finite)");
    static_assert(detail::Validated<Law>,
                  "gouge::slider::SpringBlock<Law>: no validate_law(const Law&) found; declare one in Law's namespace "
                  "(it checks the law's parameters before every solve; see examples/api/new_law.cpp)");
    static_assert(detail::Validated<Evo>,
                  "gouge::slider::SpringBlock<Law, Evo>: no validate_law(const Evo&) found for the evolution law");
    validate_law(evolution);
    validate_law(law);
  }

  void validate() const {
    validate_parameters();
    if (v_init == 0.0 && !evolves_at_rest())
      throw InvalidParameter("slider.v_init", "0",
                             "> 0 with friction.evolution = \"" + std::string(Evo::name) +
                                 "\": mu does not evolve at rest, so x = -mu_s, v = 0 is an equilibrium and the "
                                 "block needs a start speed");
  }

  // The physical start (x, v, mu, w) and the offset state the solvers start from (zero).
  [[nodiscard]] State initial() const { return {-mu_s, v_init, mu_s, 0.0}; }
  [[nodiscard]] State ode_start() const { return {0.0, 0.0, 0.0, 0.0}; }
  [[nodiscard]] State physical(const double* z) const { return {-mu_s + z[ix], v_init + z[iv], mu_s + z[imu], z[iw]}; }
  [[nodiscard]] double friction(const double* z) const { return mu_s + z[imu]; }

  // The block slips if the spring force exceeds the steady friction at the start speed, mu_s > mu_ss(kappa
  // v_init), and it can leave the start: from rest only if mu evolves there (mu'(0) < 0, so v'' > 0).
  [[nodiscard]] bool slips() const { return mu_s > law.mu_ss(kappa * v_init) && (v_init > 0.0 || evolves_at_rest()); }

  [[nodiscard]] double mu_ss(const double* z) const { return law.mu_ss(kappa * (v_init + z[iv])); }

  // In the offset state: x + mu = (x0 + u) + (mu_s + m) = u + m, since x0 = -mu_s.
  void rhs(const double* z, double* dz) const {
    const double v = v_init + z[iv], mu = mu_s + z[imu];
    dz[ix] = v;
    dz[iv] = -z[ix] - z[imu];
    dz[imu] = evolution.rate(mu, law.mu_ss(kappa * v), v);
    dz[iw] = mu * v;
  }

  // Row-major size x size Jacobian d(rhs)/dy. For 0 < I < I_eps the slope dmu_ss/dI is taken at
  // I_eps: I^phi with phi < 1 has an infinite slope at I = 0, where every slip starts and ends, and
  // an unbounded entry would wreck the Newton matrix. The Jacobian only steers Newton's iteration;
  // the rhs (hence the solution) is exact. I_eps = 0 gives the exact slope. See docs/slider.md.
  void jacobian(const double* z, double* J, double I_eps) const {
    const double v = v_init + z[iv], mu = mu_s + z[imu], I = kappa * v;
    const double slope = (I > 0.0 && I < I_eps) ? law.dmu_ss_dI(I_eps) : law.dmu_ss_dI(I);
    const double mss = law.mu_ss(I);
    for (std::size_t k = 0; k < size * size; ++k) J[k] = 0.0;
    J[ix * size + iv] = 1.0;
    J[iv * size + ix] = -1.0;
    J[iv * size + imu] = -1.0;
    J[imu * size + iv] = evolution.drate_dmu_ss(v) * kappa * slope + evolution.drate_dv(mu, mss, v);
    J[imu * size + imu] = evolution.drate_dmu(v);
    J[iw * size + iv] = mu;
    J[iw * size + imu] = v;
  }
};

// The driven block of stick-slip cycles (Nasuno et al. 1998): the spring's far end moves at the load-point
// velocity v0 > 0, so the extension obeys x' = v - v0 while the block slips (v is the block's velocity);
// everything else is the SpringBlock's. One slip runs from the static threshold (x = -mu_s, v = v_init,
// mu = mu_s) to the stop v = 0; the stick between slips is handled by the caller (x falls at rate v0
// until -x reaches mu_s again). The drive starts a slip from rest for every evolution law (v''(0) = v0 > 0),
// so v_init may be 0 whenever v0 > 0. With v0 = 0 it is the SpringBlock.
template <friction::SteadyLaw Law, friction::EvolutionLaw Evo = friction::LengthFree>
struct DrivenBlock {
  SpringBlock<Law, Evo> block{};
  double v0 = 0.0;  // load-point velocity in the slider's unit N / (M Omega) [-], >= 0

  using law_type = Law;
  using evolution_type = Evo;
  static constexpr std::size_t size = state_size;

  void validate() const {
    detail::require(v0 >= 0.0 && std::isfinite(v0), "slider.v0", v0, ">= 0 (finite)");
    if (v0 > 0.0)
      block.validate_parameters();
    else
      block.validate();
  }
  [[nodiscard]] State initial() const { return block.initial(); }
  [[nodiscard]] State ode_start() const { return block.ode_start(); }
  [[nodiscard]] State physical(const double* z) const { return block.physical(z); }
  [[nodiscard]] double friction(const double* z) const { return block.friction(z); }
  [[nodiscard]] bool slips() const {
    return v0 > 0.0 ? block.mu_s > block.law.mu_ss(block.kappa * block.v_init) : block.slips();
  }
  [[nodiscard]] double mu_ss(const double* z) const { return block.mu_ss(z); }
  void rhs(const double* z, double* dz) const {
    block.rhs(z, dz);
    dz[ix] -= v0;
  }
  void jacobian(const double* z, double* J, double I_eps) const { block.jacobian(z, J, I_eps); }
};

}  // namespace gouge::slider
