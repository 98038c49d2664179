// SPDX-License-Identifier: MIT
// Randomized corruption of a real run checkpoint and of real outputs (fixed seeds): truncations, byte flips and
// swapped sections. Every resume either refuses with a typed error (dem::CheckpointError, OutputMismatch) or
// produces exactly the uninterrupted run's bytes. Built and run under ASan+UBSan in CI (label sanitize).
#include <catch2/catch.hpp>

#include <random>

#include "gouge/dem/errors.hpp"
#include "shear_run_fixture.hpp"

using namespace gouge;
using namespace gouge::experiments;
using namespace gouge::experiments::test;

namespace {

enum class Damage { truncate, flip, swap };

// One damage of kind `d` at random places of `s` (not empty).
std::string damaged(std::string s, Damage d, std::mt19937_64& rng) {
  auto pos = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
  switch (d) {
    case Damage::truncate: s.resize(pos(s.size())); break;
    case Damage::flip: {
      const std::size_t bytes = 1 + pos(8), at = pos(s.size());
      for (std::size_t b = 0; b < bytes && at + b < s.size(); ++b)
        s[at + b] = static_cast<char>(s[at + b] ^ static_cast<char>(1 + pos(255)));
      break;
    }
    case Damage::swap: {
      const std::size_t len = 1 + pos(std::min<std::size_t>(64, s.size() / 2));
      const std::size_t a = pos(s.size() - 2 * len + 1);
      const std::size_t b = a + len + pos(s.size() - a - 2 * len + 1);
      std::swap_ranges(s.begin() + static_cast<std::ptrdiff_t>(a), s.begin() + static_cast<std::ptrdiff_t>(a + len),
                       s.begin() + static_cast<std::ptrdiff_t>(b));
      break;
    }
  }
  return s;
}

struct Tally {
  int refused = 0, identical = 0;
};

// Resumes from damaged inputs; a resume that neither refuses nor reproduces `full` fails the test.
void check_resume(const RunOutputs& full, const std::string& ck, std::optional<std::string> series,
                  std::optional<std::string> profile, Tally& tally) {
  try {
    const RunOutputs r = resume_tiny(ck, std::move(series), std::move(profile), 100);
    REQUIRE(r.series == full.series);
    REQUIRE(r.profile == full.profile);
    for (const auto& [index, text] : r.snapshots) REQUIRE(text == full.snapshots.at(index));
    REQUIRE(r.end.steady.mu.mean == full.end.steady.mu.mean);
    ++tally.identical;
  } catch (const dem::CheckpointError&) {
    ++tally.refused;
  } catch (const OutputMismatch&) {
    ++tally.refused;
  }
}

}  // namespace

TEST_CASE("shear run corruption: damaged checkpoints and outputs are refused or resume exactly",
          "[experiments][corruption]") {
  const RunOutputs full = fresh_tiny(100);
  REQUIRE(full.checkpoints.size() == 3);
  std::mt19937_64 rng(20261224);
  const Damage kinds[] = {Damage::truncate, Damage::flip, Damage::swap};
  Tally ck_tally, out_tally;
  for (int trial = 0; trial < 300; ++trial) {
    const auto& saved = full.checkpoints[static_cast<std::size_t>(trial) % full.checkpoints.size()];
    const Damage kind = kinds[(trial / 3) % 3];
    // the files after a kill somewhere between this checkpoint and the end: what was written after it is there too
    auto after_kill = [&](const std::string& whole, std::size_t recorded) {
      return whole.substr(0, recorded + std::uniform_int_distribution<std::size_t>(0, whole.size() - recorded)(rng));
    };
    const std::string series = after_kill(full.series, saved.series_bytes);
    const std::string profile = after_kill(full.profile, saved.profile_bytes);
    check_resume(full, damaged(saved.checkpoint, kind, rng), series, profile, ck_tally);
    const bool which = trial % 2 == 0;
    check_resume(full, saved.checkpoint, which ? damaged(series, kind, rng) : series,
                 which ? profile : damaged(profile, kind, rng), out_tally);
  }
  INFO("checkpoint damages: " << ck_tally.refused << " refused, " << ck_tally.identical << " identical; outputs: "
                              << out_tally.refused << " refused, " << out_tally.identical << " identical");
  CHECK(ck_tally.refused + ck_tally.identical == 300);
  CHECK(ck_tally.refused > 250);    // a damaged checkpoint is nearly always refused (CRC-32)
  CHECK(out_tally.refused > 50);    // damages inside the recorded prefix
  CHECK(out_tally.identical > 50);  // damages past it are truncated away
}
