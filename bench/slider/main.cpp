// SPDX-License-Identifier: MIT
// slider_work_precision: the work-precision report of the spring-block solvers (work_precision.hpp) as a
// program. Writes DIR/work_precision.csv and DIR/work_precision.md, prints the Markdown, and draws
// DIR/work_precision.png with examples/plot_work_precision.py unless --no-plot. `gouge bench slider` runs the
// same report.
//   slider_work_precision [--out DIR] [--repeat N] [--case NAME]... [--no-plot] [--plot-script FILE]
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "gouge/slider/errors.hpp"
#include "work_precision.hpp"

#ifndef GOUGE_SOURCE_DIR
#define GOUGE_SOURCE_DIR "."
#endif

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  gouge::bench::WorkPrecisionOptions o;
  std::string out = "out/bench_slider", script = std::string(GOUGE_SOURCE_DIR) + "/examples/plot_work_precision.py";
  bool plot = true;
  const std::vector<std::string> args(argv + 1, argv + argc);
  auto usage = [] {
    std::cerr << "usage: slider_work_precision [--out DIR] [--repeat N] [--case NAME]... [--no-plot] [--plot-script FILE]\n";
    return 2;
  };
  for (std::size_t k = 0; k < args.size(); ++k) {
    const std::string& a = args[k];
    const bool has_value = k + 1 < args.size();
    if (a == "--no-plot") {
      plot = false;
    } else if (a == "--out" && has_value) {
      out = args[++k];
    } else if (a == "--case" && has_value) {
      o.only.push_back(args[++k]);
    } else if (a == "--plot-script" && has_value) {
      script = args[++k];
    } else if (a == "--repeat" && has_value) {
      try {
        o.repeat = std::stoi(args[++k]);
      } catch (const std::exception&) {
        std::cerr << "slider_work_precision: --repeat = " << args[k] << " is not an integer\n";
        return 2;
      }
    } else {
      return usage();
    }
  }
  o.command_line = gouge::bench::command_line("slider_work_precision", out, o);
  gouge::bench::WorkPrecisionReport report;
  try {
    report = gouge::bench::run_work_precision(o, std::cerr);
  } catch (const gouge::slider::InvalidParameter& e) {
    std::cerr << "slider_work_precision: " << e.field() << " = " << e.value() << " is not allowed: allowed " << e.allowed()
              << "\n";
    return 2;
  }
  fs::create_directories(out);
  std::ofstream(fs::path(out) / "work_precision.csv") << report.csv;
  std::ofstream(fs::path(out) / "work_precision.md") << report.markdown;
  std::cout << report.markdown;
  if (plot) {
    const std::string cmd = "/usr/bin/python3 '" + script + "' '" + out + "'";
    if (!fs::exists(script) || std::system(cmd.c_str()) != 0)
      std::cerr << "slider_work_precision: no plot (" << cmd << "); the CSV is written\n";
  }
  return 0;
}
