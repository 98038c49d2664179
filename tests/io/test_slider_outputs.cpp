// SPDX-License-Identifier: MIT
// gouge::io's slider outputs (slider_outputs.hpp, slider_velocity_step.hpp): the --grid axes and the scan's scenes,
// the files of one slip, of cycles and of a scan, and the velocity-step scene and files.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "files.hpp"
#include "gouge/io/slider_outputs.hpp"
#include "gouge/io/slider_velocity_step.hpp"

namespace io = gouge::io;
namespace sl = gouge::slider;
namespace fs = std::filesystem;

using gouge::io::test::fresh_dir;
using gouge::io::test::text_of;

namespace {
std::string first_line(const fs::path& p) { return text_of(p).substr(0, text_of(p).find('\n')); }
}  // namespace

TEST_CASE("scan axes: KEY=v1,v2,... with every malformed or unscannable --grid named", "[io][slider]") {
  const auto axes = io::read_scan_axes({"slider.C=0.1,1,10", "slider.mu_s=0.5"}, {});
  REQUIRE(axes.size() == 2);
  CHECK(axes[0].key == "slider.C");
  CHECK(axes[0].values == std::vector<double>{0.1, 1.0, 10.0});
  auto message = [](const std::vector<std::string>& grid, const std::vector<std::string>& sets) {
    try {
      (void)io::read_scan_axes(grid, sets);
    } catch (const io::InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK_THAT(message({"slider.C"}, {}), Catch::Contains("not of the form KEY=v1,v2"));
  CHECK_THAT(message({"slider.C=1,x"}, {}), Catch::Contains("'x' is not a number"));
  CHECK_THAT(message({"slider.C=1", "slider.C=2"}, {}), Catch::Contains("given twice"));
  CHECK_THAT(message({"slider.C=1"}, {"slider.C=2"}), Catch::Contains("both by --grid and by --set"));
  CHECK_THAT(message({"solver.rtol=1e-6"}, {}), Catch::Contains("cannot be scanned"));
  CHECK_THAT(message({}, {}), Catch::Contains("at least one --grid"));
}

TEST_CASE("scan scenes: every point read and checked before a solve; scan.csv and scan.json", "[io][slider]") {
  const io::SliderInputs inputs{"", {"friction.law=\"power\""}, ""};
  const auto axes = io::read_scan_axes({"slider.C=0.5,2", "slider.mu_s=0.5,0.6"}, inputs.sets);
  const io::ScanScenes scenes = io::read_scan_scenes(inputs, axes);
  REQUIRE(scenes.points.size() == 4);
  REQUIRE(scenes.blocks.size() == 4);
  CHECK(scenes.points[1] == std::vector<double>{0.5, 0.6});  // the last axis fastest
  CHECK(scenes.blocks[1].mu_s == 0.6);
  CHECK(std::get<gouge::friction::LengthFree>(scenes.blocks[3].law.evolution).tau == 2.0);
  CHECK(scenes.first.method == sl::Method::cvode_bdf);
  CHECK_THROWS_AS(io::read_scan_scenes(inputs, io::read_scan_axes({"slider.C=0,1"}, inputs.sets)), io::InputError);
  CHECK_THROWS_AS(
      io::read_scan_scenes({"", {"friction.evolution=\"aging\""}, ""}, io::read_scan_axes({"slider.mu_s=0.7"}, {})),
      io::InputError);  // rate-and-state is not scanned
  sl::Solver solver(scenes.first.method, scenes.first.tol);
  sl::ScanResult r = sl::scan(scenes.points, scenes.blocks, solver);
  r.rows[2].failure = "a \"quoted\" reason";
  const fs::path dir = fresh_dir("scan");
  io::write_scan(dir, axes, r, scenes, inputs);
  const std::string csv = text_of(dir / "scan.csv");
  CHECK(first_line(dir / "scan.csv").rfind("slider.C,slider.mu_s,status,stop_time,slip,", 0) == 0);
  CHECK(csv.find("2,0.5,failed,") != std::string::npos);
  CHECK(csv.find("\"a 'quoted' reason\"") != std::string::npos);
  const auto j = nlohmann::json::parse(text_of(dir / "scan.json"));
  CHECK(j["solves"] == 4);
  CHECK(j["failed"] == 1);
  CHECK(j["grid"]["slider.C"] == std::vector<double>{0.5, 2.0});
  CHECK(j["overrides"] == inputs.sets);
  fs::remove_all(dir);
}

TEST_CASE("one slip and cycles: the scene's blocks, their texts and files", "[io][slider]") {
  io::Config cfg = io::Config::load(std::nullopt, {"friction.law=\"power\"", "slider.mu_s=0.6"});
  const io::SliderScene sc = io::read_slider_scene(cfg);
  CHECK(io::at_rest_text(sc) == "mu_ss(0), the friction at rest");
  CHECK(io::law_source_of(sc, nullptr).is_null());
  const sl::AnyBlock block = io::block_of(sc);
  CHECK(block.mu_s == 0.6);
  CHECK_THROWS_AS(io::rate_state_block_of(sc), io::InputError);  // length-free is not rate-and-state
  std::vector<sl::Sample> trajectory;
  const sl::Result r = sl::solve(block, sc.method, sc.tol, &trajectory, sc.samples);
  const fs::path dir = fresh_dir("single");
  const io::SliderInputs inputs{"", {"friction.law=\"power\""}, ""};
  const nlohmann::json law_source;
  io::write_single(dir, sc, r, trajectory, 0.5, {inputs, cfg, law_source});
  CHECK(first_line(dir / "trajectory.csv") == "t,x,v,mu,mu_ss");
  const auto j = nlohmann::json::parse(text_of(dir / "summary.json"));
  CHECK(j["mode"] == "single");
  CHECK(j["status"] == "stopped");
  CHECK(j["slip"] == r.slip);
  CHECK(j["samples"] == sc.samples);
  CHECK(j["law"]["name"] == "power");
  CHECK(j["wall_seconds_with_sampling"] == 0.5);

  io::Config ccfg = io::Config::load(std::nullopt, {"slider.mode=\"cycles\"", "slider.events=3"});
  const io::SliderScene cyc = io::read_slider_scene(ccfg);
  CHECK(io::samples_per_event(cyc) == 2001 / 3);
  const sl::CyclesResult c = sl::run_cycles(io::block_of(cyc), cyc.v0, cyc.events, cyc.method, cyc.tol, 0);
  const fs::path cdir = fresh_dir("cycles");
  io::write_cycles(cdir, cyc, c, {inputs, ccfg, law_source});
  CHECK(first_line(cdir / "events.csv") == "event,t_start,t_end,slip,duration,v_max,stress_drop,mu_min");
  const auto cj = nlohmann::json::parse(text_of(cdir / "summary.json"));
  CHECK(cj["events"] == 3);
  CHECK(cj["recurrence"] == Approx(c.events[1].t_start - c.events[0].t_start));
  fs::remove_all(dir);
  fs::remove_all(cdir);
}

TEST_CASE("velocity-step scene and files: one law or all, the sweep's keys checked", "[io][slider]") {
  io::Config cfg = io::Config::load(std::nullopt, {"step.points=2", "friction.tau=3"});
  const io::VelocityStepScene sc = io::read_velocity_step_scene(cfg, false);
  REQUIRE(sc.laws.size() == 1);
  CHECK(sl::law_name(sc.laws[0]) == "length-free");
  CHECK(sl::relaxation_slip(sc.laws[0], 2.0) == 6.0);
  CHECK(sc.sweep.points == 2);
  io::Config all = io::Config::load(std::nullopt, {});
  CHECK(io::read_velocity_step_scene(all, true).laws.size() == 5);
  auto message = [](const std::vector<std::string>& sets) {
    io::Config c = io::Config::load(std::nullopt, sets);
    try {
      (void)io::read_velocity_step_scene(c, false);
    } catch (const io::InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK_THAT(message({"step.ratio=1"}), Catch::Contains("step.ratio"));
  CHECK_THAT(message({"friction.tau=0"}), Catch::Contains("friction.tau"));  // validate_law's slider.C, named as here
  CHECK_THAT(message({"friction.a=0.1"}), Catch::Contains("friction.a"));    // a key of another law
  std::vector<io::VelocityStepRow> rows;
  for (auto& p : sl::velocity_step_sweep(sc.laws[0], sc.sweep)) {
    const auto fit = gouge::analysis::fit_relaxation(p.curve.slip, p.curve.mu);
    rows.push_back({"length-free", std::move(p), fit});
  }
  const fs::path dir = fresh_dir("vstep");
  io::write_velocity_step(dir, rows, cfg, false);
  CHECK(first_line(dir / "velocity_step.csv") == "evolution,V1,V2,D_fit,D_fit_err,D_expected,D_fit_over_expected,r_squared");
  std::istringstream table(text_of(dir / "velocity_step.csv"));
  std::string header, row;
  std::getline(table, header);
  std::getline(table, row);
  CHECK(row.rfind("length-free,0.001,0.01,", 0) == 0);
  CHECK(rows[0].fit.D_c / rows[0].point.D_expected == Approx(1.0).epsilon(0.01));  // D_c = tau V2 (eq. 3)
  CHECK(nlohmann::json::parse(text_of(dir / "velocity_step.json"))["compare"] == false);
  CHECK(io::velocity_step_keys_help().find("step.ratio") != std::string::npos);
  fs::remove_all(dir);
}
