// SPDX-License-Identifier: MIT
// `gouge slider scan SCENE --grid KEY=v1,v2,... [--grid ...]`: every combination solved with one integrator
// (gouge::slider::Solver), one CSV row per solve with every summary key, and the solves per second.
#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "errors.hpp"
#include "commands.hpp"
#include <gouge/io/output.hpp>
#include <gouge/io/slider_scene.hpp>

namespace gouge::cli {

namespace {

namespace sl = gouge::slider;

struct ScanOptions {
  SliderOptions slider;
  std::vector<std::string> grid;  // KEY=v1,v2,...
};

std::vector<sl::ScanAxis> read_axes(const ScanOptions& o) {
  std::vector<sl::ScanAxis> axes;
  std::set<std::string> seen;
  for (const auto& g : o.grid) {
    const auto eq = g.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == g.size())
      throw InputError("--grid '" + g + "' is not of the form KEY=v1,v2,... (e.g. --grid slider.C=0.1,1,10)");
    sl::ScanAxis a{g.substr(0, eq), {}};
    std::stringstream ss(g.substr(eq + 1));
    std::string item;
    while (std::getline(ss, item, ',')) {
      std::size_t n = 0;
      try {
        a.values.push_back(std::stod(item, &n));
      } catch (const std::exception&) {
        n = 0;
      }
      if (n == 0 || n != item.size())
        throw InputError("--grid '" + g + "': '" + item + "' is not a number: allowed KEY=v1,v2,... with numbers");
    }
    if (!seen.insert(a.key).second) throw InputError("--grid key '" + a.key + "' is given twice: give one --grid per key");
    for (const auto& s : o.slider.sets)
      if (s.rfind(a.key + "=", 0) == 0)
        throw InputError("key '" + a.key + "' is given both by --grid and by --set: keep one");
    if (a.key.rfind("solver.", 0) == 0 || a.key.rfind("output.", 0) == 0 || a.key == "slider.mode")
      throw InputError("--grid key '" + a.key + "' cannot be scanned: a scan keeps one method, one set of tolerances "
                       "and one mode for every solve (one integrator); scan the block's and the law's keys");
    axes.push_back(std::move(a));
  }
  if (axes.empty()) throw InputError("gouge slider scan needs at least one --grid KEY=v1,v2,...");
  return axes;
}

// One point of the grid, read and validated like the scene of `gouge slider`.
struct Point {
  friction::AnyLaw law;
  double mu_s, kappa, v_init;
};

void run_scan(const ScanOptions& o) {
  const std::vector<sl::ScanAxis> axes = read_axes(o);
  const auto points = sl::grid(axes);
  if (points.size() > 10'000'000) throw InputError("the grid has " + std::to_string(points.size()) + " points: allowed <= 1e7");
  // Every point's scene is read and checked before anything is solved or written.
  std::vector<Point> blocks;
  blocks.reserve(points.size());
  io::SliderScene first;
  io::Config first_cfg;
  nlohmann::json law_source;
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::vector<std::string> sets;
    for (std::size_t k = 0; k < axes.size(); ++k) sets.push_back(axes[k].key + "=" + io::shortest(points[i][k]));
    std::string message;
    io::Config cfg = io::load_slider_config(o.slider, sets, law_source, message);
    const io::SliderScene sc = io::read_slider_scene(cfg);
    if (sc.mode != io::SliderScene::Mode::single || sc.rate_state)
      throw InputError("gouge slider scan solves single slips of the laws of mu (slider.mode = \"single\", friction.evolution "
                       "\"length-free\", \"slip-controlled\" or \"mixed\")");
    with_errors("", [&] {
      friction::visit(
          [&](const auto& law, const auto& evo) {
            const sl::SpringBlock<std::decay_t<decltype(law)>, std::decay_t<decltype(evo)>> b{evo, sc.mu_s, sc.kappa, law, sc.v_init};
            b.validate();
            sl::detail::check_method(b, sc.method);
          },
          sc.law);
    });
    blocks.push_back({sc.law, sc.mu_s, sc.kappa, sc.v_init});
    if (i == 0) {
      first = sc;
      first_cfg = cfg;
    }
  }
  io::check_out_dir(o.slider.out);

  std::vector<sl::Result> results(points.size());
  std::vector<std::string> failures(points.size());
  double wall = 0.0;
  with_errors("", [&] {
    sl::Solver solver(first.method, first.tol);
    const auto t0 = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < blocks.size(); ++i) {
      try {
        results[i] = solver.solve(blocks[i].law, blocks[i].mu_s, blocks[i].kappa, blocks[i].v_init);
      } catch (const sl::SolverFailure& e) {
        failures[i] = e.what();
      }
    }
    wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  });
  const double rate = wall > 0.0 ? static_cast<double>(points.size()) / wall : 0.0;
  const auto n_failed = std::count_if(failures.begin(), failures.end(), [](const std::string& f) { return !f.empty(); });

  with_output_errors(o.slider.out, [&] {
    io::OutputSet out(o.slider.out);
    auto& csv = out.open("scan.csv");
    for (const auto& a : axes) csv << a.key << ',';
    csv << "status";
    for (const auto& f : sl::result_fields) csv << ',' << f.name;
    csv << ",failure\n";
    for (std::size_t i = 0; i < points.size(); ++i) {
      for (double v : points[i]) csv << io::shortest(v) << ',';
      csv << (failures[i].empty() ? sl::status_name(results[i].status) : "failed");
      for (const auto& f : sl::result_fields) csv << ',' << (failures[i].empty() ? io::shortest(f.value(results[i])) : "");
      std::string why = failures[i];
      std::replace(why.begin(), why.end(), '"', '\'');
      csv << ",\"" << why << "\"\n";
    }
    nlohmann::json j{{"command", "gouge slider scan"}, {"solves", points.size()}, {"failed", n_failed},
                     {"wall_seconds", wall}, {"solves_per_second", rate},
                     {"timing", "the solve loop alone, one integrator reinitialised per solve (scenes read before)"}};
    nlohmann::json grid = nlohmann::json::object();
    for (const auto& a : axes) grid[a.key] = a.values;
    j["grid"] = grid;
    j["method"] = std::string(sl::name(first.method));
    j["rtol"] = first.tol.rtol;
    j["atol"] = first.tol.atol;
    io::add_provenance(j, o.slider, first_cfg, law_source);
    out.write_json("scan.json", j);
    out.commit();
  });
  std::cout << "gouge slider scan: " << points.size() << " solves (" << n_failed << " failed) in " << io::shortest(wall)
            << " s: " << io::shortest(rate) << " solves/s -> " << (std::filesystem::path(o.slider.out) / "scan.csv").string() << "\n";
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
  sub->add_option("scene", opts->slider.scene, "scene file (TOML)")->check(CLI::ExistingFile);
  sub->add_option("--grid", opts->grid, "KEY=v1,v2,...: a scene key and its values, repeatable (one axis each)")
      ->allow_extra_args(false);
  sub->add_option("--set", opts->slider.sets, "override a scene key, KEY=VALUE, repeatable")->allow_extra_args(false);
  sub->add_option("--out", opts->slider.out, "output directory")->capture_default_str();
  sub->add_option("--params", opts->slider.params, "params.json of the DEM analysis (as for `gouge slider`)")
      ->check(CLI::ExistingFile);
  sub->callback([opts] { run_scan(*opts); });
}

}  // namespace gouge::cli
