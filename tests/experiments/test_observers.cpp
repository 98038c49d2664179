// SPDX-License-Identifier: MIT
// The velocity-profile binning (one for gouge dem run and the velocity step) and the snapshot, on a tiny layer.
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>

#include "gouge/dem/errors.hpp"
#include "gouge/experiments/observers.hpp"
#include "gouge/experiments/prepare.hpp"
#include "gouge/experiments/velocity_step.hpp"
#include "tiny_layer.hpp"

using namespace gouge;
using namespace gouge::experiments;

namespace {
dem::Simulation sheared_layer() {
  dem::Simulation sim(test::tiny_scene());
  prepare(sim);
  sim.set_wall_velocity(1e-2);
  sim.step(200);
  return sim;
}
}  // namespace

TEST_CASE("velocity profile: every grain in one bin, bin means by hand, NaN where no grain is", "[experiments][dem]") {
  const dem::Simulation sim = sheared_layer();
  const auto x = sim.positions(), v = sim.velocities();
  const double z0 = sim.bottom_wall_z() + 0.5, H = sim.thickness();
  for (int bins : {1, 4, 300}) {
    INFO("bins = " << bins);
    const VelocityProfile p = velocity_profile(sim, bins);
    REQUIRE(p.vx.size() == static_cast<std::size_t>(bins));
    CHECK(p.H == H);
    std::vector<double> sum(static_cast<std::size_t>(bins), 0.0);
    std::vector<std::int64_t> count(static_cast<std::size_t>(bins), 0);
    for (std::size_t i = 0; i < sim.grains(); ++i) {
      const double f = (x[i].z() - z0) / H;  // fraction of the thickness; the edges take what pokes past a wall
      const int b = f < 0 ? 0 : f >= 1 ? bins - 1 : static_cast<int>(std::floor(f * bins));
      sum[static_cast<std::size_t>(b)] += v[i].x();
      ++count[static_cast<std::size_t>(b)];
    }
    CHECK(p.count == count);
    int empty = 0;
    for (std::size_t b = 0; b < p.vx.size(); ++b) {
      CHECK(p.z[b] == Approx((b + 0.5) * H / bins).epsilon(1e-14));
      if (count[b] == 0) {
        CHECK(std::isnan(p.vx[b]));
        ++empty;
      } else {
        CHECK(p.vx[b] == Approx(sum[b] / static_cast<double>(count[b])).epsilon(1e-12));
      }
    }
    if (bins == 300) CHECK(empty > 0);  // 82 grains in 300 slices: some are empty
    if (bins == 1) CHECK(p.count[0] == static_cast<std::int64_t>(sim.grains()));
  }
  CHECK_THROWS_AS(velocity_profile(sim, 0), dem::InvalidParameter);
}

TEST_CASE("the velocity step records its profiles with the same binning", "[experiments][dem]") {
  StepOptions o = test::tiny_step();
  o.profile_bins = 5;
  dem::Simulation sim = prepare_steady(test::tiny_scene(), o);
  const StepRecord rec = record_step(sim, o, tau_guess(sim, o));
  // The last profile is taken at the end of the record; then the wall is set back to V1 (no ramp), which
  // moves no grain: the layer as it stands has that profile.
  REQUIRE(rec.profile.size() == rec.x.size());
  const VelocityProfile p = velocity_profile(sim, 5);
  REQUIRE(rec.profile.back().size() == 5);
  for (std::size_t b = 0; b < 5; ++b) CHECK(rec.profile.back()[b] == p.vx[b] / o.V2);
}

TEST_CASE("observers: profile and snapshot samples with their times", "[experiments][dem]") {
  dem::Simulation sim = sheared_layer();
  const double t0 = sim.time();
  VelocityProfileObserver profiles(4, t0);
  SnapshotObserver snaps(true, t0);
  sim.run(100, profiles, 25);
  sim.run(100, snaps, 50);
  REQUIRE(profiles.samples().size() == 4);
  CHECK(profiles.samples().back().t == Approx(100 * sim.scene().dt).epsilon(1e-12));
  CHECK(profiles.samples()[0].profile.vx.size() == 4);
  REQUIRE(snaps.snapshots().size() == 2);
  const Snapshot& s = snaps.snapshots().back();
  CHECK(s.t == Approx(200 * sim.scene().dt).epsilon(1e-12));
  CHECK(s.x.size() == sim.grains() + sim.wall_grains());
  CHECK(s.slip == sim.slip());
  CHECK(s.top_wall_z == sim.top_wall_z());
  CHECK(s.kind.front() == ParticleKind::grain);
  CHECK(s.kind[sim.grains()] == ParticleKind::bottom_wall);
  CHECK(s.kind.back() == ParticleKind::top_wall);
  for (std::size_t p = 0; p < s.x.size(); ++p) {
    CHECK(s.x[p] == sim.positions()[p]);
    CHECK(s.w[p] == sim.angular_velocities()[p]);
    CHECK(s.r[p] == sim.radii()[p]);
  }
  CHECK(snapshot(sim, false, 0.0).x.size() == sim.grains());
  const auto taken = profiles.take();
  CHECK(taken.size() == 4);
  CHECK(profiles.samples().empty());
}
