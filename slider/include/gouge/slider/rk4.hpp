// SPDX-License-Identifier: MIT
// The naive baseline: classical fixed-step Runge-Kutta 4, the integrator users write themselves.
// Header-only; for the work-precision report (bench/slider) and the velocity steps, not for production runs.
#pragma once

#include <chrono>
#include <cmath>
#include <string>
#include <type_traits>
#include <vector>

#include "gouge/slider/errors.hpp"
#include "gouge/slider/solve.hpp"

namespace gouge::slider {

// One classical RK4 step of y' = f(y) from y over h. Y is a double or a std::array of doubles; f maps a Y to
// its rate. The one RK4 of gouge: the spring-block baseline below and the imposed velocity steps of
// `gouge slider velocity-step` both step with it.
template <class Y, class F>
[[nodiscard]] Y rk4_step(F&& f, const Y& y, double h) {
  auto axpy = [](const Y& a, double c, const Y& b) {
    if constexpr (std::is_floating_point_v<Y>) {
      return a + c * b;
    } else {
      Y out{};
      for (std::size_t i = 0; i < out.size(); ++i) out[i] = a[i] + c * b[i];
      return out;
    }
  };
  const Y k1 = f(y);
  const Y k2 = f(axpy(y, 0.5 * h, k1));
  const Y k3 = f(axpy(y, 0.5 * h, k2));
  const Y k4 = f(axpy(y, h, k3));
  if constexpr (std::is_floating_point_v<Y>) {
    return y + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  } else {
    Y out{};
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = y[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    return out;
  }
}

namespace detail {

template <class Block>
State rk4_step(const Block& b, const State& y, double h, long& rhs_evals) {
  rhs_evals += 4;
  return slider::rk4_step(
      [&](const State& z) {
        State dz{};
        b.rhs(z.data(), dz.data());
        return dz;
      },
      y, h);
}

// |state| beyond this (or a NaN/inf) means the step is above RK4's stability limit.
inline bool rk4_diverged(const State& y, double mu_s) {
  for (double v : y)
    if (!std::isfinite(v) || std::abs(v) > 1e6 * (1.0 + mu_s)) return true;
  return false;
}

}  // namespace detail

inline constexpr const char* rk4_name = "rk4-fixed";

// Fixed step h (> 0) from the start until v falls through 0; the stop inside the last step is the root of
// v(rk4_step(y_prev, h')) over h' in (0, h] (regula falsi, Illinois). v_max and mu_min are the extremes
// over the step ends (no event location: the naive code). Fails (SolverFailure, method "rk4-fixed") when
// the state diverges (h above the stability limit, about 2.8 C for the stiff mu equation), when
// tol.max_steps or tol.max_time is exceeded. tol.rtol and tol.atol are not used.
template <class Block>
Result solve_rk4(const Block& b, double h, const Tolerances& tol) {
  b.validate();
  tol.validate();
  detail::require(h > 0.0 && std::isfinite(h), "rk4.h", h, "> 0 (finite)");
  const auto t0 = std::chrono::steady_clock::now();
  Result r;
  r.method = rk4_name;
  State y = b.ode_start();  // the offset state (spring_block.hpp)
  const State start = b.initial();
  const double mu_s = -start[ix];
  r.x0 = start[ix];
  r.v_max = start[iv];
  r.mu_min = b.friction(y.data());
  if (!b.slips()) {
    r.status = Status::no_slip;
    r.x_stop = start[ix];
    r.mu_stop = r.mu_min;
    return r;
  }
  double t = 0.0;
  auto vel = [&](const State& z) { return b.physical(z.data())[iv]; };  // the physical speed
  for (;;) {
    if (r.steps >= tol.max_steps)
      throw SolverFailure(rk4_name, t,
                          "the step budget solver.max_steps = " + std::to_string(tol.max_steps) + " is used up");
    if (t >= tol.max_time)
      throw SolverFailure(rk4_name, t, "the block had not stopped by s = solver.max_time = " + std::to_string(tol.max_time));
    const State yp = y;
    y = detail::rk4_step(b, yp, h, r.rhs_evals);
    ++r.steps;
    if (detail::rk4_diverged(y, mu_s))
      throw SolverFailure(rk4_name, t + h,
                          "diverged (non-finite or |y| > 1e6 (1 + mu_s)): the fixed step h = " + detail::show3(h) +
                              " is above RK4's stability limit (about 2.8 C for the mu equation)");
    if (vel(yp) > 0.0 && vel(y) <= 0.0) {
      // Regula falsi (Illinois) on g(h') = v after one step of size h'.
      double a = 0.0, c = h, fa = vel(yp), fc = vel(y);
      int side = 0;
      State ys = y;
      for (int it = 0; it < 100 && c - a > 4e-16 * (t + h); ++it) {
        double m = (a * fc - c * fa) / (fc - fa);
        if (!(m > a && m < c)) m = 0.5 * (a + c);
        const State ym = detail::rk4_step(b, yp, m, r.rhs_evals);
        const double fm = vel(ym);
        ys = ym;
        if (fm == 0.0) {
          a = c = m;
          break;
        }
        if (fm > 0.0) {
          a = m;
          fa = fm;
          if (side == +1) fc *= 0.5;
          side = +1;
        } else {
          c = m;
          fc = fm;
          if (side == -1) fa *= 0.5;
          side = -1;
        }
      }
      const double hs = 0.5 * (a + c);
      ys = detail::rk4_step(b, yp, hs, r.rhs_evals);
      r.stop_time = t + hs;
      r.x_stop = r.x0 + ys[ix];
      r.mu_stop = b.friction(ys.data());
      r.slip = ys[ix];
      r.work = ys[iw];
      r.energy_released = -ys[ix] * (r.x0 + 0.5 * ys[ix]);
      if (r.mu_stop < r.mu_min) {
        r.mu_min = r.mu_stop;
        r.t_mu_min = r.stop_time;
      }
      break;
    }
    t += h;
    const State p = b.physical(y.data());
    if (p[iv] > r.v_max) {
      r.v_max = p[iv];
      r.t_v_max = t;
    }
    if (b.friction(y.data()) < r.mu_min) {
      r.mu_min = b.friction(y.data());
      r.t_mu_min = t;
    }
  }
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

// The RK4 state at each of `times` (increasing, >= 0): fixed steps h, each grid time reached by a partial
// step from the last node (the node sequence is that of solve_rk4). Observer: callable with (const Sample&).
template <class Block, class Observer>
void sample_rk4(const Block& b, double h, const std::vector<double>& times, Observer&& observer) {
  State y = b.ode_start();
  double t = 0.0;
  long n = 0;
  const double mu_s = -b.initial()[ix];
  for (double tout : times) {
    while (t + h <= tout) {
      y = detail::rk4_step(b, y, h, n);
      t += h;
      if (detail::rk4_diverged(y, mu_s)) throw SolverFailure(rk4_name, t, "diverged while sampling");
    }
    const State zs = tout > t ? detail::rk4_step(b, y, tout - t, n) : y;
    const State ys = b.physical(zs.data());
    observer(Sample{tout, ys[ix], ys[iv], b.friction(zs.data()), b.mu_ss(zs.data()), ys[iw]});
  }
}

}  // namespace gouge::slider
