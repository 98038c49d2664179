// SPDX-License-Identifier: MIT
// One entry point for every method: solve(block, method, tolerances[, observer, samples]) -> Result.
//
// What it solves: one slip of a spring-block (Hatano 2009 eqs. 10-14, spring_block.hpp; the driven block of
// stick-slip cycles; the rate-and-state block, rate_state_block.hpp) from the static threshold until the
// block stops, by the closed form (eqs. 11-12, constant mu_d only) or a numerical method (CVODE BDF/Adams,
// GSL rk8pd/rkf45/msbdf). Every quantity is dimensionless: time s = Omega t, spring extension x in units of
// N / (M Omega^2), block velocity v = dx/ds in N / (M Omega) (for the driven block v is the block's velocity
// and x' = v - v0). Signs: slip is positive, x(0) = -mu_s < 0 (the spring pulls forward with force mu_s N),
// the slip starts with v rising from 0 and the stop is the first fall of v through 0 (through v_init for
// rate-and-state), located by root finding; Result::slip = x_stop - x0 >= 0 (plus v0 stop_time for the
// driven block: the block's displacement).
//
// The backends live in slider/src (one .cpp each); nothing of SUNDIALS or GSL appears here. The detail
// namespace below is internal: the templates need its declarations, but they are not part of the API.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <memory>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "gouge/friction/steady.hpp"
#include "gouge/slider/errors.hpp"
#include "gouge/slider/spring_block.hpp"

namespace gouge::slider {

enum class Method { analytic, cvode_bdf, cvode_adams, gsl_rk8pd, gsl_rkf45, gsl_msbdf };

inline constexpr std::array<Method, 6> all_methods{Method::analytic,  Method::cvode_bdf, Method::cvode_adams,
                                                   Method::gsl_rk8pd, Method::gsl_rkf45, Method::gsl_msbdf};

// The name used on the command line and in summaries ("cvode-bdf", ...).
[[nodiscard]] std::string_view name(Method m);
// The method of that name, or nullopt.
[[nodiscard]] std::optional<Method> parse_method(std::string_view text);
// The block the closed form solves (eqs. 11-12): constant mu_d on the length-free law.
using ClosedFormBlock = SpringBlock<friction::Constant, friction::LengthFree>;
// Whether a method can integrate a law: the closed form exists only for the constant steady law on the
// length-free evolution law (eqs. 11-12), started from rest.
template <friction::SteadyLaw Law, friction::EvolutionLaw Evo = friction::LengthFree>
[[nodiscard]] constexpr bool supports(Method m) {
  return m != Method::analytic || (std::same_as<Law, friction::Constant> && std::same_as<Evo, friction::LengthFree>);
}

// Tolerances and limits of the numerical methods. They act on the slip: every backend integrates the offset
// state z = y - y0 (the slip x - x0, v, mu - mu_s, w; spring_block.hpp) with the error weight
//   rtol |z_i| + atol min(1, S)   (CVODE's vector tolerances, GSL's scaled control: the same weight),
// where S estimates the slip from the start: the smaller of 2 (mu_s - mu_ss) and 2 pi |mu'(0)|, which for the
// constant law is its slip 2 (mu_s - mu_d) min(1, pi/C) at both ends of C, so that a slip of 1e-8 (C = 1e8) is
// solved to rtol like a slip of 0.3, and slips of order 1 and larger keep atol as an absolute tolerance.
// (ln theta of rate-and-state, O(1) by construction, keeps atol itself.)
struct Tolerances {
  double rtol = 1e-8;            // relative tolerance [-], > 0
  double atol = 1e-12;           // absolute tolerance [-], > 0, in units of min(1, the slip scale S) (above)
  long max_steps = 1'000'000;    // accepted steps allowed in one solve, >= 1
  double max_time = 1e3;         // give up if the block has not stopped by s = max_time, > 0
  double jacobian_I_eps = 1e-6;  // the Jacobian's slope dmu_ss/dI is taken at max(I, I_eps) for I > 0, >= 0
  void validate() const;
};

// One point of the trajectory handed to an observer.
struct Sample {
  double t, x, v, mu, mu_ss, w;
};

enum class Status {
  stopped,  // slipped and stopped again: the normal outcome
  no_slip   // mu_s <= mu_ss(0): the spring cannot overcome the friction at rest; nothing moves
};

struct Result {
  Status status = Status::stopped;
  std::string method;
  double x0 = 0;         // x(0) = -mu_s
  double stop_time = 0;  // s at the first return of v to 0 after the start (root of v)
  double x_stop = 0, mu_stop = 0;
  double slip = 0;                    // x(stop) - x(0)
  double v_max = 0, t_v_max = 0;      // at the root of v' = -x - mu (event, refined; not the sample grid)
  double mu_min = 0, t_mu_min = 0;    // min of mu at the roots of mu' and at the stop
  double work = 0;                    // frictional work int mu v ds (state w at the stop)
  double energy_released = 0;         // (x0^2 - x_stop^2) / 2; equals work exactly
  long steps = 0, failed_steps = 0;   // accepted steps and rejected attempts (error test or convergence)
  long rhs_evals = 0, jac_evals = 0;  // every rhs call (incl. event functions and refinement), Jacobian calls
  long newton_iters = 0;              // CVODE's nonlinear (Newton) iterations; 0 for GSL, which does not count them
  double wall_seconds = 0;            // of the solve proper (not of the sampling pass)
};

namespace detail {

// The block as the backends see it: function pointers and a context. The thunks are instantiated
// per law at compile time, so a rhs call is one indirect call into fully inlined law code.
struct System {
  const void* ctx;
  void (*rhs)(const void* ctx, const double* y, double* dy);
  void (*jac)(const void* ctx, const double* y, double* J, double I_eps);
  State y0;  // the offset state at the start (spring_block.hpp): what the backends integrate from
  // The physical state (x, v, mu or ln theta, w) of an offset state.
  State (*physical)(const void* ctx, const double* z);
  // The friction coefficient of a state: mu_s + z[imu] for the length-free blocks, mu(v, theta) for rate-and-state.
  double (*mu)(const void* ctx, const double* y);
  // Its rate dmu/ds given the state and its rhs there: dy[imu], or the chain rule for rate-and-state.
  double (*mu_rate)(const void* ctx, const double* y, const double* dy);
  // The stop is v falling through v_stop (0, or the creep speed of a rate-and-state block): the event
  // function is z[iv] + v_offset with v_offset = v_init - v_stop (exactly 0 for both kinds of start).
  double v_offset;
  // The absolute tolerance of component i is atol atol_scale[i] (Tolerances, above).
  State atol_scale;
  // 3 events (stop, v maximum, mu minimum), or 2 for the constant law, whose mu falls monotonically to
  // mu_d and whose mu' = -(mu - mu_d)/C can be exactly 0 in floating point once mu has reached mu_d
  // (for small C), which CVODE rightly rejects as a root "at and very near" t.
  int n_events;
};

template <class Block>
double mu_of(const Block& b, const double* z) {
  return b.friction(z);
}

template <class Block>
double mu_rate_of(const Block& b, const double* y, const double* dy) {
  if constexpr (requires { b.friction_rate(y, dy); })
    return b.friction_rate(y, dy);
  else
    return dy[imu];
}

// min(1, S) with S the slip scale of Tolerances, from the drive at the start and the initial friction rate.
template <class Block>
double slip_scale(const Block& b) {
  const State z0 = b.ode_start();
  double dz[state_size];
  b.rhs(z0.data(), dz);
  const double S = std::min(2.0 * std::abs(b.friction(z0.data()) - b.mu_ss(z0.data())),
                            2.0 * std::numbers::pi * std::abs(mu_rate_of(b, z0.data(), dz)));
  return S > 0.0 && S < 1.0 ? S : 1.0;
}

template <class Block>
System make_system(const Block& b) {
  int events = std::same_as<typename Block::law_type, friction::Constant> ? 2 : 3;
  if constexpr (requires { Block::n_events; }) events = Block::n_events;
  double v_stop = 0.0;
  if constexpr (requires { b.stop_speed(); }) v_stop = b.stop_speed();
  System sys{
      &b,
      [](const void* c, const double* y, double* dy) { static_cast<const Block*>(c)->rhs(y, dy); },
      [](const void* c, const double* y, double* J, double e) { static_cast<const Block*>(c)->jacobian(y, J, e); },
      b.ode_start(),
      [](const void* c, const double* z) { return static_cast<const Block*>(c)->physical(z); },
      [](const void* c, const double* y) { return mu_of(*static_cast<const Block*>(c), y); },
      [](const void* c, const double* y, const double* dy) { return mu_rate_of(*static_cast<const Block*>(c), y, dy); },
      b.initial()[iv] - v_stop,
      {},
      events};
  const double S = slip_scale(b);
  sys.atol_scale = {S, S, S, S};
  if constexpr (requires { b.stop_speed(); }) sys.atol_scale[imu] = 1.0;  // ln theta: whole, O(1)
  return sys;
}

// Receives (t, y) at each requested output time.
struct Sink {
  void* ctx = nullptr;
  void (*fn)(void* ctx, double t, const double* y) = nullptr;
};

// Solve proper: events, no output.
Result run_cvode(const System& sys, Method m, const Tolerances& tol);
Result run_gsl(const System& sys, Method m, const Tolerances& tol);
// A backend's integrator kept across solves of one method and tolerances (slider/src/common.cpp): CVODE
// reinitialised with CVodeReInit, GSL's drivers reset. No allocation per solve.
class Workspace;
struct WorkspaceDeleter {
  void operator()(Workspace* w) const;
};
using WorkspacePtr = std::unique_ptr<Workspace, WorkspaceDeleter>;
WorkspacePtr make_workspace(Method m, const Tolerances& tol);
// run_cvode or run_gsl, on the workspace's integrator if one is given (its method and tolerances).
Result run_numerical(const System& sys, Method m, const Tolerances& tol, Workspace* w);
Result run_analytic(const ClosedFormBlock& b);
// Sampling pass: the state at each of times (increasing, all before the stop found by the solve).
void sample_cvode(const System& sys, Method m, const Tolerances& tol, const std::vector<double>& times, Sink sink);
void sample_gsl(const System& sys, Method m, const Tolerances& tol, const std::vector<double>& times, Sink sink);
State analytic_state(const ClosedFormBlock& b, double s);   // the physical state (x, v, mu, w)
State analytic_offset(const ClosedFormBlock& b, double s);  // the offset state (x - x0, v, mu - mu_s, w)

[[nodiscard]] bool is_cvode(Method m);
Result no_slip_result(Method m, const State& y0, double mu_ss0);

// A slip whose velocity is below the tolerances' error unit is not resolved: every number of it would be
// noise. The solvers integrate the offset state (the slip, not x ~ -mu_s), whose error weight is
// rtol |z| + atol min(1, S), so v_max below 10 atol min(1, S) is refused with what to tighten.
inline std::string show3(double v) {
  std::ostringstream os;
  os.precision(3);
  os << v;
  return os.str();
}
// Refuses the closed form for a block it does not solve: another steady or evolution law, or a start speed.
template <friction::SteadyLaw Law, friction::EvolutionLaw Evo>
void check_method(const SpringBlock<Law, Evo>& block, Method method) {
  if (method != Method::analytic) return;
  if (!supports<Law, Evo>(method))
    throw InvalidParameter("solver.method", "\"analytic\"",
                           "with friction.law = \"constant\" and friction.evolution = \"length-free\" only (the "
                           "closed form, eqs. 11-12, needs a constant mu_d relaxing at rate 1/C)");
  if (block.v_init != 0.0)
    throw InvalidParameter("solver.method", "\"analytic\"",
                           "with slider.v_init = 0 only (the closed form, eqs. 11-12, starts from rest)");
}

inline constexpr double min_resolution = 10.0;  // v_max must exceed 10 atol min(1, S)
inline void check_resolved(const Result& r, const Tolerances& tol, double scale) {
  const double unit = tol.atol * scale;
  if (r.status == Status::stopped && !(r.v_max >= min_resolution * unit))
    throw SolverFailure(r.method, r.stop_time,
                        "the slip is not resolved by the tolerances: v_max = " + show3(r.v_max) +
                            " is below 10 solver.atol min(1, S) = " + show3(min_resolution * unit) +
                            " (S = " + show3(scale) + ", the slip scale); lower solver.atol (below about " +
                            show3(r.v_max / (10.0 * min_resolution * scale)) + ")");
}

}  // namespace detail

namespace detail {
// The solve of a SpringBlock, on a workspace's integrator (a scan) or a fresh one (w = nullptr).
template <friction::SteadyLaw Law, friction::EvolutionLaw Evo>
Result solve_block(const SpringBlock<Law, Evo>& block, Method method, const Tolerances& tol, Workspace* w) {
  block.validate();
  tol.validate();
  check_method(block, method);
  if (!block.slips()) return no_slip_result(method, block.initial(), block.law.mu_ss(0.0));
  if constexpr (std::same_as<SpringBlock<Law, Evo>, ClosedFormBlock>) {
    if (method == Method::analytic) return run_analytic(block);
  }
  const System sys = make_system(block);
  Result r = run_numerical(sys, method, tol, w);
  check_resolved(r, tol, sys.atol_scale[iv]);
  return r;
}
}  // namespace detail

// Integrates the block from the start until it stops. Throws InvalidParameter (bad block, bad
// tolerances, or a method that cannot do the law) and SolverFailure.
template <friction::SteadyLaw Law, friction::EvolutionLaw Evo>
Result solve(const SpringBlock<Law, Evo>& block, Method method, const Tolerances& tol) {
  return detail::solve_block(block, method, tol, nullptr);
}

// As above, then hands the observer `samples` (>= 2) points on the uniform grid s_k = k stop / (samples - 1),
// the last being the stop itself (the solve's refined stop state). The grid is integrated in a second
// pass of the same method and tolerances, through dense output (CVODE) or by stepping to the grid
// times (GSL); the Result's counts are of the first pass. Observer: callable with (const Sample&).
template <friction::SteadyLaw Law, friction::EvolutionLaw Evo, class Observer>
requires std::invocable<Observer&, const Sample&> Result solve(const SpringBlock<Law, Evo>& block, Method method,
                                                               const Tolerances& tol, Observer&& observer,
                                                               std::size_t samples) {
  if (samples < 2) throw InvalidParameter("output.samples", std::to_string(samples), ">= 2");
  Result r = solve(block, method, tol);
  auto emit = [&](double t, const double* z) {
    const State y = block.physical(z);
    observer(Sample{t, y[ix], y[iv], y[imu], block.mu_ss(z), y[iw]});
  };
  const State y0 = block.ode_start();
  if (r.status == Status::no_slip) {
    emit(0.0, y0.data());
    return r;
  }
  std::vector<double> times;
  for (std::size_t k = 1; k + 1 < samples; ++k)
    times.push_back(r.stop_time * static_cast<double>(k) / static_cast<double>(samples - 1));
  emit(0.0, y0.data());
  auto sink_fn = [](void* c, double t, const double* y) { (*static_cast<decltype(emit)*>(c))(t, y); };
  const detail::Sink sink{&emit, sink_fn};
  bool done = false;
  if constexpr (std::same_as<SpringBlock<Law, Evo>, ClosedFormBlock>) {
    if (method == Method::analytic) {
      for (double t : times) {
        const State z = detail::analytic_offset(block, t);
        emit(t, z.data());
      }
      done = true;
    }
  }
  if (!done) {
    const detail::System sys = detail::make_system(block);
    if (detail::is_cvode(method))
      detail::sample_cvode(sys, method, tol, times, sink);
    else
      detail::sample_gsl(sys, method, tol, times, sink);
  }
  // The stop itself, v = 0 by definition (the solve's refined stop state).
  observer(Sample{r.stop_time, r.x_stop, 0.0, r.mu_stop, block.law.mu_ss(0.0), r.work});
  return r;
}

// One slip of the driven block (stick-slip cycles) from the static threshold to the stop. The closed
// form is not offered (solver.method = "analytic" throws InvalidParameter). Result::slip is the
// block's displacement, (x_stop - x0) + v0 stop_time; x0, x_stop are spring extensions.
template <friction::SteadyLaw Law, friction::EvolutionLaw Evo>
Result solve(const DrivenBlock<Law, Evo>& driven, Method method, const Tolerances& tol) {
  driven.validate();
  tol.validate();
  if (method == Method::analytic)
    throw InvalidParameter("solver.method", "\"analytic\"",
                           "a numerical method for driven cycles (the closed form of eqs. 11-12 has v0 = 0)");
  if (!driven.slips()) return detail::no_slip_result(method, driven.initial(), driven.block.law.mu_ss(0.0));
  const detail::System sys = detail::make_system(driven);
  Result r = detail::is_cvode(method) ? detail::run_cvode(sys, method, tol) : detail::run_gsl(sys, method, tol);
  detail::check_resolved(r, tol, sys.atol_scale[iv]);
  r.slip += driven.v0 * r.stop_time;
  return r;
}

// The state at each of `times` (increasing, >= 0), integrated from the start by `method` without stop
// detection: the ODE is continued past the stop if a time lies beyond it (the rest extension of the law
// keeps it defined). For error measurements on a grid common to every method (gouge bench slider) and for
// the trajectory of driven cycles. Block: SpringBlock or DrivenBlock; the analytic method (SpringBlock
// of the constant law only) evaluates the closed form. Observer: callable with (const Sample&).
template <class Block, class Observer>
requires std::invocable<Observer&, const Sample&>
void sample_at(const Block& block, Method method, const Tolerances& tol, const std::vector<double>& times,
               Observer&& observer) {
  block.validate();
  tol.validate();
  constexpr bool closed_form = std::same_as<Block, ClosedFormBlock>;
  if (method == Method::analytic && !closed_form)
    throw InvalidParameter("solver.method", "\"analytic\"",
                           "with friction.law = \"constant\", friction.evolution = \"length-free\" and v0 = 0 only "
                           "(the closed form, eqs. 11-12)");
  if constexpr (closed_form) detail::check_method(block, method);
  auto emit = [&](double t, const double* z) {
    const State y = block.physical(z);
    observer(Sample{t, y[ix], y[iv], detail::mu_of(block, z), block.mu_ss(z), y[iw]});
  };
  std::vector<double> inner;
  const State y0 = block.ode_start();
  for (double t : times) {
    if (t <= 0.0 || !block.slips())
      emit(t, y0.data());
    else
      inner.push_back(t);
  }
  if (inner.empty()) return;
  if constexpr (closed_form) {
    if (method == Method::analytic) {
      for (double t : inner) {
        const State z = detail::analytic_offset(block, t);
        emit(t, z.data());
      }
      return;
    }
  }
  auto sink_fn = [](void* c, double t, const double* y) { (*static_cast<decltype(emit)*>(c))(t, y); };
  const detail::Sink sink{&emit, sink_fn};
  const detail::System sys = detail::make_system(block);
  if (detail::is_cvode(method))
    detail::sample_cvode(sys, method, tol, inner, sink);
  else
    detail::sample_gsl(sys, method, tol, inner, sink);
}

}  // namespace gouge::slider
