// SPDX-License-Identifier: MIT
// `gouge slider scan SCENE --grid KEY=v1,v2,... [--grid ...]`: every combination solved with one integrator
// (gouge::slider::Solver), one CSV row per solve with every summary key, and the solves per second.
#include <filesystem>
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

struct ScanOptions {
  SliderOptions slider;
  std::vector<std::string> grid;  // KEY=v1,v2,...
};

void run_scan(const ScanOptions& o) {
  const std::vector<sl::ScanAxis> axes = io::read_scan_axes(o.grid, o.slider.sets);
  const io::ScanScenes scenes = io::read_scan_scenes(o.slider, axes);  // every point checked before anything is solved
  io::check_out_dir(o.slider.out);
  sl::ScanResult r;
  with_errors("", [&] {
    sl::Solver solver(scenes.first.method, scenes.first.tol);
    r = sl::scan(scenes.points, scenes.blocks, solver);
  });
  with_output_errors(o.slider.out, [&] { io::write_scan(o.slider.out, axes, r, scenes, o.slider); });
  long failed = 0;
  for (const auto& row : r.rows) failed += row.failure.empty() ? 0 : 1;
  std::cout << "gouge slider scan: " << r.rows.size() << " solves (" << failed << " failed) in "
            << io::shortest(r.wall_seconds) << " s: " << io::shortest(r.solves_per_second()) << " solves/s -> "
            << (std::filesystem::path(o.slider.out) / "scan.csv").string() << "\n";
}

}  // namespace

void add_slider_scan_command(CLI::App& slider) {
  auto opts = std::make_shared<ScanOptions>();
  opts->slider.out = "out/slider_scan";
  CLI::App* sub = slider.add_subcommand(
      "scan",
      "Every combination of --grid values of a slider scene, solved with one integrator reinitialised per solve "
      "(no allocation per solve): DIR/scan.csv (the grid keys, status, every summary key, failure) and DIR/scan.json "
      "(solves per second, provenance). The scene keys are those of `gouge slider --help`.");
  sub->add_option("--grid", opts->grid, "KEY=v1,v2,...: a scene key and its values, repeatable (one axis each)")
      ->allow_extra_args(false);
  add_slider_inputs(*sub, opts->slider, "scene file (TOML)", "override a scene key, KEY=VALUE, repeatable",
                    "output directory");
  sub->add_option("--params", opts->slider.params, "params.json of the DEM analysis (as for `gouge slider`)")
      ->check(CLI::ExistingFile);
  sub->callback([opts] { run_scan(*opts); });
}

}  // namespace gouge::cli
