// SPDX-License-Identifier: MIT
// A prepared gouge layer as a LAMMPS input deck: the shear of `gouge dem run` or the velocity step of
// `gouge dem step` (successive steps on one layer), with gouge's contact model (pair granular: hooke k,
// zeta with `damping velocity limit_damping`, tangential linear_history k_t without damping, mu_e: the
// scene's sliding_rule = linear_history; a scene of the paper's rule is refused, see check_exportable), the
// rough walls as grains of types 2 and 3, and the top wall a rigid group: x velocity V, y fixed,
// M Z'' = F_z - P L^2 through fix setforce + fix aveforce. The packing itself goes into the data file
// (data_file.hpp), named data_file_name in the deck. Units: LAMMPS lj = gouge's d = k = m = 1.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

#include "gouge/dem/simulation.hpp"
#include "gouge/experiments/step_schedule.hpp"
#include "gouge/experiments/velocity_step.hpp"

namespace gouge::lammps {

/// The files a deck reads and writes, relative to the directory LAMMPS runs in.
inline constexpr const char* deck_file_name = "in.gouge";         // the deck itself
inline constexpr const char* log_file_name = "log.lammps";        // LAMMPS's log (read_log)
inline constexpr const char* data_file_name = "data.gouge";       // read: the prepared packing
inline constexpr const char* series_file_name = "series.lammps";  // written by the shear deck
/// Written by the step deck for realization r = 1, 2, ...: "step slip mu H" per step.
[[nodiscard]] std::string wait_file_name(int r);
[[nodiscard]] std::string record_file_name(int r);

/// The shear deck's sampled quantities, in gouge's series.csv order, after LAMMPS's own first column (the step).
inline constexpr std::array<const char*, 8> series_columns = {
    "t", "slip", "V", "mu", "H", "strain", "contacts_per_particle", "kinetic_energy"};
/// The step deck's per-step quantities after the step.
inline constexpr std::array<const char*, 3> phase_columns = {"slip", "mu", "H"};

/// The prepared layer as a deck sees it.
struct Layer {
  dem::Scene scene;  // dt, skin, k, k_t, mu_e, zeta, P, L, V, m
  std::size_t grains = 0, bottom_wall_grains = 0, top_wall_grains = 0;
  double H0 = 0.0;        // thickness at the start of shear [d]
  double H_offset = 0.0;  // gouge's H minus the mean z of the top-wall grains [d]: H = <z_top> + H_offset
};
/// The layer of a Simulation after experiments::prepare (the top-wall grains' mean height against sim.thickness()).
[[nodiscard]] Layer layer_of(const dem::Simulation& prepared);

/// A shear at the scene's V for `steps` steps, sampled every `sample_every` steps.
struct ShearRun {
  std::int64_t steps = 0;           // shear steps, >= 0
  std::int64_t sample_every = 100;  // fix ave/time writes a row on every multiple, >= 1
  std::int64_t thermo_every = 100;  // LAMMPS's thermo output interval, >= 1
  /// fix ave/time writes on multiples of sample_every only: the last row is at this step.
  [[nodiscard]] std::int64_t last_sample() const noexcept { return steps / sample_every * sample_every; }
};
/// thermo_every about a hundredth of the run, a multiple of sample_every. Throws dem::InvalidParameter for
/// steps < 0 or sample_every < 1.
[[nodiscard]] ShearRun shear_run(std::int64_t steps, std::int64_t sample_every);

/// A velocity step as the deck runs it: shear at V_prepare, then at V1; per realization a wait at V1, the
/// switch to V2 and the record, the switch back to V1.
struct StepRun {
  double V1 = 0.0, V2 = 0.0, V_prepare = 0.0;  // [d sqrt(k/m)]
  experiments::StepSchedule schedule;          // every duration, from gouge::experiments
  std::int64_t thermo_every = 100;
};

/// Throws UnsupportedModel for a contact model no deck computes: sliding_rule = paper. LAMMPS's `tangential
/// linear_history` shortens the spring along itself at the Coulomb limit and applies F_t = -k_t Delta, which is
/// dem::SlidingRule::linear_history; none of its tangential models puts the force against the slip velocity
/// as the paper's rule does. Every deck function calls it on the layer's scene.
void check_exportable(const dem::Scene& scene);

/// Throws UnsupportedOption for what a deck does not run: branch (a copy of the layer with its contact
/// history; LAMMPS's restart files do not keep the granular history), ramp_tau != 0, independent_seeds.
void check_exportable(const experiments::StepOptions& options);

/// The step run of options on the prepared layer: tau_guess from the layer's thickness now (the deck's
/// counts are fixed before its preparation shear, where gouge dem step takes the thickness after it), the
/// durations from experiments::step_schedule. Validates options (dem::InvalidParameter) and checks them
/// with check_exportable, and the layer's scene with check_exportable.
[[nodiscard]] StepRun step_run(const dem::Simulation& prepared, const experiments::StepOptions& options);

/// Who wrote the deck and what reads its output back, for the deck's header comment.
struct DeckOrigin {
  std::string writer = "gouge::lammps";              // "written by <writer>."
  std::string reader = "gouge::lammps::read_table";  // "read back by <reader>."
};

/// The deck of a shear run (check_exportable(layer.scene) first): writes series_file_name, one row per sample (step, then series_columns).
[[nodiscard]] std::string shear_deck(const Layer& layer, const ShearRun& run, const DeckOrigin& origin = {});
/// The deck of a velocity step (check_exportable(layer.scene) first): writes wait_file_name(r) and record_file_name(r) for each realization.
[[nodiscard]] std::string step_deck(const Layer& layer, const StepRun& run, const DeckOrigin& origin = {});

/// The command line that runs deck_file_name on np MPI ranks in its directory, writing log_file_name:
/// "mpirun -np NP lmp -in in.gouge -log log.lammps -screen none".
[[nodiscard]] std::string run_command(int np);
/// A POSIX shell script that runs the deck from its own directory: NP ranks (default np; mpirun only when NP > 1),
/// LMP the executable (default lmp), extra arguments passed on to LAMMPS; `then` is the comment line saying
/// what to run afterwards.
[[nodiscard]] std::string run_script(int np, const std::string& then);

}  // namespace gouge::lammps
