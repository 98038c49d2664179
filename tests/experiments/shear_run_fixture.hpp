// SPDX-License-Identifier: MIT
// A shear run of the tiny layer through the library alone: outputs in memory, every checkpoint kept with the
// outputs' lengths at that moment, and a resume from a checkpoint and the outputs "on disk".
#pragma once

#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "gouge/experiments/prepare.hpp"
#include "gouge/experiments/shear_output.hpp"
#include "gouge/experiments/shear_run.hpp"
#include "tiny_layer.hpp"

namespace gouge::experiments::test {

// The tiny layer prepared once (handed out as fresh copies through the engine's checkpoint).
inline dem::Simulation prepared_tiny() {
  static const std::string packing = [] {
    dem::Simulation sim(tiny_scene());
    prepare(sim);
    std::ostringstream out(std::ios::binary);
    sim.save(out);
    return std::move(out).str();
  }();
  std::istringstream in(packing, std::ios::binary);
  return dem::Simulation::load(in);
}

inline ShearRunOptions tiny_run_options(std::int64_t checkpoint_every) {
  ShearRunOptions o;
  o.sample_every = 10;
  o.transient_strain = 0.002;  // the run reaches strain ~0.005
  o.profile_bins = 4;
  o.profile_every = 40;
  o.snapshot_every = 120;
  o.checkpoint_every = checkpoint_every;
  return o;
}
inline constexpr std::int64_t tiny_run_steps = 300;

// What a run wrote: the streams, the snapshots by index, and every checkpoint with the streams' lengths then.
struct RunOutputs {
  std::string series, profile;
  std::map<std::int64_t, std::string> snapshots;
  struct Saved {
    std::string checkpoint;
    std::size_t series_bytes = 0, profile_bytes = 0;
  };
  std::vector<Saved> checkpoints;
  ShearRunState end;
};

// Runs state on sim with the streams starting from `series` and `profile` (a resume's files, already truncated).
inline RunOutputs run_tiny(dem::Simulation& sim, ShearRunState state, const ShearRunOptions& o, std::string series = {},
                           std::string profile = {}) {
  RunOutputs r;
  std::ostringstream s(std::move(series), std::ios::binary | std::ios::ate);
  std::ostringstream p(std::move(profile), std::ios::binary | std::ios::ate);
  ShearRunSinks sinks;
  sinks.series = &s;
  sinks.profile = &p;
  sinks.snapshot = [&](const Snapshot& snap, std::int64_t index) {
    std::ostringstream os;
    write_vtk(os, snap);
    r.snapshots[index] = os.str();
  };
  sinks.checkpoint = [&](const std::string& bytes) { r.checkpoints.push_back({bytes, s.str().size(), p.str().size()}); };
  run_shear(sim, state, o, sinks);
  r.series = s.str();
  r.profile = p.str();
  r.end = state;
  return r;
}

// The uninterrupted run (with checkpoints every checkpoint_every steps; they do not change the outputs).
inline RunOutputs fresh_tiny(std::int64_t checkpoint_every) {
  dem::Simulation sim = prepared_tiny();
  const ShearRunState st = start_state(sim, Preparation{true, sim.steps(), sim.time()}, 0.0, tiny_run_steps);
  return run_tiny(sim, st, tiny_run_options(checkpoint_every));
}

// A resume as `gouge dem run --resume` does it: read the checkpoint, check both outputs (truncating them back),
// continue. Throws dem::CheckpointError or OutputMismatch when it refuses.
inline RunOutputs resume_tiny(const std::string& checkpoint, std::optional<std::string> series,
                              std::optional<std::string> profile, std::int64_t checkpoint_every) {
  std::istringstream in(checkpoint, std::ios::binary);
  ShearCheckpoint ck = read_checkpoint(in);
  auto check = [](std::optional<std::string>& text, const AppendedOutput& rec, const char* name) {
    std::optional<std::istringstream> file;
    if (text) file.emplace(*text, std::ios::binary);
    const std::uint64_t found = verify_output(file ? &*file : nullptr, rec, name);
    if (found != text->size()) throw std::logic_error("verify_output: wrong length");
    text->resize(rec.bytes);
  };
  check(series, ck.state.series, "series.csv");
  check(profile, ck.state.profile, "profile.csv");
  ++ck.state.resumes;
  return run_tiny(ck.sim, ck.state, tiny_run_options(checkpoint_every), std::move(*series), std::move(*profile));
}

}  // namespace gouge::experiments::test
