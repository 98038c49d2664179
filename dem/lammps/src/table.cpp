// SPDX-License-Identifier: MIT
// fix ave/time tables (see table.hpp).
#include "gouge/lammps/table.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "gouge/lammps/errors.hpp"

namespace gouge::lammps {

Table read_table(std::istream& in, std::size_t columns) {
  Table t;
  std::string line;
  std::size_t line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::int64_t step = 0;
    std::vector<double> v;
    std::string tok;
    ls >> step;
    while (ls >> tok) {
      try {
        v.push_back(std::stod(tok));
      } catch (const std::exception&) {
        v.push_back(std::numeric_limits<double>::quiet_NaN());
      }
    }
    if (!ls.eof() || v.size() != columns) throw TableError(line_no, v.size(), columns);
    if (!t.step.empty() && step <= t.step.back()) {  // a second run appended to the file: keep the last
      t.rows.clear();
      t.step.clear();
    }
    t.step.push_back(step);
    t.rows.push_back(std::move(v));
  }
  return t;
}

void require_finite(const Table& t) {
  for (std::size_t r = 0; r < t.rows.size(); ++r)
    for (double v : t.rows[r])
      if (!std::isfinite(v)) throw NonFiniteValue(t.step[r]);
}

}  // namespace gouge::lammps
