// SPDX-License-Identifier: MIT
// Every evolution law (one typed body over the list of laws): relaxation towards mu_ss, evenness in v, the
// Jacobian's partial derivatives against central differences, the relaxation slip; then the limits of the
// mixed law and the run-time choice AnyLaw.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "gouge/friction/any_law.hpp"

using namespace gouge::friction;

namespace {
template <class E>
E sample_law();
template <>
LengthFree sample_law<LengthFree>() {
  return {2.0};
}
template <>
SlipControlled sample_law<SlipControlled>() {
  return {0.05};
}
template <>
Mixed sample_law<Mixed>() {
  return {0.05, 2.0};
}

// The rate's partial derivatives by central differences.
template <class E>
double fd_mu(const E& e, double mu, double mss, double v) {
  const double h = 1e-6;
  return (e.rate(mu + h, mss, v) - e.rate(mu - h, mss, v)) / (2 * h);
}
template <class E>
double fd_mss(const E& e, double mu, double mss, double v) {
  const double h = 1e-6;
  return (e.rate(mu, mss + h, v) - e.rate(mu, mss - h, v)) / (2 * h);
}
template <class E>
double fd_v(const E& e, double mu, double mss, double v) {
  const double h = 1e-6 * v;
  return (e.rate(mu, mss, v + h) - e.rate(mu, mss, v - h)) / (2 * h);
}
}  // namespace

#define EVOLUTION_LAWS LengthFree, SlipControlled, Mixed

TEMPLATE_TEST_CASE("evolution law relaxes mu towards mu_ss and is even in v", "[friction][evolution]", EVOLUTION_LAWS) {
  const TestType law = sample_law<TestType>();
  for (double v : {1e-6, 1e-2, 0.3, 1.0, 30.0}) {
    INFO("v = " << v);
    CHECK(law.rate(0.5, 0.5, v) == 0.0);
    CHECK(law.rate(0.7, 0.5, v) < 0.0);  // above steady state: mu falls
    CHECK(law.rate(0.3, 0.5, v) > 0.0);  // below: mu rises
    CHECK(law.rate(0.7, 0.5, -v) == law.rate(0.7, 0.5, v));
    // Linear in mu - mu_ss with the slope drate_dmu, which is minus drate_dmu_ss.
    CHECK(law.rate(0.7, 0.5, v) == Approx(law.drate_dmu(v) * 0.2).epsilon(1e-14));
    CHECK(law.drate_dmu_ss(v) == -law.drate_dmu(v));
  }
  for (double mu : {0.3, 0.9}) CHECK(std::isfinite(law.rate(mu, 0.5, 0.0)));
}

TEMPLATE_TEST_CASE("evolution law derivatives match central differences", "[friction][evolution]", EVOLUTION_LAWS) {
  const TestType law = sample_law<TestType>();
  for (double v : {1e-3, 0.05, 1.0, 20.0})
    for (double mu : {0.35, 0.8}) {
      INFO("v = " << v << ", mu = " << mu);
      const double mss = 0.5;
      CHECK(law.drate_dmu(v) == Approx(fd_mu(law, mu, mss, v)).epsilon(1e-7));
      CHECK(law.drate_dmu_ss(v) == Approx(fd_mss(law, mu, mss, v)).epsilon(1e-7));
      CHECK(law.drate_dv(mu, mss, v) == Approx(fd_v(law, mu, mss, v)).epsilon(1e-6).margin(1e-12));
      // Odd in v: the derivative in v changes sign with v (the law depends on |v|).
      CHECK(law.drate_dv(mu, mss, -v) == Approx(-law.drate_dv(mu, mss, v)));
    }
}

TEMPLATE_TEST_CASE("evolution law: mu - mu_ss decays by e over the relaxation slip", "[friction][evolution]",
                   EVOLUTION_LAWS) {
  // At a constant slip rate v the law is dmu/d(slip) = -(mu - mu_ss) / D(v): integrating over the slip D(v)
  // with RK4 must leave (mu - mu_ss) e^{-1} of the start.
  const TestType law = sample_law<TestType>();
  for (double v : {0.01, 1.0, 10.0}) {
    const double D = law.relaxation_slip(v), mss = 0.4;
    REQUIRE(D > 0.0);
    const int n = 2000;
    const double dt = D / v / n;
    double mu = 0.9;
    for (int k = 0; k < n; ++k) {
      auto f = [&](double m) { return law.rate(m, mss, v); };
      const double k1 = f(mu), k2 = f(mu + 0.5 * dt * k1), k3 = f(mu + 0.5 * dt * k2), k4 = f(mu + dt * k3);
      mu += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    INFO("v = " << v << ", D = " << D);
    CHECK((mu - mss) == Approx(0.5 * std::exp(-1.0)).epsilon(1e-10));
  }
}

TEMPLATE_TEST_CASE("evolution law lists its parameters", "[friction][evolution]", EVOLUTION_LAWS) {
  TestType law = sample_law<TestType>();
  const auto params = TestType::parameters();
  REQUIRE(params.size() >= 1);
  for (const auto& p : params) {
    CHECK(!p.name.empty());
    CHECK(!p.meaning.empty());
    CHECK(p.dimension != Dimension::none);  // a time or a length: the caller converts its units
    law.*p.value = 123.0;
    CHECK(law.*p.value == 123.0);
  }
}

TEST_CASE("each evolution law's own form", "[friction][evolution]") {
  // Length-free (eq. 8): rate 1/tau whatever v, relaxation slip tau v (eq. 3: D_c = tau V2).
  const LengthFree lf{2.0};
  CHECK(lf.rate(0.7, 0.5, 0.0) == Approx(-0.1));
  CHECK(lf.rate(0.7, 0.5, 3.0) == Approx(-0.1));
  CHECK(lf.rate(0.7, 0.5) == lf.rate(0.7, 0.5, 1.0));
  CHECK(lf.relaxation_slip(3.0) == Approx(6.0));
  // Slip-controlled: rate v / D_c, a fixed relaxation slip, no evolution at rest.
  const SlipControlled sc{0.05};
  CHECK(sc.rate(0.7, 0.5, 0.1) == Approx(-0.4));
  CHECK(sc.rate(0.7, 0.5, 0.0) == 0.0);
  CHECK(sc.drate_dmu(0.0) == 0.0);
  CHECK(sc.relaxation_slip(7.0) == 0.05);
  // One-sided v-derivative at rest (from v > 0).
  CHECK(sc.drate_dv(0.7, 0.5, 0.0) == Approx(-0.2 / 0.05));
}

TEST_CASE("the mixed law contains the length-free and the slip-controlled laws", "[friction][evolution]") {
  const double tau = 2.0, D_c = 0.05;
  const Mixed lengthfree_limit{0.0, tau}, slip_limit{D_c, 0.0}, both{D_c, tau};
  const LengthFree lf{tau};
  const SlipControlled sc{D_c};
  for (double v : {0.0, 1e-300, 1e-8, 0.01, 1.0, 1e3, -0.5}) {
    INFO("v = " << v);
    // D_c = 0: exactly the length-free law, at rest included (the 0/0 at v = 0 is taken as its limit 1/tau).
    CHECK(lengthfree_limit.rate(0.7, 0.5, v) == lf.rate(0.7, 0.5, v));
    CHECK(lengthfree_limit.drate_dmu(v) == lf.drate_dmu(v));
    CHECK(lengthfree_limit.drate_dv(0.7, 0.5, v) == 0.0);
    // tau = 0: the slip-controlled law.
    CHECK(slip_limit.rate(0.7, 0.5, v) == Approx(sc.rate(0.7, 0.5, v)).epsilon(1e-15));
    CHECK(slip_limit.drate_dv(0.7, 0.5, v) == Approx(sc.drate_dv(0.7, 0.5, v)).epsilon(1e-15));
    // In between: D = D_c + |v| tau, so the rate is below either limit's.
    CHECK(both.relaxation_slip(v) == Approx(D_c + std::abs(v) * tau));
    CHECK(std::abs(both.rate(0.7, 0.5, v)) <= std::abs(lf.rate(0.7, 0.5, v)));
    CHECK(std::abs(both.rate(0.7, 0.5, v)) <= std::abs(sc.rate(0.7, 0.5, v)) * (1 + 1e-15));
  }
  // With D_c > 0 it does not evolve at rest; fast slip approaches the length-free rate 1/tau.
  CHECK(both.rate(0.7, 0.5, 0.0) == 0.0);
  CHECK(both.rate(0.7, 0.5, 1e8) == Approx(lf.rate(0.7, 0.5, 1e8)).epsilon(1e-8));
}

TEST_CASE("AnyLaw: every law by name, visited once", "[friction][any_law]") {
  CHECK(law_names<AnySteady>() == std::array<std::string_view, 3>{"constant", "power", "midi"});
  CHECK(law_names<AnyEvolution>() == std::array<std::string_view, 3>{"length-free", "slip-controlled", "mixed"});
  for (std::string_view n : law_names<AnySteady>()) CHECK(law_name(*make_law<AnySteady>(n)) == n);
  for (std::string_view n : law_names<AnyEvolution>()) CHECK(law_name(*make_law<AnyEvolution>(n)) == n);
  CHECK_FALSE(make_law<AnySteady>("linear").has_value());
  CHECK_FALSE(make_law<AnyEvolution>("aging").has_value());  // rate-and-state has its own state: not here
  CHECK(quoted_names<AnyEvolution>() == "\"length-free\", \"slip-controlled\", \"mixed\"");

  AnyLaw law{Power{0.3, 0.2, 0.3}, SlipControlled{0.1}};
  const double r = visit([](const auto& steady, const auto& evo) { return evo.rate(0.8, steady.mu_ss(1.0), 0.2); }, law);
  CHECK(r == Approx(-(0.2 / 0.1) * (0.8 - 0.5)));

  // The parameter table reaches the fields of whichever law is held.
  AnySteady s = *make_law<AnySteady>("power");
  std::string seen;
  for_each_parameter(s, [&](std::string_view name, Dimension, std::string_view, double& value) {
    seen += std::string(name) + " ";
    value = 0.25;
  });
  CHECK(seen == "mu0 s phi ");
  CHECK(std::get<Power>(s).phi == 0.25);

  // The paper's law: length-free with Fig. 4's steady law.
  const AnyLaw paper = paper_law(1.0);
  CHECK(law_name(paper.steady) == "power");
  CHECK(law_name(paper.evolution) == "length-free");
  CHECK(std::get<Power>(paper.steady).mu_ss(1.0) == Approx(0.5));
  CHECK(paper_c == 1.0);
}

TEST_CASE("evolution_names: every law of mu, then the state laws of rate-and-state", "[friction][any_law]") {
  const std::vector<std::string> names = evolution_names();
  REQUIRE(names.size() == 5);
  CHECK(names[0] == "length-free");
  CHECK(names[2] == "mixed");
  CHECK(names[3] == "aging");
  CHECK(names[4] == "slip");
  for (const auto& n : names) CHECK((make_law<AnyEvolution>(n).has_value() != make_state_evolution(n).has_value()));
}
