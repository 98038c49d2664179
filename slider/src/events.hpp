// SPDX-License-Identifier: MIT
// Internal: the three event functions every numerical backend locates by root finding.
#pragma once

#include <array>

#include "gouge/slider/solve.hpp"

namespace gouge::slider::detail {

// g0 = v      falling through 0: the stop (terminal). At s = 0, v = 0 and v grows as s^2 / (2C) (mu_s -
//             mu_ss(0)): the start is not a crossing because a crossing needs g > 0 before it.
// g1 = v'     falling through 0: a maximum of v (v' = 0 at the start too, rising from there).
// g2 = mu'    rising through 0: a minimum of mu (mu' < 0 at the start of every slip).
inline constexpr int n_events = 3;
inline constexpr std::array<int, n_events> event_direction{-1, -1, +1};

inline std::array<double, n_events> event_values(const System& sys, const double* y, long& rhs_evals) {
  double dy[state_size];
  sys.rhs(sys.ctx, y, dy);
  ++rhs_evals;
  return {y[iv], dy[iv], dy[imu]};
}

// Records a located non-terminal event into the result.
inline void record_event(Result& r, int which, double t, const double* y) {
  if (which == 1 && y[iv] > r.v_max) {
    r.v_max = y[iv];
    r.t_v_max = t;
  }
  if (which == 2 && y[imu] < r.mu_min) {
    r.mu_min = y[imu];
    r.t_mu_min = t;
  }
}

// Fills the stop fields; mu_min also considers the stop (mu falls monotonically for the constant law).
inline void record_stop(Result& r, double t, const double* y) {
  r.stop_time = t;
  r.x_stop = y[ix];
  r.mu_stop = y[imu];
  r.slip = y[ix] - r.x0;
  r.work = y[iw];
  r.energy_released = 0.5 * (r.x0 * r.x0 - y[ix] * y[ix]);
  if (y[imu] < r.mu_min) {
    r.mu_min = y[imu];
    r.t_mu_min = t;
  }
}

inline Result start_result(Method m, const System& sys) {
  Result r;
  r.method = std::string(name(m));
  r.x0 = sys.y0[ix];
  r.mu_min = sys.y0[imu];
  return r;
}

}  // namespace gouge::slider::detail
