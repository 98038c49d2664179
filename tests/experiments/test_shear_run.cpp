// SPDX-License-Identifier: MIT
// The shear run of gouge::experiments: outputs at their intervals, checkpoints that do not change them, a resume
// that continues byte for byte, and the checks that refuse a damaged checkpoint or output.
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>

#include "gouge/dem/errors.hpp"
#include "gouge/experiments/shear_run.hpp"
#include "shear_run_fixture.hpp"

using namespace gouge;
using namespace gouge::experiments;
using namespace gouge::experiments::test;

namespace {
std::size_t lines(const std::string& s) { return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n')); }

const RunOutputs& plain() {
  static const RunOutputs r = fresh_tiny(0);
  return r;
}
const RunOutputs& checkpointed() {
  static const RunOutputs r = fresh_tiny(100);
  return r;
}
}  // namespace

TEST_CASE("shear run: a header, a row at every sample, profiles and snapshots at their intervals", "[experiments]") {
  const RunOutputs& r = plain();
  CHECK(r.series.rfind(series_header(), 0) == 0);
  CHECK(lines(r.series) == 1 + tiny_run_steps / 10 + 1);         // header, steps 0, 10, ..., 300
  CHECK(lines(r.profile) == 1 + 4 * (tiny_run_steps / 40 + 1));  // header, 4 bins at 0, 40, ..., 280
  CHECK(r.snapshots.size() == 3);                                // 0, 120, 240
  CHECK(r.end.done == tiny_run_steps);
  CHECK(r.end.series.bytes == r.series.size());
  CHECK(r.end.steady.mu.n > 0);
  CHECK(r.checkpoints.empty());
}

TEST_CASE("shear run: checkpoints leave the outputs unchanged and record the streams' lengths", "[experiments]") {
  const RunOutputs& c = checkpointed();
  CHECK(c.series == plain().series);
  CHECK(c.profile == plain().profile);
  CHECK(c.snapshots == plain().snapshots);
  REQUIRE(c.checkpoints.size() == 3);  // steps 0, 100, 200 (none at the end)
  for (const auto& saved : c.checkpoints) {
    std::istringstream in(saved.checkpoint, std::ios::binary);
    const ShearCheckpoint ck = read_checkpoint(in);
    CHECK(ck.state.series.bytes == saved.series_bytes);
    CHECK(ck.state.profile.bytes == saved.profile_bytes);
  }
}

TEST_CASE("shear run: a resume from every checkpoint gives the uninterrupted run's bytes", "[experiments]") {
  const RunOutputs& c = checkpointed();
  for (const auto& saved : c.checkpoints) {
    // the files as a kill leaves them: longer than recorded, with the rows written after the checkpoint
    const std::string series = c.series.substr(0, saved.series_bytes + 37);
    const std::string profile = c.profile.substr(0, saved.profile_bytes + 5);
    const RunOutputs r = resume_tiny(saved.checkpoint, series, profile, 100);
    CHECK(r.series == c.series);
    CHECK(r.profile == c.profile);
    for (const auto& [index, text] : r.snapshots) CHECK(text == c.snapshots.at(index));
    CHECK(r.end.steady.mu.mean == c.end.steady.mu.mean);
    CHECK(r.end.steady.H.m2 == c.end.steady.H.m2);
    CHECK(r.end.resumes == 1);
  }
}

TEST_CASE("shear run: a resume refuses a missing, shorter or changed output and names it", "[experiments]") {
  const RunOutputs& c = checkpointed();
  const auto& saved = c.checkpoints.at(1);
  auto problem = [&](std::optional<std::string> series) {
    try {
      (void)resume_tiny(saved.checkpoint, std::move(series), c.profile.substr(0, saved.profile_bytes), 100);
    } catch (const OutputMismatch& e) {
      CHECK(e.name() == "series.csv");
      CHECK(std::string(e.what()).find("series.csv") != std::string::npos);
      return e.problem();
    }
    FAIL("the resume was not refused");
    return OutputProblem::missing;
  };
  CHECK(problem(std::nullopt) == OutputProblem::missing);
  CHECK(problem(c.series.substr(0, saved.series_bytes - 1)) == OutputProblem::shorter);
  std::string padded = c.series.substr(0, 1000);  // what `truncate -s` then a padding resume would leave
  padded.resize(saved.series_bytes + 10, '\0');
  CHECK(problem(padded) == OutputProblem::different);
  std::string changed = c.series.substr(0, saved.series_bytes);
  changed[changed.size() / 2] ^= 0x01;
  CHECK(problem(changed) == OutputProblem::different);
}

TEST_CASE("shear run: a damaged checkpoint is refused with CheckpointError", "[experiments]") {
  const std::string& ck = checkpointed().checkpoints.at(1).checkpoint;
  auto refused = [](const std::string& bytes) {
    std::istringstream in(bytes, std::ios::binary);
    try {
      (void)read_checkpoint(in);
    } catch (const dem::CheckpointError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK(refused(ck).empty());
  CHECK(refused(ck.substr(0, ck.size() - 1)).find("truncated") != std::string::npos);
  CHECK(refused(ck + "x").find("after the end") != std::string::npos);
  std::string flipped = ck;
  for (int b = 0; b < 8; ++b) flipped[ck.size() / 2 + static_cast<std::size_t>(b)] ^= static_cast<char>(0xa5);
  CHECK(refused(flipped).find("CRC-32") != std::string::npos);
  std::string bad_magic = ck;
  bad_magic[0] = 'X';
  CHECK(refused(bad_magic).find("magic") != std::string::npos);
}

TEST_CASE("shear run: options out of range name the field", "[experiments]") {
  ShearRunOptions o;
  o.sample_every = 0;
  try {
    validate(o);
    FAIL("accepted sample_every = 0");
  } catch (const dem::InvalidParameter& e) {
    CHECK(e.field() == "sample_every");
  }
}

TEST_CASE("prepare: progress after every window, then the shear starts at V with the slip at 0", "[experiments]") {
  const dem::Scene scene = tiny_scene();
  dem::Simulation sim(scene);
  std::vector<PrepareStatus> seen;
  const Preparation p = prepare(sim, [&](const PrepareStatus& s) { seen.push_back(s); });
  REQUIRE(!seen.empty());
  CHECK(p.steps == sim.steps());
  CHECK(p.time == Approx(sim.time()));
  CHECK(seen.back().time == Approx(p.time));
  CHECK(seen.back().max_time == scene.prepare_max_time);
  for (std::size_t w = 1; w < seen.size(); ++w) CHECK(seen[w].time > seen[w - 1].time);
  if (p.settled) {
    CHECK(seen.back().good_windows == seen.back().needed_windows + 1);
    CHECK(std::abs(seen.back().pressure_ratio - 1.0) < scene.settle_pressure_tol);
  }
  CHECK(sim.phase() == dem::Phase::Shearing);
  CHECK(sim.slip() == 0.0);
  CHECK(sim.wall_velocity() == scene.V);
  CHECK(sim.wall_velocity_z() == 0.0);

  dem::Scene open = scene;
  open.walls = false;
  dem::Simulation no_walls(open);
  try {
    (void)prepare(no_walls);
    FAIL("prepared a layer without walls");
  } catch (const dem::InvalidParameter& e) {
    CHECK(e.field() == "walls");
  }
}

TEST_CASE("prepare_shear: the prepared layer's state at the start of shear, its length from the thickness reached",
          "[experiments]") {
  dem::Simulation sim(tiny_scene());
  dem::Simulation twin(tiny_scene());
  double H_seen = 0.0;
  int statuses = 0;
  const ShearRunState s = prepare_shear(
      sim, [&](double H0) { return static_cast<std::int64_t>(std::ceil(100.0 * (H_seen = H0))); },
      [&](const PrepareStatus&) { ++statuses; });
  const Preparation p = prepare(twin);  // the same preparation alone
  CHECK(H_seen == sim.thickness());
  CHECK(s.H0 == sim.thickness());
  CHECK(s.total_shear_steps == static_cast<std::int64_t>(std::ceil(100.0 * sim.thickness())));
  CHECK(s.shear_start_step == sim.steps());
  CHECK(s.prepare_steps == p.steps);
  CHECK(s.settled == p.settled);
  CHECK(s.prepare_seconds > 0.0);
  CHECK(s.wall_seconds == s.prepare_seconds);
  CHECK(s.done == -1);
  CHECK(statuses > 0);
  CHECK_THROWS_AS(prepare_shear(twin, [](double) { return std::int64_t{0}; }), dem::InvalidParameter);  // N >= 1
}
