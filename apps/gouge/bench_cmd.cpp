// SPDX-License-Identifier: MIT
// `gouge bench slider`: parses the options of the work-precision report (bench/slider/work_precision.hpp, the
// library the bench program slider_work_precision runs too), writes DIR/work_precision.csv and .md, and
// draws DIR/work_precision.png through examples/plot_work_precision.py.
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include <gouge/io/dem_scene.hpp>
#include "errors.hpp"
#include "gouge/slider/errors.hpp"
#include <gouge/io/output.hpp>
#include "scripts.hpp"
#include "work_precision.hpp"

namespace gouge::cli {

namespace {

struct Options {
  std::string out = "out/bench_slider";
  bool plot = true;
  std::string plot_script = example_script("plot_work_precision.py");
  bench::WorkPrecisionOptions report;
};

void run_bench(const Options& o) {
  namespace fs = std::filesystem;
  if (fs::exists(o.out) && !fs::is_directory(o.out))
    throw InputError("--out '" + o.out + "' exists and is not a directory: give a directory for work_precision.*");
  bench::WorkPrecisionReport r;
  try {
    r = bench::run_work_precision(o.report, std::cerr);
  } catch (const slider::InvalidParameter& e) {
    throw InputError(e.field() + " = " + e.value() + " is not allowed: allowed " + e.allowed());
  }
  io::OutputSet out(o.out);
  out.open("work_precision.csv") << r.csv;
  out.open("work_precision.md") << r.markdown;
  out.commit();
  std::cout << r.markdown;
  if (!o.plot) return;
  if (!fs::exists(o.plot_script) || !fs::exists("/usr/bin/python3")) {
    std::cerr << "bench slider: no plot (" << o.plot_script << " or /usr/bin/python3 missing); the CSV is written\n";
    return;
  }
  const std::string cmd = "/usr/bin/python3 '" + o.plot_script + "' '" + out.dir().string() + "'";
  if (std::system(cmd.c_str()) != 0) std::cerr << "bench slider: the plot failed (" << cmd << "); the CSV is written\n";
}

}  // namespace

void add_bench_command(CLI::App& app) {
  CLI::App* bench = app.add_subcommand("bench", "Benchmarks: `gouge bench slider` (work-precision report).");
  bench->require_subcommand(1);
  auto opts = std::make_shared<Options>();
  CLI::App* sub = bench->add_subcommand(
      "slider",
      "Work-precision report of the spring-block solvers: every case (constant mu_d at C = 1e-4, 1, 1e4; Fig. 4; "
      "phi = 0.1; stiff power law C = 1e-4) x method (cvode-bdf, cvode-adams, gsl-rk8pd, gsl-rkf45, gsl-msbdf, "
      "rk4-fixed) x rtol 1e-3 ... 1e-12 (atol = 1e-4 rtol). Writes DIR/work_precision.csv, DIR/work_precision.md and "
      "DIR/work_precision.png (the PNG needs /usr/bin/python3 with matplotlib). The bench program "
      "slider_work_precision (bench/slider) runs the same report.");
  sub->add_option("--out", opts->out, "output directory (created if missing)")->capture_default_str();
  sub->add_option("--repeat", opts->report.repeat, "solves timed per point; the median is reported (>= 1)")
      ->capture_default_str();
  sub->add_option("--case", opts->report.only, "only these cases (repeatable)");
  sub->add_flag("!--no-plot", opts->plot, "do not draw the PNG");
  sub->add_option("--plot-script", opts->plot_script, "the plotting script")->capture_default_str();
  sub->callback([opts] {
    std::string cl = "gouge bench slider --out " + opts->out + " --repeat " + std::to_string(opts->report.repeat);
    for (const auto& c : opts->report.only) cl += " --case " + c;
    opts->report.command_line = cl;
    with_errors("bench slider", [&] { run_bench(*opts); });  // a failure while writing: exit 3 with the path
  });
}

}  // namespace gouge::cli
