// SPDX-License-Identifier: MIT
// gouge::io's LAMMPS deck directories: export_lammps writes the deck, data file, run.sh, README and export.json of
// a prepared tiny layer and refuses what a deck does not run by key; import_lammps reads LAMMPS's output (here
// written by hand in LAMMPS's fix ave/time layout, so no LAMMPS is needed) into series.csv + summary.json, or for
// a velocity step into records.json + request.json, and names the file that is missing, cut short or blown up.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>

#include "gouge/dem/errors.hpp"
#include "gouge/io/errors.hpp"
#include "gouge/io/lammps_export.hpp"

namespace fs = std::filesystem;
using gouge::io::InputError;
using nlohmann::json;

namespace {

fs::path fresh_dir(const std::string& name) {
  const auto dir = fs::temp_directory_path() / ("gouge_test_io_lammps_" + name);
  fs::remove_all(dir);
  return dir;
}

json json_of(const fs::path& p) {
  std::ifstream in(p);
  return json::parse(in);
}

std::string text_of(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The tiny layer of the CLI tests (about 80 grains, a compression of 300 time units) at P with a sliding rule.
gouge::io::LammpsExportRequest tiny(const fs::path& out, std::vector<std::string> more = {},
                                    const std::string& rule = "linear_history", const std::string& P = "1e-3") {
  gouge::io::LammpsExportRequest r;
  r.overrides = {"geometry.L=4.0", "geometry.H=3.0", "loading.P=" + P, "preparation.max_time=300.0",
                 "contact.sliding_rule=" + rule};
  r.overrides.insert(r.overrides.end(), more.begin(), more.end());
  r.out = out;
  return r;
}

// A shear series as the deck's fix ave/time writes it: "step t slip V mu H strain contacts ke", every
// sample_every steps up to last; mu = 0.3 + 0.01 (row mod 2), H = 3.
void write_series(const fs::path& file, const json& e, std::int64_t last, bool blow_up = false) {
  std::ofstream s(file);
  s << "# Time-averaged data for fix series\n# TimeStep v_t v_slip v_V v_mu v_H v_strain v_z v_ke\n";
  const double dt = e.at("dt").get<double>(), V = e.at("V").get<double>(), H0 = e.at("H0").get<double>();
  for (std::int64_t k = 0, n = 0; k <= last; k += e.at("sample_every").get<std::int64_t>(), ++n) {
    const double t = static_cast<double>(k) * dt;
    s << k << ' ' << t << ' ' << V * t << ' ' << V << ' '
      << (blow_up && n == 2 ? "nan"
          : n % 2           ? "0.31"
                            : "0.3")
      << " 3 " << V * t / H0 << " 4 1e-6\n";
  }
}

// The notes among notes and warnings.
std::vector<std::string> notes_of(const std::vector<std::string>& all) {
  std::vector<std::string> n;
  for (const auto& s : all)
    if (s.rfind("note: ", 0) == 0) n.push_back(s);
  return n;
}

}  // namespace

TEST_CASE("lammps export: a shear scene's deck directory, and its series read back", "[io][lammps]") {
  const auto dir = fresh_dir("shear");
  std::vector<std::string> notes;
  const auto x = gouge::io::export_lammps(tiny(dir, {"run.steps=300", "run.sample_every=100"}),
                                          [&](const std::string& n) { notes.push_back(n); });
  for (const char* f : {"in.gouge", "data.gouge", "run.sh", "README", "export.json"}) CHECK(fs::exists(dir / f));
  CHECK(notes_of(notes).empty());
  CHECK((fs::status(dir / "run.sh").permissions() & fs::perms::owner_exec) != fs::perms::none);
  const json e = json_of(dir / "export.json");
  CHECK(e["format"] == "gouge-lammps-export-1");
  CHECK(e["kind"] == "shear");
  CHECK(e["shear_steps"] == 300);
  CHECK(e["grains"].get<std::size_t>() == x.grains);
  CHECK(e["wall_grains"].get<std::size_t>() == x.wall_grains);
  CHECK(e["H0"].get<double>() == x.H0);
  CHECK(x.total_steps == 300);
  CHECK(x.realizations == 0);
  CHECK(x.lammps_command == "mpirun -np 1 lmp -in in.gouge -log log.lammps -screen none");
  CHECK(text_of(dir / "README").find(gouge::io::lammps_then_text(false, ".")) != std::string::npos);

  // Before LAMMPS ran: the series is missing.
  CHECK_THROWS_WITH(gouge::io::import_lammps(dir, dir / "imp"), Catch::Contains("series.lammps' does not exist"));
  write_series(dir / "series.lammps", e, 200);  // cut short
  CHECK_THROWS_WITH(gouge::io::import_lammps(dir, dir / "imp"), Catch::Contains("ends at step 200"));
  write_series(dir / "series.lammps", e, 300, /*blow_up=*/true);
  CHECK_THROWS_AS(gouge::io::import_lammps(dir, dir / "imp"), gouge::dem::PhysicsFailure);
  CHECK_FALSE(fs::exists(dir / "imp"));
  write_series(dir / "series.lammps", e, 300);
  const auto imp = gouge::io::import_lammps(dir, dir / "imp");
  CHECK_FALSE(imp.step);
  CHECK(imp.count == 4);
  CHECK(imp.out == dir / "imp");
  std::ifstream csv(dir / "imp" / "series.csv");
  std::string header, row;
  std::getline(csv, header);
  CHECK(header == "t,slip,V,mu,H,strain,step,contacts_per_particle,kinetic_energy");
  int rows = 0;
  while (std::getline(csv, row)) ++rows;
  CHECK(rows == 4);
  const json s = json_of(dir / "imp" / "summary.json");
  CHECK(s["engine"] == "lammps");
  CHECK(s["steady_samples"] == 4);
  CHECK(s["mu_mean"].get<double>() == Approx(0.305));
  CHECK(s["H_mean"].get<double>() == Approx(3.0));
  CHECK(imp.mu_mean == s["mu_mean"].dump());

  // A second export into the same directory needs overwrite, and removes the import's files.
  CHECK_THROWS_WITH(gouge::io::export_lammps(tiny(dir, {"run.steps=300"})), Catch::Contains("already holds an export"));
  auto again = tiny(dir, {"run.steps=300"});
  again.overwrite = true;
  (void)gouge::io::export_lammps(again);
  CHECK_FALSE(fs::exists(dir / "series.lammps"));
  fs::remove_all(dir);
}

TEST_CASE("lammps export: what a deck does not run is refused by its key, before anything is written", "[io][lammps]") {
  const auto dir = fresh_dir("refused");
  auto paper = tiny(dir, {"run.steps=100"}, "paper");
  try {
    (void)gouge::io::export_lammps(paper);
    FAIL("the paper's sliding rule was exported");
  } catch (const InputError& e) {
    CHECK(e.key() == "contact.sliding_rule");
    CHECK(e.value() == "paper");
    CHECK(e.allowed() == "linear_history");
  }
  try {
    (void)gouge::io::export_lammps(tiny(dir, {"step.V1=1e-3", "step.V2=1e-2", "step.branch=true"}));
    FAIL("a branching step was exported");
  } catch (const InputError& e) {
    CHECK(e.key() == "step.branch");
  }
  auto ranks = tiny(dir, {"run.steps=100"});
  ranks.np = 0;
  CHECK_THROWS_WITH(gouge::io::export_lammps(ranks), Catch::Contains("--np = 0"));
  CHECK_FALSE(fs::exists(dir));
  std::vector<std::string> notes;
  (void)gouge::io::export_lammps(tiny(dir, {"run.steps=100", "output.profile=true"}),
                                 [&](const std::string& n) { notes.push_back(n); });
  REQUIRE(notes_of(notes).size() == 1);
  CHECK(notes_of(notes)[0].rfind("note: output.profile", 0) == 0);
  fs::remove_all(dir);
}

TEST_CASE("lammps export: a velocity step's phases read back into records.json", "[io][lammps]") {
  const auto dir = fresh_dir("step");
  const auto x = gouge::io::export_lammps(
      tiny(dir,
           {"step.V1=1e-3", "step.V2=1e-2", "step.V_prepare=1e-2", "step.prepare_strain=0.2", "step.wait_tau=0.5",
            "step.record_tau=1.0", "step.samples=10", "step.realizations=1"},
           "linear_history", "1e-2"));
  CHECK(x.realizations == 1);
  const json e = json_of(dir / "export.json");
  REQUIRE(e["kind"] == "velocity-step");
  CHECK(text_of(dir / "README").find("gouge dem step --refit .") != std::string::npos);
  CHECK_THROWS_WITH(gouge::io::import_lammps(dir, {}), Catch::Contains("wait_1.lammps' does not exist"));
  const double dt = e["dt"].get<double>();
  const auto phase = [&](const std::string& name, std::int64_t steps, double V, double mu) {
    std::ofstream f(dir / name);
    f << "# TimeStep v_slip v_mu v_H\n";
    for (std::int64_t k = 0; k <= steps; ++k) f << 1000 + k << ' ' << V * dt * static_cast<double>(k) << ' ' << mu << " 3\n";
  };
  phase("wait_1.lammps", e["step"]["wait_steps"].get<std::int64_t>(), 1e-3, 0.3);
  phase("record_1.lammps", e["step"]["record_steps"].get<std::int64_t>() - 1, 1e-2, 0.4);  // one row short
  CHECK_THROWS_WITH(gouge::io::import_lammps(dir, {}), Catch::Contains("record_1.lammps' has"));
  phase("record_1.lammps", e["step"]["record_steps"].get<std::int64_t>(), 1e-2, 0.4);
  const auto imp = gouge::io::import_lammps(dir, {});
  CHECK(imp.step);
  CHECK(imp.count == 1);
  CHECK(imp.V1 == 1e-3);
  CHECK(imp.V2 == 1e-2);
  const json r = json_of(dir / "records.json");
  REQUIRE(r["records"].size() == 1);
  CHECK(r["engine"] == "lammps");
  CHECK(r["tau_guess"] == e["step"]["tau_guess"]);
  CHECK(r["records"][0]["mu_before"].get<double>() == Approx(0.3));
  for (const json& mu : r["records"][0]["mu"]) CHECK(mu.get<double>() == Approx(0.4));
  CHECK(json_of(dir / "request.json")["overrides"] == e["overrides"]);
  fs::remove_all(dir);
}

TEST_CASE("lammps import: a directory that is not an export is refused by name", "[io][lammps]") {
  const auto dir = fresh_dir("not_export");
  CHECK_THROWS_WITH(gouge::io::import_lammps(dir, {}), Catch::Contains("is not a directory"));
  fs::create_directories(dir);
  CHECK_THROWS_WITH(gouge::io::import_lammps(dir, {}), Catch::Contains("export.json' does not exist"));
  std::ofstream(dir / "export.json") << "{";
  CHECK_THROWS_WITH(gouge::io::import_lammps(dir, {}), Catch::Contains("is not valid JSON"));
  std::ofstream(dir / "export.json") << R"({"format": "other"})";
  CHECK_THROWS_WITH(gouge::io::import_lammps(dir, {}), Catch::Contains("format = 'other' is not known"));
  fs::remove_all(dir);
}
