// SPDX-License-Identifier: MIT
// gouge::io's run directories of `gouge dem run` (shear_run_outputs.hpp) and `gouge dem step`
// (step_run_outputs.hpp): requests written and read back, the refusals, the checkpoints, the CSV and JSON outputs.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "files.hpp"
#include "gouge/io/shear_run_outputs.hpp"
#include "gouge/io/step_records.hpp"
#include "gouge/io/step_run_outputs.hpp"

namespace io = gouge::io;
namespace ex = gouge::experiments;
namespace fs = std::filesystem;
using nlohmann::json;

using gouge::io::test::fresh_dir;
using gouge::io::test::text_of;

namespace {
gouge::dem::Scene tiny_scene() {
  gouge::dem::Scene s;
  s.L = 4.0;
  s.H = 3.0;
  s.P = 1e-2;
  return s;
}
}  // namespace

TEST_CASE("shear run directory: run options, run.json, a new run's checks, a resume's request", "[io][dem]") {
  io::Config cfg = io::Config::load(std::nullopt, {"run.steps=100", "output.profile=true", "output.snapshots=true"});
  const io::DemRunSpec spec = io::read_dem_scene(cfg);
  const ex::ShearRunOptions o = io::shear_run_options(spec, 50);
  CHECK(o.sample_every == spec.sample_every);
  CHECK(o.profile_every == spec.profile_every);
  CHECK(o.snapshot_every == spec.snapshot_every);
  CHECK(o.checkpoint_every == 50);
  io::Config plain = io::Config::load(std::nullopt, {"run.steps=10"});
  CHECK(io::shear_run_options(io::read_dem_scene(plain), 0).profile_every == 0);  // no profile asked for

  const fs::path dir = fresh_dir("shear_dir");
  CHECK_NOTHROW(io::check_shear_out(dir, false));
  const fs::path scene = fs::temp_directory_path() / "gouge_test_io_shear_scene.toml";
  std::ofstream(scene) << "[geometry]\nL = 4.0\n";
  const json info = io::shear_run_info(scene.string(), {"run.steps=100"}, 2, 50, true);
  io::start_shear_dir(dir, scene, info);
  CHECK(text_of(dir / "scene.toml") == "[geometry]\nL = 4.0\n");
  CHECK_THROWS_AS(io::check_shear_out(dir, false), io::InputError);  // holds a run
  CHECK_NOTHROW(io::check_shear_out(dir, true));
  const io::ShearRunRequest r = io::read_shear_request(dir);
  CHECK(r.info["threads"] == 2);
  CHECK(r.info["checkpoint_every"] == 50);
  CHECK(r.overrides == std::vector<std::string>{"run.steps=100"});
  REQUIRE(r.scene_file);
  CHECK(*r.scene_file == dir / "scene.toml");
  CHECK_FALSE(io::read_shear_checkpoint(dir, spec.scene));  // none yet
  std::ofstream(dir / "checkpoint.bin") << "garbage";
  CHECK_THROWS_AS(io::read_shear_checkpoint(dir, spec.scene), io::InputError);
  io::finish_shear_dir(dir);
  CHECK_FALSE(fs::exists(dir / "checkpoint.bin"));
  std::ofstream(dir / "summary.json") << "{}";
  CHECK_THROWS_WITH(io::read_shear_request(dir), Catch::Contains("already complete"));
  CHECK_THROWS_WITH(io::read_shear_request(dir / "nothing"), Catch::Contains("no run.json"));
  fs::remove_all(dir);
  fs::remove(scene);
}

TEST_CASE("shear run: the checkpoint read back for its scene only; snapshots and summary.json", "[io][dem]") {
  const gouge::dem::Scene scene = tiny_scene();
  gouge::dem::Simulation sim(scene);
  ex::ShearRunState state;
  state.H0 = sim.thickness();
  state.total_shear_steps = 10;
  state.done = 0;
  state.wall_seconds = 2.0;
  state.prepare_seconds = 0.5;
  const fs::path dir = fresh_dir("shear_ck");
  fs::create_directories(dir);
  std::ostringstream os(std::ios::binary);
  ex::save_checkpoint(os, state, sim);
  io::atomic_write(dir / "checkpoint.bin", os.str());
  const auto ck = io::read_shear_checkpoint(dir, scene);
  REQUIRE(ck);
  CHECK(ck->state.total_shear_steps == 10);
  gouge::dem::Scene other = scene;
  other.P = 2e-2;
  CHECK_THROWS_WITH(io::read_shear_checkpoint(dir, other), Catch::Contains("differs from the checkpoint's"));

  io::Config cfg = io::Config::load(std::nullopt, {"geometry.L=4", "geometry.H=3", "loading.P=1e-2", "run.steps=10",
                                                   "output.snapshots=true", "output.snapshot_format=\"xyz\""});
  const io::DemRunSpec spec = io::read_dem_scene(cfg);
  io::write_snapshot(dir, spec, ex::snapshot(sim, true, 0.0), 7);
  CHECK(fs::exists(dir / "snapshots" / "snap_000007.xyz"));
  ex::SteadyShear steady;
  steady.samples = 0;
  steady.mu.mean = std::nan("");
  steady.inertial_number = std::nan("");
  const json j = io::shear_summary_json(spec, cfg, json{{"threads", 3}, {"scene_file", "s.toml"}}, sim, state, steady);
  CHECK(j["complete"] == true);
  CHECK(j["particles"] == sim.grains());
  CHECK(j["threads"] == 3);
  CHECK(j["scene_file"] == "s.toml");
  CHECK(j["mu_mean"].is_null());  // no steady sample: null, not NaN
  CHECK(j["shear_seconds"] == 1.5);
  CHECK(j["resolved"]["geometry"]["L"] == 4.0);
  fs::remove_all(dir);
}

TEST_CASE("step run directory: request, records and checkpoint written and read back; the refusals", "[io][dem]") {
  CHECK(io::quick_step_overrides().size() == 15);
  const fs::path dir = fresh_dir("step_dir");
  const io::StepRequest req{"", {"step.samples=12"}, std::nullopt};
  io::start_step_dir(dir, req);
  const io::StepRequest back = io::read_step_request(dir, "--resume");
  CHECK(back.overrides == req.overrides);
  CHECK_FALSE(back.scene_file);
  CHECK_THROWS_WITH(io::read_step_request(dir / "x", "--refit"),
                    Catch::Contains("--refit") && Catch::Contains("no request.json"));

  ex::StepRunState state;
  state.tau_guess = 30.0;
  state.records.resize(2);
  for (auto& r : state.records) {
    r.x = {0.0, 0.1};
    r.mu = {0.3, 0.31};
    r.H = {10.0, 10.0};
  }
  io::OutputSet out(dir);
  out.write_json("records.json", io::step_records_json(state, 12.5, json{{"engine", "lammps"}}));
  out.commit();
  const io::StepRecords rec = io::read_step_records(dir, 2);
  CHECK(rec.state.records.size() == 2);
  CHECK(rec.state.tau_guess == 30.0);
  CHECK(rec.wall_seconds == 12.5);
  CHECK(rec.extra == json{{"engine", "lammps"}});
  CHECK_THROWS_WITH(io::read_step_records(dir, 3), Catch::Contains("the scene asks for 3"));
  CHECK(io::step_checkpoint_note(dir, 0, 2) == "nothing is kept: no realization was completed");
  io::save_step_checkpoint(dir, state, 4.0);
  double seconds = 0.0;
  CHECK(io::load_step_checkpoint(dir, seconds).records.size() == 2);
  CHECK(seconds == 4.0);
  CHECK_THAT(io::step_checkpoint_note(dir, 1, 2), Catch::Contains("the 1 of 2 realizations completed"));
  CHECK_THROWS_WITH(io::start_step_dir(dir, req), Catch::Contains("already holds a step run"));
  fs::remove_all(dir);
}

TEST_CASE("step outputs: the curves' columns with and without the momentum balance; fit.json", "[io][dem]") {
  ex::StepCurve c;
  c.x = {0.5, 1.5};
  c.mu = c.mu_err = c.H = c.H_err = {1.0, 2.0};
  c.wait_x = c.wait_mu = c.wait_mu_err = c.wait_H = c.wait_H_err = {3.0};
  c.realizations = 2;
  const fs::path dir = fresh_dir("step_out");
  {
    io::OutputSet out(dir);
    io::write_step_curves(out, c, 0);
    out.commit();
  }
  CHECK(text_of(dir / "step.csv") == "x,mu,mu_err,H,H_err\n0.5,1,1,1,1\n1.5,2,2,2,2\n");
  CHECK(text_of(dir / "wait.csv") == "x,mu,mu_err,H,H_err\n3,3,3,3,3\n");
  CHECK_FALSE(fs::exists(dir / "profile.csv"));
  ex::StepAnalysis a;
  a.fit.mu.D_c = 0.4;
  a.fit.mu.D_c_err = 0.1;
  a.fit.tau_mu = 40.0;
  a.jackknife.realizations = 2;
  ex::StepOptions o;
  io::Config cfg = io::Config::load(std::nullopt, {});
  io::StepProvenance from{7.0, 1, &cfg, "s.toml", {"step.V2=1e-2"}, "abc", nullptr};
  json j = io::step_fit_json(c, a, o, tiny_scene(), from);
  CHECK(j["Dc_mu"] == 0.4);
  CHECK(j["Dc_mu_err"] == 0.1);
  CHECK(j["tau"] == 40.0);
  CHECK(j["Dc_mu_slow"].is_null());  // no two-relaxation fit
  CHECK(j["run_git_revision"] == "abc");
  CHECK(j["wall_seconds"] == 7.0);
  CHECK(j["jackknife"]["Dc_mu_err"].is_null());
  CHECK_FALSE(j.contains("engine"));
  CHECK_FALSE(j.contains("Dc_mu_bottom"));  // not measured
  c.mu_bottom = c.mu_bottom_err = c.v_mean = c.v_mean_err = {0.0, 0.0};
  from.engine = "lammps";
  j = io::step_fit_json(c, a, o, tiny_scene(), from);
  CHECK(j["engine"] == "lammps");
  CHECK(j.contains("Dc_mu_bottom"));
  CHECK(j["jackknife"].contains("Dc_v_err"));
  {
    io::OutputSet out(dir);
    io::write_step_curves(out, c, 0);
    out.commit();
  }
  CHECK(text_of(dir / "step.csv").rfind("x,mu,mu_err,H,H_err,mu_bottom,mu_bottom_err,v_mean,v_mean_err\n", 0) == 0);
  fs::remove_all(dir);
}

TEST_CASE("open_shear_run and open_step_run: a new run, a run to continue, and their refusals", "[io][dem]") {
  const fs::path dir = fresh_dir("open_runs");
  const std::vector<std::string> sets{"geometry.L=4", "geometry.H=3", "run.steps=10"};
  io::ShearRunDir r = io::open_shear_run("", sets, dir.string(), "", false);
  CHECK_FALSE(r.resume);
  CHECK(r.dir == dir);
  CHECK(r.spec.scene.L == 4.0);
  CHECK_FALSE(fs::exists(dir));  // nothing is written
  io::start_shear_dir(dir, std::nullopt, io::shear_run_info("", sets, 1, 0, false));
  CHECK_THROWS_WITH(io::open_shear_run("", sets, dir.string(), "", false), Catch::Contains("already holds a dem run"));
  const io::ShearRunDir again = io::open_shear_run("", {}, "", dir.string(), false);
  CHECK(again.resume);
  CHECK(again.request.overrides == sets);
  CHECK(again.spec.scene.H == 3.0);
  CHECK_THROWS_WITH(io::open_shear_run("", {"run.steps=5"}, "", dir.string(), false), Catch::Contains("do not give"));
  fs::remove_all(dir);

  const std::vector<std::string> step_sets{"loading.V=1e-3", "step.settle_slip=0.1"};
  CHECK_THROWS_WITH(io::open_step_run("", step_sets, dir.string(), "a", "b", false), Catch::Contains("exclude each other"));
  const io::StepRunDir s = io::open_step_run("", step_sets, dir.string(), "", "", true);
  CHECK(s.request.overrides.size() == io::quick_step_overrides().size() + 2);
  CHECK(s.request.overrides.front() == io::quick_step_overrides().front());  // --quick's keys, then --set's
  CHECK(s.step.options.realizations == 4);                                   // --quick's
  CHECK(s.step.options.settle_slip == 0.1);
  CHECK(fs::exists(dir / "request.json"));
  CHECK(s.run.state.records.empty());
  const io::StepRunDir resumed = io::open_step_run("", {}, "", dir.string(), "", false);  // no checkpoint yet
  CHECK(resumed.dir == dir);
  CHECK(resumed.request.overrides == s.request.overrides);
  CHECK_THROWS_WITH(io::open_step_run("", {}, "", "", dir.string(), false), Catch::Contains("no records.json"));  // --refit
  fs::remove_all(dir);
}
