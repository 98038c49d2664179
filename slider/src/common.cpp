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
