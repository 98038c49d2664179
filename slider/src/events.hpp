// SPDX-License-Identifier: MIT
// Internal: the three event functions every numerical backend locates by root finding.
#pragma once

#include <array>

#include "gouge/slider/solve.hpp"

namespace gouge::slider::detail {

// g0 = v      falling through 0: the stop (terminal). At s = 0, v = 0 and v grows as s^2 / (2C) (mu_s -
//             mu_ss(0)): the start is not a crossing because a crossing needs g > 0 before it.
// g1 = v'     falling through 0: a maximum of v (v' = 0 at the start too, rising from there).
// g2 = mu'    rising through 0: a minimum of mu (mu' < 0 at the start of every slip); mu' is dy[imu] for the
//             length-free blocks and the chain rule through (v, ln theta) for rate-and-state.
inline constexpr int n_events = 3;

// The block's System with the count of its evaluations: what each backend hands its C callbacks.
struct CountedSystem {
  const System* sys = nullptr;
  double I_eps = 0.0;  // Tolerances::jacobian_I_eps
  long rhs_evals = 0;
  long jac_evals = 0;
  void rhs(const double* y, double* dy) {
    sys->rhs(sys->ctx, y, dy);
    ++rhs_evals;
  }
  void jac(const double* y, double* J) {  // row-major J[i * state_size + j] = df_i/dy_j
    sys->jac(sys->ctx, y, J, I_eps);
    ++jac_evals;
  }
};
inline constexpr std::array<int, n_events> event_direction{-1, -1, +1};

inline std::array<double, n_events> event_values(const System& sys, const double* y, long& rhs_evals) {
  double dy[state_size];
  sys.rhs(sys.ctx, y, dy);
  ++rhs_evals;
  return {y[iv] + sys.v_offset, dy[iv], sys.mu_rate(sys.ctx, y, dy)};
}

// A crossing in the event's direction between two step ends. "Before" must be strictly on the far side,
// so the start (v = v' = 0 exactly) and a run of exact zeros count once, not again.
inline bool crosses(int dir, double before, double after) {
  return dir < 0 ? (before > 0.0 && after <= 0.0) : (before < 0.0 && after >= 0.0);
}

// The stop inside one step [t0, t1], or a value > t1 if there is none. Besides a plain fall of v
// through 0 between the step ends, it catches a dip of v below 0 between two positive ends (which a
// long step can hide when C is large and v only grazes 0): a minimum of v (v' rising through 0) is
// located, and if v <= 0 there the stop is refined between t0 and that minimum. A minimum at which v is
// within the solution's accuracy of 0 (v <= rest, rest_level below) is the stop itself: the block has come
// to rest as far as the tolerances can tell. That is how a slip ends whose stop is a near double root of v
// (large C: v dips below 0 by (pi/C)^2 v_max, far below any tolerance). state_at(tau) gives the state
// inside the step; e0, e1 are the event values at the ends.
template <class StateAt>
double stop_in_step(const System& sys, double t0, double t1, const std::array<double, n_events>& e0,
                    const std::array<double, n_events>& e1, StateAt&& state_at, long& rhs_evals, double rest) {
  auto v_at = [&](double tau) { return state_at(tau)[iv] + sys.v_offset; };
  if (crosses(-1, e0[0], e1[0])) return refine_root(v_at, t0, t1, e0[0], e1[0]);
  if (e0[0] > 0.0 && e1[0] > 0.0 && e0[1] < 0.0 && e1[1] >= 0.0) {
    auto a_at = [&](double tau) { return event_values(sys, state_at(tau).data(), rhs_evals)[1]; };
    const double tm = refine_root(a_at, t0, t1, e0[1], e1[1]);
    const double vm = v_at(tm);
    if (vm <= 0.0) return refine_root(v_at, t0, tm, e0[0], vm);
    if (vm <= rest) return tm;
  }
  return t1 + 1.0 + std::abs(t1);
}

// Records a located non-terminal event into the result; y is the physical state.
inline void record_event(Result& r, int which, double t, const double* y, double mu) {
  if (which == 1 && y[iv] > r.v_max) {
    r.v_max = y[iv];
    r.t_v_max = t;
  }
  if (which == 2 && mu < r.mu_min) {
    r.mu_min = mu;
    r.t_mu_min = t;
  }
}

// Fills the stop fields from the offset state z (its slip z[ix] is taken whole, not as x_stop - x0);
// mu_min also considers the stop (mu falls monotonically for the constant law).
inline void record_stop(Result& r, double t, const double* z, double mu) {
  r.stop_time = t;
  r.x_stop = r.x0 + z[ix];
  r.mu_stop = mu;
  r.slip = z[ix];
  r.work = z[iw];
  r.energy_released = -z[ix] * (r.x0 + 0.5 * z[ix]);  // (x0^2 - x_stop^2) / 2 without the cancellation
  if (mu < r.mu_min) {
    r.mu_min = mu;
    r.t_mu_min = t;
  }
}

// The accuracy of v over a slip: 1000 error units rtol v_max + atol min(1, S) (Tolerances; the global
// error bound the tests hold every method to, tests/slider/helpers.hpp). A minimum of v below it is a stop.
// (At C = 1e8 the exact minimum is -1e-15 v_max and BDF's at rtol = 1e-8 is +1.5e-7 v_max.)
inline constexpr double rest_units = 1000.0;
inline double rest_level(const Result& r, const Tolerances& tol, const System& sys) {
  return rest_units * (tol.rtol * r.v_max + tol.atol * sys.atol_scale[iv]);
}

inline Result start_result(Method m, const System& sys) {
  Result r;
  r.method = std::string(name(m));
  const State y0 = sys.physical(sys.ctx, sys.y0.data());
  r.x0 = y0[ix];
  r.v_max = y0[iv];  // the start speed v_init: the largest speed of a block that only decelerates
  r.mu_min = sys.mu(sys.ctx, sys.y0.data());
  return r;
}

}  // namespace gouge::slider::detail
