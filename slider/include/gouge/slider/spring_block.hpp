// SPDX-License-Identifier: MIT
// The dimensionless spring-block on the length-free evolution law (Hatano 2009 eq. 14): size, rhs, Jacobian.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>

#include "gouge/friction/steady.hpp"
#include "gouge/slider/errors.hpp"

namespace gouge::slider {

namespace detail {
inline std::string show(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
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

// State indices. The frictional work w = int mu v ds rides along as a fourth component so that the
// energy balance (x(0)^2 - x(s)^2 - v(s)^2)/2 = w(s) can be checked to the solver's tolerance.
enum Index : std::size_t { ix = 0, iv = 1, imu = 2, iw = 3 };
inline constexpr std::size_t state_size = 4;
using State = std::array<double, state_size>;

// Hatano 2009 eq. 14 in s = Omega t (eq. 9 with its 1/tau typo corrected, see docs/slider.md):
//   x' = v,   v' = -x - mu,   mu' = -(mu - mu_ss(I)) / C,   w' = mu v,   I = kappa v,
//   x(0) = -mu_s, v(0) = 0, mu(0) = mu_s, w(0) = 0.
// x is the spring extension in units of N / (M Omega^2), so the spring force balances mu_s N at rest.
// For v <= 0 (only ever visited in a trial step at the very end of a slip) the law's rest extension
// mu_ss(I <= 0) = mu_ss(0) applies (friction/steady.hpp): the rhs is defined everywhere and the state
// is never clipped.
template <friction::SteadyLaw Law>
struct SpringBlock {
  double C = 1.0;      // Omega tau, ratio of the relaxation time to the spring's time constant [-], > 0
  double mu_s = 0.6;   // static friction, the initial mu [-], >= 0
  double kappa = 1.0;  // I = kappa v, kappa = sqrt(N m / d) / (M Omega) [-], > 0
  Law law{};

  using law_type = Law;
  static constexpr std::size_t size = state_size;

  void validate() const {
    detail::require(C > 0.0 && std::isfinite(C), "slider.C", C, "> 0 (finite)");
    detail::require(mu_s >= 0.0 && std::isfinite(mu_s), "slider.mu_s", mu_s, ">= 0 (finite)");
    detail::require(kappa > 0.0 && std::isfinite(kappa), "friction.kappa", kappa, "> 0 (finite)");
    static_assert(requires(const Law& l) { validate_law(l); },
                  "gouge::slider::SpringBlock<Law>: no validate_law(const Law&) found; declare one in Law's namespace "
                  "(it checks the law's parameters before every solve; see examples/api/new_law.cpp)");
    validate_law(law);
  }

  [[nodiscard]] State initial() const { return {-mu_s, 0.0, mu_s, 0.0}; }

  // The block starts only if the spring force exceeds the friction it meets at rest:
  // x'''(0) = (mu_s - mu_ss(0)) / C must be > 0 (x''(0) = 0 by construction).
  [[nodiscard]] bool slips() const { return mu_s > law.mu_ss(0.0); }

  [[nodiscard]] double mu_ss(const double* y) const { return law.mu_ss(kappa * y[iv]); }

  void rhs(const double* y, double* dy) const {
    dy[ix] = y[iv];
    dy[iv] = -y[ix] - y[imu];
    dy[imu] = -(y[imu] - law.mu_ss(kappa * y[iv])) / C;
    dy[iw] = y[imu] * y[iv];
  }

  // Row-major size x size Jacobian d(rhs)/dy. For 0 < I < I_eps the slope dmu_ss/dI is taken at
  // I_eps: I^phi with phi < 1 has an infinite slope at I = 0, where every slip starts and ends, and
  // an unbounded entry would wreck the Newton matrix. The Jacobian only steers Newton's iteration;
  // the rhs (hence the solution) is exact. I_eps = 0 gives the exact slope. See docs/slider.md.
  void jacobian(const double* y, double* J, double I_eps) const {
    const double I = kappa * y[iv];
    const double slope = (I > 0.0 && I < I_eps) ? law.dmu_ss_dI(I_eps) : law.dmu_ss_dI(I);
    for (std::size_t k = 0; k < size * size; ++k) J[k] = 0.0;
    J[ix * size + iv] = 1.0;
    J[iv * size + ix] = -1.0;
    J[iv * size + imu] = -1.0;
    J[imu * size + iv] = kappa * slope / C;
    J[imu * size + imu] = -1.0 / C;
    J[iw * size + iv] = y[imu];
    J[iw * size + imu] = y[iv];
  }
};

// The driven block of stick-slip cycles (Nasuno et al. 1998): the spring's far end moves at the load-point
// velocity v0 > 0, so the extension obeys x' = v - v0 while the block slips (v is the block's velocity);
// everything else is the SpringBlock's. One slip runs from the static threshold (x = -mu_s, v = 0,
// mu = mu_s) to the stop v = 0; the stick between slips is handled by the caller (x falls at rate v0
// until -x reaches mu_s again). With v0 = 0 it is the SpringBlock.
template <friction::SteadyLaw Law>
struct DrivenBlock {
  SpringBlock<Law> block{};
  double v0 = 0.0;  // load-point velocity in the slider's unit N / (M Omega) [-], >= 0

  using law_type = Law;
  static constexpr std::size_t size = state_size;

  void validate() const {
    block.validate();
    detail::require(v0 >= 0.0 && std::isfinite(v0), "slider.v0", v0, ">= 0 (finite)");
  }
  [[nodiscard]] State initial() const { return block.initial(); }
  [[nodiscard]] bool slips() const { return block.slips(); }
  [[nodiscard]] double mu_ss(const double* y) const { return block.mu_ss(y); }
  void rhs(const double* y, double* dy) const {
    block.rhs(y, dy);
    dy[ix] -= v0;
  }
  void jacobian(const double* y, double* J, double I_eps) const { block.jacobian(y, J, I_eps); }
};

}  // namespace gouge::slider
