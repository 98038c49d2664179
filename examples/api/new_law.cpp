// SPDX-License-Identifier: MIT
// API example (a): a steady-state law defined in your own code, run on the slider with CVODE.
//
// Problem: the dimensionless spring-block of Hatano (2009) (docs/theory.md),
//     x' = v,   v' = -x - mu,   mu' = -(mu - mu_ss(I)) / C,   I = kappa v,
//     x(0) = -mu_s, v(0) = 0, mu(0) = mu_s,
// with C = 1, mu_s = 0.6, kappa = 1 and a steady law that gouge does not ship: the linear law
//     mu_ss(I) = mu0 + b I,   mu0 = 0.3, b = 0.2.
// A law is a small value type satisfying gouge::friction::SteadyLaw (a name, mu_ss, dmu_ss_dI) plus a
// validate_law overload in the law's namespace (found by argument-dependent lookup), which the solver
// calls to check the parameters before a solve.
//
// Check: the linear law is the built-in Power law with phi = 1, so both must stop at the same time (to the
// tolerances), and the frictional work must equal the released spring energy (x0^2 - x_stop^2)/2.
// Expected output (GCC 12, SUNDIALS 6.4; the last digits of the differences vary with the platform):
//     linear law (user type): stop s = 3.858812041, slip = 0.459284407
//     power law, phi = 1:     stop s = 3.858812041, |difference| = 0.00e+00   (must be < 1e-7)
//     energy balance: work - released = -8.65e-11                             (must be < 1e-7)
//     slip bracket: 0.169732 (mu_ss = 0.5) < 0.459284 < 0.509197 (mu_ss = 0.3)
//     new_law: ok
// Arguments: none (it runs in well under a second; --quick is accepted and changes nothing).
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string_view>

#include <gouge/friction/steady.hpp>
#include <gouge/slider/slider.hpp>

// [snippet:law]
namespace mylab {

// mu_ss = mu0 + b I: a rate-strengthening law linear in the inertial number I >= 0; for I < 0 (a solver's
// trial step at the end of a slip) the rest value mu0 with slope 0, as every gouge law does.
struct Linear {
  static constexpr std::string_view name = "linear";
  double mu0 = 0.3;  // friction at rest [-]
  double b = 0.2;    // slope dmu_ss/dI [-]
  [[nodiscard]] double mu_ss(double I) const { return I > 0.0 ? mu0 + b * I : mu0; }
  [[nodiscard]] double dmu_ss_dI(double I) const { return I > 0.0 ? b : 0.0; }
};
static_assert(gouge::friction::SteadyLaw<Linear>);

// Called by SpringBlock::validate() before every solve.
inline void validate_law(const Linear& law) {
  if (!(law.mu0 >= 0.0) || !(law.b >= 0.0)) throw std::invalid_argument("Linear: mu0 and b must be >= 0");
}

}  // namespace mylab
// [/snippet:law]

int main() {
  namespace gs = gouge::slider;
  gs::Tolerances tol;
  tol.rtol = 1e-10;
  tol.atol = 1e-13;
  // [snippet:solve]
  const gs::SpringBlock<mylab::Linear> block{/*C=*/1.0, /*mu_s=*/0.6, /*kappa=*/1.0, mylab::Linear{0.3, 0.2}};
  const gs::Result r = gs::solve(block, gs::Method::cvode_bdf, tol);
  std::printf("linear law (user type): stop s = %.9f, slip = %.9f\n", r.stop_time, r.slip);
  // [/snippet:solve]

  const gs::SpringBlock<gouge::friction::Power> same{1.0, 0.6, 1.0, {0.3, 0.2, 1.0}};
  const gs::Result p = gs::solve(same, gs::Method::cvode_bdf, tol);
  const double diff = std::abs(r.stop_time - p.stop_time);
  std::printf("power law, phi = 1:     stop s = %.9f, |difference| = %.2e\n", p.stop_time, diff);
  const double balance = r.work - r.energy_released;
  std::printf("energy balance: work - released = %.2e\n", balance);

  bool ok = r.status == gs::Status::stopped && diff < 1e-7 && std::abs(r.slip - p.slip) < 1e-7 && std::abs(balance) < 1e-7;
  // While it slips, 0.3 <= mu_ss <= 0.3 + 0.2 kappa v_max < 0.5, so the slip lies between those of the constant
  // laws mu_d = 0.5 (more friction, shorter) and mu_d = 0.3 (longer), both from the closed form (eqs. 11-12).
  const gs::Result lo = gs::solve(gs::SpringBlock<gouge::friction::Constant>{1.0, 0.6, 1.0, {0.3}}, gs::Method::analytic,
                                  tol);
  const gs::Result hi = gs::solve(gs::SpringBlock<gouge::friction::Constant>{1.0, 0.6, 1.0, {0.5}}, gs::Method::analytic,
                                  tol);
  ok = ok && 0.3 + 0.2 * r.v_max < 0.5 && r.slip < lo.slip && r.slip > hi.slip;
  std::printf("slip bracket: %.6f (mu_ss = 0.5) < %.6f < %.6f (mu_ss = 0.3)\n", hi.slip, r.slip, lo.slip);
  std::printf(ok ? "new_law: ok\n" : "new_law: WRONG ANSWER\n");
  return ok ? 0 : 1;
}
