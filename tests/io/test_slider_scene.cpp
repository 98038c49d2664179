// SPDX-License-Identifier: MIT
// gouge::io's slider scene reader and the params.json reader: keys into the library's structs, a params.json's
// law as scene keys, and the errors' key, value and allowed.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <variant>

#include "gouge/friction/granular.hpp"
#include "gouge/io/errors.hpp"
#include "gouge/io/params.hpp"
#include "gouge/io/slider_scene.hpp"

using namespace gouge;

TEST_CASE("slider scene: the defaults, a power law by --set, and the help text naming every key", "[io]") {
  io::Config cfg = io::Config::load(std::nullopt, {"friction.law=\"power\"", "friction.mu0=0.25", "slider.C=2"});
  const io::SliderScene sc = io::read_slider_scene(cfg);
  CHECK(sc.mode == io::SliderScene::Mode::single);
  CHECK(sc.mu_s == 0.6);
  const auto* power = std::get_if<friction::Power>(&sc.law.steady);
  REQUIRE(power != nullptr);
  CHECK(power->mu0 == 0.25);
  nlohmann::json j;
  io::add_law(j, sc);
  CHECK(j["law"]["name"] == "power");
  CHECK(j["C"] == 2.0);
  const std::string help = io::slider_keys_help();
  for (const char* key : {"slider.C", "friction.law", "friction.evolution", "solver.method", "output.samples"})
    CHECK(help.find(key) != std::string::npos);
}

TEST_CASE("slider scene: a value not allowed names its key; ranges are the slider's validate()", "[io]") {
  io::Config cfg = io::Config::load(std::nullopt, {"slider.mode=\"sideways\""});
  try {
    (void)io::read_slider_scene(cfg);
    FAIL("no InputError");
  } catch (const io::InputError& e) {
    CHECK(e.key() == "slider.mode");
    CHECK(e.value() == "\"sideways\"");
  }
  io::Config typo = io::Config::load(std::nullopt, {"slider.CC=1"});
  CHECK_THROWS_AS(io::read_slider_scene(typo), io::InputError);
}

namespace {
const std::string steady = "\"mu0\": 0.3, \"s\": 0.2, \"phi\": 0.4";
}

TEST_CASE("params: a slip-controlled law gives the evolution, k and the steady law as scene keys", "[io]") {
  const io::ParamsLaw p = io::parse_params_law(
      "{\"relaxation\": {\"model\": \"slip-controlled\", \"k\": 0.17, \"k_err\": 0.02, \"why\": \"fit\"}, " + steady + "}",
      "p.json");
  CHECK(p.source["schema"] == "relaxation");
  CHECK(p.source["model"] == "slip-controlled");
  CHECK(p.source["k"] == 0.17);
  CHECK_FALSE(p.source.contains("c"));
  CHECK(p.overrides == std::vector<std::string>{"friction.evolution=\"slip-controlled\"", "friction.law=\"power\"",
                                                "friction.mu0=0.3", "friction.s=0.2", "friction.phi=0.4", "layer.k=0.17"});
  CHECK(p.message.find("why: fit") != std::string::npos);
}

TEST_CASE("params: the legacy schema is the time-controlled law of its top-level c", "[io]") {
  const io::ParamsLaw p = io::parse_params_law("{\"c\": 1.5, " + steady + "}", "p.json");
  CHECK(p.source["schema"] == "legacy");
  CHECK(p.source["model"] == "time-controlled");
  CHECK(p.overrides.front() == "friction.evolution=\"length-free\"");
  CHECK(p.overrides.back() == "layer.c=1.5");
}

TEST_CASE("params: malformed files name the key, the value and what is allowed", "[io]") {
  const auto key_of = [](const std::string& text) {
    try {
      (void)io::parse_params_law(text, "p.json");
    } catch (const io::InputError& e) {
      return e.key() + " | " + e.value();
    }
    return std::string("no error");
  };
  CHECK(key_of("{relaxation") == "params | 'p.json'");
  CHECK(key_of("[1, 2]") == "params | [1,2]");
  CHECK(key_of("{\"relaxation\": {\"c\": 1.0}, " + steady + "}") == "relaxation.model | missing");
  CHECK(key_of("{\"relaxation\": {\"model\": \"aging\"}, " + steady + "}") == "relaxation.model | \"aging\"");
  CHECK(key_of("{\"relaxation\": {\"model\": \"mixed\", \"k\": 0.1}, " + steady + "}") == "relaxation.c | missing");
  CHECK(key_of("{\"relaxation\": {\"model\": \"slip-controlled\", \"k\": 0}, " + steady + "}") == "relaxation.k | 0");
  CHECK(key_of("{\"c\": 1.0, \"c_err\": -1, " + steady + "}") == "c_err | -1");
  CHECK(key_of("{\"c\": 1.0, \"mu0\": 0.3, \"s\": 0.2}") == "phi | missing");
  CHECK(key_of("{\"c\": 1.0, " + steady + ", \"power_fit\": {\"well_determined\": false}}") ==
        "power_fit.well_determined | false");
  CHECK_THROWS_AS(io::read_params_law("/nonexistent/params.json"), io::InputError);
}

TEST_CASE("params: without a model, only the steady law is read when asked", "[io]") {
  const std::string text = "{\"relaxation\": {\"model\": null, \"why\": \"too few cases\"}, " + steady + "}";
  CHECK_THROWS_AS(io::parse_params_law(text, "p.json"), io::InputError);
  const io::ParamsLaw p = io::parse_params_law(text, "p.json", /*require_model=*/false);
  CHECK(p.source["model"].is_null());
  CHECK(p.source["mu0"] == 0.3);
  CHECK(p.overrides.empty());
}

TEST_CASE("slider scene: --params gives a physical scene its law (tau from c by eq. 6)", "[io]") {
  const auto dir = std::filesystem::temp_directory_path() / "gouge_test_io_params";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "params.json") << "{\"c\": 2.0, " + steady + "}";
  std::ofstream(dir / "scene.toml") << "[block]\nM = \"2 kg\"\nstiffness = \"2 kN/m\"\nN = \"50 N\"\n"
                                       "[layer]\nH = \"5 mm\"\nP = \"10 kPa\"\nd = \"1 mm\"\nm = \"1.4 mg\"\n";
  io::SliderInputs in{(dir / "scene.toml").string(), {}, (dir / "params.json").string()};
  nlohmann::json source;
  std::string message;
  io::Config cfg = io::load_slider_config(in, {}, source, message);
  const io::SliderScene sc = io::read_slider_scene(cfg);
  nlohmann::json j;
  io::add_law(j, sc);
  const double Omega = std::sqrt(2e3 / 2.0);
  const double tau = 2.0 * (5e-3 / 1e-3) * std::sqrt(1.4e-6 / (1e4 * 1e-3));  // eq. 6, SI
  CHECK(j["C"].get<double>() == Approx(Omega * tau).epsilon(1e-12));
  CHECK(source["c"] == 2.0);
  CHECK(message.find("time-controlled") != std::string::npos);
  std::filesystem::remove_all(dir);
}
