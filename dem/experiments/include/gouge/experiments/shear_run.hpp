// SPDX-License-Identifier: MIT
// A steady-shear run of a prepared layer (what `gouge dem run` does): N shear steps with the outputs due at their
// intervals (series rows, velocity profiles, snapshots, the steady averages), a checkpoint every K steps, and a
// resume from a checkpoint that reproduces the uninterrupted run byte for byte. The outputs go to the caller's
// streams and callbacks; the run keeps the length and the CRC-32 of every stream it appends to, so that a resume
// can check the files it continues.
#pragma once

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <stdexcept>
#include <string>

#include "gouge/dem/errors.hpp"
#include "gouge/dem/simulation.hpp"
#include "gouge/experiments/observers.hpp"
#include "gouge/experiments/prepare.hpp"
#include "gouge/experiments/steady_shear.hpp"

namespace gouge::experiments {

/// What a run records and how often (intervals in shear steps, counted from the start of shear).
struct ShearRunOptions {
  std::int64_t sample_every = 100;    // a series row and a steady-average sample every this many steps; >= 1
  double transient_strain = 0.0;      // samples with |slip| / H0 >= this enter the steady averages [-]; >= 0
  bool series = true;                 // write the series (ShearRunSinks::series)
  int profile_bins = 10;              // bins of the velocity profile; >= 1 when profile_every > 0
  std::int64_t profile_every = 0;     // a velocity profile every this many steps; 0: none
  std::int64_t snapshot_every = 0;    // a snapshot every this many steps; 0: none
  bool snapshot_walls = true;         // snapshots include the wall grains
  std::int64_t checkpoint_every = 0;  // a checkpoint every this many steps (and at step 0); 0: none
};

/// Throws dem::InvalidParameter (scope "ShearRunOptions") naming the first field out of range.
void validate(const ShearRunOptions& options);

/// An output the run appends to: its length and the CRC-32 (zlib's crc32) of those bytes.
struct AppendedOutput {
  std::uint64_t bytes = 0;
  std::uint32_t crc = 0;
};

/// The run-state record: everything besides the engine that a run needs to continue (saved in every checkpoint).
struct ShearRunState {
  std::int64_t shear_start_step = 0;   // engine steps at the start of shear
  std::int64_t total_shear_steps = 0;  // N
  std::int64_t done = -1;              // last shear step whose outputs are written (-1: none yet)
  double H0 = 0.0;                     // thickness at the start of shear [d]
  AppendedOutput series, profile;      // as the streams stood at this state
  std::int64_t snapshots = 0;          // snapshots handed out (the next one's index)
  SteadyShearAverage::State steady;    // the steady averages' running sums
  double wall_seconds = 0.0;           // preparation and shear so far (of a resumed run: up to its checkpoint) [s]
  double prepare_seconds = 0.0;        // [s]
  std::int64_t prepare_steps = 0;
  bool settled = false;      // the preparation met its criteria
  std::int64_t resumes = 0;  // times the run was continued from a checkpoint
};

/// The state at the start of shear of a layer just prepared (prepare(sim) returned `preparation` after
/// prepare_seconds of wall time): N = total_shear_steps >= 1.
[[nodiscard]] ShearRunState start_state(const dem::Simulation& sim, const Preparation& preparation, double prepare_seconds,
                                        std::int64_t total_shear_steps);

/// Prepares sim (prepare(sim, progress)) and returns the state at the start of shear (start_state), with the
/// preparation's wall time measured and total_shear_steps = steps_of(H0) for the thickness H0 it reached.
/// Throws dem::PhysicsFailure from the preparation.
[[nodiscard]] ShearRunState prepare_shear(dem::Simulation& sim, const std::function<std::int64_t(double H0)>& steps_of,
                                          const PrepareProgress& progress = {});

/// Where the run's outputs go. Streams are appended to and flushed before every checkpoint; a stream in a failed
/// state stops the run with std::runtime_error.
struct ShearRunSinks {
  std::ostream* series = nullptr;   // required when options.series
  std::ostream* profile = nullptr;  // required when options.profile_every > 0
  /// Required when options.snapshot_every > 0: snapshot number `index` (0, 1, ...).
  std::function<void(const Snapshot& snap, std::int64_t index)> snapshot;
  /// Required when options.checkpoint_every > 0: the bytes of a run checkpoint (read_checkpoint reads them
  /// back); the streams hold everything it records when it is called.
  std::function<void(const std::string& checkpoint)> checkpoint;
  /// Optional, every progress_every steps: the simulation, the shear step reached and the state.
  std::function<void(const dem::Simulation& sim, std::int64_t step, const ShearRunState& state)> progress;
  std::int64_t progress_every = 200;
};

/// The shear blew up: the engine's PhysicsFailure with the shear step, N and the slip where it happened. The
/// streams hold the outputs up to the last step written.
class ShearFailure : public dem::PhysicsFailure {
 public:
  ShearFailure(const std::string& what, std::int64_t step, std::int64_t total, double slip)
      : dem::PhysicsFailure(what), step_(step), total_(total), slip_(slip) {}
  [[nodiscard]] std::int64_t step() const noexcept { return step_; }
  [[nodiscard]] std::int64_t total() const noexcept { return total_; }
  [[nodiscard]] double slip() const noexcept { return slip_; }

 private:
  std::int64_t step_, total_;
  double slip_;
};

/// Shears sim from state.done to state.total_shear_steps. A fresh state (done = -1) first writes the CSV
/// headers and the outputs of step 0; a resumed one continues where its checkpoint left off, writing exactly
/// what the uninterrupted run writes after it. The outputs due at step s: a series row and a steady sample
/// when s is a multiple of sample_every or s = N, a profile and a snapshot at their multiples. On return state
/// holds the end of the run (its steady sums and wall time). Trajectories do not depend on the intervals.
/// Throws ShearFailure on a blow-up.
void run_shear(dem::Simulation& sim, ShearRunState& state, const ShearRunOptions& options, const ShearRunSinks& sinks);

/// The steady-shear averages of a state (mu, H, contacts and the inertial number).
[[nodiscard]] SteadyShear steady_result(const ShearRunState& state, const ShearRunOptions& options, const dem::Scene& scene);

/// A run checkpoint: a header (magic, format version, the lengths of its two parts and their CRC-32), the run
/// state, then the engine's checkpoint (Simulation::save, itself checksummed).
void save_checkpoint(std::ostream& out, const ShearRunState& state, const dem::Simulation& sim);

struct ShearCheckpoint {
  ShearRunState state;
  dem::Simulation sim;
};

/// Reads a run checkpoint; throws dem::CheckpointError naming what is wrong (truncated, a CRC that does not
/// match, a count or value that does not fit) before anything of it is used.
[[nodiscard]] ShearCheckpoint read_checkpoint(std::istream& in);

/// Why a resume refuses an output file.
enum class OutputProblem { missing, shorter, different };

/// A file the run appended to does not hold what the checkpoint recorded: the resume would leave a series with
/// a hole or changed rows, so it is refused. name() is the output's name as the caller gave it.
class OutputMismatch : public std::runtime_error {
 public:
  OutputMismatch(std::string name, OutputProblem problem, const std::string& what)
      : std::runtime_error(what), name_(std::move(name)), problem_(problem) {}
  [[nodiscard]] const std::string& name() const noexcept { return name_; }
  [[nodiscard]] OutputProblem problem() const noexcept { return problem_; }

 private:
  std::string name_;
  OutputProblem problem_;
};

/// Checks an output before a resume: `in` (nullptr: the file is missing) must begin with the `recorded.bytes`
/// bytes whose CRC-32 the checkpoint holds. Returns the length found (>= recorded.bytes; the caller truncates
/// the file back to recorded.bytes, which drops what was written after the checkpoint). Throws OutputMismatch.
std::uint64_t verify_output(std::istream* in, const AppendedOutput& recorded, const std::string& name);

}  // namespace gouge::experiments
