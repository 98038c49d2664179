// SPDX-License-Identifier: MIT
// gouge::io's resolved scene as TOML (`gouge show`): the command a scene is for, values that read back to the same
// double, units by key, defaults commented out, and a scene checked as its command checks it.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "gouge/io/config.hpp"
#include "gouge/io/errors.hpp"
#include "gouge/io/scene_show.hpp"

using gouge::io::Config;

TEST_CASE("scene show: the command of a scene from its tables", "[io][show]") {
  CHECK(gouge::io::scene_command(Config::load(std::nullopt, {"step.V1=1e-3"}), "auto") == "dem step");
  CHECK(gouge::io::scene_command(Config::load(std::nullopt, {"loading.P=1e-3"}), "auto") == "dem run");
  CHECK(gouge::io::scene_command(Config::load(std::nullopt, {"slider.C=0.5"}), "auto") == "slider");
  CHECK(gouge::io::scene_command(Config::load(std::nullopt, {}), "auto") == "slider");
  CHECK(gouge::io::scene_command(Config::load(std::nullopt, {"step.V1=1e-3"}), "dem run") == "dem run");
}

TEST_CASE("scene show: values as TOML that reads back the same", "[io][show]") {
  using nlohmann::json;
  CHECK(gouge::io::toml_value(json(12.0)) == "12.0");
  CHECK(gouge::io::toml_value(json(0.1)) == "0.1");
  CHECK(gouge::io::toml_value(json(1e-300)) == "1e-300");
  CHECK(gouge::io::toml_value(json(12)) == "12");
  CHECK(gouge::io::toml_value(json(true)) == "true");
  CHECK(gouge::io::toml_value(json("cvode-bdf")) == "\"cvode-bdf\"");
  CHECK(gouge::io::toml_value(json{{"value", 1.5}, {"unit", "kg"}, {"si", 1.5}}) == "\"1.5 kg\"");
}

TEST_CASE("scene show: slider keys carry the slider's units", "[io][show]") {
  CHECK(gouge::io::slider_key_unit("slider.C") == "Omega tau (dimensionless)");
  CHECK(gouge::io::slider_key_unit("block.mass") == "the unit written with the value");
  CHECK(gouge::io::slider_key_unit("friction.mu0") == "dimensionless");
}

TEST_CASE("scene show: the resolved DEM scene, given keys set and defaults commented out", "[io][show]") {
  Config cfg = Config::load(std::nullopt, {"geometry.L=6.0", "run.steps=300"});
  gouge::io::read_scene_for(cfg, "dem run", {"run.steps=300"});
  const std::string t = gouge::io::resolved_toml(cfg, "dem run", "9.9.9");
  CHECK(t.rfind("# The resolved scene of `gouge dem run` (gouge 9.9.9)", 0) == 0);
  CHECK(t.find("\n[geometry]\n") != std::string::npos);
  CHECK(t.find("\nL = 6.0  # default ") != std::string::npos);
  CHECK(t.find("[d]") != std::string::npos);       // a DEM length carries its unit
  CHECK(t.find("\n# H = ") != std::string::npos);  // left to its default: commented out
  CHECK(t.find("\nsteps = 300  # no default; allowed >= 1") != std::string::npos);
}

TEST_CASE("scene show: a scene is checked as its command checks it", "[io][show]") {
  Config typo = Config::load(std::nullopt, {"slider.typo=1"});
  CHECK_THROWS_AS(gouge::io::read_scene_for(typo, "slider", {}), gouge::io::InputError);
  Config run = Config::load(std::nullopt, {"run.steps=10"});
  CHECK_THROWS_AS(gouge::io::read_scene_for(run, "dem step", {}), gouge::io::InputError);  // no [run] in a step scene
  Config ok = Config::load(std::nullopt, {"run.steps=10"});
  CHECK_NOTHROW(gouge::io::read_scene_for(ok, "dem run", {"run.steps=10"}));
}
