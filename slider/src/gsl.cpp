// SPDX-License-Identifier: MIT
// GSL odeiv2 backend: rk8pd, rkf45 or msbdf stepped one accepted step at a time
// (gsl_odeiv2_evolve_apply); an event is bracketed by a sign change of its function across a step and
// refined by root finding in that step, each trial point re-integrated from the step's start with a
// second driver of the same method and tolerances (GSL's explicit steppers have no dense output).
#include <chrono>
#include <cmath>
#include <memory>
#include <mutex>
#include <string>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include "events.hpp"
#include "gouge/slider/solve.hpp"
#include "roots.hpp"

namespace gouge::slider::detail {

namespace {

using Data = CountedSystem;

int rhs_fn(double /*t*/, const double y[], double dy[], void* p) {
  static_cast<Data*>(p)->rhs(y, dy);
  return GSL_SUCCESS;
}

int jac_fn(double /*t*/, const double y[], double* dfdy, double dfdt[], void* p) {
  static_cast<Data*>(p)->jac(y, dfdy);  // GSL wants row-major dfdy[i * dim + j] = df_i/dy_j, as the System gives
  for (std::size_t i = 0; i < state_size; ++i) dfdt[i] = 0.0;  // autonomous
  return GSL_SUCCESS;
}

const gsl_odeiv2_step_type* step_type(Method m) {
  switch (m) {
    case Method::gsl_rk8pd: return gsl_odeiv2_step_rk8pd;
    case Method::gsl_rkf45: return gsl_odeiv2_step_rkf45;
    default: return gsl_odeiv2_step_msbdf;
  }
}

struct DriverDeleter {
  void operator()(gsl_odeiv2_driver* d) const { gsl_odeiv2_driver_free(d); }
};
using Driver = std::unique_ptr<gsl_odeiv2_driver, DriverDeleter>;

// GSL's default error handler aborts the process; its return codes are checked here instead.
// (Process-wide and idempotent; set once.)
void quiet_gsl() {
  static std::once_flag once;
  std::call_once(once, [] { gsl_set_error_handler_off(); });
}

class Gsl {
 public:
  Gsl(const System& sys, Method m, const Tolerances& tol)
      : method_(name(m)), data_{&sys, tol.jacobian_I_eps, 0, 0}, tol_(tol) {
    quiet_gsl();
    sys_ = gsl_odeiv2_system{rhs_fn, jac_fn, state_size, &data_};
    set_scale(sys);
    main_ = make_driver();
    refiner_ = make_driver();
  }

  // The same drivers for another block: reset (gsl_odeiv2_driver_reset) and the control's absolute tolerance
  // set anew (gsl_odeiv2_control_init). Only a block whose pattern of tolerance scales differs (another kind
  // of block) gets new drivers.
  void reinit(const System& sys) {
    data_ = Data{&sys, tol_.jacobian_I_eps, 0, 0};
    h_ = 1e-6;
    steps_ = 0;
    if (!set_scale(sys)) {
      main_ = make_driver();
      refiner_ = make_driver();
      return;
    }
    for (gsl_odeiv2_driver* d : {main_.get(), refiner_.get()}) {
      if (int s = gsl_odeiv2_control_init(d->c, eps_abs_, tol_.rtol, 1.0, 0.0); s != GSL_SUCCESS)
        fail(0.0, std::string("gsl_odeiv2_control_init: ") + gsl_strerror(s));
      if (int s = gsl_odeiv2_driver_reset(d); s != GSL_SUCCESS)
        fail(0.0, std::string("gsl_odeiv2_driver_reset: ") + gsl_strerror(s));
    }
  }

  // One accepted step from (t, y) towards t1 (never past it).
  void step(double& t, double t1, double* y) {
    if (++steps_ > tol_.max_steps)
      fail(t, "the step budget solver.max_steps = " + std::to_string(tol_.max_steps) + " is used up");
    const int status = gsl_odeiv2_evolve_apply(main_->e, main_->c, main_->s, &sys_, &t, t1, &h_, y);
    if (status != GSL_SUCCESS) fail(t, std::string("gsl_odeiv2_evolve_apply: ") + gsl_strerror(status));
  }

  // State at t1 > t0 integrated from (t0, y0) with the refiner driver.
  State integrate(double t0, const double* y0, double t1) {
    State y;
    for (std::size_t i = 0; i < state_size; ++i) y[i] = y0[i];
    if (int s = gsl_odeiv2_driver_reset_hstart(refiner_.get(), t1 - t0); s != GSL_SUCCESS)
      fail(t0, std::string("gsl_odeiv2_driver_reset_hstart: ") + gsl_strerror(s));
    double t = t0;
    const int status = gsl_odeiv2_driver_apply(refiner_.get(), &t, t1, y.data());
    if (status != GSL_SUCCESS) fail(t, std::string("gsl_odeiv2_driver_apply: ") + gsl_strerror(status));
    return y;
  }

  void fill_counts(Result& r) const {
    r.steps = steps_;
    r.failed_steps = static_cast<long>(main_->e->failed_steps);
    r.rhs_evals = data_.rhs_evals;
    r.jac_evals = data_.jac_evals;
  }
  Data& data() { return data_; }
  [[noreturn]] void fail(double t, const std::string& msg) const { throw SolverFailure(method_, t, msg); }

 private:
  Driver make_driver() {
    // The "y" control (a_y = 1, a_dydt = 0) with the absolute tolerance scaled per component:
    // eps_abs = atol atol_scale[ix] times the pattern atol_scale[i] / atol_scale[ix].
    Driver d(gsl_odeiv2_driver_alloc_scaled_new(&sys_, step_type(method()), 1e-6, eps_abs_, tol_.rtol, 1.0, 0.0,
                                                pattern_.data()));
    if (!d) fail(0.0, "gsl_odeiv2_driver_alloc_scaled_new failed");
    return d;
  }
  [[nodiscard]] Method method() const { return *parse_method(method_); }
  // eps_abs and the pattern of the system's tolerance scales; false if the pattern changed.
  bool set_scale(const System& sys) {
    const double base = sys.atol_scale[ix] > 0.0 ? sys.atol_scale[ix] : 1.0;
    bool same = true;
    for (std::size_t i = 0; i < state_size; ++i) {
      const double p = sys.atol_scale[i] / base;
      same = same && p == pattern_[i];
      pattern_[i] = p;
    }
    eps_abs_ = tol_.atol * base;
    return same;
  }

  std::string method_;
  Data data_;
  Tolerances tol_;
  gsl_odeiv2_system sys_{};
  Driver main_, refiner_;
  State pattern_{};
  double eps_abs_ = 0.0;
  double h_ = 1e-6;  // initial trial step; the control adapts it from the first step on
  long steps_ = 0;
};

Result run_gsl_impl(Gsl& g, const System& sys, Method m, const Tolerances& tol);

}  // namespace

Result run_gsl(const System& sys, Method m, const Tolerances& tol) {
  Gsl g(sys, m, tol);
  return run_gsl_impl(g, sys, m, tol);
}

// GSL drivers kept across solves (the scans of scan.hpp), made at the first solve.
struct GslWorkspace {
  Method method;
  Tolerances tol;
  std::unique_ptr<Gsl> g;
};
GslWorkspace* new_gsl_workspace(Method m, const Tolerances& tol) { return new GslWorkspace{m, tol, nullptr}; }
void delete_workspace(GslWorkspace* w) { delete w; }

Result run_gsl(GslWorkspace& w, const System& sys, Method m, const Tolerances& tol) {
  if (!w.g)
    w.g = std::make_unique<Gsl>(sys, m, tol);
  else
    w.g->reinit(sys);
  return run_gsl_impl(*w.g, sys, m, tol);
}

namespace {

Result run_gsl_impl(Gsl& g, const System& sys, Method m, const Tolerances& tol) {
  const auto t0 = std::chrono::steady_clock::now();
  Result r = start_result(m, sys);
  State y = sys.y0;
  double t = 0.0;
  auto ev = event_values(sys, y.data(), g.data().rhs_evals);
  for (;;) {
    if (t >= tol.max_time) g.fail(t, "the block had not stopped by s = solver.max_time = " + std::to_string(tol.max_time));
    const State y_prev = y;
    const double t_prev = t;
    const auto ev_prev = ev;
    g.step(t, tol.max_time, y.data());
    ev = event_values(sys, y.data(), g.data().rhs_evals);
    auto state_at = [&](double tau) { return tau == t ? y : g.integrate(t_prev, y_prev.data(), tau); };
    const double ts = stop_in_step(sys, t_prev, t, ev_prev, ev, state_at, g.data().rhs_evals, rest_level(r, tol, sys));
    const bool stopped = ts <= t;
    for (int i = 1; i < sys.n_events; ++i) {
      const auto k = static_cast<std::size_t>(i);
      if (!crosses(event_direction[k], ev_prev[k], ev[k])) continue;
      auto f = [&](double tau) { return event_values(sys, state_at(tau).data(), g.data().rhs_evals)[k]; };
      const double te = refine_root(f, t_prev, t, ev_prev[k], ev[k]);
      if (stopped && te > ts) continue;  // after the stop: not part of the slip
      const State ze = state_at(te);
      record_event(r, i, te, sys.physical(sys.ctx, ze.data()).data(), sys.mu(sys.ctx, ze.data()));
    }
    if (stopped) {
      const State ye = state_at(ts);
      record_stop(r, ts, ye.data(), sys.mu(sys.ctx, ye.data()));
    }
    if (stopped) break;
  }
  g.fill_counts(r);
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace

void sample_gsl(const System& sys, Method m, const Tolerances& tol, const std::vector<double>& times, Sink sink) {
  Gsl g(sys, m, tol);
  State y = sys.y0;
  double t = 0.0;
  for (double tout : times) {
    while (t < tout) g.step(t, tout, y.data());  // evolve_apply never steps past tout
    sink.fn(sink.ctx, t, y.data());
  }
}

}  // namespace gouge::slider::detail
