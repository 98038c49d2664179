// SPDX-License-Identifier: MIT
// `gouge slider`: one slip of the spring-block (Hatano 2009 eqs. 8-10), driven cycles or the quasi-static slider
// from a scene (gouge::io's slider_scene); writes trajectory.csv (events.csv) and summary.json (slider_outputs).
#include <chrono>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <gouge/io/output.hpp>
#include <gouge/io/slider_outputs.hpp>

#include "commands.hpp"
#include "errors.hpp"

namespace gouge::cli {

namespace {

namespace sl = gouge::slider;

void run(const SliderOptions& o) {
  nlohmann::json params_source;
  std::string law_message;
  io::Config cfg = io::load_slider_config(o, {}, params_source, law_message);
  const io::SliderScene sc = io::read_slider_scene(cfg);
  io::check_out_dir(o.out);
  const nlohmann::json law_source = io::law_source_of(sc, params_source);
  const io::SliderProvenance from{o, cfg, law_source};
  if (!law_message.empty()) std::cout << law_message << "\n";
  if (sc.mode == io::SliderScene::Mode::cycles) {
    if (sc.physical.is_object())
      throw InputError(
          "slider.mode = \"cycles\" takes a dimensionless scene (slider.C, friction.kappa), not block.* / layer.*");
    sl::CyclesResult c;
    with_errors(
        "", [&] { c = sl::run_cycles(io::block_of(sc), sc.v0, sc.events, sc.method, sc.tol, io::samples_per_event(sc)); });
    if (c.no_slip)
      std::cerr << "gouge slider: the block never starts: mu_s = " << io::shortest(sc.mu_s)
                << " <= mu_ss(0), the friction at rest; zero slip, no events\n";
    with_output_errors(o.out, [&] { io::write_cycles(o.out, sc, c, from); });
    std::cout << "gouge slider: " << c.events.size() << " slip events"
              << (c.events.empty() ? std::string() : ", first slip " + io::shortest(c.events[0].slip)) << " -> " << o.out
              << "\n";
  } else if (sc.mode == io::SliderScene::Mode::quasi_static) {
    sl::QuasiStaticResult r;
    with_errors("", [&] { r = sl::solve(sc.quasi_static, sc.times, sc.method, sc.tol); });
    with_output_errors(o.out, [&] { io::write_quasi_static(o.out, sc, r, from); });
    const auto& last = r.samples.back();
    std::cout << "gouge slider: quasi-static, " << r.samples.size() << " samples to t = " << io::shortest(last.t)
              << ": mu = " << io::shortest(last.mu) << ", v = " << io::shortest(last.v) << " (" << r.steps << " steps) -> "
              << o.out << "\n";
  } else {
    std::vector<sl::Sample> samples;
    sl::Result r;
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<sl::Sample>* trajectory = sc.trajectory ? &samples : nullptr;
    with_errors("", [&] {
      r = sc.rate_state ? sl::solve(io::rate_state_block_of(sc), sc.method, sc.tol, trajectory, sc.samples)
                        : sl::solve(io::block_of(sc), sc.method, sc.tol, trajectory, sc.samples);
    });
    const double wall_total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (r.status == sl::Status::no_slip)
      std::cerr << "gouge slider: the block never starts: mu_s = " << io::shortest(sc.mu_s) << " <= " << io::at_rest_text(sc)
                << "; zero slip (summary.json status \"no_slip\")\n";
    with_output_errors(o.out, [&] { io::write_single(o.out, sc, r, samples, wall_total, from); });
    std::cout << "gouge slider: " << sl::status_name(r.status) << ", slip " << io::shortest(r.slip)
              << " in s = " << io::shortest(r.stop_time) << ", v_max " << io::shortest(r.v_max) << " ("
              << sl::name(sc.method) << ", " << r.steps << " steps) -> " << o.out << "\n";
  }
}

}  // namespace

void add_slider_inputs(CLI::App& cmd, SliderOptions& o, const std::string& scene_help, const std::string& set_help,
                       const std::string& out_help) {
  cmd.add_option("scene", o.scene, scene_help)->check(CLI::ExistingFile);
  cmd.add_option("--set", o.sets, set_help)->allow_extra_args(false);
  cmd.add_option("--out", o.out, out_help)->capture_default_str();
}

void add_slider_command(CLI::App& app) {
  auto opts = std::make_shared<SliderOptions>();
  CLI::App* sub = app.add_subcommand(
      "slider",
      "One slip of the spring-block (Hatano 2009 eqs. 8-10): x'' = -x - mu, mu' = the evolution law towards "
      "mu_ss(kappa x') (length-free -(mu - mu_ss)/C, slip-controlled, mixed, or rate-and-state), from x = -mu_s "
      "until the block stops; driven cycles; or the quasi-static slider of the friction lab (slider.mode). Writes "
      "DIR/trajectory.csv and DIR/summary.json (`gouge slider --help` lists every scene key; friction.preset = "
      "\"paper\" is the paper's law).");
  add_slider_inputs(*sub, *opts, "scene file (TOML); without it every key takes its default",
                    "override a scene key, KEY=VALUE (VALUE in TOML syntax), repeatable",
                    "output directory (created if missing)");
  sub->add_option("--params", opts->params,
                  "params.json of the DEM analysis: builds the law it names (relaxation.model time-controlled, "
                  "slip-controlled or mixed, with c and/or k; legacy files: c, time-controlled) and the power law mu0, "
                  "s, phi, and prints which and why; needs a physical scene that does not set these keys itself")
      ->check(CLI::ExistingFile);
  sub->footer(io::slider_keys_help());
  add_velocity_step_command(*sub);
  add_slider_scan_command(*sub);
  sub->callback([opts, sub] {
    if (sub->get_subcommands().empty()) run(*opts);
  });
}

}  // namespace gouge::cli
