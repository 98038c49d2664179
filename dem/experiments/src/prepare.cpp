// SPDX-License-Identifier: MIT
// The compression protocol (see prepare.hpp).
#include "gouge/experiments/prepare.hpp"

#include <algorithm>
#include <cmath>

#include "gouge/dem/errors.hpp"
#include "gouge/dem/steps.hpp"

namespace gouge::experiments {

Preparation prepare(dem::Simulation& sim, const PrepareProgress& progress) {
  const dem::Scene& sc = sim.scene();
  if (!sc.walls) throw dem::InvalidParameter("walls", "false", "true (the compression moves the top wall)");
  const std::int64_t steps0 = sim.steps();
  const double t0 = sim.time();
  sim.begin_compression();
  const double PL2 = sc.P * sc.L * sc.L;
  const auto window = std::max<std::int64_t>(1, dem::steps_for(10.0, sc.dt));  // 10 time units
  const auto needed = static_cast<std::int64_t>(std::ceil(sc.settle_time / 10.0));
  std::int64_t good_windows = 0;
  bool settled = false;
  const double t_end = t0 + sc.prepare_max_time;
  while (sim.time() < t_end) {
    double fz_sum = 0.0;  // over every step of the window, in step order
    sim.run_probed(
        window,
        [&](const dem::Simulation& s) {
          for (const dem::WallProbe& p : s.probes()) fz_sum += p.wall_force_z;
        },
        window);
    const double fz_mean = fz_sum / static_cast<double>(window);
    const double ke = sim.kinetic_energy() / static_cast<double>(sim.grains());
    const bool ok = std::abs(fz_mean - PL2) < sc.settle_pressure_tol * PL2 && ke < sc.settle_kinetic_energy * sc.P;
    good_windows = ok ? good_windows + 1 : 0;
    if (progress) progress({sim.time() - t0, sc.prepare_max_time, fz_mean / PL2, ke / sc.P, good_windows, needed});
    if (good_windows > needed) {
      settled = true;
      break;
    }
  }
  sim.begin_shear(sc.V);
  return {settled, sim.steps() - steps0, sim.time() - t0};
}

}  // namespace gouge::experiments
