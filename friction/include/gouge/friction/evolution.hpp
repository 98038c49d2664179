// SPDX-License-Identifier: MIT
// Evolution laws for the transient friction coefficient: the length-free law of Hatano (2009).
#pragma once

namespace gouge::friction {

// Length-free evolution law (Hatano 2009, eq. 9, corrected):
//   dmu/dt = -(mu - mu_ss) / tau.
// The paper prints dmu/dt = -tau (mu - mu_ss). That is a typo: tau is a time, so only 1/tau gives
// a rate, and the paper's own solution (eq. 12, mu = (mu_s - mu_d) exp(-t/tau) + mu_d) solves the
// 1/tau form. The law holds no state: it maps (mu, mu_ss) to dmu/dt.
struct LengthFree {
  double tau = 1.0;  // relaxation time [time units of the caller], > 0

  [[nodiscard]] constexpr double rate(double mu, double mu_ss) const { return -(mu - mu_ss) / tau; }
  // d(rate)/d(mu) and d(rate)/d(mu_ss), for Jacobians.
  [[nodiscard]] constexpr double drate_dmu() const { return -1.0 / tau; }
  [[nodiscard]] constexpr double drate_dmu_ss() const { return 1.0 / tau; }
};

}  // namespace gouge::friction
