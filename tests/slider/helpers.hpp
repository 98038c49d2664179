// SPDX-License-Identifier: MIT
// Shared test helpers: the numerical methods, and the error bound a tolerance promises.
#pragma once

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

}  // namespace slider_test
