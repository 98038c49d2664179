// SPDX-License-Identifier: MIT
// gouge::io's inputs of `gouge fit`: a sweep table and a steady shear run read back, bad files refused.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "gouge/io/errors.hpp"
#include "gouge/io/fit_inputs.hpp"

namespace fs = std::filesystem;

TEST_CASE("fit inputs: a sweep table with empty cells, and a cell that is not a number", "[io]") {
  const auto dir = fs::temp_directory_path() / "gouge_test_io_fit_table";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "sweep.csv") << "case,V2,P,tau\na,1e-3,1e-3,5.5\nb,3e-3,,6\n";
  const gouge::io::SweepTable t = gouge::io::read_sweep_table(dir / "sweep.csv");
  CHECK(t.columns.count("tau") == 1);
  REQUIRE(t.rows.size() == 2);
  CHECK(t.rows[0].id == "a");
  CHECK(t.rows[0].at("tau") == 5.5);
  CHECK(std::isnan(t.rows[1].at("P")));
  std::ofstream(dir / "bad.csv") << "case,V2\na,fast\n";
  CHECK_THROWS_AS(gouge::io::read_sweep_table(dir / "bad.csv"), gouge::io::InputError);
  std::ofstream(dir / "other.csv") << "x,V2\n1,2\n";
  CHECK_THROWS_AS(gouge::io::read_sweep_table(dir / "other.csv"), gouge::io::InputError);
  CHECK_THROWS_AS(gouge::io::read_sweep_table(dir / "none.csv"), gouge::io::InputError);
  fs::remove_all(dir);
}

TEST_CASE("fit inputs: a steady run's point, with the batch-means error over the steady part", "[io]") {
  const auto dir = fs::temp_directory_path() / "gouge_test_io_fit_steady";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "summary.json") << R"({"complete": true, "inertial_number": 1e-3, "mu_mean": 0.35,
                                           "transient_strain": 1.0, "seed": 3})";
  std::ofstream series(dir / "series.csv");
  series << "t,mu,strain\n";
  for (int i = 0; i < 40; ++i) series << i << ',' << (i < 10 ? 9.0 : 0.3 + 0.01 * (i % 2)) << ',' << 0.1 * i << '\n';
  series.close();
  const gouge::io::SteadyRun run = gouge::io::read_steady_run(dir);
  CHECK(run.point.I == 1e-3);
  CHECK(run.point.mu == 0.35);
  CHECK(run.point.mu_err > 0.0);
  CHECK(run.point.mu_err < 0.01);  // the transient (mu = 9) is left out
  CHECK(run.provenance["seed"] == 3);
  std::ofstream(dir / "summary.json") << R"({"complete": false})";
  CHECK_THROWS_AS(gouge::io::read_steady_run(dir), gouge::io::InputError);
  fs::remove_all(dir);
}
