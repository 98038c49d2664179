// SPDX-License-Identifier: MIT
// The quasi-static spring-slider (quasi_static.hpp): its load-point history, its rhs for rate-and-state and
// the length-free law, and its integration piece by piece between the history's break points by CVODE
// (restarted with CVodeReInit) or GSL odeiv2 (gsl_odeiv2_driver_reset).
#include "gouge/slider/quasi_static.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <mutex>
#include <string>

#include "roots.hpp"
#include "sundials_handles.hpp"

namespace gouge::slider {

namespace {

void require_sorted(const std::vector<double>& t, const char* field, bool strictly) {
  for (std::size_t i = 0; i < t.size(); ++i) {
    detail::require(std::isfinite(t[i]) && t[i] >= 0.0, field, t[i], ">= 0 (finite)");
    if (i > 0 && (strictly ? !(t[i] > t[i - 1]) : !(t[i] >= t[i - 1])))
      detail::require(false, field, t[i], strictly ? "strictly increasing times" : "increasing times");
  }
}

}  // namespace

void LoadPoint::validate() const {
  if (t.empty() || t.size() != V.size())
    throw InvalidParameter("load_point.V", std::to_string(V.size()) + " values",
                           "one velocity per time of load_point.t (" + std::to_string(t.size()) + " times, >= 1)");
  require_sorted(t, "load_point.t", true);
  if (kind == Kind::steps)
    detail::require(t[0] == 0.0, "load_point.t", t[0], "t[0] = 0 for steps (V[0] holds from the start)");
  for (double v : V) detail::require(v >= 0.0 && std::isfinite(v), "load_point.V", v, ">= 0 (finite)");
}

double LoadPoint::velocity(double time) const {
  const auto it = std::upper_bound(t.begin(), t.end(), time);  // first t[i] > time
  if (it == t.begin()) return V.front();
  const std::size_t i = static_cast<std::size_t>(it - t.begin()) - 1;  // t[i] <= time
  if (kind == Kind::steps || i + 1 == t.size()) return V[i];
  return V[i] + (V[i + 1] - V[i]) * (time - t[i]) / (t[i + 1] - t[i]);
}

double LoadPoint::displacement(double time) const {
  double d = 0.0, a = 0.0;
  if (kind == Kind::table && time > 0.0) d += V.front() * std::min(time, t.front());  // constant before t[0]
  a = kind == Kind::table ? t.front() : 0.0;
  for (std::size_t i = 0; i < t.size() && a < time; ++i) {
    const double b = i + 1 < t.size() ? std::min(t[i + 1], time) : time;
    if (b <= a) continue;
    d += (b - a) * 0.5 * (velocity(a) + (kind == Kind::steps ? velocity(a) : velocity(b)));
    a = b;
  }
  return d;
}

std::vector<double> LoadPoint::break_points(double t_end) const {
  std::vector<double> out;
  for (double ti : t)
    if (ti > 0.0 && ti < t_end) out.push_back(ti);
  return out;
}

LoadPoint velocity_steps(std::vector<double> t, std::vector<double> V) {
  return {LoadPoint::Kind::steps, std::move(t), std::move(V)};
}

LoadPoint slide_hold_slide(double V, double slide, const std::vector<double>& holds) {
  LoadPoint lp{LoadPoint::Kind::steps, {0.0}, {V}};
  double t = slide;
  for (double h : holds) {
    lp.t.insert(lp.t.end(), {t, t + h});
    lp.V.insert(lp.V.end(), {0.0, V});
    t += h + slide;
  }
  return lp;
}

std::vector<double> uniform_times(double t_end, double dt) {
  detail::require(dt > 0.0 && std::isfinite(dt), "output.dt", dt, "> 0 (finite)");
  detail::require(t_end > 0.0 && std::isfinite(t_end), "output.t_end", t_end, "> 0 (finite)");
  const auto n = static_cast<long>(std::floor(t_end / dt * (1.0 + 1e-9)));
  std::vector<double> out;
  out.reserve(static_cast<std::size_t>(n) + 1);
  for (long i = 0; i <= n; ++i) out.push_back(static_cast<double>(i) * dt);
  return out;
}

void QuasiStatic::validate() const {
  detail::require(k > 0.0 && std::isfinite(k), "slider.k", k, "> 0 (finite)");
  detail::require(v_init > 0.0 && std::isfinite(v_init), "slider.v_init", v_init,
                  "> 0 (finite): steady sliding at the start");
  load.validate();
  if (const auto* rs = std::get_if<RateStateLaw>(&law)) {
    detail::require(rs->a > 0.0 && std::isfinite(rs->a), "friction.a", rs->a, "> 0 (finite)");
    detail::require(rs->V_star > 0.0 && std::isfinite(rs->V_star), "friction.V_star", rs->V_star, "> 0 (finite)");
    detail::require(std::isfinite(rs->mu_star), "friction.mu_star", rs->mu_star, "finite");
    if (rs->states.empty() || rs->states.size() > 2)
      throw InvalidParameter("friction.states", std::to_string(rs->states.size()), "1 or 2 state variables");
    for (std::size_t i = 0; i < rs->states.size(); ++i) {
      const char* b = i == 0 ? "friction.b" : "friction.b2";
      const char* D = i == 0 ? "friction.D_c" : "friction.D_c2";
      detail::require(rs->states[i].b >= 0.0 && std::isfinite(rs->states[i].b), b, rs->states[i].b, ">= 0 (finite)");
      detail::require(rs->states[i].D_c > 0.0 && std::isfinite(rs->states[i].D_c), D, rs->states[i].D_c, "> 0 (finite)");
    }
  } else {
    const auto& lf = std::get<LengthFreeLaw>(law);
    detail::require(lf.tau > 0.0 && std::isfinite(lf.tau), "friction.tau", lf.tau, "> 0 (finite)");
    detail::require(lf.kappa > 0.0 && std::isfinite(lf.kappa), "friction.kappa", lf.kappa, "> 0 (finite)");
    std::visit([](const auto& s) { validate_law(s); }, lf.steady);
  }
}

std::size_t QuasiStatic::size() const {
  if (const auto* rs = std::get_if<RateStateLaw>(&law)) return 2 + rs->states.size();
  return 2;
}

namespace {

constexpr std::size_t max_size = 4;  // mu, two ln theta, slip

// The rhs of one problem on one piece of the history, where V_lp = V0 + slope (t - t0).
class Model {
 public:
  explicit Model(const QuasiStatic& p) : p_(p), n_(p.size()) {}
  [[nodiscard]] std::size_t size() const { return n_; }
  void piece(double t0, double V0, double slope) {
    t0_ = t0;
    V0_ = V0;
    slope_ = slope;
  }
  [[nodiscard]] double V_lp(double t) const { return V0_ + slope_ * (t - t0_); }

  // The slider velocity at state y (and the length-free balance's V_lp at time t).
  [[nodiscard]] double velocity(double t, const double* y) const {
    if (const auto* rs = std::get_if<RateStateLaw>(&p_.law))
      return friction::slip_rate(rs->form, rs->a, rs->V_star, y[0], psi(*rs, y));
    const auto& lf = std::get<LengthFreeLaw>(p_.law);
    return std::visit([&](const auto& steady) { return balance(lf, steady, y[0], V_lp(t)); }, lf.steady);
  }

  void rhs(double t, const double* y, double* dy) const {
    ++rhs_evals;
    const double v = velocity(t, y);
    dy[0] = p_.k * (V_lp(t) - v);
    if (const auto* rs = std::get_if<RateStateLaw>(&p_.law)) {
      for (std::size_t i = 0; i < rs->states.size(); ++i) {
        const StateVariable& s = rs->states[i];
        const double th = std::exp(y[1 + i]);
        const friction::RateStateParams params{rs->a, s.b, s.D_c, rs->V_star, rs->mu_star};
        dy[1 + i] = std::visit([&](const auto& law) { return law.rate(std::abs(v), th, params); }, s.law) / th;
      }
    }
    dy[n_ - 1] = v;
  }

  // Steady sliding at v_init.
  [[nodiscard]] std::array<double, max_size> start() const {
    std::array<double, max_size> y{};
    const double v = p_.v_init;
    if (const auto* rs = std::get_if<RateStateLaw>(&p_.law)) {
      for (std::size_t i = 0; i < rs->states.size(); ++i) y[1 + i] = std::log(rs->states[i].D_c / v);
      const double ps = psi(*rs, y.data());
      y[0] = rs->form == friction::RateStateForm::logarithmic
                 ? ps + rs->a * std::log(v / rs->V_star)
                 : rs->a * std::asinh(v / (2.0 * rs->V_star) * std::exp(ps / rs->a));
    } else {
      const auto& lf = std::get<LengthFreeLaw>(p_.law);
      y[0] = std::visit([&](const auto& s) { return s.mu_ss(lf.kappa * v); }, lf.steady);
    }
    return y;
  }

  [[nodiscard]] QuasiStaticSample sample(double t, const double* y) const {
    QuasiStaticSample s;
    s.t = t;
    s.V_lp = V_lp(t);
    s.load_point = p_.load.displacement(t);
    s.mu = y[0];
    s.v = velocity(t, y);
    s.slip = y[n_ - 1];
    if (const auto* rs = std::get_if<RateStateLaw>(&p_.law))
      for (std::size_t i = 0; i < rs->states.size(); ++i) s.theta[i] = std::exp(y[1 + i]);
    return s;
  }

  mutable long rhs_evals = 0;

 private:
  // psi = mu* + sum_i b_i ln(V* theta_i / D_c,i), from ln theta_i.
  [[nodiscard]] static double psi(const RateStateLaw& rs, const double* y) {
    double ps = rs.mu_star;
    for (std::size_t i = 0; i < rs.states.size(); ++i)
      ps += rs.states[i].b * (std::log(rs.V_star / rs.states[i].D_c) + y[1 + i]);
    return ps;
  }
  // The v with k tau (v - V) + mu_ss(kappa v) = mu: the left side rises with v, so its root lies between V and
  // V + (mu - mu_ss(kappa V)) / (k tau), where the left side has the opposite sign.
  template <class Steady>
  [[nodiscard]] double balance(const LengthFreeLaw& lf, const Steady& steady, double mu, double V) const {
    const double kt = p_.k * lf.tau;
    auto f = [&](double v) { return kt * (v - V) + steady.mu_ss(lf.kappa * v) - mu; };
    const double other = V + (mu - steady.mu_ss(lf.kappa * V)) / kt;
    const double fa = f(V), fb = f(other);
    if (fa == 0.0 || V == other) return V;
    if (!(fa * fb <= 0.0)) return V;  // rounding at a root next to V: V is as good as any bracket end
    return detail::refine_root(f, V, other, fa, fb);
  }

  const QuasiStatic& p_;
  std::size_t n_;
  double t0_ = 0.0, V0_ = 0.0, slope_ = 0.0;
};

// Central differences of the rhs (at most 4 x 4; the Jacobian only steers Newton).
void fd_jacobian(const Model& m, double t, const double* y, double* J) {
  const std::size_t n = m.size();
  double yp[max_size], ym[max_size], fp[max_size], fm[max_size];
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t i = 0; i < n; ++i) yp[i] = ym[i] = y[i];
    const double h = 1e-7 * (std::abs(y[j]) + 1e-3);
    yp[j] += h;
    ym[j] -= h;
    m.rhs(t, yp, fp);
    m.rhs(t, ym, fm);
    for (std::size_t i = 0; i < n; ++i) J[i * n + j] = (fp[i] - fm[i]) / (2.0 * h);
  }
}

// One integrator over the pieces: reinit(t0, y) at each break point, advance(tout, y) within a piece.
class Integrator {
 public:
  virtual ~Integrator() = default;
  virtual void reinit(double t0, const double* y, double t_stop) = 0;
  virtual void advance(double tout, double* y) = 0;
  virtual void add_counts(QuasiStaticResult& r) const = 0;
};

[[noreturn]] void fail(Method m, double t, const std::string& msg) { throw SolverFailure(std::string(name(m)), t, msg); }

class CvodeIntegrator final : public Integrator {
 public:
  CvodeIntegrator(Model& model, Method m, const Tolerances& tol) : model_(model), method_(m), tol_(tol) {
    SUNContext ctx = nullptr;
    if (SUNContext_Create(nullptr, &ctx) != 0) fail(m, 0.0, "SUNContext_Create failed");
    ctx_.reset(ctx);
    const auto n = static_cast<sunindextype>(model.size());
    y_.reset(N_VNew_Serial(n, ctx));
    A_.reset(SUNDenseMatrix(n, n, ctx));
    if (!y_ || !A_) fail(m, 0.0, "N_VNew_Serial or SUNDenseMatrix failed");
    N_VConst(0.0, y_.get());
    mem_.reset(CVodeCreate(m == Method::cvode_bdf ? CV_BDF : CV_ADAMS, ctx));
    if (!mem_) fail(m, 0.0, "CVodeCreate failed");
    check(CVodeSetErrHandlerFn(mem_.get(), handler, this), "CVodeSetErrHandlerFn");
    check(CVodeInit(mem_.get(), rhs_fn, 0.0, y_.get()), "CVodeInit");
    check(CVodeSetUserData(mem_.get(), this), "CVodeSetUserData");
    check(CVodeSStolerances(mem_.get(), tol.rtol, tol.atol), "CVodeSStolerances");
    LS_.reset(SUNLinSol_Dense(y_.get(), A_.get(), ctx));
    if (!LS_) fail(m, 0.0, "SUNLinSol_Dense failed");
    check(CVodeSetLinearSolver(mem_.get(), LS_.get(), A_.get()), "CVodeSetLinearSolver");
    check(CVodeSetJacFn(mem_.get(), jac_fn), "CVodeSetJacFn");
  }
  void reinit(double t0, const double* y, double t_stop) override {
    if (started_) take_counts();
    started_ = true;
    for (std::size_t i = 0; i < model_.size(); ++i) N_VGetArrayPointer(y_.get())[i] = y[i];
    check(CVodeReInit(mem_.get(), t0, y_.get()), "CVodeReInit");
    check(CVodeSetStopTime(mem_.get(), t_stop), "CVodeSetStopTime");
  }
  void advance(double tout, double* y) override {
    const long remaining = tol_.max_steps - steps_ - current_steps();
    if (remaining <= 0)
      fail(method_, tout, "the step budget solver.max_steps = " + std::to_string(tol_.max_steps) + " is used up");
    check(CVodeSetMaxNumSteps(mem_.get(), remaining), "CVodeSetMaxNumSteps");
    double t = 0.0;
    const int flag = CVode(mem_.get(), tout, y_.get(), &t, CV_NORMAL);
    if (flag < 0) fail(method_, t, message_.empty() ? CVodeGetReturnFlagName(flag) : message_);
    for (std::size_t i = 0; i < model_.size(); ++i) y[i] = N_VGetArrayPointer(y_.get())[i];
  }
  void add_counts(QuasiStaticResult& r) const override {
    r.steps = steps_ + current_steps();
    long etf = 0, ncf = 0, nje = 0;
    CVodeGetNumErrTestFails(mem_.get(), &etf);
    CVodeGetNumNonlinSolvConvFails(mem_.get(), &ncf);
    CVodeGetNumJacEvals(mem_.get(), &nje);
    r.failed_steps = failed_ + etf + ncf;
    r.jac_evals = jac_ + nje;
  }

 private:
  [[nodiscard]] long current_steps() const {
    long n = 0;
    CVodeGetNumSteps(mem_.get(), &n);
    return n;
  }
  // CVodeReInit zeroes CVODE's counters: keep them before.
  void take_counts() {
    long etf = 0, ncf = 0, nje = 0;
    steps_ += current_steps();
    CVodeGetNumErrTestFails(mem_.get(), &etf);
    CVodeGetNumNonlinSolvConvFails(mem_.get(), &ncf);
    CVodeGetNumJacEvals(mem_.get(), &nje);
    failed_ += etf + ncf;
    jac_ += nje;
  }
  static int rhs_fn(realtype t, N_Vector y, N_Vector dy, void* user) {
    static_cast<CvodeIntegrator*>(user)->model_.rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(dy));
    return 0;
  }
  static int jac_fn(realtype t, N_Vector y, N_Vector, SUNMatrix J, void* user, N_Vector, N_Vector, N_Vector) {
    const auto* self = static_cast<CvodeIntegrator*>(user);
    double j[max_size * max_size];
    fd_jacobian(self->model_, t, N_VGetArrayPointer(y), j);
    const std::size_t n = self->model_.size();
    for (std::size_t r = 0; r < n; ++r)
      for (std::size_t c = 0; c < n; ++c)
        SM_ELEMENT_D(J, static_cast<sunindextype>(r), static_cast<sunindextype>(c)) = j[r * n + c];
    return 0;
  }
  static void handler(int, const char* module, const char* function, char* msg, void* user) {
    static_cast<CvodeIntegrator*>(user)->message_ = std::string(module) + "/" + function + ": " + msg;
  }
  void check(int flag, const char* what) const {
    if (flag < 0) fail(method_, 0.0, std::string(what) + " returned " + CVodeGetReturnFlagName(flag));
  }

  Model& model_;
  Method method_;
  Tolerances tol_;
  bool started_ = false;
  long steps_ = 0, failed_ = 0, jac_ = 0;
  std::string message_;
  detail::ContextPtr ctx_;
  detail::VectorPtr y_;
  detail::MatrixPtr A_;
  detail::LinearSolverPtr LS_;
  detail::CvodePtr mem_;
};

class GslIntegrator final : public Integrator {
 public:
  GslIntegrator(Model& model, Method m, const Tolerances& tol) : model_(model), method_(m), tol_(tol) {
    static std::once_flag once;
    std::call_once(once, [] { gsl_set_error_handler_off(); });
    sys_ = gsl_odeiv2_system{rhs_fn, jac_fn, model.size(), &model_};
    const gsl_odeiv2_step_type* type = m == Method::gsl_rk8pd   ? gsl_odeiv2_step_rk8pd
                                       : m == Method::gsl_rkf45 ? gsl_odeiv2_step_rkf45
                                                                : gsl_odeiv2_step_msbdf;
    driver_.reset(gsl_odeiv2_driver_alloc_y_new(&sys_, type, 1e-6, tol.atol, tol.rtol));
    if (!driver_) fail(m, 0.0, "gsl_odeiv2_driver_alloc_y_new failed");
  }
  void reinit(double t0, const double* y, double /*t_stop*/) override {
    take_counts();
    t_ = t0;
    for (std::size_t i = 0; i < model_.size(); ++i) y_[i] = y[i];
    if (const int s = gsl_odeiv2_driver_reset(driver_.get()); s != GSL_SUCCESS)
      fail(method_, t0, std::string("gsl_odeiv2_driver_reset: ") + gsl_strerror(s));
  }
  void advance(double tout, double* y) override {
    const long remaining = tol_.max_steps - steps_ - static_cast<long>(driver_->e->count);
    if (remaining <= 0)
      fail(method_, t_, "the step budget solver.max_steps = " + std::to_string(tol_.max_steps) + " is used up");
    gsl_odeiv2_driver_set_nmax(driver_.get(), static_cast<unsigned long>(remaining));
    if (tout > t_) {
      const int s = gsl_odeiv2_driver_apply(driver_.get(), &t_, tout, y_);
      if (s != GSL_SUCCESS) fail(method_, t_, std::string("gsl_odeiv2_driver_apply: ") + gsl_strerror(s));
    }
    for (std::size_t i = 0; i < model_.size(); ++i) y[i] = y_[i];
  }
  void add_counts(QuasiStaticResult& r) const override {
    r.steps = steps_ + static_cast<long>(driver_->e->count);
    r.failed_steps = failed_ + static_cast<long>(driver_->e->failed_steps);
  }

 private:
  void take_counts() {
    steps_ += static_cast<long>(driver_->e->count);
    failed_ += static_cast<long>(driver_->e->failed_steps);
  }
  static int rhs_fn(double t, const double y[], double dy[], void* p) {
    static_cast<Model*>(p)->rhs(t, y, dy);
    return GSL_SUCCESS;
  }
  static int jac_fn(double t, const double y[], double* dfdy, double dfdt[], void* p) {
    const auto* m = static_cast<Model*>(p);
    fd_jacobian(*m, t, y, dfdy);
    // d(rhs)/dt: only V_lp depends on t (slope of a table piece); the Newton matrix does not need it exactly.
    for (std::size_t i = 0; i < m->size(); ++i) dfdt[i] = 0.0;
    return GSL_SUCCESS;
  }
  struct DriverDeleter {
    void operator()(gsl_odeiv2_driver* d) const { gsl_odeiv2_driver_free(d); }
  };
  Model& model_;
  Method method_;
  Tolerances tol_;
  gsl_odeiv2_system sys_{};
  std::unique_ptr<gsl_odeiv2_driver, DriverDeleter> driver_;
  double t_ = 0.0;
  double y_[max_size]{};
  long steps_ = 0, failed_ = 0;
};

}  // namespace

QuasiStaticResult solve(const QuasiStatic& problem, const std::vector<double>& times, Method method, const Tolerances& tol) {
  problem.validate();
  tol.validate();
  if (method == Method::analytic)
    throw InvalidParameter("solver.method", "\"analytic\"",
                           "a numerical method for the quasi-static slider (it has no closed form)");
  if (times.empty()) throw InvalidParameter("output.times", "none", "at least one output time");
  require_sorted(times, "output.times", false);
  const auto wall0 = std::chrono::steady_clock::now();
  Model model(problem);
  QuasiStaticResult r;
  r.method = std::string(name(method));
  r.samples.reserve(times.size());
  std::unique_ptr<Integrator> integ;
  if (detail::is_cvode(method))
    integ = std::make_unique<CvodeIntegrator>(model, method, tol);
  else
    integ = std::make_unique<GslIntegrator>(model, method, tol);

  const LoadPoint& lp = problem.load;
  const double t_end = times.back();
  std::vector<double> edges{0.0};
  for (double b : lp.break_points(t_end)) edges.push_back(b);
  edges.push_back(t_end);
  auto y = model.start();
  std::size_t next = 0;
  // Each piece [a, b] of the history is one run of the integrator from a restart at a; V_lp is taken
  // right-continuous, so a sample at a break point belongs to the piece that starts there.
  for (std::size_t p = 0; p + 1 < edges.size(); ++p) {
    const double a = edges[p], b = edges[p + 1];
    const double Va = lp.velocity(a);
    const double slope = lp.kind == LoadPoint::Kind::table && b > a ? (lp.velocity(b) - Va) / (b - a) : 0.0;
    model.piece(a, Va, slope);
    for (; next < times.size() && times[next] == a; ++next) r.samples.push_back(model.sample(a, y.data()));
    if (b <= a) continue;
    integ->reinit(a, y.data(), b);
    if (p > 0) ++r.restarts;
    for (; next < times.size() && times[next] < b; ++next) {
      integ->advance(times[next], y.data());
      r.samples.push_back(model.sample(times[next], y.data()));
    }
    integ->advance(b, y.data());
  }
  for (; next < times.size(); ++next) r.samples.push_back(model.sample(times[next], y.data()));  // at t_end
  integ->add_counts(r);
  r.rhs_evals = model.rhs_evals;
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return r;
}

}  // namespace gouge::slider
