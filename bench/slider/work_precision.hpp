// SPDX-License-Identifier: MIT
// The work-precision report of the spring-block solvers (gouge::slider), as a library for the bench program
// bench/slider/main.cpp and for `gouge bench slider`. For every case x method x tolerance: error against a
// reference, wall time (median of repeated solves, output off), steps, rhs and Jacobian evaluations, and the
// failure (if any). The report is returned as text (CSV and Markdown); the callers write the files and plot.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace gouge::bench {

struct WorkPrecisionOptions {
  int repeat = 51;                // solves timed per point, the median reported, >= 1
  std::vector<std::string> only;  // the cases to run (names of case_names()); empty: all
  std::string command_line;       // the command that made the report, recorded in it
  // Throws gouge::slider::InvalidParameter (field "--repeat" or "--case") for a bad option.
  void validate() const;
};

struct WorkPrecisionReport {
  std::string csv;       // work_precision.csv: one row per case x method x rtol
  std::string markdown;  // work_precision.md: references, targets, failures, machine load
};

// The command line that makes the report with these options: "PROGRAM --out OUT --repeat N [--case NAME]...".
[[nodiscard]] std::string command_line(const std::string& program, const std::string& out,
                                       const WorkPrecisionOptions& options);

// The cases of the report, in order.
[[nodiscard]] std::vector<std::string> case_names();

// Runs the report; one progress line per case goes to `progress`.
[[nodiscard]] WorkPrecisionReport run_work_precision(const WorkPrecisionOptions& options, std::ostream& progress);

}  // namespace gouge::bench
