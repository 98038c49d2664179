// SPDX-License-Identifier: MIT
// gouge::io::Config: a TOML scene with --set overrides, typed and range-checked reads, unknown keys refused, and
// the errors' key, value and allowed range as data.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "gouge/io/config.hpp"
#include "gouge/io/errors.hpp"

using gouge::io::Config;
using gouge::io::InputError;
using gouge::io::Range;

namespace {

std::filesystem::path scene_file(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("gouge_test_io_" + name + ".toml");
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST_CASE("config: a scene file, then --set overrides replacing a key and the keys below it", "[io]") {
  const auto file = scene_file("overrides", "[slider]\nC = 0.5\nv_init = 2\n[friction]\nlaw = \"power\"\nmu0 = 0.3\n");
  Config cfg = Config::load(file, {"slider.C=0.25", "friction={ law = \"linear\" }"});
  CHECK(cfg.number("slider.C", 1.0) == 0.25);
  CHECK(cfg.number("slider.v_init", 0.0) == 2.0);  // an integer is a number
  CHECK(cfg.string("friction.law", "x") == "linear");
  CHECK_FALSE(cfg.has("friction.mu0"));
  CHECK(cfg.number("absent", 7.5) == 7.5);
  CHECK(cfg.resolved().at("slider.C").given);
  CHECK_FALSE(cfg.resolved().at("absent").given);
  CHECK(cfg.used()["slider"]["C"] == 0.25);
  cfg.reject_unknown();
  std::filesystem::remove(file);
}

TEST_CASE("config: a value out of range carries key, value and allowed", "[io]") {
  Config cfg = Config::load(std::nullopt, {"slider.C=-1"});
  try {
    (void)cfg.number("slider.C", 1.0, Range::positive());
    FAIL("no InputError");
  } catch (const InputError& e) {
    CHECK(e.key() == "slider.C");
    CHECK(e.value() == "-1");
    CHECK(e.allowed() == "> 0");
    CHECK(std::string(e.what()) == "key 'slider.C' = -1 is not allowed: allowed > 0");
  }
}

TEST_CASE("config: wrong types, unknown keys, bad overrides and choices are refused", "[io]") {
  Config cfg = Config::load(std::nullopt, {"a=\"text\"", "b=3", "typo=1", "c=\"rk4\""});
  CHECK_THROWS_AS(cfg.number("a"), InputError);
  CHECK_THROWS_AS(cfg.string("b"), InputError);
  try {
    (void)cfg.choice("c", "bdf", {"bdf", "adams"});
    FAIL("no InputError");
  } catch (const InputError& e) {
    CHECK(e.key() == "c");
    CHECK(e.allowed() == "one of \"bdf\", \"adams\"");
  }
  try {
    cfg.reject_unknown();
    FAIL("no InputError");
  } catch (const InputError& e) {
    CHECK(e.key() == "typo");
  }
  CHECK_THROWS_AS(Config::load(std::nullopt, {"novalue"}), InputError);
  CHECK_THROWS_AS(Config::load(std::nullopt, {"x=1", "x=2"}), InputError);
  CHECK_THROWS_AS(Config::load(std::filesystem::path("/nonexistent/scene.toml"), {}), InputError);
  CHECK_THROWS_AS(Config::load(scene_file("bad", "x = = 1\n"), {}), InputError);
}

TEST_CASE("config: a preset's keys give way to the user's overrides of the same key, a table or a key below", "[io]") {
  using gouge::io::with_preset;
  const std::vector<std::string> preset{"step.V1=1e-3", "step.realizations=4", "geometry.L=6", "loading.P=1e-2"};
  CHECK(with_preset(preset, {}) == preset);
  CHECK(with_preset(preset, {"step.realizations=2", "geometry={ L = 4 }", "loading.P.unit=x"}) ==
        std::vector<std::string>{"step.V1=1e-3", "step.realizations=2", "geometry={ L = 4 }", "loading.P.unit=x"});
  CHECK(with_preset(preset, {"step.V=1"}) == std::vector<std::string>{"step.V1=1e-3", "step.realizations=4", "geometry.L=6",
                                                                      "loading.P=1e-2", "step.V=1"});  // not a prefix key
  Config cfg = Config::load(std::nullopt, with_preset(preset, {"step.realizations=2"}));
  CHECK(cfg.integer("step.realizations", 0) == 2);
  CHECK(cfg.number("step.V1", 0.0) == 1e-3);
  // The user's own key given twice stays an error of Config::load.
  CHECK_THROWS_AS(Config::load(std::nullopt, with_preset(preset, {"step.realizations=2", "step.realizations=3"})),
                  InputError);
}

TEST_CASE("config: quantities in SI from a string or a table, with the unit checked", "[io]") {
  Config cfg = Config::load(std::nullopt, {"block.mass=\"1.5 g\"", "block.length={ value = 2.0, unit = \"mm\" }"});
  const std::map<std::string, double> mass{{"kg", 1.0}, {"g", 1e-3}}, length{{"m", 1.0}, {"mm", 1e-3}};
  CHECK(*cfg.quantity("block.mass", mass, Range::positive()) == Approx(1.5e-3).epsilon(1e-15));
  CHECK(*cfg.quantity("block.length", length) == Approx(2e-3).epsilon(1e-15));
  CHECK_THROWS_AS(cfg.quantity("block.length", mass), InputError);
  CHECK_FALSE(cfg.quantity("block.none", mass));
}

TEST_CASE("config: the output size limit refuses an estimate above output.max_bytes", "[io]") {
  Config cfg = Config::load(std::nullopt, {"output.max_bytes=1000"});
  CHECK(gouge::io::csv_bytes(10, 5) == 900.0);
  gouge::io::limit_output_size(cfg, gouge::io::csv_bytes(10, 5), "a table");
  CHECK_THROWS_AS(gouge::io::limit_output_size(cfg, gouge::io::csv_bytes(100, 5), "a table"), InputError);
}
