// SPDX-License-Identifier: MIT
// API example: the paper's spring-block claim measured (Hatano 2009 eq. 13). The apparent critical slip
// distance D_c = [x(tau) + mu_s] N/(M Omega^2) is the slip made during the first relaxation time, u(s = C) in
// the slider's units (s = Omega t, so t = tau is s = C; a block that has stopped before s = C keeps its final
// slip). Against the total slip of the event, for the constant law (mu_s = 0.6, mu_d = 0.3) and Fig. 4's power
// law (mu_ss = 0.3 + 0.2 I^0.3, kappa = 1), C = 1e-4 ... 1e4.
//
// Usage: example_dc_vs_slip [--quick] [CSV]   writes the table (law,C,D_c,slip,D_c_over_slip,stop_time) to CSV
// (or stdout) and checks itself against the closed form (eqs. 11-12): D_c of the constant law to 1e-6, and the
// limits D_c / slip -> 1 for C >> 1 (the block stops before s = C) and (1/2 - 1/e) C^2 / 2 for C << 1.
//   (the constant law: u(s) = A/(1+C^2) [1 - cos s - C sin s + C^2 (1 - e^{-s/C})], slip 2A for C -> 0)
// Prints "dc_vs_slip: ok" or "dc_vs_slip: WRONG ANSWER".
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "gouge/slider/slider.hpp"

namespace fr = gouge::friction;
namespace sl = gouge::slider;

namespace {

struct Row {
  const char* law;
  double C, D_c, slip, stop_time;
};

// u(min(C, stop)) by the solver's own sampling pass (the state at s = C of the same method and tolerances).
template <class Block>
Row measure(const char* law, const Block& b, double C, sl::Solver& solver) {
  const sl::Result r = solver.solve(b);
  double D_c = r.slip;
  if (C < r.stop_time)
    sl::sample_at(b, solver.method(), solver.tolerances(), {C}, [&](const sl::Sample& s) { D_c = s.x + b.mu_s; });
  return {law, C, D_c, r.slip, r.stop_time};
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  const char* csv = nullptr;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0)
      quick = true;
    else
      csv = argv[i];
  }
  const int per_decade = quick ? 1 : 4;
  std::vector<double> Cs;
  for (int k = -4 * per_decade; k <= 4 * per_decade; ++k) Cs.push_back(std::pow(10.0, static_cast<double>(k) / per_decade));

  sl::Solver solver(sl::Method::cvode_bdf, sl::Tolerances{});
  std::vector<Row> rows;
  bool ok = true;
  for (double C : Cs) {
    const sl::SpringBlock<fr::Constant> constant{C, 0.6, 1.0, fr::Constant{0.3}};
    const Row rc = measure("constant", constant, C, solver);
    rows.push_back(rc);
    // The closed form's slip at s = C (eqs. 11-12).
    const double A = 0.3, D = 1.0 + C * C;
    const double s = std::min(C, rc.stop_time);
    const double u = A / D * (2.0 * std::pow(std::sin(0.5 * s), 2) - C * std::sin(s) - C * C * std::expm1(-s / C));
    if (!(std::abs(rc.D_c - u) <= 1e-6 * u)) {
      std::fprintf(stderr, "C = %g: D_c = %.10g, closed form %.10g\n", C, rc.D_c, u);
      ok = false;
    }
    if (C >= 10.0 && !(rc.D_c == rc.slip)) ok = false;  // stopped before s = C: D_c is the whole slip
    if (C <= 1e-3 && !(std::abs(rc.D_c / rc.slip - (0.5 - std::exp(-1.0)) * C * C / 2.0) <= 1e-2 * rc.D_c / rc.slip)) {
      std::fprintf(stderr, "C = %g: D_c / slip = %.6g, small-C limit %.6g\n", C, rc.D_c / rc.slip,
                   (0.5 - std::exp(-1.0)) * C * C / 2.0);
      ok = false;
    }
    const sl::SpringBlock<fr::Power> power{C, 0.6, 1.0, fr::Power{0.3, 0.2, 0.3}};
    rows.push_back(measure("power", power, C, solver));
  }
  FILE* out = csv ? std::fopen(csv, "w") : stdout;
  if (!out) {
    std::fprintf(stderr, "dc_vs_slip: cannot write %s\n", csv);
    return 2;
  }
  std::fprintf(out, "law,C,D_c,slip,D_c_over_slip,stop_time\n");
  for (const Row& r : rows)
    std::fprintf(out, "%s,%.6g,%.10g,%.10g,%.10g,%.10g\n", r.law, r.C, r.D_c, r.slip, r.D_c / r.slip, r.stop_time);
  if (csv) std::fclose(out);
  std::printf(ok ? "dc_vs_slip: ok\n" : "dc_vs_slip: WRONG ANSWER\n");
  return ok ? 0 : 1;
}
