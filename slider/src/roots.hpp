// SPDX-License-Identifier: MIT
// Internal: a bracketing root refiner (Illinois regula falsi with a bisection safeguard).
#pragma once

#include <cmath>
#include <limits>
#include <utility>

namespace gouge::slider::detail {

// Root of f in [a, b] given fa = f(a), fb = f(b) of opposite signs (or one zero). Converges
// superlinearly; every third step that fails to halve the bracket is replaced by bisection, so it
// never does worse than bisection. Stops when the bracket is within a few ulps of the root.
template <class F>
double refine_root(F&& f, double a, double b, double fa, double fb) {
  if (fa == 0.0) return a;
  if (fb == 0.0) return b;
  int side = 0;
  double width0 = std::abs(b - a);
  for (int it = 0; it < 200; ++it) {
    const double tol = 4.0 * std::numeric_limits<double>::epsilon() * std::max(std::abs(a), std::abs(b));
    if (std::abs(b - a) <= tol) break;
    if (it % 3 == 0) width0 = std::abs(b - a);
    const bool bisect = it % 3 == 2 && std::abs(b - a) > 0.5 * width0;
    double c = bisect ? 0.5 * (a + b) : (a * fb - b * fa) / (fb - fa);
    if (!(c > std::min(a, b) && c < std::max(a, b))) c = 0.5 * (a + b);  // round-off guard
    const double fc = f(c);
    if (fc == 0.0) return c;
    if ((fc > 0) == (fb > 0)) {
      b = c;
      fb = fc;
      if (side == -1) fa *= 0.5;  // Illinois: the retained end's value is halved
      side = -1;
    } else {
      a = c;
      fa = fc;
      if (side == +1) fb *= 0.5;
      side = +1;
    }
  }
  return std::abs(fa) < std::abs(fb) ? a : b;
}

}  // namespace gouge::slider::detail
