// SPDX-License-Identifier: MIT
// The steady-shear run, its checkpoints and the checks of a resume (see shear_run.hpp).
#include "gouge/experiments/shear_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <istream>
#include <numeric>
#include <ostream>
#include <sstream>

#include "gouge/dem/checksum.hpp"
#include "gouge/experiments/shear_output.hpp"

namespace gouge::experiments {

namespace {

void require(bool ok, const char* field, double value, const char* allowed) {
  if (!ok) throw dem::InvalidParameter(field, value, allowed, "ShearRunOptions");
}

}  // namespace

void validate(const ShearRunOptions& o) {
  require(o.sample_every >= 1, "sample_every", static_cast<double>(o.sample_every), ">= 1");
  require(std::isfinite(o.transient_strain) && o.transient_strain >= 0.0, "transient_strain", o.transient_strain, ">= 0");
  require(o.profile_every >= 0, "profile_every", static_cast<double>(o.profile_every), ">= 0");
  require(o.profile_every == 0 || o.profile_bins >= 1, "profile_bins", o.profile_bins, ">= 1");
  require(o.snapshot_every >= 0, "snapshot_every", static_cast<double>(o.snapshot_every), ">= 0");
  require(o.checkpoint_every >= 0, "checkpoint_every", static_cast<double>(o.checkpoint_every), ">= 0");
}

ShearRunState start_state(const dem::Simulation& sim, const Preparation& preparation, double prepare_seconds,
                          std::int64_t total_shear_steps) {
  if (total_shear_steps < 1)
    throw dem::InvalidParameter("total_shear_steps", static_cast<double>(total_shear_steps), ">= 1", "ShearRunState");
  ShearRunState s;
  s.shear_start_step = sim.steps();
  s.total_shear_steps = total_shear_steps;
  s.H0 = sim.thickness();
  s.wall_seconds = prepare_seconds;
  s.prepare_seconds = prepare_seconds;
  s.prepare_steps = preparation.steps;
  s.settled = preparation.settled;
  return s;
}

ShearRunState prepare_shear(dem::Simulation& sim, const std::function<std::int64_t(double H0)>& steps_of,
                            const PrepareProgress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const Preparation prep = prepare(sim, progress);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return start_state(sim, prep, seconds, steps_of(sim.thickness()));
}

SteadyShear steady_result(const ShearRunState& state, const ShearRunOptions& options, const dem::Scene& scene) {
  const SteadyShearAverage avg(options.transient_strain, state.H0, state.steady);
  return avg.result({scene.V, scene.P, scene.m});
}

void run_shear(dem::Simulation& sim, ShearRunState& state, const ShearRunOptions& o, const ShearRunSinks& sinks) {
  validate(o);
  const bool profile = o.profile_every > 0, snapshots = o.snapshot_every > 0, checkpoints = o.checkpoint_every > 0;
  if ((o.series && sinks.series == nullptr) || (profile && sinks.profile == nullptr) || (snapshots && !sinks.snapshot) ||
      (checkpoints && !sinks.checkpoint))
    throw dem::InvalidParameter("sinks", "an output without its sink", "a sink for every output the options ask for",
                                "run_shear");
  const std::int64_t N = state.total_shear_steps;
  if (N < 1 || state.done < -1 || state.done > N || !(state.H0 > 0.0))
    throw dem::InvalidParameter("state",
                                "total_shear_steps = " + std::to_string(N) + ", done = " + std::to_string(state.done) +
                                    ", H0 = " + std::to_string(state.H0),
                                "total_shear_steps >= 1, -1 <= done <= total_shear_steps, H0 > 0", "run_shear");
  const auto t_start = std::chrono::steady_clock::now();
  const double wall_before = state.wall_seconds;
  auto wall_now = [&] {
    return wall_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  };
  SteadyShearAverage steady(o.transient_strain, state.H0, state.steady);

  auto append = [](std::ostream& os, AppendedOutput& rec, const std::string& text) {
    os.write(text.data(), static_cast<std::streamsize>(text.size()));
    rec.bytes += text.size();
    rec.crc = dem::checksum(rec.crc, text.data(), text.size());
  };
  auto flush = [&] {
    for (std::ostream* os : {o.series ? sinks.series : nullptr, profile ? sinks.profile : nullptr}) {
      if (os == nullptr) continue;
      os->flush();
      if (!*os) throw std::runtime_error("run_shear: an output stream failed (a full disk or a closed file?)");
    }
  };
  // The outputs due at shear step s (already taken).
  auto observe = [&](const dem::Simulation& s, std::int64_t step) {
    const double t = static_cast<double>(step) * s.scene().dt;
    if (step % o.sample_every == 0 || step == N) {
      if (o.series) append(*sinks.series, state.series, series_row(s, t, step, state.H0));
      steady(s);
    }
    if (profile && step % o.profile_every == 0)
      append(*sinks.profile, state.profile, profile_rows(velocity_profile(s, o.profile_bins), t, s.slip()));
    if (snapshots && step % o.snapshot_every == 0) sinks.snapshot(snapshot(s, o.snapshot_walls, t), state.snapshots++);
    state.done = step;
  };
  auto checkpoint = [&](const dem::Simulation& s) {
    flush();
    ShearRunState saved = state;
    saved.steady = steady.state();
    saved.wall_seconds = wall_now();
    std::ostringstream os(std::ios::binary);
    save_checkpoint(os, saved, s);
    sinks.checkpoint(std::move(os).str());
  };

  try {
    if (state.done < 0) {
      if (o.series) append(*sinks.series, state.series, series_header());
      if (profile) append(*sinks.profile, state.profile, profile_header());
      observe(sim, 0);
      if (checkpoints) checkpoint(sim);
    }
    // Shear step `next` done: the outputs due there, the checkpoint, the progress.
    auto reached = [&](const dem::Simulation& s, std::int64_t next) {
      const bool due = next % o.sample_every == 0 || next == N || (profile && next % o.profile_every == 0) ||
                       (snapshots && next % o.snapshot_every == 0);
      if (due) observe(s, next);
      state.done = next;
      if (checkpoints && next % o.checkpoint_every == 0 && next < N) checkpoint(s);
      if (sinks.progress && next % sinks.progress_every == 0) sinks.progress(s, next, state);
    };
    // Every interval at which something may be due divides `every`. Stepping in pieces does not change the
    // trajectory.
    std::int64_t every = o.sample_every;
    if (profile) every = std::gcd(every, o.profile_every);
    if (snapshots) every = std::gcd(every, o.snapshot_every);
    if (checkpoints) every = std::gcd(every, o.checkpoint_every);
    if (sinks.progress) every = std::gcd(every, std::max<std::int64_t>(1, sinks.progress_every));
    if (state.done % every != 0 && state.done < N) {  // a resumed run saved at another interval
      const std::int64_t next = std::min(N, (state.done / every + 1) * every);
      sim.step(next - state.done);
      reached(sim, next);
    }
    // The rest in one call, whose threads stay together: `reached` runs between two of its steps.
    if (state.done < N)
      sim.run(
          N - state.done, [&](const dem::Simulation& s) { reached(s, s.steps() - state.shear_start_step); }, every);
  } catch (const dem::PhysicsFailure& e) {
    try {
      flush();
    } catch (const std::runtime_error&) {  // the blow-up is what the caller must hear of
    }
    std::ostringstream os;
    os << "during shear (shear step " << sim.steps() - state.shear_start_step << " of " << N << ", slip " << sim.slip()
       << "): " << e.what();
    throw ShearFailure(os.str(), sim.steps() - state.shear_start_step, N, sim.slip());
  }
  flush();
  if (sinks.progress) sinks.progress(sim, N, state);
  state.steady = steady.state();
  state.wall_seconds = wall_now();
}

// ------------------------------------------------------------------------------------ checkpoints ----
namespace {

constexpr char run_magic[8] = {'G', 'O', 'U', 'G', 'E', 'R', 'U', 'N'};
constexpr std::uint32_t run_version = 1;

template <class T>
void put(std::ostream& o, const T& v) {
  o.write(reinterpret_cast<const char*>(&v), sizeof(T));
}
[[noreturn]] void refuse(const std::string& why) { throw dem::CheckpointError("run checkpoint refused: " + why); }
template <class T>
void get(std::istream& in, T& v, const char* what) {
  in.read(reinterpret_cast<char*>(&v), sizeof(T));
  if (!in) refuse(std::string("truncated in ") + what);
}

// The run state's fields, in the order of the file.
template <class Io, class S>
void state_fields(Io&& io, S& s) {
  io(s.shear_start_step);
  io(s.total_shear_steps);
  io(s.done);
  io(s.H0);
  io(s.series.bytes);
  io(s.series.crc);
  io(s.profile.bytes);
  io(s.profile.crc);
  io(s.snapshots);
  for (auto* m : {&s.steady.mu, &s.steady.H, &s.steady.contacts_per_particle}) {
    io(m->n);
    io(m->mean);
    io(m->m2);
  }
  io(s.wall_seconds);
  io(s.prepare_seconds);
  io(s.prepare_steps);
  io(s.settled);
  io(s.resumes);
}

std::uint64_t state_bytes() {
  std::uint64_t n = 0;
  ShearRunState probe;
  state_fields([&](const auto& f) { n += sizeof(f); }, probe);
  return n;
}

}  // namespace

void save_checkpoint(std::ostream& out, const ShearRunState& state, const dem::Simulation& sim) {
  std::ostringstream st(std::ios::binary), eng(std::ios::binary);
  state_fields([&](const auto& f) { put(st, f); }, state);
  sim.save(eng);
  const std::string a = std::move(st).str(), b = std::move(eng).str();
  const std::uint32_t crc = dem::checksum(dem::checksum(0, a.data(), a.size()), b.data(), b.size());
  out.write(run_magic, sizeof run_magic);
  put(out, run_version);
  put<std::uint64_t>(out, a.size());
  put<std::uint64_t>(out, b.size());
  put(out, crc);
  out.write(a.data(), static_cast<std::streamsize>(a.size()));
  out.write(b.data(), static_cast<std::streamsize>(b.size()));
  if (!out) throw dem::CheckpointError("run checkpoint: the write failed");
}

ShearCheckpoint read_checkpoint(std::istream& in) {
  char m[8] = {};
  in.read(m, sizeof m);
  if (!in || std::memcmp(m, run_magic, sizeof m) != 0) refuse("not a gouge shear-run checkpoint (bad magic)");
  std::uint32_t version = 0;
  std::uint64_t nstate = 0, nengine = 0;
  std::uint32_t crc = 0;
  get(in, version, "the header");
  if (version != run_version)
    refuse("format version " + std::to_string(version) + "; supported: " + std::to_string(run_version));
  get(in, nstate, "the header");
  get(in, nengine, "the header");
  get(in, crc, "the header");
  if (nstate != state_bytes())
    refuse("header: a run state of " + std::to_string(nstate) + " bytes; allowed: " + std::to_string(state_bytes()));
  // read in pieces, so that a corrupt length in a short file fails as truncated instead of allocating it
  std::string data;
  const std::uint64_t total = nstate + nengine;
  if (total < nstate) refuse("header: the engine part's length overflows");
  constexpr std::uint64_t piece = std::uint64_t{1} << 20;
  for (std::uint64_t done = 0; done < total;) {
    const std::uint64_t take = std::min(piece, total - done);
    data.resize(done + take);
    in.read(data.data() + done, static_cast<std::streamsize>(take));
    if (!in)
      refuse("truncated: " + std::to_string(done + static_cast<std::uint64_t>(in.gcount())) + " of the " +
             std::to_string(total) + " bytes the header announces");
    done += take;
  }
  if (in.peek() != std::char_traits<char>::eof()) refuse("bytes after the end the header announces");
  if (dem::checksum(0, data.data(), data.size()) != crc)
    refuse("the CRC-32 does not match the header's (the file was changed or damaged)");
  ShearRunState s;
  {
    std::istringstream st(data.substr(0, nstate), std::ios::binary);
    state_fields(
        [&](auto& f) {
          if constexpr (std::is_same_v<std::remove_reference_t<decltype(f)>, bool>) {
            std::uint8_t byte = 0;
            get(st, byte, "the run state");
            if (byte > 1) refuse("the run state's settled flag is " + std::to_string(byte) + "; allowed: 0 or 1");
            f = byte != 0;
          } else {
            get(st, f, "the run state");
          }
        },
        s);
  }
  const bool finite = std::isfinite(s.H0) && std::isfinite(s.wall_seconds) && std::isfinite(s.prepare_seconds);
  if (s.total_shear_steps < 1 || s.done < 0 || s.done > s.total_shear_steps || s.shear_start_step < 0 || s.snapshots < 0 ||
      s.prepare_steps < 0 || s.resumes < 0 || !finite || !(s.H0 > 0.0) || s.wall_seconds < 0.0)
    refuse("the run state's counts do not fit together (shear steps " + std::to_string(s.done) + " of " +
           std::to_string(s.total_shear_steps) + ")");
  for (const RunningMean* r : {&s.steady.mu, &s.steady.H, &s.steady.contacts_per_particle})
    if (r->n < 0 || r->n > s.total_shear_steps + 1 || !std::isfinite(r->mean) || !std::isfinite(r->m2) || r->m2 < 0.0)
      refuse("a steady average's sums are out of range");
  std::istringstream eng(data.substr(nstate), std::ios::binary);
  data.clear();
  dem::Simulation sim = dem::Simulation::load(eng);
  if (sim.steps() != s.shear_start_step + s.done)
    refuse("the engine is at step " + std::to_string(sim.steps()) + "; the run state says " +
           std::to_string(s.shear_start_step + s.done));
  return {s, std::move(sim)};
}

std::uint64_t verify_output(std::istream* in, const AppendedOutput& recorded, const std::string& name) {
  const std::string of = std::to_string(recorded.bytes) + " bytes";
  if (in == nullptr || !*in)
    throw OutputMismatch(name, OutputProblem::missing,
                         name + " is missing; the checkpoint records " + of + " of it (restore it or start anew)");
  std::uint32_t crc = 0;
  std::uint64_t done = 0;
  std::string buf(std::size_t{1} << 16, '\0');
  while (done < recorded.bytes) {
    const auto take = static_cast<std::streamsize>(std::min<std::uint64_t>(buf.size(), recorded.bytes - done));
    in->read(buf.data(), take);
    const auto got = static_cast<std::uint64_t>(in->gcount());
    crc = dem::checksum(crc, buf.data(), got);
    done += got;
    if (got < static_cast<std::uint64_t>(take)) break;
  }
  if (done < recorded.bytes)
    throw OutputMismatch(name, OutputProblem::shorter,
                         name + " has " + std::to_string(done) + " bytes; the checkpoint records " + of +
                             " (truncated since?): the resume would leave a hole in it");
  if (crc != recorded.crc)
    throw OutputMismatch(name, OutputProblem::different,
                         name + ": its first " + of + " differ from what the checkpoint recorded (CRC-32)");
  in->clear();
  std::uint64_t rest = 0;
  while (in->read(buf.data(), static_cast<std::streamsize>(buf.size())) || in->gcount() > 0)
    rest += static_cast<std::uint64_t>(in->gcount());
  return recorded.bytes + rest;
}

}  // namespace gouge::experiments
