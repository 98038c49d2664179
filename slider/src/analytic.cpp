// SPDX-License-Identifier: MIT
// The closed form for a constant mu_d (Hatano 2009 eqs. 11-12, in s = Omega t) and its stop time.
#include <chrono>
#include <cmath>
#include <numbers>

#include "events.hpp"
#include "gouge/slider/solve.hpp"
#include "roots.hpp"

namespace gouge::slider::detail {

namespace {

// With A = mu_s - mu_d and D = 1 + C^2 (eqs. 11-12; checked: x'' = -x - mu, x(0) = -mu_s, x'(0) = 0):
//   mu(s) = mu_d + A e^{-s/C}
//   x(s)  = -A/D [C sin s + cos s + C^2 e^{-s/C}] - mu_d
//   v(s)  =  A/D [sin s - C cos s + C e^{-s/C}]
//   v'(s) =  A/D [C sin s + cos s - e^{-s/C}]
// written with expm1 and 1 - cos s = 2 sin^2(s/2), so that nothing cancels catastrophically at
// small s or at large C (for C = 1e4 the bracket in v is ~1e4 times smaller than its terms).
struct Closed {
  double C, mu_s, mu_d, A, D;
  explicit Closed(const ClosedFormBlock& b)
      : C(b.evolution.tau), mu_s(b.mu_s), mu_d(b.law.mu_d), A(b.mu_s - b.law.mu_d),
        D(1.0 + b.evolution.tau * b.evolution.tau) {}
  [[nodiscard]] double em(double s) const { return std::expm1(-s / C); }  // e^{-s/C} - 1
  [[nodiscard]] double omc(double s) const {                              // 1 - cos s
    const double h = std::sin(0.5 * s);
    return 2.0 * h * h;
  }
  // x(s) - x(0)
  [[nodiscard]] double dx(double s) const { return A / D * (omc(s) - C * std::sin(s) - C * C * em(s)); }
  [[nodiscard]] double v(double s) const { return A / D * (std::sin(s) + C * omc(s) + C * em(s)); }
  [[nodiscard]] double a(double s) const { return A / D * (C * std::sin(s) - omc(s) - em(s)); }
  [[nodiscard]] double mu(double s) const { return mu_d + A * std::exp(-s / C); }
};

// First sign change from + to <= 0 of f on (0, hi], scanned on n cells, then refined.
template <class F>
double first_fall(F&& f, double hi, int n) {
  double a = hi / n, fa = f(a);
  for (int k = 2; k <= n; ++k) {
    const double b = hi * k / n, fb = f(b);
    if (fa > 0.0 && fb <= 0.0) return refine_root(f, a, b, fa, fb);
    a = b;
    fa = fb;
  }
  return hi;  // not reached for v on (0, 2 pi]: v(2 pi) = -A C (1 - e^{-2 pi/C}) / D < 0
}

}  // namespace

State analytic_offset(const ClosedFormBlock& b, double s) {
  const Closed c(b);
  const double u = c.dx(s), v = c.v(s);
  // Frictional work from the energy balance, which the closed form satisfies identically:
  // (x0^2 - x^2 - v^2)/2 with x = x0 + u is u (mu_s - u/2) - v^2/2.
  const double w = u * (b.mu_s - 0.5 * u) - 0.5 * v * v;
  return {u, v, c.A * c.em(s), w};
}

State analytic_state(const ClosedFormBlock& b, double s) { return b.physical(analytic_offset(b, s).data()); }

Result run_analytic(const ClosedFormBlock& b) {
  const auto t0 = std::chrono::steady_clock::now();
  const Closed c(b);
  Result r;
  r.method = "analytic";
  r.x0 = -b.mu_s;
  r.mu_min = b.mu_s;
  // The stop lies in (0, 2 pi): v > 0 just after the start (v ~ A s^2 / (2C)) and v(2 pi) < 0; the
  // scan on 4096 cells brackets the first fall, the refiner takes it to a few ulps.
  const double stop = first_fall([&](double s) { return c.v(s); }, 2.0 * std::numbers::pi, 4096);
  const double tv = first_fall([&](double s) { return c.a(s); }, stop, 4096);
  const State zs = analytic_offset(b, stop);
  record_stop(r, stop, zs.data(), b.friction(zs.data()));
  r.v_max = c.v(tv);
  r.t_v_max = tv;
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace gouge::slider::detail
