// SPDX-License-Identifier: MIT
// API example (f): a velocity step written as a LAMMPS deck, and the step's per-step output read back.
//
// Scene (DEM units d = k = m = 1): the tiny layer of the tests, L = 4, H = 3 (about 80 grains), P = 1e-2; a
// velocity step V1 = 1e-3 -> V2 = 1e-2 (Hatano 2009 Fig. 1) after a preparation shear at 1e-2 for a strain of
// 0.2, a wait of tau_guess / 2 at V1 and a record of one tau_guess (tau_guess = c H sqrt(m/(P d)) ~ 30) in
// 10 samples: 2 404 steps after the compression.
// 1. gouge prepares the layer (compression to P); gouge::lammps writes the deck of the step and the data file
//    of the packing; the deck's step counts are gouge::experiments' schedule.
// 2. The data file, read back, is the packing gouge prepared, number for number.
// 3. gouge's engine runs the deck's protocol with the same counts. Its per-step slip, mu, H go through the text
//    LAMMPS's `fix ave/time` writes ("step slip mu H", 17 digits), lammps::read_phase reads them back and
//    experiments::record_from_steps bins them: the path `gouge dem import-lammps` takes for LAMMPS's files.
// With --out DIR the deck, the data file and the README are also written to DIR: (cd DIR && lmp -in in.gouge) runs
// the step in LAMMPS (Debian's `lammps`), which writes DIR/wait_1.lammps and DIR/record_1.lammps.
//
// Check: the deck's counts are experiments::wait_steps and the sum of experiments::sample_steps; the data
// file has every grain at its position bit for bit; the README gives the mpirun line; the record has 10 samples, the last at the slip of the
// record less half a sample; before the step mu is in (0.05, 0.8) and H within 10 % of H0; after the switch
// to the 10 times faster V2 mu rises above its level before by more than 0.05 within the first three samples
// (the direct effect; 0.26 here).
// Expected output (the numbers depend on the seed only):
//     prepared 82 grains, H0 = 3.0061; deck: 1202 + 301 steps, then 301 + 600 per realization
//     before the step: mu = 0.3104, H = 2.9518; after: peak mu = 0.5751, mu at the end = 0.4070, H = 2.9894
//     lammps_step: ok
// Arguments: --quick (accepted; the example is quick), --out DIR.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include <gouge/experiments/prepare.hpp>
#include <gouge/experiments/step_schedule.hpp>
#include <gouge/experiments/velocity_step.hpp>
#include <gouge/lammps/lammps.hpp>

namespace {

// "variable NAME index VALUE" lines of a deck.
std::map<std::string, std::string> deck_variables(const std::string& deck) {
  std::map<std::string, std::string> v;
  std::istringstream in(deck);
  for (std::string line; std::getline(in, line);) {
    std::istringstream ls(line);
    std::string word, name, style, value;
    if (ls >> word >> name >> style >> value && word == "variable" && style == "index") v[name] = value;
  }
  return v;
}

// n steps at velocity V, as the step deck's `fix ave/time 1 1 1 v_slip v_mu v_H` writes them: a row at the
// start, then one per step; slip counted from the start.
std::string run_phase(gouge::dem::Simulation& sim, double V, std::int64_t n) {
  sim.set_wall_velocity(V);
  const double x0 = sim.slip();
  std::ostringstream t;
  t.precision(17);
  t << "# Time-averaged data for fix phase\n# TimeStep v_slip v_mu v_H\n";
  const auto row = [&] { t << sim.steps() << ' ' << sim.slip() - x0 << ' ' << sim.mu() << ' ' << sim.thickness() << '\n'; };
  row();
  sim.run(
      n, [&](const gouge::dem::Simulation&) { row(); }, 1);
  return t.str();
}

}  // namespace

int main(int argc, char** argv) {
  std::string out_dir;
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--out") == 0 && i + 1 < argc) out_dir = argv[++i];
  namespace ex = gouge::experiments;
  namespace lmp = gouge::lammps;

  gouge::dem::Scene scene;
  scene.L = 4.0;
  scene.H = 3.0;
  scene.P = 1e-2;
  scene.prepare_max_time = 300.0;  // a short compression for a tiny layer
  scene.settle_time = 10.0;
  scene.sliding_rule = gouge::dem::SlidingRule::linear_history;  // the rule LAMMPS computes: a deck is written for it only
  ex::StepOptions o;
  o.V1 = 1e-3;
  o.V2 = 1e-2;
  o.V_prepare = 1e-2;
  o.prepare_strain = 0.2;
  o.wait_tau = 0.5;
  o.record_tau = 1.0;
  o.samples = 10;
  o.realizations = 1;

  // [snippet:export]
  gouge::dem::Simulation sim(scene);
  const bool settled = ex::prepare(sim).settled;  // compression to P: the packing both engines shear
  const lmp::Layer layer = lmp::layer_of(sim);
  const lmp::StepRun run = lmp::step_run(sim, o);       // the schedule: gouge::experiments::step_schedule
  const std::string deck = lmp::step_deck(layer, run);  // in.gouge
  std::ostringstream data;
  lmp::write_data(data, sim, "tiny layer, prepared by gouge");  // data.gouge
  // [/snippet:export]
  const std::string readme = lmp::step_readme(layer, run, {"examples/api/lammps_step", settled, 4, "read wait_1.lammps"});
  const ex::StepSchedule& s = run.schedule;
  std::printf("prepared %zu grains, H0 = %.4f; deck: %lld + %lld steps, then %lld + %lld per realization\n", layer.grains,
              layer.H0, static_cast<long long>(s.prepare_steps), static_cast<long long>(s.settle_steps),
              static_cast<long long>(s.wait_steps), static_cast<long long>(s.record_steps));
  if (!out_dir.empty()) {
    std::ofstream(out_dir + "/in.gouge") << deck;
    std::ofstream(out_dir + "/" + lmp::data_file_name) << data.str();
    std::ofstream(out_dir + "/README") << readme;
  }

  bool ok = true;
  const auto check = [&](bool c, const char* what) {
    if (!c) std::printf("failed: %s\n", what);
    ok = ok && c;
  };
  const auto v = deck_variables(deck);
  const double tau = ex::tau_guess(sim, o);
  std::int64_t record = 0;
  for (std::int64_t l : ex::sample_steps(o, tau, scene.dt)) record += l;
  check(v.at("wait_steps") == std::to_string(ex::wait_steps(o, tau, scene.dt)), "deck wait_steps = experiments::wait_steps");
  check(v.at("record_steps") == std::to_string(record), "deck record_steps = the sum of experiments::sample_steps");
  std::istringstream data_in(data.str());
  const lmp::DataFile file = lmp::read_data(data_in);
  bool same = file.atoms.size() == sim.grains() + sim.wall_grains();
  for (std::size_t p = 0; same && p < file.atoms.size(); ++p) same = file.atoms[p].x == sim.positions()[p];
  check(same, "the data file holds the prepared packing bit for bit");
  check(readme.find("    " + lmp::run_command(4) + "\n") != std::string::npos, "the README gives the mpirun line");

  // The deck's protocol on gouge's engine: preparation shear, settle at V1, wait, switch to V2 and record.
  sim.set_wall_velocity(o.V_prepare);
  sim.step(s.prepare_steps);
  sim.set_wall_velocity(o.V1);
  sim.step(s.settle_steps);
  // [snippet:import]
  std::istringstream wait_text(run_phase(sim, o.V1, s.wait_steps));      // as LAMMPS writes wait_1.lammps
  std::istringstream record_text(run_phase(sim, o.V2, s.record_steps));  // and record_1.lammps
  const ex::StepSeries wait = lmp::read_phase(wait_text, s.wait_steps);
  const ex::StepSeries after = lmp::read_phase(record_text, s.record_steps);
  const ex::StepRecord rec = ex::record_from_steps(o, s.tau, scene.dt, wait, after);
  // [/snippet:import]

  const double peak = *std::max_element(rec.mu.begin(), rec.mu.begin() + 3);
  std::printf("before the step: mu = %.4f, H = %.4f; after: peak mu = %.4f, mu at the end = %.4f, H = %.4f\n", rec.mu_before,
              rec.H_before, peak, rec.mu.back(), rec.H.back());
  const double record_slip = o.V2 * scene.dt * static_cast<double>(s.record_steps);
  const double last_half = 0.5 * o.V2 * scene.dt * static_cast<double>(s.samples.back());
  check(rec.x.size() == 10, "10 samples");
  check(std::abs(rec.x.back() - (record_slip - last_half)) < 1e-9,
        "the last sample at the record's slip less half a sample");
  check(rec.mu_before > 0.05 && rec.mu_before < 0.8, "mu before the step in (0.05, 0.8)");
  check(std::abs(rec.H_before - layer.H0) < 0.1 * layer.H0, "H before the step within 10 % of H0");
  check(peak > rec.mu_before + 0.05, "mu rises after the switch to the faster V2");
  std::printf(ok ? "lammps_step: ok\n" : "lammps_step: WRONG ANSWER\n");
  return ok ? 0 : 1;
}
