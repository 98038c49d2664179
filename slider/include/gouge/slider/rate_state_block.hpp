// SPDX-License-Identifier: MIT
// The spring-block on a classical rate-and-state law (Dieterich aging or Ruina slip evolution), beside the
// length-free law: same variables (s = Omega t, x, v), same solvers, same Result.
#pragma once

#include <cmath>
#include <cstddef>
#include <concepts>
#include <string>
#include <vector>

#include "gouge/friction/rate_state.hpp"
#include "gouge/slider/errors.hpp"
#include "gouge/slider/solve.hpp"
#include "gouge/slider/spring_block.hpp"

namespace gouge::slider {

// x' = v,  v' = -x - mu(v, theta),  (ln theta)' = theta'(v, theta) / theta,  w' = mu v,
// with the regularized mu = a asinh(v/(2V*) exp((mu* + b ln(V* theta/D_c))/a)) (friction/rate_state.hpp)
// and V in the slider's velocity unit N/(M Omega), D_c in its length unit N/(M Omega^2). The state slot
// imu holds ln theta (theta > 0 by construction; the friction is friction(y)).
//
// Rate-and-state has no true rest: at v = 0 the regularized friction is 0. A slip therefore starts from
// creep at v = v_init with the spring at x = -mu_s and theta0 set so that mu(v_init, theta0) = mu_s (force
// balance, v'(0) = 0), and it stops when v falls back through v_init (the same root finding as the
// length-free stop, on v - v_init). It slips iff the start is above steady state, mu_s > mu_ss(v_init)
// (theta0 > D_c / v_init, so theta falls, mu weakens and the block accelerates), and b > 0.
template <friction::StateEvolution E>
struct RateStateBlock {
  friction::RateStateParams p{0.01, 0.015, 1e-3, 1.0, 0.6};
  double mu_s = 0.7;     // spring force at the start, = mu at the start [-], >= 0
  double v_init = 1e-3;  // creep speed at the start and the stop [N/(M Omega)], > 0
  E evolution{};

  using law_type = E;
  static constexpr std::size_t size = state_size;
  static constexpr int n_events = 3;  // the stop, the v maximum and the mu minimum (through friction_rate)

  void validate() const {
    detail::require(p.a > 0.0 && std::isfinite(p.a), "friction.a", p.a, "> 0 (finite)");
    detail::require(p.b >= 0.0 && std::isfinite(p.b), "friction.b", p.b, ">= 0 (finite)");
    detail::require(p.D_c > 0.0 && std::isfinite(p.D_c), "friction.D_c", p.D_c, "> 0 (finite)");
    detail::require(p.V_star > 0.0 && std::isfinite(p.V_star), "friction.V_star", p.V_star, "> 0 (finite)");
    detail::require(std::isfinite(p.mu_star), "friction.mu_star", p.mu_star, "finite");
    detail::require(mu_s >= 0.0 && std::isfinite(mu_s), "slider.mu_s", mu_s, ">= 0 (finite)");
    detail::require(v_init > 0.0 && std::isfinite(v_init), "slider.v_init", v_init, "> 0 (finite)");
  }

  // ln theta0 from mu(v_init, theta0) = mu_s: psi = a ln((2V*/v) sinh(mu_s/a)), theta = (D_c/V*) e^{(psi-mu*)/b}.
  [[nodiscard]] double ln_theta0() const {
    if (p.b == 0.0) return std::log(p.theta_ss(v_init));
    const double z = mu_s / p.a;
    const double ln_sinh = z > 20.0 ? z - std::log(2.0) : std::log(std::sinh(z));
    const double psi = p.a * (std::log(2.0 * p.V_star / v_init) + ln_sinh);
    return std::log(p.D_c / p.V_star) + (psi - p.mu_star) / p.b;
  }
  [[nodiscard]] double stop_speed() const { return v_init; }  // the stop: v falls through v_init
  // The physical start (x, v, ln theta, w); the offset state (slip, v - v_init, ln theta, w) the solvers
  // integrate (ln theta is O(1) and kept whole); physical(z) maps back.
  [[nodiscard]] State initial() const { return {-mu_s, v_init, ln_theta0(), 0.0}; }
  [[nodiscard]] State ode_start() const { return {0.0, 0.0, ln_theta0(), 0.0}; }
  [[nodiscard]] State physical(const double* z) const { return {-mu_s + z[ix], v_init + z[iv], z[imu], z[iw]}; }
  // Compared in mu with a margin of 1e-12 mu_s, so that a start exactly at steady state (up to the rounding
  // of the inversion for theta0) is no slip rather than an unstable equilibrium held until max_time.
  [[nodiscard]] bool slips() const { return p.b > 0.0 && mu_s > p.mu(v_init, p.theta_ss(v_init)) + 1e-12 * std::abs(mu_s); }

  [[nodiscard]] double friction(const double* z) const { return p.mu(v_init + z[iv], std::exp(z[imu])); }
  // dmu/ds along the solution, given the state and its rhs dy: with z = v/(2V*) e^{psi/a}, mu = a asinh z,
  // dz/dv = z/v and dz/d(ln theta) = z b/a, so dmu/ds = tanh(mu/a) (a v'/v + b (ln theta)') (v != 0), and
  // (a/(2V*)) e^{psi/a} v' at v = 0. Used to locate the minimum of mu during a slip (Result::mu_min).
  [[nodiscard]] double friction_rate(const double* z, const double* dz) const {
    const double v = v_init + z[iv];
    if (v == 0.0) return p.a / (2.0 * p.V_star) * std::exp(p.psi(std::exp(z[imu])) / p.a) * dz[iv];
    const double mu = p.mu(v, std::exp(z[imu]));
    return std::tanh(mu / p.a) * (p.a * dz[iv] / v + p.b * dz[imu]);
  }
  // Steady state at the current speed (regularized; 0 at v <= 0 where the regularized law is 0).
  [[nodiscard]] double mu_ss(const double* z) const {
    const double v = v_init + z[iv];
    return v > 0.0 ? p.mu(v, p.theta_ss(v)) : 0.0;
  }

  // v' = -x - mu = (mu_s - mu) - u, since x = -mu_s + u.
  void rhs(const double* z, double* dz) const {
    const double v = v_init + z[iv], th = std::exp(z[imu]);
    const double mu = p.mu(v, th);
    dz[ix] = v;
    dz[iv] = (mu_s - mu) - z[ix];
    dz[imu] = evolution.rate(std::abs(v), th, p) / th;  // the laws take the slip rate |V|
    dz[iw] = mu * v;
  }

  // Central differences of rhs (a 4 x 4 system: 8 rhs calls); the Jacobian only steers Newton.
  void jacobian(const double* z, double* J, double /*I_eps*/) const {
    double yp[state_size], ym[state_size], fp[state_size], fm[state_size];
    for (std::size_t j = 0; j < size; ++j) {
      for (std::size_t i = 0; i < size; ++i) yp[i] = ym[i] = z[i];
      const double h = 1e-7 * (std::abs(z[j]) + (j == iv ? v_init : 1e-3));
      yp[j] += h;
      ym[j] -= h;
      rhs(yp, fp);
      rhs(ym, fm);
      for (std::size_t i = 0; i < size; ++i) J[i * size + j] = (fp[i] - fm[i]) / (2.0 * h);
    }
  }
};

// One slip of the rate-and-state block from creep at v_init until v falls back through v_init. The closed
// form does not exist (solver.method = "analytic" throws InvalidParameter).
template <friction::StateEvolution E>
Result solve(const RateStateBlock<E>& block, Method method, const Tolerances& tol) {
  block.validate();
  tol.validate();
  if (method == Method::analytic)
    throw InvalidParameter("solver.method", "\"analytic\"",
                           "a numerical method for rate-and-state (the closed form of eqs. 11-12 is for a constant mu_d)");
  if (!block.slips()) {
    Result r = detail::no_slip_result(method, block.initial(), block.mu_s);
    r.mu_stop = r.mu_min = block.mu_s;
    return r;
  }
  const detail::System sys = detail::make_system(block);
  Result r = detail::is_cvode(method) ? detail::run_cvode(sys, method, tol) : detail::run_gsl(sys, method, tol);
  detail::check_resolved(r, tol, sys.atol_scale[iv]);
  return r;
}

// As above, then hands the observer `samples` (>= 2) points uniform in s from the start to the stop (the
// stop's v is v_init by definition), integrated in a second pass of the same method and tolerances.
template <friction::StateEvolution E, class Observer>
requires std::invocable<Observer&, const Sample&> Result solve(const RateStateBlock<E>& block, Method method,
                                                               const Tolerances& tol, Observer&& observer,
                                                               std::size_t samples) {
  if (samples < 2) throw InvalidParameter("output.samples", std::to_string(samples), ">= 2");
  const Result r = solve(block, method, tol);
  const State z0 = block.ode_start();
  const State y0 = block.physical(z0.data());
  observer(Sample{0.0, y0[ix], y0[iv], block.friction(z0.data()), block.mu_ss(z0.data()), 0.0});
  if (r.status != Status::stopped) return r;
  std::vector<double> times;
  for (std::size_t k = 1; k + 1 < samples; ++k)
    times.push_back(r.stop_time * static_cast<double>(k) / static_cast<double>(samples - 1));
  sample_at(block, method, tol, times, observer);
  observer(Sample{r.stop_time, r.x_stop, block.v_init, r.mu_stop, block.p.mu_ss(block.v_init), r.work});
  return r;
}

}  // namespace gouge::slider
