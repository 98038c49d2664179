// SPDX-License-Identifier: MIT
// Method names, tolerance checks and the no-slip outcome, shared by every backend.
#include <string>

#include "gouge/slider/solve.hpp"

namespace gouge::slider {

namespace {
constexpr std::array<std::string_view, 6> method_names{"analytic",  "cvode-bdf", "cvode-adams",
                                                       "gsl-rk8pd", "gsl-rkf45", "gsl-msbdf"};
}

std::string_view name(Method m) { return method_names.at(static_cast<std::size_t>(m)); }

std::optional<Method> parse_method(std::string_view text) {
  for (Method m : all_methods)
    if (name(m) == text) return m;
  return std::nullopt;
}

void Tolerances::validate() const {
  detail::require(rtol > 0.0 && rtol < 1.0, "solver.rtol", rtol, "(0, 1)");
  detail::require(atol > 0.0 && std::isfinite(atol), "solver.atol", atol, "> 0 (finite)");
  detail::require(max_steps >= 1, "solver.max_steps", static_cast<double>(max_steps), ">= 1");
  detail::require(max_time > 0.0 && std::isfinite(max_time), "solver.max_time", max_time, "> 0 (finite)");
  detail::require(jacobian_I_eps >= 0.0 && std::isfinite(jacobian_I_eps), "solver.jacobian_I_eps", jacobian_I_eps,
                  ">= 0 (finite)");
}

namespace detail {

bool is_cvode(Method m) { return m == Method::cvode_bdf || m == Method::cvode_adams; }

// The backends' workspaces (cvode.cpp, gsl.cpp).
struct CvodeWorkspace;
struct GslWorkspace;
CvodeWorkspace* new_cvode_workspace(Method m, const Tolerances& tol);
GslWorkspace* new_gsl_workspace(Method m, const Tolerances& tol);
void delete_workspace(CvodeWorkspace* w);
void delete_workspace(GslWorkspace* w);
Result run_cvode(CvodeWorkspace& w, const System& sys, Method m, const Tolerances& tol);
Result run_gsl(GslWorkspace& w, const System& sys, Method m, const Tolerances& tol);

class Workspace {
 public:
  Workspace(Method m, const Tolerances& tol) : method_(m), tol_(tol) {
    if (is_cvode(m))
      cvode_ = new_cvode_workspace(m, tol);
    else if (m != Method::analytic)
      gsl_ = new_gsl_workspace(m, tol);
  }
  Workspace(const Workspace&) = delete;
  Workspace& operator=(const Workspace&) = delete;
  ~Workspace() {
    if (cvode_) delete_workspace(cvode_);
    if (gsl_) delete_workspace(gsl_);
  }
  Result run(const System& sys) {
    return cvode_ ? run_cvode(*cvode_, sys, method_, tol_) : run_gsl(*gsl_, sys, method_, tol_);
  }
  [[nodiscard]] Method method() const { return method_; }

 private:
  Method method_;
  Tolerances tol_;
  CvodeWorkspace* cvode_ = nullptr;
  GslWorkspace* gsl_ = nullptr;
};

void WorkspaceDeleter::operator()(Workspace* w) const { delete w; }

WorkspacePtr make_workspace(Method m, const Tolerances& tol) {
  tol.validate();
  return WorkspacePtr(new Workspace(m, tol));
}

Result run_numerical(const System& sys, Method m, const Tolerances& tol, Workspace* w) {
  if (w) return w->run(sys);
  return is_cvode(m) ? run_cvode(sys, m, tol) : run_gsl(sys, m, tol);
}

Result no_slip_result(Method m, const State& y0, double /*mu_ss0*/) {
  Result r;
  r.status = Status::no_slip;
  r.method = std::string(name(m));
  r.x0 = r.x_stop = y0[ix];
  r.mu_stop = r.mu_min = y0[imu];
  return r;
}

}  // namespace detail
}  // namespace gouge::slider
