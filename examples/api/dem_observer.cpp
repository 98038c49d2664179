// SPDX-License-Identifier: MIT
// API example (d): a small DEM shear driven from C++, with an observer of your own.
//
// Scene (DEM units d = k = m = 1, Hatano 2009 Model section): a periodic L x L cell, L = 4, with about 80
// bidisperse grains (0.7 d and 1 d) between rough walls, P = 1e-3, V = 1e-3, k_t = 0.2, mu_e = 0.6, zeta = 1.
// gouge::dem::Simulation(scene) inserts the grains, gouge::experiments::prepare compresses them to P and starts the shear; run(n,
// observer, every) steps and calls observer(const Simulation&) every `every` steps (return false to stop early).
// The observer here keeps the running mean of mu = -F_x/(P L^2) and of H, and the largest |slip - V t|.
//
// Check: the observer is called steps/every times; the top wall moves at V exactly (slip = V t to rounding);
// after the transient, mu is in the range of dense granular shear (0.05 < mu < 0.8) and H stays within 10 %
// of the prepared H0.
// Expected output (the numbers depend on the seed only):
//     prepared 82 grains, H0 = 3.0469 (settled: no)
//     40 observations: <mu> = 0.1950, <H> = 3.0198, max |slip - V t| = 2.90e-14     (--quick)
//     40 observations: <mu> = 0.3715, <H> = 3.0473, max |slip - V t| = 8.68e-13     (full)
//     dem_observer: ok
// Arguments: --quick runs 2000 shear steps instead of 20000.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include <gouge/dem/simulation.hpp>
#include <gouge/experiments/prepare.hpp>

// [snippet:observer]
// Any callable taking const gouge::dem::Simulation& is an observer.
struct MeanFriction {
  double t0 = 0.0;  // time at the start of shear
  long n = 0;
  double mu_sum = 0.0, H_sum = 0.0, worst_slip_error = 0.0;
  void operator()(const gouge::dem::Simulation& sim) {
    ++n;
    mu_sum += sim.mu();
    H_sum += sim.thickness();
    const double t = sim.time() - t0;
    worst_slip_error = std::max(worst_slip_error, std::abs(sim.slip() - sim.wall_velocity() * t));
  }
};
// [/snippet:observer]

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  // [snippet:run]
  gouge::dem::Scene scene;  // every field documented in gouge/dem/scene.hpp; defaults are the paper's
  scene.L = 4.0;
  scene.H = 3.0;
  scene.prepare_max_time = 300.0;  // a short compression for a tiny layer
  gouge::dem::validate(scene);     // throws InvalidParameter naming the field, value and allowed range
  gouge::dem::Simulation sim(scene);
  const bool settled = gouge::experiments::prepare(sim).settled;
  const double H0 = sim.thickness();
  const double t_shear = sim.time();  // prepare ends at the start of shear: slip() counts from here
  std::printf("prepared %zu grains, H0 = %.4f (settled: %s)\n", sim.grains(), H0, settled ? "yes" : "no");

  sim.step(quick ? 200 : 2000);  // transient
  MeanFriction obs{t_shear};
  const long steps = quick ? 2000 : 20000, every = quick ? 50 : 500;
  sim.run(steps, obs, every);  // the observer is held by reference: obs has the results
  // [/snippet:run]
  const double mu = obs.mu_sum / static_cast<double>(obs.n), H = obs.H_sum / static_cast<double>(obs.n);
  std::printf("%ld observations: <mu> = %.4f, <H> = %.4f, max |slip - V t| = %.2e\n", obs.n, mu, H, obs.worst_slip_error);
  const bool ok = obs.n == steps / every && obs.worst_slip_error < 1e-9 && mu > 0.05 && mu < 0.8 &&
                  std::abs(H - H0) < 0.1 * H0;
  std::printf(ok ? "dem_observer: ok\n" : "dem_observer: WRONG ANSWER\n");
  return ok ? 0 : 1;
}
