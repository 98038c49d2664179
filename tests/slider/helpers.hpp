// SPDX-License-Identifier: MIT
// Shared test helpers: the numerical methods, the error bound a tolerance promises, and a solve measured
// against the closed form.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "gouge/slider/slider.hpp"

namespace slider_test {

inline std::vector<gouge::slider::Method> numerical_methods() {
  std::vector<gouge::slider::Method> out;
  for (auto m : gouge::slider::all_methods)
    if (m != gouge::slider::Method::analytic) out.push_back(m);
  return out;
}

// The tolerances bound the local error per step, rtol |y| + atol. The global error over one slip is
// taken to stay within K = 1000 such units (the usual tolerance proportionality; the measured
// worst case in docs/slider.md is ~100). This bound is fixed here, before looking at any result.
inline constexpr double K = 1000.0;
inline double bound(const gouge::slider::Tolerances& tol, double scale) { return K * (tol.rtol * scale + tol.atol); }

// The largest deviations of a solve's samples from the closed form of the constant law (eqs. 11-12).
struct ClosedFormError {
  double x = 0.0, v = 0.0, mu = 0.0;
  std::size_t samples = 0;
};

// Solves b with m on `samples` samples and returns the result; err gets the deviations of the samples.
inline gouge::slider::Result solve_against_closed_form(const gouge::slider::SpringBlock<gouge::friction::Constant>& b,
                                                       gouge::slider::Method m, const gouge::slider::Tolerances& tol,
                                                       std::size_t samples, ClosedFormError& err) {
  namespace gs = gouge::slider;
  err = {};
  return gs::solve(
      b, m, tol,
      [&](const gs::Sample& s) {
        const gs::State y = gs::detail::analytic_state(b, s.t);
        err.x = std::max(err.x, std::abs(s.x - y[gs::ix]));
        err.v = std::max(err.v, std::abs(s.v - y[gs::iv]));
        err.mu = std::max(err.mu, std::abs(s.mu - y[gs::imu]));
        ++err.samples;
      },
      samples);
}

}  // namespace slider_test
