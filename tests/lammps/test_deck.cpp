// SPDX-License-Identifier: MIT
// The decks: their variables read back as the scene's numbers, every variable they use is defined, and the
// step deck's schedule is gouge::experiments' own.
#include <catch2/catch.hpp>

#include <map>
#include <numeric>
#include <regex>
#include <set>
#include <sstream>

#include "gouge/dem/errors.hpp"
#include "gouge/experiments/step_schedule.hpp"
#include "gouge/lammps/deck.hpp"
#include "gouge/lammps/errors.hpp"
#include "tiny_layer.hpp"

using namespace gouge;

namespace {

// "variable NAME index VALUE" lines of a deck: NAME -> VALUE.
std::map<std::string, std::string> index_variables(const std::string& deck) {
  std::map<std::string, std::string> v;
  std::istringstream in(deck);
  const std::regex re(R"(^variable\s+(\w+)\s+index\s+(\S+))");
  std::smatch m;
  for (std::string line; std::getline(in, line);)
    if (std::regex_search(line, m, re)) v[m[1]] = m[2];
  return v;
}

// Every ${name} and v_name the deck uses is defined by a `variable` line (or is the loop variable).
void check_variables_defined(const std::string& deck) {
  std::set<std::string> defined;
  std::istringstream in(deck);
  const std::regex def(R"(^variable\s+(\w+)\s)");
  std::smatch m;
  for (std::string line; std::getline(in, line);)
    if (std::regex_search(line, m, def)) defined.insert(m[1]);
  std::string code;  // the deck without its comments
  std::istringstream lines(deck);
  for (std::string line; std::getline(lines, line);) code += line.substr(0, line.find('#')) + '\n';
  const std::regex use(R"(\$\{(\w+)\}|\bv_(\w+))");
  for (auto it = std::sregex_iterator(code.begin(), code.end(), use); it != std::sregex_iterator(); ++it) {
    const std::string name = (*it)[1].matched ? (*it)[1].str() : (*it)[2].str();
    INFO("deck uses " << name);
    CHECK(defined.count(name) == 1);
  }
}

// The tiny layer with the sliding rule LAMMPS computes (the only one a deck is written for).
dem::Scene lammps_scene() {
  dem::Scene scene = experiments::test::tiny_scene();
  scene.sliding_rule = dem::SlidingRule::linear_history;
  return scene;
}

double as_double(const std::map<std::string, std::string>& v, const std::string& k) {
  INFO(k);
  REQUIRE(v.count(k) == 1);
  return std::stod(v.at(k));
}

std::int64_t as_int(const std::map<std::string, std::string>& v, const std::string& k) {
  INFO(k);
  REQUIRE(v.count(k) == 1);
  return std::stoll(v.at(k));
}

}  // namespace

TEST_CASE("shear deck round trip: the model's numbers read back exactly", "[lammps]") {
  dem::Scene scene = lammps_scene();
  scene.dt = 0.047;  // numbers whose shortest decimal text has many digits
  scene.k_t = 2.0 / 7.0;
  scene.zeta = 0.3;
  const dem::Simulation sim(scene);
  const lammps::Layer layer = lammps::layer_of(sim);
  CHECK(layer.grains == sim.grains());
  CHECK(layer.bottom_wall_grains + layer.top_wall_grains == sim.wall_grains());
  CHECK(layer.H0 == sim.thickness());
  const lammps::ShearRun run = lammps::shear_run(12345, 100);
  CHECK(run.thermo_every == 100);
  CHECK(run.last_sample() == 12300);
  const std::string deck = lammps::shear_deck(layer, run);
  const auto v = index_variables(deck);
  CHECK(as_double(v, "dt") == scene.dt);
  CHECK(as_double(v, "skin") == scene.skin);
  CHECK(as_double(v, "k") == scene.k);
  CHECK(as_double(v, "kt") == scene.k_t);
  CHECK(as_double(v, "mue") == scene.mu_e);
  CHECK(as_double(v, "zeta") == scene.zeta);
  CHECK(as_double(v, "P") == scene.P);
  CHECK(as_double(v, "L") == scene.L);
  CHECK(as_double(v, "H0") == layer.H0);
  CHECK(as_double(v, "hoff") == layer.H_offset);
  CHECK(as_int(v, "ntop") == static_cast<std::int64_t>(layer.top_wall_grains));
  CHECK(as_int(v, "steps") == 12345);
  CHECK(as_int(v, "sample") == 100);
  CHECK(v.at("data") == lammps::data_file_name);
  check_variables_defined(deck);
  CHECK_THAT(deck, Catch::Contains("file " + std::string(lammps::series_file_name)));
  CHECK_THAT(deck, Catch::Contains("pair_coeff      * * hooke ${k} ${zeta} tangential linear_history ${kt} 0.0 ${mue} "
                                   "damping velocity limit_damping"));
  CHECK_THAT(deck, Catch::Contains("written by gouge::lammps."));
  CHECK_THROWS_AS(lammps::shear_run(10, 0), dem::InvalidParameter);
}

TEST_CASE("step deck: the schedule is gouge::experiments'", "[lammps][experiments]") {
  const dem::Scene scene = lammps_scene();
  const dem::Simulation sim(scene);
  experiments::StepOptions o = experiments::test::tiny_step();
  o.log_samples = 6;
  o.wait_slip = 0.2;
  o.realizations = 3;
  const lammps::StepRun run = lammps::step_run(sim, o);
  const double tau = experiments::tau_guess(sim, o), dt = scene.dt;
  const std::vector<std::int64_t> samples = experiments::sample_steps(o, tau, dt);
  const std::int64_t record = std::accumulate(samples.begin(), samples.end(), std::int64_t{0});
  CHECK(run.schedule.tau == tau);
  CHECK(run.schedule.wait_steps == experiments::wait_steps(o, tau, dt));
  CHECK(run.schedule.samples == samples);
  CHECK(run.schedule.record_steps == record);

  const std::string deck = lammps::step_deck(lammps::layer_of(sim), run);
  const auto v = index_variables(deck);
  CHECK(as_int(v, "wait_steps") == experiments::wait_steps(o, tau, dt));
  CHECK(as_int(v, "record_steps") == record);
  CHECK(as_int(v, "prep_steps") == run.schedule.prepare_steps);
  CHECK(as_int(v, "settle_steps") == run.schedule.settle_steps);
  CHECK(as_int(v, "realizations") == 3);
  CHECK(as_double(v, "V1") == o.V1);
  CHECK(as_double(v, "V2") == o.V2);
  CHECK(as_double(v, "Vprep") == o.V_prepare);
  check_variables_defined(deck);
  CHECK(run.thermo_every == std::max<std::int64_t>(100, run.schedule.total_steps() / 200));
  CHECK(run.schedule.total_steps() ==
        run.schedule.prepare_steps + run.schedule.settle_steps + 3 * (run.schedule.wait_steps + record));
}

TEST_CASE("what a deck does not run is refused by field", "[lammps]") {
  const dem::Simulation sim(lammps_scene());
  const auto refused = [&](experiments::StepOptions o, const char* field) {
    try {
      (void)lammps::step_run(sim, o);
      FAIL("no UnsupportedOption for " << field);
    } catch (const lammps::UnsupportedOption& e) {
      CHECK(e.field == field);
      CHECK_THAT(e.what(), Catch::Contains(field) && Catch::Contains("allowed " + e.allowed));
    }
  };
  experiments::StepOptions o = experiments::test::tiny_step();
  o.branch = true;
  refused(o, "branch");
  o = experiments::test::tiny_step();
  o.ramp_tau = 2.0;
  refused(o, "ramp_tau");
  o = experiments::test::tiny_step();
  o.independent_seeds = true;
  refused(o, "independent_seeds");
  o = experiments::test::tiny_step();
  o.V2 = o.V1;  // invalid options are the experiments' error
  CHECK_THROWS_AS(lammps::step_run(sim, o), dem::InvalidParameter);
}

TEST_CASE("sliding rule: a deck is written for linear_history only, the paper's rule is refused", "[lammps]") {
  const dem::Simulation lammps_rule(lammps_scene());
  const lammps::ShearRun run = lammps::shear_run(1000, 100);
  CHECK_NOTHROW(lammps::check_exportable(lammps_rule.scene()));
  CHECK_THAT(lammps::shear_deck(lammps::layer_of(lammps_rule), run), Catch::Contains("tangential linear_history"));

  dem::Scene paper = lammps_scene();
  paper.sliding_rule = dem::SlidingRule::paper;
  const dem::Simulation sim(paper);
  const lammps::Layer layer = lammps::layer_of(sim);
  const auto refused = [](const auto& write) {
    try {
      write();
      FAIL("no UnsupportedModel for sliding_rule = paper");
    } catch (const lammps::UnsupportedModel& e) {
      CHECK(e.field == "sliding_rule");
      CHECK(e.value == "paper");
      CHECK(e.allowed == "linear_history");
      CHECK_THAT(e.what(), Catch::Contains("sliding_rule") && Catch::Contains("paper") && Catch::Contains("linear_history"));
    }
  };
  refused([&] { lammps::check_exportable(paper); });
  refused([&] { (void)lammps::shear_deck(layer, run); });
  refused([&] { (void)lammps::step_run(sim, experiments::test::tiny_step()); });
  // A step run made on the LAMMPS rule's layer does not make the paper's layer exportable.
  const lammps::StepRun step = lammps::step_run(lammps_rule, experiments::test::tiny_step());
  refused([&] { (void)lammps::step_deck(layer, step); });
}

TEST_CASE("run command and script: the deck on NP ranks, mpirun only for more than one", "[lammps]") {
  CHECK(lammps::run_command(64) == "mpirun -np 64 lmp -in in.gouge -log log.lammps -screen none");
  const std::string sh = lammps::run_script(8, "gouge dem import-lammps .");
  CHECK(sh.rfind("#!/bin/sh\n", 0) == 0);
  CHECK_THAT(sh, Catch::Contains("# Then: gouge dem import-lammps .\n"));
  CHECK_THAT(sh, Catch::Contains("NP=${NP:-8}\n"));
  CHECK_THAT(sh, Catch::Contains("LMP=${LMP:-lmp}\n"));
  CHECK_THAT(sh, Catch::Contains("cd \"$(dirname \"$0\")\"\n"));
  CHECK_THAT(sh, Catch::Contains("if [ \"$NP\" -gt 1 ]; then\n"
                                 "  exec mpirun -np \"$NP\" \"$LMP\" -in in.gouge -log log.lammps -screen none \"$@\"\n"
                                 "else\n"
                                 "  exec \"$LMP\" -in in.gouge -log log.lammps -screen none \"$@\"\n"
                                 "fi\n"));
}
