// SPDX-License-Identifier: MIT
// `gouge slider velocity-step`: an imposed slip-rate step V1 -> V2 (no spring) on a law of mu (length-free,
// slip-controlled, mixed) or a rate-and-state law (aging / slip), the relaxation distance fitted
// (gouge::analysis::fit_relaxation) for a range of V2 (gouge::slider::velocity_step_sweep). The paper's contrast:
// the length-free law gives D_c = tau V2, the slip-controlled and classical laws a fixed D_c, the mixed law D_c + tau V2.
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <gouge/analysis/fits.hpp>
#include <gouge/io/output.hpp>
#include <gouge/io/slider_velocity_step.hpp>

#include "commands.hpp"
#include "errors.hpp"
#include "scripts.hpp"

namespace gouge::cli {

namespace {

struct VOptions : SliderOptions {
  bool compare = false, plot = false;
};

void run_vstep(const VOptions& o) {
  io::Config cfg = io::Config::load(o.scene.empty() ? std::nullopt : std::optional<std::filesystem::path>(o.scene), o.sets);
  const io::VelocityStepScene sc = io::read_velocity_step_scene(cfg, o.compare);
  io::check_out_dir(o.out);
  std::vector<io::VelocityStepRow> rows;
  for (const auto& law : sc.laws)
    for (auto& p : slider::velocity_step_sweep(law, sc.sweep)) {
      io::VelocityStepRow& row = rows.emplace_back(
          io::VelocityStepRow{std::string(slider::law_name(law)), std::move(p), {}});
      try {
        row.fit = analysis::fit_relaxation(row.point.curve.slip, row.point.curve.mu);
      } catch (const analysis::FitError& e) {
        throw RunFailure(row.law + " at V2 = " + std::to_string(row.point.V2) + ": " + e.what());
      }
    }
  with_output_errors(o.out, [&] { io::write_velocity_step(o.out, rows, cfg, o.compare); });
  if (o.plot) {
    const std::string cmd = "/usr/bin/python3 '" + example_script("plot_velocity_step.py") + "' '" + o.out + "'";
    if (std::system(cmd.c_str()) != 0) std::cerr << "velocity-step: the plot failed (" << cmd << ")\n";
  }
}

}  // namespace

CLI::App* add_velocity_step_command(CLI::App& slider) {
  auto opts = std::make_shared<VOptions>();
  opts->out = "out/velocity_step";
  CLI::App* sub = slider.add_subcommand(
      "velocity-step",
      "Imposed slip-rate step V1 -> V2 (no spring): fits the relaxation distance of mu against slip for V2 over a "
      "range; D_c = tau V2 for the length-free law, D_c + tau V2 for the mixed law, D_c fixed for the "
      "slip-controlled, aging and slip laws.");
  add_slider_inputs(*sub, *opts, "scene file (TOML)", "override a key, KEY=VALUE, repeatable", "output directory");
  sub->add_flag("--compare", opts->compare,
                "run every evolution law (length-free, slip-controlled, mixed, aging, slip) into one table");
  sub->add_flag("--plot", opts->plot, "draw DIR/velocity_step.png (examples/plot_velocity_step.py, needs matplotlib)");
  sub->footer(io::velocity_step_keys_help());
  sub->callback([opts] { run_vstep(*opts); });
  return sub;
}

}  // namespace gouge::cli
