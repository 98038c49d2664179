// SPDX-License-Identifier: MIT
// LAMMPS's output of a deck (deck.hpp) read back into gouge::experiments' values: the shear series with its
// steady-shear averages, and the per-step phases of a velocity step, which experiments::record_from_steps
// bins as record_step bins gouge's own run.
#pragma once

#include <cstdint>
#include <istream>
#include <vector>

#include "gouge/experiments/steady_shear.hpp"
#include "gouge/experiments/velocity_step.hpp"
#include "gouge/lammps/deck.hpp"
#include "gouge/lammps/table.hpp"

namespace gouge::lammps {

/// The shear deck's series: rows of series_columns (t slip V mu H strain contacts_per_particle
/// kinetic_energy) after the step, and the steady-shear averages over the rows with strain >=
/// transient_strain (means, population standard deviations, errors from 10 batch means).
struct ShearImport {
  Table series;
  experiments::SteadyShear steady;
};

/// Reads series_file_name's text. Throws TableError for a malformed row, IncompleteOutput (found: the last
/// step, expected: run.last_sample()) when the series ends early, NonFiniteValue when the run blew up.
[[nodiscard]] ShearImport import_shear(std::istream& series, const ShearRun& run, const experiments::ShearLoading& loading,
                                       double transient_strain);

/// The samples of a series table (its strain, mu, H and contacts_per_particle columns).
[[nodiscard]] std::vector<experiments::ShearSample> shear_samples(const Table& series);

/// One phase of a realization as the step deck writes it (wait_file_name(r) or record_file_name(r)):
/// "step slip mu H" per row, the first row at the phase's start, then one per step, `steps` steps in all.
/// Throws TableError, NonFiniteValue, IncompleteOutput (found and expected: rows; expected = steps + 1) and
/// StepSequenceError (a row that is not the next step).
[[nodiscard]] experiments::StepSeries read_phase(std::istream& in, std::int64_t steps);

}  // namespace gouge::lammps
