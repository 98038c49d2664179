// SPDX-License-Identifier: MIT
// CVODE backend (SUNDIALS 6): BDF or Adams, Newton with a dense direct solver and the analytic
// Jacobian, the stop and the extrema located by CVODE's root finding (CVodeRootInit).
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
#include "gouge/slider/solve.hpp"

namespace gouge::slider::detail {

namespace {

// One RAII owner per SUNDIALS handle.
struct ContextDeleter {
  void operator()(SUNContext c) const { SUNContext_Free(&c); }
};
struct VectorDeleter {
  void operator()(N_Vector v) const { N_VDestroy(v); }
};
struct MatrixDeleter {
  void operator()(SUNMatrix m) const { SUNMatDestroy(m); }
};
struct SolverDeleter {
  void operator()(SUNLinearSolver s) const { SUNLinSolFree(s); }
};
struct CvodeDeleter {
  void operator()(void* mem) const { CVodeFree(&mem); }
};

struct UserData {
  const System* sys;
  double I_eps;
  long rhs_evals = 0;
  long jac_evals = 0;
  std::string last_message;  // from CVODE's error handler
};

int rhs_fn(realtype /*t*/, N_Vector y, N_Vector dy, void* user) {
  auto* u = static_cast<UserData*>(user);
  u->sys->rhs(u->sys->ctx, N_VGetArrayPointer(y), N_VGetArrayPointer(dy));
  ++u->rhs_evals;
  return 0;
}

int root_fn(realtype /*t*/, N_Vector y, realtype* g, void* user) {
  auto* u = static_cast<UserData*>(user);
  const auto e = event_values(*u->sys, N_VGetArrayPointer(y), u->rhs_evals);
  for (int i = 0; i < n_events; ++i) g[i] = e[static_cast<std::size_t>(i)];
  return 0;
}

int jac_fn(realtype /*t*/, N_Vector y, N_Vector /*fy*/, SUNMatrix J, void* user, N_Vector, N_Vector, N_Vector) {
  auto* u = static_cast<UserData*>(user);
  double j[state_size * state_size];
  u->sys->jac(u->sys->ctx, N_VGetArrayPointer(y), j, u->I_eps);
  ++u->jac_evals;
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
  Cvode(const System& sys, Method m, const Tolerances& tol, bool roots) : method_(name(m)), data_{&sys, tol.jacobian_I_eps, 0, 0, {}} {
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
    check(CVodeSStolerances(mem, tol.rtol, tol.atol), "CVodeSStolerances");
    A_.reset(SUNDenseMatrix(static_cast<sunindextype>(state_size), static_cast<sunindextype>(state_size), ctx));
    if (!A_) fail(0.0, "SUNDenseMatrix failed");
    LS_.reset(SUNLinSol_Dense(y_.get(), A_.get(), ctx));
    if (!LS_) fail(0.0, "SUNLinSol_Dense failed");
    check(CVodeSetLinearSolver(mem, LS_.get(), A_.get()), "CVodeSetLinearSolver");
    check(CVodeSetJacFn(mem, jac_fn), "CVodeSetJacFn");
    check(CVodeSetStopTime(mem, tol.max_time), "CVodeSetStopTime");
    if (roots) {
      check(CVodeRootInit(mem, n_events, root_fn), "CVodeRootInit");
      int dir[n_events];
      for (int i = 0; i < n_events; ++i) dir[i] = event_direction[static_cast<std::size_t>(i)];
      check(CVodeSetRootDirection(mem, dir), "CVodeSetRootDirection");
      // v and v' are exactly 0 at the start; CVODE deactivates them until they move off 0, as wanted.
      check(CVodeSetNoInactiveRootWarn(mem), "CVodeSetNoInactiveRootWarn");
    }
    max_steps_ = tol.max_steps;
  }

  // Advances towards tout; returns CVODE's flag (CV_SUCCESS, CV_ROOT_RETURN or CV_TSTOP_RETURN).
  int advance(double tout, double& t) {
    const long remaining = max_steps_ - steps();
    if (remaining <= 0) fail(time(), "the step budget solver.max_steps = " + std::to_string(max_steps_) + " is used up");
    check(CVodeSetMaxNumSteps(mem_.get(), remaining), "CVodeSetMaxNumSteps");
    const int flag = CVode(mem_.get(), tout, y_.get(), &t, CV_NORMAL);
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
    r.rhs_evals = data_.rhs_evals;
    r.jac_evals = data_.jac_evals;
  }
  void root_info(int* info) const { check(CVodeGetRootInfo(mem_.get(), info), "CVodeGetRootInfo"); }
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
  // Destruction runs bottom-up: the integrator before the solver, matrix and vector, the context last.
  std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextDeleter> ctx_;
  std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter> y_;
  std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixDeleter> A_;
  std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, SolverDeleter> LS_;
  std::unique_ptr<void, CvodeDeleter> mem_;
};

}  // namespace

Result run_cvode(const System& sys, Method m, const Tolerances& tol) {
  const auto t0 = std::chrono::steady_clock::now();
  Result r = start_result(m, sys);
  Cvode cv(sys, m, tol, true);
  double t = 0.0;
  for (;;) {
    const int flag = cv.advance(tol.max_time, t);
    if (flag == CV_ROOT_RETURN) {
      int info[n_events] = {};
      cv.root_info(info);
      if (info[0] != 0) {
        record_stop(r, t, cv.y());
        break;
      }
      for (int i = 1; i < n_events; ++i)
        if (info[i] != 0) record_event(r, i, t, cv.y());
      continue;
    }
    cv.fail(t, "the block had not stopped by s = solver.max_time = " + std::to_string(tol.max_time));
  }
  cv.fill_counts(r);
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

void sample_cvode(const System& sys, Method m, const Tolerances& tol, const std::vector<double>& times, Sink sink) {
  Cvode cv(sys, m, tol, false);
  double t = 0.0;
  for (double tout : times) {
    cv.advance(tout, t);  // CV_NORMAL: steps past tout and interpolates back (CVODE's dense output)
    sink.fn(sink.ctx, t, cv.y());
  }
}

}  // namespace gouge::slider::detail
