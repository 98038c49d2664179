// SPDX-License-Identifier: MIT
// `gouge bench slider`: the options of the work-precision report (bench/slider/work_precision.hpp, the library the
// bench program slider_work_precision runs too), DIR/work_precision.csv and .md, and DIR/work_precision.png drawn
// by examples/plot_work_precision.py.
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "errors.hpp"
#include "gouge/slider/errors.hpp"
#include <gouge/io/output.hpp>
#include "scripts.hpp"
#include "work_precision.hpp"

namespace gouge::cli {

namespace {

constexpr const char* slider_help =
    "Work-precision report of the spring-block solvers: every case (constant mu_d at C = 1e-4, 1, 1e4; Fig. 4; "
    "phi = 0.1; stiff power law C = 1e-4) x method (cvode-bdf, cvode-adams, gsl-rk8pd, gsl-rkf45, gsl-msbdf, "
    "rk4-fixed) x rtol 1e-3 ... 1e-12 (atol = 1e-4 rtol). Writes DIR/work_precision.csv, DIR/work_precision.md and "
    "DIR/work_precision.png (the PNG needs /usr/bin/python3 with matplotlib). The bench program "
    "slider_work_precision (bench/slider) runs the same report.";

struct Options {
  std::string out = "out/bench_slider";
  bool plot = true;
  std::string plot_script = example_script("plot_work_precision.py");
  bench::WorkPrecisionOptions report;
};

void run_bench(Options& o) {
  namespace fs = std::filesystem;
  if (fs::exists(o.out) && !fs::is_directory(o.out))
    throw InputError("--out '" + o.out + "' exists and is not a directory: give a directory for work_precision.*");
  o.report.command_line = bench::command_line("gouge bench slider", o.out, o.report);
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
  const std::string cmd = "/usr/bin/python3 '" + o.plot_script + "' '" + out.dir().string() + "'";
  if (!fs::exists(o.plot_script) || !fs::exists("/usr/bin/python3"))
    std::cerr << "bench slider: no plot (" << o.plot_script << " or /usr/bin/python3 missing); the CSV is written\n";
  else if (std::system(cmd.c_str()) != 0)
    std::cerr << "bench slider: the plot failed (" << cmd << "); the CSV is written\n";
}

}  // namespace

void add_bench_command(CLI::App& app) {
  CLI::App& bench = *app.add_subcommand("bench", "Benchmarks: `gouge bench slider` (work-precision report).");
  bench.require_subcommand(1);
  auto o = std::make_shared<Options>();
  CLI::App& sub = *bench.add_subcommand("slider", slider_help);
  sub.add_option("--out", o->out, "output directory (created if missing)")->capture_default_str();
  sub.add_option("--repeat", o->report.repeat, "solves timed per point; the median is reported (>= 1)")
      ->capture_default_str();
  sub.add_option("--case", o->report.only, "only these cases (repeatable)");
  sub.add_flag("!--no-plot", o->plot, "do not draw the PNG");
  sub.add_option("--plot-script", o->plot_script, "the plotting script")->capture_default_str();
  sub.callback([o] { with_errors("bench slider", [&] { run_bench(*o); }); });  // writing fails: exit 3 with the path
}

}  // namespace gouge::cli
