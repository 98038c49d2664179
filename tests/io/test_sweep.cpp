// SPDX-License-Identifier: MIT
// gouge::io's sweep file: the grid expanded in the given order, every case's scene checked, bad keys named.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "gouge/io/errors.hpp"
#include "gouge/io/sweep.hpp"

namespace fs = std::filesystem;

namespace {

fs::path sweep_dir(const std::string& name, const std::string& sweep) {
  const auto dir = fs::temp_directory_path() / ("gouge_test_io_sweep_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "step.toml") << "[geometry]\nL = 5\nH = 4\n[step]\nV1 = 1e-4\n";
  std::ofstream(dir / "sweep.toml") << sweep;
  return dir;
}

}  // namespace

TEST_CASE("sweep: the grid's cases in the given order with the fixed keys", "[io]") {
  const auto dir = sweep_dir("read",
                             "scene = \"step.toml\"\norder = [\"loading.P\", \"step.V2\"]\n"
                             "[grid]\n\"step.V2\" = [1e-3, 3e-3]\n\"loading.P\" = [1e-3, 1e-2]\n"
                             "[set]\n\"step.realizations\" = 2\n");
  const gouge::io::Sweep s = gouge::io::read_sweep(dir / "sweep.toml");
  CHECK(s.scene == dir / "step.toml");
  REQUIRE(s.grid.axes.size() == 2);
  CHECK(s.grid.axes[0].key == "loading.P");
  CHECK(s.cases.size() == 4);
  CHECK(s.grid.fixed.size() == 1);
  CHECK(gouge::io::sweep_help().find("[grid]") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("sweep: a bad value in one case names the case and the key", "[io]") {
  const auto dir = sweep_dir("bad", "scene = \"step.toml\"\n[grid]\n\"step.V2\" = [1e-3, -1.0]\n");
  try {
    (void)gouge::io::read_sweep(dir / "sweep.toml");
    FAIL("no InputError");
  } catch (const gouge::io::InputError& e) {
    CHECK(std::string(e.what()).rfind("sweep case ", 0) == 0);
    CHECK(e.key() == "step.V2");
  }
  const auto unknown = sweep_dir("unknown", "scene = \"step.toml\"\n[grid]\n\"step.V2\" = [1e-3]\n[extra]\n");
  CHECK_THROWS_AS(gouge::io::read_sweep(unknown / "sweep.toml"), gouge::io::InputError);
  fs::remove_all(dir);
  fs::remove_all(unknown);
}
