// SPDX-License-Identifier: MIT
// Driven stick-slip cycles (Nasuno et al. 1998) of the DrivenBlock: slip, stick, reload, slip again.
#pragma once

#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

#include "gouge/slider/errors.hpp"
#include "gouge/slider/solve.hpp"
#include "gouge/slider/spring_block.hpp"

namespace gouge::slider {

struct SlipEvent {
  double t_start, t_end, slip, duration, v_max, stress_drop, mu_min;  // s = Omega t; lengths in N/(M Omega^2)
};

struct CyclesResult {
  std::vector<SlipEvent> events;
  bool no_slip = false;  // mu_s <= mu_ss(kappa v_init): the block never starts
  // The trajectory (samples_per_event points per slip and the stop), each with whether it slips.
  std::vector<Sample> trajectory;
  std::vector<bool> slipping;
};

// n_events slips of the driven block. Each runs from the static threshold (x = -mu_s, v = v_init, mu = mu_s)
// under the evolution law until v = 0 (root finding); the block then sticks while the load point reloads
// the spring, x' = -v0, until -x = mu_s again (at rest the friction is reactive: mu = -x <= mu_s), and the
// next slip starts at s = t_stop + (x_stop + mu_s) / v0. Throws SolverFailure when v0 is too fast for
// stick-slip (the spring force at the stop is not below mu_s, or the overshoot pushes the block backwards)
// and InvalidParameter for bad parameters (n_events >= 1).
template <friction::SteadyLaw Law, friction::EvolutionLaw Evo>
CyclesResult run_cycles(const DrivenBlock<Law, Evo>& d, long n_events, Method method, const Tolerances& tol,
                        std::size_t samples_per_event) {
  detail::require(n_events >= 1, "slider.events", static_cast<double>(n_events), ">= 1");
  CyclesResult out;
  const double mu_s = d.block.mu_s;
  double t0 = 0.0;
  const std::string m(name(method));
  for (long k = 0; k < n_events; ++k) {
    const Result r = solve(d, method, tol);
    if (r.status == Status::no_slip) {
      out.no_slip = true;
      return out;
    }
    if (r.x_stop <= -mu_s)
      throw SolverFailure(m, t0 + r.stop_time,
                          "slider.v0 = " + detail::show(d.v0) +
                              " is too fast for stick-slip: at the stop the spring force " + detail::show(-r.x_stop) +
                              " is not below mu_s = " + detail::show(mu_s) + ", so the block would re-slip at once");
    if (r.x_stop >= mu_s)
      throw SolverFailure(m, t0 + r.stop_time,
                          "slider.v0 = " + detail::show(d.v0) +
                              " is too fast for stick-slip: the overshoot leaves the "
                              "spring pushing back with " +
                              detail::show(r.x_stop) + " >= mu_s = " + detail::show(mu_s) +
                              ", so the block would slip backwards (not modelled); lower slider.v0");
    out.events.push_back({t0, t0 + r.stop_time, r.slip, r.stop_time, r.v_max, r.x_stop + mu_s, r.mu_min});
    if (samples_per_event >= 2) {
      std::vector<double> times;
      for (std::size_t j = 0; j + 1 < samples_per_event; ++j)
        times.push_back(r.stop_time * static_cast<double>(j) / static_cast<double>(samples_per_event - 1));
      sample_at(d, method, tol, times, [&](const Sample& s) {
        Sample a = s;
        a.t += t0;
        out.trajectory.push_back(a);
        out.slipping.push_back(true);
      });
      out.trajectory.push_back(Sample{t0 + r.stop_time, r.x_stop, 0.0, -r.x_stop, d.block.law.mu_ss(0.0), r.work});
      out.slipping.push_back(false);
    }
    t0 += r.stop_time + (r.x_stop + mu_s) / d.v0;
  }
  return out;
}

}  // namespace gouge::slider
