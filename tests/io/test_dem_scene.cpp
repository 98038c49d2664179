// SPDX-License-Identifier: MIT
// gouge::io's DEM readers and codecs: scene keys into dem::Scene, the [step] keys into StepOptions, the engine's
// errors named as scene keys, and the step records and checkpoint of `gouge dem step` read back as written.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "gouge/io/dem_scene.hpp"
#include "gouge/io/errors.hpp"
#include "gouge/io/step_records.hpp"

using namespace gouge;

TEST_CASE("dem scene: keys into the engine's scene, run length and outputs", "[io]") {
  io::Config cfg = io::Config::load(std::nullopt,
                                    {"geometry.L=6", "loading.P=2e-3", "run.strain=0.5", "output.profile=true"});
  const io::DemRunSpec spec = io::read_dem_scene(cfg);
  CHECK(spec.scene.L == 6.0);
  CHECK(spec.scene.P == 2e-3);
  CHECK(spec.length_kind == io::RunLength::strain);
  CHECK(spec.profile);
  CHECK(io::shear_steps(spec, 10.0) == std::llround(0.5 * 10.0 / (spec.scene.V * spec.scene.dt)));
  CHECK(io::scene_json(spec.scene)["geometry"]["L"] == 6.0);
  CHECK(io::dem_keys_help().find("loading.P") != std::string::npos);
  CHECK_FALSE(io::dem_key_note("geometry.L").empty());
}

TEST_CASE("dem scene: the engine's refusal is named as the scene key", "[io]") {
  io::Config cfg = io::Config::load(std::nullopt, {"numerics.dt=5"});
  try {
    (void)io::read_dem_scene(cfg, /*with_run=*/false);
    FAIL("no InputError");
  } catch (const io::InputError& e) {
    CHECK(e.key() == "numerics.dt");
    CHECK(e.value() == "5");
  }
  io::Config typo = io::Config::load(std::nullopt, {"geometry.LL=6"});
  CHECK_THROWS_AS(io::read_dem_scene(typo, false), io::InputError);
  io::Config no_length = io::Config::load(std::nullopt, {});
  CHECK_THROWS_AS(io::read_dem_scene(no_length), io::InputError);  // [run] needs one of strain, slip, steps
}

TEST_CASE("step scene: [step] keys, experiments::validate named as step.FIELD, unknown keys refused", "[io]") {
  const io::ResolvedStep r = io::resolve_step_scene(std::nullopt, {"step.V1=1e-4", "step.realizations=2"});
  CHECK(r.options.V1 == 1e-4);
  CHECK(r.options.realizations == 2);
  try {
    (void)io::resolve_step_scene(std::nullopt, {"step.V1=1e-3", "step.V2=1e-3"});
    FAIL("no InputError");
  } catch (const io::InputError& e) {
    CHECK(e.key().rfind("step.", 0) == 0);
  }
  CHECK_THROWS_AS(io::resolve_step_scene(std::nullopt, {"run.strain=1"}), io::InputError);  // no [run] in a step
  CHECK(io::step_keys_help().find("step.realizations") != std::string::npos);
}

TEST_CASE("step records: JSON round trip with NaN profile bins and the optional momentum balance", "[io]") {
  experiments::StepRecord r;
  r.x = {0.0, 0.1};
  r.mu = {0.3, 0.31};
  r.H = {10.0, 10.01};
  r.mu_before = 0.29;
  r.H_before = 9.99;
  r.profile = {{1.0, std::nan("")}};
  const experiments::StepRecord back = io::step_record_from_json(nlohmann::json::parse(io::step_record_json(r).dump()));
  CHECK(back.x == r.x);
  CHECK(back.mu == r.mu);
  CHECK(back.H_before == r.H_before);
  REQUIRE(back.profile.size() == 1);
  CHECK(back.profile[0][0] == 1.0);
  CHECK(std::isnan(back.profile[0][1]));
  CHECK(back.mu_bottom.empty());
  r.mu_bottom = {0.2, 0.21};
  r.v_mean = {0.5, 0.6};
  CHECK(io::step_record_from_json(io::step_record_json(r)).mu_bottom == r.mu_bottom);
}

TEST_CASE("step checkpoint: written and read back; a damaged one is an InputError", "[io]") {
  const auto dir = std::filesystem::temp_directory_path() / "gouge_test_io_checkpoint";
  std::filesystem::remove_all(dir);
  experiments::StepRecord r;
  r.x = {0.0};
  r.mu = {0.3};
  r.H = {10.0};
  nlohmann::json state{
      {"records", {io::step_record_json(r)}}, {"wall_seconds", 12.5}, {"tau_guess", 30.0}, {"has_sim", false}};
  io::save_step_checkpoint(dir, state, nullptr);
  double seconds = 0.0;
  const experiments::StepRunState back = io::load_step_checkpoint(dir, seconds);
  CHECK(seconds == 12.5);
  CHECK(back.tau_guess == 30.0);
  REQUIRE(back.records.size() == 1);
  CHECK(back.records[0].mu == r.mu);
  CHECK_FALSE(back.layer);
  std::ofstream(dir / "step.checkpoint") << "not a checkpoint";
  CHECK_THROWS_AS(io::load_step_checkpoint(dir, seconds), io::InputError);
  std::filesystem::remove_all(dir);
  CHECK_THROWS_AS(io::load_step_checkpoint(dir, seconds), io::InputError);
}
