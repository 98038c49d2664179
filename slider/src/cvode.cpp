// SPDX-License-Identifier: MIT
// CVODE backend (SUNDIALS 6): BDF or Adams, Newton with a dense direct solver and the analytic
// Jacobian. The stop is located by CVODE's root finding (CVodeRootInit on g = v, falling); the extrema
// (v' = 0, mu' = 0) by bracketing a sign change across a step and refining on CVODE's own interpolant
// (CVodeGetDky). They are not handed to CVODE's root finder because v' = -(x + mu) is a difference of
// two O(mu_s) numbers: for large C it is exactly 0 in floating point over an interval wider than
// CVODE's "very near" test, which CVODE then rejects (CV_CLOSE_ROOTS) although nothing is wrong.
#include <chrono>
#include <cmath>
#include <memory>
#include <string>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "events.hpp"
#include "sundials_handles.hpp"
#include "gouge/slider/solve.hpp"
#include "roots.hpp"

namespace gouge::slider::detail {

namespace {

struct UserData : CountedSystem {
  std::string last_message;  // from CVODE's error handler
};

int rhs_fn(realtype /*t*/, N_Vector y, N_Vector dy, void* user) {
  static_cast<UserData*>(user)->rhs(N_VGetArrayPointer(y), N_VGetArrayPointer(dy));
  return 0;
}

// g = v, the stop. v is a state component, so it has no cancellation.
int root_fn(realtype /*t*/, N_Vector y, realtype* g, void* user) {
  g[0] = N_VGetArrayPointer(y)[iv] + static_cast<UserData*>(user)->sys->v_offset;
  return 0;
}

int jac_fn(realtype /*t*/, N_Vector y, N_Vector /*fy*/, SUNMatrix J, void* user, N_Vector, N_Vector, N_Vector) {
  auto* u = static_cast<UserData*>(user);
  double j[state_size * state_size];
  u->jac(N_VGetArrayPointer(y), j);
  for (std::size_t r = 0; r < state_size; ++r)
    for (std::size_t c = 0; c < state_size; ++c)
      SM_ELEMENT_D(J, static_cast<sunindextype>(r), static_cast<sunindextype>(c)) = j[r * state_size + c];
  return 0;
}

void error_handler(int /*code*/, const char* module, const char* function, char* msg, void* user) {
  auto* u = static_cast<UserData*>(user);
  u->last_message = std::string(module) + "/" + function + ": " + msg;
}

// A CVODE integrator set up for the block; every return code checked.
class Cvode {
 public:
  Cvode(const System& sys, Method m, const Tolerances& tol, bool roots)
      : method_(name(m)), data_{{&sys, tol.jacobian_I_eps, 0, 0}, {}} {
    SUNContext ctx = nullptr;
    if (SUNContext_Create(nullptr, &ctx) != 0) fail(0.0, "SUNContext_Create failed");
    ctx_.reset(ctx);
    y_.reset(N_VNew_Serial(static_cast<sunindextype>(state_size), ctx));
    if (!y_) fail(0.0, "N_VNew_Serial failed");
    for (std::size_t i = 0; i < state_size; ++i) N_VGetArrayPointer(y_.get())[i] = sys.y0[i];
    mem_.reset(CVodeCreate(m == Method::cvode_bdf ? CV_BDF : CV_ADAMS, ctx));
    if (!mem_) fail(0.0, "CVodeCreate failed");
    void* mem = mem_.get();
    check(CVodeSetErrHandlerFn(mem, error_handler, &data_), "CVodeSetErrHandlerFn");
    check(CVodeInit(mem, rhs_fn, 0.0, y_.get()), "CVodeInit");
    check(CVodeSetUserData(mem, &data_), "CVodeSetUserData");
    atol_.reset(N_VNew_Serial(static_cast<sunindextype>(state_size), ctx));
    if (!atol_) fail(0.0, "N_VNew_Serial failed");
    for (std::size_t i = 0; i < state_size; ++i) N_VGetArrayPointer(atol_.get())[i] = tol.atol * sys.atol_scale[i];
    check(CVodeSVtolerances(mem, tol.rtol, atol_.get()), "CVodeSVtolerances");
    A_.reset(SUNDenseMatrix(static_cast<sunindextype>(state_size), static_cast<sunindextype>(state_size), ctx));
    if (!A_) fail(0.0, "SUNDenseMatrix failed");
    LS_.reset(SUNLinSol_Dense(y_.get(), A_.get(), ctx));
    if (!LS_) fail(0.0, "SUNLinSol_Dense failed");
    check(CVodeSetLinearSolver(mem, LS_.get(), A_.get()), "CVodeSetLinearSolver");
    check(CVodeSetJacFn(mem, jac_fn), "CVodeSetJacFn");
    check(CVodeSetStopTime(mem, tol.max_time), "CVodeSetStopTime");
    if (roots) {
      check(CVodeRootInit(mem, 1, root_fn), "CVodeRootInit");
      int dir[1] = {event_direction[0]};
      check(CVodeSetRootDirection(mem, dir), "CVodeSetRootDirection");
      // v is exactly 0 at the start; CVODE deactivates it until it moves off 0, as wanted.
      check(CVodeSetNoInactiveRootWarn(mem), "CVodeSetNoInactiveRootWarn");
    }
    max_steps_ = tol.max_steps;
    rtol_ = tol.rtol;
    atol_value_ = tol.atol;
    max_time_ = tol.max_time;
  }

  // The same integrator for another block of the same size: CVodeReInit keeps every allocation (the
  // vectors, the dense matrix and solver, the root arrays); the tolerances are copied into CVODE's own vector.
  void reinit(const System& sys) {
    data_.sys = &sys;
    data_.rhs_evals = data_.jac_evals = 0;
    data_.last_message.clear();
    for (std::size_t i = 0; i < state_size; ++i) {
      N_VGetArrayPointer(y_.get())[i] = sys.y0[i];
      N_VGetArrayPointer(atol_.get())[i] = atol_value_ * sys.atol_scale[i];
    }
    void* mem = mem_.get();
    check(CVodeReInit(mem, 0.0, y_.get()), "CVodeReInit");
    check(CVodeSVtolerances(mem, rtol_, atol_.get()), "CVodeSVtolerances");
    check(CVodeSetStopTime(mem, max_time_), "CVodeSetStopTime");
  }

  // Advances towards tout (one step if one_step); returns CVODE's flag (CV_SUCCESS, CV_ROOT_RETURN or
  // CV_TSTOP_RETURN).
  int advance(double tout, double& t, bool one_step = false) {
    const long remaining = max_steps_ - steps();
    if (remaining <= 0) fail(time(), "the step budget solver.max_steps = " + std::to_string(max_steps_) + " is used up");
    check(CVodeSetMaxNumSteps(mem_.get(), remaining), "CVodeSetMaxNumSteps");
    const int flag = CVode(mem_.get(), tout, y_.get(), &t, one_step ? CV_ONE_STEP : CV_NORMAL);
    if (flag < 0) {
      std::string msg = data_.last_message.empty() ? CVodeGetReturnFlagName(flag) : data_.last_message;
      if (flag == CV_TOO_MUCH_WORK) msg += " (solver.max_steps = " + std::to_string(max_steps_) + ")";
      fail(time(), msg);
    }
    return flag;
  }
  [[nodiscard]] const double* y() const { return N_VGetArrayPointer(y_.get()); }
  [[nodiscard]] long steps() const {
    long n = 0;
    CVodeGetNumSteps(mem_.get(), &n);
    return n;
  }
  void fill_counts(Result& r) const {
    long etf = 0, ncf = 0;
    check(CVodeGetNumSteps(mem_.get(), &r.steps), "CVodeGetNumSteps");
    check(CVodeGetNumErrTestFails(mem_.get(), &etf), "CVodeGetNumErrTestFails");
    check(CVodeGetNumNonlinSolvConvFails(mem_.get(), &ncf), "CVodeGetNumNonlinSolvConvFails");
    r.failed_steps = etf + ncf;
    check(CVodeGetNumNonlinSolvIters(mem_.get(), &r.newton_iters), "CVodeGetNumNonlinSolvIters");
    r.rhs_evals += data_.rhs_evals;
    r.jac_evals = data_.jac_evals;
  }
  // The interpolated state at t within the last step.
  State dense(double t) const {
    State y{};
    N_Vector v = N_VMake_Serial(static_cast<sunindextype>(state_size), y.data(), ctx_.get());
    if (!v) fail(t, "N_VMake_Serial failed");
    const std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter> owner(v);
    check(CVodeGetDky(mem_.get(), t, 0, v), "CVodeGetDky");
    return y;
  }
  [[noreturn]] void fail(double t, const std::string& msg) const { throw SolverFailure(method_, t, msg); }

 private:
  [[nodiscard]] double time() const {
    double t = 0.0;
    if (mem_) CVodeGetCurrentTime(mem_.get(), &t);
    return t;
  }
  void check(int flag, const char* what) const {
    if (flag < 0)
      fail(time(), std::string(what) + " returned " + CVodeGetReturnFlagName(flag) +
                       (data_.last_message.empty() ? "" : ": " + data_.last_message));
  }

  std::string method_;
  UserData data_;
  long max_steps_ = 0;
  double rtol_ = 0.0, atol_value_ = 0.0, max_time_ = 0.0;
  // Destruction runs bottom-up: the integrator before the solver, matrix and vector, the context last.
  std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextDeleter> ctx_;
  std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter> y_, atol_;
  std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixDeleter> A_;
  std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, SolverDeleter> LS_;
  std::unique_ptr<void, CvodeDeleter> mem_;
};

Result run_cvode_impl(Cvode& cv, const System& sys, Method m, const Tolerances& tol);

}  // namespace

Result run_cvode(const System& sys, Method m, const Tolerances& tol) {
  Cvode cv(sys, m, tol, true);
  return run_cvode_impl(cv, sys, m, tol);
}

// A CVODE integrator kept across solves (the scans of scan.hpp): built once on an empty system, then
// reinitialised for each block.
struct CvodeWorkspace {
  System none{};
  Cvode cv;
  CvodeWorkspace(Method m, const Tolerances& tol) : cv(none, m, tol, true) {}
};

CvodeWorkspace* new_cvode_workspace(Method m, const Tolerances& tol) { return new CvodeWorkspace(m, tol); }
void delete_workspace(CvodeWorkspace* w) { delete w; }

Result run_cvode(CvodeWorkspace& w, const System& sys, Method m, const Tolerances& tol) {
  w.cv.reinit(sys);
  return run_cvode_impl(w.cv, sys, m, tol);
}

namespace {

Result run_cvode_impl(Cvode& cv, const System& sys, Method m, const Tolerances& tol) {
  const auto t0 = std::chrono::steady_clock::now();
  Result r = start_result(m, sys);
  double t = 0.0, t_prev = 0.0;
  auto g_prev = event_values(sys, sys.y0.data(), r.rhs_evals);
  for (;;) {
    const int flag = cv.advance(tol.max_time, t, true);
    const State y{cv.y()[0], cv.y()[1], cv.y()[2], cv.y()[3]};
    const auto g = event_values(sys, y.data(), r.rhs_evals);
    auto state_at = [&](double tau) { return tau == t ? y : cv.dense(tau); };
    // CVODE's root finder reports a fall of v between step ends; a dip between two positive ends is
    // caught here (see stop_in_step) on CVODE's interpolant.
    double ts = flag == CV_ROOT_RETURN
                    ? t
                    : stop_in_step(sys, t_prev, t, g_prev, g, state_at, r.rhs_evals, rest_level(r, tol, sys));
    const bool stopped = ts <= t;
    for (int i = 1; i < sys.n_events; ++i) {
      const auto k = static_cast<std::size_t>(i);
      if (!crosses(event_direction[k], g_prev[k], g[k])) continue;
      auto f = [&](double tau) { return event_values(sys, state_at(tau).data(), r.rhs_evals)[k]; };
      const double te = refine_root(f, t_prev, t, g_prev[k], g[k]);
      if (stopped && te > ts) continue;
      const State ze = state_at(te);
      record_event(r, i, te, sys.physical(sys.ctx, ze.data()).data(), sys.mu(sys.ctx, ze.data()));
    }
    if (stopped) {
      const State ye = state_at(ts);
      record_stop(r, ts, ye.data(), sys.mu(sys.ctx, ye.data()));
      break;
    }
    if (flag == CV_TSTOP_RETURN)
      cv.fail(t, "the block had not stopped by s = solver.max_time = " + std::to_string(tol.max_time));
    t_prev = t;
    g_prev = g;
  }
  cv.fill_counts(r);
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace

void sample_cvode(const System& sys, Method m, const Tolerances& tol, const std::vector<double>& times, Sink sink) {
  Cvode cv(sys, m, tol, false);
  double t = 0.0;
  for (double tout : times) {
    cv.advance(tout, t);  // CV_NORMAL: steps past tout and interpolates back (CVODE's dense output)
    sink.fn(sink.ctx, t, cv.y());
  }
}

}  // namespace gouge::slider::detail
