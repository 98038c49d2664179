// SPDX-License-Identifier: MIT
// LAMMPS output into gouge::experiments' values (see import.hpp).
#include "gouge/lammps/import.hpp"

#include "gouge/lammps/errors.hpp"

namespace gouge::lammps {

namespace {
// Column indices of the shear series (series_columns).
enum Column : std::size_t { t, slip, V, mu, H, strain, contacts_per_particle, kinetic_energy };
}  // namespace

std::vector<experiments::ShearSample> shear_samples(const Table& series) {
  std::vector<experiments::ShearSample> s;
  s.reserve(series.rows.size());
  for (const auto& r : series.rows) s.push_back({r.at(strain), r.at(mu), r.at(H), r.at(contacts_per_particle)});
  return s;
}

ShearImport import_shear(std::istream& in, const ShearRun& run, const experiments::ShearLoading& loading,
                         double transient_strain) {
  ShearImport imp;
  imp.series = read_table(in, series_columns.size());
  const std::int64_t last = run.last_sample();
  if (imp.series.step.empty() || imp.series.step.back() < last)
    throw IncompleteOutput(imp.series.step.empty() ? 0 : imp.series.step.back(), last, "its last row at step");
  require_finite(imp.series);
  experiments::SteadyShearOptions o;
  o.transient_strain = transient_strain;
  imp.steady = experiments::steady_shear(shear_samples(imp.series), loading, o);
  return imp;
}

experiments::StepSeries read_phase(std::istream& in, std::int64_t steps) {
  const Table t = read_table(in, phase_columns.size());
  require_finite(t);
  const auto want = static_cast<std::size_t>(steps) + 1;
  if (t.step.size() != want)
    throw IncompleteOutput(static_cast<std::int64_t>(t.step.size()), static_cast<std::int64_t>(want), "rows:");
  experiments::StepSeries s;
  s.slip.reserve(want), s.mu.reserve(want), s.H.reserve(want);
  for (std::size_t i = 0; i < t.step.size(); ++i) {
    const std::int64_t next = t.step[0] + static_cast<std::int64_t>(i);
    if (t.step[i] != next) throw StepSequenceError(i + 1, t.step[i], next);
    s.slip.push_back(t.rows[i][0]);
    s.mu.push_back(t.rows[i][1]);
    s.H.push_back(t.rows[i][2]);
  }
  return s;
}

}  // namespace gouge::lammps
