// SPDX-License-Identifier: MIT
// The friction lab's quasi-static spring-slider: no inertia, the spring force is the friction at all times,
//   dmu/dt = k (V_lp(t) - v),   v from the friction law at the current mu and state,
// driven by a load-point velocity history V_lp(t) (velocity steps, slide-hold-slide).
//
// Two kinds of law. Rate-and-state (one or two state variables, Dieterich aging or Ruina slip each, the
// logarithmic form as rsfmodel writes it or the regularized one, friction/rate_state.hpp):
//   mu = psi + a ln(v/V*) (or a asinh(v/(2V*) e^{psi/a})),  psi = mu* + sum_i b_i ln(V* theta_i / D_c,i),
//   dtheta_i/dt = the law's rate(v, theta_i)   (integrated as ln theta_i),
// and the length-free law of Hatano 2009 (eq. 8): mu itself relaxes, dmu/dt = -(mu - mu_ss(kappa v))/tau,
// so the balance k (V_lp - v) = -(mu - mu_ss(kappa v))/tau fixes v (the left side falls and the right side
// rises with v: one root, found by bracketing). Units are the caller's: time t, length (D_c, slip), k in
// friction per length, tau in time, kappa in 1/velocity (I = kappa v).
//
// The start is steady sliding at v_init: theta_i = D_c,i / v_init and mu = mu_ss(v_init) (rsfmodel's start
// with v_init = V*). The history is integrated piece by piece between its break points (each a restart of
// the integrator: CVodeReInit, gsl_odeiv2_driver_reset), so no step straddles a jump of V_lp.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <variant>
#include <vector>

#include "gouge/friction/rate_state.hpp"
#include "gouge/friction/any_law.hpp"
#include "gouge/slider/solve.hpp"

namespace gouge::slider {

// V_lp(t). steps: V[i] from t[i] until t[i+1] (and V.back() after t.back()); table: linear between the points
// (t[i], V[i]), constant before the first and after the last. t strictly increasing, t[0] = 0 for steps.
struct LoadPoint {
  enum class Kind { steps, table };
  Kind kind = Kind::steps;
  std::vector<double> t{0.0};  // [time]
  std::vector<double> V{1.0};  // [length / time], >= 0

  void validate() const;
  [[nodiscard]] double velocity(double time) const;
  // The load point's displacement int_0^time V_lp dt (exact for both kinds).
  [[nodiscard]] double displacement(double time) const;
  // The times inside (0, t_end) where V_lp or its slope jumps: the integrator restarts there.
  [[nodiscard]] std::vector<double> break_points(double t_end) const;
};

// Velocity steps: V[i] from t[i] on. slide_hold_slide(V, slide, holds): slide for `slide`, hold (V_lp = 0) for
// each of holds with a slide of `slide` after each, the classical laboratory test.
[[nodiscard]] LoadPoint velocity_steps(std::vector<double> t, std::vector<double> V);
[[nodiscard]] LoadPoint slide_hold_slide(double V, double slide, const std::vector<double>& holds);

// One state variable theta (a time) of rate-and-state friction: its law, b and D_c.
struct StateVariable {
  friction::AnyStateEvolution law = friction::Aging{};
  double b = 0.01;    // evolution effect [-], >= 0
  double D_c = 10.0;  // characteristic slip [length], > 0
};

struct RateStateLaw {
  friction::RateStateForm form = friction::RateStateForm::logarithmic;
  double a = 0.005;                                    // direct effect [-], > 0
  double mu_star = 0.6;                                // mu at steady sliding at V* [-]
  double V_star = 1.0;                                 // reference velocity [length / time], > 0
  std::vector<StateVariable> states{StateVariable{}};  // one or two
};

struct LengthFreeLaw {
  friction::AnySteady steady = friction::Constant{0.6};  // mu_ss(I)
  double tau = 1.0;                                      // relaxation time [time], > 0
  double kappa = 1.0;                                    // I = kappa v [time / length], > 0
};

using QuasiStaticLaw = std::variant<RateStateLaw, LengthFreeLaw>;

struct QuasiStatic {
  QuasiStaticLaw law = RateStateLaw{};
  double k = 1e-3;      // spring stiffness over the normal load [1 / length], > 0
  double v_init = 1.0;  // steady sliding at the start [length / time], > 0
  LoadPoint load;

  void validate() const;
  // The state vector's size: mu, ln theta per state variable (rate-and-state), the slip.
  [[nodiscard]] std::size_t size() const;
};

// One output time.
struct QuasiStaticSample {
  double t = 0, V_lp = 0, load_point = 0;  // time, load-point velocity and displacement
  double mu = 0, v = 0, slip = 0;          // friction, slider velocity, slider displacement since t = 0
  std::array<double, 2> theta{0.0, 0.0};   // the state variables (0 where absent: length-free, one state)
};

struct QuasiStaticResult {
  std::string method;
  std::vector<QuasiStaticSample> samples;
  long steps = 0, failed_steps = 0, rhs_evals = 0, jac_evals = 0;
  int restarts = 0;  // integrator restarts at the history's break points
  double wall_seconds = 0;
};

// The state at each of `times` (increasing, >= 0). Methods: the CVODE and GSL ones (no closed form:
// "analytic" throws InvalidParameter); tol.rtol and tol.atol act on (mu, ln theta, slip) as they are,
// tol.max_steps bounds the accepted steps of the whole history, tol.max_time and tol.jacobian_I_eps are
// not used (the times given are the span). Throws InvalidParameter (the field, value, allowed) and
// SolverFailure (the time reached and the backend's message, or a length-free balance with no root).
[[nodiscard]] QuasiStaticResult solve(const QuasiStatic& problem, const std::vector<double>& times, Method method,
                                      const Tolerances& tol);

// Uniform output times 0, dt, 2 dt, ... up to t_end (t_end included when it is a multiple of dt, to 1e-9 dt).
[[nodiscard]] std::vector<double> uniform_times(double t_end, double dt);

}  // namespace gouge::slider
