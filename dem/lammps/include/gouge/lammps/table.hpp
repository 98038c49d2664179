// SPDX-License-Identifier: MIT
// The tables LAMMPS's fix ave/time writes ("step v1 .. vn" per line, '#' comment lines), read from a stream.
#pragma once

#include <cstddef>
#include <cstdint>
#include <istream>
#include <vector>

namespace gouge::lammps {

struct Table {
  std::vector<std::int64_t> step;         // the first column
  std::vector<std::vector<double>> rows;  // the values after it, `columns` per row
};

/// Reads a table with `columns` values after the step. A value that is not a number reads as NaN (LAMMPS
/// writes "nan" or "inf" when a run blows up; require_finite refuses those). When a second run appended to
/// the file (the step goes back), only the last run's rows are kept. Throws TableError for a row with
/// another number of values.
[[nodiscard]] Table read_table(std::istream& in, std::size_t columns);

/// Throws NonFiniteValue naming the step of the first row with a NaN or an infinity.
void require_finite(const Table& table);

}  // namespace gouge::lammps
