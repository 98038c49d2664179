// SPDX-License-Identifier: MIT
// gouge::io's sweep runs: --shard read, the finished cases' fit.json collected into sweep.csv, a case log's last
// line, and the case processes (a stand-in executable records its arguments and fails or succeeds on cue).
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "gouge/io/errors.hpp"
#include "gouge/io/sweep_run.hpp"
#include "scratch.hpp"

using namespace gouge;
namespace fs = std::filesystem;

namespace {

fs::path fresh(const std::string& name) { return io::test::scratch_dir("sweep_run_" + name); }

std::string text(const fs::path& p) {
  std::ifstream is(p);
  std::stringstream s;
  s << is.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("parse_shard: i/n with 0 <= i < n, anything else refused naming --shard", "[io][sweep_run]") {
  CHECK(io::parse_shard("0/4") == std::pair<int, int>{0, 4});
  CHECK(io::parse_shard("3/4") == std::pair<int, int>{3, 4});
  for (const char* bad : {"4/4", "-1/2", "1", "a/b", "0/0"}) {
    try {
      (void)io::parse_shard(bad);
      FAIL("no InputError for " << bad);
    } catch (const io::InputError& e) {
      CHECK(std::string(e.what()) == "--shard '" + std::string(bad) + "' is not i/n with 0 <= i < n (e.g. --shard 0/4)");
    }
  }
}

TEST_CASE("collect_sweep: one row per finished case, sorted, absent numbers as empty cells", "[io][sweep_run]") {
  const fs::path dir = fresh("collect");
  fs::create_directories(dir / "cases" / "c1");
  fs::create_directories(dir / "cases" / "c0");
  fs::create_directories(dir / "cases" / "c2");  // not finished: no fit.json
  std::ofstream(dir / "cases" / "c1" / "fit.json")
      << R"({"V2": 0.01, "tau": 12.5, "scene": {"geometry": {"H": 6}}, "jackknife": {"Dc_H_err": 0.25}})";
  std::ofstream(dir / "cases" / "c0" / "fit.json") << R"({"V2": 0.001, "mu2": "text", "scene": {"geometry": {}}})";
  CHECK(io::collect_sweep(dir) == 2);
  std::istringstream table(text(dir / "sweep.csv"));
  std::string header, row0, row1, extra;
  std::getline(table, header), std::getline(table, row0), std::getline(table, row1);
  CHECK_FALSE(std::getline(table, extra));
  const std::size_t columns = 1 + io::sweep_table_columns().size() + 1 + io::sweep_jackknife_columns().size();
  CHECK(static_cast<std::size_t>(std::count(header.begin(), header.end(), ',')) == columns - 1);
  CHECK(header.rfind("case,V1,V2,P,H,", 0) == 0);
  CHECK(header.find(",tau_peak_err,H_target,jk_Dc_mu_err,jk_Dc_H_err,") != std::string::npos);
  CHECK(row0.rfind("c0,,0.001,", 0) == 0);
  CHECK(row1.rfind("c1,,0.01,", 0) == 0);
  CHECK(static_cast<std::size_t>(std::count(row1.begin(), row1.end(), ',')) == columns - 1);
  CHECK(row1.find(",6,,0.25,,,") != std::string::npos);  // H_target, then jk_Dc_mu_err empty, jk_Dc_H_err
  CHECK(row0.find(",0,,,,,") != std::string::npos);      // no geometry.H: 0

  std::ofstream(dir / "cases" / "c1" / "fit.json") << "{not json";
  CHECK_THROWS_AS(io::collect_sweep(dir), io::InputError);
  CHECK_THROWS_WITH(io::collect_sweep(dir / "none"), Catch::Contains("no cases/ directory"));
  fs::remove_all(dir);
}

TEST_CASE("last_log_line: the last non-empty line without the command line's prefix", "[io][sweep_run]") {
  const fs::path dir = fresh("log");
  std::ofstream(dir / "a.txt") << "progress\ngouge: error: key 'x' = 1 is not allowed\n\n";
  std::ofstream(dir / "b.txt") << "gouge: failure: the layer blew up\n";
  std::ofstream(dir / "c.txt") << "plain\nlast words\n";
  CHECK(io::last_log_line(dir / "a.txt") == "key 'x' = 1 is not allowed");
  CHECK(io::last_log_line(dir / "b.txt") == "the layer blew up");
  CHECK(io::last_log_line(dir / "c.txt") == "last words");
  CHECK(io::last_log_line(dir / "missing.txt").empty());
  fs::remove_all(dir);
}

TEST_CASE("run_sweep_cases: a process per case, its log, resume, failures and a fatal status", "[io][sweep_run]") {
  const fs::path dir = fresh("run");
  // The stand-in for `gouge dem step`: records its arguments and CI, writes fit.json unless a case's value says
  // otherwise (V2=3: exit 3; V2=2: exit 2, the fatal status).
  const fs::path exe = dir / "fake_gouge.sh";
  std::ofstream(exe)
      << "#!/bin/sh\n"
         "out=''; prev=''\n"
         "for a in \"$@\"; do [ \"$prev\" = --out ] || [ \"$prev\" = --resume ] && out=$a; prev=$a; done\n"
         "echo \"$* CI=$CI\" > \"$out/args.txt\"\n"
         "case \"$*\" in *V2=3*) echo 'gouge: failure: blew up'; exit 3;; *V2=2*) echo 'gouge: error: bad'; exit 2;; esac\n"
         "echo '{}' > \"$out/fit.json\"\n";
  fs::permissions(exe, fs::perms::owner_all);
  io::Sweep sweep;
  sweep.scene = dir / "step.toml";
  sweep.grid.fixed = {{"loading.P", "0.01"}};
  sweep.grid.axes = {{"step.V2", {"1", "3", "4"}}};
  sweep.cases = experiments::expand(sweep.grid);
  io::SweepProcessOptions o;
  o.executable = exe;
  o.jobs = 2;
  o.threads = 3;
  std::vector<experiments::SweepProgress> reports;
  const auto record = [&](const experiments::SweepProgress& p) { reports.push_back(p); };
  const fs::path out = dir / "out";
  const experiments::SweepOutcome first = io::run_sweep_cases(sweep, "grid.toml", out, o, record);
  CHECK_FALSE(first.stopped);
  REQUIRE(first.failed.size() == 1);
  CHECK(first.failed[0].first.id == sweep.cases[1].id);
  CHECK(first.failed[0].second == 3);
  CHECK(text(out / "sweep.request.json").find("\"sweep\": \"grid.toml\"") != std::string::npos);
  const fs::path c0 = out / "cases" / sweep.cases[0].id;
  CHECK(fs::exists(c0 / "fit.json"));
  CHECK(text(c0 / "args.txt") == "dem step " + sweep.scene.string() + " --set loading.P=0.01 --set step.V2=1 --out " +
                                     c0.string() + " --threads 3 CI=1\n");
  CHECK(io::last_log_line(out / "cases" / sweep.cases[1].id / "log.txt") == "blew up");
  CHECK_FALSE(reports.empty());
  CHECK(reports.back().done == 3);
  CHECK(reports.back().failed == 1);

  // Rerun: the finished cases are skipped; the failed case with a checkpoint is resumed, not restarted.
  const fs::path c1 = out / "cases" / sweep.cases[1].id;
  std::ofstream(c1 / "step.checkpoint") << "x";
  std::ofstream(c1 / "request.json") << "{}";
  const experiments::SweepOutcome second = io::run_sweep_cases(sweep, "grid.toml", out, o, record);
  CHECK(second.skipped == 2);
  CHECK(text(c1 / "args.txt") == "dem step --resume " + c1.string() + " --threads 3 CI=1\n");

  // A case ending with the fatal status stops the sweep and names the case.
  sweep.grid.axes = {{"step.V2", {"2"}}};
  sweep.cases = experiments::expand(sweep.grid);
  const experiments::SweepOutcome fatal = io::run_sweep_cases(sweep, "grid.toml", dir / "out2", o, record);
  CHECK(fatal.stopped);
  CHECK(fatal.fatal_case.id == sweep.cases[0].id);
  CHECK(fatal.fatal_status == 2);
  fs::remove_all(dir);
}
