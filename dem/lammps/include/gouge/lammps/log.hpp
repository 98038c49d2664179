// SPDX-License-Identifier: MIT
// LAMMPS's log (log.lammps), read from a stream: the version, and per `run` its thermo table and loop time.
#pragma once

#include <cstdint>
#include <istream>
#include <limits>
#include <string>
#include <vector>

namespace gouge::lammps {

/// One `run` of a deck as its log shows it.
struct ThermoRun {
  std::vector<std::string> columns;                                // the thermo header ("Step", "Time", "v_mu", ...)
  std::vector<std::vector<double>> rows;                           // the thermo lines, columns.size() numbers each
  bool finished = false;                                           // its "Loop time of ..." line was found
  double loop_seconds = std::numeric_limits<double>::quiet_NaN();  // wall time of the run loop [s]
  int procs = 0;                                                   // MPI ranks
  std::int64_t steps = 0;                                          // steps of the run
  std::int64_t atoms = 0;
};

struct Log {
  std::string version;                                   // "29 Sep 2021 - Update 2", from the first line "LAMMPS (...)"
  std::vector<ThermoRun> runs;                           // in the order of the deck's run commands
  [[nodiscard]] double total_seconds() const;            // loop times of the finished runs
  [[nodiscard]] std::int64_t total_steps() const;        // steps of the finished runs
  [[nodiscard]] const ThermoRun* last_finished() const;  // nullptr if none finished
};

/// Reads a log written with a one-line thermo style (`thermo_style custom|one`, not `multi`): a thermo
/// block starts at a header line whose first word is "Step" and ends at "Loop time of T on N procs for S
/// steps with A atoms". Lines in a block that are not a full row of numbers (warnings) are skipped. A log
/// cut off in a run keeps that run, unfinished. Reads anything; an empty stream gives an empty Log.
[[nodiscard]] Log read_log(std::istream& in);

}  // namespace gouge::lammps
