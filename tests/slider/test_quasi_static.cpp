// SPDX-License-Identifier: MIT
// The quasi-static spring-slider: rsfmodel's published velocity-step case (jrleeman/rsfmodel, tests/rsf_tests.py,
// an independent code: scipy's odeint on the same equations) to the digits it publishes, the laws and forms
// against each other, the length-free law's closed form, the load-point histories, bad input.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "helpers.hpp"

using namespace gouge::slider;
namespace fr = gouge::friction;

namespace {

// rsfmodel's TestDeiterichOneStateVar: mu0 = 0.6, a = 0.005, b = 0.01, D_c = 10, k = 1e-3, v = v_ref = 1, the
// load point at 1 until t = 10 and at 10 from then on, the aging (Dieterich) law, the logarithmic form.
QuasiStatic rsfmodel_case(fr::RateStateForm form = fr::RateStateForm::logarithmic) {
  QuasiStatic q;
  q.law = RateStateLaw{form, 0.005, 0.6, 1.0, {StateVariable{fr::Aging{}, 0.01, 10.0}}};
  q.k = 1e-3;
  q.v_init = 1.0;
  q.load = velocity_steps({0.0, 10.0}, {1.0, 10.0});
  return q;
}

// v = V* exp((mu - psi)/a) amplifies an error of mu by v/a = 7000 at the peak, so its 8 published decimals
// (35.26869330) need mu to 1e-12: rtol = 1e-13 (the converged value is 35.2686933075 with every method).
Tolerances tight(double rtol = 1e-13) {
  Tolerances t;
  t.rtol = rtol;
  t.atol = 1e-2 * rtol;
  return t;
}

// numpy.testing.assert_almost_equal(actual, desired, 8): |actual - desired| < 1.5e-8.
bool almost_equal_8(double actual, double desired) { return std::abs(actual - desired) < 1.5e-8; }

template <class F>
std::size_t arg_max(const std::vector<QuasiStaticSample>& s, F f) {
  return static_cast<std::size_t>(
      std::max_element(s.begin(), s.end(), [&](const auto& a, const auto& b) { return f(a) < f(b); }) - s.begin());
}
template <class F>
std::size_t arg_min(const std::vector<QuasiStaticSample>& s, F f) {
  return static_cast<std::size_t>(
      std::min_element(s.begin(), s.end(), [&](const auto& a, const auto& b) { return f(a) < f(b); }) - s.begin());
}

}  // namespace

TEST_CASE("rsfmodel's velocity step, t = 0 ... 40 by 0.01: its extremes and their indices to 8 digits",
          "[slider][quasi-static]") {
  const Method m = GENERATE(Method::cvode_bdf, Method::cvode_adams, Method::gsl_msbdf, Method::gsl_rk8pd);
  INFO("method " << name(m));
  const std::vector<double> times = uniform_times(40.0, 0.01);
  REQUIRE(times.size() == 4001);
  const QuasiStaticResult r = solve(rsfmodel_case(), times, m, tight());
  REQUIRE(r.samples.size() == 4001);
  CHECK(r.restarts == 1);
  const auto& s = r.samples;
  auto mu = [](const QuasiStaticSample& x) { return x.mu; };
  auto theta = [](const QuasiStaticSample& x) { return x.theta[0]; };
  auto v = [](const QuasiStaticSample& x) { return x.v; };
  CHECK(arg_max(s, mu) == 1129);
  CHECK(almost_equal_8(s[arg_max(s, mu)].mu, 0.60784356));
  CHECK(arg_min(s, mu) == 1322);
  CHECK(almost_equal_8(s[arg_min(s, mu)].mu, 0.58362349));
  CHECK(arg_max(s, theta) == 0);
  CHECK(almost_equal_8(s[arg_max(s, theta)].theta[0], 10.0));
  CHECK(arg_min(s, theta) == 1282);
  CHECK(almost_equal_8(s[arg_min(s, theta)].theta[0], 0.51710192));
  CHECK(arg_max(s, v) == 1231);
  CHECK(almost_equal_8(s[arg_max(s, v)].v, 35.26869330));
  CHECK(arg_min(s, v) == 0);
  CHECK(almost_equal_8(s[arg_min(s, v)].v, 1.0));
}

TEST_CASE("rsfmodel's velocity step, t = 0 ... 40 by 1: the friction it publishes to 8 digits", "[slider][quasi-static]") {
  const std::vector<double> mu_true{0.6,        0.6,        0.6,        0.6,        0.6,        0.6,        0.6,
                                    0.6,        0.6,        0.6,        0.6,        0.60720485, 0.60186637, 0.5840091,
                                    0.58563096, 0.58899543, 0.58998186, 0.58879751, 0.58803412, 0.58825653, 0.58858313,
                                    0.58860319, 0.58848625, 0.58844431, 0.58847472, 0.58849913, 0.58849522, 0.58848506,
                                    0.58848348, 0.58848674, 0.5884883,  0.58848756, 0.58848677, 0.5884868,  0.58848711,
                                    0.58848718, 0.5884871,  0.58848704, 0.58848706, 0.58848708, 0.58848708};
  const QuasiStaticResult r = solve(rsfmodel_case(), uniform_times(40.0, 1.0), Method::cvode_bdf, tight());
  REQUIRE(r.samples.size() == mu_true.size());
  for (std::size_t i = 0; i < mu_true.size(); ++i) {
    INFO("t = " << r.samples[i].t);
    CHECK(almost_equal_8(r.samples[i].mu, mu_true[i]));
  }
  // The new steady state: mu_ss(10) = mu0 + (a - b) ln 10.
  CHECK(r.samples.back().mu == Approx(0.6 + (0.005 - 0.01) * std::log(10.0)).margin(1e-7));
}

TEST_CASE("quasi-static: the regularized form is the logarithmic one to exp(-2 mu/a)", "[slider][quasi-static]") {
  const std::vector<double> times = uniform_times(40.0, 0.5);
  const auto a = solve(rsfmodel_case(fr::RateStateForm::logarithmic), times, Method::cvode_bdf, tight());
  const auto b = solve(rsfmodel_case(fr::RateStateForm::regularized), times, Method::cvode_bdf, tight());
  for (std::size_t i = 0; i < times.size(); ++i) {
    CHECK(std::abs(a.samples[i].mu - b.samples[i].mu) < 1e-9);
    CHECK(std::abs(a.samples[i].v - b.samples[i].v) < 1e-7 * a.samples[i].v);
  }
}

TEST_CASE("quasi-static: two state variables with the second's b = 0 are the one-state model", "[slider][quasi-static]") {
  QuasiStatic two = rsfmodel_case();
  std::get<RateStateLaw>(two.law).states.push_back(StateVariable{fr::Slip{}, 0.0, 3.0});
  const std::vector<double> times = uniform_times(40.0, 1.0);
  const auto a = solve(rsfmodel_case(), times, Method::cvode_bdf, tight());
  const auto b = solve(two, times, Method::cvode_bdf, tight());
  for (std::size_t i = 0; i < times.size(); ++i) CHECK(std::abs(a.samples[i].mu - b.samples[i].mu) < 1e-9);
  CHECK(b.samples.back().theta[1] == Approx(3.0 / 10.0).epsilon(1e-6));  // steady at v = 10
}

TEST_CASE("quasi-static: every law settles at its steady state after a step; slip and aging differ in between",
          "[slider][quasi-static]") {
  // k = 1e-2: at rsfmodel's k = 1e-3 (twice k_c = (b - a)/D_c) the slip law runs away after a tenfold step
  // (v diverges near t = 11.4), as the slip law does for large steps (Gu et al. 1984).
  const std::vector<double> times = uniform_times(200.0, 1.0);
  QuasiStatic aging = rsfmodel_case();
  aging.k = 1e-2;
  QuasiStatic slip = aging;
  std::get<RateStateLaw>(slip.law).states[0].law = fr::Slip{};
  const auto ra = solve(aging, times, Method::cvode_bdf, tight());
  const auto rs = solve(slip, times, Method::cvode_bdf, tight());
  const double mu_ss = 0.6 + (0.005 - 0.01) * std::log(10.0);
  CHECK(ra.samples.back().mu == Approx(mu_ss).margin(1e-8));
  CHECK(rs.samples.back().mu == Approx(mu_ss).margin(1e-8));
  CHECK(rs.samples.back().v == Approx(10.0).epsilon(1e-6));
  CHECK(std::abs(ra.samples[12].mu - rs.samples[12].mu) > 1e-4);
  // The slip follows the load point in the long run: the spring's extension settles.
  CHECK(rs.samples.back().load_point == Approx(10.0 + 190.0 * 10.0));
}

TEST_CASE("quasi-static length-free law, constant mu_ss: the closed form of the step", "[slider][quasi-static]") {
  // mu' = k (V - v) and mu' = -(mu - mu_d)/tau give v = V + (mu - mu_d)/(k tau); starting at mu = mu_d (steady
  // at v_init), the step leaves mu = mu_d and v jumps to V at once. With a table ramp the rhs is continuous.
  QuasiStatic q;
  q.law = LengthFreeLaw{fr::Constant{0.5}, 2.0, 1.0};
  q.k = 0.1;
  q.v_init = 1.0;
  q.load = velocity_steps({0.0, 5.0}, {1.0, 3.0});
  const auto r = solve(q, uniform_times(10.0, 0.5), Method::cvode_bdf, tight());
  for (const auto& s : r.samples) {
    CHECK(s.mu == Approx(0.5).margin(1e-12));
    CHECK(s.v == Approx(s.t < 5.0 ? 1.0 : 3.0).epsilon(1e-12));
    CHECK(s.slip == Approx(s.load_point).epsilon(1e-9));
  }
  // Power law: mu follows mu_ss(kappa v) after the step, exponentially; at the end it is steady at V = 3.
  q.law = LengthFreeLaw{fr::Power{0.3, 0.2, 0.3}, 2.0, 1.0};
  q.load = velocity_steps({0.0, 5.0}, {1.0, 3.0});
  const auto p = solve(q, uniform_times(200.0, 1.0), Method::cvode_bdf, tight());
  CHECK(p.samples.front().mu == Approx(0.5).margin(1e-12));
  CHECK(p.samples.back().mu == Approx(0.3 + 0.2 * std::pow(3.0, 0.3)).margin(1e-8));
  CHECK(p.samples.back().v == Approx(3.0).epsilon(1e-6));
}

TEST_CASE("quasi-static slide-hold-slide: aging heals during the hold, the peak grows with ln(hold)",
          "[slider][quasi-static]") {
  QuasiStatic q = rsfmodel_case();
  q.load = slide_hold_slide(1.0, 50.0, {10.0, 100.0, 1000.0});
  const auto& lp = q.load;
  REQUIRE(lp.t.size() == 7);
  CHECK(lp.velocity(55.0) == 0.0);
  CHECK(lp.velocity(65.0) == 1.0);
  CHECK(lp.displacement(70.0) == Approx(50.0 + 10.0));
  const double t_end = lp.t.back() + 50.0;
  const auto r = solve(q, uniform_times(t_end, 0.25), Method::cvode_bdf, tight());
  CHECK(r.restarts == 6);
  // The peak after each hold above the steady friction at V = 1 (mu0).
  std::vector<double> peaks;
  for (std::size_t h = 0; h < 3; ++h) {
    const double t0 = lp.t[2 * h + 2], t1 = t0 + 50.0;
    double peak = 0.0;
    for (const auto& s : r.samples)
      if (s.t >= t0 && s.t <= t1) peak = std::max(peak, s.mu);
    peaks.push_back(peak - 0.6);
  }
  CHECK(peaks[0] > 0.0);
  CHECK(peaks[1] > peaks[0]);
  CHECK(peaks[2] > peaks[1]);
}

TEST_CASE("quasi-static: bad input names the field", "[slider][quasi-static][errors]") {
  auto field_of = [](const QuasiStatic& q, Method m = Method::cvode_bdf) {
    try {
      (void)solve(q, {0.0, 1.0}, m, Tolerances{});
    } catch (const InvalidParameter& e) {
      return e.field();
    }
    return std::string("(none)");
  };
  QuasiStatic q = rsfmodel_case();
  CHECK(field_of(q, Method::analytic) == "solver.method");
  q.k = 0;
  CHECK(field_of(q) == "slider.k");
  q = rsfmodel_case();
  q.v_init = 0;
  CHECK(field_of(q) == "slider.v_init");
  q = rsfmodel_case();
  q.load = velocity_steps({0.0, 5.0, 5.0}, {1.0, 2.0, 3.0});
  CHECK(field_of(q) == "load_point.t");
  q.load = velocity_steps({0.0, 5.0}, {1.0, -2.0});
  CHECK(field_of(q) == "load_point.V");
  q.load = velocity_steps({0.0, 5.0}, {1.0});
  CHECK(field_of(q) == "load_point.V");
  q = rsfmodel_case();
  std::get<RateStateLaw>(q.law).states.clear();
  CHECK(field_of(q) == "friction.states");
  q = rsfmodel_case();
  std::get<RateStateLaw>(q.law).states[0].D_c = 0;
  CHECK(field_of(q) == "friction.D_c");
  q.law = LengthFreeLaw{fr::Constant{0.5}, 0.0, 1.0};
  CHECK(field_of(q) == "friction.tau");
}
