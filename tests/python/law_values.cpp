// SPDX-License-Identifier: MIT
// Prints every friction law's values on a fixed grid, one line per value with 17 significant digits, for the
// Python tests that compare the module's array evaluation with the C++ laws (tests/python/test_friction.py).
// Line format: "<law> <method> <arguments...> <value>".
#include <cstdio>

#include "gouge/friction/friction.hpp"

namespace fr = gouge::friction;

namespace {

constexpr double grid_I[] = {-0.5, 0.0, 1e-12, 1e-6, 1e-3, 0.05, 0.3, 1.0, 7.5};
constexpr double grid_v[] = {-2.0, -1e-3, 0.0, 1e-9, 1e-3, 0.4, 3.0};
constexpr double grid_mu[] = {0.1, 0.35, 0.6};

template <class L>
void steady(const char* name, const L& l) {
  for (double I : grid_I) {
    std::printf("%s mu_ss %.17g %.17g\n", name, I, l.mu_ss(I));
    std::printf("%s dmu_ss_dI %.17g %.17g\n", name, I, l.dmu_ss_dI(I));
  }
}

template <class E>
void evolution(const char* name, const E& e) {
  for (double v : grid_v) {
    std::printf("%s drate_dmu %.17g %.17g\n", name, v, e.drate_dmu(v));
    std::printf("%s drate_dmu_ss %.17g %.17g\n", name, v, e.drate_dmu_ss(v));
    std::printf("%s relaxation_slip %.17g %.17g\n", name, v, e.relaxation_slip(v));
    for (double mu : grid_mu) {
      std::printf("%s rate %.17g %.17g %.17g %.17g\n", name, mu, 0.3, v, e.rate(mu, 0.3, v));
      std::printf("%s drate_dv %.17g %.17g %.17g %.17g\n", name, mu, 0.3, v, e.drate_dv(mu, 0.3, v));
    }
  }
}

}  // namespace

int main() {
  steady("constant", fr::Constant{0.45});
  steady("power", fr::Power{0.3, 0.2, 0.3});
  steady("midi", fr::Midi{0.38, 0.64, 0.279});
  evolution("length-free", fr::LengthFree{2.5});
  evolution("slip-controlled", fr::SlipControlled{0.02});
  evolution("mixed", fr::Mixed{0.02, 2.5});
  evolution("mixed0", fr::Mixed{0.0, 2.5});
  const fr::RateStateParams p{0.01, 0.015, 1e-3, 1.0, 0.6};
  for (double V : {1e-6, 1e-3, 0.5, 2.0})
    for (double theta : {1e-4, 1e-2, 1.0, 30.0}) {
      std::printf("rate-state mu %.17g %.17g %.17g\n", V, theta, p.mu(V, theta));
      std::printf("rate-state mu_classic %.17g %.17g %.17g\n", V, theta, p.mu_classic(V, theta));
      std::printf("aging rate %.17g %.17g %.17g\n", V, theta, fr::Aging{}.rate(V, theta, p));
      std::printf("slip rate %.17g %.17g %.17g\n", V, theta, fr::Slip{}.rate(V, theta, p));
    }
  for (double v : {0.0, 1e-3, 0.5, 2.0})
    std::printf("mixed dinverse_time %.17g %.17g\n", v, fr::Mixed{0.02, 2.5}.dinverse_time(v));
  for (double mu : {0.55, 0.6, 0.7})
    for (double psi : {0.5, 0.6, 0.75}) {
      std::printf("logarithmic slip_rate %.17g %.17g %.17g\n", mu, psi,
                  fr::slip_rate(fr::RateStateForm::logarithmic, 0.01, 1e-3, mu, psi));
      std::printf("regularized slip_rate %.17g %.17g %.17g\n", mu, psi,
                  fr::slip_rate(fr::RateStateForm::regularized, 0.01, 1e-3, mu, psi));
    }
  for (double H : {2.0, 12.0})
    for (double P : {1e-3, 1e-2})
      std::printf("granular relaxation_time %.17g %.17g %.17g\n", H, P, fr::relaxation_time(1.1, H, 1.0, 1.0, P));
  return 0;
}
