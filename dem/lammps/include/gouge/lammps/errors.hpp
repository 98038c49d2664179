// SPDX-License-Identifier: MIT
// The typed errors of gouge::lammps: each carries the numbers its message is made of, so a caller can
// compose its own message (e.g. with the file name, which the library never sees).
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>

namespace gouge::lammps {

/// Base of every gouge::lammps error.
struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// A row of a LAMMPS table (fix ave/time output) with the wrong number of values after the step.
struct TableError : Error {
  TableError(std::size_t line, std::size_t values, std::size_t expected)
      : Error("line " + std::to_string(line) + " has " + std::to_string(values) +
              " values after the step; allowed: " + std::to_string(expected)),
        line(line), values(values), expected(expected) {}
  std::size_t line;      // 1-based line number in the table text
  std::size_t values;    // values found after the step
  std::size_t expected;  // values the table has per row
};

/// A non-finite value (LAMMPS writes nan or inf when a run blows up).
struct NonFiniteValue : Error {
  explicit NonFiniteValue(std::int64_t step)
      : Error("a non-finite value at step " + std::to_string(step) + ": the run blew up"), step(step) {}
  std::int64_t step;  // the step of the first row that has one
};

/// LAMMPS output that ends before the run it belongs to would have: the run did not finish (or the deck's
/// step counts were overridden).
struct IncompleteOutput : Error {
  IncompleteOutput(std::int64_t found, std::int64_t expected, const std::string& what_counted)
      : Error("the output has " + what_counted + " " + std::to_string(found) + ", expected " + std::to_string(expected) +
              ": the LAMMPS run did not finish, or the deck's step counts were overridden"),
        found(found), expected(expected) {}
  std::int64_t found;     // rows, or the last step, found
  std::int64_t expected;  // the same, as the run would have written it
};

/// A per-step table whose rows are not one per step.
struct StepSequenceError : Error {
  StepSequenceError(std::size_t row, std::int64_t step, std::int64_t expected)
      : Error("row " + std::to_string(row) + " is step " + std::to_string(step) + ", allowed " + std::to_string(expected) +
              " (one row per step)"),
        row(row), step(step), expected(expected) {}
  std::size_t row;        // 1-based row (data lines only)
  std::int64_t step;      // its step
  std::int64_t expected;  // the step one row per step gives it
};

/// Something a LAMMPS deck does not do: the field that asks for it, its value, what is allowed and why.
struct Unsupported : Error {
  Unsupported(const std::string& kind, std::string field_, std::string value_, std::string allowed_, std::string reason_)
      : Error(kind + " '" + field_ + "' = " + value_ + " is not exported to LAMMPS: allowed " + allowed_ + " (" + reason_ +
              ")"),
        field(std::move(field_)), value(std::move(value_)), allowed(std::move(allowed_)), reason(std::move(reason_)) {}
  std::string field, value, allowed, reason;
};

/// A velocity-step option a LAMMPS deck does not run (field of experiments::StepOptions).
struct UnsupportedOption : Unsupported {
  UnsupportedOption(std::string field_, std::string value_, std::string allowed_, std::string reason_)
      : Unsupported("step option", std::move(field_), std::move(value_), std::move(allowed_), std::move(reason_)) {}
};

/// A contact model of the scene that no LAMMPS deck computes (field of dem::Scene): exporting it would run
/// another model.
struct UnsupportedModel : Unsupported {
  UnsupportedModel(std::string field_, std::string value_, std::string allowed_, std::string reason_)
      : Unsupported("scene field", std::move(field_), std::move(value_), std::move(allowed_), std::move(reason_)) {}
};

/// A LAMMPS data file that is not the atom_style sphere layout write_data writes.
struct DataFileError : Error {
  DataFileError(std::size_t line, const std::string& why)
      : Error("data file line " + std::to_string(line) + ": " + why), line(line) {}
  std::size_t line;  // 1-based; 0 for the file as a whole
};

}  // namespace gouge::lammps
