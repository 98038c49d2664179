// SPDX-License-Identifier: MIT
// The readers of LAMMPS output: fix ave/time tables, the per-step phases of the step deck, the shear import
// with its steady averages, and log.lammps.
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>

#include "gouge/analysis/fits.hpp"
#include "gouge/friction/granular.hpp"
#include "gouge/lammps/errors.hpp"
#include "gouge/lammps/import.hpp"
#include "gouge/lammps/log.hpp"
#include "gouge/lammps/table.hpp"

using namespace gouge;

TEST_CASE("table: comments skipped, nan read as NaN, a second appended run replaces the first", "[lammps]") {
  std::istringstream in(
      "# Time-averaged data for fix phase\n# TimeStep v_slip v_mu v_H\n"
      "10 0 0.25 3.0\n11 5e-06 0.2491 2.95\n"
      "5 0 0.30 3.1\n6 1e-05 nan 3.1\n7 2e-05 0.31 inf\n");
  const lammps::Table t = lammps::read_table(in, 3);
  REQUIRE(t.step == std::vector<std::int64_t>{5, 6, 7});
  CHECK(t.rows[0] == std::vector<double>{0.0, 0.30, 3.1});
  CHECK(std::isnan(t.rows[1][1]));
  try {
    lammps::require_finite(t);
    FAIL("no NonFiniteValue");
  } catch (const lammps::NonFiniteValue& e) {
    CHECK(e.step == 6);
  }
}

TEST_CASE("table: a row with the wrong number of values names its line", "[lammps]") {
  std::istringstream in("# header\n0 0.0 0.3\n");
  try {
    (void)lammps::read_table(in, 3);
    FAIL("no TableError");
  } catch (const lammps::TableError& e) {
    CHECK(e.line == 2);
    CHECK(e.values == 2);
    CHECK(e.expected == 3);
    CHECK_THAT(e.what(), Catch::Contains("values after the step"));
  }
}

TEST_CASE("phase: one row per step from the start, or a typed error", "[lammps]") {
  std::istringstream ok("# phase\n1841 0 0.249 2.952\n1842 5e-06 0.2491 2.9520\n1843 1e-05 0.2493 2.9519\n");
  const experiments::StepSeries s = lammps::read_phase(ok, 2);
  CHECK(s.slip == std::vector<double>{0.0, 5e-06, 1e-05});
  CHECK(s.mu == std::vector<double>{0.249, 0.2491, 0.2493});
  CHECK(s.H == std::vector<double>{2.952, 2.9520, 2.9519});

  std::istringstream short_phase("0 0.0 0.3 3.0\n1 0.0 0.3 3.0\n");
  try {
    (void)lammps::read_phase(short_phase, 5);
    FAIL("no IncompleteOutput");
  } catch (const lammps::IncompleteOutput& e) {
    CHECK(e.found == 2);
    CHECK(e.expected == 6);
  }
  std::istringstream gap("0 0.0 0.3 3.0\n1 0.0 0.3 3.0\n3 0.0 0.3 3.0\n");
  try {
    (void)lammps::read_phase(gap, 2);
    FAIL("no StepSequenceError");
  } catch (const lammps::StepSequenceError& e) {
    CHECK(e.row == 3);
    CHECK(e.step == 3);
    CHECK(e.expected == 2);
  }
}

TEST_CASE("shear import: the series, its steady averages with batch-means errors, the inertial number", "[lammps]") {
  // 41 samples every 100 steps at V = 1e-3, dt = 0.05, H0 = 3: strain = V t / H0; mu alternates 0.3 +- 0.05.
  const double V = 1e-3, dt = 0.05, H0 = 3.0, P = 1e-3, m = 1.0;
  std::ostringstream text;
  text.precision(17);
  text << "# Time-averaged data for fix series\n";
  std::vector<double> mu_steady;
  double H_sum = 0.0;
  for (int k = 0; k <= 40; ++k) {
    const double t = 100.0 * k * dt, slip = V * t, strain = slip / H0;
    const double mu = 0.3 + (k % 2 ? 0.05 : -0.05), H = H0 + 0.001 * k;
    if (strain >= 0.01) mu_steady.push_back(mu), H_sum += H;
    text << 100 * k << ' ' << t << ' ' << slip << ' ' << V << ' ' << mu << ' ' << H << ' ' << strain << " 3.5 1e-4\n";
  }
  const lammps::ShearRun run = lammps::shear_run(4050, 100);  // the last sample is at step 4000
  std::istringstream in(text.str());
  const lammps::ShearImport imp = lammps::import_shear(in, run, {V, P, m}, 0.01);
  REQUIRE(imp.series.rows.size() == 41);
  const auto n = static_cast<std::int64_t>(mu_steady.size());
  REQUIRE(n >= 20);
  CHECK(imp.steady.samples == n);
  double mu_mean = 0.0;
  for (double v : mu_steady) mu_mean += v / static_cast<double>(n);
  CHECK(imp.steady.mu.mean == Approx(mu_mean).epsilon(1e-14));
  CHECK(imp.steady.mu.std == Approx(0.05).epsilon(0.05));  // a near-even count of +-0.05
  REQUIRE(imp.steady.mu.err.has_value());
  CHECK(*imp.steady.mu.err == Approx(analysis::batch_mean(mu_steady, 10).std_error).epsilon(1e-12));
  CHECK(imp.steady.H.mean == Approx(H_sum / static_cast<double>(n)).epsilon(1e-14));
  CHECK(imp.steady.contacts_per_particle.mean == Approx(3.5).epsilon(1e-14));
  CHECK(imp.steady.inertial_number == friction::inertial_number(V, imp.steady.H.mean, 1.0, m, P));

  std::istringstream cut(text.str().substr(0, text.str().find("\n3900 ")));
  try {
    (void)lammps::import_shear(cut, run, {V, P, m}, 0.01);
    FAIL("no IncompleteOutput");
  } catch (const lammps::IncompleteOutput& e) {
    CHECK(e.found == 3800);
    CHECK(e.expected == 4000);
  }
}

namespace {
// Cut from the log.lammps of tests/cli/experiments_tiny.toml exported by `gouge dem export-lammps` and run by
// Debian's LAMMPS (29 Sep 2021 - Update 2) on one rank: the second and the last runs of the deck, each
// shortened to a few thermo rows, a warning put into the first block, and the last run cut off before its end.
constexpr const char* sample_log = R"(LAMMPS (29 Sep 2021 - Update 2)
OMP_NUM_THREADS environment is not set. Defaulting to 1 thread. (src/comm.cpp:98)
  using 1 OpenMP thread(s) per MPI task
run             614
Per MPI rank memory allocation (min/avg/max) = 10.73 | 10.73 | 10.73 Mbytes
Step Time v_mu v_H v_cpa CPU 
    1227        61.35   0.13780099    3.0042619    3.6585366            0 
    1300           65   0.14228436    2.9987031    3.7926829  0.000764931 
WARNING: One or more atoms are time integrated more than once (src/modify.cpp:289)
    1841        92.05   0.24895822     2.952082    3.8780488  0.006764414 
Loop time of 0.00676669 on 1 procs for 614 steps with 114 atoms

Performance: 391990882.393 tau/day, 90738.630 timesteps/s
99.9% CPU use with 1 MPI tasks x 1 OpenMP threads
run             614
Per MPI rank memory allocation (min/avg/max) = 10.73 | 10.73 | 10.73 Mbytes
Step Time v_mu v_H v_cpa CPU 
    4291       214.55   0.18446306    3.0431602    1.8292683            0 
    4300          215   0.14888819    3.0426045    1.8292683  0.000130284 
)";
}  // namespace

TEST_CASE("log: version, per run the thermo table and the loop time, a cut-off run kept unfinished", "[lammps]") {
  std::istringstream in(sample_log);
  const lammps::Log log = lammps::read_log(in);
  CHECK(log.version == "29 Sep 2021 - Update 2");
  REQUIRE(log.runs.size() == 2);
  const lammps::ThermoRun& a = log.runs[0];
  CHECK(a.columns == std::vector<std::string>{"Step", "Time", "v_mu", "v_H", "v_cpa", "CPU"});
  REQUIRE(a.rows.size() == 3);  // the warning line is not a row
  CHECK(a.rows[2] == std::vector<double>{1841, 92.05, 0.24895822, 2.952082, 3.8780488, 0.006764414});
  CHECK(a.finished);
  CHECK(a.loop_seconds == 0.00676669);
  CHECK(a.procs == 1);
  CHECK(a.steps == 614);
  CHECK(a.atoms == 114);
  const lammps::ThermoRun& b = log.runs[1];
  CHECK_FALSE(b.finished);
  CHECK(b.rows.size() == 2);
  CHECK(std::isnan(b.loop_seconds));
  CHECK(log.last_finished() == &a);
  CHECK(log.total_seconds() == 0.00676669);
  CHECK(log.total_steps() == 614);

  std::istringstream empty("");
  const lammps::Log none = lammps::read_log(empty);
  CHECK(none.version.empty());
  CHECK(none.runs.empty());
  CHECK(none.last_finished() == nullptr);
}
