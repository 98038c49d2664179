// SPDX-License-Identifier: MIT
// The block's rhs and Jacobian (on the offset state z = y - y0, spring_block.hpp): finite everywhere (I <= 0,
// tiny I), Jacobian against finite differences, the offset form against the physical equations.
#include <catch2/catch.hpp>

#include <cmath>

#include "gouge/slider/slider.hpp"

using namespace gouge::slider;
using gouge::friction::Constant;
using gouge::friction::Midi;
using gouge::friction::Power;

namespace {
template <class L>
SpringBlock<L> sample_block();
template <>
SpringBlock<Constant> sample_block<Constant>() {
  return {0.7, 0.6, 1.3, Constant{0.3}};
}
template <>
SpringBlock<Power> sample_block<Power>() {
  return {0.7, 0.6, 1.3, Power{0.3, 0.2, 0.3}};
}
template <>
SpringBlock<Midi> sample_block<Midi>() {
  return {0.7, 0.6, 1.3, Midi{0.38, 0.64, 0.279}};
}
}  // namespace

TEMPLATE_TEST_CASE("rhs and Jacobian are finite for v <= 0 and for the tiniest v > 0", "[slider][block]", Constant, Power,
                   Midi) {
  const auto b = sample_block<TestType>();
  for (double v : {-1.0, -1e-300, 0.0, 1e-300, 1e-12, 1e-3, 1.0}) {
    for (double I_eps : {0.0, 1e-6}) {
      const double y[4] = {0.1, v, -0.1, 0.1};
      double dy[4], J[16];
      b.rhs(y, dy);
      b.jacobian(y, J, I_eps);
      for (double d : dy) CHECK(std::isfinite(d));
      for (double j : J) CHECK(std::isfinite(j));
    }
  }
}

TEST_CASE("the Jacobian bound: slope taken at I_eps below it, exact above", "[slider][block]") {
  const auto b = sample_block<Power>();
  const double I_eps = 1e-6;
  double J[16];
  const double y_small[4] = {0.1, 1e-9 / b.kappa, -0.1, 0.0};
  b.jacobian(y_small, J, I_eps);
  CHECK(J[imu * 4 + iv] == Approx(b.kappa * b.law.dmu_ss_dI(I_eps) / b.evolution.tau));
  const double y_big[4] = {0.1, 1e-3 / b.kappa, -0.1, 0.0};
  b.jacobian(y_big, J, I_eps);
  CHECK(J[imu * 4 + iv] == Approx(b.kappa * b.law.dmu_ss_dI(1e-3) / b.evolution.tau));
  const double y_rest[4] = {0.1, -1e-3, -0.1, 0.0};
  b.jacobian(y_rest, J, I_eps);
  CHECK(J[imu * 4 + iv] == 0.0);  // rest extension: mu_ss flat for I <= 0
}

TEMPLATE_TEST_CASE("Jacobian matches central differences of the rhs away from I = 0", "[slider][block]", Constant, Power,
                   Midi) {
  const auto b = sample_block<TestType>();
  const double y[4] = {0.2, 0.2, -0.15, 0.05};
  double J[16];
  b.jacobian(y, J, 1e-6);
  for (std::size_t j = 0; j < 4; ++j) {
    const double h = 1e-6;
    double yp[4], ym[4], fp[4], fm[4];
    for (std::size_t k = 0; k < 4; ++k) yp[k] = ym[k] = y[k];
    yp[j] += h;
    ym[j] -= h;
    b.rhs(yp, fp);
    b.rhs(ym, fm);
    for (std::size_t i = 0; i < 4; ++i) CHECK(J[i * 4 + j] == Approx((fp[i] - fm[i]) / (2 * h)).margin(1e-8));
  }
}

TEST_CASE("the start: x'' = 0, x''' = (mu_s - mu_ss(0))/C > 0 iff the block slips", "[slider][block]") {
  auto b = sample_block<Power>();
  const State y0 = b.ode_start();
  double dy[4];
  b.rhs(y0.data(), dy);
  CHECK(dy[iv] == 0.0);
  CHECK(-dy[imu] == Approx((b.mu_s - b.law.mu_ss(0.0)) / b.evolution.tau));
  CHECK(b.slips());
  b.mu_s = 0.3;
  CHECK(!b.slips());
}

TEMPLATE_TEST_CASE("the offset state: rhs is x' = v, v' = -x - mu, mu' = rate of the physical state", "[slider][block]",
                   Constant, Power, Midi) {
  auto b = sample_block<TestType>();
  b.v_init = 0.05;
  const double z[4] = {0.2, 0.1, -0.15, 0.05};
  const State y = b.physical(z);
  CHECK(y[ix] == Approx(-b.mu_s + 0.2));
  CHECK(y[iv] == Approx(0.15));
  CHECK(y[imu] == Approx(b.mu_s - 0.15));
  CHECK(b.friction(z) == y[imu]);
  double dz[4];
  b.rhs(z, dz);
  CHECK(dz[ix] == Approx(y[iv]));
  CHECK(dz[iv] == Approx(-y[ix] - y[imu]));
  CHECK(dz[imu] == Approx(b.evolution.rate(y[imu], b.law.mu_ss(b.kappa * y[iv]), y[iv])));
  CHECK(dz[iw] == Approx(y[imu] * y[iv]));
  const State z0 = b.ode_start();
  CHECK(b.physical(z0.data()) == b.initial());
}
